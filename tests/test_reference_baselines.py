"""Lane following and nearest neighbour against cases worked out by hand, and as runs."""

import json
import math

import numpy as np
import pytest
import torch
from fltp.fl.engine.local_update import evaluate
from fltp.fl.experiments.experiment import build_data, config_from_dict, run_experiment
from fltp.fl.experiments.run_dir import read_rounds
from fltp.model import (
    TOTAL_STEPS,
    ConstantVelocity,
    Lane,
    LaneFollowing,
    NearestNeighbour,
    collate,
    scene_from_world,
    synthetic_scenes,
)
from fltp.model.constant_velocity import ACCELERATIONS
from fltp.model.nearest_neighbour import agent_frame_history

T = np.arange(TOTAL_STEPS) * 0.1
CRUISE, BRAKE, PULL = ACCELERATIONS.index(0.0), ACCELERATIONS.index(-4.0), ACCELERATIONS.index(2.0)
RADIUS = 20.0  # m, of the left turn


def _av() -> np.ndarray:
    """The ego drives +x at 10 m/s along y = 0 and is at the origin at the current step, so
    the scene's AV frame is the world frame."""
    return np.stack([10.0 * (T - 1.9), np.zeros_like(T)], 1)


def _straight(x0: float, x1: float, y: float) -> Lane:
    return Lane(np.stack([np.arange(x0, x1 + 1e-9, 2.0), np.full(round((x1 - x0) / 2) + 1, y)], 1))


def _left_turn(start: tuple[float, float]) -> Lane:
    """A quarter circle of radius 20 m from ``start`` heading +x to heading +y, then 40 m north."""
    phi = np.radians(np.arange(0.0, 90.0 + 1e-9, 1.0))
    arc = np.stack([RADIUS * np.sin(phi), RADIUS * (1 - np.cos(phi))], 1)
    north = np.stack([np.full(20, RADIUS), RADIUS + np.arange(2.0, 41.0, 2.0)], 1)
    return Lane(np.concatenate([arc, north]) + np.asarray(start))


def _on_turn(start: tuple[float, float], s: float) -> np.ndarray:
    """The point ``s`` metres along :func:`_left_turn` (on its arc)."""
    return np.asarray(start) + RADIUS * np.array([math.sin(s / RADIUS), 1 - math.cos(s / RADIUS)])


def _scene(tracks: list[np.ndarray], lanes: list[Lane], headings: list[float] | None = None):
    """The ego first, then ``tracks``; the target is the first of them."""
    all_tracks = np.stack([_av(), *tracks])
    heads = None if headings is None else np.array([0.0, *headings])
    scene = scene_from_world("ref", "TEST", all_tracks, np.ones(all_tracks.shape[:2], bool), 0, 1, lanes,
                             headings=heads)
    return collate([scene])


def _travel(a: float, v: float = 10.0, t: float = 3.0) -> float:
    """Metres travelled in ``t`` s from ``v`` m/s at constant acceleration ``a``, stopping at zero speed."""
    stop = v / -a if a < 0 else math.inf
    tt = min(t, stop)
    return v * tt + 0.5 * a * tt**2


def test_modes_lie_on_a_straight_lane_and_keep_their_speed_profiles():
    """An agent 1 m beside a lane along y = 30 drives +x at 10 m/s: the modes run on the
    centerline from the foot of its position, the cruise mode 30 m on after 3 s."""
    agent = np.stack([-20.0 + 10.0 * (T - 1.9), np.full_like(T, 31.0)], 1)  # at (-20, 31) now
    batch = _scene([agent], [_straight(-60.0, 100.0, 30.0)])
    pred = LaneFollowing()(batch)
    av = pred.in_av_frame(batch)[:, 1]  # [F, Tf, 2]
    np.testing.assert_allclose(av[..., 1].numpy(), 30.0, atol=1e-4)  # on the lane, not 1 m beside it
    np.testing.assert_allclose(av[CRUISE, :, 0].numpy(), -20.0 + np.arange(1, 31), atol=1e-4)
    ends = av[:, -1, 0].numpy() + 20.0
    np.testing.assert_allclose(ends, [_travel(a) for a in ACCELERATIONS], atol=1e-4)
    assert ends[BRAKE] == pytest.approx(12.5, abs=1e-4) and ends[PULL] == pytest.approx(39.0, abs=1e-4)
    # the same as constant velocity's modes but for the 1 m to the centerline
    cv = ConstantVelocity()(batch).in_av_frame(batch)[:, 1]
    np.testing.assert_allclose((cv - av).numpy(), np.broadcast_to([0.0, 1.0], av.shape), atol=1e-4)


