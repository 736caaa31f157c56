"""Recorded windows to scenes: pure and SUMO-free, so it runs in a process pool.

A :class:`Window` is what one ego saw over 5 s (world frame, 10 Hz): its own track (row 0)
and every agent inside its sensing radius. :func:`window_to_scene` picks the target agent
as Argoverse picked its "AGENT" (seen through the whole window, preferring non-trivial
motion), drops agents not seen in the first 20 steps, selects the lanes around the agents
present at the current step, and builds the scene with :func:`fltp.model.scene_from_world`,
the one preprocessing every producer uses, handing it SUMO's headings
(:func:`frame_headings`) so the frame and ``rotate_angles`` do not depend on displacements.
:class:`SceneExtractor` does this for many windows, in this process or in worker processes.
"""

from __future__ import annotations

import multiprocessing as mp
import zlib
from collections.abc import Iterator, Sequence
from concurrent.futures import Future, ProcessPoolExecutor
from contextlib import contextmanager
from dataclasses import dataclass, fields
from typing import Final

import numpy as np
import torch

from ..model.preprocess import scene_from_world
from ..model.scene import HISTORY_STEPS, LOCAL_RADIUS, TOTAL_STEPS, Scene
from .lanes import LaneMap
from .schema import CosimError, TargetConfig


@dataclass(frozen=True, eq=False)
class Window:
    """One ego's recording over one 5 s window, in world coordinates. Row 0 is the ego."""

    ego: str
    start_step: int  # simulation step of window step 0
    t0: float  # SUMO time of window step 0 (s): the scene's timestamp
    agent_ids: tuple[str, ...]  # [N] track ids (a teleport starts a new one: "veh3#1")
    types: np.ndarray  # [N] int8 ObjectType codes
    tracks: np.ndarray  # [N, 50, 2] float64 positions (SUMO's: front bumper), zeros where unseen
    observed: np.ndarray  # [N, 50] bool
    #: [N, 50] float64 math angle (rad) the simulator reports, NaN where unseen or unknown;
    #: None: headings from displacements only
    headings: np.ndarray | None = None

    def __post_init__(self) -> None:
        n = len(self.agent_ids)
        if self.tracks.shape != (n, TOTAL_STEPS, 2) or self.observed.shape != (n, TOTAL_STEPS):
            raise CosimError(
                f"window of ego {self.ego!r} at step {self.start_step}: tracks {self.tracks.shape} and observed "
                f"{self.observed.shape} must be [{n}, {TOTAL_STEPS}, 2] and [{n}, {TOTAL_STEPS}]"
            )
        if self.headings is not None and self.headings.shape != (n, TOTAL_STEPS):
            raise CosimError(
                f"window of ego {self.ego!r} at step {self.start_step}: headings {self.headings.shape} must be "
                f"[{n}, {TOTAL_STEPS}]"
            )

    @property
    def scene_id(self) -> str:
        return f"{self.ego}@{self.start_step:07d}"


#: a displacement shorter than this (m) says nothing about a heading (a stopped vehicle's jitter)
MIN_HEADING_DISPLACEMENT: Final = 0.5


def frame_headings(window: Window) -> np.ndarray:
    """[N] world heading (rad) of each agent at its last observed history step: the
    simulator's angle there, else the direction of its last displacement of at least
    :data:`MIN_HEADING_DISPLACEMENT` within the history, else NaN (the scene then falls back to
    Argoverse's last-two-steps rule).

    Argoverse has no headings and takes the last step's displacement; a vehicle waiting at a
    red light then faces east. SUMO knows each vehicle's heading, so its scenes use it."""
    obs = window.observed[:, :HISTORY_STEPS]  # [N, 20]
    n = obs.shape[0]
    steps = np.arange(HISTORY_STEPS)
    last = np.where(obs, steps, -1).max(axis=1)  # [N]
    rows = np.arange(n)
    out = np.full(n, np.nan)
    if window.headings is not None:
        out = np.where(last >= 0, window.headings[rows, np.maximum(last, 0)], np.nan)
    missing = np.flatnonzero(~np.isfinite(out) & (last >= 0))
    for i in missing.tolist():  # rare: persons without an angle, hand-made windows
        seen = np.flatnonzero(obs[i])
        d = window.tracks[i, seen[-1]] - window.tracks[i, seen[:-1]]  # [S-1, 2] to each earlier step
        far = np.flatnonzero(np.hypot(d[:, 0], d[:, 1]) >= MIN_HEADING_DISPLACEMENT)
        if far.size:
            dx, dy = d[far[-1]]
            out[i] = np.arctan2(dy, dx)
    return out


