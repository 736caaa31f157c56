"""Target-agent metrics, kept as sums and counts so they add up across batches and clients.

Displacement metrics follow HiVT's validation: the mode with the least final displacement
of the target agent gives minADE, minFDE and the miss rate (final error > 2 m); brier-minFDE
adds (1 - p)^2 for that mode's probability. The uncertainty metrics follow the paper's
G(S, w): for the target agent's best mode as trained (least L2 summed over the future), the
Laplace NLL and the aleatoric uncertainty (the mean Laplace scale), each averaged over the
valid steps and both coordinates, and the empirical coverage of that mode's central 50% and
90% Laplace intervals (a calibrated model covers 50% and 90% of the truth).

Steps where the target's future is padded are left out; a scene whose target has no valid
future step does not count.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import torch
import torch.nn.functional as F
from torch import Tensor

from .losses import best_modes, laplace_nll
from .outputs import Prediction
from .scene import SceneBatch

MISS_THRESHOLD_M = 2.0
# half-width of the central q interval of a Laplace(mu, b): b * ln(1 / (1 - q))
_COVERAGE_LEVELS = {"coverage_50": math.log(2.0), "coverage_90": math.log(10.0)}


@dataclass(frozen=True)
class TargetValues:
    """Per scene: the target agent's NLL and AU (the paper's G(S, w)), and whether it counts."""

    nll: Tensor  # [S]
    au: Tensor  # [S]
    valid: Tensor  # [S] bool: the target has at least one valid future step


def _target_view(pred: Prediction, batch: SceneBatch):
    idx = batch.agent_index
    loc, scale = pred.loc[:, idx], pred.scale[:, idx]  # [M, S, F, 2]
    targets = batch.local_future_targets()[idx]  # [S, F, 2]
    valid = ~batch.padding_mask[idx, batch.historical_steps :]  # [S, F]
    return loc, scale, pred.pi[idx], targets, valid


def _best_mode_values(loc: Tensor, scale: Tensor, targets: Tensor, valid: Tensor) -> tuple[Tensor, Tensor]:
    """(NLL, AU) [S] of each target's best mode, averaged over valid steps and coordinates."""
    best, _ = best_modes(loc, targets, valid)
    scenes = torch.arange(loc.shape[1], device=loc.device)
    b_loc, b_scale = loc[best, scenes], scale[best, scenes]  # [S, 30, 2]
    weight = valid.unsqueeze(-1).to(loc.dtype).expand_as(b_loc)
    denom = weight.sum(dim=(1, 2)).clamp(min=1.0)
    nll = (laplace_nll(b_loc, b_scale, targets) * weight).sum(dim=(1, 2)) / denom
    au = (b_scale * weight).sum(dim=(1, 2)) / denom
    return nll, au


def target_values(pred: Prediction, batch: SceneBatch) -> TargetValues:
    """The paper's G(S, w) for every scene of the batch."""
    loc, scale, _, targets, valid = _target_view(pred, batch)
    nll, au = _best_mode_values(loc, scale, targets, valid)
    return TargetValues(nll=nll, au=au, valid=valid.any(dim=1))


@dataclass
class TargetMetrics:
    """Accumulates target-agent metrics over batches; ``compute`` gives the means."""

    sums: dict[str, float] = field(default_factory=dict)
    counts: dict[str, float] = field(default_factory=dict)

    def _add(self, name: str, total: Tensor | float, count: Tensor | float) -> None:
        self.sums[name] = self.sums.get(name, 0.0) + float(total)
        self.counts[name] = self.counts.get(name, 0.0) + float(count)

    @torch.no_grad()
    def update(self, pred: Prediction, batch: SceneBatch) -> None:
        loc, scale, pi, targets, valid = _target_view(pred, batch)
        counted = valid.any(dim=1)  # [S]
        if not bool(counted.any()):
            return
        loc, scale, pi, targets, valid = loc[:, counted], scale[:, counted], pi[counted], targets[counted], valid[counted]
        scenes = torch.arange(loc.shape[1], device=loc.device)
        n = int(scenes.numel())
        # final = last valid step of each target
        last = (valid * torch.arange(1, valid.shape[1] + 1, device=valid.device)).argmax(dim=1)
        err = torch.linalg.vector_norm(loc - targets, dim=-1)  # [F, S, 30]
        fde_all = err[:, scenes, last]  # [F, S]
        best_fde_mode = fde_all.argmin(dim=0)
        fde = fde_all[best_fde_mode, scenes]
        ade = (err[best_fde_mode, scenes] * valid).sum(dim=1) / valid.sum(dim=1)
        prob = F.softmax(pi, dim=-1)[scenes, best_fde_mode]
        self._add("min_ade", ade.sum(), n)
        self._add("min_fde", fde.sum(), n)
        self._add("mr", (fde > MISS_THRESHOLD_M).sum(), n)
        self._add("brier_min_fde", (fde + (1.0 - prob) ** 2).sum(), n)

        nll, au = _best_mode_values(loc, scale, targets, valid)
        self._add("nll", nll.sum(), n)
        self._add("au", au.sum(), n)
        best, _ = best_modes(loc, targets, valid)
        b_err = (loc[best, scenes] - targets).abs()  # [S, 30, 2]
        b_scale = scale[best, scenes]
        elems = valid.unsqueeze(-1).expand_as(b_err)
        for name, factor in _COVERAGE_LEVELS.items():
            inside = (b_err <= b_scale * factor) & elems
            self._add(name, inside.sum(), elems.sum())

    def compute(self) -> dict[str, float]:
        """Means of every metric seen so far (NaN where nothing was counted)."""
        return {k: self.sums[k] / self.counts[k] if self.counts[k] else math.nan for k in self.sums}

    def state(self) -> dict[str, dict[str, float]]:
        return {"sums": dict(self.sums), "counts": dict(self.counts)}

    def merge(self, other: TargetMetrics) -> TargetMetrics:
        """Add another accumulator's sums and counts into this one (returns self)."""
        for k in other.sums:
            self._add(k, other.sums[k], other.counts[k])
        return self
