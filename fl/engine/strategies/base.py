"""The selection strategy interface.

A strategy decides, a runtime delivers. Each round the server asks

1. ``select_candidates(round, clients, rng)``: clients to query for their values under the
   current global model (empty: no query phase this round);
2. the runtime delivers the value queries (with the fields ``query_options()`` names) and
   returns the candidates' values;
3. ``select_train(round, clients, rng, values)``: the clients to train this round;
4. the runtime delivers the train tasks; the server aggregates;
   ``observe_train(round, stats, num_scenes)`` tells the strategy what each client whose
   update was aggregated reported (its :class:`~fltp.fl.engine.local_update.TrainStats` and the
   scenes it trained on); by default that hands their mean training losses to
   ``observe(round, losses)``, so a strategy that needs only the loss overrides ``observe``.

``rng`` is built by the server from (seed, round, stream), so a strategy draws only from
it and keeps no RNG of its own; what else it remembers goes through
``state_dict()``/``load_state_dict()`` into the checkpoint.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from ..clients import ClientInfo
from ..sampling import inclusion_bound, num_to_select, sample_without_replacement

if TYPE_CHECKING:
    from ..local_update import TrainStats

#: the value kinds a query returns: target-agent NLL and AU (the paper's G_c), the mean
#: training loss L_reg + L_cls (Power-of-Choice) and the MC-dropout endpoint variance
#: (``epistemic``, computed only when the query asks for passes: see ``query_options``)
VALUE_KINDS = ("nll", "au", "loss", "epistemic")


class Strategy:
    """Base class: one round, one phase (no query), FLTP-style train selection left to
    subclasses. Subclasses set ``name`` and override what they need."""

    name: ClassVar[str] = ""
    #: which value a query must report for this strategy (one of VALUE_KINDS) or None
    value_kind: ClassVar[str | None] = None

    def __init__(self, f1: float = 0.1) -> None:
        if not 0.0 < f1 <= 1.0:
            raise ValueError(f"f1 must be in (0, 1], got {f1}")
        self.f1 = float(f1)

    def num_train(self, num_clients: int) -> int:
        return num_to_select(self.f1, num_clients)

    def select_candidates(self, round_num: int, clients: Sequence[ClientInfo], rng: np.random.Generator) -> list[str]:
        return []

    def query_options(self) -> dict[str, Any]:
        """Extra :class:`~fltp.fl.engine.messages.QueryTask` fields this strategy's queries need
        (e.g. ``{"mc_passes": 5}``); values that cost more than one forward pass are
        computed only when asked for. Default: none."""
        return {}

    def select_train(
        self,
        round_num: int,
        clients: Sequence[ClientInfo],
        rng: np.random.Generator,
        values: Mapping[str, float] | None = None,
    ) -> list[str]:
        raise NotImplementedError

    def select(
        self,
        round_num: int,
        clients: Sequence[ClientInfo],
        rng: np.random.Generator,
        values: Mapping[str, float] | None = None,
    ) -> list[str]:
        """One-call form of :meth:`select_train` for single-phase use."""
        return self.select_train(round_num, clients, rng, values)

    def observe(self, round_num: int, losses: Mapping[str, float]) -> None:
        """Training losses of the clients that returned this round (default: ignored)."""

    def observe_train(self, round_num: int, stats: Mapping[str, TrainStats], num_scenes: Mapping[str, int]) -> None:
        """What the clients whose updates were aggregated this round reported: their stats and
        the number of scenes each trained on. A separate hook, not more arguments to
        :meth:`observe`, so strategies written against ``observe(round, losses)`` keep working
        unchanged; the default passes the mean losses on to :meth:`observe`."""
        self.observe(round_num, {cid: s.loss for cid, s in stats.items()})

    def inclusion_bound(self, clients: Sequence[ClientInfo]) -> float | None:
        """An upper bound on any client's probability of being trained in a round where
        ``select_train`` gets no values, for the DP accountant's amplification by sampling;
        None where even then the selection looks at the clients' data (past losses). A
        strategy that reads values has it used only when they are privatised
        (``[fl.privacy] value_noise``). Default: None, so a strategy claims amplification
        only by stating its bound."""
        return None

    def candidate_inclusion_bound(self, clients: Sequence[ClientInfo]) -> float | None:
        """An upper bound on any client's probability of being queried or trained in a round
        where ``select_train`` picks from privatised values: what the accountant may claim
        for it, stated only where the candidates are drawn without looking at the clients'
        data and the trained clients follow from the values and the sizes K_c alone. Default:
        None, which refuses ``[fl.privacy] value_noise``."""
        return None

    def params(self) -> dict[str, Any]:
        """The constructor parameters (recorded in the manifest)."""
        return {"f1": self.f1}

    def state_dict(self) -> dict[str, Any]:
        return {}

    def load_state_dict(self, state: Mapping[str, Any]) -> None:
        if state:
            raise ValueError(f"strategy {self.name!r} keeps no state, got keys {sorted(state)}")

    def __repr__(self) -> str:
        args = ", ".join(f"{k}={v!r}" for k, v in self.params().items())
        return f"{type(self).__name__}({args})"


def size_proportional(clients: Sequence[ClientInfo], k: int, rng: np.random.Generator) -> list[str]:
    """``k`` client ids drawn without replacement with probabilities K_c / K (Algorithm 1)."""
    idx = sample_without_replacement([c.num_scenes for c in clients], k, rng)
    return [clients[i].client_id for i in idx]


def size_proportional_bound(clients: Sequence[ClientInfo], k: int) -> float:
    """A bound on the largest inclusion probability of :func:`size_proportional`'s ``k`` draws
    (:func:`~fltp.fl.engine.sampling.inclusion_bound` of the sizes K_c)."""
    return inclusion_bound([c.num_scenes for c in clients], k)


def candidates_by_size(round_num: int, clients: Sequence[ClientInfo], f2: float, rng: np.random.Generator) -> list[str]:
    """The value-query candidates of ALFLTP-style strategies: none in round 1 (the model has
    not been trained, its values would say nothing), then floor(f2 * C) drawn by size."""
    if round_num <= 1:
        return []
    return size_proportional(clients, num_to_select(f2, len(clients)), rng)
