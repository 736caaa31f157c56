"""HiVT's global interactor: attention among the agents of each scene at the current step.

As in the official ``GlobalInteractor``, the edges are every ordered pair of agents in a scene
with both ends present at the current step; unlike the local encoder no distance cut is
applied. Edge features are the source's position and heading relative to the target, in the
target's frame. Node projections run per node and are gathered to edges; the edge projections
of all layers run as one matmul, since every layer reads the same edge embedding.
"""

from __future__ import annotations

import torch
from torch import Tensor, nn

from .embedding import (
    GatedAttentionBlock,
    MultipleInputEmbedding,
    SingleInputEmbedding,
    embedded_edge_attention,
    init_weights,
    recompute,
    rotate,
)


class GlobalInteractorLayer(GatedAttentionBlock):
    """One attention layer over the scene graph (HiVT's ``GlobalInteractorLayer``)."""

    def __init__(self, embed_dim: int, num_heads: int = 8, dropout: float = 0.1) -> None:
        super().__init__()
        self.embed_dim = embed_dim
        self.num_heads = num_heads

        self.lin_q_node = nn.Linear(embed_dim, embed_dim)
        self.lin_k_node = nn.Linear(embed_dim, embed_dim)
        self.lin_k_edge = nn.Linear(embed_dim, embed_dim)
        self.lin_v_node = nn.Linear(embed_dim, embed_dim)
        self.lin_v_edge = nn.Linear(embed_dim, embed_dim)
        self._add_update_layers(embed_dim, dropout)

    def forward(self, x: Tensor, src: Tensor, dst: Tensor, rel_embed: Tensor) -> Tensor:
        """x [N, D]; src/dst [E]; rel_embed [E, D] -> [N, D]."""
        h = self.norm1(x)
        params = [p for m in (self.lin_k_node, self.lin_k_edge, self.lin_v_node, self.lin_v_edge) for p in m.parameters()]
        aggr = embedded_edge_attention(
            self._keys_values, params, (h, src, rel_embed), self.lin_q_node(h), dst,
            self.num_heads, self.attn_drop.p, self.training,
        )
        return self._update(x, h, aggr)

    def _keys_values(self, h: Tensor, src: Tensor, rel_embed: Tensor) -> tuple[Tensor, Tensor]:
        """Keys and values of the edges: the source node's projection plus the edge's."""
        key = self.lin_k_node(h).index_select(0, src) + self.lin_k_edge(rel_embed)
        value = self.lin_v_node(h).index_select(0, src) + self.lin_v_edge(rel_embed)
        return key, value


class GlobalInteractor(nn.Module):
    """HiVT's ``GlobalInteractor``: local embeddings [N, D] -> per-mode embeddings [F, N, D]."""

    def __init__(
        self,
        historical_steps: int,
        embed_dim: int,
        edge_dim: int,
        num_modes: int = 6,
        num_heads: int = 8,
        num_layers: int = 3,
        dropout: float = 0.1,
        rotate: bool = True,
    ) -> None:
        super().__init__()
        self.historical_steps = historical_steps
        self.embed_dim = embed_dim
        self.num_modes = num_modes
        self.rotate = rotate

        if rotate:
            self.rel_embed: nn.Module = MultipleInputEmbedding(in_channels=[edge_dim, edge_dim], out_channel=embed_dim)
        else:
            self.rel_embed = SingleInputEmbedding(in_channel=edge_dim, out_channel=embed_dim)
        self.global_interactor_layers = nn.ModuleList(
            [GlobalInteractorLayer(embed_dim=embed_dim, num_heads=num_heads, dropout=dropout) for _ in range(num_layers)]
        )
        self.norm = nn.LayerNorm(embed_dim)
        self.multihead_proj = nn.Linear(embed_dim, num_modes * embed_dim)
        self.apply(init_weights)

    def forward(
        self,
        local_embed: Tensor,
        positions: Tensor,
        padding_mask: Tensor,
        rotate_angles: Tensor,
        cos: Tensor | None,
        sin: Tensor | None,
        pair_src: Tensor,
        pair_dst: Tensor,
    ) -> Tensor:
        """positions [N, 2] and padding_mask [N] at the current step; pair_src/pair_dst [P] all
        ordered agent pairs within each scene -> [F, N, D]."""
        keep = ~padding_mask[pair_src] & ~padding_mask[pair_dst]  # HiVT's subgraph
        src, dst = pair_src[keep], pair_dst[keep]
        rel_pos = positions.index_select(0, src) - positions.index_select(0, dst)
        if self.rotate and cos is not None and sin is not None:
            rel_pos = rotate(rel_pos, cos.index_select(0, dst), sin.index_select(0, dst))
            rel_theta = rotate_angles.index_select(0, src) - rotate_angles.index_select(0, dst)
            rel_heading = torch.stack((torch.cos(rel_theta), torch.sin(rel_theta)), -1)
            rel_embed = recompute(lambda a, b: self.rel_embed([a, b]), rel_pos, rel_heading)
        else:
            rel_embed = recompute(self.rel_embed, rel_pos)
        x = local_embed
        for layer in self.global_interactor_layers:
            x = layer(x, src, dst, rel_embed)
        x = self.norm(x)  # [N, D]
        x = self.multihead_proj(x).view(-1, self.num_modes, self.embed_dim)  # [N, F, D]
        return x.transpose(0, 1)  # [F, N, D]
