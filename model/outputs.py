"""What HiVT predicts, in one small type shared by the model, the losses and the metrics."""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import Tensor

from .scene import SceneBatch


@dataclass(frozen=True, eq=False)
class Prediction:
    """F modes of a Laplace mixture per agent, in each agent's own frame (origin at its current
    position, heading along +x), as the official HiVT outputs them."""

    loc: Tensor  # [F, N, Tf, 2] Laplace locations: F modes, Tf future steps
    scale: Tensor  # [F, N, Tf, 2] Laplace scales b > 0: the aleatoric uncertainty
    pi: Tensor  # [N, F] mode logits

    @property
    def num_modes(self) -> int:
        return int(self.loc.shape[0])

    def in_av_frame(self, batch: SceneBatch) -> Tensor:
        """[F, N, Tf, 2] predicted positions in the scene's AV frame, for plots and maps."""
        rot = batch.agent_rotations()  # v_local = v_av @ R, so v_av = v_local @ R^T
        current = batch.positions[:, batch.historical_steps - 1]
        return torch.einsum("fnti,nji->fntj", self.loc, rot) + current[None, :, None, :]
