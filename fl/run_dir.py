"""The run directory: ``rounds.csv``, ``manifest.json`` and ``checkpoints/``.

``rounds.csv`` has one row per round (round 0 holds the initial model's validation metrics
when evaluation is on). List-valued columns (candidates, their values, selected clients,
their sizes, failures) hold JSON, so :func:`read_rounds` gives them back as lists/dicts;
plain ``pandas.read_csv`` reads the file too. Every file is written atomically.

A checkpoint holds tensors and plain types only and is read with
``torch.load(weights_only=True)``: run directories are shared between people, and a crafted
``last.pt`` must not run code. A folder is an fltp run directory when its ``manifest.json``
says so (or, before the first manifest, when it has ``config.toml`` and fltp's lock file);
fltp writes into no other non-empty folder.
"""

from __future__ import annotations

import csv
import io
import json
import logging
import os
import pickle
import platform
import sys
from collections import OrderedDict
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np
import torch
from fltp.model import FltpError, atomic_torch_save, atomic_write_text
from fltp.model.checkpoint import nonfinite_keys
from fltp.model.locks import LOCK_FILE, claimed_folder, is_locked_here
from fltp.model.scene_io import is_temp_file, remove_stale_temp_files

log = logging.getLogger(__name__)

ROUNDS_FILE = "rounds.csv"
MANIFEST_FILE = "manifest.json"
CONFIG_FILE = "config.toml"
CHECKPOINT_DIR = "checkpoints"
LAST_CHECKPOINT = "last.pt"
#: v2: RNG states as tensors and plain types (v1 pickled numpy's, so it needed unsafe loading)
CHECKPOINT_FORMAT = "fltp-fl-checkpoint-v2"
RUN_FORMAT = "fltp-fl-run-v1"


class RunDirError(FltpError):
    """A folder cannot be used as (or is not) a run directory; the message says what to do."""

METRIC_KEYS = ("nll", "au", "min_ade", "min_fde", "mr", "brier_min_fde", "coverage_50", "coverage_90", "loss")
JSON_COLUMNS = ("candidates", "candidate_values", "selected", "selected_sizes", "returned", "failures")
COLUMNS = (
    "round", "strategy", "num_available", "candidates", "candidate_values", "selected", "selected_sizes",
    "returned", "failures", "train_reg", "train_cls", "train_loss", "train_steps",
    *(f"val_{k}" for k in METRIC_KEYS),
    "download_bytes", "upload_bytes", "client_seconds", "query_seconds", "seconds",
)
#: byte columns of runs made before the current names (old name -> current name); runs
#: that wrote both pairs held the same numbers in each
OLD_BYTE_COLUMNS = {"bytes_sent": "download_bytes", "bytes_received": "upload_bytes"}


def current_row(row: Mapping[str, Any]) -> dict[str, Any]:
    """A round's row under the current column names (a resumed older run keeps one pair)."""
    out = {k: v for k, v in row.items() if k not in OLD_BYTE_COLUMNS}
    for old, new in OLD_BYTE_COLUMNS.items():
        if old in row and new not in row:
            out[new] = row[old]
    return out


def checkpoint_path(run_dir: str | os.PathLike[str]) -> Path:
    return Path(run_dir) / CHECKPOINT_DIR / LAST_CHECKPOINT


def _cell(value: Any) -> Any:
    if isinstance(value, (list, tuple, dict)):
        return json.dumps(value)
    if value is None:
        return ""
    return value


def write_rounds(run_dir: str | os.PathLike[str], rows: Sequence[Mapping[str, Any]]) -> None:
    buf = io.StringIO()
    extra = sorted({k for r in rows for k in r} - set(COLUMNS))
    writer = csv.DictWriter(buf, fieldnames=[*COLUMNS, *extra], lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: _cell(v) for k, v in row.items()})
    atomic_write_text(Path(run_dir) / ROUNDS_FILE, buf.getvalue())


def read_rounds(run_dir: str | os.PathLike[str]):
    """``rounds.csv`` as a pandas DataFrame with the JSON columns decoded (and an older
    run's byte columns under the current names)."""
    import pandas as pd

    df = pd.read_csv(Path(run_dir) / ROUNDS_FILE)
    for old, new in OLD_BYTE_COLUMNS.items():  # an older run's file: its rows fill the current column
        if old in df:
            df[new] = df[new].fillna(df[old]) if new in df else df[old]
            df = df.drop(columns=old)
    for col in JSON_COLUMNS:
        if col in df:
            df[col] = df[col].map(lambda s: json.loads(s) if isinstance(s, str) and s else [])
    return df


