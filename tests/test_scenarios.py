"""Shipped scenarios, the generator, scenario parsing and its errors."""

from __future__ import annotations

import filecmp
import shutil

import pytest
from fltp.cosim.fleet import Fleet
from fltp.cosim.schema import FleetConfig
from fltp.scenarios.generate import generate
from fltp.scenarios.registry import (
    SHIPPED_DIR,
    ScenarioError,
    list_scenarios,
    load_scenario,
    parse_schedule,
    shipped_names,
)


def test_shipped_scenarios_are_labelled_and_distinct():
    scenarios = list_scenarios()
    assert {s.name for s in scenarios} >= {"grid", "highway", "town"}
    labels = [s.label for s in scenarios]
    assert len(set(labels)) == len(labels)  # different "cities": non-IID clients
    for s in scenarios:
        assert s.sumocfg.is_file() and s.net_file.is_file() and s.route_files
        assert s.schedule, f"{s.name} has no drift schedule"
        assert s.shipped


@pytest.mark.parametrize("name", shipped_names())
def test_every_shipped_scenario_loads_and_steps(name):
    with Fleet(FleetConfig(name, egos=4, seed=1)) as fleet:
        update = fleet.advance(25.0)
        assert update.steps == 250 and update.joined
        assert fleet.num_vehicles > 0
        assert update.total_new_scenes > 0
        scene = next(s for ds in fleet.clients().values() for s in ds.scenes())
        assert scene.source == fleet.scenario.label


def test_shipped_demand_changes_over_time():
    import xml.etree.ElementTree as ET

    for s in list_scenarios():
        departs = [float(v.get("depart")) for v in ET.parse(s.route_files[0]).getroot().iter("vehicle")]
        assert 200 <= len(departs) <= 2000, s.name  # a few hundred vehicles
        end = max(departs)
        third = end / 3
        counts = [sum(a <= d < a + third for d in departs) for a in (0, third, 2 * third)]
        assert counts[1] < 0.7 * counts[0], (s.name, counts)  # off-peak between peaks


def test_generator_is_deterministic(tmp_path):
    a = generate("highway", 5, tmp_path / "a", duration=120.0)
    b = generate("highway", 5, tmp_path / "b", duration=120.0)
    generate("highway", 6, tmp_path / "c", duration=120.0)
    files = sorted(p.name for p in (tmp_path / "a").iterdir())
    assert files == sorted(p.name for p in (tmp_path / "b").iterdir())
    _, mismatch, errors = filecmp.cmpfiles(tmp_path / "a", tmp_path / "b", files, shallow=False)
    assert not mismatch and not errors
    assert (tmp_path / "a" / "highway.rou.xml").read_text() != (tmp_path / "c" / "highway.rou.xml").read_text()
    assert a.label == b.label == "HWY" and a.schedule


def test_generate_grid_small_and_cli(tmp_path):
    from fltp.fl.cli.main import main

    assert main(["scenarios", "generate", "grid", "--seed", "2", "--out", str(tmp_path / "g"),
                 "--size", "3", "--duration", "90"]) == 0
    s = load_scenario(tmp_path / "g")
    assert s.label == "GRD" and s.net_file.name == "grid.net.xml"
    assert main(["scenarios", "list"]) == 0
    with pytest.raises(SystemExit):
        main(["scenarios", "generate", "moon", "--out", str(tmp_path / "m")])


def test_user_sumocfg_runs_unchanged(tmp_path):
    """A plain SUMO config with no scenario.toml: label from its name, no schedule."""
    src = SHIPPED_DIR / "highway"
    for f in ("highway.net.xml", "highway.rou.xml"):
        shutil.copy(src / f, tmp_path / f)
    cfg = tmp_path / "mine.sumocfg"
    cfg.write_text("""<configuration>
    <input><net-file value="highway.net.xml"/><route-files value="highway.rou.xml"/></input>
    <time><begin value="0"/><end value="60"/></time>
</configuration>""")
    before = cfg.read_text()
    s = load_scenario(cfg)
    assert s.label == "mine" and not s.schedule
    with Fleet(FleetConfig(str(cfg), egos=2, seed=0)) as fleet:
        assert fleet.advance(15.0).steps == 150
    assert cfg.read_text() == before


def test_generic_config_name_takes_the_folder_name(tmp_path):
    """Bologna's acosta/run.sumocfg and pasubio/run.sumocfg are "acosta" and "pasubio", not "run"."""
    src = SHIPPED_DIR / "highway"
    labels = []
    for city in ("acosta", "pasubio"):
        d = tmp_path / city
        d.mkdir()
        for f in ("highway.net.xml", "highway.rou.xml"):
            shutil.copy(src / f, d / f)
        (d / "run.sumocfg").write_text("""<configuration>
    <input><net-file value="highway.net.xml"/><route-files value="highway.rou.xml"/></input>
</configuration>""")
        by_file, by_folder = load_scenario(d / "run.sumocfg"), load_scenario(d)
        assert by_file.name == by_folder.name == city
        labels.append(by_file.label)
    assert labels == ["acosta", "pasubio"]


