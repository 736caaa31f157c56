"""The nearest-neighbour baseline: the futures of the training targets whose pasts look alike.

As in the Argoverse baselines, a query agent's six modes are the futures of the K = 6
training trajectories whose observed histories are nearest to its own, both taken in the
agent's own frame (origin at its current position, heading along +x, as
:class:`~fltp.model.outputs.Prediction` is): a model that has learned something beyond
recalling the training set beats it. The distance is the mean squared displacement over the
observed steps both histories have, so tracks seen for a shorter time compare fairly.

:meth:`NearestNeighbour.fit` keeps each training scene's target agent when it is seen at
the current step and its whole future is known. A query costs time in proportion to the
trajectories kept, so on large training sets it keeps at most ``max_trajectories``
(:data:`MAX_TRAJECTORIES`), drawn deterministically: the ones whose keys, a hash of
(``seed``, scene id), are smallest, a uniform sample independent of the scenes' order that
is chosen while streaming, so memory stays bounded too. The modes are equally likely and their scales are constant
velocity's (the baseline has no notion of uncertainty).
"""

from __future__ import annotations

import hashlib
from collections.abc import Iterable, Iterator
from itertools import islice
from typing import Final

import torch
from torch import Tensor, nn

from .constant_velocity import fixed_prediction
from .outputs import Prediction
from .scene import Scene, SceneBatch, collate

#: modes per agent, as HiVT's
NEIGHBOURS: Final = 6
#: the most training trajectories kept (about 0.5 KB each at 20 + 30 steps)
MAX_TRAJECTORIES: Final = 20_000
#: scenes collated at a time while fitting, and distance entries computed at a time
_FIT_CHUNK: Final = 256
_DISTANCE_CHUNK: Final = 1 << 24


def agent_frame_history(batch: SceneBatch, rows: Tensor) -> tuple[Tensor, Tensor]:
    """[R, H, 2] the observed positions of agents ``rows`` in their own frames (zero where
    unseen) and [R, H] where they were seen."""
    h = batch.historical_steps
    seen = ~batch.padding_mask[rows, :h]
    rel = batch.positions[rows, :h] - batch.positions[rows, h - 1 : h]
    local = torch.bmm(rel, batch.agent_rotations()[rows])
    return torch.where(seen.unsqueeze(-1), local, torch.zeros_like(local)), seen


def _key(seed: int, scene_id: str) -> int:
    return int.from_bytes(hashlib.blake2b(f"{seed}:{scene_id}".encode(), digest_size=7).digest(), "big")


def _chunks(scenes: Iterable[Scene]) -> Iterator[list[Scene]]:
    it = iter(scenes)
    while chunk := list(islice(it, _FIT_CHUNK)):
        yield chunk


