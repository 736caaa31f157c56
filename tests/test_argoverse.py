"""Argoverse v1.1 CSVs to scenes: hand-checked tensors, a per-actor reference of HiVT's
preprocessing, bad inputs, and the resumable, parallel cache."""

from __future__ import annotations

import itertools
import json
import math

import numpy as np
import pandas as pd
import pytest
import torch
from argoverse_fixtures import AV_ID, COLUMNS, FixtureLane, make_dataset, write_csv, write_map
from fltp.fl.experiments.data import (
    ArgoverseDataError,
    cache_index,
    iter_cached,
    load_city_map,
    prepare,
    scene_from_csv,
)
from fltp.fl.experiments.data.argoverse import load_maps_present
from fltp.model import load_scenes


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    return make_dataset(tmp_path_factory.mktemp("argoverse"), {"train": 14, "val": 2, "test": 4})


@pytest.fixture(scope="module")
def maps(dataset):
    return load_maps_present(dataset / "map_files")


# ---------------------------------------------------------------- a hand-checked sequence


def _tiny_rows(city="PIT", steps=50):
    """AV driving north at 1 m/step from (3000.123456789, 2000); the AGENT seen from step 0;
    'late' from step 5 to 5 only; 'future' only after step 20; rows in a shuffled order."""
    rows = []
    for t in range(steps):
        ts = 100.0 + 0.1 * t
        step_rows = [(ts, AV_ID, "AV", 3000.123456789, 2000.0 + t, city)]
        step_rows.append((ts, "agent", "AGENT", 3005.0 + 0.5 * t, 2010.0, city))
        step_rows.append((ts, "other", "OTHERS", 2990.0, 2030.0 - t, city))
        if t == 5:
            step_rows.append((ts, "late", "OTHERS", 3001.0, 2001.0, city))
        if t >= 22:
            step_rows.append((ts, "future", "OTHERS", 3002.0, 2002.0, city))
        # first rows: other, then agent, then AV at step 0
        order = [2, 1, 0, 3, 4] if t == 0 else [0, 2, 1, 3, 4]
        rows += [step_rows[i] for i in order if i < len(step_rows)]
    return rows


@pytest.fixture
def tiny_map_dir(tmp_path):
    lanes = [
        FixtureLane(11, np.array([[3000.0, 2010.0], [3000.0, 2020.0], [3001.0, 2030.0]]), turn_direction="RIGHT"),
        FixtureLane(12, np.array([[2000.0, 2000.0], [2001.0, 2000.0]])),  # far away
    ]
    write_map(tmp_path / "map_files", "PIT", lanes)
    return tmp_path / "map_files"


def test_hand_checked_scene(tmp_path, tiny_map_dir):
    path = write_csv(tmp_path / "123.csv", _tiny_rows())
    scene = scene_from_csv(path, {"PIT": load_city_map(tiny_map_dir, "PIT")})
    assert scene.scene_id == "123" and scene.source == "PIT" and scene.meta == {"split": "train"}
    assert scene.timestamp == 100.0
    # actors by first appearance: other, agent, AV, late; 'future' is dropped
    assert scene.num_agents == 4 and scene.av_index == 2 and scene.agent_index == 1
    # origin: the AV at step 19, cast to float32 first
    assert scene.origin.dtype == torch.float32
    assert torch.equal(scene.origin, torch.tensor([3000.123456789, 2019.0], dtype=torch.float32))
    assert math.isclose(scene.theta, math.pi / 2, abs_tol=1e-6)
    # the AV frame: the AV drives along +x, one metre per step
    av = scene.positions[scene.av_index]
    assert torch.allclose(av[19], torch.zeros(2), atol=1e-4)
    assert torch.allclose(av[18], torch.tensor([-1.0, 0.0]), atol=1e-4)
    assert torch.allclose(av[49], torch.tensor([30.0, 0.0]), atol=1e-3)
    # world (3005 + 0.5 t, 2010) at t = 19 -> AV frame (-9, -(3005 + 9.5 - x0))
    want = torch.tensor([2010.0 - 2019.0, -(3014.5 - 3000.123456789)])
    assert torch.allclose(scene.positions[1, 19], want, atol=1e-3)
    assert torch.allclose(scene.rotate_angles[1], torch.tensor(-math.pi / 2), atol=1e-4)  # east in the AV frame
    assert torch.allclose(scene.rotate_angles[2], torch.tensor(0.0), atol=1e-4)
    # masks: 'late' seen once (step 5): padded elsewhere, one bos, no future to predict
    late = 3
    assert scene.padding_mask[late].tolist() == [t != 5 for t in range(50)]
    assert scene.bos_mask[late].tolist() == [t == 5 for t in range(20)]
    assert scene.rotate_angles[late] == 0.0
    assert not scene.padding_mask[:3].any()
    assert scene.bos_mask[:3, 0].all() and not scene.bos_mask[:3, 1:].any()
    # lanes: lane 11 only (2 vectors), flags carried per vector
    assert scene.num_lanes == 2 and scene.turn_directions.tolist() == [2, 2]
    start = torch.tensor([3000.0, 2010.0], dtype=torch.float32) - scene.origin
    assert torch.allclose(scene.lane_positions[0], torch.stack([start[1], -start[0]]), atol=1e-3)