def target_scores(tracks: np.ndarray, cfg: TargetConfig) -> np.ndarray:
    """[C] motion score of candidate tracks [C, 50, 2] (all steps observed): heading change,
    sideways offset from the initial heading and speed change, weighted by ``cfg``."""
    c = tracks.shape[0]
    if c == 0:
        return np.zeros(0)
    first = tracks[:, 10] - tracks[:, 0]  # [C, 2] motion over the first second
    last = tracks[:, -1] - tracks[:, -11]
    h0 = np.arctan2(first[:, 1], first[:, 0])
    h1 = np.arctan2(last[:, 1], last[:, 0])
    moving = (np.linalg.norm(first, axis=1) > 0.5) & (np.linalg.norm(last, axis=1) > 0.5)
    turn = np.where(moving, np.abs((h1 - h0 + np.pi) % (2 * np.pi) - np.pi), 0.0)
    u0 = np.stack([np.cos(h0), np.sin(h0)], axis=1)  # [C, 2]
    rel = tracks - tracks[:, :1]  # [C, 50, 2]
    lateral = np.abs(rel[..., 0] * u0[:, None, 1] - rel[..., 1] * u0[:, None, 0]).max(axis=1)
    lateral = np.where(np.linalg.norm(first, axis=1) > 0.5, lateral, 0.0)
    speed = np.linalg.norm(tracks[:, 5:] - tracks[:, :-5], axis=-1) / 0.5  # [C, 45] over 0.5 s
    dspeed = speed.max(axis=1) - speed.min(axis=1)
    return cfg.turn_weight * turn + cfg.lateral_weight * np.minimum(lateral, 10.0) + cfg.speed_weight * dspeed


def choose_target(window: Window, cfg: TargetConfig) -> int | None:
    """Row of the target agent, or None when no agent but the ego is seen throughout
    (or the best ``interesting`` candidate scores below ``cfg.min_score``)."""
    full = window.observed.all(axis=1)
    full[0] = False
    cand = np.nonzero(full)[0]
    if cand.size == 0:
        return None
    tr = window.tracks[cand]
    travel = np.linalg.norm(np.diff(tr, axis=1), axis=-1).sum(axis=1)
    movers = travel >= cfg.min_travel
    if cfg.policy == "random":
        pool = cand[movers] if movers.any() else cand
        rng = np.random.default_rng(zlib.crc32(window.scene_id.encode()))
        return int(pool[rng.integers(pool.size)])
    if cfg.policy == "longest":
        return int(cand[np.argmax(travel)])
    if cfg.policy == "nearest":
        d = np.linalg.norm(tr[:, HISTORY_STEPS - 1] - window.tracks[0, HISTORY_STEPS - 1], axis=1)
        d = np.where(movers, d, d + 1e6) if movers.any() else d
        return int(cand[np.argmin(d)])
    score = target_scores(tr, cfg)
    if movers.any():
        score = np.where(movers, score, -np.inf)
    best = int(np.argmax(score))
    if score[best] < cfg.min_score:
        return None
    return int(cand[best])


