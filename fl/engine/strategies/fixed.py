"""A fixed set of clients every round: the baselines (local-only training, centralised)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..clients import ClientInfo
from .base import Strategy
from .registry import register


@register
class Fixed(Strategy):
    """Trains ``client_ids`` (those available) every round. With one client, FedAvg's
    aggregate is that client's own weights, so this is local-only training with E epochs per
    round; with one pooled client it is centralised training."""

    name = "fixed"

    def __init__(self, client_ids: Sequence[str], f1: float = 1.0) -> None:
        super().__init__(f1)
        if isinstance(client_ids, str):
            client_ids = [client_ids]
        if not client_ids:
            raise ValueError("fixed strategy needs at least one client id")
        self.client_ids = [str(c) for c in client_ids]

    def params(self) -> dict[str, Any]:
        return {"client_ids": list(self.client_ids)}

    def select_train(
        self,
        round_num: int,
        clients: Sequence[ClientInfo],
        rng: np.random.Generator,
        values: Mapping[str, float] | None = None,
    ) -> list[str]:
        present = {c.client_id for c in clients}
        return [c for c in self.client_ids if c in present]
