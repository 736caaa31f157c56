"""The co-simulation on a hand-made crossroads: lanes, recording, windows, datasets, fleets."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import torch
from fltp.cosim.dataset import LocalDataset, open_recording
from fltp.cosim.driver import SumoDriver
from fltp.cosim.extract import Window, choose_target, window_to_scene
from fltp.cosim.fleet import Fleet
from fltp.cosim.lanes import LaneMap, turn_from_dir
from fltp.cosim.recorder import FleetRecorder
from fltp.cosim.schema import CosimError, FleetConfig, TargetConfig
from fltp.model import TURN_LEFT, TURN_NONE, TURN_RIGHT
from fltp.model.scene import HISTORY_STEPS, TOTAL_STEPS
from fltp.scenarios.registry import load_scenario
from fltp.scenarios.sumo_tools import binary, run

# A signalised crossroads C with 100 m arms; the west approach has two lanes.
NODES = """<nodes>
  <node id="C" x="0" y="0" type="traffic_light"/>
  <node id="W" x="-100" y="0"/> <node id="E" x="100" y="0"/>
  <node id="N" x="0" y="100"/> <node id="S" x="0" y="-100"/>
</nodes>"""
EDGES = """<edges>
  <edge id="WC" from="W" to="C" numLanes="2" speed="13.89"/> <edge id="CW" from="C" to="W" numLanes="1" speed="13.89"/>
  <edge id="EC" from="E" to="C" numLanes="1" speed="13.89"/> <edge id="CE" from="C" to="E" numLanes="1" speed="13.89"/>
  <edge id="NC" from="N" to="C" numLanes="1" speed="13.89"/> <edge id="CN" from="C" to="N" numLanes="1" speed="13.89"/>
  <edge id="SC" from="S" to="C" numLanes="1" speed="13.89"/> <edge id="CS" from="C" to="S" numLanes="1" speed="13.89"/>
</edges>"""
ROUTES = """<routes>
  <vType id="car" vClass="passenger" length="5.0" sigma="0.3" sigmaStep="1"/>
  <vType id="car_idm" vClass="passenger" length="4.0" carFollowModel="IDM"/>
  <flow id="we" type="car" begin="0" end="120" period="4" from="WC" to="CE" departLane="best" departSpeed="max"/>
  <flow id="sn" type="car" begin="0" end="120" period="5" from="SC" to="CN" departLane="best" departSpeed="max"/>
  <personFlow id="pf" begin="0" end="120" period="8"><walk from="WC" to="CN"/></personFlow>
  <flow id="wn" type="car" begin="1" end="120" period="7" from="WC" to="CN" departLane="best" departSpeed="max"/>
  <flow id="ws" type="car" begin="2" end="120" period="9" from="WC" to="CS" departLane="best" departSpeed="max"/>
  <flow id="ew" type="car" begin="3" end="120" period="6" from="EC" to="CW" departLane="best" departSpeed="max"/>
</routes>"""
SCHEDULE = """name = "cross"
label = "XRD"
sumocfg = "cross.sumocfg"

[[schedule]]
at = 5.0
action = "vtype"
type = "car"
sigma = 0.6

[[schedule]]
at = 8.0
action = "retype"
to = "car_idm"
share = 0.5

[[schedule]]
at = 10.0
action = "close_lane"
lane = "WC_1"
until = 20.0

[[schedule]]
at = 12.0
action = "reroute"
share = 1.0
edges = ["CS"]
until = 18.0
"""


def sumocfg(end: float = 200.0) -> str:
    return f"""<configuration>
  <input><net-file value="cross.net.xml"/><route-files value="cross.rou.xml"/></input>
  <time><begin value="0"/><end value="{end}"/></time>
