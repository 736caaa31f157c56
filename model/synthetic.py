"""Generated Argoverse-like scenes: for tests, benchmarks and the offline demo.

Agents drive along curved lanes with smooth speed changes, some appear late or leave early,
so the scenes exercise every mask and are learnable (future motion follows the lanes).
Deterministic from the seed; the sizes default to the benchmark's (5-40 agents, 150-600
lane vectors).
"""

from __future__ import annotations

import numpy as np

from .preprocess import Lane, scene_from_world
from .scene import HISTORY_STEPS, STEP_SECONDS, TOTAL_STEPS, TURN_LEFT, TURN_NONE, TURN_RIGHT, Scene


def _lane_polyline(rng: np.random.Generator, segments: int) -> tuple[np.ndarray, np.ndarray, int]:
    """A constant-curvature lane through the scene area: dense points (every 0.25 m),
    its arc lengths, and its turn direction."""
    spacing = rng.uniform(1.0, 2.0)
    length = spacing * segments
    start = rng.uniform(-60.0, 60.0, size=2)
    h0 = rng.uniform(-np.pi, np.pi)
    curvature = rng.choice([0.0, 0.0, rng.uniform(-0.03, 0.03)])
    s = np.arange(0.0, length + 1e-9, 0.25)
    heading = h0 + curvature * s
    steps = np.stack([np.cos(heading), np.sin(heading)], axis=1) * 0.25
    pts = start + np.concatenate([[np.zeros(2)], np.cumsum(steps[:-1], axis=0)])
    turn = TURN_NONE if abs(curvature) < 0.01 else (TURN_LEFT if curvature > 0 else TURN_RIGHT)
    return pts, s, turn


def synthetic_scene(
    seed: int,
    scene_id: str | None = None,
    source: str = "SYN",
    agents: tuple[int, int] = (5, 40),
    lane_vectors: tuple[int, int] = (150, 600),
) -> Scene:
    """One generated scene; the same seed gives the same scene."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(agents[0], agents[1] + 1))
    total_vectors = int(rng.integers(lane_vectors[0], lane_vectors[1] + 1))
    num_lanes = int(rng.integers(4, 11))
    per_lane = np.full(num_lanes, total_vectors // num_lanes)
    per_lane[: total_vectors % num_lanes] += 1

    dense, lanes = [], []
    for segs in per_lane:
        pts, s, turn = _lane_polyline(rng, int(segs))
        dense.append((pts, s))
        idx = np.linspace(0, len(pts) - 1, int(segs) + 1).round().astype(int)
        lanes.append(
            Lane(
                centerline=pts[idx],
                is_intersection=bool(turn != TURN_NONE and rng.random() < 0.7),
                turn_direction=int(turn),
                traffic_control=bool(rng.random() < 0.3),
            )
        )

    t = np.arange(TOTAL_STEPS) * STEP_SECONDS
    tracks = np.zeros((n, TOTAL_STEPS, 2))
    for i in range(n):
        pts, s = dense[int(rng.integers(num_lanes))]
        v0 = rng.uniform(0.0, 15.0)
        accel = rng.uniform(-1.5, 1.5)
        travel = np.maximum(v0 * t + 0.5 * accel * t**2, 0.0)
        s0 = rng.uniform(0.0, max(s[-1] * 0.3, 1e-3))
        along = np.clip(s0 + travel, 0.0, s[-1])
        lateral = rng.normal(0.0, 0.3)
        xy = np.stack([np.interp(along, s, pts[:, 0]), np.interp(along, s, pts[:, 1])], axis=1)
        tangent = np.gradient(xy, axis=0)
        norm = np.linalg.norm(tangent, axis=1, keepdims=True)
        normal = np.where(norm > 1e-9, np.stack([-tangent[:, 1], tangent[:, 0]], axis=1) / np.maximum(norm, 1e-9), 0.0)
        tracks[i] = xy + lateral * normal + rng.normal(0.0, 0.02, size=xy.shape)

    observed = np.ones((n, TOTAL_STEPS), dtype=bool)
    for i in range(2, n):
        first = int(rng.choice([0, 0, 0, rng.integers(0, HISTORY_STEPS)]))
        last = int(rng.choice([TOTAL_STEPS, TOTAL_STEPS, rng.integers(HISTORY_STEPS - 2, TOTAL_STEPS + 1)]))
        observed[i, :first] = False
        observed[i, last:] = False
        if rng.random() < 0.1:  # a short dropout in the middle of the track
            gap = int(rng.integers(first, TOTAL_STEPS))
            observed[i, gap : gap + int(rng.integers(1, 4))] = False
        if not observed[i, :HISTORY_STEPS].any():
            observed[i, HISTORY_STEPS - 1] = True
    # The AV (row 0) must be moving for its heading to be defined.
    if np.linalg.norm(tracks[0, HISTORY_STEPS - 1] - tracks[0, HISTORY_STEPS - 2]) < 1e-3:
        tracks[0] = tracks[0] + np.outer(t, [1.0, 0.0])
    return scene_from_world(
        scene_id=scene_id or f"syn-{seed}",
        source=source,
        tracks=tracks,
        observed=observed,
        av_index=0,
        agent_index=1,
        lanes=lanes,
        timestamp=float(seed),
    )


def synthetic_scenes(count: int, seed: int = 0, **kwargs: object) -> list[Scene]:
    """``count`` generated scenes from consecutive seeds derived from ``seed``."""
    return [synthetic_scene(seed * 1_000_003 + i, **kwargs) for i in range(count)]  # type: ignore[arg-type]
