"""The drift schedule: a scenario's ``[[schedule]]`` events applied through libsumo.

Demand level (``scale``), driver parameters of a vehicle type (``vtype``: sigma, tau,
speedFactor, ...), the type mix and car-following model of new departures (``retype``), the
route mix (``reroute``) and incidents (``close_lane``/``open_lane``, ``slow_lane``) change at
the given SUMO times, so each client's data drifts. Draws use their own seeded generator.

``strength`` scales every event between "no change" (0) and the scenario's own (1): a
demand scale ``v`` becomes ``1 + s (v - 1)``, a driver parameter or a lane's slowed speed
moves the share ``s`` of the way from the value it had before the schedule touched it, and
retype and reroute shares are multiplied by ``s`` (at most 1). A lane closure cannot be
scaled: it happens for any ``s > 0``.
"""

from __future__ import annotations

import logging
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..scenarios.registry import ScheduleEvent
from .schema import CosimError

log = logging.getLogger(__name__)

_VTYPE_SETTERS = {
    "sigma": "setImperfection",
    "tau": "setTau",
    "speedFactor": "setSpeedFactor",
    "speedDeviation": "setSpeedDeviation",
    "accel": "setAccel",
    "decel": "setDecel",
    "minGap": "setMinGap",
    "maxSpeed": "setMaxSpeed",
}


@dataclass
class _Rule:
    kind: str  # "retype" | "reroute"
    share: float
    until: float | None
    to: str = ""
    source: str | None = None
    edges: tuple[str, ...] = ()


