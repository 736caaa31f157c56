"""Target-agent metrics, kept as sums and counts so they add up across batches and clients.

Displacement metrics follow HiVT's validation: the mode with the least final displacement
of the target agent gives minADE, minFDE and the miss rate (final error > 2 m); brier-minFDE
adds (1 - p)^2 for that mode's probability. The uncertainty metrics follow the paper's
G(S, w): for the target agent's best mode as trained (least L2 summed over the future), the
Laplace NLL and the aleatoric uncertainty (the mean Laplace scale), each averaged over the
valid steps and both coordinates, and the empirical coverage of that mode's central 50% and
90% Laplace intervals (a calibrated model covers 50% and 90% of the truth).

Steps where the target's future is padded are left out; a scene whose target has no valid
future step does not count. :class:`ForecastMetrics` has the same displacement metrics as
Argoverse 2 reports them (K = 6 and K = 1, over focal or all scored tracks).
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


def best_fde_errors(loc: Tensor, prob: Tensor, targets: Tensor, valid: Tensor) -> tuple[Tensor, Tensor, Tensor]:
    """(ADE, FDE, probability) [S] of each agent's mode with the least final displacement.

    ``loc`` [M, S, F, 2], ``prob`` [S, M] mode probabilities, ``targets`` [S, F, 2], ``valid``
    [S, F] with a valid step in every row; "final" is each agent's last valid step.
    """
    rows = torch.arange(loc.shape[1], device=loc.device)
    last = (valid * torch.arange(1, valid.shape[1] + 1, device=valid.device)).argmax(dim=1)
    err = torch.linalg.vector_norm(loc - targets, dim=-1)  # [M, S, F]
    fde_all = err[:, rows, last]  # [M, S]
    best = fde_all.argmin(dim=0)
    ade = (err[best, rows] * valid).sum(dim=1) / valid.sum(dim=1)
    return ade, fde_all[best, rows], prob[rows, best]


@dataclass
class _Sums:
    """Metric sums and counts that add up across batches and clients; ``compute`` gives the means."""

    sums: dict[str, float] = field(default_factory=dict)
    counts: dict[str, float] = field(default_factory=dict)

    def _add(self, name: str, total: Tensor | float, count: Tensor | float) -> None:
        self.sums[name] = self.sums.get(name, 0.0) + float(total)
        self.counts[name] = self.counts.get(name, 0.0) + float(count)

    def compute(self) -> dict[str, float]:
        """Means of every metric seen so far (NaN where nothing was counted)."""
        return {k: self.sums[k] / self.counts[k] if self.counts[k] else math.nan for k in self.sums}

    def state(self) -> dict[str, dict[str, float]]:
        return {"sums": dict(self.sums), "counts": dict(self.counts)}

    def merge(self, other: _Sums) -> _Sums:
        """Add another accumulator's sums and counts into this one (returns self)."""
        for k in other.sums:
            self._add(k, other.sums[k], other.counts[k])
        return self


@dataclass
class TargetMetrics(_Sums):
    """Accumulates target-agent metrics over batches; ``compute`` gives the means."""

    @torch.no_grad()
    def update(self, pred: Prediction, batch: SceneBatch) -> None:
        loc, scale, pi, targets, valid = _target_view(pred, batch)
        counted = valid.any(dim=1)  # [S]
        if not bool(counted.any()):
            return
        loc, scale, pi, targets, valid = loc[:, counted], scale[:, counted], pi[counted], targets[counted], valid[counted]
        scenes = torch.arange(loc.shape[1], device=loc.device)
        n = int(scenes.numel())
        ade, fde, prob = best_fde_errors(loc, F.softmax(pi, dim=-1), targets, valid)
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


def scored_rows(batch: SceneBatch) -> Tensor:
    """Global agent rows of every scene's scored tracks: AV2 scenes list them in
    ``meta["scored_agents"]`` (focal included); other scenes score their target agent."""
    rows = []
    for s, meta in enumerate(batch.metas):
        listed = meta.get("scored_agents")
        local = [int(r) for r in listed.split()] if listed is not None else [int(batch.agent_index[s] - batch.agent_ptr[s])]
        rows += [int(batch.agent_ptr[s]) + r for r in local]
    return torch.tensor(rows, dtype=torch.int64, device=batch.device)


@dataclass
class ForecastMetrics(_Sums):
    """Argoverse 2's forecasting metrics: minADE, minFDE and the miss rate (FDE > 2 m) at
    K = all modes (6) and K = 1 (the most likely mode), and brier-minFDE (minFDE plus
    (1 - p)^2 of that mode) at K = all, named ``min_ade_6``, ``min_fde_1`` and so on.

    As in AV2's evaluation the best of K modes is the one with the least final displacement,
    and minADE is that mode's ADE. ``agents="focal"`` scores each scene's target agent (the
    single-agent challenge), ``"scored"`` every scored track (:func:`scored_rows`); an agent
    without a valid future step is not counted.
    """

    agents: str = "focal"

    def __post_init__(self) -> None:
        if self.agents not in ("focal", "scored"):
            raise ValueError(f"ForecastMetrics: agents must be 'focal' or 'scored', got {self.agents!r}")

    @torch.no_grad()
    def update(self, pred: Prediction, batch: SceneBatch) -> None:
        rows = batch.agent_index if self.agents == "focal" else scored_rows(batch)
        valid = ~batch.padding_mask[rows, batch.historical_steps :]  # [A, F]
        rows, valid = rows[valid.any(dim=1)], valid[valid.any(dim=1)]
        if not rows.numel():
            return
        loc, targets = pred.loc[:, rows], batch.local_future_targets()[rows]  # [M, A, F, 2], [A, F, 2]
        prob = F.softmax(pred.pi[rows], dim=-1)  # [A, M]
        n, k = int(rows.numel()), int(loc.shape[0])
        ade, fde, p = best_fde_errors(loc, prob, targets, valid)
        top = prob.argmax(dim=1)
        ade1, fde1, _ = best_fde_errors(loc[top, torch.arange(n, device=loc.device)].unsqueeze(0),
                                         torch.ones(n, 1, device=loc.device), targets, valid)
        for kk, a, f in ((k, ade, fde), (1, ade1, fde1)):
            self._add(f"min_ade_{kk}", a.sum(), n)
            self._add(f"min_fde_{kk}", f.sum(), n)
            self._add(f"mr_{kk}", (f > MISS_THRESHOLD_M).sum(), n)
        self._add(f"brier_min_fde_{k}", (fde + (1.0 - p) ** 2).sum(), n)
