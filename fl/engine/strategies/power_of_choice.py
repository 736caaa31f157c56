"""Power-of-Choice (Cho, Wang and Joshi, 2020): d candidates by size, train the highest-loss.

Each round, d clients are drawn without replacement with probabilities K_c / K; each reports
its mean training loss (L_reg + L_cls) under the current global model, and the floor(f1 * C)
with the highest loss train. d is ``d`` if given, else floor(f2 * C).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..clients import ClientInfo
from ..sampling import num_to_select
from .alfltp import rank_by_value
from .base import Strategy, size_proportional, size_proportional_bound
from .registry import register


@register
class PowerOfChoice(Strategy):
    name = "power_of_choice"
    value_kind = "loss"

    def __init__(self, f1: float = 0.1, f2: float = 0.3, d: int | None = None) -> None:
        super().__init__(f1)
        if d is not None and d < 1:
            raise ValueError(f"d must be a positive number of candidates, got {d}")
        if not 0.0 < f2 <= 1.0:
            raise ValueError(f"f2 must be in (0, 1], got {f2}")
        self.f2 = float(f2)
        self.d = None if d is None else int(d)

    def params(self) -> dict[str, Any]:
        return {"f1": self.f1, "f2": self.f2, "d": self.d}

    def num_candidates(self, num_clients: int) -> int:
        d = self.d if self.d is not None else num_to_select(self.f2, num_clients)
        return max(min(d, num_clients), min(self.num_train(num_clients), num_clients))

    def select_candidates(self, round_num: int, clients: Sequence[ClientInfo], rng: np.random.Generator) -> list[str]:
        return size_proportional(clients, self.num_candidates(len(clients)), rng)

    def select_train(
        self,
        round_num: int,
        clients: Sequence[ClientInfo],
        rng: np.random.Generator,
        values: Mapping[str, float] | None = None,
    ) -> list[str]:
        k = self.num_train(len(clients))
        if not values:
            return size_proportional(clients, k, rng)
        ids = list(values)
        return rank_by_value(ids, [values[i] for i in ids], min(k, len(ids)), "nll")

    def inclusion_bound(self, clients: Sequence[ClientInfo]) -> float | None:
        """Without values (no candidate answered) it samples as FLTP does."""
        return size_proportional_bound(clients, self.num_train(len(clients)))

    def candidate_inclusion_bound(self, clients: Sequence[ClientInfo]) -> float | None:
        """Only candidates train, and they are drawn by size."""
        return size_proportional_bound(clients, self.num_candidates(len(clients)))