def test_bad_scenarios_named(tmp_path):
    with pytest.raises(ScenarioError, match="unknown scenario 'atlantis'"):
        load_scenario("atlantis")
    with pytest.raises(ScenarioError, match="no such SUMO config"):
        load_scenario(tmp_path / "missing.sumocfg")
    bad = tmp_path / "bad.sumocfg"
    bad.write_text("<configuration><input>")
    with pytest.raises(ScenarioError, match="bad.sumocfg: malformed XML"):
        load_scenario(bad)
    nonet = tmp_path / "nonet.sumocfg"
    nonet.write_text('<configuration><input><net-file value="gone.net.xml"/></input></configuration>')
    with pytest.raises(ScenarioError, match="gone.net.xml does not exist"):
        load_scenario(nonet)
    (tmp_path / "empty.net.xml").write_text("")
    emptycfg = tmp_path / "empty.sumocfg"
    emptycfg.write_text('<configuration><input><net-file value="empty.net.xml"/></input></configuration>')
    with pytest.raises(ScenarioError, match="empty.net.xml: empty file"):
        load_scenario(emptycfg)
    d = tmp_path / "s"
    d.mkdir()
    (d / "scenario.toml").write_text('label = "X"\nsumocfg = "x.sumocfg"\nspeed = 3\n')
    with pytest.raises(ScenarioError, match="scenario.toml: unknown key.*speed"):
        load_scenario(d)
    (d / "scenario.toml").write_text("label = [\n")
    with pytest.raises(ScenarioError, match="not a readable TOML"):
        load_scenario(d / "scenario.toml")


@pytest.mark.parametrize(
    "entry, message",
    [
        ({"action": "scale", "value": 1}, "'at'"),
        ({"at": 1, "action": "explode"}, "choose one of"),
        ({"at": 1, "action": "vtype"}, "needs key"),
        ({"at": 1, "action": "vtype", "type": "car", "colour": 1}, "does not take"),
        ({"at": 1, "action": "retype", "to": "x", "share": 2}, "share"),
        ({"at": 5, "action": "close_lane", "lane": "a_0", "until": 2}, "until"),
        ({"at": 1, "action": "reroute", "share": 0.2, "edges": []}, "edges"),
    ],
    ids=["no-time", "unknown-action", "missing-key", "extra-key", "share", "until", "edges"],
)
def test_bad_schedule_entries_named(entry, message):
    with pytest.raises(ScenarioError, match=message):
        parse_schedule([entry], where="x.toml")


def test_schedule_sorted():
    events = parse_schedule([{"at": 9, "action": "scale", "value": 1}, {"at": 2, "action": "scale", "value": 0.5}])
    assert [e.at for e in events] == [2.0, 9.0]


def test_a_closure_that_cuts_a_turn_is_named_before_the_run(caplog):
    """Closing the one lane that serves a turn stops SUMO mid-run at the next vehicle routed
    through it (the shipped grid did at 359 s); the schedule check says so and names the way
    out, and the shipped schedules slow such lanes instead."""
    import logging

    from fltp.cosim.schedule import DriftSchedule
    from fltp.scenarios.registry import ScheduleEvent

    grid = load_scenario("grid")
    with Fleet(FleetConfig("grid", egos=1, seed=0)) as fleet:
        fleet.advance(0.1)  # the shipped schedule passed its own check at start
        sumo = fleet.driver.sumo
        caplog.clear()
        with caplog.at_level(logging.WARNING, logger="fltp.cosim.schedule"):
            DriftSchedule([ScheduleEvent(10.0, "slow_lane", {"lane": "C2B2_1", "speed": 2.0})], seed=0).check(sumo)
            assert not caplog.records
            DriftSchedule([ScheduleEvent(10.0, "close_lane", {"lane": "C2B2_1"})], seed=0, where="grid").check(sumo)
        assert len(caplog.records) == 1
        assert "'C2B2_1' alone leads to B2B3" in caplog.text and "slow_lane" in caplog.text
        assert not [e for e in grid.schedule if e.action == "close_lane"]
        slow = DriftSchedule([ScheduleEvent(1.0, "slow_lane", {"lane": "C2B2_1", "speed": 2.0, "until": 2.0})], seed=0)
        limit = sumo.lane.getMaxSpeed("C2B2_1")
        slow.apply(sumo, 1.0, [])
        assert sumo.lane.getMaxSpeed("C2B2_1") == pytest.approx(2.0)
        slow.apply(sumo, 2.0, [])
        assert sumo.lane.getMaxSpeed("C2B2_1") == pytest.approx(limit)
