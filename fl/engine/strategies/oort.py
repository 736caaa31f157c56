"""Oort (Lai et al., "Oort: Efficient Federated Learning via Guided Participant Selection",
OSDI 2021): exploit the clients whose last update said they have most to teach, explore
the ones never trained.

No query phase: everything comes from the updates the server aggregated. A client c last
trained in round r_c has the statistical utility U_c = |B_c| * sqrt(mean loss^2), |B_c| the
scenes it trained on. HiVT's loss is a batch mean, so the mean of squared losses is over the
local update's batches (``TrainStats.loss_sq``); an older client that does not report it
counts with its mean loss squared (a lower bound). Ranked by

    U_c + sqrt(staleness_weight * ln(R) / r_c)        (R: the current round)

the bonus slowly lifts a client not trained for long (Oort's staleness term). The bonus is
in utility units, which are scenes times a loss: with tens of scenes per client it decides
only between near-equal utilities unless ``staleness_weight`` is raised accordingly.

Each round floor(f1 * C) clients train: floor((1 - epsilon) * k) of them from the trained
clients, the rest never-trained clients drawn size-proportionally (epsilon: ``exploration``,
decayed by ``exploration_decay`` per round down to ``exploration_min``; it is a function of
the round, so a resumed run continues with the same share). A group too small for its slots
gives them to the other. The trained clients are chosen as Oort does: among those whose
score is at least ``cutoff`` times the k-th highest, draws proportional to the score; with
``cutoff = 1`` simply the k highest (ties in pool order). Round 1 therefore is FLTP. Oort's
system utility (penalising slow clients) is not modelled: every client here has the same
deadline. Clients absent this round are ignored; what is known of them is kept.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from ..clients import ClientInfo
from ..sampling import sample_without_replacement
from .base import Strategy, size_proportional
from .registry import register

if TYPE_CHECKING:
    from ..local_update import TrainStats

# tolerance for floor((1 - epsilon) * k): (1 - 0.3) * 10 is 6.999999999999999 in floating point
_FLOOR_EPS = 1e-9


def statistical_utility(stats: TrainStats, num_scenes: int) -> float:
    """|B_c| * sqrt(mean squared loss); the mean loss squared where ``loss_sq`` is missing."""
    mean_sq = stats.loss_sq if math.isfinite(stats.loss_sq) else stats.loss**2
    return num_scenes * math.sqrt(mean_sq)


@register
class Oort(Strategy):
    name = "oort"

    def __init__(
        self,
        f1: float = 0.1,
        exploration: float = 0.2,
        exploration_decay: float = 1.0,
        exploration_min: float = 0.0,
        staleness_weight: float = 0.1,
        cutoff: float = 0.95,
    ) -> None:
        super().__init__(f1)
        if not 0.0 <= exploration <= 1.0:
            raise ValueError(f"exploration must be in [0, 1], got {exploration}")
        if not 0.0 < exploration_decay <= 1.0:
            raise ValueError(f"exploration_decay must be in (0, 1], got {exploration_decay}")
        if not 0.0 <= exploration_min <= exploration:
            raise ValueError(f"exploration_min must be in [0, exploration = {exploration}], got {exploration_min}")
        if staleness_weight < 0:
            raise ValueError(f"staleness_weight must be >= 0, got {staleness_weight}")
        if not 0.0 < cutoff <= 1.0:
            raise ValueError(f"cutoff must be in (0, 1], got {cutoff}")
        self.exploration = float(exploration)
        self.exploration_decay = float(exploration_decay)
        self.exploration_min = float(exploration_min)
        self.staleness_weight = float(staleness_weight)
        self.cutoff = float(cutoff)
        self.utilities: dict[str, float] = {}  # U_c at the client's last aggregated update
        self.last_round: dict[str, int] = {}  # r_c

    def params(self) -> dict[str, Any]:
        return {
            "f1": self.f1, "exploration": self.exploration, "exploration_decay": self.exploration_decay,
            "exploration_min": self.exploration_min, "staleness_weight": self.staleness_weight, "cutoff": self.cutoff,
        }

    def exploration_share(self, round_num: int) -> float:
        """epsilon of round ``round_num``: ``exploration`` decayed once per round after the first."""
        decayed = self.exploration * self.exploration_decay ** max(round_num - 1, 0)
        return max(decayed, self.exploration_min)

    def scores(self, round_num: int, clients: Sequence[ClientInfo]) -> dict[str, float]:
        """U_c plus the staleness bonus of every available client that has trained, in pool order."""
        log_r = math.log(max(round_num, 1))
        return {
            c.client_id: self.utilities[c.client_id]
            + math.sqrt(self.staleness_weight * log_r / max(self.last_round[c.client_id], 1))
            for c in clients
            if c.client_id in self.utilities
        }

    def select_train(
        self,
        round_num: int,
        clients: Sequence[ClientInfo],
        rng: np.random.Generator,
        values: Mapping[str, float] | None = None,
    ) -> list[str]:
        k = self.num_train(len(clients))
        scores = self.scores(round_num, clients)
        unexplored = [c for c in clients if c.client_id not in scores]
        exploit = min(math.floor((1.0 - self.exploration_share(round_num)) * k + _FLOOR_EPS), len(scores))
        explore = min(k - exploit, len(unexplored))
        exploit = min(k - explore, len(scores))
        return self._exploit(scores, exploit, rng) + size_proportional(unexplored, explore, rng)

    def _exploit(self, scores: Mapping[str, float], n: int, rng: np.random.Generator) -> list[str]:
        """``n`` of the scored clients: the top ``n`` (``cutoff = 1``), else draws proportional
        to the score among those within ``cutoff`` of the n-th score."""
        if n == 0:
            return []
        ids = list(scores)
        vals = np.array([scores[i] for i in ids], dtype=np.float64)
        order = np.argsort(-vals, kind="stable")
        if self.cutoff >= 1.0:
            return [ids[int(i)] for i in order[:n]]
        threshold = self.cutoff * vals[order[n - 1]]
        pool = [int(i) for i in order if vals[i] >= threshold]
        picked = sample_without_replacement(vals[pool], n, rng)
        return [ids[pool[j]] for j in picked]

    def observe_train(self, round_num: int, stats: Mapping[str, TrainStats], num_scenes: Mapping[str, int]) -> None:
        for cid, s in stats.items():
            utility = statistical_utility(s, num_scenes[cid])
            if math.isfinite(utility):
                self.utilities[cid] = utility
                self.last_round[cid] = int(round_num)

    def state_dict(self) -> dict[str, Any]:
        return {"utilities": dict(self.utilities), "last_round": dict(self.last_round)}

    def load_state_dict(self, state: Mapping[str, Any]) -> None:
        self.utilities = {str(k): float(v) for k, v in dict(state.get("utilities", {})).items()}
        self.last_round = {str(k): int(v) for k, v in dict(state.get("last_round", {})).items()}
        if self.utilities.keys() != self.last_round.keys():
            raise ValueError("oort state: 'utilities' and 'last_round' must name the same clients")
