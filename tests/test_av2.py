"""Argoverse 2: the reader, the map and its centerlines, the scenes, the cache, the metrics and a
federated run, all on files generated in the exact released layout (tests/av2_fixtures.py)."""

from __future__ import annotations

import json
import math

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest
import torch
from av2_fixtures import FixtureTrack, make_dataset, straight_segment, write_scenario
from fltp.fl.experiments.data import (
    Av2DataError,
    av2_map,
    cache_index,
    iter_cached,
    make_partition,
    read_log_map,
    read_scenario,
)
from fltp.fl.experiments.data.av2 import prepare, scenario_paths, scene_from_scenario
from fltp.fl.experiments.data.av2_map import centerlines_from_boundaries, turn_directions
from fltp.model import (
    TURN_LEFT,
    TURN_NONE,
    TURN_RIGHT,
    ForecastMetrics,
    SceneError,
    TargetMetrics,
    collate,
    synthetic_scenes,
)
from fltp.model.constant_velocity import ConstantVelocity
from fltp.model.hivt import HiVT, HiVTConfig
from fltp.model.outputs import Prediction

STEPS = np.arange(110)


def _tiny(root, split="train", scenario_id="abc-123", **kw):
    """AV along +x at 1 m/step from (1000, 500), heading 0.1 rad as AV2 reports it; the focal
    track along +y from (1010, 505); 'late' seen at steps 40-60 only; 'later' only from step
    50 (no history: not an actor); 'scored' parked. Two lane segments near, one far."""
    steps = STEPS[:50] if split == "test" else STEPS
    tracks = [
        FixtureTrack("later", np.array([[1001.0, 501.0]] * 60), STEPS[50:]),
        FixtureTrack("focal", np.stack([1010.0 + 0 * steps, 505.0 + 0.5 * steps], 1), steps, category=3,
                     heading=np.full(len(steps), math.pi / 2)),
        FixtureTrack("AV", np.stack([1000.0 + steps, 500.0 + 0 * steps], 1), steps, heading=np.full(len(steps), 0.1)),
        FixtureTrack("late", np.array([[995.0, 490.0 + 0.1 * t] for t in range(40, 61)]), STEPS[40:61],
                     object_type="cyclist", category=0),
        FixtureTrack("scored", np.array([[1020.0, 480.0]] * len(steps)), steps, category=2),
    ]
    if split == "test":  # a test scenario ends at step 49
        tracks = [FixtureTrack(t.track_id, t.xy[t.steps < 50], t.steps[t.steps < 50],
                               None if t.heading is None else t.heading[t.steps < 50], t.object_type, t.category)
                  for t in tracks if (t.steps < 50).any()]
    segments = [
        straight_segment(7, 1000.0, 500.0, 40.0, successors=(8,), right_neighbor_id=8),
        straight_segment(8, 1000.0, 496.4, 40.0, lane_type="BIKE", is_intersection=True, predecessors=(7,),
                         left_neighbor_id=7),
        straight_segment(9, 5000.0, 5000.0, 40.0),  # far from every actor
    ]
    crossings = [(np.array([[1005.0, 495.0, 1.0], [1005.0, 505.0, 1.0]]), np.array([[1008.0, 495.0, 1.0], [1008.0, 505.0, 1.0]]))]
    return write_scenario(root, split, scenario_id, tracks, segments, city="austin", crossings=crossings, **kw)


# ---------------------------------------------------------------- parsing


def test_parquet_and_map_are_parsed(tmp_path):
    folder = _tiny(tmp_path)
    parquet, map_json = scenario_paths(folder)
    sc = read_scenario(parquet)
    assert (sc.scenario_id, sc.city, sc.focal_track_id, sc.num_timestamps) == ("abc-123", "austin", "focal", 110)
    assert sc.track_ids == ["later", "focal", "AV", "late", "scored"]  # by first row
    assert sc.object_types == ["vehicle", "vehicle", "vehicle", "cyclist", "vehicle"]
    assert sc.categories.tolist() == [1, 3, 1, 0, 2]
    av = sc.track_codes == 2
    assert np.allclose(sc.heading[av], 0.1) and np.allclose(sc.velocity[av], [10.0, 0.0])
    assert sc.timesteps[av].tolist() == list(range(110))

    m = read_log_map(map_json)
    assert m.lane_ids.tolist() == [7, 8, 9] and m.lane_types == ("VEHICLE", "BIKE", "VEHICLE")
    assert m.is_intersection.tolist() == [False, True, False]
    assert m.successors == ((8,), (), ()) and m.predecessors == ((), (7,), ())
    assert m.right_neighbors.tolist() == [8, -1, -1] and m.left_neighbors.tolist() == [-1, 7, -1]
    assert len(m.crossings) == 1 and m.crossings[0][1][:, :2].tolist() == [[1008.0, 495.0], [1008.0, 505.0]]
    # the centerline of a straight 3.6 m lane lies on its axis
    assert np.allclose(m.centerlines[0], np.stack([np.linspace(1000.0, 1040.0, 10), np.full(10, 500.0)], 1))
    # the lanes a scene takes: the rows' centerlines end to end, in the order asked, with their flags
    picked = m.lanes_at([2, 1])
    assert picked.counts.tolist() == [10, 10]
    assert np.array_equal(picked.points, np.concatenate([m.centerlines[2], m.centerlines[1]]))
    assert picked.is_intersection.tolist() == [False, True] and not picked.traffic_control.any()
    assert picked.turn_direction.tolist() == m.turn_directions[[2, 1]].tolist()


