"""World-frame tracks and lanes to a :class:`Scene`, exactly as HiVT's Argoverse preprocessing.

Every producer (the Argoverse reader, the SUMO recorder, the synthetic generator) ends here,
so the frame, masks, headings and lane-agent edges are made by one piece of code. The steps
and their float32 arithmetic follow HiVT's ``process_argoverse``/``get_lane_features``:
the origin is the AV at the current step, the frame is rotated by the AV heading (from its
last two observed positions), an agent unseen at the current step or with fewer than two
observed steps gets no future to predict, and a lane vector is linked to an agent present at
the current step when the vector's start lies within ``radius`` of it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np
import torch

from .scene import HISTORY_STEPS, LOCAL_RADIUS, TURN_NONE, TURN_RIGHT, Scene, SceneError


@dataclass(frozen=True)
class Lane:
    """One lane's centerline (world frame, >= 2 points) and its categorical features."""

    centerline: np.ndarray  # [P, 2]
    is_intersection: bool = False
    turn_direction: int = TURN_NONE
    traffic_control: bool = False


@dataclass(frozen=True, eq=False)
class Lanes:
    """Many lanes laid end to end: the columnar form of a list of :class:`Lane`, for producers
    whose maps are arrays already (no Python object per lane on the hot path)."""

    points: np.ndarray  # [S, 2] world centerline points, lane after lane
    counts: np.ndarray  # [K] int64 points of each lane, >= 2
    is_intersection: np.ndarray  # [K] bool
    turn_direction: np.ndarray  # [K] int64: TURN_NONE, TURN_LEFT, TURN_RIGHT
    traffic_control: np.ndarray  # [K] bool

    def __len__(self) -> int:
        return int(self.counts.shape[0])

    @classmethod
    def of(cls, scene_id: str, lanes: Sequence[Lane]) -> Lanes:
        """The lanes of a list, each checked (``scene_id`` names the scene in errors)."""
        parts = []
        for i, lane in enumerate(lanes):
            line = np.asarray(lane.centerline)
            if line.ndim != 2 or line.shape[0] < 2 or line.shape[1] < 2:
                raise SceneError(f"scene {scene_id!r}: lane {i}: field 'centerline' must have shape [P >= 2, 2], got {line.shape}")
            parts.append(line[:, :2])
        return cls(
            np.concatenate(parts) if parts else np.zeros((0, 2)),
            np.array([len(p) for p in parts], dtype=np.int64),
            np.array([bool(lane.is_intersection) for lane in lanes], dtype=bool),
            np.array([int(lane.turn_direction) for lane in lanes], dtype=np.int64),
            np.array([bool(lane.traffic_control) for lane in lanes], dtype=bool),
        )

    def check(self, scene_id: str) -> None:
        """Raise :class:`SceneError` naming the first lane that is not a lane."""
        k = len(self)
        if self.points.ndim != 2 or self.points.shape[1] != 2 or self.points.shape[0] != int(self.counts.sum()):
            raise SceneError(f"scene {scene_id!r}: field 'lanes.points' must have shape [sum of counts, 2], "
                             f"got {self.points.shape} for counts summing to {int(self.counts.sum())}")
        for name in ("is_intersection", "turn_direction", "traffic_control"):
            if getattr(self, name).shape != (k,):
                raise SceneError(f"scene {scene_id!r}: field 'lanes.{name}' must have shape [{k}]")
        short = np.flatnonzero(self.counts < 2)
        if short.size:
            raise SceneError(f"scene {scene_id!r}: lane {short[0]}: field 'centerline' must have shape [P >= 2, 2], "
                             f"got ({self.counts[short[0]]}, 2)")
        bad = np.flatnonzero((self.turn_direction < TURN_NONE) | (self.turn_direction > TURN_RIGHT))
        if bad.size:
            raise SceneError(f"scene {scene_id!r}: lane {bad[0]}: field 'turn_direction' must be 0, 1 or 2")