def test_lane_query_uses_float32_bounds_end_to_end(tmp_path):
    # the AV's x at step 19 in float32, minus 50 in float32: HiVT's query box edge
    edge = float(np.float32(np.float32(3000.123456789) - np.float32(50.0)))
    below = float(np.nextafter(edge, -np.inf))
    line = np.array([[2900.0, 2019.0], [2940.0, 2019.0]])
    lanes = [FixtureLane(21, line, box=(2900.0, 2017.0, edge, 2021.0)),  # touches the query box
             FixtureLane(22, line + [0, 1], box=(2900.0, 2018.0, below, 2022.0))]  # misses it by 1 ulp
    write_map(tmp_path / "map_files", "PIT", lanes)
    city = load_city_map(tmp_path / "map_files", "PIT")
    rows = [(*r[:3], r[3] if r[2] == "AV" else 3000.123456789, *r[4:]) for r in _tiny_rows()]
    scene = scene_from_csv(write_csv(tmp_path / "5.csv", rows), {"PIT": city})
    assert scene.num_lanes == 1
    want = (torch.tensor(line[0], dtype=torch.float32) - scene.origin)
    assert torch.allclose(scene.lane_positions[0], torch.stack([want[1], -want[0]]), atol=1e-3)


def test_test_split_has_no_future(tmp_path, tiny_map_dir):
    path = write_csv(tmp_path / "7.csv", _tiny_rows(steps=20))
    scene = scene_from_csv(path, {"PIT": load_city_map(tiny_map_dir, "PIT")}, split="test")
    assert scene.padding_mask[:, 20:].all() and not scene.positions[:, 20:].any()
    assert scene.meta == {"split": "test"}


# ---------------------------------------------------------------- a reference of HiVT's steps


def _overlaps(boxes, q):
    return (boxes[:, 0] <= q[2]) & (q[0] <= boxes[:, 2]) & (boxes[:, 1] <= q[3]) & (q[1] <= boxes[:, 3])