class DriftSchedule:
    """Applies events as simulated time passes; call :meth:`check` once after start and
    :meth:`apply` after every step."""

    def __init__(self, events: Sequence[ScheduleEvent], seed: int, where: str = "schedule", strength: float = 1.0) -> None:
        self.events = sorted(events, key=lambda e: e.at)
        self.where = where
        self.strength = float(strength)
        self._vtype_base: dict[tuple[str, str], float] = {}  # (type, key) -> value before the schedule
        self.rng = np.random.default_rng([int(seed), 0x5EED])
        self._next = 0
        self._rules: list[_Rule] = []
        self._reopen: list[tuple[float, str]] = []
        self._closed: dict[str, list[str]] = {}
        self._slowed: dict[str, float] = {}  # lane -> its own speed limit
        self.applied: list[tuple[float, str]] = []

    def check(self, sumo: Any, route_files: Sequence[str | Path] = ()) -> None:
        """Fail early, naming the event, on types, lanes or edges the network lacks (types
        may also come from the route files, which SUMO loads incrementally); warn about a
        closure that cuts a turn, which stops SUMO if a vehicle needs that turn meanwhile."""
        types = set(sumo.vehicletype.getIDList()) | _declared_types(route_files)
        lanes = set(sumo.lane.getIDList())
        edges = set(sumo.edge.getIDList())
        for i, ev in enumerate(self.events):
            tag = f"{self.where}: schedule[{i}] ({ev.action} at {ev.at:g} s)"
            p = ev.params
            for key in ("type", "to", "from"):
                if key in p and p[key] not in types:
                    raise CosimError(f"{tag}: vehicle type {p[key]!r} is not defined; defined: {', '.join(sorted(types))}")
            if "lane" in p and p["lane"] not in lanes:
                raise CosimError(f"{tag}: lane {p['lane']!r} is not in the network")
            if ev.action == "close_lane" and (cut := _turns_only_served_by(sumo, p["lane"])):
                log.warning(
                    "%s: lane %r alone leads to %s; a vehicle routed through that turn while it is closed has "
                    "no valid path and stops SUMO mid-run. Close another lane, or use action = \"slow_lane\" "
                    "with speed = <m/s>", tag, p["lane"], ", ".join(cut),
                )
            for e in p.get("edges", ()):
                if e not in edges:
                    raise CosimError(f"{tag}: edge {e!r} is not in the network")

    def apply(self, sumo: Any, time: float, departed: Sequence[str]) -> None:
        while self._next < len(self.events) and self.events[self._next].at <= time + 1e-9:
            self._fire(sumo, self.events[self._next], time)
            self._next += 1
        while self._reopen and self._reopen[0][0] <= time + 1e-9:
            _, lane = self._reopen.pop(0)
            self._open(sumo, lane, time)
        if self._rules and departed:
            self._rules = [r for r in self._rules if r.until is None or r.until > time]
            for vid in departed:
                for rule in self._rules:
                    if rule.kind == "retype":
                        if rule.source is not None and sumo.vehicle.getTypeID(vid) != rule.source:
                            continue
                        if self.rng.random() < rule.share:
                            sumo.vehicle.setType(vid, rule.to)
                    elif self.rng.random() < rule.share:
                        target = rule.edges[int(self.rng.integers(len(rule.edges)))]
                        try:
                            sumo.vehicle.changeTarget(vid, target)
                        except Exception:  # noqa: BLE001 - unreachable targets keep the old route
                            pass

    def _toward(self, base: float, value: float) -> float:
        """``value`` at strength 1 exactly (recordings stay bit-identical), else scaled from ``base``."""
        return value if self.strength == 1.0 else base + self.strength * (value - base)

    def _fire(self, sumo: Any, ev: ScheduleEvent, time: float) -> None:
        p = ev.params
        share = min(1.0, self.strength * float(p.get("share", 0.0)))
        if ev.action == "scale":
            sumo.simulation.setScale(max(0.0, self._toward(1.0, float(p["value"]))))
        elif ev.action == "vtype":
            for key, value in p.items():
                if key != "type":
                    setter = _VTYPE_SETTERS[key]
                    base = self._vtype_base.setdefault(
                        (p["type"], key), float(getattr(sumo.vehicletype, "g" + setter[1:])(p["type"]))
                    )
                    getattr(sumo.vehicletype, setter)(p["type"], self._toward(base, float(value)))
        elif ev.action == "retype":
            self._rules.append(_Rule("retype", share, p.get("until"), to=p["to"], source=p.get("from")))
        elif ev.action == "reroute":
            self._rules.append(_Rule("reroute", share, p.get("until"), edges=tuple(p["edges"])))
        elif ev.action == "close_lane":
            lane = p["lane"]
            if lane not in self._closed:
                self._closed[lane] = list(sumo.lane.getAllowed(lane))
                sumo.lane.setAllowed(lane, ["authority"])
            if "until" in p:
                self._reopen.append((float(p["until"]), lane))
                self._reopen.sort()
        elif ev.action == "slow_lane":
            lane = p["lane"]
            base = self._slowed.setdefault(lane, float(sumo.lane.getMaxSpeed(lane)))
            sumo.lane.setMaxSpeed(lane, self._toward(base, float(p["speed"])))
            if "until" in p:
                self._reopen.append((float(p["until"]), lane))
                self._reopen.sort()
        elif ev.action == "open_lane":
            self._open(sumo, p["lane"], time)
        self.applied.append((time, ev.action))
        log.debug("drift at %.1f s: %s %s", time, ev.action, dict(p))

    def _open(self, sumo: Any, lane: str, time: float) -> None:
        if lane in self._closed:
            sumo.lane.setAllowed(lane, self._closed.pop(lane))
            self.applied.append((time, "open_lane"))
        if lane in self._slowed:
            sumo.lane.setMaxSpeed(lane, self._slowed.pop(lane))
            self.applied.append((time, "open_lane"))


def _turns_only_served_by(sumo: Any, lane: str) -> list[str]:
    """The edges ``lane`` leads to that no other lane of its edge open to cars leads to."""
    def targets(lane_id: str) -> set[str]:
        return {sumo.lane.getEdgeID(link[0]) for link in sumo.lane.getLinks(lane_id)}

    def open_to_cars(lane_id: str) -> bool:
        allowed = sumo.lane.getAllowed(lane_id)
        return not allowed or "passenger" in allowed

    edge = sumo.lane.getEdgeID(lane)
    others = (f"{edge}_{i}" for i in range(sumo.edge.getLaneNumber(edge)))
    served = set().union(*(targets(o) for o in others if o != lane and open_to_cars(o)))
    return sorted(targets(lane) - served)


def _declared_types(route_files: Sequence[str | Path]) -> set[str]:
    types: set[str] = set()
    for path in route_files:
        try:
            for _, el in ET.iterparse(str(path), events=("start",)):
                if el.tag == "vType" and el.get("id"):
                    types.add(el.get("id", ""))
        except (OSError, ET.ParseError) as exc:
            raise CosimError(f"{path}: malformed route file ({exc})") from exc
    return types
