"""Hostile clients for stress tests (``[fl.byzantine]``): a share of the clients, drawn once
per client from the run's seed, whose uploads are replaced by an attack on their honest
update Δ = w_c - w:

* ``sign_flip``: w - scale Δ (the update turned against the fleet);
* ``scale``: w + scale Δ (one client's update blown up);
* ``random``: w + scale |Δ| u, u a random unit direction drawn from (seed, round, client).

The server applies the attack where the reply arrives, before its own checks, so every
runtime sees the same hostile uploads and a robust aggregator is tested against them.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass

import torch
from fltp.model import did_you_mean
from torch import Tensor

from .rng import client_draw, derive_seed
from .types import StateDict

ATTACKS = ("sign_flip", "scale", "random")


@dataclass(frozen=True)
class ByzantineConfig:
    """``[fl.byzantine]``: the share of hostile clients and what they send."""

    share: float = 0.0
    attack: str = "sign_flip"
    scale: float = 10.0

    def __post_init__(self) -> None:
        if isinstance(self.share, bool) or not isinstance(self.share, (int, float)) or not 0.0 <= self.share < 1.0:
            raise ValueError(f"[fl.byzantine] share must be in [0, 1) (the share of hostile clients), got {self.share!r}")
        if self.attack not in ATTACKS:
            raise ValueError(f"[fl.byzantine] attack {self.attack!r} is not one of {', '.join(ATTACKS)}"
                             f"{did_you_mean(str(self.attack), ATTACKS)}")
        if isinstance(self.scale, bool) or not isinstance(self.scale, (int, float)) or not self.scale > 0:
            raise ValueError(f"[fl.byzantine] scale must be a number > 0, got {self.scale!r}")

    @property
    def enabled(self) -> bool:
        return self.share > 0

    def is_hostile(self, seed: int, client_id: str) -> bool:
        """Whether ``client_id`` is one of the run's hostile clients (the same in every round)."""
        return self.share > 0 and client_draw(seed, 0, "byzantine", client_id) < self.share

    def attack_weights(self, reference: StateDict, weights: StateDict, names: Sequence[str], seed: int,
                       round_num: int, client_id: str) -> OrderedDict[str, Tensor]:
        """What a hostile client uploads instead of ``weights``."""
        out = OrderedDict(weights)
        deltas = {n: weights[n].to(torch.float64) - reference[n].to(torch.float64) for n in names}
        if self.attack == "random":
            gen = torch.Generator().manual_seed(derive_seed(seed, round_num, "byzantine", client_id))
            noise = {n: torch.randn(d.shape, generator=gen, dtype=torch.float64) for n, d in deltas.items()}
            norm = sum(float((d * d).sum()) for d in deltas.values()) ** 0.5
            noise_norm = sum(float((z * z).sum()) for z in noise.values()) ** 0.5 or 1.0
            moved = {n: self.scale * norm / noise_norm * z for n, z in noise.items()}
        else:
            factor = -self.scale if self.attack == "sign_flip" else self.scale
            moved = {n: factor * d for n, d in deltas.items()}
        for n in names:
            out[n] = (reference[n].to(torch.float64) + moved[n]).to(reference[n].dtype)
        return out
