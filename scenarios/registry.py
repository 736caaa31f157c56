"""Scenarios: a SUMO config plus a label (its "city") and a drift schedule.

A scenario is a folder holding ordinary SUMO files (``*.net.xml``, ``*.rou.xml``, a
``*.sumocfg`` that opens unchanged in sumo-gui) and a ``scenario.toml``::

    name = "grid"
    label = "GRD"                 # stamped on every scene as its source ("city")
    sumocfg = "grid.sumocfg"
    description = "4x4 signalised grid"

    [[schedule]]                  # drift applied through libsumo at the given SUMO times
    at = 200.0
    action = "vtype"
    type = "car"
    sigma = 0.8

:func:`load_scenario` accepts a shipped scenario's name, a folder, a ``scenario.toml``, or
any user ``.sumocfg`` (then the label is the file's stem, or its folder's name when the stem
is generic such as ``run.sumocfg``, and there is no schedule).
Everything here is parsing and checking; nothing starts SUMO.
"""

from __future__ import annotations

import math
import sys
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Final

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

SHIPPED_DIR: Final = Path(__file__).resolve().parent
SCENARIO_FILE: Final = "scenario.toml"


class ScenarioError(ValueError):
    """A scenario is missing, malformed or names files that are not there."""


# action -> (required keys, optional keys)
ACTIONS: Final[dict[str, tuple[frozenset[str], frozenset[str]]]] = {
    # scale all demand loaded from now on (SUMO's --scale)
    "scale": (frozenset({"value"}), frozenset()),
    # set driver parameters of a vehicle type
    "vtype": (
        frozenset({"type"}),
        frozenset({"sigma", "tau", "speedFactor", "speedDeviation", "accel", "decel", "minGap", "maxSpeed"}),
    ),
    # give a share of the vehicles departing from now on another (already defined) type,
    # e.g. one with another car-following model; "until" ends it
    "retype": (frozenset({"to", "share"}), frozenset({"from", "until"})),
    # send a share of the vehicles departing from now on to one of the given edges
    "reroute": (frozenset({"share", "edges"}), frozenset({"until"})),
    # an incident: close a lane to traffic, optionally reopening it at "until"; only where
    # the edge's other lanes keep every turn the lane serves (else routes through it break)
    "close_lane": (frozenset({"lane"}), frozenset({"until"})),
    # an incident that leaves every route valid: the lane's speed limit drops to "speed" (m/s)
    "slow_lane": (frozenset({"lane", "speed"}), frozenset({"until"})),
    "open_lane": (frozenset({"lane"}), frozenset()),
}