def test_tracks_are_numbered_by_first_row_whatever_the_stored_dictionary(tmp_path):
    parquet = scenario_paths(_tiny(tmp_path))[0]
    plain = read_scenario(parquet)
    table = pq.read_table(parquet)
    ids = table["track_id"].to_pylist()
    stored = sorted(set(ids), reverse=True) + ["never-seen"]  # another order, and an unused entry
    column = pa.DictionaryArray.from_arrays(pa.array([stored.index(t) for t in ids], pa.int32()), pa.array(stored))
    pq.write_table(table.set_column(table.schema.get_field_index("track_id"), "track_id", column), parquet)
    assert pq.read_schema(parquet).field("track_id").type == pa.dictionary(pa.int32(), pa.string())
    again = read_scenario(parquet)
    assert again.track_ids == plain.track_ids == ["later", "focal", "AV", "late", "scored"]
    assert np.array_equal(again.track_codes, plain.track_codes) and again.object_types == plain.object_types
    assert np.array_equal(again.categories, plain.categories)


def test_the_lane_query_takes_lanes_with_a_centerline_point_in_the_square(tmp_path, monkeypatch):
    m = read_log_map(scenario_paths(_tiny(tmp_path))[1])  # lanes 7 and 8 along x in [1000, 1040], 9 far away
    edge = 1040.0 + 10.0  # 10 m beyond lane 7's last centerline point: on the square's side, then just past it
    cases = {(edge, 500.0): [0, 1], (np.nextafter(edge, np.inf), 500.0): [], (1020.0, 510.0): [0],
             (1020.0, 486.4): [1], (5000.0, 5010.0): [2]}
    for pairs_limit in (1 << 17, 0):  # all pairs at once, and the k-d tree
        monkeypatch.setattr(av2_map, "_BROADCAST_PAIRS", pairs_limit)
        for point, rows in cases.items():
            assert m.lane_rows_near(np.array([point]), 10.0).tolist() == rows, (pairs_limit, point)
        assert m.lane_rows_near(np.array(list(cases)), 10.0).tolist() == [0, 1, 2]
        assert m.lane_rows_near(np.array(list(cases)), 10.0, ("BIKE",)).tolist() == [1]


def test_centerlines_are_the_hand_computed_midpoints():
    # an L-shaped left boundary (length 8) and a straight right one (length 9), 3 points each:
    # at arc fractions 0, 1/2, 1 the left is at (0,0), (4,0), (4,4) and the right at (0,-2), (4.5,-2), (9,-2)
    left = np.array([[0.0, 0.0, 0.0], [4.0, 0.0, 0.0], [4.0, 4.0, 0.0]])
    right = np.array([[0.0, -2.0, 0.0], [3.0, -2.0, 0.0], [9.0, -2.0, 0.0]])
    (line,) = centerlines_from_boundaries([left], [right], num=3)
    assert np.allclose(line, [[0.0, -1.0], [4.25, -1.0], [6.5, 1.0]])
    # ten points by default; a repeated point changes nothing; a height step counts in the arc length
    dup = np.array([[0.0, 2.0, 0.0], [0.0, 2.0, 0.0], [9.0, 2.0, 0.0]])
    flat = np.array([[0.0, -2.0, 0.0], [9.0, -2.0, 0.0]])
    (line,) = centerlines_from_boundaries([dup], [flat])
    assert np.allclose(line, np.stack([np.arange(10.0), np.zeros(10)], 1))
    hilly = np.array([[0.0, 2.0, 0.0], [3.0, 2.0, 4.0], [6.0, 2.0, 4.0]])  # arc 5 then 3
    (line,) = centerlines_from_boundaries([hilly], [np.array([[0.0, -2.0, 0.0], [8.0, -2.0, 0.0]])], num=3)
    # half way (arc 4 of 8) the left is 4/5 along its first segment, at x 2.4; the right at x 4
    assert np.allclose(line[1], [(2.4 + 4.0) / 2, 0.0])
    # a pivot: a one-point boundary pairs with every point of the other
    (line,) = centerlines_from_boundaries([np.array([[5.0, 0.0, 0.0]])], [np.array([[0.0, -2.0, 0.0], [10.0, -2.0, 0.0]])])
    assert np.allclose(line, [[2.5, -1.0], [7.5, -1.0]])


