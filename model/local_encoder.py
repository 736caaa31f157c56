"""HiVT's local encoder: agent-agent attention at every observed step, a temporal transformer
over each agent's steps, then agent-lane attention; all steps and scenes at once.

The mathematics is the official ``LocalEncoder``'s (same parameters, same names). Where the
official code loops over the 20 steps and projects gathered edge rows, this one

* builds the agent-agent edges of all steps in one go: every ordered pair of agents in a
  scene (HiVT's ``permutations``), kept at step ``t`` when both ends are unpadded there
  (``subgraph``) and closer than ``local_radius`` (``DistanceDropEdge``);
* projects queries per node and gathers them to edges; only the neighbour embeddings, which
  depend on the edge, are computed per edge;
* looks lane categories up per lane and gathers them to edges;
* processes the edges in chunks of whole targets (steps for agent-agent, agents for
  agent-lane) whose activations are recomputed in the backward pass rather than kept: the
  per-edge tensors outnumber everything else by far;
* runs the temporal transformer (:mod:`.temporal_encoder`) over all agents at once;
* rotates with elementwise cos/sin rather than batched 2x2 matmuls.

Node rows are step-major: row ``t * N + n`` is agent ``n`` at step ``t``.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import Tensor, nn

from .embedding import (
    GatedAttentionBlock,
    MultipleInputEmbedding,
    SingleInputEmbedding,
    chunked_attention,
    embedded_edge_attention,
    init_weights,
    recompute,
    rotate,
)
from .temporal_encoder import TemporalEncoder


@dataclass(frozen=True)
class LocalInputs:
    """What the local encoder reads, taken from a :class:`~fltp.model.scene.SceneBatch`."""

    x: Tensor  # [N, T, 2] step-to-step displacements (HiVT's x)
    positions: Tensor  # [N, T, 2] positions at the observed steps
    padding_mask: Tensor  # [N, T]
    bos_mask: Tensor  # [N, T]
    cos: Tensor | None  # [N] cos of the agents' headings (None: no rotation)
    sin: Tensor | None  # [N]
    pair_src: Tensor  # [P] all ordered agent pairs within each scene: source rows
    pair_dst: Tensor  # [P] target rows
    lane_vectors: Tensor  # [L, 2]
    lane_categorical_index: Tensor  # [3, L] is_intersection, turn_direction, traffic_control
    lane_edge_lane: Tensor  # [E] lane rows of the lane-agent edges
    lane_edge_agent: Tensor  # [E] agent rows
    lane_edge_vectors: Tensor  # [E, 2] lane start minus the agent's current position


def scene_pairs(agent_ptr: Tensor) -> tuple[Tensor, Tensor]:
    """All ordered pairs of distinct agents within each scene, in ``itertools.permutations``
    order (source-major), as HiVT's ``edge_index``: (source rows [P], target rows [P])."""
    device = agent_ptr.device
    counts = agent_ptr[1:] - agent_ptr[:-1]  # [S]
    num_agents = int(agent_ptr[-1])
    scene_start = torch.repeat_interleave(agent_ptr[:-1], counts, output_size=num_agents)  # [N]
    degree = torch.repeat_interleave(counts - 1, counts, output_size=num_agents).clamp(min=0)  # [N]
    num_pairs = int((counts * (counts - 1)).sum())
    agents = torch.arange(num_agents, device=device)
    src = torch.repeat_interleave(agents, degree, output_size=num_pairs)
    first = torch.cumsum(degree, 0) - degree  # first pair row of each source
    rank = torch.arange(num_pairs, device=device) - first[src]  # 0 .. n-2 within the source
    local_src = (agents - scene_start)[src]
    dst = scene_start[src] + rank + (rank >= local_src).long()
    return src, dst