@dataclass(frozen=True)
class ScheduleEvent:
    """One drift step: at SUMO time ``at`` apply ``action`` with ``params``."""

    at: float
    action: str
    params: Mapping[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class Scenario:
    """A resolved scenario: every path exists."""

    name: str
    label: str
    sumocfg: Path
    net_file: Path
    route_files: tuple[Path, ...]
    description: str = ""
    schedule: tuple[ScheduleEvent, ...] = ()
    folder: Path | None = None

    @property
    def shipped(self) -> bool:
        return self.folder is not None and self.folder.parent == SHIPPED_DIR


def shipped_names() -> list[str]:
    """Names of the scenarios shipped with fltp."""
    return sorted(p.parent.name for p in SHIPPED_DIR.glob(f"*/{SCENARIO_FILE}"))


def list_scenarios() -> list[Scenario]:
    """The shipped scenarios, loaded and checked."""
    return [load_scenario(name) for name in shipped_names()]


#: .sumocfg file names that say nothing about the scenario: its folder names it instead
GENERIC_CONFIG_NAMES: Final = frozenset({
    "run", "osm", "sim", "simulation", "scenario", "config", "sumo", "main", "test", "default", "map", "net",
})


def _name_of(cfg: Path) -> str:
    """A scenario's name from its config: the file's stem, or its folder's name when the stem
    is generic (Bologna's ``acosta/run.sumocfg`` is "acosta")."""
    stem = cfg.name[: -len(".sumocfg")]
    folder = cfg.resolve().parent.name
    return folder if stem.lower() in GENERIC_CONFIG_NAMES and folder else stem


def load_scenario(spec: str | Path) -> Scenario:
    """Resolve a scenario name, folder, ``scenario.toml`` or ``.sumocfg``."""
    text = str(spec)
    path = Path(text)
    if path.suffix == ".sumocfg" or text.endswith(".sumocfg"):
        if not path.is_file():
            raise ScenarioError(f"{path}: no such SUMO config file")
        return _from_sumocfg(path, name=_name_of(path), label=None, description="", schedule=())
    if path.is_dir():
        path = path / SCENARIO_FILE
        if not path.is_file():
            cfgs = sorted(path.parent.glob("*.sumocfg"))
            if len(cfgs) == 1:
                return load_scenario(cfgs[0])
            raise ScenarioError(f"{path.parent}: no {SCENARIO_FILE} (and not exactly one .sumocfg) in this folder")
    elif path.name == SCENARIO_FILE or path.suffix == ".toml":
        if not path.is_file():
            raise ScenarioError(f"{path}: no such scenario file")
    else:
        shipped = SHIPPED_DIR / text / SCENARIO_FILE
        if "/" in text or not shipped.is_file():
            names = ", ".join(shipped_names()) or "none"
            raise ScenarioError(
                f"unknown scenario {text!r}: give a shipped name ({names}), a scenario folder, "
                f"a {SCENARIO_FILE} or a .sumocfg"
            )
        path = shipped
    return _from_toml(path)


def _from_toml(path: Path) -> Scenario:
    try:
        data = tomllib.loads(path.read_text())
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise ScenarioError(f"{path}: not a readable TOML file ({exc})") from exc
    known = {"name", "label", "sumocfg", "description", "schedule", "generator"}
    unknown = sorted(set(data) - known)
    if unknown:
        raise ScenarioError(f"{path}: unknown key(s) {', '.join(unknown)}; known: {', '.join(sorted(known))}")
    cfg = data.get("sumocfg")
    if not isinstance(cfg, str):
        raise ScenarioError(f"{path}: key 'sumocfg' (the SUMO config beside it) is missing or not a string")
    label = data.get("label")
    if label is not None and (not isinstance(label, str) or not label):
        raise ScenarioError(f"{path}: key 'label' must be a non-empty string")
    schedule = parse_schedule(data.get("schedule", []), where=str(path))
    return _from_sumocfg(
        path.parent / cfg,
        name=str(data.get("name", path.parent.name)),
        label=label,
        description=str(data.get("description", "")),
        schedule=schedule,
        folder=path.parent,
    )


def parse_schedule(entries: Any, where: str = "schedule") -> tuple[ScheduleEvent, ...]:
    """Check a ``[[schedule]]`` list; events come back sorted by time."""
    if not isinstance(entries, list):
        raise ScenarioError(f"{where}: 'schedule' must be a list of tables ([[schedule]])")
    events = []
    for i, entry in enumerate(entries):
        tag = f"{where}: schedule[{i}]"
        if not isinstance(entry, Mapping):
            raise ScenarioError(f"{tag}: must be a table")
        entry = dict(entry)
        at, action = entry.pop("at", None), entry.pop("action", None)
        if not isinstance(at, (int, float)) or not math.isfinite(at) or at < 0:
            raise ScenarioError(f"{tag}: key 'at' (SUMO time in s) must be a number >= 0")
        if action not in ACTIONS:
            raise ScenarioError(f"{tag}: key 'action' = {action!r}: choose one of {', '.join(ACTIONS)}")
        required, optional = ACTIONS[action]
        missing = sorted(required - set(entry))
        extra = sorted(set(entry) - required - optional)
        if missing:
            raise ScenarioError(f"{tag}: action {action!r} needs key(s) {', '.join(missing)}")
        if extra:
            raise ScenarioError(
                f"{tag}: action {action!r} does not take key(s) {', '.join(extra)}; "
                f"it takes {', '.join(sorted(required | optional))}"
            )
        if "share" in entry and not (isinstance(entry["share"], (int, float)) and 0 <= entry["share"] <= 1):
            raise ScenarioError(f"{tag}: key 'share' must be in [0, 1]")
        if "until" in entry and not (isinstance(entry["until"], (int, float)) and entry["until"] > at):
            raise ScenarioError(f"{tag}: key 'until' must be a time after 'at' ({at})")
        if action == "scale" and not (isinstance(entry["value"], (int, float)) and entry["value"] >= 0):
            raise ScenarioError(f"{tag}: key 'value' (demand scale) must be a number >= 0")
        if action == "reroute" and (
            not isinstance(entry["edges"], list) or not entry["edges"] or not all(isinstance(e, str) for e in entry["edges"])
        ):
            raise ScenarioError(f"{tag}: key 'edges' must be a non-empty list of edge ids")
        if action == "vtype" and len(entry) < 2:
            raise ScenarioError(f"{tag}: action 'vtype' sets nothing; give e.g. sigma, tau or speedFactor")
        events.append(ScheduleEvent(at=float(at), action=action, params=entry))
    return tuple(sorted(events, key=lambda e: e.at))


def _from_sumocfg(
    cfg: Path,
    name: str,
    label: str | None,
    description: str,
    schedule: tuple[ScheduleEvent, ...],
    folder: Path | None = None,
) -> Scenario:
    if not cfg.is_file():
        raise ScenarioError(f"{cfg}: no such SUMO config file")
    try:
        root = ET.parse(cfg).getroot()
    except ET.ParseError as exc:
        raise ScenarioError(f"{cfg}: malformed XML ({exc})") from exc
    if root.tag not in ("configuration", "sumoConfiguration"):
        raise ScenarioError(f"{cfg}: not a SUMO config (root element <{root.tag}>, expected <configuration>)")
    values = {el.tag: el.get("value", "") for el in root.iter() if el.get("value") is not None}
    net = values.get("net-file") or values.get("n")
    if not net:
        raise ScenarioError(f"{cfg}: names no net-file")
    base = cfg.parent
    net_path = (base / net).resolve()
    if not net_path.is_file():
        raise ScenarioError(f"{cfg}: its net-file {net_path} does not exist")
    routes = []
    for key in ("route-files", "r"):
        for item in filter(None, (s.strip() for s in values.get(key, "").split(","))):
            rp = (base / item).resolve()
            if not rp.is_file():
                raise ScenarioError(f"{cfg}: its route file {rp} does not exist")
            routes.append(rp)
    for item in filter(None, (s.strip() for s in values.get("additional-files", "").split(","))):
        ap = (base / item).resolve()
        if not ap.is_file():
            raise ScenarioError(f"{cfg}: its additional file {ap} does not exist")
    for p in [net_path, *routes]:
        _check_xml(p)
    return Scenario(
        name=name,
        label=label or name,
        sumocfg=cfg.resolve(),
        net_file=net_path,
        route_files=tuple(routes),
        description=description,
        schedule=schedule,
        folder=folder.resolve() if folder else None,
    )


def _check_xml(path: Path) -> None:
    """Fail with the file's name when it is not well-formed XML (reads only the start of big files)."""
    parser = ET.XMLPullParser(events=("start",))
    try:
        with open(path, "rb") as f:
            chunk = f.read(1 << 16)
            parser.feed(chunk)
            for _ in parser.read_events():
                return
            if not chunk.strip():
                raise ScenarioError(f"{path}: empty file")
    except ET.ParseError as exc:
        raise ScenarioError(f"{path}: malformed XML ({exc})") from exc
    raise ScenarioError(f"{path}: no XML element in its first 64 KiB")
