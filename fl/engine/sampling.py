"""Size-proportional sampling without replacement (FLTP, Algorithm 1 line 3).

Clients are drawn one after another with probability proportional to their data volume
K_c among those not yet drawn (the weights are renormalised after every draw). The paper's
worked example: C = 3, f1 = 2/3 (two draws), K = (1, 2, 7) gives client 1 the inclusion
probability 0.1 + 0.2 * 0.1 / 0.8 + 0.7 * 0.1 / 0.3; :func:`inclusion_probabilities`
computes such probabilities exactly.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

# tolerance for floor(f * C): 0.29 * 100 is 28.999999999999996 in floating point
_FLOOR_EPS = 1e-9


def num_to_select(fraction: float, num_clients: int, at_least_one: bool = True) -> int:
    """floor(fraction * C), at least 1 when any client is there (so that a small fleet still
    trains), at most C."""
    if num_clients <= 0:
        return 0
    k = int(math.floor(fraction * num_clients + _FLOOR_EPS))
    if at_least_one:
        k = max(k, 1)
    return min(k, num_clients)


def sample_without_replacement(weights: Sequence[float], k: int, rng: np.random.Generator) -> list[int]:
    """Indices of ``k`` successive draws, each with probability ``weights[i]`` over the sum of
    the weights not yet drawn. Zero-weight items are drawn only once the others are exhausted
    (then uniformly)."""
    w = np.asarray(weights, dtype=np.float64).copy()
    if w.ndim != 1:
        raise ValueError(f"weights must be one-dimensional, got shape {w.shape}")
    if (w < 0).any() or not np.isfinite(w).all():
        raise ValueError("weights must be finite and non-negative")
    n = len(w)
    if not 0 <= k <= n:
        raise ValueError(f"cannot draw {k} of {n} items without replacement")
    chosen: list[int] = []
    alive = np.ones(n, dtype=bool)
    for _ in range(k):
        p = np.where(alive, w, 0.0)
        if p.sum() <= 0.0:  # only zero weights left: uniform among the rest
            p = alive.astype(np.float64)
        cdf = np.cumsum(p)
        u = rng.random() * cdf[-1]
        idx = int(np.searchsorted(cdf, u, side="right"))
        idx = min(idx, n - 1)
        while not alive[idx] or p[idx] == 0.0:  # guard against u landing on a zero-width edge
            idx = (idx - 1) % n
        chosen.append(idx)
        alive[idx] = False
    return chosen


def inclusion_probabilities(weights: Sequence[float], k: int) -> np.ndarray:
    """Exact probability that each item is among ``k`` successive draws of
    :func:`sample_without_replacement` (positive weights). Enumerates subsets, so it is meant
    for small populations (tests, documentation): O(2^n * n), n <= 20."""
    w = np.asarray(weights, dtype=np.float64)
    n = len(w)
    if n > 20:
        raise ValueError("inclusion_probabilities enumerates subsets; use at most 20 items")
    if (w <= 0).any():
        raise ValueError("inclusion_probabilities needs positive weights")
    total = w.sum()
    # prob[mask]: probability that the first popcount(mask) draws are exactly the set mask
    prob = np.zeros(1 << n)
    prob[0] = 1.0
    mass = np.zeros(1 << n)
    for mask in range(1, 1 << n):
        low = mask & -mask
        mass[mask] = mass[mask ^ low] + w[low.bit_length() - 1]
    result = np.zeros(n)
    for mask in range(1 << n):
        size = bin(mask).count("1")
        if prob[mask] == 0.0 or size >= k:
            if size == k:
                for i in range(n):
                    if mask >> i & 1:
                        result[i] += prob[mask]
            continue
        rest = total - mass[mask]
        for i in range(n):
            if not mask >> i & 1:
                prob[mask | 1 << i] += prob[mask] * w[i] / rest
    return result


def inclusion_bound(weights: Sequence[float], k: int) -> float:
    """An upper bound on the largest inclusion probability among ``k`` draws of
    :func:`sample_without_replacement` (positive weights), for any population size.

    Draw j picks item i with probability w_i over the weight not yet drawn, which is at
    least W minus the j - 1 largest other weights; summing over the k draws bounds i's
    inclusion probability. The bound grows with w_i and is largest for the heaviest item
    (whose "others" are the lightest), so that item's bound is the maximum.
    """
    w = np.sort(np.asarray(weights, dtype=np.float64))[::-1]
    if (w <= 0).any() or not np.isfinite(w).all():
        raise ValueError("inclusion_bound needs finite positive weights")
    if not 0 <= k <= len(w):
        raise ValueError(f"cannot draw {k} of {len(w)} items without replacement")
    if k == len(w):
        return 1.0
    drawn_before = np.concatenate([[0.0], np.cumsum(w[1:k])])  # the j - 1 largest others, j = 1..k
    return float(min(1.0, (w[0] / (w.sum() - drawn_before)).sum()))
