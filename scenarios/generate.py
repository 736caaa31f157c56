"""Generate a scenario folder with SUMO's own tools, deterministically from a seed.

``netgenerate`` (grid, town) or ``netconvert`` (highway) builds the network,
``randomTrips.py`` draws trips phase by phase and ``duarouter`` routes them, so the demand
changes over simulated time: a peak, an off-peak and a second peak whose origins and
destinations lie on the other side of the network (a shifting OD mix and turning ratios).
The folder gets ``NAME.net.xml``, ``NAME.rou.xml``, ``NAME.sumocfg`` (opens unchanged in
sumo-gui) and ``scenario.toml`` (label and drift schedule).
"""

from __future__ import annotations

import math
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Final

import numpy as np

from .registry import SCENARIO_FILE, Scenario, ScenarioError, load_scenario
from .sumo_tools import binary, run, strip_header, tool

KINDS: Final = ("grid", "highway", "town")
LABELS: Final = {"grid": "GRD", "highway": "HWY", "town": "TWN"}


@dataclass(frozen=True)
class Phase:
    """One demand period: departures in [begin, end), ``rate`` vehicles per second, and the
    direction (radians) that origins lie against and destinations toward."""

    begin: float
    end: float
    rate: float
    direction: float
    pedestrian_rate: float = 0.0


def default_phases(duration: float, demand: float) -> list[Phase]:
    """Peak, off-peak, then a peak in the opposite direction, over ``duration`` seconds."""
    third = duration / 3.0
    return [
        Phase(0.0, third, 1.5 * demand, 0.0, 0.15 * demand),
        Phase(third, 2 * third, 0.5 * demand, math.pi / 2, 0.05 * demand),
        Phase(2 * third, duration, 1.2 * demand, math.pi, 0.15 * demand),
    ]


VTYPES: Final = """\
    <vType id="car" vClass="passenger" length="4.5" width="1.8" accel="2.6" decel="4.5" sigma="0.5" sigmaStep="1" tau="1.0" speedDev="0.1"/>
    <vType id="car_idm" vClass="passenger" carFollowModel="IDM" length="4.8" width="1.8" accel="2.0" decel="3.5" tau="1.2" speedDev="0.1"/>
    <vType id="truck" vClass="truck" length="12.0" width="2.5" accel="1.0" decel="3.5" sigma="0.3" sigmaStep="1" maxSpeed="25" speedDev="0.05"/>
    <vType id="bike" vClass="bicycle" length="1.8" width="0.7" sigma="0.3" sigmaStep="1"/>
"""


def generate(
    kind: str,
    seed: int,
    out: str | Path,
    *,
    duration: float = 600.0,
    demand: float = 1.0,
    size: int | None = None,
    name: str | None = None,
) -> Scenario:
    """Write a ``kind`` scenario into ``out`` and return it loaded.

    ``demand`` scales every phase's vehicle rate; ``size`` is the grid's junctions per side
    (default 4), the town's growth iterations (default 60) or the highway's number of
    on-ramps (default 2).
    """
    if kind not in KINDS:
        raise ScenarioError(f"unknown scenario kind {kind!r}: choose one of {', '.join(KINDS)}")
    if duration <= 0 or not math.isfinite(duration):
        raise ScenarioError(f"option 'duration' = {duration!r}: must be a positive number of seconds")
    if demand <= 0 or not math.isfinite(demand):
        raise ScenarioError(f"option 'demand' = {demand!r}: must be a positive scale")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    name = name or kind
    net = out / f"{name}.net.xml"
    rou = out / f"{name}.rou.xml"
    with tempfile.TemporaryDirectory(prefix="fltp-gen-") as tmp_dir:
        tmp = Path(tmp_dir)
        if kind == "grid":
            _grid_net(net, seed, size or 4)
            _random_demand(net, rou, tmp, seed, default_phases(duration, demand), pedestrians=True)
        elif kind == "town":
            _town_net(net, seed, size or 60)
            _random_demand(net, rou, tmp, seed, default_phases(duration, 0.9 * demand), pedestrians=False)
        else:
            ramps = _highway_net(net, tmp, size or 2)
            _highway_demand(net, rou, tmp, seed, duration, demand, ramps)
    strip_header(net)
    strip_header(rou)
    _write_sumocfg(out / f"{name}.sumocfg", net.name, rou.name, duration)
    _write_scenario_toml(out / SCENARIO_FILE, name, kind, seed, duration, net)
    return load_scenario(out)


# --------------------------------------------------------------------------- networks


def _grid_net(net: Path, seed: int, n: int) -> None:
    run([
        binary("netgenerate"), "--grid", "--grid.number", n, "--grid.length", 150,
        "--grid.attach-length", 100, "--default.lanenumber", 2, "--default.speed", 13.89,
        "--default-junction-type", "traffic_light", "--tls.default-type", "static",
        "--sidewalks.guess", "--crossings.guess", "--no-turnarounds",
        "--seed", seed, "--output-file", net,
    ])
    # fringe stubs must not carry traffic lights: re-guess on a plain priority basis there
    # is unnecessary; dead ends get no signal from netgenerate anyway.


