"""HiVT's MLP decoder: per mode, a Laplace location and scale for every future step, and the
mode's logit (the official ``MLPDecoder`` with ``uncertain=True``).

The first layers of ``aggr_embed`` and ``pi`` read ``[global | local]`` and ``[local | global]``;
the local half is the same for every mode, so it is projected once per agent and broadcast.
"""

from __future__ import annotations

import torch.nn.functional as F
from torch import Tensor, nn

from .embedding import init_weights


class MLPDecoder(nn.Module):
    def __init__(
        self, local_channels: int, global_channels: int, future_steps: int, num_modes: int, min_scale: float = 1e-3
    ) -> None:
        super().__init__()
        self.input_size = global_channels
        self.hidden_size = local_channels
        self.future_steps = future_steps
        self.num_modes = num_modes
        self.min_scale = min_scale

        self.aggr_embed = nn.Sequential(
            nn.Linear(self.input_size + self.hidden_size, self.hidden_size),
            nn.LayerNorm(self.hidden_size),
            nn.ReLU(inplace=True),
        )
        self.loc = nn.Sequential(
            nn.Linear(self.hidden_size, self.hidden_size),
            nn.LayerNorm(self.hidden_size),
            nn.ReLU(inplace=True),
            nn.Linear(self.hidden_size, self.future_steps * 2),
        )
        self.scale = nn.Sequential(
            nn.Linear(self.hidden_size, self.hidden_size),
            nn.LayerNorm(self.hidden_size),
            nn.ReLU(inplace=True),
            nn.Linear(self.hidden_size, self.future_steps * 2),
        )
        self.pi = nn.Sequential(
            nn.Linear(self.hidden_size + self.input_size, self.hidden_size),
            nn.LayerNorm(self.hidden_size),
            nn.ReLU(inplace=True),
            nn.Linear(self.hidden_size, self.hidden_size),
            nn.LayerNorm(self.hidden_size),
            nn.ReLU(inplace=True),
            nn.Linear(self.hidden_size, 1),
        )
        self.apply(init_weights)

    def forward(self, local_embed: Tensor, global_embed: Tensor) -> tuple[Tensor, Tensor, Tensor]:
        """local_embed [N, D], global_embed [F, N, D] -> loc [F, N, Tf, 2], scale [F, N, Tf, 2],
        pi [N, F]."""
        f, n, _ = global_embed.shape
        hl, hg = self.hidden_size, self.input_size

        lin = self.pi[0]  # reads [local | global]
        pi_local = F.linear(local_embed, lin.weight[:, :hl], lin.bias)  # [N, D]
        pi_hidden = pi_local + F.linear(global_embed, lin.weight[:, hl:])  # [F, N, D]
        pi = self.pi[1:](pi_hidden).squeeze(-1).t()  # [N, F]

        lin = self.aggr_embed[0]  # reads [global | local]
        out_local = F.linear(local_embed, lin.weight[:, hg:], lin.bias)
        out = self.aggr_embed[1:](F.linear(global_embed, lin.weight[:, :hg]) + out_local)  # [F, N, D]
        loc = self.loc(out).view(f, n, self.future_steps, 2)
        scale = F.elu(self.scale(out), alpha=1.0).view(f, n, self.future_steps, 2) + 1.0
        scale = scale + self.min_scale
        return loc, scale, pi
