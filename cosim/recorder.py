"""Recording what each ego senses: context subscriptions read into numpy, windows cut from them.

Each ego holds a context subscription of radius ``radius`` for position and angle, for
vehicles and (if asked, from the first pedestrian on) persons; each track's type is read
once. Every step :meth:`FleetRecorder.record` reads all egos' results in one pass into flat
arrays (one row per ego and sensed agent). In batches of steps they become rows: SUMO's
compass angles become math headings, rows farther than ``radius`` from their ego are
dropped, jumps split tracks, then the optional missed detections and position noise, and
the rows go into a :class:`~fltp.cosim.windowing.PairRing` of the last 50 steps. Every
``stride`` steps it cuts one 5 s :class:`~fltp.cosim.extract.Window` per ego that was
recorded throughout it. There is no Python object per vehicle: per step the work is a few
``map`` passes (C loops) over libsumo's subscription results, then numpy on the arrays.

Every position is SUMO's own: the centre of the front bumper. It moves continuously along
the lanes, while a centre derived from it through the vehicle's angle jumps when the angle
does (a bus whose angle turns 59° in one step moves its derived centre 6 m); the sensing
radius, the recorded distance and the scene frame all refer to this one point.

A vehicle that teleports, or jumps farther than its class can move in 0.1 s
(:mod:`~fltp.cosim.sanity`), starts a new track id (``veh3#1``), so the jump never joins
one track; an ego that does so gets no window that spans it.
"""

from __future__ import annotations

import itertools
import operator
from collections.abc import Sequence
from dataclasses import dataclass, fields
from typing import Any

import numpy as np

from ..model.scene import TOTAL_STEPS
from .extract import Window
from .sanity import find_jumps, speed_bound
from .schema import STEP_LENGTH, ObjectType
from .windowing import PairRing

# libsumo/traci variable ids
_VAR_POSITION = 0x42
_VAR_ANGLE = 0x43
_VARS = (_VAR_POSITION, _VAR_ANGLE)  # the type is read once per track
_get_pos = operator.itemgetter(_VAR_POSITION)
_get_angle = operator.itemgetter(_VAR_ANGLE)
_BATCH_STEPS = 10  # steps read before they are turned into rows at the latest


@dataclass
class EgoRecorder:
    """The recording state of one ego (one client)."""

    ego: str
    slot: int  # row of this ego in the fleet's arrays
    joined_step: int
    joined_at: float
    left_step: int | None = None
    left_at: float | None = None
    break_step: int = -1  # last step its own track was cut (teleport or jump)

    @property
    def active(self) -> bool:
        return self.left_step is None