@pytest.mark.parametrize(
    "end, expected",
    [((10.0, 10.0), TURN_LEFT), ((10.0, -10.0), TURN_RIGHT), ((10.0, 2.0), TURN_NONE), ((12.0, 0.0), TURN_NONE)],
    ids=["left-90", "right-90", "bend-27", "straight"],
)
def test_turn_direction_from_the_centerline(end, expected):
    # first segment along +x, last segment from (6, 0) to the end point
    line = np.array([[0.0, 0.0], [3.0, 0.0], [6.0, 0.0], end])
    assert turn_directions([line]).tolist() == [expected]


def test_a_map_of_mixed_lanes_gives_each_lane_its_own_centerline(tmp_path):
    # regular lanes, pivots on either side and repeated points in one map: the map's batched
    # pass must give each lane what that lane alone gives (to rounding: arc lengths are summed
    # over the map's boundaries end to end)
    rng = np.random.default_rng(3)
    segments = []
    for k in range(24):
        n, m = [(1, 4), (5, 1), (3, 3), (6, 2)][k % 4]
        left = np.cumsum(rng.uniform(0.5, 3.0, (n, 3)), axis=0)
        right = np.cumsum(rng.uniform(0.5, 3.0, (m, 3)), axis=0) + [0.0, -3.5, 0.0]
        if n > 2 and k % 3 == 0:
            left[1] = left[0]
        segments.append(straight_segment(100 + k, 0.0, 0.0, 1.0))
        segments[-1].left, segments[-1].right = left, right
    tracks = [FixtureTrack("AV", np.stack([STEPS * 1.0, 0 * STEPS], 1), STEPS),
              FixtureTrack("f", np.ones((110, 2)), STEPS, category=3)]
    folder = write_scenario(tmp_path, "train", "mixed", tracks, segments)
    m = read_log_map(scenario_paths(folder)[1])
    for k, seg in enumerate(segments):
        (alone,) = centerlines_from_boundaries([seg.left], [seg.right])
        assert np.allclose(m.centerlines[k], alone, rtol=0.0, atol=1e-9), k
        assert m.turn_directions[k] == turn_directions([alone])[0]
    assert [len(c) for c in m.centerlines[:4]] == [4, 5, 10, 10]
    assert np.array_equal(np.concatenate(m.centerlines), m.centerline_points)


def test_map_fields_are_typed_and_the_unused_ones_skipped(tmp_path):
    path = scenario_paths(_tiny(tmp_path))[1]
    doc = json.loads(path.read_text())
    doc["drivable_areas"]["1"]["area_boundary"] = "not read"  # skipped, whatever it holds
    doc["lane_segments"]["7"]["centerline"] = [{"x": 0.0, "y": 0.0, "z": 0.0}]  # the file's own: not used
    path.write_text(json.dumps(doc))
    m = read_log_map(path)
    assert m.lane_ids.tolist() == [7, 8, 9] and m.centerline_counts.tolist() == [10, 10, 10]

    cases = {
        ("lane_segments", "8", "successors"): ([8.5], "lane segment 8: Expected `int`, got `float` - at `$.successors[0]`"),
        ("lane_segments", "7", "left_neighbor_id"): (2**64, "lane segment 7: Expected `int` <= 9223372036854775807"),
        ("lane_segments", "9", "is_intersection"): ("yes", "lane segment 9: Expected `bool`, got `str` - at `$.is_intersection`"),
        ("pedestrian_crossings", "9000", "edge2"): ([{"x": 1.0, "y": "a", "z": 0.0}], "pedestrian crossing 9000: Expected `float`, got `str`"),
    }
    for (table, key, field), (value, message) in cases.items():
        bad = json.loads(json.dumps(doc))
        bad[table][key][field] = value
        path.write_text(json.dumps(bad))
        with pytest.raises(av2_map.Av2MapError) as err:
            read_log_map(path)
        assert str(path) in str(err.value) and message in str(err.value) and "re-extract" in str(err.value), field
    for text, message in (('{"lane_segments": {', "not a readable map JSON"), ("[]", "Expected `object`, got `array`"),
                          ('{"lane_segments": {"7": {"id": 7, "x": NaN}}}', "not a readable map JSON")):
        path.write_text(text)
        with pytest.raises(av2_map.Av2MapError, match=message):
            read_log_map(path)

