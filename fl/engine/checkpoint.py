"""The server's checkpoint: global weights, strategy, RNG and round-log state, atomically.

A checkpoint holds tensors and plain types only and is read with
``torch.load(weights_only=True)``: run directories are shared between people, and a crafted
``last.pt`` must not run code.
"""

from __future__ import annotations

import os
import pickle
from collections import OrderedDict
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import torch
from fltp.model import FltpError, atomic_torch_save
from fltp.model.checkpoint import nonfinite_keys

CHECKPOINT_DIR = "checkpoints"
LAST_CHECKPOINT = "last.pt"
#: v2: RNG states as tensors and plain types (v1 pickled numpy's, so it needed unsafe loading)
CHECKPOINT_FORMAT = "fltp-fl-checkpoint-v2"


class RunDirError(FltpError):
    """A folder cannot be used as (or is not) a run directory; the message says what to do."""

def checkpoint_path(run_dir: str | os.PathLike[str]) -> Path:
    return Path(run_dir) / CHECKPOINT_DIR / LAST_CHECKPOINT


def save_checkpoint(path: str | os.PathLike[str], state: Mapping[str, Any]) -> None:
    atomic_torch_save(path, {"format": CHECKPOINT_FORMAT, **_loadable(state)})


def _loadable(value: Any) -> Any:
    """``value`` with numpy scalars and arrays as Python numbers and tensors, which
    ``weights_only`` loading reads (a numpy float in a log row would make the file unloadable)."""
    if isinstance(value, Mapping):
        items = ((k, _loadable(v)) for k, v in value.items())
        return OrderedDict(items) if isinstance(value, OrderedDict) else dict(items)
    if isinstance(value, (list, tuple)):
        return type(value)(_loadable(v) for v in value)
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return torch.from_numpy(value.copy())
    return value


def load_checkpoint(path: str | os.PathLike[str]) -> dict[str, Any]:
    """A run checkpoint, read without unpickling anything but tensors and plain types; its
    weights must be finite."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such checkpoint")
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except pickle.UnpicklingError as exc:
        raise RunDirError(
            f"{path}: holds objects other than tensors and plain values, which fltp does not load "
            "(a crafted file, or a checkpoint of fltp before format v2); start a new run"
        ) from exc
    except (RuntimeError, EOFError, OSError, ValueError) as exc:
        raise RunDirError(
            f"{path}: not a readable checkpoint ({type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}); "
            "it may be truncated: restore it from a backup or start a new run"
        ) from exc
    if not isinstance(state, dict) or state.get("format") != CHECKPOINT_FORMAT:
        got = state.get("format") if isinstance(state, dict) else type(state).__name__
        raise RunDirError(f"{path}: not an fltp federated checkpoint (format {got!r}, want {CHECKPOINT_FORMAT!r}); start a new run")
    weights = state.get("weights")
    if not isinstance(weights, Mapping):
        raise RunDirError(f"{path}: field 'weights' is missing; restore the file or start a new run")
    bad = nonfinite_keys(weights)
    if bad:
        raise RunDirError(f"{path}: NaN or inf in the weights ({', '.join(bad[:5])}); the file is corrupt: start a new run")
    return state