def window_to_scene(
    window: Window,
    lane_map: LaneMap,
    source: str,
    target: TargetConfig = TargetConfig(),
    radius: float = LOCAL_RADIUS,
) -> Scene | None:
    """The scene of one window, or None when it has no usable target agent."""
    keep = window.observed[:, :HISTORY_STEPS].any(axis=1)
    keep[0] = True
    if not keep.all():
        rows = np.nonzero(keep)[0]
        window = Window(
            ego=window.ego,
            start_step=window.start_step,
            t0=window.t0,
            agent_ids=tuple(window.agent_ids[i] for i in rows),
            types=window.types[rows],
            tracks=window.tracks[rows],
            observed=window.observed[rows],
            headings=None if window.headings is None else window.headings[rows],
        )
    agent = choose_target(window, target)
    if agent is None:
        return None
    present = window.observed[:, HISTORY_STEPS - 1]
    lanes = lane_map.lanes(lane_map.select(window.tracks[present, HISTORY_STEPS - 1], radius))
    return scene_from_world(
        scene_id=f"{source}/{window.scene_id}",
        source=source,
        tracks=window.tracks,
        observed=window.observed,
        av_index=0,
        agent_index=agent,
        lanes=lanes,
        radius=radius,
        timestamp=window.t0,
        meta={"ego": window.ego, "target": window.agent_ids[agent]},
        headings=frame_headings(window),
    )


@contextmanager
def single_thread() -> Iterator[None]:
    """Run torch on one thread: scene tensors are tiny, and a thread pool waiting on busy cores
    makes each small op take milliseconds."""
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        yield
    finally:
        torch.set_num_threads(before)


def windows_to_scenes(
    windows: Sequence[Window], lane_map: LaneMap, source: str, target: TargetConfig = TargetConfig()
) -> list[Scene]:
    """Scenes of the windows that have a target, in order."""
    scenes = []
    with single_thread():
        for w in windows:
            s = window_to_scene(w, lane_map, source, target)
            if s is not None:
                scenes.append(s)
    return scenes


# ---------------------------------------------------------------------------- pool

_WORKER: dict[str, object] = {}


def _init_worker(lane_map: LaneMap, source: str, target: TargetConfig) -> None:
    torch.set_num_threads(1)
    _WORKER.update(lane_map=lane_map, source=source, target=target)


def _work(windows: Sequence[Window]) -> list[dict]:
    scenes = windows_to_scenes(windows, _WORKER["lane_map"], _WORKER["source"], _WORKER["target"])  # type: ignore[arg-type]
    return [_to_plain(s) for s in scenes]


def _to_plain(scene: Scene) -> dict:
    """A scene as numpy arrays and plain values: tensors would travel back as shared-memory
    file handles, which run out when thousands of scenes cross at once."""
    return {
        f.name: (v.numpy() if isinstance(v, torch.Tensor) else v)
        for f in fields(scene)
        for v in (getattr(scene, f.name),)
    }


def _from_plain(batch: list[dict]) -> list[Scene]:
    return [Scene(**d) for d in batch]


class SceneExtractor:
    """Turns windows into scenes, here (``workers=0``) or in ``workers`` processes.

    :meth:`submit` returns a future of the scenes of a batch of windows; the futures of a
    pool complete in the background while the simulation steps on.
    """

    def __init__(self, lane_map: LaneMap, source: str, target: TargetConfig = TargetConfig(), workers: int = 0):
        self.lane_map, self.source, self.target, self.workers = lane_map, source, target, workers
        self._pool: ProcessPoolExecutor | None = None
        if workers > 0:
            self._pool = ProcessPoolExecutor(
                max_workers=workers,
                mp_context=mp.get_context("spawn"),  # never fork a process that holds libsumo and torch threads
                initializer=_init_worker,
                initargs=(lane_map, source, target),
            )

    def extract(self, windows: Sequence[Window]) -> list[Scene]:
        return windows_to_scenes(windows, self.lane_map, self.source, self.target)

    def submit(self, windows: Sequence[Window]) -> Future[list[Scene]]:
        if self._pool is None:
            fut: Future[list[Scene]] = Future()
            try:
                fut.set_result(self.extract(windows))
            except BaseException as exc:  # noqa: BLE001 - handed to the caller via the future
                fut.set_exception(exc)
            return fut
        plain = self._pool.submit(_work, list(windows))
        fut = Future()

        def done(f: Future) -> None:
            try:
                fut.set_result(_from_plain(f.result()))
            except BaseException as exc:  # noqa: BLE001 - handed to the caller via the future
                fut.set_exception(exc)

        plain.add_done_callback(done)
        return fut

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=False)
            self._pool = None
