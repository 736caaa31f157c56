"""``[fl.secagg]``: secure aggregation (Flower's SecAgg+) of the train phase, and what a
sum-only round promises.

Under SecAgg+ the server learns only the K_c-weighted mean of the returned clients' updates
Δ_c = w_c - w, never one Δ_c. Each client scales Δ_c by its weight a_c = K_c / max_weight,
clips the values to ±``clipping_range`` (C) and rounds them stochastically to one of
``quantization_range`` (Q) levels; the server unmasks the sum and divides by Σ a_c. Every
value is off by less than one level, 2C / Q, so where no value was clipped the unmasked
mean differs from the exact one by less than :func:`quantisation_bound`. fltp sets
max_weight per round to the smallest power of two at least the round's largest K_c
(:func:`max_weight`): with Q a power of two every a_c is then exact, and a_c > 1/2 for
the largest client keeps the step small. Flower's settings and protocol are in
``flwr.server.workflow.SecAggPlusWorkflow``; this module needs no Flower.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

#: Flower's modulus of the masked sums (its default; it must stay below 2**32)
MODULUS_RANGE = 2**32


def _is_number(value: object) -> bool:
    return not isinstance(value, bool) and isinstance(value, (int, float)) and math.isfinite(value)


@dataclass(frozen=True)
class SecAggConfig:
    """``[fl.secagg]``: ``enabled = true`` runs every train phase through SecAgg+ (Flower
    runtimes only). ``num_shares``: an integer > 2, or a fraction in (0, 1] of the round's
    selected clients (default 1.0: every client shares its keys with all the others);
    ``reconstruction_threshold``: an integer >= 2, or a fraction in (0, 1] of
    ``num_shares``: the shares needed to unmask, so a round survives dropouts while every
    remaining client keeps that many live neighbours."""

    enabled: bool = False
    num_shares: int | float = 1.0
    reconstruction_threshold: int | float = 0.5
    clipping_range: float = 8.0
    quantization_range: int = 2**22

    def __post_init__(self) -> None:
        if not isinstance(self.enabled, bool):
            raise ValueError(f"[fl.secagg] enabled must be true or false, got {self.enabled!r}")
        for name in ("num_shares", "reconstruction_threshold"):
            if not _is_number(getattr(self, name)):
                raise ValueError(f"[fl.secagg] {name} must be a number, got {getattr(self, name)!r}")
        shares, threshold = self.num_shares, self.reconstruction_threshold
        if isinstance(shares, int) and shares != 1 and shares <= 2 or isinstance(shares, float) and not 0 < shares <= 1:
            raise ValueError(f"[fl.secagg] num_shares must be an integer > 2 or a fraction in (0, 1] of the selected "
                             f"clients, got {shares!r} (e.g. 1.0: every client is everyone's neighbour)")
        if isinstance(threshold, int) and threshold != 1 and threshold < 2 or (
                isinstance(threshold, float) and not 0 < threshold <= 1):
            raise ValueError(f"[fl.secagg] reconstruction_threshold must be an integer >= 2 or a fraction in (0, 1] "
                             f"of num_shares, got {threshold!r} (e.g. 0.5)")
        if isinstance(shares, int) and shares > 2 and isinstance(threshold, int) and threshold >= shares:
            raise ValueError(f"[fl.secagg] reconstruction_threshold ({threshold}) must be below num_shares ({shares})")
        if not _is_number(self.clipping_range) or self.clipping_range <= 0:
            raise ValueError(f"[fl.secagg] clipping_range must be a number > 0, got {self.clipping_range!r} "
                             "(the largest |K_c / max_weight * update| value sent unclipped, e.g. 8.0)")
        object.__setattr__(self, "clipping_range", float(self.clipping_range))
        q = self.quantization_range
        if isinstance(q, bool) or not isinstance(q, int) or q < 2 or q & (q - 1) or q >= MODULUS_RANGE // 2:
            raise ValueError(f"[fl.secagg] quantization_range must be a power of two in [2, 2**30], got {q!r} "
                             "(e.g. 4194304 = 2**22; a power of two keeps the weights K_c / max_weight exact)")

    def workflow_arguments(self) -> dict[str, int | float]:
        """The keyword arguments of ``SecAggPlusWorkflow`` besides max_weight."""
        return {"num_shares": self.num_shares, "reconstruction_threshold": self.reconstruction_threshold,
                "clipping_range": self.clipping_range, "quantization_range": self.quantization_range,
                "modulus_range": MODULUS_RANGE}

    def check_clients(self, count: int) -> None:
        """Refuse a round whose masked sum could wrap around Flower's modulus: ``count``
        clients each add up to 2 * quantization_range (the value and its weight)."""
        if count * self.quantization_range >= MODULUS_RANGE:
            raise ValueError(f"[fl.secagg] quantization_range = {self.quantization_range} is too large for {count} "
                             f"clients a round: their sum would overflow SecAgg+'s 2**32 modulus; lower it to at most "
                             f"{1 << ((MODULUS_RANGE - 1) // count).bit_length() - 1}")


def max_weight(sizes: Sequence[int]) -> int:
    """The round's max_weight: the smallest power of two at least every K_c in ``sizes``."""
    return 1 << max(int(k) - 1 for k in sizes).bit_length()


def quantisation_bound(returned: Sequence[int], weight: int, clipping_range: float, quantization_range: int) -> float:
    """The most any value of SecAgg+'s unmasked mean can differ from the exact K_c-weighted
    mean of the same updates, where no client clipped: each of the n returned clients is
    off by less than one level 2C / Q in Σ (K_c / max_weight) Δ_c, which is then divided by
    Σ K_c / max_weight."""
    return len(returned) * 2.0 * clipping_range * weight / (quantization_range * sum(returned))
