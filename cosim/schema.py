"""Types shared by the co-simulation: object types, errors, the fleet configuration.

Everything here is plain data (no SUMO), so the extraction workers and the dataset reader
import it without starting a simulation.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field, fields
from enum import Enum, unique
from typing import Any, Final

from ..model.scene import STEP_SECONDS, TOTAL_STEPS

#: SUMO's step length in every co-simulation: one step is one 10 Hz sample of a scene.
STEP_LENGTH: Final = STEP_SECONDS
WINDOW_SECONDS: Final = TOTAL_STEPS * STEP_SECONDS  # 5 s: 20 observed + 30 future steps
#: SUMO options that give a fleet traffic of its own: every departure shifted by a seeded
#: offset of up to 30 s (the routes loaded at once: shifted departures are no longer sorted,
#: which SUMO's incremental loading needs). A scenario with fixed routes otherwise starts
#: alike under every seed, and two seeds' egos record the same first scenes (a pretraining
#: fleet must not)
OWN_TRAFFIC_ARGS: Final = ("--random-depart-offset", "30", "--route-steps", "0")


class CosimError(ValueError):
    """Bad co-simulation input; the message names the file or option and the fix."""


class SumoRunError(CosimError, RuntimeError):
    """SUMO stopped with an error during a run; what was recorded until then is written."""


@unique
class ObjectType(str, Enum):
    """What a recorded track is, from its SUMO vehicle class."""

    VEHICLE = "vehicle"
    PEDESTRIAN = "pedestrian"
    CYCLIST = "cyclist"

    @classmethod
    def from_vclass(cls, vclass: str) -> ObjectType:
        if vclass == "pedestrian":
            return cls.PEDESTRIAN
        if vclass in ("bicycle", "moped", "scooter"):
            return cls.CYCLIST
        return cls.VEHICLE

    @property
    def code(self) -> int:
        """A small integer for numpy arrays (0 vehicle, 1 pedestrian, 2 cyclist)."""
        return _TYPE_CODES[self]


_TYPE_CODES: Final = {ObjectType.VEHICLE: 0, ObjectType.PEDESTRIAN: 1, ObjectType.CYCLIST: 2}
OBJECT_TYPES: Final = tuple(_TYPE_CODES)  # index = code

TARGET_POLICIES: Final = ("interesting", "random", "nearest", "longest")


@dataclass(frozen=True)
class TargetConfig:
    """How the target agent ("AGENT") is chosen among the agents seen through a whole window.

    ``interesting`` scores each candidate by its heading change (turns), its sideways offset
    from its initial heading (lane changes) and its speed change, and takes the highest, as
    Argoverse mined its scenarios for non-trivial motion; ``random`` draws one (seeded by the
    scene id), ``nearest`` takes the one closest to the ego at the current step and
    ``longest`` the one travelling farthest.
    """

    policy: str = "interesting"
    #: windows whose best candidate scores below this are skipped (``interesting`` only)
    min_score: float = 0.0
    #: candidates that move less than this over the window (m) are taken only if nothing else is
    min_travel: float = 1.0
    #: weights of the heading change (rad), sideways offset (m) and speed change (m/s)
    turn_weight: float = 2.0
    lateral_weight: float = 1.0
    speed_weight: float = 0.5

    def __post_init__(self) -> None:
        if self.policy not in TARGET_POLICIES:
            raise CosimError(f"option 'target.policy' = {self.policy!r}: choose one of {', '.join(TARGET_POLICIES)}")


@dataclass(frozen=True)
class FleetConfig:
    """One fleet of equipped ("ego") vehicles in one scenario.

    Exactly one of ``egos`` and ``penetration`` is set. ``egos = N``: N equipped vehicles
    drive at every step (fewer only while fewer eligible vehicles drive); when one leaves, a
    vehicle departing at that step takes its place, else the eligible vehicle that departed
    last, so over a run many more than N egos record. ``penetration``: each departing
    vehicle is equipped with this probability.
    """

    #: a shipped scenario name, a scenario folder, a ``scenario.toml`` or any ``.sumocfg``
    scenario: str
    egos: int | None = None
    penetration: float | None = None
    seed: int = 0
    #: sensing radius of each ego (m): context subscriptions return everything within it
    radius: float = 50.0
    #: seconds between the starts of consecutive windows of one ego
    stride: float = 1.0
    #: record persons (pedestrians) as well as vehicles
    persons: bool = True
    #: SUMO vehicle classes that may be equipped
    equip_classes: tuple[str, ...] = ("passenger",)
    #: standard deviation of the Gaussian noise added to other agents' positions (m)
    position_noise: float = 0.0
    #: probability that an ego misses another agent at one step
    miss_rate: float = 0.0
    target: TargetConfig = field(default_factory=TargetConfig)
    #: extraction worker processes; 0 extracts in this process as windows complete
    workers: int = 0
    #: scenario label stamped on every scene as ``source``; default: the scenario's own label
    label: str | None = None
    #: extra SUMO command-line options, e.g. ("--scale", "2")
    sumo_args: tuple[str, ...] = ()
    #: seconds a lane change takes (SUMO ``--lanechange.duration``); 0 keeps SUMO's jump.
    #: Not added where the config already sets it or uses the sublane model.
    lanechange_duration: float = 2.0
    #: SUMO ``--time-to-teleport``; teleports that still happen cut the track there
    time_to_teleport: float = 300.0
    #: run the scenario's drift schedule
    schedule: bool = True
    #: how strongly the schedule's events act: 1 = as the scenario states them, 0.5 = each
    #: change halfway from the value before it, 0 = no drift (see DriftSchedule)
    schedule_strength: float = 1.0
    #: show SUMO's warnings (off: they are many and slow a big run down)
    sumo_warnings: bool = False

    def __post_init__(self) -> None:
        object.__setattr__(self, "scenario", str(self.scenario))
        if (self.egos is None) == (self.penetration is None):
            raise CosimError("options 'egos' and 'penetration': set exactly one (a fleet size or a penetration rate)")
        if self.egos is not None and (not isinstance(self.egos, int) or self.egos < 1):
            raise CosimError(f"option 'egos' = {self.egos!r}: must be a whole number >= 1")
        if self.penetration is not None and not 0.0 < float(self.penetration) <= 1.0:
            raise CosimError(f"option 'penetration' = {self.penetration!r}: must be in (0, 1]")
        if not math.isfinite(self.radius) or self.radius <= 0:
            raise CosimError(f"option 'radius' = {self.radius!r}: the sensing radius must be a positive number of metres")
        steps = self.stride / STEP_LENGTH
        if not math.isfinite(steps) or steps < 1 - 1e-9 or abs(steps - round(steps)) > 1e-6:
            raise CosimError(
                f"option 'stride' = {self.stride!r}: must be a positive multiple of the {STEP_LENGTH} s step"
            )
        if self.position_noise < 0 or not math.isfinite(self.position_noise):
            raise CosimError(f"option 'position_noise' = {self.position_noise!r}: must be >= 0 m")
        if not 0.0 <= self.miss_rate < 1.0:
            raise CosimError(f"option 'miss_rate' = {self.miss_rate!r}: must be in [0, 1)")
        if isinstance(self.schedule_strength, bool) or not isinstance(self.schedule_strength, (int, float)) \
                or not math.isfinite(self.schedule_strength) or self.schedule_strength < 0:
            raise CosimError(f"option 'schedule_strength' = {self.schedule_strength!r}: must be a number >= 0 "
                             "(0 = no drift, 1 = the scenario's schedule as written)")
        if self.workers < 0:
            raise CosimError(f"option 'workers' = {self.workers!r}: must be >= 0")
        if self.lanechange_duration < 0:
            raise CosimError(f"option 'lanechange_duration' = {self.lanechange_duration!r}: must be >= 0 s")
        if isinstance(self.target, Mapping):
            object.__setattr__(self, "target", TargetConfig(**dict(self.target)))
        object.__setattr__(self, "equip_classes", tuple(self.equip_classes))
        object.__setattr__(self, "sumo_args", tuple(str(a) for a in self.sumo_args))

    @property
    def stride_steps(self) -> int:
        return int(round(self.stride / STEP_LENGTH))

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> FleetConfig:
        """Build from a mapping (e.g. a ``[cosim]`` TOML table); unknown keys fail."""
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise CosimError(f"[cosim]: unknown option(s) {', '.join(unknown)}; known: {', '.join(sorted(known))}")
        values = dict(data)
        if "target" in values and isinstance(values["target"], Mapping):
            tknown = {f.name for f in fields(TargetConfig)}
            tunknown = sorted(set(values["target"]) - tknown)
            if tunknown:
                raise CosimError(f"[cosim.target]: unknown option(s) {', '.join(tunknown)}; known: {', '.join(sorted(tknown))}")
            values["target"] = TargetConfig(**values["target"])
        for key in ("equip_classes", "sumo_args"):
            if key in values:
                values[key] = tuple(values[key])
        return cls(**values)


@dataclass(frozen=True)
class EgoStatus:
    """One client's state after an :meth:`Fleet.advance`."""

    ego_id: str
    available: bool  # still driving and recording
    num_scenes: int  # K_c so far
    new_scenes: int  # added by the last advance
    joined_at: float  # SUMO time the vehicle was equipped (s)
    left_at: float | None  # SUMO time it left the network, if it has


@dataclass(frozen=True)
class FleetUpdate:
    """What one :meth:`Fleet.advance` did."""

    time: float  # SUMO time after the advance (s)
    steps: int  # simulation steps taken
    joined: tuple[str, ...]  # egos equipped during the advance (new clients)
    left: tuple[str, ...]  # egos that left the network (now unavailable)
    new_scenes: Mapping[str, int]  # ego -> scenes added
    vehicles: int  # vehicles in the network at the end
    finished: bool  # the simulation has no more vehicles to run or reached its end time
    track_splits: int = 0  # tracks split at a jump so far (teleports not counted)

    @property
    def total_new_scenes(self) -> int:
        return int(sum(self.new_scenes.values()))

