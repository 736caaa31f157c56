"""A round's record: the columns of ``rounds.csv``, in the order they are written."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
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


@dataclass
class RoundRecord:
    """One round as the server saw it; :attr:`row` is its ``rounds.csv`` row."""

    round: int
    strategy: str
    num_available: int
    candidates: list[str]
    #: the candidates' values as the strategy read them (None: no value came back)
    candidate_values: list[float | None]
    selected: list[str]
    selected_sizes: list[int]
    #: the clients whose updates were aggregated, in the order they came back
    returned: list[str]
    #: client -> why it was left out
    failures: dict[str, str]
    train_reg: float | None
    train_cls: float | None
    train_steps: int
    #: the validation metrics, where the round was evaluated (``val_`` columns)
    metrics: dict[str, float] = field(default_factory=dict)
    #: the update steps' and the secure sum's entries (privacy accounting, clipped values)
    extra: dict[str, Any] = field(default_factory=dict)
    download_bytes: int = 0
    upload_bytes: int = 0
    client_seconds: float = 0.0
    query_seconds: float = 0.0
    seconds: float = 0.0

    @property
    def train_loss(self) -> float | None:
        return None if self.train_reg is None or self.train_cls is None else self.train_reg + self.train_cls

    @property
    def row(self) -> dict[str, Any]:
        return {
            "round": self.round, "strategy": self.strategy, "num_available": self.num_available,
            "candidates": self.candidates, "candidate_values": self.candidate_values, "selected": self.selected,
            "selected_sizes": self.selected_sizes, "returned": self.returned, "failures": self.failures,
            "train_reg": self.train_reg, "train_cls": self.train_cls, "train_loss": self.train_loss,
            "train_steps": self.train_steps,
            **{f"val_{k}": v for k, v in self.metrics.items()},
            **self.extra,
            "download_bytes": self.download_bytes, "upload_bytes": self.upload_bytes,
            "client_seconds": self.client_seconds, "query_seconds": self.query_seconds, "seconds": self.seconds,
        }