</configuration>"""


@pytest.fixture(scope="module")
def cross(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("cross")
    (d / "cross.nod.xml").write_text(NODES)
    (d / "cross.edg.xml").write_text(EDGES)
    run([binary("netconvert"), "--node-files", d / "cross.nod.xml", "--edge-files", d / "cross.edg.xml",
         "--no-turnarounds", "--offset.disable-normalization", "--output-file", d / "cross.net.xml"])
    (d / "cross.rou.xml").write_text(ROUTES)
    (d / "cross.sumocfg").write_text(sumocfg())
    (d / "scenario.toml").write_text(SCHEDULE)
    return d


@pytest.fixture(scope="module")
def lane_map(cross) -> LaneMap:
    return LaneMap.from_net(cross / "cross.net.xml")


# ---------------------------------------------------------------------------- lanes


def test_turn_from_dir():
    assert [turn_from_dir(d) for d in "lLtrRs"] == [TURN_LEFT] * 3 + [TURN_RIGHT] * 2 + [TURN_NONE]


def test_lane_features_on_crossroads(cross, lane_map):
    import sumolib

    net = sumolib.net.readNet(str(cross / "cross.net.xml"), withInternal=True)
    wc0 = net.getLane("WC_0")
    conns = {c.getToLane().getEdge().getID(): c for lane in net.getEdge("WC").getLanes() for c in lane.getOutgoing()}
    expect = {"CN": TURN_LEFT, "CS": TURN_RIGHT, "CE": TURN_NONE}
    for to, turn in expect.items():
        via = conns[to].getViaLaneID()
        pieces = lane_map.pieces_of(via)
        assert pieces.size >= 1
        assert lane_map.is_intersection[pieces].all()
        assert (lane_map.turn_direction[pieces] == turn).all(), to
        assert lane_map.traffic_control[pieces].all()
    # approach lanes lead into the signal, exit lanes do not; neither is an intersection
    for lid, controlled in (("WC_0", True), ("WC_1", True), ("CE_0", False), ("CN_0", False)):
        p = lane_map.pieces_of(lid)
        assert not lane_map.is_intersection[p].any()
        assert (lane_map.turn_direction[p] == TURN_NONE).all()
        assert bool(lane_map.traffic_control[p].all()) is controlled, lid
    # a ~95 m lane is cut into equal pieces of <= 20 m with points <= 5 m apart that follow
    # its shape end to end; consecutive pieces join into one lane
    p = lane_map.pieces_of("WC_0")
    shape = np.asarray(wc0.getShape())
    length = float(np.linalg.norm(np.diff(shape, axis=0), axis=1).sum())
    assert p.size == math.ceil(length / 20.0)
    np.testing.assert_allclose(lane_map.piece_points(p[0])[0], shape[0], atol=1e-9)
    np.testing.assert_allclose(lane_map.piece_points(p[-1])[-1], shape[-1], atol=1e-9)
    seg = np.concatenate([np.linalg.norm(np.diff(lane_map.piece_points(i), axis=0), axis=1) for i in p])
    assert seg.max() <= 5.0 + 1e-9
    np.testing.assert_allclose(seg, length / seg.size, rtol=1e-6)
    joined = lane_map.lanes(p)
    assert len(joined) == 1 and joined[0].centerline.shape == (seg.size + 1, 2)
    assert len(lane_map.lanes(p[[0, 2]])) == 2
    # sidewalk-free network: every lane of every edge is mapped
    assert set(lane_map.lane_ids) >= {l.getID() for e in net.getEdges(withInternal=False) for l in e.getLanes()}


def test_lane_select_matches_bruteforce(lane_map):
    rng = np.random.default_rng(0)
    pts = rng.uniform(-150, 150, size=(4, 2))
    got = set(lane_map.select(pts, 50.0).tolist())
    want = set()
    for i in range(lane_map.num_pieces):
        x0, y0, x1, y1 = lane_map.bbox[i]
        for x, y in pts:
            if x0 <= x + 50 and x1 >= x - 50 and y0 <= y + 50 and y1 >= y - 50:
                want.add(i)
    assert got == want
    # the box is the centerline's, widened by 1.9 m
    mins = np.stack([lane_map.piece_points(i).min(axis=0) for i in range(lane_map.num_pieces)])
    np.testing.assert_allclose(lane_map.bbox[:, :2], mins - 1.9)
    far = lane_map.select(np.array([[1000.0, 1000.0]]))
    assert far.size == 0


def test_bad_network_named(tmp_path):
    bad = tmp_path / "bad.net.xml"
    bad.write_text("<net><edge id='x'")
    with pytest.raises(CosimError, match="bad.net.xml"):
        LaneMap.from_net(bad)
    with pytest.raises(CosimError, match="no such SUMO network"):
        LaneMap.from_net(tmp_path / "missing.net.xml")


# ---------------------------------------------------------------------------- recording


def test_recorded_positions_equal_libsumo(cross):
    """Rows are SUMO's own positions and headings, and the radius holds at the recorded point."""
    scenario = load_scenario(cross / "cross.sumocfg")
    with SumoDriver(scenario, seed=1) as drv:
        sumo = drv.sumo
        rec = FleetRecorder(sumo, radius=60.0, persons=True, keep_rows=True)
        for _ in range(40):
            drv.step()
        ego = "we.0"  # 50 m ahead of the first pedestrian on the west arm
        assert ego in sumo.vehicle.getIDList()
        rec.add_ego(ego, drv.step_count + 1, drv.time)
        checked = 0
        for _ in range(60):
            drv.step()
            if ego not in sumo.vehicle.getIDList():
                break
            rec.record(drv.step_count)
            rows = rec.take_rows()
            assert set(rows.step.tolist()) == {drv.step_count}
            ex, ey = sumo.vehicle.getPosition(ego)
            truth = {}
            for domain in (sumo.vehicle, sumo.person):
                for vid in domain.getIDList():
                    x, y = domain.getPosition(vid)
                    a = math.pi / 2 - math.radians(domain.getAngle(vid))
                    if math.hypot(x - ex, y - ey) <= 60.0:
                        truth[vid] = (x, y, math.atan2(math.sin(a), math.cos(a)))
            got = {rec.track_name(int(t)): (p[0], p[1], h) for t, p, h in zip(rows.agent, rows.xy, rows.heading)}
            assert set(got) == set(truth)
            for vid, v in truth.items():
                np.testing.assert_allclose(got[vid], v, atol=1e-9)
            assert rows.is_self.sum() == 1 and rec.track_name(int(rows.agent[rows.is_self][0])) == ego
            np.testing.assert_array_equal(rows.xy[rows.is_self][0], (ex, ey))
            assert (np.hypot(*(rows.xy - rows.xy[rows.is_self]).T) <= 60.0).all()
            checked += len(truth)
        assert checked > 60
        assert any(c == 1 for c in rec._track_code[: len(rec._names)])  # a pedestrian was seen


