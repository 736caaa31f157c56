"""Recording what each ego senses: context subscriptions read into numpy, windows cut from them.

Each ego holds a context subscription of radius ``radius`` for position and angle, for
vehicles and (if asked, from the first pedestrian on) persons; each track's type and length
are read once. Every step :meth:`FleetRecorder.record` reads all egos'
results in one pass into flat arrays (one row per ego and sensed agent), converts SUMO's
front-bumper positions and compass angles to vehicle centres and math headings, applies the
optional missed detections and position noise, and keeps the last 50 steps. Every ``stride``
steps it cuts one 5 s :class:`~fltp.cosim.extract.Window` per ego that was recorded
throughout it. There is no Python object per vehicle: per step the work is a few ``map``
passes (C loops) over libsumo's subscription results, then numpy on the arrays.

A vehicle that teleports starts a new track id (``veh3#1``), so its jump never joins one
track; an ego that teleports gets no window that spans the jump.
"""

from __future__ import annotations

import itertools
import operator
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..model.scene import TOTAL_STEPS
from .extract import Window
from .schema import STEP_LENGTH, ObjectType

# libsumo/traci variable ids
_VAR_POSITION = 0x42
_VAR_ANGLE = 0x43
_VARS = (_VAR_POSITION, _VAR_ANGLE)  # the type is read once per track
_get_pos = operator.itemgetter(_VAR_POSITION)
_get_angle = operator.itemgetter(_VAR_ANGLE)


@dataclass
class EgoRecorder:
    """The recording state of one ego (one client)."""

    ego: str
    slot: int  # row of this ego in the fleet's arrays
    joined_step: int
    joined_at: float
    left_step: int | None = None
    left_at: float | None = None
    break_step: int = -1  # last step its own track was cut (teleport)

    @property
    def active(self) -> bool:
        return self.left_step is None


@dataclass(frozen=True, eq=False)
class StepRows:
    """One step's sensed rows, all egos together."""

    step: int
    slot: np.ndarray  # [K] int32 ego slot
    agent: np.ndarray  # [K] int64 track id
    xy: np.ndarray  # [K, 2] float64 centres (noise applied)
    heading: np.ndarray  # [K] float64 math angle (rad)
    otype: np.ndarray  # [K] int8 ObjectType code
    is_self: np.ndarray  # [K] bool: the row is the ego itself