class AAEncoder(GatedAttentionBlock):
    """Agent-agent attention at each observed step (HiVT's ``AAEncoder``), all steps at once."""

    edge_chunk_size = 16384  # edges per recomputed chunk (whole steps)

    def __init__(
        self,
        historical_steps: int,
        node_dim: int,
        edge_dim: int,
        embed_dim: int,
        num_heads: int = 8,
        dropout: float = 0.1,
        local_radius: float = 50.0,
    ) -> None:
        super().__init__()
        self.historical_steps = historical_steps
        self.embed_dim = embed_dim
        self.num_heads = num_heads
        self.dropout = dropout
        self.local_radius = local_radius

        self.center_embed = SingleInputEmbedding(in_channel=node_dim, out_channel=embed_dim)
        self.nbr_embed = MultipleInputEmbedding(in_channels=[node_dim, edge_dim], out_channel=embed_dim)
        self.lin_q = nn.Linear(embed_dim, embed_dim)
        self.lin_k = nn.Linear(embed_dim, embed_dim)
        self.lin_v = nn.Linear(embed_dim, embed_dim)
        self._add_update_layers(embed_dim, dropout)
        self.bos_token = nn.Parameter(torch.empty(historical_steps, embed_dim))
        nn.init.normal_(self.bos_token, mean=0.0, std=0.02)
        self.apply(init_weights)

    def step_edges(self, inp: LocalInputs) -> tuple[Tensor, Tensor, Tensor]:
        """The agent-agent edges of every step: flat (source row, target row) in step-major
        node rows, and the source-minus-target position [E, 2] at that step."""
        t_steps = self.historical_steps
        n = inp.x.shape[0]
        pad = inp.padding_mask.t()  # [T, N]
        keep = ~pad[:, inp.pair_src] & ~pad[:, inp.pair_dst]  # [T, P]  (HiVT's subgraph)
        step, pair = keep.nonzero(as_tuple=True)
        src = step * n + inp.pair_src[pair]
        dst = step * n + inp.pair_dst[pair]
        pos = inp.positions.transpose(0, 1).reshape(t_steps * n, 2)
        rel = pos[src] - pos[dst]
        near = torch.linalg.vector_norm(rel, dim=-1) < self.local_radius  # DistanceDropEdge
        return src[near], dst[near], rel[near]

    def forward(self, inp: LocalInputs) -> Tensor:
        """-> [T, N, D] per-step agent embeddings."""
        t_steps = self.historical_steps
        n = inp.x.shape[0]
        x = inp.x.transpose(0, 1)  # [T, N, 2]
        x_in = rotate(x, inp.cos, inp.sin) if inp.cos is not None else x
        center = recompute(self.center_embed, x_in)  # cheap to redo, costly to keep
        center = torch.where(inp.bos_mask.t().unsqueeze(-1), self.bos_token.unsqueeze(-2), center)
        center = center.reshape(t_steps * n, self.embed_dim)  # [T*N, D]

        src, dst, rel = self.step_edges(inp)  # step-major: step t's edges target rows [tN, (t+1)N)
        x_src = x.reshape(t_steps * n, 2).index_select(0, src)
        if inp.cos is not None:
            agent = dst % n
            c, s = inp.cos.index_select(0, agent), inp.sin.index_select(0, agent)
            x_src, rel = rotate(x_src, c, s), rotate(rel, c, s)
        x_src, rel = x_src.contiguous(), rel.contiguous()  # [E, 2] each, no gradient

        h = self.norm1(center)
        query = self.lin_q(h)
        counts = torch.bincount(dst // n, minlength=t_steps).tolist()
        params = [*self.nbr_embed.parameters(), *self.lin_k.parameters(), *self.lin_v.parameters()]
        aggr = chunked_attention(
            counts, self.edge_chunk_size, self.embed_dim,
            lambda t0, t1, e0, e1, keep: embedded_edge_attention(
                self._keys_values, params, (x_src[e0:e1], rel[e0:e1]), query[t0 * n : t1 * n],
                dst[e0:e1] - t0 * n, self.num_heads, self.attn_drop.p, self.training, keep,
            ),
            torch.zeros_like(query),
        )
        return self._update(center, h, aggr).view(t_steps, n, self.embed_dim)

    def _keys_values(self, x_src: Tensor, rel: Tensor) -> tuple[Tensor, Tensor]:
        """Keys and values of edges [E, 2] + [E, 2] (in the target's frame) -> [E, D] each."""
        nbr = self.nbr_embed([x_src, rel])
        return self.lin_k(nbr), self.lin_v(nbr)


class ALEncoder(GatedAttentionBlock):
    """Agent-lane attention (HiVT's ``ALEncoder``)."""

    edge_chunk_size = 16384  # edges per recomputed chunk (whole agents)

    def __init__(
        self, node_dim: int, edge_dim: int, embed_dim: int, num_heads: int = 8, dropout: float = 0.1
    ) -> None:
        super().__init__()
        self.embed_dim = embed_dim
        self.num_heads = num_heads

        self.lane_embed = MultipleInputEmbedding(in_channels=[node_dim, edge_dim], out_channel=embed_dim)
        self.lin_q = nn.Linear(embed_dim, embed_dim)
        self.lin_k = nn.Linear(embed_dim, embed_dim)
        self.lin_v = nn.Linear(embed_dim, embed_dim)
        self._add_update_layers(embed_dim, dropout)
        self.is_intersection_embed = nn.Parameter(torch.empty(2, embed_dim))
        self.turn_direction_embed = nn.Parameter(torch.empty(3, embed_dim))
        self.traffic_control_embed = nn.Parameter(torch.empty(2, embed_dim))
        nn.init.normal_(self.is_intersection_embed, mean=0.0, std=0.02)
        nn.init.normal_(self.turn_direction_embed, mean=0.0, std=0.02)
        nn.init.normal_(self.traffic_control_embed, mean=0.0, std=0.02)
        self.apply(init_weights)

    def forward(self, x_actor: Tensor, inp: LocalInputs, radius: float) -> Tensor:
        """x_actor [N, D] -> [N, D]."""
        n = x_actor.shape[0]
        lane, agent, rel = inp.lane_edge_lane, inp.lane_edge_agent, inp.lane_edge_vectors
        near = torch.linalg.vector_norm(rel, dim=-1) < radius  # DistanceDropEdge
        order = torch.argsort(agent[near], stable=True)  # group each agent's edges
        lane, agent, rel = lane[near][order], agent[near][order], rel[near][order]
        vectors = inp.lane_vectors.index_select(0, lane)
        if inp.cos is not None:
            c, s = inp.cos.index_select(0, agent), inp.sin.index_select(0, agent)
            vectors, rel = rotate(vectors, c, s), rotate(rel, c, s)
        vectors, rel = vectors.contiguous(), rel.contiguous()  # [E, 2] each, no gradient
        cats = inp.lane_categorical_index
        categorical = (
            F.embedding(cats[0], self.is_intersection_embed)
            + F.embedding(cats[1], self.turn_direction_embed)
            + F.embedding(cats[2], self.traffic_control_embed)
        )  # [L, D], per lane

        h = self.norm1(x_actor)
        query = self.lin_q(h)
        counts = torch.bincount(agent, minlength=n).tolist()
        params = [*self.lane_embed.parameters(), *self.lin_k.parameters(), *self.lin_v.parameters()]
        aggr = chunked_attention(
            counts, self.edge_chunk_size, self.embed_dim,
            lambda a0, a1, e0, e1, keep: embedded_edge_attention(
                self._keys_values, params, (vectors[e0:e1], rel[e0:e1], lane[e0:e1], categorical), query[a0:a1],
                agent[e0:e1] - a0, self.num_heads, self.attn_drop.p, self.training, keep,
            ),
            torch.zeros_like(query),
        )
        return self._update(x_actor, h, aggr)

    def _keys_values(
        self, vectors: Tensor, rel: Tensor, lane: Tensor, categorical: Tensor
    ) -> tuple[Tensor, Tensor]:
        """Keys and values of lane-agent edges -> [E, D] each (``categorical`` [L, D] per lane)."""
        x_lane = self.lane_embed([vectors, rel], categorical.index_select(0, lane))
        return self.lin_k(x_lane), self.lin_v(x_lane)


class LocalEncoder(nn.Module):
    """HiVT's ``LocalEncoder``: [N] agents' local context embeddings [N, D]."""

    def __init__(
        self,
        historical_steps: int,
        node_dim: int,
        edge_dim: int,
        embed_dim: int,
        num_heads: int = 8,
        dropout: float = 0.1,
        num_temporal_layers: int = 4,
        local_radius: float = 50.0,
    ) -> None:
        super().__init__()
        self.historical_steps = historical_steps
        self.local_radius = local_radius
        self.aa_encoder = AAEncoder(
            historical_steps=historical_steps,
            node_dim=node_dim,
            edge_dim=edge_dim,
            embed_dim=embed_dim,
            num_heads=num_heads,
            dropout=dropout,
            local_radius=local_radius,
        )
        self.temporal_encoder = TemporalEncoder(
            historical_steps=historical_steps,
            embed_dim=embed_dim,
            num_heads=num_heads,
            dropout=dropout,
            num_layers=num_temporal_layers,
        )
        self.al_encoder = ALEncoder(
            node_dim=node_dim, edge_dim=edge_dim, embed_dim=embed_dim, num_heads=num_heads, dropout=dropout
        )

    def forward(self, inp: LocalInputs) -> Tensor:
        out = self.aa_encoder(inp)  # [T, N, D]
        out = self.temporal_encoder(out, inp.padding_mask)  # [N, D]
        return self.al_encoder(out, inp, self.local_radius)
