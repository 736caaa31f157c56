"""ALFLTP: active client selection by the candidates' NLL (highest) or AU (closest to median).

Algorithm 2. Round 1 selects as FLTP (there is no trained global model to value clients
with). From round 2, floor(f2 * C) candidates are drawn as in FLTP; each computes its value
G_c(D_c, w_{r-1}), the mean over its scenes of the target agent's NLL or AU under the current
global model, and reports it; then floor(f1 * C) clients are trained:

* ``metric="nll"``: the ones with the highest values;
* ``metric="au"``: the ones whose values are closest to the median value.

Two readings of "the median":

* ``reading="candidates"`` (default): select among the candidates that reported, and take
  the median over their values. This is what the paper's motivation describes (values are
  measured on Q_r only; the text's "Relaxing full client participation" section).
* ``reading="literal"``: Algorithm 2 as written: every available client holds a value, 0 for
  those not in Q_r, and the PS sorts all of them together. With AU the median then is often
  0 (when f2 < 1/2) and the clients "closest to the median" are unevaluated ones; with NLL,
  a candidate whose NLL is negative ranks below the unevaluated zeros.

Ties keep the order of the candidates' draw (``candidates``) or of the available clients
(``literal``). If no candidate reports a value, the round falls back to FLTP sampling.
Aggregation is FLTP's over the trained clients' new weights w_r^c (Algorithm 2's last line
writes w_{r-1}^c, a typo: those would be the weights sent, not the ones trained).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..clients import ClientInfo
from ..sampling import num_to_select
from .base import Strategy, candidates_by_size, size_proportional, size_proportional_bound
from .registry import register, register_alias

METRICS = ("nll", "au")
READINGS = ("candidates", "literal")


def rank_by_value(ids: Sequence[str], values: Sequence[float], k: int, metric: str) -> list[str]:
    """The ``k`` ids with the highest values (``nll``) or the values closest to their median
    (``au``); ties keep the given order."""
    v = np.asarray(values, dtype=np.float64)
    if metric == "nll":
        key = -v
    elif metric == "au":
        key = np.abs(v - np.median(v)) if len(v) else v
    else:
        raise ValueError(f"metric must be one of {METRICS}, got {metric!r}")
    order = np.argsort(key, kind="stable")
    return [ids[int(i)] for i in order[:k]]


@register
class ALFLTP(Strategy):
    """Algorithm 2 with ``metric`` "nll" or "au" and the median ``reading`` (see module)."""

    name = "alfltp"

    def __init__(self, f1: float = 0.1, f2: float = 0.15, metric: str = "nll", reading: str = "candidates") -> None:
        super().__init__(f1)
        if not 0.0 < f2 <= 1.0:
            raise ValueError(f"f2 must be in (0, 1], got {f2}")
        if f2 < f1:
            raise ValueError(f"f2 ({f2}) must be at least f1 ({f1}): the trained clients come from the candidates")
        if metric not in METRICS:
            raise ValueError(f"metric must be one of {METRICS}, got {metric!r}")
        if reading not in READINGS:
            raise ValueError(f"reading must be one of {READINGS}, got {reading!r}")
        self.f2 = float(f2)
        self.metric = metric
        self.reading = reading

    @property
    def value_kind(self) -> str:  # type: ignore[override]
        return self.metric

    def params(self) -> dict[str, Any]:
        return {"f1": self.f1, "f2": self.f2, "metric": self.metric, "reading": self.reading}

    def select_candidates(self, round_num: int, clients: Sequence[ClientInfo], rng: np.random.Generator) -> list[str]:
        return candidates_by_size(round_num, clients, self.f2, rng)

    def select_train(
        self,
        round_num: int,
        clients: Sequence[ClientInfo],
        rng: np.random.Generator,
        values: Mapping[str, float] | None = None,
    ) -> list[str]:
        k = self.num_train(len(clients))
        if round_num <= 1 or not values:
            return size_proportional(clients, k, rng)
        if self.reading == "candidates":
            ids = list(values)
            return rank_by_value(ids, [values[i] for i in ids], min(k, len(ids)), self.metric)
        ids = [c.client_id for c in clients]
        return rank_by_value(ids, [values.get(i, 0.0) for i in ids], k, self.metric)

    def inclusion_bound(self, clients: Sequence[ClientInfo]) -> float | None:
        """Without values (round 1, or no candidate answered) it samples as FLTP does."""
        return size_proportional_bound(clients, self.num_train(len(clients)))

    def candidate_inclusion_bound(self, clients: Sequence[ClientInfo]) -> float | None:
        """``candidates``: only candidates train, drawn floor(f2 * C) by size. ``literal``: 1,
        since the clients not queried rank with value 0 and one of them may train in nearly
        every round it is not a candidate."""
        if self.reading == "literal":
            return 1.0
        return size_proportional_bound(clients, num_to_select(self.f2, len(clients)))


register_alias("alfltp-nll", "alfltp", metric="nll")
register_alias("alfltp-au", "alfltp", metric="au")