def test_both_branches_of_a_fork_get_modes_that_follow_their_geometry():
    """Lane A ends at (0, 30), where a straight branch and a left turn begin; an agent 10 m
    before the fork at 10 m/s. The straighter branch ranks first and gets modes 0, 2, 4
    (round-robin), the turn modes 1, 3, 5."""
    fork = (0.0, 30.0)
    lanes = [_straight(-60.0, 0.0, 30.0), _straight(0.0, 60.0, 30.0), _left_turn(fork)]
    agent = np.stack([-10.0 + 10.0 * (T - 1.9), np.full_like(T, 30.0)], 1)
    batch = _scene([agent], lanes)
    end = LaneFollowing()(batch).in_av_frame(batch)[:, 1, -1].numpy()  # [F, 2]
    for k, a in enumerate(ACCELERATIONS):
        past_fork = _travel(a) - 10.0
        want = np.array([past_fork, 30.0]) if k % 2 == 0 else _on_turn(fork, past_fork)
        np.testing.assert_allclose(end[k], want, atol=1e-2, err_msg=f"mode {k} (a = {a})")
    # the cruise mode (a = 0, mode 3) turned: 20 m along the arc is 1 rad round it
    np.testing.assert_allclose(end[CRUISE], [20 * math.sin(1.0), 30.0 + 20 * (1 - math.cos(1.0))], atol=1e-2)


def test_a_stopped_agent_stays_put_but_pulls_away_along_a_curved_lane():
    start = (0.0, 30.0)
    still = np.tile(np.asarray(start), (TOTAL_STEPS, 1))
    batch = _scene([still], [_left_turn(start)], headings=[0.0])
    av = LaneFollowing()(batch).in_av_frame(batch)[:, 1]
    for k, a in enumerate(ACCELERATIONS):
        if a <= 0:
            np.testing.assert_allclose(av[k].numpy(), np.broadcast_to(start, av[k].shape), atol=1e-4)
        else:  # along the arc, where constant velocity would go straight on along +x
            np.testing.assert_allclose(av[k, -1].numpy(), _on_turn(start, 0.5 * a * 9.0), atol=1e-2)
    assert float(av[PULL, -1, 1]) - 30.0 == pytest.approx(20 * (1 - math.cos(0.45)), abs=1e-2)


def test_agents_off_every_lane_or_against_it_keep_constant_velocity():
    """The ego (y = 0) has no lane within 3 m; agent 2 crosses the lane at right angles."""
    crossing = np.stack([np.full_like(T, 5.0), 30.0 + 8.0 * (T - 1.9)], 1)
    on_lane = np.stack([-20.0 + 10.0 * (T - 1.9), np.full_like(T, 31.0)], 1)
    batch = _scene([on_lane, crossing], [_straight(-60.0, 100.0, 30.0)])
    lf, cv = LaneFollowing()(batch), ConstantVelocity()(batch)
    for agent in (0, 2):
        assert torch.equal(lf.loc[:, agent], cv.loc[:, agent])
    assert not torch.allclose(lf.loc[:, 1], cv.loc[:, 1])
    assert torch.equal(lf.scale, cv.scale) and torch.equal(lf.pi, cv.pi)


def _straight_target(speed: float, future_speed: float, sid: str):
    """A target on y = 5 at ``speed`` m/s over its history, then ``future_speed`` m/s."""
    t = T - 1.9
    x = np.where(t <= 0, speed * t, future_speed * t)
    target = np.stack([x, np.full_like(T, 5.0)], 1)
    tracks = np.stack([_av(), target])
    return scene_from_world(sid, "TEST", tracks, np.ones(tracks.shape[:2], bool), 0, 1, [])


