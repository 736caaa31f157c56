"""HiVT's training loss: Laplace NLL of the best mode plus a soft-target cross entropy.

As in HiVT and the paper: per agent, the best of the F modes is the one with the smallest
L2 error summed over the valid future steps; the regression loss is the Laplace negative
log-likelihood of that mode, averaged over every valid (agent, step, coordinate); the
classification loss is the cross entropy between the predicted mode logits and the soft
target softmax(-L2 / valid steps) over modes, averaged over agents with any valid step.
Agents with no valid future step take part in neither.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import Tensor

from .outputs import Prediction
from .scene import SceneBatch

SCALE_EPS = 1e-6


@dataclass(frozen=True)
class LossTerms:
    reg: Tensor  # Laplace NLL of the best mode (L_reg)
    cls: Tensor  # soft-target cross entropy (L_cls)

    @property
    def total(self) -> Tensor:
        return self.reg + self.cls


def laplace_nll(loc: Tensor, scale: Tensor, target: Tensor) -> Tensor:
    """Elementwise Laplace negative log-likelihood. The scale is floored at ``SCALE_EPS`` in
    the forward pass only, so the gradient still reaches it (as HiVT's loss does)."""
    floored = scale + (scale.detach().clamp(min=SCALE_EPS) - scale.detach())
    return torch.log(2 * floored) + (target - loc).abs() / floored


def best_modes(loc: Tensor, targets: Tensor, valid: Tensor) -> tuple[Tensor, Tensor]:
    """Per agent, the mode with the least L2 error summed over valid steps: (best [N], l2 [F, N]).

    ``loc`` [F, N, T, 2], ``targets`` [N, T, 2], ``valid`` [N, T].
    """
    l2 = (torch.linalg.vector_norm(loc - targets, dim=-1) * valid).sum(dim=-1)  # [F, N]
    return l2.argmin(dim=0), l2


def hivt_loss(pred: Prediction, batch: SceneBatch) -> LossTerms:
    """L_reg and L_cls over every agent of the batch (HiVT's ``training_step``)."""
    targets = batch.local_future_targets()  # [N, F, 2]
    valid = ~batch.padding_mask[:, batch.historical_steps :]  # [N, F]
    valid_steps = valid.sum(dim=-1)
    has_future = valid_steps > 0
    best, l2 = best_modes(pred.loc, targets, valid)
    agents = torch.arange(pred.loc.shape[1], device=pred.loc.device)
    nll = laplace_nll(pred.loc[best, agents], pred.scale[best, agents], targets)  # [N, F, 2]
    step_mask = valid.unsqueeze(-1).expand_as(nll)
    reg = nll[step_mask].mean() if bool(step_mask.any()) else nll.sum() * 0.0
    if bool(has_future.any()):
        soft = F.softmax(-l2[:, has_future] / valid_steps[has_future], dim=0).t().detach()  # [M, F]
        cls = torch.sum(-soft * F.log_softmax(pred.pi[has_future], dim=-1), dim=-1).mean()
    else:
        cls = pred.pi.sum() * 0.0
    return LossTerms(reg=reg, cls=cls)
