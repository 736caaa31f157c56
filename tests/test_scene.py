"""The scene representation: validation, batching round trips, shards, preprocessing rules."""

import math

import numpy as np
import pytest
import torch
from fltp.model import (
    HISTORY_STEPS,
    TOTAL_STEPS,
    Lane,
    Lanes,
    SceneError,
    collate,
    load_scenes,
    save_scenes,
    scene_from_world,
    synthetic_scene,
)


def _straight_tracks(n: int) -> np.ndarray:
    t = np.arange(TOTAL_STEPS) * 0.1
    tracks = np.zeros((n, TOTAL_STEPS, 2))
    for i in range(n):
        tracks[i, :, 0] = 100.0 + 10.0 * t  # east at 10 m/s
        tracks[i, :, 1] = 200.0 + 4.0 * i
    return tracks


def test_batch_round_trip_keeps_every_field(scenes):
    batch = collate(scenes)
    assert batch.num_scenes == len(scenes)
    assert batch.num_agents == sum(s.num_agents for s in scenes)
    for original, back in zip(scenes, batch.split()):
        assert back.scene_id == original.scene_id and back.source == original.source
        assert back.agent_index == original.agent_index and back.av_index == original.av_index
        for name in ("positions", "padding_mask", "bos_mask", "lane_vectors", "turn_directions", "lane_actor_index"):
            assert torch.equal(getattr(back, name), getattr(original, name)), name


def test_batch_offsets_point_inside_each_scene(scenes):
    batch = collate(scenes)
    lanes, agents = batch.lane_actor_index
    assert torch.equal(batch.lane_batch[lanes], batch.agent_batch[agents])
    assert torch.equal(batch.agent_batch[batch.agent_index], torch.arange(len(scenes)))


def test_shard_round_trip(tmp_path, scenes):
    path = tmp_path / "client" / "shard.npz"
    save_scenes(path, scenes)
    loaded = load_scenes(path)
    assert [s.scene_id for s in loaded] == [s.scene_id for s in scenes]
    assert torch.equal(loaded[2].positions, scenes[2].positions)
    assert not list(path.parent.glob("*.tmp"))


def test_unreadable_shard_names_the_file(tmp_path):
    bad = tmp_path / "bad.npz"
    bad.write_bytes(b"not a shard")
    with pytest.raises(SceneError, match="bad.npz"):
        load_scenes(bad)


@pytest.mark.parametrize(
    "field, value, message",
    [
        ("positions", torch.zeros(3, 49, 2), r"'padding_mask' must have shape \[N, T\] \(N=3, T=49\)"),
        ("positions", torch.zeros(3, 50, 2, dtype=torch.float64), "'positions' must have dtype"),
        ("positions", torch.full((3, 50, 2), math.nan), "'positions' holds NaN"),
        ("padding_mask", torch.zeros(4, 50, dtype=torch.bool), "'padding_mask' must have shape"),
        ("agent_index", 3, "'agent_index' = 3"),
        ("turn_directions", torch.full((2,), 7), "'turn_directions'"),
        ("lane_actor_index", torch.tensor([[0], [9]]), "'lane_actor_index' row 1"),
        ("lane_actor_index", torch.tensor([[5], [0]]), "'lane_actor_index' row 0"),
    ],
    ids=["short-track", "float64", "nan", "mask-rows", "agent-index", "turn", "edge-agent", "edge-lane"],
)
def test_bad_fields_are_named(field, value, message):
    good = scene_from_world(
        "bad-1", "TEST", _straight_tracks(3), np.ones((3, TOTAL_STEPS), bool), 0, 1,
        [Lane(np.array([[100.0, 200.0], [110.0, 200.0], [120.0, 200.0]]))],
    )
    with pytest.raises(SceneError, match=message) as info:
        good.with_(**{field: value})
    assert "bad-1" in str(info.value)


