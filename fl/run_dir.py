"""The run directory: ``rounds.csv``, ``manifest.json`` and ``checkpoints/``.

``rounds.csv`` has one row per round (round 0 holds the initial model's validation metrics
when evaluation is on). List-valued columns (candidates, their values, selected clients,
their sizes, failures) hold JSON, so :func:`read_rounds` gives them back as lists/dicts;
plain ``pandas.read_csv`` reads the file too. Every file is written atomically.
"""

from __future__ import annotations

import csv
import io
import json
import os
import platform
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import torch
from fltp.model import atomic_path, atomic_write_text

ROUNDS_FILE = "rounds.csv"
MANIFEST_FILE = "manifest.json"
CHECKPOINT_DIR = "checkpoints"
LAST_CHECKPOINT = "last.pt"
CHECKPOINT_FORMAT = "fltp-fl-checkpoint-v1"

METRIC_KEYS = ("nll", "au", "min_ade", "min_fde", "mr", "brier_min_fde", "coverage_50", "coverage_90", "loss")
JSON_COLUMNS = ("candidates", "candidate_values", "selected", "selected_sizes", "returned", "failures")
COLUMNS = (
    "round", "strategy", "num_available", "candidates", "candidate_values", "selected", "selected_sizes",
    "returned", "failures", "train_reg", "train_cls", "train_loss", "train_steps",
    *(f"val_{k}" for k in METRIC_KEYS),
    "bytes_sent", "bytes_received", "client_seconds", "query_seconds", "seconds",
)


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
    """``rounds.csv`` as a pandas DataFrame with the JSON columns decoded."""
    import pandas as pd

    df = pd.read_csv(Path(run_dir) / ROUNDS_FILE)
    for col in JSON_COLUMNS:
        if col in df:
            df[col] = df[col].map(lambda s: json.loads(s) if isinstance(s, str) and s else [])
    return df


def package_versions() -> dict[str, str]:
    from importlib.metadata import PackageNotFoundError, version

    out = {"python": sys.version.split()[0], "platform": platform.platform()}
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
    return json.loads((Path(run_dir) / MANIFEST_FILE).read_text())


def save_checkpoint(path: str | os.PathLike[str], state: Mapping[str, Any]) -> None:
    with atomic_path(path) as tmp:
        torch.save({"format": CHECKPOINT_FORMAT, **state}, tmp)


def load_checkpoint(path: str | os.PathLike[str]) -> dict[str, Any]:
    state = torch.load(path, map_location="cpu", weights_only=False)
    if not isinstance(state, dict) or state.get("format") != CHECKPOINT_FORMAT:
        raise ValueError(f"{path}: not an fltp federated checkpoint (format {CHECKPOINT_FORMAT!r}); start a new run")
    return state