def _town_net(net: Path, seed: int, iterations: int) -> None:
    run([
        binary("netgenerate"), "--rand", "--rand.iterations", iterations,
        "--rand.min-distance", 60, "--rand.max-distance", 220, "--rand.min-angle", 50,
        "--rand.connectivity", 0.9, "--rand.random-lanenumber", "--default.lanenumber", 1,
        "--default.speed", 13.89, "--default-junction-type", "priority", "--tls.guess",
        "--tls.guess.threshold", 50, "--roundabouts.guess", "--no-turnarounds",
        "--seed", seed, "--output-file", net,
    ])


def _highway_net(net: Path, tmp: Path, ramps: int) -> list[tuple[str, str]]:
    """A 3-lane motorway with ``ramps`` on-ramp/off-ramp pairs; returns (on, off) edge ids."""
    seg = 900.0
    nodes = ['<node id="m0" x="0" y="0"/>']
    edges = []
    pairs = []
    x = 0.0
    for i in range(ramps):
        # off-ramp at x + 300, on-ramp at x + 600
        off_x, on_x = x + 300.0, x + 600.0
        nodes += [
            f'<node id="d{i}" x="{off_x}" y="0"/>', f'<node id="j{i}" x="{on_x}" y="0"/>',
            f'<node id="do{i}" x="{off_x + 120}" y="-160"/>', f'<node id="oi{i}" x="{on_x - 120}" y="-160"/>',
        ]
        prev = "m0" if i == 0 else f"j{i - 1}"
        edges += [
            f'<edge id="main{i}a" from="{prev}" to="d{i}" numLanes="3" speed="33.33" priority="10"/>',
            f'<edge id="main{i}b" from="d{i}" to="j{i}" numLanes="3" speed="33.33" priority="10"/>',
            f'<edge id="off{i}" from="d{i}" to="do{i}" numLanes="1" speed="22.22" priority="5"/>',
            f'<edge id="on{i}" from="oi{i}" to="j{i}" numLanes="1" speed="22.22" priority="5"/>',
        ]
        pairs.append((f"on{i}", f"off{i}"))
        x = on_x
    end_x = x + seg
    nodes.append(f'<node id="mend" x="{end_x}" y="0"/>')
    edges.append(f'<edge id="mainend" from="j{ramps - 1}" to="mend" numLanes="3" speed="33.33" priority="10"/>')
    nod, edg = tmp / "hw.nod.xml", tmp / "hw.edg.xml"
    nod.write_text("<nodes>\n  " + "\n  ".join(nodes) + "\n</nodes>\n")
    edg.write_text("<edges>\n  " + "\n  ".join(edges) + "\n</edges>\n")
    run([
        binary("netconvert"), "--node-files", nod, "--edge-files", edg, "--ramps.guess",
        "--ramps.ramp-length", 200, "--no-turnarounds", "--output-file", net,
    ])
    return pairs


# --------------------------------------------------------------------------- demand


def _edge_midpoints(net: Path) -> dict[str, tuple[float, float, bool]]:
    """edge id -> (x, y, allows passenger cars) for the network's normal edges."""
    import sumolib  # only the generator and the lane map need sumolib

    result = {}
    for edge in sumolib.net.readNet(str(net)).getEdges(withInternal=False):
        shape = np.asarray(edge.getShape())
        mid = shape.mean(axis=0)
        result[edge.getID()] = (float(mid[0]), float(mid[1]), edge.allows("passenger"))
    return result


def _write_weights(prefix: Path, mids: dict[str, tuple[float, float, bool]], direction: float, begin: float, end: float) -> None:
    """Source weights grow against ``direction``, destination weights along it."""
    pts = np.array([(x, y) for x, y, _ in mids.values()])
    along = pts @ np.array([math.cos(direction), math.sin(direction)])
    span = max(float(along.max() - along.min()), 1.0)
    z = (along - along.min()) / span  # 0 .. 1 along the direction
    for suffix, w in (("src", np.exp(-3.0 * z)), ("dst", np.exp(3.0 * z))):
        lines = [f'    <edge id="{eid}" value="{wi:.4f}"/>' for eid, wi in zip(mids, w)]
        (prefix.parent / f"{prefix.name}.{suffix}.xml").write_text(
            f'<edgedata>\n  <interval begin="{begin}" end="{end}">\n' + "\n".join(lines) + "\n  </interval>\n</edgedata>\n"
        )


