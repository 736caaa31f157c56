"""Epistemic: train the candidates on whose scenes the global model is least sure of itself.

Round 1 selects as FLTP (no trained global model yet). From round 2, floor(f2 * C)
candidates are drawn size-proportionally; each runs ``mc_passes`` forward passes of the
global model with dropout on (MC dropout: everything else as in eval mode, no gradients)
and reports the mean over its scenes, where the target agent has a valid future, of the
variance across passes of the target's predicted endpoint: the mixture's expected
position sum_f softmax(pi)_f loc_f at the last future step (smooth in the mode weights,
where the best-pi mode's endpoint would jump when modes swap rank), as the trace of its
2x2 covariance in m^2. The floor(f1 * C) candidates with the highest variance train: where
the passes disagree the model has seen too little data like the client's, which is where
a local update should teach it most. The dropout masks are drawn from a seed of (run seed,
round, client), so a rerun reports the same values.

With dropout 0 (``[model] dropout = 0``) every pass is the same and every variance 0: the
ranking then carries no information, so the round falls back to size-proportional
sampling, with a warning the first time. So does a round where no candidate reported.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..clients import ClientInfo
from ..sampling import num_to_select
from .alfltp import rank_by_value
from .base import Strategy, candidates_by_size, size_proportional, size_proportional_bound
from .registry import register

log = logging.getLogger(__name__)

#: variances at or below this (m^2, a micrometre's spread) count as none: dropout is off
NO_SPREAD = 1e-12


@register
class Epistemic(Strategy):
    name = "epistemic"
    value_kind = "epistemic"

    def __init__(self, f1: float = 0.1, f2: float = 0.15, mc_passes: int = 5) -> None:
        super().__init__(f1)
        if not 0.0 < f2 <= 1.0:
            raise ValueError(f"f2 must be in (0, 1], got {f2}")
        if f2 < f1:
            raise ValueError(f"f2 ({f2}) must be at least f1 ({f1}): the trained clients come from the candidates")
        if isinstance(mc_passes, bool) or int(mc_passes) != mc_passes or mc_passes < 2:
            raise ValueError(f"mc_passes must be an integer >= 2 (a variance needs two passes), got {mc_passes!r}")
        self.f2 = float(f2)
        self.mc_passes = int(mc_passes)
        self._warned = False

    def params(self) -> dict[str, Any]:
        return {"f1": self.f1, "f2": self.f2, "mc_passes": self.mc_passes}

    def query_options(self) -> dict[str, Any]:
        return {"mc_passes": self.mc_passes}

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
        if max(values.values()) <= NO_SPREAD:
            if not self._warned:
                log.warning(
                    "epistemic: no candidate's MC-dropout variance is above %g (is the model's dropout 0, or do "
                    "[fl.privacy] value_noise's draws hide the values?); selecting size-proportionally instead", NO_SPREAD
                )
                self._warned = True
            return size_proportional(clients, k, rng)
        ids = list(values)
        return rank_by_value(ids, [values[i] for i in ids], min(k, len(ids)), "nll")

    def inclusion_bound(self, clients: Sequence[ClientInfo]) -> float | None:
        """Without values (round 1, or no candidate answered) it samples as FLTP does."""
        return size_proportional_bound(clients, self.num_train(len(clients)))

    def candidate_inclusion_bound(self, clients: Sequence[ClientInfo]) -> float | None:
        """Candidates are drawn by size, but where no value shows a spread (noised values
        may all fall below it) any client may train by size: the union of the two draws."""
        n = len(clients)
        return min(1.0, size_proportional_bound(clients, num_to_select(self.f2, n))
                   + size_proportional_bound(clients, self.num_train(n)))