def test_nearest_neighbour_returns_the_k_nearest_histories_futures_in_order():
    """Training targets drive 1..10 m/s, each then at twice its speed; a 5.2 m/s query's
    nearest are 5, 6, 4, 7, 3, 8 m/s, whose futures end 6 v metres on."""
    training = [_straight_target(v, 2 * v, f"train-{v}") for v in range(1, 11)]
    model = NearestNeighbour().fit(training)
    assert model.num_trajectories == 10 and model.scenes_seen == 10
    batch = collate([_straight_target(5.2, 0.0, "query")])
    pred = model(batch)
    np.testing.assert_allclose(pred.loc[:, 1, -1].numpy(), [[6.0 * v, 0.0] for v in (5, 6, 4, 7, 3, 8)], atol=1e-3)
    assert pred.loc.shape == (6, 2, 30, 2) and bool((pred.pi == 0).all())


def test_a_history_equal_to_a_training_one_gets_that_trajectory():
    training = synthetic_scenes(12, seed=5, agents=(3, 6), lane_vectors=(20, 40))
    model = NearestNeighbour().fit(training)
    batch = collate([training[7]])
    target = int(batch.agent_index[0])
    pred = model(batch)
    assert torch.allclose(pred.loc[0, target], batch.local_future_targets()[target], atol=1e-5)
    assert float(model.distances(*agent_frame_history(batch, torch.tensor([target])))[0].min()) == pytest.approx(0.0, abs=1e-3)


def test_the_distance_counts_only_the_steps_both_histories_saw():
    """A query seen at its last 5 steps only, 1 m to the left of a stored history, is 1 m^2
    from it (the mean over those 5 steps), whatever the unseen steps hold."""
    model = NearestNeighbour(k=1).fit([_straight_target(4.0, 4.0, "a")])
    history, seen = model.history.clone(), model.observed.clone()
    history[0, :, 1] += 1.0
    seen[0, :15] = False
    history[0, :15] = 99.0
    assert float(model.distances(history, seen)[0, 0]) == pytest.approx(1.0, abs=1e-5)
    assert math.isinf(float(model.distances(history, torch.zeros_like(seen))[0, 0]))


def test_the_memory_cap_keeps_the_same_draw_whatever_the_order():
    training = [_straight_target(v, v, f"s{v}") for v in range(1, 21)]
    ahead = NearestNeighbour(k=2, max_trajectories=4).fit(training)
    behind = NearestNeighbour(k=2, max_trajectories=4).fit(reversed(training))
    assert ahead.num_trajectories == 4 and ahead.scenes_seen == 20
    assert sorted(ahead.future[:, -1, 0].tolist()) == pytest.approx(sorted(behind.future[:, -1, 0].tolist()))
    with pytest.raises(ValueError, match="need at least k = 6"):
        NearestNeighbour().fit(training[:3])


@pytest.mark.parametrize("baseline, cls", [("lane_following", "LaneFollowing"), ("nearest_neighbour", "NearestNeighbour")])
def test_a_baseline_run_writes_round_zero(tmp_path, baseline, cls):
    config = config_from_dict({
        "baseline": baseline,
        "data": {"source": "synthetic", "clients": 2, "scenes_min": 4, "scenes_max": 6, "validation_scenes": 6},
        "fl": {"progress": False},
    })
    result = run_experiment(config, tmp_path / "run")
    rounds = read_rounds(tmp_path / "run")
    assert rounds["round"].tolist() == [0] and rounds["strategy"].tolist() == [baseline]
    fde, cv_fde = float(rounds["val_min_fde"].iloc[0]), float(rounds["cv_min_fde"].iloc[0])
    assert math.isfinite(fde) and fde == pytest.approx(result.final_metrics["min_fde"])
    # cv_* is constant velocity's line on the same scenes, not the baseline's own values
    clients, validation = build_data(config.data)
    assert cv_fde == pytest.approx(evaluate(ConstantVelocity(), None, validation, 32)["min_fde"]) and cv_fde != fde
    manifest = json.loads((tmp_path / "run" / "manifest.json").read_text())
    assert manifest["strategy"]["name"] == baseline and manifest["strategy"]["class"] == cls
    if baseline == "nearest_neighbour":
        assert manifest["strategy"]["params"]["training_scenes"] == sum(c.num_scenes for c in clients)


def test_an_unknown_baseline_lists_every_baseline():
    with pytest.raises(ValueError, match="lane_following, nearest_neighbour"):
        config_from_dict({"baseline": "lane_follow"})