def _window(tracks, observed=None, ego="e") -> Window:
    n = tracks.shape[0]
    return Window(
        ego=ego, start_step=0, t0=0.0, agent_ids=tuple(f"a{i}" for i in range(n)),
        types=np.zeros(n, np.int8), tracks=tracks,
        observed=np.ones((n, TOTAL_STEPS), bool) if observed is None else observed,
    )


def test_target_prefers_turning_agent_and_policies():
    t = np.arange(TOTAL_STEPS) * 0.1
    straight = np.stack([10 * t, np.zeros_like(t)], 1)
    ang = np.linspace(0, np.pi / 2, TOTAL_STEPS)
    turning = np.stack([20 * np.sin(ang), 20 * (1 - np.cos(ang))], 1) + [0, 30]
    parked = np.full((TOTAL_STEPS, 2), 3.0)
    tracks = np.stack([straight, straight + [0, 3.5], turning, parked])
    w = _window(tracks)
    assert choose_target(w, TargetConfig()) == 2
    assert choose_target(w, TargetConfig(policy="nearest")) == 1
    assert choose_target(w, TargetConfig(policy="random")) in (1, 2)
    assert choose_target(w, TargetConfig(min_score=1e6)) is None
    obs = np.ones((4, TOTAL_STEPS), bool)
    obs[1:, 40:] = False  # nobody but the ego is seen through the whole window
    assert choose_target(_window(tracks, obs), TargetConfig()) is None


