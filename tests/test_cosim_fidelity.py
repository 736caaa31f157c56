"""SUMO fidelity of recordings: frames from SUMO's angle, jumps split tracks, fleet size, SUMO's messages and outputs."""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import numpy as np
import pytest
from fltp.cosim.dataset import MANIFEST, LocalDataset, RecordingWarning, open_recording
from fltp.cosim.driver import SUMO_LOG
from fltp.cosim.fleet import Fleet
from fltp.cosim.sanity import find_jumps
from fltp.cosim.schema import CosimError, FleetConfig, SumoRunError
from fltp.model.scene import HISTORY_STEPS
from fltp.scenarios.sumo_tools import binary, run
from test_cosim import cross  # noqa: F401 - the shared crossroads fixture

# A north-south road through a signalised crossing: traffic from the south drives north.
NS_NODES = """<nodes>
  <node id="C" x="0" y="0" type="traffic_light"/>
  <node id="S" x="0" y="-150"/> <node id="N" x="0" y="150"/>
  <node id="W" x="-150" y="0"/> <node id="E" x="150" y="0"/>
</nodes>"""
NS_EDGES = """<edges>
  <edge id="SC" from="S" to="C" numLanes="1" speed="13.89"/> <edge id="CN" from="C" to="N" numLanes="1" speed="13.89"/>
  <edge id="WC" from="W" to="C" numLanes="1" speed="13.89"/> <edge id="CE" from="C" to="E" numLanes="1" speed="13.89"/>
</edges>"""
NS_ROUTES = """<routes>
  <vType id="car" vClass="passenger" length="5.0" sigma="0"/>
  <flow id="sn" type="car" begin="0" end="8" period="2" from="SC" to="CN" departSpeed="max"/>
</routes>"""


def _config(routes: str = "ns.rou.xml", extra: str = "", end: float = 120.0, begin: float = 0.0) -> str:
    return f"""<configuration>
  <input><net-file value="ns.net.xml"/><route-files value="{routes}"/></input>
  <time><begin value="{begin}"/><end value="{end}"/></time>{extra}
</configuration>"""


