"""The lane-following baseline: constant-velocity speed profiles laid along the lanes ahead.

Constant velocity knows nothing of the map; this baseline knows the map and nothing else, so
a learned model that does not beat it has not learned from the lanes either. Each agent
keeps constant velocity's observed speed and six acceleration profiles (its arc lengths
s(t) = v t + a t^2 / 2, frozen at a stop), but travels them along lane centerlines:

* HiVT's lane vectors are centerline segments (``lane_positions`` their starts,
  ``lane_vectors`` end minus start, :mod:`fltp.model.preprocess`), stored lane after lane,
  each segment starting where the one before it ends; such a run is followed in order.
  Where a run begins (a lane that does not start where the segment stored before it ends),
  it succeeds each run that ends or passes within :data:`LINK_TOLERANCE` of its start, from
  that run's segment whose end is nearest, unless the two point against each other; several
  successors are a fork. Only run starts are linked to, so dense centerlines that run side
  by side near a fork do not link sideways.
* An agent starts on the segment nearest to its current position among those within
  :data:`LANE_RADIUS` whose direction is within :data:`MAX_HEADING_GAP` of its direction of
  travel (its velocity, or its heading when standing, as constant velocity's), at the foot
  of its position on that segment.
* Chains of successors from there are the candidate paths, each as long as the farthest
  profile travels (or shorter at a dead end or a loop; the future is then extrapolated
  straight beyond its end). At most :data:`MAX_PATHS` are explored, depth first.
* Paths are ranked longest first (up to the distance needed), then straightest (least
  summed heading change), and mode ``k`` (the profiles in :data:`ACCELERATIONS` order) goes
  to path ``k mod P`` of the ``P = min(paths, modes)`` best: each branch of a fork gets a
  spread of speeds, from braking to pulling away.

An agent with no compatible lane nearby, or not seen at the current step, keeps constant
velocity's modes. The modes are equally likely and their scales are constant velocity's.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Final

import numpy as np
import torch
from scipy.spatial import cKDTree
from torch import Tensor, nn

from .constant_velocity import (
    ACCELERATIONS,
    STANDING_SPEED,
    constant_velocity_prediction,
    observed_velocity,
)
from .outputs import Prediction
from .scene import SceneBatch

#: metres between a segment's end and the start of a lane for the lane to succeed it
LINK_TOLERANCE: Final = 0.5
#: metres from the agent to its lane's centerline beyond which it has no lane
LANE_RADIUS: Final = 3.0
#: the largest angle between the agent's direction of travel and its lane's direction
MAX_HEADING_GAP: Final = math.radians(45.0)
#: the most candidate paths explored per agent (a junction forks several times)
MAX_PATHS: Final = 16
#: lane vectors shorter than this (m) have no direction and are left out
_MIN_SEGMENT: Final = 1e-6
#: metres between one segment's end and the next one's start within a lane (float32 rounding)
_SAME_POINT: Final = 1e-3


def travel_directions(batch: SceneBatch) -> Tensor:
    """[N, 2] unit direction of travel in the AV frame: the observed velocity's, or the
    heading where the agent stands (constant velocity's rule)."""
    velocity = observed_velocity(batch)
    speed = torch.linalg.vector_norm(velocity, dim=-1, keepdim=True)
    heading = torch.stack([torch.cos(batch.rotate_angles), torch.sin(batch.rotate_angles)], -1)
    return torch.where(speed > STANDING_SPEED, velocity / speed.clamp(min=1e-6), heading)


class _Lanes:
    """One scene's centerline segments and their successor links."""

    def __init__(self, starts: np.ndarray, vectors: np.ndarray) -> None:
        lengths = np.linalg.norm(vectors, axis=1)
        keep = lengths > _MIN_SEGMENT
        self.starts, self.lengths = starts[keep], lengths[keep]
        self.units = vectors[keep] / self.lengths[:, None]
        self.headings = np.arctan2(self.units[:, 1], self.units[:, 0])
        self.ends = self.starts + vectors[keep]
        # a lane's segments are stored in order, each starting where the one before ends: a run
        # of such segments is one lane, or several that continue each other
        joined = np.linalg.norm(self.ends[:-1] - self.starts[1:], axis=1) < _SAME_POINT
        opens = np.concatenate([[True], ~joined])[: len(self.lengths)]
        run, begins = np.cumsum(opens), np.flatnonzero(opens)
        i, j = np.flatnonzero(joined), np.flatnonzero(joined) + 1
        if begins.size:
            near = cKDTree(self.ends).sparse_distance_matrix(
                cKDTree(self.starts[begins]), LINK_TOLERANCE, output_type="ndarray")
            a, b, gap = near["i"], begins[near["j"]], near["v"]
            ok = (a != b) & ((self.units[a] * self.units[b]).sum(-1) > 0.0)  # a successor does not turn back
            a, b, gap = a[ok], b[ok], gap[ok]
            # from each run, only the segment whose end is nearest the run start it links to
            pick = np.lexsort((gap, run[a], b))
            _, first_of = np.unique(np.stack([b[pick], run[a][pick]], 1), axis=0, return_index=True)
            i, j = np.concatenate([i, a[pick][first_of]]), np.concatenate([j, b[pick][first_of]])
        order = np.lexsort((j, i))
        # successors of segment s: next[first[s]:first[s + 1]] (Python lists: walked per agent)
        self.next = j[order].tolist()
        self.first = np.searchsorted(i[order], np.arange(len(self.lengths) + 1)).tolist()

    def __len__(self) -> int:
        return int(self.lengths.shape[0])

    def match(self, points: np.ndarray, directions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Per agent: its start segment (-1: none), how far along it the foot of the agent's
        position lies (m), and that foot [N, 2]."""
        rel = points[:, None] - self.starts[None]  # [N, L, 2]
        along = np.clip((rel * self.units[None]).sum(-1), 0.0, self.lengths[None])  # [N, L]
        foot = self.starts[None] + along[..., None] * self.units[None]
        dist = np.linalg.norm(points[:, None] - foot, axis=-1)
        compatible = directions @ self.units.T >= math.cos(MAX_HEADING_GAP)
        dist = np.where(compatible, dist, np.inf)
        best = dist.argmin(axis=1)
        rows = np.arange(points.shape[0])
        first = np.where(dist[rows, best] <= LANE_RADIUS, best, -1)
        return first, along[rows, best], foot[rows, best]

    def paths(self, first: int, along: float, need: float) -> list[list[int]]:
        """Chains of segments from ``first`` that cover ``need`` metres past ``along``, or end
        at a dead end or a loop; depth first, at most :data:`MAX_PATHS`."""
        found: list[list[int]] = []
        stack = [([first], float(self.lengths[first]) - along)]
        while stack and len(found) < MAX_PATHS:
            chain, covered = stack.pop()
            while covered < need:
                tip = chain[-1]
                ahead = [j for j in self.next[self.first[tip] : self.first[tip + 1]] if j not in chain]
                if not ahead:
                    break
                stack.extend((chain + [j], covered + float(self.lengths[j])) for j in reversed(ahead[1:]))
                chain.append(ahead[0])
                covered += float(self.lengths[ahead[0]])
            found.append(chain)
        return found

    def polyline(self, chain: list[int], foot: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The path's points from the agent's foot on, and their arc lengths."""
        points = np.concatenate([foot[None], self.ends[chain]])
        step = np.diff(points, axis=0)
        return points, np.concatenate([[0.0], np.cumsum(np.hypot(step[:, 0], step[:, 1]))])

    def turning(self, chain: list[int]) -> float:
        """Summed absolute heading change along the chain (rad)."""
        turn = np.diff(self.headings[chain])
        return float(np.abs((turn + np.pi) % (2 * np.pi) - np.pi).sum())

    def place(self, chain: list[int], points: np.ndarray, arc: np.ndarray, distance: np.ndarray) -> np.ndarray:
        """Points [..., 2] ``distance`` metres along the path (``polyline``), straight on
        beyond its end."""
        xy = np.stack([np.interp(distance, arc, points[:, 0]), np.interp(distance, arc, points[:, 1])], -1)
        beyond = np.maximum(distance - arc[-1], 0.0)[..., None]
        return xy + beyond * self.units[chain[-1]]

    def follow(self, first: int, along: float, foot: np.ndarray, distance: np.ndarray) -> np.ndarray:
        """[F, Tf, 2] the modes of one agent: ``distance`` [F, Tf] travelled along its paths,
        mode k on path k mod P of the P = min(paths, F) best (longest up to the distance
        needed, then straightest)."""
        need = float(distance[:, -1].max())
        chains = self.paths(first, along, need)
        lines = [self.polyline(c, foot) for c in chains]
        ranked = sorted(range(len(chains)), key=lambda p: (-min(float(lines[p][1][-1]), need), self.turning(chains[p])))
        best = ranked[: distance.shape[0]]
        out = np.empty((*distance.shape, 2))
        for rank, p in enumerate(best):
            out[rank :: len(best)] = self.place(chains[p], *lines[p], distance[rank :: len(best)])
        return out


def lane_following_prediction(batch: SceneBatch, accelerations: Sequence[float] = ACCELERATIONS) -> Prediction:
    """The baseline's modes for every agent of ``batch``, in each agent's own frame."""
    cv = constant_velocity_prediction(batch, accelerations)
    distance = torch.linalg.vector_norm(cv.loc, dim=-1).permute(1, 0, 2).double().cpu().numpy()  # [N, F, Tf]
    current = batch.historical_steps - 1
    positions = batch.positions[:, current].double().cpu().numpy()
    directions = travel_directions(batch).double().cpu().numpy()
    seen = (~batch.padding_mask[:, current]).cpu().numpy()
    lane_starts = batch.lane_positions.double().cpu().numpy()
    lane_vectors = batch.lane_vectors.double().cpu().numpy()
    agent_ptr, lane_ptr = batch.agent_ptr.tolist(), batch.lane_ptr.tolist()

    on_lane, placed = [], []
    for s in range(batch.num_scenes):
        lanes = _Lanes(lane_starts[lane_ptr[s] : lane_ptr[s + 1]], lane_vectors[lane_ptr[s] : lane_ptr[s + 1]])
        rows = np.arange(agent_ptr[s], agent_ptr[s + 1])
        rows = rows[seen[rows]]
        if not len(lanes) or not rows.size:
            continue
        first, along, foot = lanes.match(positions[rows], directions[rows])
        for n, seg, a, f in zip(rows, first, along, foot):
            if seg >= 0:
                on_lane.append(n)
                placed.append(lanes.follow(int(seg), float(a), f, distance[n]))
    loc = cv.loc.clone()
    if on_lane:
        rows_t = torch.tensor(on_lane, device=batch.device)
        av = torch.from_numpy(np.stack(placed)).to(loc)  # [n, F, Tf, 2] AV frame
        rel = av - batch.positions[rows_t, current][:, None, None]
        local = torch.einsum("nfti,nij->nftj", rel, batch.agent_rotations()[rows_t])
        loc[:, rows_t] = local.permute(1, 0, 2, 3)
    return Prediction(loc=loc, scale=cv.scale, pi=cv.pi)


class LaneFollowing(nn.Module):
    """The baseline as a parameter-free module, called like :class:`ConstantVelocity`."""

    def __init__(self, accelerations: Sequence[float] = ACCELERATIONS) -> None:
        super().__init__()
        self.accelerations = tuple(float(a) for a in accelerations)

    def forward(self, batch: SceneBatch) -> Prediction:
        return lane_following_prediction(batch, self.accelerations)