def test_window_to_scene_shapes_and_masks(lane_map):
    t = np.arange(TOTAL_STEPS) * 0.1
    ego = np.stack([-80 + 10 * t, np.full_like(t, -1.6)], 1)
    other = np.stack([-60 + 8 * t, np.full_like(t, -1.6)], 1)
    late = np.stack([np.full_like(t, 1.6), -60 + 5 * t], 1)
    future_only = np.stack([np.full_like(t, 1.6), 60 - 5 * t], 1)
    obs = np.ones((4, TOTAL_STEPS), bool)
    obs[2, :10] = False  # appears at step 10
    obs[3, :HISTORY_STEPS] = False  # seen only in the future: dropped
    scene = window_to_scene(_window(np.stack([ego, other, late, future_only]), obs), lane_map, "XRD")
    assert scene is not None
    assert scene.num_agents == 3 and scene.av_index == 0 and scene.agent_index == 1
    assert scene.positions.shape == (3, TOTAL_STEPS, 2)
    assert scene.padding_mask[2, :10].all() and not scene.padding_mask[2, 10:].any()
    assert scene.bos_mask[2, 10] and not scene.bos_mask[2, :10].any()
    assert not scene.padding_mask[:2].any()
    np.testing.assert_allclose(scene.origin.numpy(), ego[HISTORY_STEPS - 1], atol=1e-4)
    assert abs(scene.theta) < 1e-6  # driving east
    assert scene.num_lanes > 0 and scene.lane_actor_index.shape[0] == 2
    assert scene.source == "XRD" and scene.meta["ego"] == "e" and scene.meta["target"] == "a1"


# ---------------------------------------------------------------------------- fleets


def _scene_key(s):
    return (s.scene_id, s.positions.numpy().tobytes(), s.padding_mask.numpy().tobytes(), s.lane_positions.numpy().tobytes())


def test_fleet_grows_egos_come_and_go_and_is_deterministic(cross):
    cfg = FleetConfig(str(cross), egos=3, seed=4, radius=80.0)
    with Fleet(cfg) as fleet:
        u1 = fleet.advance(12.0)
        n1 = {k: v.num_scenes for k, v in fleet.clients().items()}
        u2 = fleet.advance(30.0)
        n2 = {k: v.num_scenes for k, v in fleet.clients().items()}
        u3 = fleet.advance(20.0)
        clients = fleet.clients()
        first = {k: [_scene_key(s) for s in v.scenes()] for k, v in clients.items()}
        assert fleet.label == "XRD"
    assert len(u1.joined) == 3 and u1.steps == 120
    assert sum(n2.values()) > sum(n1.values())  # datasets grow between advances
    assert any(n2[k] > n1.get(k, 0) for k in n2)
    left = set(u2.left) | set(u3.left)
    assert left and all(not clients[k].available for k in left)  # egos leave the 100 m arms
    assert set(u2.joined) | set(u3.joined)  # and new vehicles join as clients
    assert sum(v.available for v in clients.values()) <= 3
    some = next(v for v in clients.values() if v.num_scenes)
    s = some.scenes()[0]
    assert s.source == "XRD" and s.meta["ego"] == some.id
    assert s.timestamp >= some.joined_at
    batch = some.load()
    assert batch.num_scenes == some.num_scenes
    # same seed, same datasets, however the time is cut into advances
    with Fleet(cfg) as again:
        again.advance(42.0)
        again.advance(20.0)
        second = {k: [_scene_key(s) for s in v.scenes()] for k, v in again.clients().items()}
    assert first == second


def test_fleet_persists_and_reopens(cross, tmp_path):
    out = tmp_path / "rec"
    # a low miss rate: a target must be seen at all 50 steps (0.98 ** 50 = 36%)
    cfg = FleetConfig(str(cross), penetration=0.5, seed=2, position_noise=0.2, miss_rate=0.02)
    with Fleet(cfg, out=out) as fleet:
        fleet.advance(15.0)
        sizes1 = {k: v.num_scenes for k, v in fleet.clients().items()}
        opened1 = open_recording(out)  # readable while the simulation runs
        assert {k: v.num_scenes for k, v in opened1.items()} == sizes1
        fleet.advance(15.0)
        live = {k: [s.scene_id for s in v.scenes()] for k, v in fleet.clients().items()}
    opened = open_recording(out)
    assert {k: [s.scene_id for s in v.scenes()] for k, v in opened.items()} == live
    ds = next(v for v in opened.values() if v.num_scenes)
    tr = ds.tracks()
    assert {"step", "time", "track", "type", "x", "y", "heading", "is_ego"} <= set(tr.columns)
    own = tr[tr.is_ego]
    assert (own.track == ds.id).all() and own.step.is_unique
    assert set(tr.type.astype(str)) <= {"vehicle", "pedestrian", "cyclist"}
    # a crash mid-write leaves stray temporary files and an unlisted shard: still readable
    folder = ds.root
    (folder / ".scenes-00099.npz.123.tmp").write_bytes(b"partial")
    (folder / "scenes-00099.npz").write_bytes(b"garbage not in the manifest")
    again = LocalDataset.open(folder)
    assert again.num_scenes == ds.num_scenes and len(again.scenes()) == ds.num_scenes
    fleet_json = json.loads((out / "fleet.json").read_text())
    assert fleet_json["label"] == "XRD" and fleet_json["config"]["seed"] == 2


