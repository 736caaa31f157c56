"""The constant-velocity baseline against values worked out by hand."""

import math

import numpy as np
import pytest
import torch
from fltp.model import TOTAL_STEPS, ConstantVelocity, TargetMetrics, collate, scene_from_world
from fltp.model.constant_velocity import (
    ACCELERATIONS,
    constant_velocity_prediction,
    observed_velocity,
)

T = np.arange(TOTAL_STEPS) * 0.1


def _scene(speed_target: float = 10.0, heading: float = math.radians(30.0), stopped_heading: float = 1.0):
    """Agent 0 (AV) drives north at 5 m/s; agent 1 (target) at ``speed_target`` along
    ``heading``; agent 2 stands still, its heading set to ``stopped_heading`` (AV frame)."""
    av = np.stack([np.zeros_like(T), 5.0 * T], 1)
    target = np.stack([10.0 + speed_target * T * math.cos(heading), speed_target * T * math.sin(heading)], 1)
    still = np.tile([[-8.0, 4.0]], (TOTAL_STEPS, 1))
    tracks = np.stack([av, target, still])
    scene = scene_from_world("cv", "TEST", tracks, np.ones((3, TOTAL_STEPS), bool), 0, 1, [])
    angles = scene.rotate_angles.clone()
    angles[2] = stopped_heading
    return scene.with_(rotate_angles=angles)


def test_velocity_is_the_last_half_second():
    batch = collate([_scene(speed_target=10.0)])
    v = observed_velocity(batch)
    assert float(torch.linalg.vector_norm(v[1])) == pytest.approx(10.0, rel=1e-4)
    assert float(torch.linalg.vector_norm(v[2])) == pytest.approx(0.0, abs=1e-5)


def test_modes_follow_constant_accelerations_in_the_agent_frame():
    batch = collate([_scene(speed_target=10.0)])
    pred = constant_velocity_prediction(batch)
    assert pred.loc.shape == (len(ACCELERATIONS), 3, 30, 2)
    cruise = ACCELERATIONS.index(0.0)
    # along +x of the agent's own frame at 1 m per step, no lateral offset
    np.testing.assert_allclose(pred.loc[cruise, 1, :, 0].numpy(), np.arange(1, 31) * 1.0, rtol=1e-4)
    np.testing.assert_allclose(pred.loc[cruise, 1, :, 1].numpy(), 0.0, atol=1e-4)
    # -4 m/s^2 from 10 m/s stops after 2.5 s, 12.5 m on: 8 m at 1 s, then frozen at 12.5 m
    brake = ACCELERATIONS.index(-4.0)
    assert float(pred.loc[brake, 1, 9, 0]) == pytest.approx(8.0, rel=1e-4)
    assert float(pred.loc[brake, 1, 29, 0]) == pytest.approx(12.5, rel=1e-4)
    assert float(pred.loc[brake, 1, 26, 0]) == pytest.approx(12.5, rel=1e-4)
    # distance never decreases along a mode
    assert bool((pred.loc[..., 0].diff(dim=-1) >= -1e-5).all())


def test_a_standing_agent_pulls_away_along_its_heading():
    batch = collate([_scene()])
    pred = constant_velocity_prediction(batch)
    accelerate = ACCELERATIONS.index(2.0)
    # from rest at 2 m/s^2: 0.5 * 2 * 3^2 = 9 m after 3 s, straight ahead in its own frame
    assert float(pred.loc[accelerate, 2, 29, 0]) == pytest.approx(9.0, rel=1e-4)
    assert float(pred.loc[accelerate, 2, 29, 1]) == pytest.approx(0.0, abs=1e-5)
    # in the AV frame that is along its heading (1 rad), not along the AV frame's +x
    av = pred.in_av_frame(batch)[accelerate, 2, 29] - batch.positions[2, 19]
    assert math.atan2(float(av[1]), float(av[0])) == pytest.approx(1.0, abs=1e-4)
    braking = ACCELERATIONS.index(-2.0)
    assert float(pred.loc[braking, 2].abs().max()) == 0.0


def test_constant_velocity_truth_scores_zero_error():
    batch = collate([_scene(speed_target=7.0)])
    metrics = TargetMetrics()
    metrics.update(ConstantVelocity()(batch), batch)
    out = metrics.compute()
    assert out["min_ade"] == pytest.approx(0.0, abs=1e-4)
    assert out["min_fde"] == pytest.approx(0.0, abs=1e-4)
    assert out["mr"] == 0.0
    # six equally likely modes: brier adds (1 - 1/6)^2
    assert out["brier_min_fde"] == pytest.approx((5 / 6) ** 2, abs=1e-4)


def test_a_turning_target_is_missed():
    """A target on a 10 m radius left turn at 8 m/s ends far from every straight mode."""
    theta = 8.0 * T / 10.0
    target = np.stack([10.0 * np.sin(theta), 10.0 * (1 - np.cos(theta))], 1)
    av = np.stack([5.0 * T - 30.0, np.zeros_like(T)], 1)
    scene = scene_from_world("turn", "TEST", np.stack([av, target]), np.ones((2, TOTAL_STEPS), bool), 0, 1, [])
    batch = collate([scene])
    metrics = TargetMetrics()
    metrics.update(ConstantVelocity()(batch), batch)
    assert metrics.compute()["min_fde"] > 5.0
    assert metrics.compute()["mr"] == 1.0
