"""The aggregators a round can use (``[fl] aggregation``): the K_c-weighted mean and the
robust rules, the coordinate-wise median, the trimmed mean, Krum and Multi-Krum.

The robust rules are Flower's (``FedMedian``, ``FedTrimmedAvg``, ``Krum``): the median and
the trimmed mean take every client alike (not by K_c), Krum keeps the update with the least
sum of squared distances to its n - f - 2 nearest, Multi-Krum averages the m best by K_c.
They apply to the floating-point tensors; a tensor that is not (an integer counter) is the
first reply's, as in the mean. The robust ones hold every reply of the round, which a
robust rule needs.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Mapping
from typing import Any

import torch
from fltp.model import did_you_mean
from torch import Tensor

from .aggregation import WeightedMean
from .types import StateDict
from .update_steps import Aggregator

AGGREGATIONS = ("mean", "median", "trimmed_mean", "krum", "multi_krum")
#: each aggregation's parameters and their defaults ([fl.aggregation_params])
AGGREGATION_PARAMS: dict[str, dict[str, Any]] = {
    "mean": {}, "median": {}, "trimmed_mean": {"trim": 0.2}, "krum": {"f": 1}, "multi_krum": {"f": 1, "m": 2},
}


class _Collecting:
    """Holds a round's replies for a rule that needs all of them at once."""

    def __init__(self) -> None:
        self.replies: list[tuple[StateDict, float]] = []

    @property
    def count(self) -> int:
        return len(self.replies)

    @property
    def total_weight(self) -> float:
        return float(sum(k for _, k in self.replies))

    def add(self, weights: StateDict, num_scenes: float) -> None:
        if num_scenes <= 0:
            raise ValueError(f"aggregation weight must be positive, got {num_scenes}")
        self.replies.append((OrderedDict((n, t.detach().cpu()) for n, t in weights.items()), float(num_scenes)))

    def result(self) -> OrderedDict[str, Tensor]:
        if not self.replies:
            raise ValueError("no weights were added")
        first = self.replies[0][0]
        out: OrderedDict[str, Tensor] = OrderedDict()
        for name, tensor in first.items():
            if tensor.is_floating_point():
                stacked = torch.stack([w[name].to(torch.float64) for w, _ in self.replies])
                out[name] = self.combine(stacked).to(tensor.dtype)
            else:
                out[name] = tensor.clone()
        return out

    def combine(self, stacked: Tensor) -> Tensor:
        raise NotImplementedError


class Median(_Collecting):
    """The coordinate-wise median (of an even count, the mean of the two middle values)."""

    def combine(self, stacked: Tensor) -> Tensor:
        ordered = stacked.sort(dim=0).values
        n = ordered.shape[0]
        return (ordered[(n - 1) // 2] + ordered[n // 2]) / 2


class TrimmedMean(_Collecting):
    """The coordinate-wise mean after cutting floor(trim * n) values from each end."""

    def __init__(self, trim: float = 0.2) -> None:
        super().__init__()
        self.trim = trim

    def combine(self, stacked: Tensor) -> Tensor:
        n = stacked.shape[0]
        cut = int(self.trim * n)
        return stacked.sort(dim=0).values[cut: n - cut].mean(dim=0)


class Krum(_Collecting):
    """Krum (``m = 0``: the one update closest to its n - f - 2 nearest) or Multi-Krum (the
    K_c-weighted mean of the ``m`` best scored)."""

    def __init__(self, f: int = 1, m: int = 0) -> None:
        super().__init__()
        self.f = f
        self.m = m

    def scores(self) -> Tensor:
        """Each reply's sum of squared distances to its n - f - 2 nearest others (at least 1)."""
        flat = torch.stack([torch.cat([t.reshape(-1).to(torch.float64) for t in w.values() if t.is_floating_point()])
                            for w, _ in self.replies])
        squares = (flat * flat).sum(dim=1)
        distances = (squares[:, None] + squares[None, :] - 2.0 * flat @ flat.T).clamp_min(0.0)
        distances.fill_diagonal_(0.0)
        nearest = max(1, len(self.replies) - self.f - 2)
        return distances.sort(dim=1).values[:, 1: nearest + 1].sum(dim=1)

    def result(self) -> OrderedDict[str, Tensor]:
        if not self.replies:
            raise ValueError("no weights were added")
        scores = self.scores()
        if self.m <= 0:
            return OrderedDict((n, t.clone()) for n, t in self.replies[int(scores.argmin())][0].items())
        mean = WeightedMean()
        for i in scores.argsort()[: self.m].tolist():
            mean.add(*self.replies[i])
        return mean.result()


def check_aggregation(name: str, params: Mapping[str, Any]) -> dict[str, Any]:
    """``[fl] aggregation`` and its parameters, completed with the defaults; one line naming
    the key where they are wrong."""
    if name not in AGGREGATIONS:
        raise ValueError(f"[fl] aggregation {name!r} is not one of {', '.join(AGGREGATIONS)}"
                         f"{did_you_mean(str(name), AGGREGATIONS)}")
    accepted = AGGREGATION_PARAMS[name]
    for key in params:
        if key not in accepted:
            valid = ", ".join(accepted) or "none"
            raise ValueError(f"[fl.aggregation_params] {key!r} is not a parameter of {name}"
                             f"{did_you_mean(key, accepted)} (valid: {valid})")
    out = {**accepted, **params}
    if "trim" in out and not (isinstance(out["trim"], (int, float)) and 0.0 <= out["trim"] < 0.5):
        raise ValueError(f"[fl.aggregation_params] trim must be in [0, 0.5) (the share cut from each end), "
                         f"got {out['trim']!r}")
    for key in ("f", "m"):
        if key in out and (isinstance(out[key], bool) or not isinstance(out[key], int) or out[key] < (0 if key == "f" else 1)):
            raise ValueError(f"[fl.aggregation_params] {key} must be a whole number >= {0 if key == 'f' else 1}, "
                             f"got {out[key]!r}")
    return out


_BUILDERS: dict[str, Callable[..., Aggregator]] = {
    "mean": WeightedMean, "median": Median, "trimmed_mean": TrimmedMean, "krum": Krum,
    "multi_krum": Krum,
}


def build_aggregator(name: str, params: Mapping[str, Any]) -> Aggregator:
    """A fresh aggregator for one round."""
    return _BUILDERS[name](**check_aggregation(name, params))


def check_round_size(name: str, params: Mapping[str, Any], replies: int) -> str | None:
    """Why ``replies`` updates are too few for the rule (Krum needs n > 2f + 2, Multi-Krum
    m <= n), or None."""
    out = check_aggregation(name, params)
    if name in ("krum", "multi_krum") and replies <= 2 * out["f"] + 2:
        return (f"[fl.aggregation_params] f = {out['f']} is too large for a round of {replies} updates "
                f"(Krum needs more than 2f + 2 = {2 * out['f'] + 2}); lower f or train more clients a round")
    if name == "multi_krum" and out["m"] > replies:
        return f"[fl.aggregation_params] m = {out['m']} is more than the round's {replies} updates; lower m"
    return None