def test_noise_and_missed_detections(cross):
    scenario = load_scenario(cross / "cross.sumocfg")
    counts = {}
    for name, kw in (("clean", {}), ("noisy", {"position_noise": 0.5, "miss_rate": 0.5})):
        with SumoDriver(scenario, seed=1) as drv:
            rec = FleetRecorder(drv.sumo, radius=100.0, persons=False, seed=3, keep_rows=True, **kw)
            for _ in range(40):
                drv.step()
            ego = sorted(drv.sumo.vehicle.getIDList())[0]
            rec.add_ego(ego, drv.step_count + 1, drv.time)
            rows = []
            for _ in range(30):
                drv.step()
                rec.record(drv.step_count)
                rows.append(rec.take_rows())
            counts[name] = rows
    clean = sum(len(r.agent) for r in counts["clean"])
    noisy = sum(len(r.agent) for r in counts["noisy"])
    assert noisy < 0.8 * clean
    for c, n in zip(counts["clean"], counts["noisy"]):
        assert n.is_self.sum() == 1  # the ego never misses itself
        np.testing.assert_allclose(c.xy[c.is_self], n.xy[n.is_self])


def test_schedule_applies_drift(cross):
    with Fleet(FleetConfig(str(cross), egos=1, seed=0)) as fleet:
        fleet.advance(12.0)
        sumo = fleet.driver.sumo
        assert sumo.vehicletype.getImperfection("car") == pytest.approx(0.6)
        assert sumo.lane.getAllowed("WC_1") == ("authority",)
        fleet.advance(10.0)
        assert "passenger" in sumo.lane.getAllowed("WC_1")
        types = {sumo.vehicle.getTypeID(v) for v in sumo.vehicle.getIDList()}
        assert "car_idm" in types
        # vehicles departing west->east between 12 s and 18 s were sent south instead
        rerouted = [v for v in sumo.vehicle.getIDList() if v.startswith("we.") and sumo.vehicle.getRoute(v)[-1] == "CS"]
        assert rerouted
        applied = [a for _, a in fleet._schedule.applied]
        assert applied == ["vtype", "retype", "close_lane", "reroute", "open_lane"]


def test_bad_inputs_named(cross, tmp_path):
    with pytest.raises(CosimError, match="radius"):
        FleetConfig(str(cross), egos=1, radius=0)
    with pytest.raises(CosimError, match="stride"):
        FleetConfig(str(cross), egos=1, stride=0.25)
    with pytest.raises(CosimError, match="egos.*penetration"):
        FleetConfig(str(cross), egos=1, penetration=0.5)
    with pytest.raises(CosimError, match="penetration"):
        FleetConfig(str(cross), penetration=1.5)
    with pytest.raises(CosimError, match="unknown option"):
        FleetConfig.from_dict({"scenario": "grid", "egos": 1, "radus": 5})
    with pytest.raises(CosimError, match="target.policy"):
        TargetConfig(policy="best")
    # a schedule naming a lane the network lacks
    d = tmp_path / "badsched"
    d.mkdir()
    for f in ("cross.net.xml", "cross.rou.xml", "cross.sumocfg"):
        (d / f).write_bytes((cross / f).read_bytes())
    (d / "scenario.toml").write_text(SCHEDULE.replace('lane = "WC_1"', 'lane = "nope_0"'))
    with pytest.raises(CosimError, match=r"schedule\[2\].*'nope_0'"):
        with Fleet(FleetConfig(str(d), egos=1)):
            pass
    # SUMO refusing a route file names the config
    (d / "scenario.toml").unlink()
    (d / "cross.rou.xml").write_text("<routes><vehicle id='x' depart='0' route='missing'/></routes>")
    with pytest.raises(CosimError, match="cross.sumocfg"):
        with Fleet(FleetConfig(str(d / "cross.sumocfg"), egos=1)) as f:
            f.advance(1.0)