@pytest.fixture(scope="module")
def ns(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("ns")
    (d / "ns.nod.xml").write_text(NS_NODES)
    (d / "ns.edg.xml").write_text(NS_EDGES)
    run([binary("netconvert"), "--node-files", d / "ns.nod.xml", "--edge-files", d / "ns.edg.xml",
         "--no-turnarounds", "--offset.disable-normalization", "--output-file", d / "ns.net.xml"])
    (d / "ns.rou.xml").write_text(NS_ROUTES)
    (d / "ns.sumocfg").write_text(_config())
    return d


def _copy_scenario(src: Path, dst: Path, config: str, name: str = "ns.sumocfg") -> Path:
    dst.mkdir(parents=True)
    for f in src.glob("*.xml"):
        shutil.copy(f, dst / f.name)
    (dst / name).write_text(config)
    return dst / name


def _red(fleet: Fleet) -> None:
    tl = fleet.driver.sumo.trafficlight
    tl.setRedYellowGreenState("C", "r" * len(tl.getRedYellowGreenState("C")))


def test_stopped_ego_keeps_its_heading_in_the_scene_frame(ns):
    """A queue waits at a red light facing north: the frame's +x is north, not east."""
    with Fleet(FleetConfig(str(ns), egos=1, seed=0, persons=False), out=None) as fleet:
        fleet.start()
        _red(fleet)
        fleet.advance(45.0)
        scenes = [s for ds in fleet.clients().values() for s in ds.scenes()]
    stopped = [s for s in scenes if float((s.positions[s.av_index, HISTORY_STEPS - 1]
                                           - s.positions[s.av_index, HISTORY_STEPS - 2]).norm()) < 1e-6]
    assert len(stopped) >= 5
    approached = 0
    for s in stopped:
        assert s.theta == pytest.approx(math.pi / 2, abs=1e-4), s.scene_id
        # it came from the south: in its frame its history lies straight behind it
        first = s.positions[s.av_index, 0]
        assert float(first[0]) <= 0.0 and abs(float(first[1])) < 0.05
        approached += float(first[0]) < -1.0
        # the car queued behind faces the same way
        assert float(s.rotate_angles[s.agent_index]) == pytest.approx(0.0, abs=1e-4)
    assert approached


def test_find_jumps_on_synthetic_rows():
    # track 0: a car at 10 m/s that jumps 20 m at step 5; track 1: a pedestrian at 1.2 m/s;
    # every row twice (two egos saw it), in step order
    steps = np.arange(10)
    car = np.stack([steps * 1.0 + np.where(steps >= 5, 20.0, 0.0), np.zeros(10)], axis=1)
    walker = np.stack([np.zeros(10), steps * 0.12], axis=1)
    rows = sorted((s, t, e) for s in range(10) for t in (0, 1) for e in (0, 1))
    step = np.array([r[0] for r in rows])
    track = np.array([r[1] for r in rows])
    xy = np.where(track[:, None] == 0, car[step], walker[step])
    bound = np.array([70.0, 10.0])

    def fresh():
        return np.full(2, -1, np.int64), np.zeros((2, 2))

    last_step, last_xy = fresh()
    t, s = find_jumps(track, step, xy, bound, last_step, last_xy)
    assert t.tolist() == [0] and s.tolist() == [5]
    assert last_step.tolist() == [9, 9] and last_xy.tolist() == [[29.0, 0.0], [0.0, 9 * 0.12]]
    # the previous batch's last position counts: 11 m in 0.1 s
    t, s = find_jumps(np.array([0]), np.array([10]), np.array([[40.0, 0]]), bound, last_step, last_xy)
    assert t.tolist() == [0] and s.tolist() == [10]
    # a pedestrian stepping 1.5 m in 0.1 s jumped; 15 m over 3 steps unseen is a car driving
    t, s = find_jumps(np.array([0, 1, 1, 0]), np.array([0, 0, 1, 3]),
                      np.array([[0, 0], [0, 0], [1.5, 0], [15, 0]], float), bound, *fresh())
    assert t.tolist() == [1] and s.tolist() == [1]


def test_a_jump_splits_the_track_and_is_counted(cross, tmp_path):  # noqa: F811
    with Fleet(FleetConfig(str(cross), egos=2, seed=1, persons=False), out=tmp_path / "rec") as fleet:
        fleet.advance(3.0)
        sumo = fleet.driver.sumo
        ego = next(r.ego for r in fleet._recorder.active)
        lane, pos = sumo.vehicle.getLaneID(ego), sumo.vehicle.getLanePosition(ego)
        assert sumo.lane.getLength(lane) > pos + 15
        sumo.vehicle.moveTo(ego, lane, pos + 15.0)  # 15 m in one step: 150 m/s
        update = fleet.advance(10.0)
        names = fleet._recorder._names
        assert f"{ego}#1" in names
        assert update.track_splits >= 1 and fleet.summary()["track_splits"] == update.track_splits
        scenes = fleet.clients()[ego].scenes()
    # the ego's windows never span the jump
    jump_time = 3.0
    assert all(not (s.timestamp < jump_time < s.timestamp + 4.9) for s in scenes)
    assert json.loads((tmp_path / "rec" / "fleet.json").read_text())["summary"]["track_splits"] >= 1


def test_old_recordings_are_refused(cross, tmp_path):  # noqa: F811
    out = tmp_path / "rec"
    with Fleet(FleetConfig(str(cross), egos=1, seed=0), out=out) as fleet:
        fleet.advance(8.0)
    folder = next(p.parent for p in out.glob(f"*/{MANIFEST}"))
    manifest = folder / MANIFEST
    data = json.loads(manifest.read_text())
    manifest.write_text(json.dumps({**data, "format": "fltp-cosim-dataset-v1"}))
    with pytest.raises(CosimError, match=r"dataset\.json: recorded by an older fltp.*re-simulate with `fltp simulate`"):
        LocalDataset.open(folder)
    fleet_json = out / "fleet.json"
    fleet_json.write_text(json.dumps({**json.loads(fleet_json.read_text()), "format": "fltp-cosim-fleet-v1"}))
    with pytest.raises(CosimError, match=r"fleet\.json: recorded by an older fltp.*re-simulate"):
        open_recording(out)


def test_egos_n_means_n_driving_at_once(cross):  # noqa: F811
    with Fleet(FleetConfig(str(cross), egos=3, seed=4, persons=False)) as fleet:
        sumo = None
        counts = []
        for _ in range(120):
            fleet.advance(0.5)
            sumo = fleet.driver.sumo
            driving = [v for v in sumo.vehicle.getIDList() if v not in sumo.simulation.getStartingTeleportIDList()]
            active = [r.ego for r in fleet._recorder.active]
            assert set(active) <= set(driving)
            counts.append((len(active), len(driving)))
        egos = len(fleet.clients())
    assert all(a == min(3, d) for a, d in counts), counts
    assert egos > 4  # replaced as they left


def test_sumo_warnings_go_to_the_log(cross, tmp_path, capfd):  # noqa: F811
    out = tmp_path / "rec"
    with Fleet(FleetConfig(str(cross), egos=3, seed=1, time_to_teleport=3.0, persons=False), out=out) as fleet:
        fleet.advance(60.0)
    summary = fleet.summary()
    lines = (out / SUMO_LOG).read_text().splitlines()
    warnings = [line for line in lines if line.startswith("Warning:")]
    assert warnings and any("Teleporting" in w for w in warnings)
    assert summary["sumo_warnings"] == len(warnings) and summary["teleports"] > 0
    assert json.loads((out / "fleet.json").read_text())["summary"] == summary
    captured = capfd.readouterr()
    assert "Warning:" not in captured.out + captured.err


def test_sumocfg_outputs_are_written_into_the_recording(ns, tmp_path):
    extra = """
  <output><tripinfo-output value="trips.xml"/><summary-output value="out/summary.xml"/></output>
  <report><message-log value="messages.txt"/></report>"""
    cfg = _copy_scenario(ns, tmp_path / "scen", _config(extra=extra))
    out = tmp_path / "rec"
    with Fleet(FleetConfig(str(cfg), egos=1, seed=0), out=out) as fleet:
        fleet.advance(20.0)
    for name in ("trips.xml", "summary.xml", "messages.txt"):
        assert (out / name).is_file(), name
    assert "<tripinfos" in (out / "trips.xml").read_text()
    with Fleet(FleetConfig(str(cfg), egos=1, seed=0)) as fleet:  # no recording folder: a scratch one
        fleet.advance(5.0)
    assert sorted(p.name for p in cfg.parent.iterdir()) == sorted(p.name for p in ns.glob("*.xml")) + ["ns.sumocfg"]


def test_sumo_error_mid_run_keeps_the_partial_recording(ns, tmp_path):
    # SUMO reads routes ahead of time, one vehicle past its look-ahead of 200 s: this one is
    # read at about 40 s
    later = "".join(f'  <vehicle id="v{t}" type="car" depart="{t}"><route edges="SC CN"/></vehicle>\n' for t in range(20, 250, 20))
    routes = NS_ROUTES.replace("</routes>", later + '  <vehicle id="bad" depart="250"><route edges="SC nowhere"/></vehicle>\n</routes>')
    cfg = _copy_scenario(ns, tmp_path / "scen", _config(routes="bad.rou.xml", end=400.0))
    (cfg.parent / "bad.rou.xml").write_text(routes.replace('end="8"', 'end="200"'))
    out = tmp_path / "rec"
    with pytest.raises(SumoRunError, match=r"(?s)scenario 'ns'.*nowhere.*partial recording in .*rec is readable") as info:
        with Fleet(FleetConfig(str(cfg), egos=2, seed=0, persons=False), out=out) as fleet:
            fleet.advance(300.0)
    assert isinstance(info.value, RuntimeError)
    clients = open_recording(out)
    assert clients and sum(c.num_scenes for c in clients.values()) > 0
    assert all(len(c.scenes()) == c.num_scenes for c in clients.values())
    assert (out / SUMO_LOG).is_file()


def test_ego_folder_without_manifest_is_named(cross, tmp_path):  # noqa: F811
    out = tmp_path / "rec"
    with Fleet(FleetConfig(str(cross), egos=1, seed=0), out=out) as fleet:
        fleet.advance(8.0)
    (out / "ghost-ego").mkdir()
    with pytest.warns(RecordingWarning, match=r"ghost-ego: no dataset\.json"):
        clients = open_recording(out)
    assert clients


def test_summary_counts_from_the_configs_begin(ns, tmp_path):
    """A config that begins at 16:00 (57,600 s) simulates 12 s, not 57,612 s."""
    routes = NS_ROUTES.replace('begin="0" end="8"', 'begin="57600" end="57608"')
    cfg = _copy_scenario(ns, tmp_path / "scen", _config(routes="late.rou.xml", begin=57600.0, end=58000.0))
    (cfg.parent / "late.rou.xml").write_text(routes)
    with Fleet(FleetConfig(str(cfg), egos=2, seed=0, persons=False)) as fleet:
        fleet.advance(12.0)
    summary = fleet.summary()
    assert summary["simulated_s"] == 12.0 and summary["begin_s"] == 57600.0
    assert summary["vehicles_drove"] == 4 and summary["egos"] == 2


def test_frame_headings_fall_back_to_the_last_real_displacement():
    from fltp.cosim.extract import Window, frame_headings
    from fltp.model.scene import TOTAL_STEPS

    t = np.arange(TOTAL_STEPS)
    north_then_stop = np.stack([0.01 * (t % 2), np.minimum(t, 10) * 1.0], axis=1)  # jitter once stopped
    parked = np.zeros((TOTAL_STEPS, 2))
    west = np.stack([-1.0 * t, np.zeros(TOTAL_STEPS)], axis=1)
    tracks = np.stack([north_then_stop, parked, west])
    headings = np.full((3, TOTAL_STEPS), np.nan)
    headings[2] = 0.25  # SUMO's angle wins over the displacement (west)
    w = Window(ego="e", start_step=0, t0=0.0, agent_ids=("e", "p", "w"), types=np.zeros(3, np.int8),
               tracks=tracks, observed=np.ones((3, TOTAL_STEPS), bool), headings=headings)
    got = frame_headings(w)
    assert got[0] == pytest.approx(math.pi / 2, abs=0.02) and math.isnan(got[1]) and got[2] == 0.25