def reference_scene(path, city_map):
    """HiVT's preprocessing restated per actor with pandas, float32 as it casts."""
    df = pd.read_csv(path)
    stamps = sorted(df["TIMESTAMP"].unique())
    step_of = {t: k for k, t in enumerate(stamps)}
    actors = list(df[df["TIMESTAMP"].isin(stamps[:20])]["TRACK_ID"].unique())
    df = df[df["TRACK_ID"].isin(actors)]
    av = df[df["OBJECT_TYPE"] == "AV"]
    origin = torch.tensor([av["X"].iloc[19], av["Y"].iloc[19]], dtype=torch.float)
    head = origin - torch.tensor([av["X"].iloc[18], av["Y"].iloc[18]], dtype=torch.float)
    theta = torch.atan2(head[1], head[0])
    rot = torch.tensor([[torch.cos(theta), -torch.sin(theta)], [torch.sin(theta), torch.cos(theta)]])
    n = len(actors)
    pos = torch.zeros(n, 50, 2)
    pad = torch.ones(n, 50, dtype=torch.bool)
    angles = torch.zeros(n)
    for track, rows in df.groupby("TRACK_ID"):
        i = actors.index(track)
        steps = [step_of[t] for t in rows["TIMESTAMP"]]
        pad[i, steps] = False
        xy = torch.tensor(np.stack([rows["X"].values, rows["Y"].values], 1)).float()
        pos[i, steps] = (xy - origin) @ rot
        hist = [s for s in steps if s < 20]
        if len(hist) > 1:
            v = pos[i, hist[-1]] - pos[i, hist[-2]]
            angles[i] = torch.atan2(v[1], v[0])
        if len(hist) < 2 or pad[i, 19]:
            pad[i, 20:] = True
    bos = torch.zeros(n, 20, dtype=torch.bool)
    bos[:, 0] = ~pad[:, 0]
    bos[:, 1:] = pad[:, :19] & ~pad[:, 1:20]
    now = df[df["TIMESTAMP"] == stamps[19]]
    now_xy = torch.tensor(np.stack([now["X"].values, now["Y"].values], 1)).float()
    lane_ids = set()
    for p in now_xy:
        q = np.array([p[0] - 50.0, p[1] - 50.0, p[0] + 50.0, p[1] + 50.0], dtype=np.float32).astype(np.float64)
        lane_ids.update(int(i) for i in city_map.lane_ids[_overlaps(city_map.boxes, q)])
    lanes = []
    for lid in lane_ids:
        lane = city_map.lane(lid)
        c = (torch.from_numpy(lane.centerline).float() - origin) @ rot
        for a, b in itertools.pairwise(c):
            lanes.append((*a.tolist(), *(b - a).tolist(), lane.is_intersection, lane.turn_direction, lane.traffic_control))
    now_agents = [actors.index(t) for t in now["TRACK_ID"]]
    now_local = (now_xy - origin) @ rot
    edges = {(tuple(np.round(lane[:4], 3)), a) for lane in lanes for a, p in zip(now_agents, now_local)
             if float(torch.linalg.vector_norm(torch.tensor(lane[:2]) - p)) < 50.0}
    return {
        "positions": pos, "padding_mask": pad, "bos_mask": bos, "rotate_angles": angles, "origin": origin,
        "theta": float(theta), "av_index": actors.index(av["TRACK_ID"].iloc[0]),
        "agent_index": actors.index(df[df["OBJECT_TYPE"] == "AGENT"]["TRACK_ID"].iloc[0]),
        "lanes": np.array(sorted(lanes)), "edges": edges,
    }


def test_scenes_match_the_per_actor_reference(dataset, maps):
    files = sorted((dataset / "train" / "data").glob("*.csv"))[:8]
    for path in files:
        scene = scene_from_csv(path, maps)
        ref = reference_scene(path, maps[scene.source])
        assert (scene.av_index, scene.agent_index) == (ref["av_index"], ref["agent_index"]), path
        assert torch.equal(scene.origin, ref["origin"])
        assert math.isclose(scene.theta, ref["theta"], abs_tol=1e-6)
        assert torch.equal(scene.padding_mask, ref["padding_mask"]), path
        assert torch.equal(scene.bos_mask, ref["bos_mask"]), path
        assert torch.allclose(scene.positions, ref["positions"], atol=1e-3), path
        assert torch.allclose(scene.rotate_angles, ref["rotate_angles"], atol=1e-4), path
        ours = np.column_stack([scene.lane_positions, scene.lane_vectors, scene.is_intersections,
                                scene.turn_directions, scene.traffic_controls]).astype(np.float64)
        ours = ours[np.lexsort(ours.T[::-1])]
        assert ours.shape == ref["lanes"].shape and ours.shape[0] > 50, path  # lanes as a multiset
        np.testing.assert_allclose(ours, ref["lanes"], atol=1e-3)
        feats = torch.cat([scene.lane_positions, scene.lane_vectors], 1).numpy()
        edges = {(tuple(np.round(feats[l].astype(np.float64), 3)), int(a)) for l, a in scene.lane_actor_index.T.tolist()}
        assert edges == ref["edges"], path


