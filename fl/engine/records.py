"""A round's record: the columns of ``rounds.csv``, in the order they are written."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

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
