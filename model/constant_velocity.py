"""The constant-velocity baseline: what a model must beat before it has learned anything.

Each agent's velocity over its last observed 0.5 s is extrapolated along six speed profiles
(constant accelerations from hard braking to mild acceleration, the speed never going below
zero), so that minADE, minFDE and the miss rate compare fairly with HiVT's six modes. The
result is a :class:`~fltp.model.outputs.Prediction` in each agent's own frame, scored by the
same metric code as the model. An agent that stands still extrapolates along its heading
(``rotate_angles``), so a vehicle waiting at a red light can pull away in the accelerating
modes.

The Laplace scales grow with the horizon at a fixed rate and the modes are equally likely:
the baseline has no notion of uncertainty, so its NLL, AU and coverage mean little; compare
it on the displacement metrics.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Final

import torch
from torch import Tensor, nn

from .outputs import Prediction
from .scene import STEP_SECONDS, SceneBatch

#: accelerations of the six modes (m/s^2): braking to a stop ... pulling away
ACCELERATIONS: Final[tuple[float, ...]] = (-4.0, -2.0, -0.75, 0.0, 0.75, 2.0)
#: steps the velocity is measured over (0.5 s at 10 Hz)
VELOCITY_STEPS: Final = 5
#: below this speed (m/s) the direction of travel is the agent's heading
STANDING_SPEED: Final = 0.5
#: Laplace scale at the first future step and its growth per second (m, m/s)
SCALE_BASE: Final = 0.2
SCALE_GROWTH: Final = 1.0


def observed_velocity(batch: SceneBatch, steps: int = VELOCITY_STEPS) -> Tensor:
    """[N, 2] each agent's mean velocity (AV frame, m/s) over its last ``steps`` observed
    steps before the current one; a shorter span where its track is shorter, zero where the
    agent has fewer than two observed steps ending at the current step."""
    current = batch.historical_steps - 1
    seen = ~batch.padding_mask[:, : current + 1]  # [N, H]
    velocity = torch.zeros(batch.num_agents, 2, dtype=batch.positions.dtype, device=batch.device)
    found = torch.zeros(batch.num_agents, dtype=torch.bool, device=batch.device)
    for span in range(min(steps, current), 0, -1):  # the longest span whose both ends were observed
        ok = seen[:, current] & seen[:, current - span] & ~found
        delta = batch.positions[:, current] - batch.positions[:, current - span]
        velocity = torch.where(ok.unsqueeze(-1), delta / (span * STEP_SECONDS), velocity)
        found |= ok
    return velocity


def constant_velocity_prediction(
    batch: SceneBatch, accelerations: Sequence[float] = ACCELERATIONS
) -> Prediction:
    """The baseline's modes for every agent of ``batch``, in each agent's own frame."""
    local = torch.bmm(observed_velocity(batch).unsqueeze(1), batch.agent_rotations()).squeeze(1)  # [N, 2]
    speed = torch.linalg.vector_norm(local, dim=-1)  # [N]
    heading = torch.tensor([1.0, 0.0], dtype=local.dtype, device=local.device).expand_as(local)
    direction = torch.where((speed > STANDING_SPEED).unsqueeze(-1), local / speed.clamp(min=1e-6).unsqueeze(-1), heading)
    t = torch.arange(1, batch.future_steps + 1, dtype=local.dtype, device=local.device) * STEP_SECONDS  # [Tf]
    acc = torch.tensor(list(accelerations), dtype=local.dtype, device=local.device)  # [F]
    # travelled distance under constant acceleration, frozen once the speed reaches zero
    braking = (acc < 0)[:, None]
    stop = torch.where(braking, speed[None, :] / (-acc[:, None]).clamp(min=1e-6), torch.tensor(float("inf")))  # [F, N]
    tt = torch.minimum(t[None, None, :], stop[..., None])  # [F, N, Tf]
    dist = speed[None, :, None] * tt + 0.5 * acc[:, None, None] * tt**2
    return fixed_prediction(dist.clamp(min=0.0).unsqueeze(-1) * direction[None, :, None, :])  # [F, N, Tf, 2]


def fixed_prediction(loc: Tensor) -> Prediction:
    """The modes ``loc`` [F, N, Tf, 2] of a predictor without uncertainty as a Prediction:
    Laplace scales growing with the horizon at a fixed rate, every mode equally likely."""
    t = torch.arange(1, loc.shape[2] + 1, dtype=loc.dtype, device=loc.device) * STEP_SECONDS  # [Tf]
    scale = (SCALE_BASE + SCALE_GROWTH * t).view(1, 1, -1, 1).expand_as(loc).contiguous()
    pi = torch.zeros(loc.shape[1], loc.shape[0], dtype=loc.dtype, device=loc.device)
    return Prediction(loc=loc, scale=scale, pi=pi)


class ConstantVelocity(nn.Module):
    """The baseline as a parameter-free module, so every evaluation path that takes a model
    (``fltp.fl.engine.local_update.evaluate``, the metrics, the plots) takes it too."""

    def __init__(self, accelerations: Sequence[float] = ACCELERATIONS) -> None:
        super().__init__()
        self.accelerations = tuple(float(a) for a in accelerations)

    def forward(self, batch: SceneBatch) -> Prediction:
        return constant_velocity_prediction(batch, self.accelerations)