def _random_demand(net: Path, rou: Path, tmp: Path, seed: int, phases: list[Phase], pedestrians: bool) -> None:
    mids = _edge_midpoints(net)
    parts = []
    for i, ph in enumerate(phases):
        prefix = tmp / f"w{i}"
        _write_weights(prefix, mids, ph.direction, ph.begin, ph.end)
        trips = tmp / f"p{i}.trips.xml"
        run([
            tool("randomTrips.py"), "--net-file", net, "--output-trip-file", trips, "--seed", seed * 101 + i,
            "--begin", ph.begin, "--end", ph.end, "--period", 1.0 / ph.rate, "--random-depart",
            "--weights-prefix", prefix, "--fringe-factor", 5, "--min-distance", 250, "--prefix", f"p{i}_",
            "--vehicle-class", "passenger", "--trip-attributes", 'departLane="best" departSpeed="max"',
            "--no-validate",
        ])
        parts.append(trips)
        if pedestrians and ph.pedestrian_rate > 0:
            walks = tmp / f"p{i}.walks.xml"
            run([
                tool("randomTrips.py"), "--net-file", net, "--output-trip-file", walks, "--seed", seed * 103 + i,
                "--begin", ph.begin, "--end", ph.end, "--period", 1.0 / ph.pedestrian_rate, "--pedestrians",
                "--max-distance", 600, "--prefix", f"ped{i}_", "--no-validate",
            ])
            parts.append(walks)
    rng = np.random.default_rng(seed)
    _route(net, rou, tmp, seed, parts, lambda: _pick_type(rng, truck=0.05))


def _pick_type(rng: np.random.Generator, truck: float) -> str:
    u = rng.random()
    return "truck" if u < truck else ("car_idm" if u < truck + 0.3 else "car")


def _highway_demand(
    net: Path, rou: Path, tmp: Path, seed: int, duration: float, demand: float, ramps: list[tuple[str, str]]
) -> None:
    """Vehicles along the motorway and between its ramps, with per-phase rates (veh/s) and an
    OD mix that moves from through traffic to ramp-to-ramp traffic."""
    rng = np.random.default_rng(seed)
    last = "mainend"
    third = duration / 3.0
    # (through rate, on-ramp rate, share of through traffic leaving at an off-ramp)
    phases = [(0.9, 0.18, 0.15), (0.3, 0.05, 0.1), (0.6, 0.25, 0.4)]
    lines = []
    for p, (through, on_rate, off_share) in enumerate(phases):
        begin, end = p * third, (p + 1) * third
        flows: list[tuple[str, str, float]] = []
        for i, (on, off) in enumerate(ramps):
            flows.append((on, last, on_rate * demand * (1 - off_share)))
            if i + 1 < len(ramps):
                flows.append((on, ramps[i + 1][1], on_rate * demand * off_share))
        exits = [off for _, off in ramps]
        flows.append(("main0a", last, through * demand * (1 - off_share)))
        for off in exits:
            flows.append(("main0a", off, through * demand * off_share / len(exits)))
        for src, dst, rate in flows:
            if rate <= 0:
                continue
            t = begin + rng.exponential(1.0 / rate)
            while t < end:
                lines.append((t, src, dst))
                t += rng.exponential(1.0 / rate)
    lines.sort()
    trips = tmp / "hw.trips.xml"
    body = [
        f'    <trip id="h{k}" depart="{t:.1f}" from="{src}" to="{dst}" departLane="best" departSpeed="max"/>'
        for k, (t, src, dst) in enumerate(lines)
    ]
    trips.write_text("<routes>\n" + "\n".join(body) + "\n</routes>\n")
    _route(net, rou, tmp, seed, [trips], lambda: _pick_type(rng, truck=0.12))


def _route(net: Path, rou: Path, tmp: Path, seed: int, parts: list[Path], pick_type: Callable[[], str]) -> None:
    """Merge trip files in departure order, give vehicles their types, route with duarouter."""
    items = []
    for part in parts:
        for el in ET.parse(part).getroot():
            if el.tag in ("trip", "person", "vehicle", "flow"):
                depart = float(el.get("depart", el.get("begin", "0")))
                items.append((depart, el.get("id"), el))
    items.sort(key=lambda item: (item[0], item[1]))
    out = ["<routes>", VTYPES.rstrip("\n")]
    for _, _, el in items:
        if el.tag == "trip":
            el.set("type", pick_type())
            for key in ("departLane", "departSpeed"):
                el.set(key, el.get(key) or ("best" if key == "departLane" else "max"))
        out.append("    " + ET.tostring(el, encoding="unicode").strip())
    out.append("</routes>")
    merged = tmp / "merged.trips.xml"
    merged.write_text("\n".join(out) + "\n")
    run([
        binary("duarouter"), "--net-file", net, "--route-files", merged, "--output-file", rou,
        "--seed", seed, "--ignore-errors", "--repair", "--no-step-log", "--no-warnings",
        "--alternatives-output", tmp / "alt.xml",
    ])


