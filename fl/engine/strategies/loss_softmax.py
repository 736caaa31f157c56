"""A high-loss sampler: clients drawn with probability growing with their last training loss.

p_c = (1 - uniform_share) * softmax(loss_c / temperature) + uniform_share / C, floor(f1 * C)
successive draws without replacement. loss_c is the client's mean training loss the last
time it trained (kept in the strategy's state, so it is checkpointed); a client not yet seen
counts as the highest known loss, so new clients are explored first.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..clients import ClientInfo
from ..sampling import sample_without_replacement
from .base import Strategy
from .registry import register


@register
class LossSoftmax(Strategy):
    name = "loss_softmax"

    def __init__(self, f1: float = 0.1, temperature: float = 1.0, uniform_share: float = 0.1) -> None:
        super().__init__(f1)
        if temperature <= 0:
            raise ValueError(f"temperature must be positive, got {temperature}")
        if not 0.0 <= uniform_share <= 1.0:
            raise ValueError(f"uniform_share must be in [0, 1], got {uniform_share}")
        self.temperature = float(temperature)
        self.uniform_share = float(uniform_share)
        self.losses: dict[str, float] = {}

    def params(self) -> dict[str, Any]:
        return {"f1": self.f1, "temperature": self.temperature, "uniform_share": self.uniform_share}

    def probabilities(self, clients: Sequence[ClientInfo]) -> np.ndarray:
        known = [self.losses[c.client_id] for c in clients if c.client_id in self.losses]
        default = max(known) if known else 0.0
        loss = np.array([self.losses.get(c.client_id, default) for c in clients], dtype=np.float64)
        z = loss / self.temperature
        z = np.exp(z - z.max()) if len(z) else z
        soft = z / z.sum() if len(z) else z
        return (1.0 - self.uniform_share) * soft + self.uniform_share / max(len(clients), 1)

    def select_train(
        self,
        round_num: int,
        clients: Sequence[ClientInfo],
        rng: np.random.Generator,
        values: Mapping[str, float] | None = None,
    ) -> list[str]:
        idx = sample_without_replacement(self.probabilities(clients), self.num_train(len(clients)), rng)
        return [clients[i].client_id for i in idx]

    def observe(self, round_num: int, losses: Mapping[str, float]) -> None:
        for cid, loss in losses.items():
            if math.isfinite(loss):
                self.losses[cid] = float(loss)

    def state_dict(self) -> dict[str, Any]:
        return {"losses": dict(self.losses)}

    def load_state_dict(self, state: Mapping[str, Any]) -> None:
        self.losses = {str(k): float(v) for k, v in dict(state.get("losses", {})).items()}