class FleetRecorder:
    """Reads the context subscriptions of all egos every step and cuts windows."""

    def __init__(
        self,
        sumo: Any,
        radius: float,
        persons: bool = True,
        position_noise: float = 0.0,
        miss_rate: float = 0.0,
        seed: int = 0,
        keep_rows: bool = False,
    ) -> None:
        self.sumo = sumo
        self.radius = float(radius)
        self.persons = persons
        self.position_noise = float(position_noise)
        self.miss_rate = float(miss_rate)
        self.rng = np.random.default_rng([int(seed), 0xD7EC7])
        self.keep_rows = keep_rows
        self.egos: dict[str, EgoRecorder] = {}
        self._active: list[EgoRecorder] = []
        self._buffer: deque[StepRows] = deque(maxlen=TOTAL_STEPS)
        self._track_of: dict[str, int] = {}  # SUMO id -> current track id
        self._names: list[str] = []  # track id -> name
        self._epochs: dict[str, int] = {}
        self._type_info: dict[str, tuple[int, float]] = {}  # type id -> (object type code, length)
        self._self_track = np.zeros(0, dtype=np.int64)  # slot -> the ego's own current track id
        self._pending: list[StepRows] = []
        # persons are subscribed once the first one walks (none in most road scenarios)
        self._persons_on = False
        self._track_code = np.zeros(0, dtype=np.int8)  # track id -> ObjectType code
        self._track_length = np.zeros(0)  # track id -> length (m)
        self._slots_cache: tuple[list[EgoRecorder] | None, np.ndarray] = (None, np.zeros(0, np.int32))

    # ------------------------------------------------------------------ egos

    def add_ego(self, ego: str, step: int, time: float) -> EgoRecorder:
        tc = self.sumo.constants
        self.sumo.vehicle.subscribeContext(ego, tc.CMD_GET_VEHICLE_VARIABLE, self.radius, list(_VARS))
        if self._persons_on:
            self.sumo.vehicle.subscribeContext(ego, tc.CMD_GET_PERSON_VARIABLE, self.radius, list(_VARS))
        rec = EgoRecorder(ego=ego, slot=len(self.egos), joined_step=step, joined_at=time)
        self.egos[ego] = rec
        self._active.append(rec)
        self._new_tracks([ego], frozenset())
        self._self_track = np.append(self._self_track, self._track_of[ego])
        return rec

    def remove_ego(self, ego: str, step: int, time: float) -> None:
        rec = self.egos.get(ego)
        if rec is None or not rec.active:
            return
        rec.left_step, rec.left_at = step, time
        self._active = [r for r in self._active if r.ego != ego]

    def teleported(self, ids: Sequence[str], step: int) -> None:
        """Start new track ids for vehicles that began a teleport this step."""
        for vid in ids:
            self._epochs[vid] = self._epochs.get(vid, 0) + 1
            self._track_of.pop(vid, None)
            rec = self.egos.get(vid)
            if rec is not None:
                rec.break_step = step
                self._new_tracks([vid], frozenset())
                self._self_track[rec.slot] = self._track_of[vid]

    @property
    def active(self) -> list[EgoRecorder]:
        return list(self._active)

    def track_name(self, track: int) -> str:
        return self._names[track]

    # ------------------------------------------------------------------ per step

    def _track(self, vid: str) -> int:
        t = self._track_of.get(vid)
        if t is None:
            t = len(self._names)
            epoch = self._epochs.get(vid, 0)
            self._names.append(vid if epoch == 0 else f"{vid}#{epoch}")
            self._track_of[vid] = t
        return t

    def _new_tracks(self, keys: list[str], person_keys: frozenset[str]) -> None:
        """Give unseen SUMO ids a track id, reading their type once (class and length)."""
        sumo, info = self.sumo, self._type_info
        for key in keys:
            if key in self._track_of:
                continue
            track = self._track(key)
            domain = sumo.person if key in person_keys else sumo.vehicle
            try:
                type_id = domain.getTypeID(key)
            except Exception:  # noqa: BLE001 - a person whose id is not a vehicle's
                type_id = (sumo.person if domain is sumo.vehicle else sumo.vehicle).getTypeID(key)
            if type_id not in info:
                info[type_id] = (
                    ObjectType.from_vclass(sumo.vehicletype.getVehicleClass(type_id)).code,
                    float(sumo.vehicletype.getLength(type_id)),
                )
            code, length = info[type_id]
            if track >= self._track_code.size:
                grow = max(1024, self._track_code.size)
                self._track_code = np.concatenate([self._track_code, np.zeros(grow, np.int8)])
                self._track_length = np.concatenate([self._track_length, np.zeros(grow)])
            self._track_code[track] = code
            self._track_length[track] = length

    def record(self, step: int) -> StepRows:
        """Read every active ego's subscription results for the step just simulated."""
        if self.persons and not self._persons_on and self.sumo.person.getIDCount() > 0:
            self._persons_on = True
            tc = self.sumo.constants
            for rec in self._active:
                self.sumo.vehicle.subscribeContext(rec.ego, tc.CMD_GET_PERSON_VARIABLE, self.radius, list(_VARS))
        get = self.sumo.vehicle.getContextSubscriptionResults
        counts, values, keys = [], [], []
        for rec in self._active:
            res = get(rec.ego)
            counts.append(len(res))
            keys.extend(res)
            values.extend(res.values())
        k = len(keys)
        slots = np.repeat(self._slots_of(self._active), counts)
        if k == 0:
            rows = StepRows(step, slots, np.zeros(0, np.int64), np.zeros((0, 2)), np.zeros(0), np.zeros(0, np.int8), np.zeros(0, bool))
            self._buffer.append(rows)
            return rows
        track_of = self._track_of
        agent_list = list(map(track_of.get, keys))  # C-level loops only: no bytecode per row
        if None in agent_list:
            persons = frozenset(self.sumo.person.getIDList()) if self.persons else frozenset()
            self._new_tracks([key for key, a in zip(keys, agent_list) if a is None], persons)
            agent_list = list(map(track_of.__getitem__, keys))
        agent = np.array(agent_list, dtype=np.int64)
        pos = np.fromiter(itertools.chain.from_iterable(map(_get_pos, values)), np.float64, count=2 * k)
        flat = np.empty((k, 3))
        flat[:, :2] = pos.reshape(k, 2)
        flat[:, 2] = np.fromiter(map(_get_angle, values), np.float64, count=k)
        compass = np.radians(flat[:, 2])
        length = self._track_length[agent]
        # compass heading (0 = north, clockwise) -> unit vector (sin, cos); front bumper -> centre
        xy = flat[:, :2] - (0.5 * length)[:, None] * np.stack([np.sin(compass), np.cos(compass)], axis=1)
        heading = np.pi / 2 - compass
        otype = self._track_code[agent]
        is_self = agent == self._self_track[slots]
        if self.miss_rate > 0 or self.position_noise > 0:
            keep = np.ones(k, dtype=bool)
            if self.miss_rate > 0:
                keep = is_self | (self.rng.random(k) >= self.miss_rate)
            if self.position_noise > 0:
                noise = self.rng.normal(0.0, self.position_noise, size=(k, 2))
                xy = xy + np.where(is_self[:, None], 0.0, noise)
            if not keep.all():
                slots, agent, xy, heading, otype, is_self = (a[keep] for a in (slots, agent, xy, heading, otype, is_self))
        rows = StepRows(step, slots, agent, xy, heading, otype, is_self)
        self._buffer.append(rows)
        if self.keep_rows:
            self._pending.append(rows)
        return rows

    def _slots_of(self, active: list[EgoRecorder]) -> np.ndarray:
        if self._slots_cache[0] is not active or len(self._slots_cache[1]) != len(active):
            self._slots_cache = (active, np.array([r.slot for r in active], dtype=np.int32))
        return self._slots_cache[1]

    def take_rows(self) -> list[StepRows]:
        """The rows recorded since the last call (only with ``keep_rows``), for the raw tracks."""
        rows, self._pending = self._pending, []
        return rows

    # ------------------------------------------------------------------ windows

    def windows(self, step: int, begin_time: float) -> list[Window]:
        """The windows ending at ``step`` of every ego recorded throughout them."""
        if len(self._buffer) < TOTAL_STEPS or self._buffer[-1].step != step:
            return []
        start = step - TOTAL_STEPS + 1
        if self._buffer[0].step != start:
            return []
        eligible = [r for r in self._active if r.joined_step <= start and r.break_step < start]
        if not eligible:
            return []
        chunks = list(self._buffer)
        lens = [len(c.slot) for c in chunks]
        slot = np.concatenate([c.slot for c in chunks])
        order = np.argsort(slot, kind="stable")  # by ego, then step (chunks are in step order)
        slot = slot[order]
        agent = np.concatenate([c.agent for c in chunks])[order]
        xy = np.concatenate([c.xy for c in chunks])[order]
        otype = np.concatenate([c.otype for c in chunks])[order]
        is_self = np.concatenate([c.is_self for c in chunks])[order]
        tstep = np.repeat(np.arange(TOTAL_STEPS, dtype=np.int64), lens)[order]
        want = np.array([r.slot for r in eligible], dtype=np.int32)
        lo = np.searchsorted(slot, want, side="left")
        hi = np.searchsorted(slot, want, side="right")
        out = []
        t0 = begin_time + start * STEP_LENGTH
        for rec, a, b in zip(eligible, lo, hi):
            if b - a < TOTAL_STEPS:
                continue
            ag, st = agent[a:b], tstep[a:b]
            own = is_self[a:b]
            if int(own.sum()) != TOTAL_STEPS:
                continue  # the ego itself was not recorded at every step
            ego_track = int(ag[own][0])
            uniq, row = np.unique(ag, return_inverse=True)
            n = uniq.size
            ego_row = int(np.searchsorted(uniq, ego_track))
            # move the ego to row 0
            perm = np.arange(n)
            perm[0], perm[ego_row] = ego_row, 0
            inv = np.empty(n, dtype=np.int64)
            inv[perm] = np.arange(n)
            row = inv[row.reshape(-1)]
            tracks = np.zeros((n, TOTAL_STEPS, 2))
            observed = np.zeros((n, TOTAL_STEPS), dtype=bool)
            tracks[row, st] = xy[a:b]
            observed[row, st] = True
            types = np.zeros(n, dtype=np.int8)
            types[row] = otype[a:b]
            names = self._names
            out.append(
                Window(
                    ego=rec.ego,
                    start_step=start,
                    t0=t0,
                    agent_ids=tuple(names[int(t)] for t in uniq[perm]),
                    types=types,
                    tracks=tracks,
                    observed=observed,
                )
            )
        return out