# --------------------------------------------------------------------------- configs


def _write_sumocfg(path: Path, net: str, rou: str, duration: float) -> None:
    path.write_text(f"""<?xml version="1.0" encoding="UTF-8"?>
<configuration>
    <input>
        <net-file value="{net}"/>
        <route-files value="{rou}"/>
    </input>
    <time>
        <begin value="0"/>
        <end value="{duration:g}"/>
        <step-length value="0.1"/>
    </time>
    <processing>
        <lanechange.duration value="2"/>
        <time-to-teleport value="300"/>
    </processing>
    <report>
        <no-step-log value="true"/>
    </report>
</configuration>
""")


#: speed limit (m/s) of a lane an incident slows
SLOWED_LANE_SPEED = 2.0


def _write_scenario_toml(path: Path, name: str, kind: str, seed: int, duration: float, net: Path) -> None:
    """Label, description and a drift schedule (driver parameters, type mix, an incident)."""
    t1, t2 = duration / 3.0, 2 * duration / 3.0
    incident = _incident(net, kind)
    events = [
        f"[[schedule]]\nat = {t1 * 0.5:.1f}\naction = \"vtype\"\ntype = \"car\"\nsigma = 0.8\ntau = 1.4\nspeedFactor = 0.9\n",
        f"[[schedule]]\nat = {t1:.1f}\naction = \"retype\"\nfrom = \"car\"\nto = \"car_idm\"\nshare = 0.5\n",
        f"[[schedule]]\nat = {t2:.1f}\naction = \"scale\"\nvalue = 1.3\n",
        f"[[schedule]]\nat = {t2:.1f}\naction = \"vtype\"\ntype = \"car\"\nsigma = 0.3\ntau = 0.9\nspeedFactor = 1.1\n",
    ]
    targets = _reroute_edges(net, kind)
    if targets:
        edges = ", ".join(f'"{e}"' for e in targets)
        events.append(
            f"[[schedule]]\nat = {t2:.1f}\naction = \"reroute\"\nshare = 0.25\nedges = [{edges}]\nuntil = {duration:g}\n"
        )
    if incident:
        action, lane = incident
        speed = f"speed = {SLOWED_LANE_SPEED}\n" if action == "slow_lane" else ""
        events.append(
            f"[[schedule]]\nat = {t1 * 1.2:.1f}\naction = \"{action}\"\nlane = \"{lane}\"\n{speed}until = {t2 * 1.1:.1f}\n"
        )
    descriptions = {
        "grid": "signalised grid with pedestrians; peak, off-peak and a reversed peak",
        "highway": "three-lane motorway with on- and off-ramps; through traffic giving way to ramp traffic",
        "town": "irregular random town with priority junctions, some signals and roundabouts",
    }
    path.write_text(
        f'name = "{name}"\nlabel = "{LABELS[kind]}"\nsumocfg = "{name}.sumocfg"\n'
        f'description = "{descriptions[kind]}"\n\n[generator]\nkind = "{kind}"\nseed = {seed}\n'
        f"duration = {duration:g}\n\n" + "\n".join(events)
    )


def _reroute_edges(net: Path, kind: str) -> list[str]:
    """Destinations for the late route-mix shift: the off-ramps, else the two edges farthest
    east (away from where the reversed peak sends traffic)."""
    mids = _edge_midpoints(net)
    if kind == "highway":
        return sorted(e for e in mids if e.startswith("off"))
    usable = [(x, e) for e, (x, _, ok) in mids.items() if ok]
    return [e for _, e in sorted(usable, reverse=True)[:2]]


def _incident(net: Path, kind: str) -> tuple[str, str] | None:
    """An incident on the rightmost lane of a multi-lane edge: ``close_lane`` where the edge's
    other lanes serve every edge that lane leads to, else ``slow_lane`` (closing a lane that
    alone serves a turn would leave routes through that turn without a valid path)."""
    import sumolib

    edges = [e for e in sumolib.net.readNet(str(net)).getEdges(withInternal=False) if e.getLaneNumber() >= 2]
    edges = [e for e in edges if sum(l.allows("passenger") for l in e.getLanes()) >= 2]
    if not edges:
        return None
    if kind == "highway":
        chosen = next((e for e in edges if e.getID().startswith("main1")), edges[0])
    else:
        chosen = sorted(edges, key=lambda e: e.getID())[len(edges) // 2]
    lanes = [l for l in chosen.getLanes() if l.allows("passenger")]
    lane = lanes[0]
    served_elsewhere = {c.getTo().getID() for other in lanes[1:] for c in other.getOutgoing()}
    keeps_routes = {c.getTo().getID() for c in lane.getOutgoing()} <= served_elsewhere
    return ("close_lane" if keeps_routes else "slow_lane"), lane.getID()
