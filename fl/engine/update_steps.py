"""A round's update path, from the clients' train replies to the new global model.

Each reply's weights are decoded (``[fl] compression``) and checked by the server; every
:class:`UpdateStep` then transforms them in turn (DP clips them); an :class:`Aggregator`
takes them with their weights K_c (the K_c-weighted mean,
:class:`~fltp.fl.engine.aggregation.WeightedMean`); and every step transforms the aggregate
in turn (DP noises it and records the round with its accountant). A secure sum (SecAgg+)
stands in for the per-client part and the aggregator at once: the runtime hands back only
the aggregate. A robust mean is another aggregator, a server optimiser another step on the
aggregate; neither needs a branch in the server loop.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Protocol

from .types import StateDict


@dataclass(frozen=True)
class RoundInfo:
    """What a step may need to know of the round it works in."""

    round: int
    #: the learned parameters (floating point and trainable): what updates move
    names: Sequence[str]
    #: the sampling rate the privacy accountant may claim for the round
    sample_rate: float = 1.0
    #: whether the selection read privatised values this round
    values_noised: bool = False


class UpdateStep(Protocol):
    """One stage of the update path; it keeps whatever it learns within a round."""

    def begin(self, info: RoundInfo) -> None:
        """A round starts (called every round, whether or not an update comes)."""

    def update(self, reference: StateDict, weights: StateDict) -> StateDict:
        """One client's weights, before they are aggregated (``reference``: the global model)."""

    def aggregate(self, reference: StateDict, weights: StateDict, shares: Sequence[float]) -> tuple[StateDict, dict[str, Any]]:
        """The aggregate and the ``rounds.csv`` entries of this step (``shares``: each
        aggregated client's weight in it)."""

    def released_nothing(self) -> dict[str, Any]:
        """The ``rounds.csv`` entries of a round that produced no aggregate."""


class Aggregator(Protocol):
    """Takes a round's client weights with their K_c and makes one model of them."""

    count: int

    @property
    def total_weight(self) -> float: ...

    def add(self, weights: StateDict, num_scenes: float) -> None: ...

    def result(self) -> StateDict: ...
