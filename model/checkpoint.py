"""HiVT checkpoints: import the official PyTorch Lightning ones, save and load fltp's own.

An official checkpoint (``epoch=63-step=411903.ckpt``) is a pickled dict whose
``state_dict`` holds the model's parameters under the same names fltp's :class:`HiVT` uses and
whose ``hyper_parameters`` hold ``embed_dim``, ``num_heads``, ``dropout`` and the rest. It can
be read without PyTorch Lightning installed: Lightning's own container types are read as plain
dicts, and nothing else in the file is executed (``torch.load`` with ``weights_only``).

fltp's own format is ``{"format": "fltp-hivt/1", "config": {...}, "state_dict": {...}}``,
written atomically.
"""

from __future__ import annotations

import os
import pickle
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import torch
from torch import Tensor

from .errors import FltpError
from .hivt import HiVT, HiVTConfig
from .scene_io import atomic_torch_save

FORMAT = "fltp-hivt/1"
# state of the official LightningModule that is not the model's (losses and metrics)
_NON_MODEL_PREFIXES = ("reg_loss.", "cls_loss.", "minADE.", "minFDE.", "minMR.")
# official hyper-parameters that select no different mathematics, or belong to training/data
_IGNORED_HPARAMS = {"parallel"}


class CheckpointError(FltpError, ValueError):
    """A checkpoint does not fit the model; the message names the file and the keys."""


def nonfinite_keys(state: Mapping[str, Any], reference: Mapping[str, Tensor] | None = None) -> list[str]:
    """The floating-point tensors of ``state`` holding NaN, or infinities that ``reference`` (a
    fresh model's state: its masks hold -inf by design) does not hold at the same places; with
    no reference, NaN only. Such weights come from a diverged run or a corrupt file."""
    bad = []
    for k, v in state.items():
        if not (isinstance(v, Tensor) and v.is_floating_point()):
            continue
        if bool(torch.isnan(v).any()):
            bad.append(k)
        elif reference is not None and k in reference and not bool(torch.isfinite(v).all()):
            ref = reference[k]
            inf = torch.isinf(v)
            if ref.shape != v.shape or not bool((v[inf] == ref[inf]).all()):
                bad.append(k)
    return bad


def _read(path: Path, map_location: Any) -> Any:
    """``torch.load`` with ``weights_only``; Lightning's dict subclasses (``AttributeDict``)
    are read as plain dicts."""
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such checkpoint file")
    aliases: list[Any] = []
    try:
        unknown = torch.serialization.get_unsafe_globals_in_checkpoint(path)
    except (ValueError, RuntimeError, pickle.UnpicklingError):  # not a zip checkpoint: torch.load reports it
        unknown = []
    for name in unknown:
        if name.split(".")[0] in ("pytorch_lightning", "lightning", "lightning_fabric", "torchmetrics"):
            aliases.append((dict, name))
    try:
        with torch.serialization.safe_globals(aliases):
            return torch.load(path, map_location=map_location, weights_only=True)
    except Exception as exc:
        raise CheckpointError(f"{path}: cannot be read as a checkpoint ({type(exc).__name__}: {exc})") from exc


def _check_state(path: Path, model: HiVT, state: Mapping[str, Tensor]) -> dict[str, Tensor]:
    """The state for ``model``; raises naming every missing, unexpected or mis-shaped key."""
    want = model.state_dict()
    missing = [k for k in want if k not in state]
    unexpected = [k for k in state if k not in want]
    shapes = [
        f"{k} (checkpoint {tuple(state[k].shape)}, model {tuple(want[k].shape)})"
        for k in want
        if k in state and tuple(state[k].shape) != tuple(want[k].shape)
    ]
    problems = []
    if missing:
        problems.append(f"missing key(s): {', '.join(missing)}")
    if unexpected:
        problems.append(f"unexpected key(s): {', '.join(unexpected)}")
    if shapes:
        problems.append(f"mis-shaped key(s): {', '.join(shapes)}")
    if problems:
        raise CheckpointError(f"{path}: does not fit HiVT({model.config}): " + "; ".join(problems))
    bad = nonfinite_keys({k: state[k] for k in want}, want)
    if bad:
        raise CheckpointError(f"{path}: NaN or inf in {len(bad)} weight tensor(s) ({', '.join(bad[:5])}); "
                              "the model diverged or the file is corrupt: use an earlier checkpoint")
    return {k: state[k] for k in want}


def config_from_hparams(hparams: Mapping[str, Any]) -> HiVTConfig:
    """HiVTConfig from an official ``hyper_parameters`` mapping (training and data settings
    such as ``lr`` or ``train_batch_size`` are ignored)."""
    known = {f for f in HiVTConfig.__dataclass_fields__}
    values = {k: v for k, v in dict(hparams).items() if k in known and k not in _IGNORED_HPARAMS}
    if "embed_dim" not in values:
        raise CheckpointError("hyper_parameters: no 'embed_dim'")
    return HiVTConfig.from_dict(values)


def import_hivt_checkpoint(path: str | os.PathLike[str], map_location: Any = "cpu") -> tuple[HiVT, HiVTConfig]:
    """Read an official HiVT (PyTorch Lightning) checkpoint: the model, with its weights, in
    eval mode, and its configuration."""
    path = Path(path)
    ckpt = _read(path, map_location)
    if not isinstance(ckpt, Mapping) or "state_dict" not in ckpt:
        raise CheckpointError(f"{path}: not a Lightning checkpoint (no 'state_dict')")
    hparams = ckpt.get("hyper_parameters")
    if not isinstance(hparams, Mapping):
        raise CheckpointError(f"{path}: no 'hyper_parameters' to build the model from")
    try:
        config = config_from_hparams(hparams)
    except ValueError as exc:
        raise CheckpointError(f"{path}: {exc}") from exc
    state = {k: v for k, v in ckpt["state_dict"].items() if not k.startswith(_NON_MODEL_PREFIXES)}
    if state and all(k.startswith("model.") for k in state):
        state = {k[len("model.") :]: v for k, v in state.items()}
    model = HiVT(config)
    model.load_state_dict(_check_state(path, model, state))
    return model.eval(), config


def save(model: HiVT, path: str | os.PathLike[str]) -> None:
    """Write ``model`` (config and weights, on the CPU) in fltp's format, atomically."""
    record = {
        "format": FORMAT,
        "config": model.config.to_dict(),
        "state_dict": {k: v.detach().cpu() for k, v in model.state_dict().items()},
    }
    atomic_torch_save(path, record)


def load(path: str | os.PathLike[str], map_location: Any = "cpu") -> HiVT:
    """A model written by :func:`save` (in eval mode)."""
    path = Path(path)
    record = _read(path, map_location)
    if not isinstance(record, Mapping) or record.get("format") != FORMAT:
        got = record.get("format") if isinstance(record, Mapping) else type(record).__name__
        hint = " (an official checkpoint? use import_hivt_checkpoint)" if isinstance(record, Mapping) and "hyper_parameters" in record else ""
        raise CheckpointError(f"{path}: not an fltp HiVT checkpoint (format {got!r}, want {FORMAT!r}){hint}")
    try:
        config = HiVTConfig.from_dict(record["config"])
    except ValueError as exc:
        raise CheckpointError(f"{path}: {exc}") from exc
    model = HiVT(config)
    model.load_state_dict(_check_state(path, model, record["state_dict"]))
    return model.eval()


save_model = save
load_model = load
