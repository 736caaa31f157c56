"""Warm start: a run's w_0 taken from trained weights instead of a fresh initialisation.

``[fl] init`` names a run directory (its global model, ``checkpoints/last.pt``), a run
checkpoint file, or a model saved with :func:`fltp.model.checkpoint.save`. Only tensors are
read (``torch.load(weights_only=True)``), and only the weights are taken: optimiser,
strategy and RNG states start afresh, as at round 1 of any run. The source and a
fingerprint of the weights go into the run's manifest, so a resumed run can refuse an init
that changed under it.
"""

from __future__ import annotations

import hashlib
from collections import OrderedDict
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import torch
from torch import Tensor

from .aggregation import check_update
from .checkpoint import RunDirError, checkpoint_path, load_checkpoint


def weights_fingerprint(weights: Mapping[str, Tensor]) -> str:
    """A hash of the names, shapes, dtypes and values of ``weights`` (sorted by name)."""
    digest = hashlib.sha256()
    for name in sorted(weights):
        t = weights[name].detach().cpu().contiguous().reshape(-1)
        digest.update(f"{name}:{tuple(weights[name].shape)}:{t.dtype}".encode())
        digest.update(t.view(torch.uint8).numpy().tobytes())
    return digest.hexdigest()[:16]


def _read(source: Path) -> OrderedDict[str, Tensor]:
    if source.is_dir():
        ckpt = checkpoint_path(source)
        if not ckpt.is_file():
            raise RunDirError(f"[fl] init = {str(source)!r}: the folder has no {ckpt.relative_to(source)} "
                              "(not a finished run directory); point init at a run or a model checkpoint")
        return OrderedDict(load_checkpoint(ckpt)["weights"])
    if not source.is_file():
        raise FileNotFoundError(f"[fl] init = {str(source)!r}: no such run directory or checkpoint file")
    from fltp.model.checkpoint import CheckpointError
    from fltp.model.checkpoint import load as load_saved

    try:
        return OrderedDict(load_checkpoint(source)["weights"])
    except RunDirError:
        pass  # not a run checkpoint: a saved model, or nothing we read
    try:
        return OrderedDict(load_saved(source).state_dict())
    except CheckpointError as exc:
        raise RunDirError(f"[fl] init = {str(source)!r}: neither a run checkpoint nor an fltp model file ({exc})") from exc


def load_init(source: str, reference: Mapping[str, Tensor]) -> tuple[OrderedDict[str, Tensor], dict[str, Any]]:
    """The weights at ``source`` and their manifest record; they must fit ``reference``
    (the run's freshly built model), else the error names the file and the mismatch."""
    path = Path(source)
    weights = _read(path)
    reason = check_update(reference, weights)
    if reason is not None:
        raise RunDirError(f"[fl] init = {source!r}: its weights do not fit this run's [model] ({reason}); "
                          "use the same architecture (embed_dim, layers, heads) as the model that made them")
    weights = OrderedDict((k, weights[k].to(reference[k].dtype).clone()) for k in reference)
    return weights, {"source": str(path.resolve()), "fingerprint": weights_fingerprint(weights)}


def check_init_unchanged(run_dir: Path, manifest: Mapping[str, Any], record: Mapping[str, Any] | None) -> None:
    """Refuse to resume a run whose init weights are not the ones it started from."""
    before = manifest.get("init")
    if (before or {}).get("fingerprint") == (record or {}).get("fingerprint"):  # the same weights, wherever they are
        return
    was = f"{before['source']} ({before['fingerprint']})" if before else "a fresh initialisation"
    now = f"{record['source']} ({record['fingerprint']})" if record else "a fresh initialisation"
    raise RunDirError(f"{run_dir}: cannot resume: the run started from {was}, [fl] init now gives {now} "
                      "(manifest.json 'init'); restore the init weights or start a new run")