def scene_from_world(
    scene_id: str,
    source: str,
    tracks: np.ndarray,
    observed: np.ndarray,
    av_index: int,
    agent_index: int,
    lanes: Sequence[Lane] | Lanes,
    radius: float = LOCAL_RADIUS,
    timestamp: float = 0.0,
    meta: Mapping[str, str] | None = None,
    headings: np.ndarray | None = None,
    historical_steps: int = HISTORY_STEPS,
) -> Scene:
    """Build a scene from world-frame tracks.

    Parameters
    ----------
    tracks : [N, T, 2] world positions (any float dtype; cast to float32 first, as HiVT does);
        values at unobserved steps are ignored. T is 50 for v1.1 and SUMO, 110 for AV2.
    observed : [N, T] bool, True where the agent was seen. Every agent must be seen at some
        observed step (producers drop the others, as HiVT does); the AV at steps H - 2 and H - 1.
    lanes : the lanes selected around the agents (the producer's lane query), as a list or
        laid end to end (:class:`Lanes`).
    headings : [N] world heading (rad) of each agent at its last observed history step, NaN
        where unknown, from a producer that knows them (a simulator). Where given, it sets the
        AV's frame and the agent's ``rotate_angles`` instead of the last-two-steps
        displacement, which gives a stopped AV heading 0.
    historical_steps : H, the observed steps (20 for v1.1, 50 for AV2); the rest of the T
        steps are the future.
    """
    h = int(historical_steps)
    tracks = np.asarray(tracks)
    observed = np.asarray(observed, dtype=bool)
    if tracks.ndim != 3 or tracks.shape[2] != 2 or not 2 <= h < tracks.shape[1]:
        raise SceneError(f"scene {scene_id!r}: field 'tracks' must have shape [N, T > {h}, 2], got {tracks.shape}")
    if observed.shape != tracks.shape[:2]:
        raise SceneError(f"scene {scene_id!r}: field 'observed' must have shape {tracks.shape[:2]}, got {observed.shape}")
    n = tracks.shape[0]
    for name, idx in (("av_index", av_index), ("agent_index", agent_index)):
        if not 0 <= idx < n:
            raise SceneError(f"scene {scene_id!r}: field {name!r} = {idx} is not an agent row in [0, {n})")
    if not observed[:, :h].any(axis=1).all():
        raise SceneError(f"scene {scene_id!r}: field 'observed': every agent must be seen in the first {h} steps")
    if not (observed[av_index, h - 2] and observed[av_index, h - 1]):
        raise SceneError(f"scene {scene_id!r}: field 'observed': the AV must be seen at steps {h - 2} and {h - 1}")
    xy32 = np.where(observed[..., None], tracks, 0.0).astype(np.float32)
    if not np.isfinite(xy32).all():
        raise SceneError(f"scene {scene_id!r}: field 'tracks' holds NaN or infinite values at observed steps")
    xy = torch.from_numpy(xy32)

    known = torch.zeros(n, dtype=torch.bool)
    if headings is not None:
        given = torch.from_numpy(np.asarray(headings, dtype=np.float32).reshape(-1))
        if given.shape != (n,):
            raise SceneError(f"scene {scene_id!r}: field 'headings' must have shape [{n}], got {tuple(given.shape)}")
        known = torch.isfinite(given)
    origin = xy[av_index, h - 1].clone()
    heading = origin - xy[av_index, h - 2]
    theta = given[av_index] if known[av_index] else torch.atan2(heading[1], heading[0])
    rotate_mat = torch.stack(
        [torch.stack([torch.cos(theta), -torch.sin(theta)]), torch.stack([torch.sin(theta), torch.cos(theta)])]
    )
    positions = torch.where(torch.from_numpy(observed).unsqueeze(-1), torch.matmul(xy - origin, rotate_mat), torch.zeros(()))

    # the masks and indices in numpy (exact, and cheaper per call); the arithmetic in torch, as HiVT's
    # the last two observed history steps of each agent give its heading
    ranked = np.sort(np.where(observed[:, :h], np.arange(h), -1), axis=1)
    last, second = ranked[:, -1], ranked[:, -2]
    enough = second >= 0
    rows = torch.arange(n)
    heading_vec = positions[rows, torch.from_numpy(np.maximum(last, 0))] - positions[rows, torch.from_numpy(np.maximum(second, 0))]
    rotate_angles = torch.where(torch.from_numpy(enough), torch.atan2(heading_vec[:, 1], heading_vec[:, 0]), torch.zeros(()))
    if bool(known.any()):
        rel = torch.where(known, given, theta) - theta
        rotate_angles = torch.where(known, torch.atan2(torch.sin(rel), torch.cos(rel)), rotate_angles)
    padding_mask = ~observed
    padding_mask[padding_mask[:, h - 1] | ~enough, h:] = True  # unseen now, or too briefly: nothing to predict
    bos_mask = np.zeros((n, h), dtype=bool)
    bos_mask[:, 0] = ~padding_mask[:, 0]
    bos_mask[:, 1:] = padding_mask[:, : h - 1] & ~padding_mask[:, 1:h]

    lanes = lanes if isinstance(lanes, Lanes) else Lanes.of(scene_id, lanes)
    lanes.check(scene_id)
    lane_positions, lane_vectors, flags = _lane_vectors(lanes, origin, rotate_mat)
    present = torch.from_numpy(np.flatnonzero(observed[:, h - 1]))
    if lane_positions.shape[0] and present.numel():
        dist = torch.linalg.vector_norm(
            lane_positions.unsqueeze(1) - positions[present, h - 1].unsqueeze(0), dim=-1
        )  # [L, P]
        lane_rows, agent_cols = torch.nonzero(dist < radius, as_tuple=True)
        lane_actor_index = torch.stack([lane_rows, present[agent_cols]])
    else:
        lane_actor_index = torch.zeros(2, 0, dtype=torch.int64)

    return Scene(
        scene_id=scene_id,
        source=source,
        positions=positions,
        padding_mask=torch.from_numpy(padding_mask),
        bos_mask=torch.from_numpy(bos_mask),
        rotate_angles=rotate_angles,
        agent_index=int(agent_index),
        av_index=int(av_index),
        lane_positions=lane_positions,
        lane_vectors=lane_vectors,
        is_intersections=flags[0],
        turn_directions=flags[1],
        traffic_controls=flags[2],
        lane_actor_index=lane_actor_index,
        origin=origin,
        theta=float(theta),
        timestamp=timestamp,
        meta=dict(meta or {}),
    )


