"""Uniform sampling: plain FedAvg's floor(f1 * C) clients, all equally likely."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from ..clients import ClientInfo
from .base import Strategy
from .registry import register


@register
class Uniform(Strategy):
    name = "uniform"

    def select_train(
        self,
        round_num: int,
        clients: Sequence[ClientInfo],
        rng: np.random.Generator,
        values: Mapping[str, float] | None = None,
    ) -> list[str]:
        k = self.num_train(len(clients))
        idx = rng.choice(len(clients), size=k, replace=False)
        return [clients[int(i)].client_id for i in idx]

    def inclusion_bound(self, clients: Sequence[ClientInfo]) -> float | None:
        """k of C uniformly without replacement: every client's probability is k / C."""
        return self.num_train(len(clients)) / len(clients) if clients else None