def test_preprocessing_frame_masks_and_edges():
    tracks = _straight_tracks(3)
    observed = np.ones((3, TOTAL_STEPS), bool)
    observed[1, :5] = False  # agent 1 appears at step 5
    observed[2, HISTORY_STEPS - 1 :] = False  # agent 2 leaves before the current step
    lanes = [Lane(np.array([[100.0, 200.0], [150.0, 200.0], [400.0, 200.0]]), turn_direction=1)]
    scene = scene_from_world("pre-1", "TEST", tracks, observed, 0, 1, lanes)
    # AV at the origin heading along +x; the others offset to its left (+y)
    assert torch.allclose(scene.positions[0, HISTORY_STEPS - 1], torch.zeros(2))
    assert torch.allclose(scene.positions[1, HISTORY_STEPS - 1], torch.tensor([0.0, 4.0]), atol=1e-5)
    assert abs(scene.theta) < 1e-6 and torch.allclose(scene.rotate_angles[:2], torch.zeros(2), atol=1e-6)
    assert scene.bos_mask[1].nonzero().flatten().tolist() == [5]
    assert scene.bos_mask[0].nonzero().flatten().tolist() == [0]
    assert scene.padding_mask[2, HISTORY_STEPS:].all()  # unseen now: nothing to predict
    # lane vector starts at x = 100 and 150 (world), the AV is at x = 119: both within 50 m,
    # agent 2 is absent at the current step so it gets no edges
    assert scene.lane_actor_index[1].unique().tolist() == [0, 1]
    assert scene.lane_actor_index.shape[1] == 4
    assert scene.turn_directions.tolist() == [1, 1]


def _three_lanes() -> list[Lane]:
    return [
        Lane(np.array([[100.0, 200.0], [150.0, 200.0], [400.0, 200.0]]), turn_direction=1),
        Lane(np.array([[120.0, 190.0], [125.0, 195.0]]), is_intersection=True, traffic_control=True),
        Lane(np.array([[90.0, 210.0, 3.0], [95.0, 211.0, 3.0], [99.0, 212.0, 4.0], [104.0, 215.0, 4.0]]), turn_direction=2),
    ]


def test_lanes_laid_end_to_end_make_the_same_scene_as_a_list():
    lanes = _three_lanes()
    columns = Lanes(
        np.concatenate([lane.centerline[:, :2] for lane in lanes]), np.array([3, 2, 4]),
        np.array([False, True, False]), np.array([1, 0, 2]), np.array([False, True, False]),
    )
    args = ("ln-1", "TEST", _straight_tracks(3), np.ones((3, TOTAL_STEPS), bool), 0, 1)
    listed, laid = scene_from_world(*args, lanes), scene_from_world(*args, columns)
    for name in ("lane_positions", "lane_vectors", "is_intersections", "turn_directions", "traffic_controls",
                 "lane_actor_index"):
        assert torch.equal(getattr(listed, name), getattr(laid, name)), name
    assert listed.num_lanes == 2 + 1 + 3
    assert listed.turn_directions.tolist() == [1, 1, 0, 2, 2, 2]
    assert listed.traffic_controls.tolist() == [False, False, True, False, False, False]
    # a lane's vector ends where its next one starts; the third lane's first vector starts anew
    assert torch.allclose(listed.lane_positions[0] + listed.lane_vectors[0], listed.lane_positions[1], atol=1e-4)
    assert torch.allclose(listed.lane_vectors[2], torch.tensor([5.0, 5.0]), atol=1e-4)


@pytest.mark.parametrize(
    "change, message",
    [
        ({"counts": np.array([3, 1, 5])}, "lane 1: field 'centerline' must have shape"),
        ({"turn_direction": np.array([1, 0, 3])}, "lane 2: field 'turn_direction' must be 0, 1 or 2"),
        ({"counts": np.array([3, 2, 3])}, "field 'lanes.points' must have shape"),
        ({"is_intersection": np.zeros(2, bool)}, "field 'lanes.is_intersection' must have shape \\[3\\]"),
    ],
    ids=["short-lane", "turn", "points", "flags"],
)
def test_bad_laid_lanes_are_named(change, message):
    fields = {"points": np.zeros((9, 2)), "counts": np.array([3, 2, 4]), "is_intersection": np.zeros(3, bool),
              "turn_direction": np.zeros(3, np.int64), "traffic_control": np.zeros(3, bool)}
    with pytest.raises(SceneError, match=message):
        scene_from_world("ln-2", "TEST", _straight_tracks(2), np.ones((2, TOTAL_STEPS), bool), 0, 1,
                         Lanes(**{**fields, **change}))


def test_preprocessing_rotates_by_av_heading():
    tracks = _straight_tracks(2)[:, :, ::-1].copy()  # driving north instead of east
    scene = scene_from_world("rot-1", "TEST", tracks, np.ones((2, TOTAL_STEPS), bool), 0, 1, [])
    assert scene.theta == pytest.approx(math.pi / 2, abs=1e-6)
    future = scene.positions[0, -1]
    assert future[0] > 29.0 and abs(float(future[1])) < 1e-4  # straight ahead along +x


def test_synthetic_scenes_are_deterministic():
    a, b = synthetic_scene(11), synthetic_scene(11)
    assert torch.equal(a.positions, b.positions) and torch.equal(a.lane_vectors, b.lane_vectors)
    assert not torch.equal(a.lane_vectors[:10], synthetic_scene(12).lane_vectors[:10])
