"""The study's statistics: intervals over seeds, paired comparisons, multiplicity, fairness.

Intervals and tests come from scipy (``stats.t``, ``stats.bootstrap``, ``stats.wilcoxon``);
Holm's step-down adjustment, which scipy does not provide, is the few lines below, and so is
the minimum detectable effect of a paired comparison (the paired-t power approximation).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy import stats

CONFIDENCE = 0.95
#: the level of every test and claim of a study (before Holm)
ALPHA = 0.05
BOOTSTRAP_RESAMPLES = 4999


@dataclass(frozen=True)
class Interval:
    mean: float
    low: float
    high: float
    n: int


def _finite(values: Sequence[float]) -> np.ndarray:
    x = np.asarray(values, dtype=float)
    return x[np.isfinite(x)]


def t_interval(values: Sequence[float], confidence: float = CONFIDENCE) -> Interval:
    """Mean and Student-t interval over seeds (NaN bounds below two values)."""
    x = _finite(values)
    if x.size == 0:
        return Interval(math.nan, math.nan, math.nan, 0)
    mean = float(x.mean())
    if x.size < 2:
        return Interval(mean, math.nan, math.nan, 1)
    sem = float(stats.sem(x))
    if sem == 0.0:
        return Interval(mean, mean, mean, int(x.size))
    low, high = stats.t.interval(confidence, x.size - 1, loc=mean, scale=sem)
    return Interval(mean, float(low), float(high), int(x.size))


def bootstrap_interval(values: Sequence[float], seed: int = 0, confidence: float = CONFIDENCE,
                       resamples: int = BOOTSTRAP_RESAMPLES) -> Interval:
    """Mean and percentile-bootstrap interval of the mean (seeded: reruns agree). With a few
    seeds this interval is too narrow; the t-interval beside it is the conservative one."""
    x = _finite(values)
    if x.size == 0:
        return Interval(math.nan, math.nan, math.nan, 0)
    mean = float(x.mean())
    if x.size < 2 or float(np.ptp(x)) == 0.0:
        return Interval(mean, mean if x.size > 1 else math.nan, mean if x.size > 1 else math.nan, int(x.size))
    res = stats.bootstrap((x,), np.mean, confidence_level=confidence, n_resamples=resamples, method="percentile",
                          rng=np.random.default_rng(seed))
    return Interval(mean, float(res.confidence_interval.low), float(res.confidence_interval.high), int(x.size))


def wilcoxon_p(differences: Sequence[float]) -> float:
    """Two-sided Wilcoxon signed-rank p-value of paired differences (1 when all are zero,
    NaN below two pairs)."""
    d = _finite(differences)
    if d.size < 2:
        return math.nan
    if np.all(d == 0):
        return 1.0
    return float(stats.wilcoxon(d, alternative="two-sided").pvalue)


def smallest_wilcoxon_p(n: int) -> float:
    """The smallest two-sided p-value the exact signed-rank test can give with ``n`` pairs
    (all differences of one sign): 2 / 2^n. With 5 pairs it is 0.0625, so no 5-seed
    comparison can reach p < 0.05 on its own."""
    return min(1.0, 2.0 / 2.0**n) if n > 0 else math.nan


def minimum_detectable_effect(differences: Sequence[float], alpha: float, power: float = 0.8) -> float:
    """The smallest true mean difference a two-sided paired test at level ``alpha`` detects
    with probability ``power``, from the observed spread s_d of the n paired differences:
    (t_{1-alpha/2, n-1} + t_{power, n-1}) * s_d / sqrt(n), the standard paired-t
    approximation (it ignores the chance of rejecting on the wrong side and treats s_d as
    the true spread; at n = 10 the exact noncentral-t power is 0.799). It says how large
    an effect a "no difference" could have hidden. The signed-rank test the study reports
    needs somewhat more (its efficiency relative to t is 0.955 for normal differences, at
    least 0.864 for any) and cannot reject at all below 6 pairs. NaN below 2 pairs or when
    every difference is the same: then the spread, and so the power, is not estimable."""
    d = _finite(differences)
    if d.size < 2:
        return math.nan
    if float(np.ptp(d)) == 0.0:
        return math.nan
    spread = float(d.std(ddof=1))
    dof = d.size - 1
    return float((stats.t.ppf(1.0 - alpha / 2.0, dof) + stats.t.ppf(power, dof)) * spread / math.sqrt(d.size))


def holm(pvalues: Sequence[float]) -> list[float]:
    """Holm's step-down adjusted p-values (NaN stays NaN and is not counted)."""
    p = np.asarray(pvalues, dtype=float)
    out = np.full(p.shape, math.nan)
    idx = np.flatnonzero(np.isfinite(p))
    m = idx.size
    running = 0.0
    for rank, i in enumerate(idx[np.argsort(p[idx], kind="stable")]):
        running = max(running, min(1.0, (m - rank) * p[i]))
        out[i] = running
    return out.tolist()


def gini(counts: Sequence[float]) -> float:
    """Gini coefficient of non-negative counts (0: everyone equally often, toward 1: a few
    clients take every turn); NaN for an empty or all-zero list."""
    x = np.sort(np.asarray(counts, dtype=float))
    if x.size == 0 or x.sum() == 0:
        return math.nan
    n = x.size
    return float((2 * np.arange(1, n + 1) - n - 1).dot(x) / (n * x.sum()))


def spearman(a: Sequence[float], b: Sequence[float]) -> float:
    """Spearman's rank correlation (NaN where either side is constant or too short)."""
    x, y = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    keep = np.isfinite(x) & np.isfinite(y)
    x, y = x[keep], y[keep]
    if x.size < 3 or np.ptp(x) == 0 or np.ptp(y) == 0:
        return math.nan
    return float(stats.spearmanr(x, y).statistic)