def cpu_model() -> str:
    """The CPU's model name (speeds differ by CPU kind, so results record it)."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def package_versions() -> dict[str, str]:
    from importlib.metadata import PackageNotFoundError, version

    out = {"python": sys.version.split()[0], "platform": platform.platform(), "cpu": cpu_model()}
    for name in ("fltp", "torch", "numpy", "pandas", "libsumo", "flwr"):
        try:
            out[name] = version(name)
        except PackageNotFoundError:
            out[name] = "unknown"
    out["git_revision"] = git_revision()
    return out


def git_revision() -> str:
    """The source checkout's commit (with ``+dirty`` for uncommitted changes), or "unknown"
    for an installed copy that is not a git checkout."""
    import subprocess

    source = Path(__file__).resolve().parent
    try:
        rev = subprocess.run(["git", "rev-parse", "HEAD"], cwd=source, capture_output=True, text=True, timeout=5)
        if rev.returncode != 0:
            return "unknown"
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=source,
                               capture_output=True, text=True, timeout=5)
        return rev.stdout.strip() + ("+dirty" if dirty.stdout.strip() else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def write_manifest(run_dir: str | os.PathLike[str], manifest: Mapping[str, Any]) -> None:
    atomic_write_text(Path(run_dir) / MANIFEST_FILE, json.dumps(manifest, indent=2, sort_keys=True, default=str) + "\n")


def read_manifest(run_dir: str | os.PathLike[str]) -> dict[str, Any]:
    path = Path(run_dir) / MANIFEST_FILE
    try:
        manifest = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise RunDirError(f"{path}: not valid JSON ({exc}); restore it from a backup or start a new run") from exc
    if not isinstance(manifest, dict):
        raise RunDirError(f"{path}: not an fltp run manifest (a JSON object); restore it or start a new run")
    return manifest


def is_run_dir(folder: str | os.PathLike[str]) -> bool:
    """Whether ``folder`` is (the start of) an fltp run directory."""
    folder = Path(folder)
    try:
        manifest = json.loads((folder / MANIFEST_FILE).read_text())
        if isinstance(manifest, dict) and manifest.get("format") == RUN_FORMAT:
            return True
    except (OSError, ValueError):
        pass
    return (folder / CONFIG_FILE).is_file() and (folder / LOCK_FILE).is_file()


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


# ----------------------------------------------------------------------------- the folder


def check_out_dir(out: str | os.PathLike[str], resume: bool) -> None:
    """Refuse a folder fltp must not write into, before anything is written.

    A new run needs a new or empty folder (what a run killed before its first file was
    complete leaves, its lock file and the temporary files of interrupted writes, counts as
    empty); ``resume`` needs a run directory whose progress is intact."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise RunDirError(f"{out}: exists and is not a folder; choose another --out")
    if resume:
        if not (out / CONFIG_FILE).is_file():
            raise RunDirError(f"{out}: not an fltp run directory (no {CONFIG_FILE}); check the path given to --resume")
        ckpt = checkpoint_path(out)
        if not ckpt.is_file() and (out / ROUNDS_FILE).is_file():
            raise RunDirError(
                f"{ckpt}: missing, but {out / ROUNDS_FILE} records finished rounds; resuming would start over and "
                "lose them: restore the checkpoint, or start a new run with another --out"
            )
        return
    if not out.exists() or _holds_nothing(out):
        return
    if is_run_dir(out):
        raise RunDirError(f"{out}: already holds a run; use --resume {out} to continue it, or choose another --out")
    raise RunDirError(
        f"{out}: not empty and not an fltp run directory; fltp writes only into a new or empty folder "
        "so as not to touch your files: choose another --out"
    )


@contextmanager
def open_run_dir(out: str | os.PathLike[str], resume: bool) -> Iterator[Path]:
    """Check ``out`` (:func:`check_out_dir`), create it and hold its lock for the block.

    A second writer fails with the holder's pid; if the block fails before writing anything,
    the folders this created are removed again, so a refusal leaves the disk as it was.
    Re-entrant: inside a block already holding ``out``, it checks nothing again."""
    out = Path(out)
    if is_locked_here(out):
        yield out
        return
    with claimed_folder(out, "run directory", lambda: check_out_dir(out, resume)):
        if not resume:
            clean_stale_files(out)  # a killed start's half-written files, if any: nothing else is here
        yield out


def _holds_nothing(out: Path) -> bool:
    """Whether ``out`` holds nothing but what a run killed before its first complete file
    leaves: the lock file and, beside it, temporary files of interrupted writes. Without the
    lock file, a ``.name.tmp`` is somebody else's and the folder is not empty."""
    rest = [p for p in out.iterdir() if p.name != LOCK_FILE]
    return not rest or ((out / LOCK_FILE).is_file()
                        and all(map(is_temp_file, rest)))


def clean_stale_files(run_dir: str | os.PathLike[str]) -> None:
    """Remove temporary files that a killed writer left (call while holding the lock)."""
    stale = remove_stale_temp_files(run_dir)
    if stale:
        log.info("%s: removed %d stale temporary file(s) of an interrupted write", run_dir, len(stale))


def config_changes(old: Mapping[str, Any], new: Mapping[str, Any], resumable: frozenset[str] = frozenset()) -> list[str]:
    """The keys (``name``, ``model.dropout``, ``cosim.seed``) whose values differ between two
    config documents, as ``key (old -> new)``, leaving out the ``resumable`` dotted keys."""
    flat_old, flat_new = _flatten(old), _flatten(new)
    return [
        f"{key} ({flat_old.get(key)!r} -> {flat_new.get(key)!r})"
        for key in sorted(set(flat_old) | set(flat_new))
        if key not in resumable and flat_old.get(key) != flat_new.get(key)
    ]


def _flatten(doc: Mapping[str, Any]) -> dict[str, Any]:
    """Top-level keys, and the tables' keys as ``table.key``."""
    out: dict[str, Any] = {}
    for key, value in doc.items():
        if isinstance(value, Mapping):
            out.update({f"{key}.{k}": _normal(v) for k, v in value.items()})
        else:
            out[key] = _normal(value)
    return out


def _normal(value: Any) -> Any:
    """Tuples as lists (TOML has only arrays), so a round trip through config.toml is no change."""
    if isinstance(value, (list, tuple)):
        return [_normal(v) for v in value]
    if isinstance(value, Mapping):
        return {k: _normal(v) for k, v in value.items()}
    return value