def test_agent_order_follows_first_rows_within_the_history(tmp_path, tiny_map_dir):
    rows = _tiny_rows()
    # move a future row of 'other' to the top of the file: order is by the history rows only
    fut = next(i for i, r in enumerate(rows) if r[1] == "other" and r[0] > 104.0)
    rows.insert(0, rows.pop(fut))
    swap = [r for r in rows if r[0] == 100.0]
    rest = [r for r in rows if r[0] != 100.0]
    swap = [swap[2], swap[1], swap[0]]  # AV, agent, other at step 0
    path = write_csv(tmp_path / "9.csv", [rest[0]] + swap + rest[1:])
    scene = scene_from_csv(path, {"PIT": load_city_map(tiny_map_dir, "PIT")})
    assert (scene.av_index, scene.agent_index) == (0, 1)
    assert torch.equal(scene.positions[2, 19], reference_scene(path, load_city_map(tiny_map_dir, "PIT"))["positions"][2, 19])


# ---------------------------------------------------------------- bad input


def _bad_files(tmp_path):
    good = _tiny_rows()

    def with_rows(name, rows, columns=COLUMNS):
        return write_csv(tmp_path / f"{name}.csv", rows, columns)

    return {
        "missing column": (with_rows("m", [r[:5] for r in good], COLUMNS[:5]), "CITY_NAME"),
        "no AV": (with_rows("a", [r for r in good if r[2] != "AV"]), "no AV row"),
        "no AGENT": (with_rows("g", [r for r in good if r[2] != "AGENT"]), "no AGENT row"),
        "short": (with_rows("s", [r for r in good if r[0] < 101.85]), "'TIMESTAMP' has 19 distinct"),
        "unknown city": (with_rows("c", [(*r[:5], "NYC") for r in good]), "'CITY_NAME' is 'NYC'"),
        "mixed city": (with_rows("x", [(*r[:5], "MIA" if k == 7 else "PIT") for k, r in enumerate(good)]), "CITY_NAME"),
        "NaN": (with_rows("n", [(*r[:3], float("nan"), *r[4:]) if k == 9 else r for k, r in enumerate(good)]),
                "'X' is empty, NaN or infinite in 1 row"),
        "empty field": (with_rows("e", [(*r[:4], "", r[5]) if k == 9 else r for k, r in enumerate(good)]), "'Y' is empty"),
        "duplicate": (with_rows("d", good[:3] + good), "two rows at field 'TIMESTAMP'"),
        "object type": (with_rows("o", [(r[0], r[1], "CAR", *r[3:]) if k == 4 else r for k, r in enumerate(good)]),
                        "'OBJECT_TYPE' holds ['CAR']"),
        "AV gap": (with_rows("v", [r for r in good if not (r[2] == "AV" and abs(r[0] - 101.8) < 1e-6)]),
                   "AV is not seen at both"),
    }


def test_each_bad_input_raises_a_clear_error(tmp_path, tiny_map_dir):
    maps = {"PIT": load_city_map(tiny_map_dir, "PIT")}
    for what, (path, message) in _bad_files(tmp_path).items():
        with pytest.raises(ArgoverseDataError) as err:
            scene_from_csv(path, maps)
        assert str(path) in str(err.value) and message in str(err.value), (what, str(err.value))


def test_bad_inputs_are_counted_and_skipped(tmp_path, tiny_map_dir):
    root = tmp_path / "root"
    data = root / "train" / "data"
    bad = _bad_files(data)
    write_csv(data / "1.csv", _tiny_rows())
    report = prepare(root, "train", tmp_path / "cache", workers=1, on_error="skip", map_dir=tiny_map_dir, progress=False)
    assert report.scenes == 1 and len(report.skipped) == len(bad)
    assert set(report.skipped) == {p.name for p, _ in bad.values()}
    manifest = json.loads((tmp_path / "cache" / "manifest.json").read_text())
    assert sum(len(s["skipped"]) for s in manifest["shards"].values()) == len(bad)
    with pytest.raises(ArgoverseDataError, match="a.csv"):
        prepare(root, "train", tmp_path / "cache2", workers=1, map_dir=tiny_map_dir, progress=False)