@dataclass(frozen=True, eq=False)
class Rows:
    """Sensed rows of one or more steps, all egos together, in step order."""

    step: np.ndarray  # [K] int64 simulation step
    slot: np.ndarray  # [K] int32 ego slot
    agent: np.ndarray  # [K] int64 track id
    xy: np.ndarray  # [K, 2] float64 front-bumper positions (noise applied)
    heading: np.ndarray  # [K] float64 math angle (rad), NaN where SUMO gives none
    otype: np.ndarray  # [K] int8 ObjectType code
    is_self: np.ndarray  # [K] bool: the row is the ego itself

    def __len__(self) -> int:
        return self.step.size

    @staticmethod
    def empty() -> Rows:
        z = np.zeros(0)
        return Rows(
            z.astype(np.int64), z.astype(np.int32), z.astype(np.int64), np.zeros((0, 2)), z, z.astype(np.int8),
            z.astype(bool),
        )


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
        self._ring = PairRing()
        self._track_of: dict[str, int] = {}  # SUMO id -> current track id
        self._names: list[str] = []  # track id -> name
        self._sumo_ids: list[str] = []  # track id -> SUMO id
        self._epochs: dict[str, int] = {}
        self._type_info: dict[str, tuple[int, float]] = {}  # type id -> (object type code, speed bound)
        self.jumps = 0  # tracks split at a jump
        self.teleports = 0  # teleports begun (each starts a new track)
        self._self_track = np.zeros(0, dtype=np.int64)  # slot -> the ego's own current track id
        self._pending: list[Rows] = []
        self._raw: list[tuple[int, np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []  # read, not yet drained
        # persons are subscribed once the first one walks (none in most road scenarios)
        self._persons_on = False
        self._track_code = np.zeros(0, dtype=np.int8)  # track id -> ObjectType code
        self._track_bound = np.zeros(0)  # track id -> speed bound (m/s)
        self._last_step = np.zeros(0, dtype=np.int64)  # track id -> step of its last row, -1: none
        self._last_xy = np.zeros((0, 2))  # track id -> its last true position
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
        self._new_tracks([ego])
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
        self.teleports += len(ids)
        for vid in ids:
            self._epochs[vid] = self._epochs.get(vid, 0) + 1
            self._track_of.pop(vid, None)
            rec = self.egos.get(vid)
            if rec is not None:
                self._drain()  # the rows read so far know the ego by its old track
                rec.break_step = step
                self._new_tracks([vid])
                self._self_track[rec.slot] = self._track_of[vid]

    @property
    def active(self) -> list[EgoRecorder]:
        return list(self._active)

    def track_name(self, track: int) -> str:
        return self._names[track]

    @property
    def num_tracked(self) -> int:
        """Road users (SUMO ids) recorded so far."""
        return len(set(self._sumo_ids))

    # ------------------------------------------------------------------ per step

    def _track(self, vid: str) -> int:
        t = self._track_of.get(vid)
        if t is None:
            t = len(self._names)
            epoch = self._epochs.get(vid, 0)
            self._names.append(vid if epoch == 0 else f"{vid}#{epoch}")
            self._sumo_ids.append(vid)
            self._track_of[vid] = t
            self._grow(t)
        return t

    def _grow(self, track: int) -> None:
        if track < self._track_code.size:
            return
        grow = max(1024, self._track_code.size)
        self._track_code = np.concatenate([self._track_code, np.zeros(grow, np.int8)])
        self._track_bound = np.concatenate([self._track_bound, np.zeros(grow)])
        self._last_step = np.concatenate([self._last_step, np.full(grow, -1, np.int64)])
        self._last_xy = np.concatenate([self._last_xy, np.zeros((grow, 2))])

    def _new_tracks(self, keys: list[str]) -> None:
        """Give unseen SUMO ids a track id, reading their type once (class and speed bound)."""
        sumo, info = self.sumo, self._type_info
        for key in keys:
            if key in self._track_of:
                continue
            track = self._track(key)
            try:
                type_id = sumo.vehicle.getTypeID(key)
            except Exception:  # noqa: BLE001 - not a vehicle: a person (a rare case, so no id list per step)
                type_id = sumo.person.getTypeID(key)
            if type_id not in info:
                vclass = sumo.vehicletype.getVehicleClass(type_id)
                info[type_id] = (ObjectType.from_vclass(vclass).code, speed_bound(vclass))
            self._track_code[track], self._track_bound[track] = info[type_id]

    def record(self, step: int) -> None:
        """Read every active ego's subscription results for the step just simulated.

        Only what must be read now is: the results, and a track id for every SUMO id while
        the vehicle still exists. The rest (centres, noise, the ring) runs on batches of
        steps, when windows or rows are asked for."""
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
        try:  # C-level loops only: no bytecode per row
            agent = np.fromiter(map(self._track_of.get, keys), np.int64, count=k)
        except TypeError:  # a SUMO id without a track yet (get gave None)
            self._new_tracks([key for key in keys if key not in self._track_of])
            agent = np.fromiter(map(self._track_of.__getitem__, keys), np.int64, count=k)
        self._raw.append((
            step,
            np.repeat(self._slots_of(self._active), counts),
            agent,
            np.fromiter(itertools.chain.from_iterable(map(_get_pos, values)), np.float64, count=2 * k),
            np.fromiter(map(_get_angle, values), np.float64, count=k),
        ))
        if len(self._raw) >= _BATCH_STEPS:
            self._drain()

    def _drain(self) -> None:
        """Turn the steps read since the last drain into rows: headings, the radius at the
        recorded point, jumps, types, missed detections and noise; write them into the ring
        (and keep them with ``keep_rows``)."""
        raw, self._raw = self._raw, []
        if not raw:
            return
        steps, slot, agent, pos, angle = zip(*raw)
        slot, agent, compass = np.concatenate(slot), np.concatenate(agent), np.concatenate(angle)
        k = agent.size
        step = np.repeat(np.array(steps, dtype=np.int64), [a.size for a in angle])
        xy = np.concatenate(pos).reshape(k, 2)
        # compass degrees (0 = north, clockwise) -> math radians; SUMO's invalid value -> NaN
        heading = np.where(np.abs(compass) <= 360.0, (np.pi / 2 - np.radians(compass) + np.pi) % (2 * np.pi) - np.pi, np.nan)
        is_self = agent == self._self_track[slot]
        inside = _within_radius(step, slot, xy, is_self, self.radius)
        if not inside.all():
            step, slot, agent, xy, heading, is_self = (a[inside] for a in (step, slot, agent, xy, heading, is_self))
        jump_tracks, jump_steps = find_jumps(agent, step, xy, self._track_bound, self._last_step, self._last_xy)
        if jump_tracks.size:
            agent = self._split(agent, step, jump_tracks, jump_steps)
        otype = self._track_code[agent]
        if self.miss_rate > 0 or self.position_noise > 0:
            keep = np.ones(agent.size, dtype=bool)
            if self.miss_rate > 0:
                keep = is_self | (self.rng.random(agent.size) >= self.miss_rate)
            if self.position_noise > 0:
                noise = self.rng.normal(0.0, self.position_noise, size=(agent.size, 2))
                xy = xy + np.where(is_self[:, None], 0.0, noise)
            if not keep.all():
                step, slot, agent, xy, heading, otype, is_self = (
                    a[keep] for a in (step, slot, agent, xy, heading, otype, is_self)
                )
        self._ring.put(range(steps[0], steps[-1] + 1), step, slot, agent, xy, heading)
        if self.keep_rows:
            self._pending.append(Rows(step, slot, agent, xy, heading, otype, is_self))

    def _split(self, agent: np.ndarray, step: np.ndarray, tracks: np.ndarray, at: np.ndarray) -> np.ndarray:
        """New track ids for the rows of ``tracks`` from the jump steps ``at`` on (in step order)."""
        out = agent.copy()
        current = {}  # original track -> the id its SUMO id has now
        for t, s in zip(tracks.tolist(), at.tolist()):
            vid = self._sumo_ids[t]
            was = current.get(t, t)
            self._epochs[vid] = self._epochs.get(vid, 0) + 1
            new = len(self._names)
            self._names.append(f"{vid}#{self._epochs[vid]}")
            self._sumo_ids.append(vid)
            self._grow(new)
            if self._track_of.get(vid) == was:  # later reads of the SUMO id join the new track
                self._track_of[vid] = new
            self._track_code[new], self._track_bound[new] = self._track_code[t], self._track_bound[t]
            self._last_step[new], self._last_xy[new] = self._last_step[t], self._last_xy[t]
            out[(agent == t) & (step >= s)] = new
            current[t] = new
            rec = self.egos.get(vid)
            if rec is not None and int(self._self_track[rec.slot]) == was:
                rec.break_step = max(rec.break_step, s)
                self._self_track[rec.slot] = new
            self.jumps += 1
        return out

    def _slots_of(self, active: list[EgoRecorder]) -> np.ndarray:
        if self._slots_cache[0] is not active or len(self._slots_cache[1]) != len(active):
            self._slots_cache = (active, np.array([r.slot for r in active], dtype=np.int32))
        return self._slots_cache[1]

    def take_rows(self) -> Rows:
        """The rows recorded since the last call (only with ``keep_rows``), for the raw tracks."""
        self._drain()
        pending, self._pending = self._pending, []
        if len(pending) == 1:
            return pending[0]
        if not pending:
            return Rows.empty()
        return Rows(*(np.concatenate([getattr(r, f.name) for r in pending]) for f in fields(Rows)))

    # ------------------------------------------------------------------ windows

    def windows(self, step: int, begin_time: float) -> list[Window]:
        """The windows ending at ``step`` of every ego recorded throughout them."""
        self._drain()
        start = step - TOTAL_STEPS + 1
        eligible = {r.slot: r for r in self._active if r.joined_step <= start and r.break_step < start}
        cuts = self._ring.cut(step, [(slot, int(self._self_track[slot])) for slot in eligible])
        names = self._names
        t0 = begin_time + start * STEP_LENGTH
        return [
            Window(
                ego=eligible[c.slot].ego,
                start_step=start,
                t0=t0,
                agent_ids=tuple(map(names.__getitem__, c.tracks.tolist())),
                types=self._track_code[c.tracks],
                tracks=c.xy,
                observed=c.observed,
                headings=c.heading,
            )
            for c in cuts
        ]


def _within_radius(step: np.ndarray, slot: np.ndarray, xy: np.ndarray, is_self: np.ndarray, radius: float) -> np.ndarray:
    """[K] rows within ``radius`` of their ego's own row of the same step (rows come grouped
    by step and ego); a group without the ego's row (it is teleporting) is dropped."""
    change = np.ones(step.size, dtype=bool)
    change[1:] = (step[1:] != step[:-1]) | (slot[1:] != slot[:-1])
    group = np.cumsum(change) - 1
    ego_xy = np.full((int(group[-1]) + 1 if group.size else 0, 2), np.inf)
    ego_xy[group[is_self]] = xy[is_self]
    d = xy - ego_xy[group]
    return d[:, 0] ** 2 + d[:, 1] ** 2 <= radius * radius