def test_scene_frame_masks_lanes_and_scored_tracks(tmp_path):
    scene = scene_from_scenario(_tiny(tmp_path))
    assert (scene.scene_id, scene.source, scene.historical_steps, scene.future_steps) == ("abc-123", "austin", 50, 60)
    assert scene.num_agents == 4  # 'later' has no row in the first 50 steps
    assert (scene.av_index, scene.agent_index) == (1, 0)  # actors by first history row: focal, AV, late, scored
    assert scene.meta == {"split": "train", "scored_agents": "0 3"}
    assert torch.allclose(scene.origin, torch.tensor([1049.0, 500.0]))
    assert scene.theta == pytest.approx(0.1)  # AV2's heading, not the displacement's 0
    c, s = math.cos(0.1), math.sin(0.1)
    x, y = 10.0 - 49.0, 5.0 + 24.5  # the focal track's world offset from the AV at step 49, turned by -0.1 rad
    assert torch.allclose(scene.positions[0, 49], torch.tensor([x * c + y * s, -x * s + y * c]), atol=1e-4)
    assert scene.rotate_angles[0].item() == pytest.approx(math.pi / 2 - 0.1, abs=1e-6)
    assert scene.rotate_angles[1].item() == pytest.approx(0.0, abs=1e-6)
    late = scene.padding_mask[2]  # seen at steps 40-60, so present at 49 with 11 future steps
    assert late[:40].all() and not late[40:61].any() and late[61:].all()
    assert scene.bos_mask[2].nonzero().flatten().tolist() == [40]
    assert not scene.padding_mask[0].any() and not scene.padding_mask[1].any()
    # lanes 7 and 8 (9 vectors each), not the far lane 9; no traffic control in AV2
    assert scene.num_lanes == 18 and scene.is_intersections.tolist() == [False] * 9 + [True] * 9
    assert not scene.traffic_controls.any()


def test_lane_types_choose_the_lane_vectors(tmp_path):
    scene = scene_from_scenario(_tiny(tmp_path), lane_types=("VEHICLE",))
    assert scene.num_lanes == 9 and not scene.is_intersections.any()


def test_test_split_has_no_future(tmp_path):
    scene = scene_from_scenario(_tiny(tmp_path, split="test"), split="test")
    assert scene.future_steps == 60 and scene.padding_mask[:, 50:].all()


def test_hivt_runs_on_av2_scenes_and_refuses_other_step_counts(tmp_path):
    scene = scene_from_scenario(_tiny(tmp_path))
    batch = collate([scene, scene.with_(scene_id="b")])
    small = {"embed_dim": 16, "num_heads": 2, "num_temporal_layers": 1, "num_global_layers": 1}
    model = HiVT(HiVTConfig.preset("hivt64-av2", **small)).eval()
    pred = model(batch)
    assert pred.loc.shape == (6, 8, 60, 2)
    with pytest.raises(SceneError, match="50 observed . 60 future steps, the model 20 . 30"):
        HiVT(HiVTConfig.preset("hivt64", **small))(batch)
    with pytest.raises(SceneError, match="has 20 observed . 30 future steps"):
        collate([scene, synthetic_scenes(1, seed=1)[0]])
    cv = ConstantVelocity()(batch)
    assert cv.loc.shape == (6, 8, 60, 2)
    metrics = TargetMetrics()
    metrics.update(cv, batch)  # the focal track drives at 5 m/s along its heading: a 0 m error mode exists
    assert metrics.compute()["min_fde"] < 1e-3
    with pytest.raises(SceneError, match="'bos_mask' holds 110 observed steps; it needs at least 2 and fewer than the 110"):
        scene.with_(bos_mask=torch.zeros(scene.num_agents, 110, dtype=torch.bool))


# ---------------------------------------------------------------- metrics


