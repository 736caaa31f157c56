"""Aggregation: the K_c-weighted average of the returned weights (Algorithm 1 line 8), and
the checks that keep a broken update out of it.

Weights travel as state dicts (name -> CPU tensor). :class:`WeightedMean` adds replies one
at a time, so the server never holds more than the running sum and one reply.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Iterable, Mapping

import torch
from torch import Tensor

from .types import StateDict


def state_bytes(weights: StateDict) -> int:
    """Bytes of a state dict's tensors (what one model transfer costs)."""
    return sum(t.numel() * t.element_size() for t in weights.values())


def learned_names(reference: StateDict) -> list[str]:
    """The tensors training changes: floating point and finite in the global model. The
    others (integer counters, constant masks of -inf) are what DP and compression leave to
    the server's own copy."""
    return [n for n, t in reference.items() if t.is_floating_point() and bool(torch.isfinite(t).all())]


def check_update(reference: StateDict, update: StateDict) -> str | None:
    """Why ``update`` cannot be aggregated with ``reference`` (missing or extra keys, a
    shape or dtype mismatch, NaN or infinite values), or None if it can. Infinities that the
    reference holds at the same places (masks kept as buffers) are allowed."""
    if not isinstance(update, Mapping):
        return f"shape: weights must be a mapping of tensors, got {type(update).__name__}"
    missing = [k for k in reference if k not in update]
    extra = [k for k in update if k not in reference]
    if missing or extra:
        return f"shape: keys differ (missing {missing[:3]}, unexpected {extra[:3]})"
    for name, ref in reference.items():
        got = update[name]
        if not isinstance(got, Tensor):
            return f"shape: {name!r} is {type(got).__name__}, not a tensor"
        if got.shape != ref.shape:
            return f"shape: {name!r} has shape {tuple(got.shape)}, expected {tuple(ref.shape)}"
        if got.dtype != ref.dtype:
            return f"shape: {name!r} has dtype {got.dtype}, expected {ref.dtype}"
        if got.is_floating_point():
            bad = ~torch.isfinite(got)
            # a buffer may hold infinities by design (an attention mask of -inf): those must
            # stay exactly where the reference has them
            if bool(bad.any()) and not bool((got[bad] == ref[bad]).all()):
                return f"nonfinite: {name!r} holds NaN or infinite values"
    return None


class WeightedMean:
    """Running sum of K_c * w_c over the replies added, divided by the sum of K_c.

    Floating-point tensors are averaged in float64 and cast back; other tensors (integer
    counters) are taken from the first reply.
    """

    def __init__(self) -> None:
        self._sum: OrderedDict[str, Tensor] = OrderedDict()
        self._dtypes: dict[str, torch.dtype] = {}
        self._total = 0.0
        self.count = 0

    def add(self, weights: StateDict, num_scenes: float) -> None:
        if num_scenes <= 0:
            raise ValueError(f"aggregation weight must be positive, got {num_scenes}")
        w = float(num_scenes)
        if self.count == 0:
            for name, t in weights.items():
                self._dtypes[name] = t.dtype
                t = t.detach().cpu()
                self._sum[name] = t.to(torch.float64) * w if t.is_floating_point() else t.clone()
        else:
            for name, t in weights.items():
                if self._sum[name].is_floating_point():
                    self._sum[name].add_(t.detach().cpu().to(torch.float64), alpha=w)
        self._total += w
        self.count += 1

    @property
    def total_weight(self) -> float:
        return self._total

    def result(self) -> OrderedDict[str, Tensor]:
        if self.count == 0:
            raise ValueError("no weights were added")
        return OrderedDict(
            (name, (s / self._total).to(self._dtypes[name]) if s.is_floating_point() else s.clone())
            for name, s in self._sum.items()
        )


def add_delta(reference: StateDict, delta: StateDict) -> OrderedDict[str, Tensor]:
    """``reference`` moved by ``delta`` (a mean update over some of its tensors, e.g. from
    secure aggregation), in float64 and cast back: FedAvg's result written as w + ΣK_c/K~ Δ_c.
    The tensors ``delta`` leaves out are the reference's, as clients do not train them."""
    return OrderedDict(
        (name, (t.to(torch.float64) + delta[name]).to(t.dtype) if name in delta else t.clone())
        for name, t in reference.items()
    )


def weighted_average(updates: Iterable[tuple[StateDict, float]]) -> OrderedDict[str, Tensor]:
    """sum_c K_c / K~ * w_c over (weights, K_c) pairs (Algorithm 1 line 8)."""
    mean = WeightedMean()
    for weights, k in updates:
        mean.add(weights, k)
    return mean.result()


def aggregation_weights(sizes: Mapping[str, float]) -> dict[str, float]:
    """K_c / K~ for each returned client."""
    total = float(sum(sizes.values()))
    if total <= 0:
        raise ValueError("aggregation needs a positive total size")
    return {c: float(k) / total for c, k in sizes.items()}