def test_one_simulation_per_process(cross):
    with Fleet(FleetConfig(str(cross), egos=1)) as a:
        a.advance(0.5)
        with pytest.raises(CosimError, match="one simulation per process"):
            Fleet(FleetConfig(str(cross), egos=1)).advance(0.5)


def test_simulate_cli(cross, tmp_path, capsys):
    from fltp.fl.cli.main import main

    out = tmp_path / "sim"
    assert main(["simulate", str(cross), "--egos", "2", "--duration", "20", "--out", str(out), "--quiet"]) == 0
    clients = open_recording(out)
    assert clients and sum(c.num_scenes for c in clients.values()) > 0
    printed = capsys.readouterr().out
    summary = json.loads((out / "fleet.json").read_text())["summary"]
    assert summary["simulated_s"] == 20.0 and summary["egos"] == len(clients)
    with_data = sum(c.num_scenes > 0 for c in clients.values())
    assert f"cross: 20 s simulated (from 0 s), {summary['vehicles_drove']} vehicles drove" in printed
    assert f"{len(clients)} egos, {with_data} with scenes ({len(clients) - with_data} without)" in printed
    assert f"{summary['sumo_warnings']} SUMO warnings in {out / 'sumo.log'}" in printed
    assert main(["simulate", "no-such-scenario", "--egos", "2", "--duration", "5", "--out", str(out), "--quiet"]) == 2
    assert main(["simulate", str(cross), "--egos", "2", "--duration", "5", "--out", str(out), "--radius", "-3"]) == 2


def test_teleports_cut_tracks(cross):
    """Vehicles stuck at the red light teleport after 3 s; no recorded track may jump."""
    with Fleet(FleetConfig(str(cross), egos=3, seed=1, time_to_teleport=3.0, persons=False)) as fleet:
        fleet.advance(60.0)
        names = fleet._recorder._names
        scenes = [s for ds in fleet.clients().values() for s in ds.scenes()]
    assert any("#" in n for n in names)  # teleported vehicles got new track ids
    assert scenes
    for s in scenes:
        pos, pad = s.positions, s.padding_mask
        both = ~pad[:, 1:] & ~pad[:, :-1]
        step = torch.linalg.vector_norm(pos[:, 1:] - pos[:, :-1], dim=-1)
        assert float(step[both].max()) < 3.0, s.scene_id  # <= 30 m/s


def test_worker_pool_gives_the_same_scenes(cross):
    keys = []
    for workers in (0, 1):
        with Fleet(FleetConfig(str(cross), egos=2, seed=3, workers=workers)) as fleet:
            fleet.advance(25.0)
            keys.append({k: [_scene_key(s) for s in v.scenes()] for k, v in fleet.clients().items()})
    assert keys[0] == keys[1] and sum(len(v) for v in keys[0].values()) > 0


def test_equip_vehicles_already_driving(cross):
    with Fleet(FleetConfig(str(cross), penetration=0.01, seed=0)) as fleet:
        fleet.advance(5.0)
        sumo = fleet.driver.sumo
        ids = [v for v in sumo.vehicle.getIDList() if v not in fleet.clients()][:2]
        assert fleet.equip(ids) == ids
        fleet.advance(6.0)
        assert all(fleet.clients()[v].available for v in ids)
        assert fleet.equip(ids) == []  # already egos
        with pytest.raises(CosimError, match="not in the network"):
            fleet.equip(["ghost"])


@pytest.mark.parametrize("strength", [0.5, 1.0])
def test_schedule_strength_scales_a_driver_change(strength):
    """The shipped grid sets the car type's sigma to 0.8 at 100 s; at strength s it moves
    the share s of the way from the value before."""
    with Fleet(FleetConfig("grid", egos=2, seed=0, schedule_strength=strength)) as fleet:
        base = fleet.driver.sumo.vehicletype.getImperfection("car")
        fleet.advance(101.0)
        now = fleet.driver.sumo.vehicletype.getImperfection("car")
    assert now == pytest.approx(base + strength * (0.8 - base))
    assert base != pytest.approx(0.8)


def test_schedule_strength_must_be_a_number_at_least_zero():
    with pytest.raises(CosimError, match="schedule_strength"):
        FleetConfig("grid", egos=2, schedule_strength=-1.0)