def test_forecast_metrics_by_hand(tmp_path):
    scene = scene_from_scenario(_tiny(tmp_path))
    batch = collate([scene])
    truth = batch.local_future_targets()  # [N, 60, 2]
    n = batch.num_agents
    loc = torch.zeros(2, n, 60, 2)
    loc[0] = truth + torch.tensor([3.0, 0.0])  # mode 0: 3 m off everywhere
    loc[1] = truth
    loc[1, :, -1] += torch.tensor([0.0, 1.0])  # mode 1: exact but 1 m off at the end
    pi = torch.log(torch.tensor([[0.75, 0.25]])).expand(n, 2)
    pred = Prediction(loc=loc, scale=torch.ones_like(loc), pi=pi)
    focal = ForecastMetrics()
    focal.update(pred, batch)
    got = focal.compute()
    assert got["min_fde_2"] == pytest.approx(1.0) and got["min_ade_2"] == pytest.approx(1.0 / 60)
    assert got["mr_2"] == 0.0 and got["brier_min_fde_2"] == pytest.approx(1.0 + 0.75**2)
    assert got["min_fde_1"] == pytest.approx(3.0) and got["min_ade_1"] == pytest.approx(3.0) and got["mr_1"] == 1.0
    scored = ForecastMetrics(agents="scored")
    scored.update(pred, batch)
    assert scored.counts["min_fde_2"] == 2  # focal and 'scored'
    with pytest.raises(ValueError, match="'focal' or 'scored'"):
        ForecastMetrics(agents="all")


# ---------------------------------------------------------------- bad input