class NearestNeighbour(nn.Module):
    """K nearest training histories; their futures are the modes. Call :meth:`fit` first."""

    history: Tensor  # [M, H, 2] training targets' histories in their own frames
    observed: Tensor  # [M, H] bool
    future: Tensor  # [M, Tf, 2] their futures in their own frames

    def __init__(self, k: int = NEIGHBOURS, max_trajectories: int = MAX_TRAJECTORIES, seed: int = 0) -> None:
        super().__init__()
        if not 1 <= k <= max_trajectories:
            raise ValueError(f"NearestNeighbour: need 1 <= k ({k}) <= max_trajectories ({max_trajectories})")
        self.k, self.max_trajectories, self.seed = int(k), int(max_trajectories), int(seed)
        self.scenes_seen = 0
        self.register_buffer("history", torch.zeros(0, 0, 2))
        self.register_buffer("observed", torch.zeros(0, 0, dtype=torch.bool))
        self.register_buffer("future", torch.zeros(0, 0, 2))

    @property
    def num_trajectories(self) -> int:
        return int(self.future.shape[0])

    @torch.no_grad()
    def fit(self, scenes: Iterable[Scene]) -> NearestNeighbour:
        """Store the training targets of ``scenes`` (read once, in chunks); returns self."""
        parts: list[tuple[Tensor, Tensor, Tensor, Tensor]] = []  # (key, history, observed, future)
        kept, self.scenes_seen = 0, 0
        for chunk in _chunks(scenes):
            self.scenes_seen += len(chunk)
            batch = collate(chunk)
            h, rows = batch.historical_steps, batch.agent_index
            usable = ~batch.padding_mask[rows, h - 1] & ~batch.padding_mask[rows, h:].any(dim=1)
            rows = rows[usable]
            keys = torch.tensor([_key(self.seed, sid) for sid, ok in zip(batch.scene_ids, usable.tolist()) if ok],
                                dtype=torch.int64)
            history, observed = agent_frame_history(batch, rows)
            parts.append((keys, history, observed, batch.local_future_targets()[rows]))
            kept += int(rows.numel())
            if kept > 2 * self.max_trajectories:
                parts, kept = [self._smallest_keys(parts)], self.max_trajectories
        if kept < self.k:
            raise ValueError(f"NearestNeighbour.fit: {kept} usable training trajectories (targets seen at the current "
                             f"step with a whole future) in {self.scenes_seen} scenes; need at least k = {self.k}")
        _, self.history, self.observed, self.future = self._smallest_keys(parts)
        return self

    def _smallest_keys(self, parts: list[tuple[Tensor, Tensor, Tensor, Tensor]]) -> tuple[Tensor, Tensor, Tensor, Tensor]:
        """The parts joined, cut to the ``max_trajectories`` smallest keys (kept in the order they came)."""
        keys, history, observed, future = (torch.cat(p) for p in zip(*parts))
        if keys.numel() > self.max_trajectories:
            chosen = torch.argsort(keys, stable=True)[: self.max_trajectories].sort().values
            keys, history, observed, future = keys[chosen], history[chosen], observed[chosen], future[chosen]
        return keys, history, observed, future

    def _stored_features(self) -> tuple[Tensor, Tensor]:
        """The stored histories' seen masks [M, H] and their side of :meth:`distances`' product."""
        s = self.observed.to(self.history.dtype)
        y = self.history * s[..., None]
        return s, torch.cat([s, y.square().sum(-1), y.flatten(1)], 1)  # [M, 4H]

    def distances(self, history: Tensor, observed: Tensor, stored: tuple[Tensor, Tensor] | None = None) -> Tensor:
        """[R, M] mean squared displacement between query histories [R, H, 2] and the stored
        ones over the steps both observed (inf where they share none).

        sum_t q_t s_t |x_t - y_t|^2 = sum_t q_t |x_t|^2 s_t + q_t s_t |y_t|^2 - 2 q_t s_t x_t.y_t
        for the seen masks q, s: one matrix product of stacked features (float32: a few cm^2
        of rounding at most, far below the gaps it ranks)."""
        s, right = stored if stored is not None else self._stored_features()
        q = observed.to(history.dtype)
        x = history * q[..., None]
        left = torch.cat([q * x.square().sum(-1), q, -2.0 * x.flatten(1)], 1)  # [R, 4H]
        both = q @ s.T  # [R, M] steps both saw
        none = both == 0
        return (left @ right.T).clamp_(min=0.0).div_(both.clamp_(min=1.0)).masked_fill_(none, torch.inf)

    def nearest(self, history: Tensor, observed: Tensor) -> Tensor:
        """[R, K] the stored rows nearest to each query history, nearest first (in chunks of
        queries, to bound the distance matrix's memory)."""
        stored = self._stored_features()
        chunk = max(1, _DISTANCE_CHUNK // self.num_trajectories)
        return torch.cat([
            self.distances(history[i : i + chunk], observed[i : i + chunk], stored).topk(self.k, dim=1, largest=False).indices
            for i in range(0, history.shape[0], chunk)
        ])

    @torch.no_grad()
    def forward(self, batch: SceneBatch) -> Prediction:
        if not self.num_trajectories:
            raise RuntimeError("NearestNeighbour: call fit(training scenes) before predicting")
        steps = (batch.historical_steps, batch.future_steps)
        if steps != (self.history.shape[1], self.future.shape[1]):
            raise ValueError(f"NearestNeighbour: the batch has {steps[0]} + {steps[1]} steps, the training scenes "
                             f"{self.history.shape[1]} + {self.future.shape[1]}")
        rows = torch.arange(batch.num_agents, device=batch.device)
        history, observed = agent_frame_history(batch, rows)
        with torch.autocast(batch.device.type, enabled=False):  # distances of metres squared need fp32
            nearest = self.nearest(history.float(), observed)
        return fixed_prediction(self.future[nearest].permute(1, 0, 2, 3))  # [K, N, Tf, 2]
