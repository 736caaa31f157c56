"""FLTP: floor(f1 * C) clients without replacement, with probabilities K_c / K."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from ..clients import ClientInfo
from .base import Strategy, size_proportional, size_proportional_bound
from .registry import register


@register
class FLTP(Strategy):
    """Algorithm 1, line 3: successive draws proportional to the clients' data volumes,
    renormalised after each draw; C is the number of clients available this round."""

    name = "fltp"

    def select_train(
        self,
        round_num: int,
        clients: Sequence[ClientInfo],
        rng: np.random.Generator,
        values: Mapping[str, float] | None = None,
    ) -> list[str]:
        return size_proportional(clients, self.num_train(len(clients)), rng)

    def inclusion_bound(self, clients: Sequence[ClientInfo]) -> float | None:
        """Size-only sampling: :func:`~fltp.fl.engine.sampling.inclusion_bound` of the sizes K_c."""
        return size_proportional_bound(clients, self.num_train(len(clients)))
