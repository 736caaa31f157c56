"""Recording what each ego senses: context subscriptions read into numpy, windows cut from them.

Each ego holds a context subscription of radius ``radius`` for position and angle, for
vehicles and (if asked, from the first pedestrian on) persons; each track's type and length
are read once. Every step :meth:`FleetRecorder.record` reads all egos'
results in one pass into flat arrays (one row per ego and sensed agent), converts SUMO's
front-bumper positions and compass angles to vehicle centres and math headings, applies the
optional missed detections and position noise, and writes the rows into a
:class:`~fltp.cosim.windowing.PairRing` of the last 50 steps. Every ``stride`` steps it cuts
one 5 s :class:`~fltp.cosim.extract.Window` per ego that was recorded throughout it. There
is no Python object per vehicle: per step the work is a few ``map`` passes (C loops) over
libsumo's subscription results, then numpy on the arrays.

A vehicle that teleports starts a new track id (``veh3#1``), so its jump never joins one
track; an ego that teleports gets no window that spans the jump.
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
    break_step: int = -1  # last step its own track was cut (teleport)

    @property
    def active(self) -> bool:
        return self.left_step is None


@dataclass(frozen=True, eq=False)
class Rows:
    """Sensed rows of one or more steps, all egos together, in step order."""

    step: np.ndarray  # [K] int64 simulation step
    slot: np.ndarray  # [K] int32 ego slot
    agent: np.ndarray  # [K] int64 track id
    xy: np.ndarray  # [K, 2] float64 centres (noise applied)
    heading: np.ndarray  # [K] float64 math angle (rad)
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
        self._epochs: dict[str, int] = {}
        self._type_info: dict[str, tuple[int, float]] = {}  # type id -> (object type code, length)
        self._self_track = np.zeros(0, dtype=np.int64)  # slot -> the ego's own current track id
        self._pending: list[Rows] = []
        self._raw: list[tuple[int, np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []  # read, not yet drained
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

    # ------------------------------------------------------------------ per step

    def _track(self, vid: str) -> int:
        t = self._track_of.get(vid)
        if t is None:
            t = len(self._names)
            epoch = self._epochs.get(vid, 0)
            self._names.append(vid if epoch == 0 else f"{vid}#{epoch}")
            self._track_of[vid] = t
        return t

    def _new_tracks(self, keys: list[str]) -> None:
        """Give unseen SUMO ids a track id, reading their type once (class and length)."""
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
        """Turn the steps read since the last drain into rows: centres, headings, types,
        missed detections and noise; write them into the ring (and keep them with ``keep_rows``)."""
        raw, self._raw = self._raw, []
        if not raw:
            return
        steps, slot, agent, pos, angle = zip(*raw)
        slot, agent, compass = np.concatenate(slot), np.concatenate(agent), np.radians(np.concatenate(angle))
        k = agent.size
        step = np.repeat(np.array(steps, dtype=np.int64), [a.size for a in angle])
        xy = np.concatenate(pos).reshape(k, 2)
        half = 0.5 * self._track_length[agent]
        # compass heading (0 = north, clockwise) -> unit vector (sin, cos); front bumper -> centre
        xy[:, 0] -= half * np.sin(compass)
        xy[:, 1] -= half * np.cos(compass)
        heading = np.pi / 2 - compass
        otype = self._track_code[agent]
        is_self = agent == self._self_track[slot]
        if self.miss_rate > 0 or self.position_noise > 0:
            keep = np.ones(k, dtype=bool)
            if self.miss_rate > 0:
                keep = is_self | (self.rng.random(k) >= self.miss_rate)
            if self.position_noise > 0:
                noise = self.rng.normal(0.0, self.position_noise, size=(k, 2))
                xy = xy + np.where(is_self[:, None], 0.0, noise)
            if not keep.all():
                step, slot, agent, xy, heading, otype, is_self = (
                    a[keep] for a in (step, slot, agent, xy, heading, otype, is_self)
                )
        self._ring.put(range(steps[0], steps[-1] + 1), step, slot, agent, xy)
        if self.keep_rows:
            self._pending.append(Rows(step, slot, agent, xy, heading, otype, is_self))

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
            )
            for c in cuts
        ]