def _bad(root):
    """Scenario folders under ``root/train`` that cannot become scenes, and the message each must give."""
    def tiny(name, **kw):
        return _tiny(root, scenario_id=f"bad-{name}", **kw)

    no_focal = tiny("nofocal", focal_track_id="nobody")
    nan = tiny("nan")
    parquet = scenario_paths(nan)[0]
    table = pq.read_table(parquet)
    xs = table["position_x"].to_numpy().copy()
    xs[7] = np.nan
    pq.write_table(table.set_column(table.schema.get_field_index("position_x"), "position_x", pa.array(xs)), parquet)
    no_map = tiny("nomap")
    scenario_paths(no_map)[1].unlink()
    column = tiny("column", drop_columns=("heading",))
    truncated = tiny("truncated")
    data = scenario_paths(truncated)[0].read_bytes()
    scenario_paths(truncated)[0].write_bytes(data[: len(data) // 2])
    bad_map = tiny("badmap")
    doc = json.loads(scenario_paths(bad_map)[1].read_text())
    del doc["lane_segments"]["8"]["left_lane_boundary"]
    scenario_paths(bad_map)[1].write_text(json.dumps(doc))
    return {
        "no focal track": (no_focal, "field 'object_category' marks ['focal'] as FOCAL_TRACK (3), field 'focal_track_id' names 'nobody'"),
        "NaN position": (nan, "field 'position_x' is empty, NaN or infinite in 1 row"),
        "map missing": (no_map, "log_map_archive_bad-nomap.json: scenario map not found"),
        "missing column": (column, "column(s) heading missing"),
        "truncated": (truncated, "not a readable scenario parquet, perhaps truncated"),
        "map field": (bad_map, "lane segment 8: Object missing required field `left_lane_boundary`"),
    }


def test_each_bad_input_names_the_file_field_and_fix(tmp_path):
    for what, (folder, message) in _bad(tmp_path).items():
        with pytest.raises(Av2DataError) as err:
            scene_from_scenario(folder)
        text = str(err.value)
        assert str(folder) in text and message in text and "re-extract" in text and "\n" not in text, (what, text)


def test_a_scenario_wide_field_must_hold_one_value(tmp_path):
    parquet = scenario_paths(_tiny(tmp_path))[0]
    table = pq.read_table(parquet)
    cities = ["austin"] * (table.num_rows - 1) + ["miami"]
    pq.write_table(table.set_column(table.schema.get_field_index("city"), "city", pa.array(cities)), parquet)
    with pytest.raises(Av2DataError, match=r"field 'city' holds \['austin', 'miami'\], one value for the whole scenario"):
        read_scenario(parquet)


def test_bad_inputs_are_counted_and_skipped(tmp_path):
    bad = _bad(tmp_path)
    _tiny(tmp_path, scenario_id="good")
    report = prepare(tmp_path, "train", tmp_path / "cache", workers=1, on_error="skip", progress=False)
    assert report.scenes == 1 and set(report.skipped) == {folder.name for folder, _ in bad.values()}
    with pytest.raises(Av2DataError, match="bad-badmap.*lane segment 8"):
        prepare(tmp_path, "train", tmp_path / "cache2", workers=1, progress=False)


# ---------------------------------------------------------------- cache, partition, federated run


@pytest.fixture(scope="module")
def av2_root(tmp_path_factory):
    root = tmp_path_factory.mktemp("av2")
    make_dataset(root, [("austin", 4), ("miami", 2), ("washington-dc", 2)], "train", seed=1, num_tracks=8, num_segments=20)
    make_dataset(root, [("pittsburgh", 2), ("palo-alto", 1), ("dearborn", 1)], "val", seed=2, num_tracks=8, num_segments=20)
    return root


def test_parallel_prepare_equals_serial_and_resumes(av2_root, tmp_path):
    serial = prepare(av2_root, "train", tmp_path / "s", workers=1, shard_size=3, progress=False)
    assert serial.scenes == 8 and serial.shards_done == 3
    parallel = prepare(av2_root, "train", tmp_path / "p", workers=2, shard_size=3, progress=False)
    assert parallel.scenes == 8
    a, b = list(iter_cached(tmp_path / "s")), list(iter_cached(tmp_path / "p"))
    assert [s.scene_id for s in a] == [s.scene_id for s in b]
    assert all(torch.equal(x.positions, y.positions) and torch.equal(x.lane_vectors, y.lane_vectors) for x, y in zip(a, b))
    again = prepare(av2_root, "train", tmp_path / "s", workers=1, shard_size=3, progress=False)
    assert again.shards_reused == 3 and again.scenes_made == 0
    with pytest.raises(ValueError, match="prepared from other files or settings"):
        prepare(av2_root, "train", tmp_path / "s", workers=1, shard_size=3, lane_types=("BUS",), progress=False)


def test_city_partitions_follow_each_citys_share(av2_root, tmp_path):
    prepare(av2_root, "train", tmp_path / "c", workers=1, progress=False)
    records = cache_index(tmp_path / "c")
    part = make_partition(records, "city", seed=0, num_clients=4, proportional=True)
    assert [c.client_id for c in part.clients] == ["austin-00", "austin-01", "miami-00", "washington-dc-00"]
    fixed = make_partition(records, "city", seed=0, clients_per_city=2)
    assert [len(c) for c in fixed.clients] == [2, 2, 1, 1, 1, 1]


def test_two_round_fltp_run_on_a_city_partition(av2_root, tmp_path):
    from fltp.fl.cli.main import main
    from fltp.fl.experiments.experiment import load_config, run_experiment

    for split in ("train", "val"):
        assert main(["--quiet", "av2", "prepare", str(av2_root), "--split", split, "--out", str(tmp_path / split),
                     "--workers", "1"]) == 0
    assert main(["--quiet", "av2", "partition", str(tmp_path / "train"), "--scheme", "city", "--proportional",
                 "--num-clients", "4", "--out", str(tmp_path / "p.json")]) == 0
    config = tmp_path / "run.toml"
    config.write_text(
        f'[data]\nsource = "av2"\npartition = "{tmp_path / "p.json"}"\ncache = "{tmp_path / "train"}"\n'
        f'validation_cache = "{tmp_path / "val"}"\n\n'
        '[model]\npreset = "hivt64-av2"\nembed_dim = 16\nnum_heads = 2\nnum_temporal_layers = 1\nnum_global_layers = 1\n\n'
        '[fl]\nstrategy = "fltp"\nrounds = 2\nf1 = 0.5\nf2 = 1.0\nepochs = 1\nbatch_size = 4\n'
    )
    result = run_experiment(load_config(config), tmp_path / "run")
    assert result.rounds == 2 and math.isfinite(result.final_metrics["min_fde"])
    with pytest.raises(ValueError, match='source = "av2" needs partition and cache'):
        load_config(None, ['data.source="av2"'])


_RUN_MODEL = '[model]\npreset = "hivt64-av2"\nembed_dim = 16\nnum_heads = 2\nnum_temporal_layers = 1\nnum_global_layers = 1\n\n'


def _caches(av2_root, tmp_path):
    """The train and val caches and a proportional city partition of the train one."""
    from fltp.fl.experiments.data.partition import write_partition

    for split in ("train", "val"):
        prepare(av2_root, split, tmp_path / split, workers=1, progress=False)
    part = make_partition(cache_index(tmp_path / "train"), "city", num_clients=4, seed=0, proportional=True)
    write_partition(tmp_path / "p.json", part)
    return tmp_path / "p.json"


def test_an_av2_run_records_av2_metrics_of_its_final_model(av2_root, tmp_path):
    import pandas as pd
    from fltp.fl.experiments.evaluate import load_model
    from fltp.fl.experiments.experiment import load_config, run_experiment

    partition = _caches(av2_root, tmp_path)
    config = tmp_path / "run.toml"
    config.write_text(
        f'[data]\nsource = "av2"\npartition = "{partition}"\ncache = "{tmp_path / "train"}"\n'
        f'validation_cache = "{tmp_path / "val"}"\n\n{_RUN_MODEL}'
        '[fl]\nstrategy = "fltp"\nrounds = 2\nf1 = 0.5\nf2 = 1.0\nepochs = 1\nbatch_size = 4\neval_batch_size = 3\n'
    )
    run_experiment(load_config(config), tmp_path / "run")
    rounds = pd.read_csv(tmp_path / "run" / "rounds.csv")
    final = rounds[rounds["round"] == 2].iloc[0]

    # the final model's predictions on the whole validation set in one batch
    model = load_model(tmp_path / "run").eval()
    batch = collate(list(iter_cached(tmp_path / "val")))
    with torch.no_grad():
        pred = model(batch)
    direct = ForecastMetrics()
    direct.update(pred, batch)
    want = direct.compute()
    for k in (1, 6):
        prefix = "k1_" if k == 1 else ""
        for name in ("min_ade", "min_fde", "mr"):
            assert final[f"val_{prefix}{name}"] == pytest.approx(want[f"{name}_{k}"], rel=1e-5, abs=1e-6), (k, name)
    assert final["val_brier_min_fde"] == pytest.approx(want["brier_min_fde_6"], rel=1e-5)
    assert rounds["val_k1_min_fde"].notna().all() and "cv_k1_min_fde" not in rounds

    summary = pd.read_csv(tmp_path / "run" / "summary.csv")
    assert {"k1_min_ade", "k1_min_fde", "k1_mr", "brier_min_fde"} <= set(summary.columns)
    assert summary.loc[summary["round"] == 2, "k1_min_fde"].iloc[0] == pytest.approx(final["val_k1_min_fde"])
    assert "K = 1 (the most likely mode)" in (tmp_path / "run" / "report.md").read_text()


def test_only_av2_runs_add_av2_metrics():
    from fltp.fl.engine.local_update import AV2_K1_METRICS, evaluate
    from fltp.fl.experiments.experiment import load_config

    assert load_config(None, []).fl.eval_metrics == "target"
    assert load_config(None, ['data.source="av2"', 'data.partition="p.json"', 'data.cache="c"']).fl.eval_metrics == "av2"
    scenes = synthetic_scenes(6, seed=4)
    model = HiVT(HiVTConfig(embed_dim=16, num_heads=2, num_temporal_layers=1, num_global_layers=1))
    plain = evaluate(model, None, scenes, batch_size=4)
    with_av2 = evaluate(model, None, scenes, batch_size=4, suite="av2")
    assert set(with_av2) - set(plain) == set(AV2_K1_METRICS)
    assert not any(k.startswith("k1_") for k in plain)
    assert {k: with_av2[k] for k in plain} == plain
    with pytest.raises(ValueError, match="eval_metrics 'av3' is not one of target, av2"):
        load_config(None, ['fl.eval_metrics="av3"'])


def test_an_av2_study_tables_the_k1_metrics(av2_root, tmp_path):
    import pandas as pd
    from fltp.fl.cli.main import main

    for split in ("train", "val"):
        prepare(av2_root, split, tmp_path / split, workers=1, progress=False)
    spec = tmp_path / "study.toml"
    spec.write_text(
        f'[data]\nsource = "av2"\nclients = 4\ncache = "{tmp_path / "train"}"\nvalidation_cache = "{tmp_path / "val"}"\n\n'
        f'{_RUN_MODEL}[fl]\nrounds = 1\nf1 = 0.5\nf2 = 1.0\nepochs = 1\nbatch_size = 4\n\n'
        '[study]\nseeds = 1\nstrategies = ["fltp", "constant_velocity"]\n\n[study.factors]\npartition = ["city:proportional"]\n'
    )
    assert main(["--quiet", "study", str(spec), "--out", str(tmp_path / "study")]) == 0
    summary = pd.read_csv(tmp_path / "study" / "summary.csv")
    assert {"val_k1_min_fde", "final:val_k1_min_fde"} <= set(summary["metric"])
    text = (tmp_path / "study" / "study.md").read_text()
    assert "minFDE K=1" in text and "brier-minFDE" in text


# ---------------------------------------------------------------- the av2 API, where installed


def test_parsing_and_centerlines_match_the_av2_api(tmp_path):
    serialization = pytest.importorskip("av2.datasets.motion_forecasting.scenario_serialization")
    map_api = pytest.importorskip("av2.map.map_api")
    root = make_dataset(tmp_path, [("miami", 1)], "val", seed=5)  # 50 tracks, 150 segments, bends included
    for folder in [_tiny(tmp_path), *sorted((root / "val").iterdir())]:
        parquet, map_json = scenario_paths(folder)
        theirs = serialization.load_argoverse_scenario_parquet(parquet)
        ours = read_scenario(parquet)
        assert (theirs.scenario_id, theirs.focal_track_id, theirs.city_name) == (ours.scenario_id, ours.focal_track_id, ours.city)
        for track in theirs.tracks:
            rows = ours.track_codes == ours.track_ids.index(track.track_id)
            assert ours.object_types[ours.track_ids.index(track.track_id)] == track.object_type.value
            assert ours.categories[ours.track_ids.index(track.track_id)] == track.category.value
            assert ours.timesteps[rows].tolist() == [s.timestep for s in track.object_states]
            assert np.array_equal(ours.xy[rows], np.array([s.position for s in track.object_states]))
            assert np.array_equal(ours.heading[rows], [s.heading for s in track.object_states])
        official = map_api.ArgoverseStaticMap.from_json(map_json)
        mine = read_log_map(map_json)
        assert sorted(official.vector_lane_segments) == sorted(mine.lane_ids.tolist())
        for k, lane_id in enumerate(mine.lane_ids.tolist()):
            seg = official.vector_lane_segments[lane_id]
            assert np.allclose(official.get_lane_segment_centerline(lane_id)[:, :2], mine.centerlines[k], atol=1e-9)
            assert (seg.is_intersection, seg.lane_type.value) == (bool(mine.is_intersection[k]), mine.lane_types[k])
            assert (tuple(seg.successors), tuple(seg.predecessors)) == (mine.successors[k], mine.predecessors[k])
            assert (seg.right_neighbor_id or -1, seg.left_neighbor_id or -1) == (mine.right_neighbors[k], mine.left_neighbors[k])
        assert len(official.vector_pedestrian_crossings) == len(mine.crossings)


def test_segments_with_many_points_resample_like_the_reference(tmp_path):
    # an uneven boundary: a numpy re-implementation of chordal arc-length resampling
    rng = np.random.default_rng(0)
    left = np.cumsum(rng.uniform(0.5, 3.0, (7, 3)), axis=0)
    right = left + [0.0, -3.5, 0.2]
    right = np.concatenate([right[:3], (right[3:4] + right[4:5]) / 2, right[4:]])

    def reference(points, num):
        arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
        return np.stack([np.interp(np.linspace(0, arc[-1], num), arc, points[:, d]) for d in range(3)], 1)

    (line,) = centerlines_from_boundaries([left], [right])
    assert np.allclose(line, ((reference(left, 10) + reference(right, 10)) / 2)[:, :2])


def test_a_study_takes_av2_caches_and_proportional_city_partitions(av2_root, tmp_path):
    import tomllib
    from fltp.fl.experiments.study import Study, parse_spec

    prepare(av2_root, "train", tmp_path / "train", workers=1, progress=False)
    text = (
        f'[data]\nsource = "av2"\nclients = 4\ncache = "{tmp_path / "train"}"\n\n'
        '[model]\npreset = "hivt64-av2"\nembed_dim = 16\nnum_heads = 2\nnum_temporal_layers = 1\nnum_global_layers = 1\n\n'
        '[fl]\nrounds = 1\nf1 = 0.5\nf2 = 1.0\n\n'
        '[study]\nseeds = 1\nstrategies = ["fltp"]\n\n[study.factors]\npartition = ["city:proportional", "city", "iid"]\n'
    )
    study = Study(parse_spec(tomllib.loads(text)), text, tmp_path / "study")
    study.make_partitions()
    made = {p.parent.name: json.loads(p.read_text()) for p in (tmp_path / "study" / "partitions").rglob("*.json")}
    assert sorted(made) == ["partition-city", "partition-city-proportional", "partition-iid"]
    # 4 clients: by share (austin 4 of 8 scenes) or 4 // 3 cities = 1 each
    assert [c["id"] for c in made["partition-city-proportional"]["clients"]] == ["austin-00", "austin-01", "miami-00", "washington-dc-00"]
    assert [c["id"] for c in made["partition-city"]["clients"]] == ["austin-00", "miami-00", "washington-dc-00"]
    assert all(run.doc["data"]["source"] == "av2" for run in study.runs)