def _lane_vectors(
    lanes: Lanes, origin: torch.Tensor, rotate_mat: torch.Tensor
) -> tuple[torch.Tensor, torch.Tensor, tuple[torch.Tensor, torch.Tensor, torch.Tensor]]:
    """All lanes' centerline segments in the scene frame, with per-segment flags."""
    # float32 before the shift, as HiVT casts each centerline
    points = torch.matmul(torch.from_numpy(lanes.points.astype(np.float32)) - origin, rotate_mat)
    counts = np.asarray(lanes.counts, dtype=np.int64)
    ends = np.cumsum(counts)
    # segment starts are every point but each lane's last; ends every point but each lane's first
    not_last = np.ones(points.shape[0], dtype=bool)
    not_last[ends - 1] = False
    not_first = np.ones_like(not_last)
    not_first[ends - counts] = False
    starts = points[torch.from_numpy(not_last)]
    segments = counts - 1

    def per_segment(values: np.ndarray, dtype: type) -> torch.Tensor:
        return torch.from_numpy(np.repeat(np.asarray(values, dtype=dtype), segments))

    return starts, points[torch.from_numpy(not_first)] - starts, (
        per_segment(lanes.is_intersection, np.bool_),
        per_segment(lanes.turn_direction, np.int64),
        per_segment(lanes.traffic_control, np.bool_),
    )