def test_a_bad_file_stops_a_parallel_run(tmp_path, tiny_map_dir):
    root = tmp_path / "root"
    for k in range(3):
        write_csv(root / "train" / "data" / f"{k + 1}.csv", _tiny_rows())
    write_csv(root / "train" / "data" / "4.csv", [r for r in _tiny_rows() if r[2] != "AGENT"])
    with pytest.raises(ArgoverseDataError, match="4.csv: field 'OBJECT_TYPE' has no AGENT row"):
        prepare(root, "train", tmp_path / "c", workers=2, shard_size=1, map_dir=tiny_map_dir, progress=False)
    report = prepare(root, "train", tmp_path / "c", workers=2, shard_size=1, map_dir=tiny_map_dir,
                     on_error="skip", progress=False)
    assert report.scenes == 3 and list(report.skipped) == ["4.csv"]


def test_missing_split_and_maps(tmp_path, dataset):
    with pytest.raises(FileNotFoundError, match="val/data: split folder not found; extract forecasting_val"):
        prepare(tmp_path, "val", tmp_path / "c", progress=False)
    with pytest.raises(FileNotFoundError, match="map folder not found"):
        prepare(dataset, "val", tmp_path / "c", map_dir=tmp_path / "nowhere", progress=False)


# ---------------------------------------------------------------- the cache


def _shards(cache):
    return {p.name: [(s.scene_id, s.positions, s.lane_vectors) for s in load_scenes(p)] for p in sorted(cache.glob("*.npz"))}


def test_parallel_cache_equals_serial_and_resumes(dataset, tmp_path):
    serial = prepare(dataset, "train", tmp_path / "serial", workers=1, shard_size=4, progress=False)
    assert serial.scenes == 14 and serial.shards_done == 4

    class Stop(Exception):
        pass

    def stop(name):
        raise Stop(name)

    with pytest.raises(Stop):
        prepare(dataset, "train", tmp_path / "resumed", workers=2, shard_size=4, progress=False, on_shard=stop)
    assert len(json.loads((tmp_path / "resumed" / "manifest.json").read_text())["shards"]) == 1
    with pytest.raises(ValueError, match="unfinished .1 of 4 shards.; rerun the same prepare"):
        cache_index(tmp_path / "resumed", require_complete=True)
    resumed = prepare(dataset, "train", tmp_path / "resumed", workers=2, shard_size=4, progress=False)
    assert resumed.shards_reused == 1 and resumed.scenes == 14
    a, b = _shards(tmp_path / "serial"), _shards(tmp_path / "resumed")
    assert a.keys() == b.keys()
    for name in a:
        for (ia, pa, la), (ib, pb, lb) in zip(a[name], b[name]):
            assert ia == ib and torch.equal(pa, pb) and torch.equal(la, lb)
    assert [r.scene_id for r in cache_index(tmp_path / "serial")] == [str(k) for k in range(1, 15)]
    assert len(list(iter_cached(tmp_path / "resumed"))) == 14
    with pytest.raises(ValueError, match="prepared from other files or settings"):
        prepare(dataset, "train", tmp_path / "resumed", workers=1, shard_size=5, progress=False)


def test_cli_prepare_and_partition(dataset, tmp_path):
    from fltp.fl.cli.main import main

    assert main(["--quiet", "argoverse", "prepare", str(dataset), "--split", "test", "--out", str(tmp_path / "c"),
                 "--workers", "1"]) == 0
    scenes = list(iter_cached(tmp_path / "c"))
    assert len(scenes) == 4 and all(s.padding_mask[:, 20:].all() for s in scenes)
    assert main(["--quiet", "argoverse", "partition", str(tmp_path / "c"), "--scheme", "city", "--clients-per-city", "2",
                 "--seed", "1", "--out", str(tmp_path / "p.json")]) == 0
    doc = json.loads((tmp_path / "p.json").read_text())
    assert [c["id"] for c in doc["clients"]] == ["MIA-00", "MIA-01", "PIT-00", "PIT-01"] and doc["split"] == "test"
    assert main(["--quiet", "argoverse", "prepare", str(tmp_path / "none"), "--out", str(tmp_path / "d")]) == 2
