"""Loss and metrics on tiny scenes whose values are worked out by hand."""

import math

import numpy as np
import pytest
import torch
from fltp.model import TOTAL_STEPS, collate, scene_from_world
from fltp.model.losses import hivt_loss
from fltp.model.metrics import TargetMetrics, target_values
from fltp.model.outputs import Prediction


def _batch(padded_future_steps: int = 0):
    """Two agents driving east at 1 m/s: local future targets are (0.1 t, 0), t = 1..30."""
    t = np.arange(TOTAL_STEPS) * 0.1
    tracks = np.stack([np.stack([t, np.zeros_like(t)], 1), np.stack([t, np.full_like(t, 3.0)], 1)])
    observed = np.ones((2, TOTAL_STEPS), bool)
    if padded_future_steps:
        observed[1, TOTAL_STEPS - padded_future_steps :] = False
    return collate([scene_from_world("tiny", "TEST", tracks, observed, 0, 1, [])])


def _prediction(batch, offsets, scale=1.0, logits=(0.0, 0.0)):
    """Two modes per agent: the truth shifted sideways by ``offsets[f]`` metres."""
    truth = batch.local_future_targets()  # [N, 30, 2]
    loc = torch.stack([truth + torch.tensor([0.0, off]) for off in offsets])
    return Prediction(loc=loc, scale=torch.full_like(loc, scale), pi=torch.tensor([list(logits)] * batch.num_agents))


def test_loss_matches_hand_computation():
    batch = _batch()
    pred = _prediction(batch, offsets=(0.5, 2.0), scale=0.5)
    terms = hivt_loss(pred, batch)
    # best mode is the 0.5 m one; NLL per coordinate: x: log(2*0.5) + 0/0.5 = 0, y: log(1) + 0.5/0.5 = 1
    assert float(terms.reg) == pytest.approx(0.5, abs=1e-6)
    # soft target over modes: softmax(-[0.5*30, 2*30] / 30) = softmax([-0.5, -2]); uniform logits
    p = torch.softmax(torch.tensor([-0.5, -2.0]), 0)
    expected_cls = float(-(p * math.log(0.5)).sum())
    assert float(terms.cls) == pytest.approx(expected_cls, abs=1e-6)
    assert float(terms.total) == pytest.approx(0.5 + expected_cls, abs=1e-6)


def test_loss_ignores_padded_future_steps():
    batch = _batch(padded_future_steps=10)
    truth = batch.local_future_targets()
    loc = truth.unsqueeze(0).repeat(2, 1, 1, 1)
    loc[:, 1, 20:] += 100.0  # garbage where agent 1's future is padded
    pred = Prediction(loc=loc, scale=torch.ones_like(loc), pi=torch.zeros(2, 2))
    # exact locations everywhere it counts: NLL = log 2 per coordinate
    assert float(hivt_loss(pred, batch).reg) == pytest.approx(math.log(2.0), abs=1e-6)


def test_loss_gradients_reach_every_output():
    batch = _batch()
    pred = _prediction(batch, offsets=(0.5, 2.0))
    loc, scale, pi = (x.clone().requires_grad_() for x in (pred.loc, pred.scale, pred.pi))
    hivt_loss(Prediction(loc, scale, pi), batch).total.backward()
    assert loc.grad.abs().sum() > 0 and scale.grad.abs().sum() > 0 and pi.grad.abs().sum() > 0


def test_target_metrics_on_hand_made_predictions():
    batch = _batch()
    # mode 0 is 3 m off sideways, mode 1 is 1 m off: mode 1 has the least final error
    pred = _prediction(batch, offsets=(3.0, 1.0), scale=2.0, logits=(0.0, math.log(3.0)))
    metrics = TargetMetrics()
    metrics.update(pred, batch)
    out = metrics.compute()
    assert out["min_ade"] == pytest.approx(1.0, abs=1e-5)
    assert out["min_fde"] == pytest.approx(1.0, abs=1e-5)
    assert out["mr"] == 0.0
    assert out["brier_min_fde"] == pytest.approx(1.0 + (1 - 0.75) ** 2, abs=1e-5)
    # best mode (1 m off in y): NLL per coord = log 4 + 0 and log 4 + 1/2
    assert out["nll"] == pytest.approx(math.log(4.0) + 0.25, abs=1e-5)
    assert out["au"] == pytest.approx(2.0, abs=1e-6)
    # |err| = 0 in x (inside both), 1 in y: inside the 50% interval (2 ln 2 = 1.39) and the 90% one
    assert out["coverage_50"] == pytest.approx(1.0) and out["coverage_90"] == pytest.approx(1.0)


def test_coverage_counts_misses_and_miss_rate():
    batch = _batch()
    pred = _prediction(batch, offsets=(2.5, 3.0), scale=1.0)
    metrics = TargetMetrics()
    metrics.update(pred, batch)
    out = metrics.compute()
    assert out["mr"] == 1.0  # 2.5 m > 2 m
    # y error 2.5 lies outside ln2 and ln10 (2.30) half-widths; x error 0 inside
    assert out["coverage_50"] == pytest.approx(0.5) and out["coverage_90"] == pytest.approx(0.5)


def test_metrics_accumulate_as_sums_and_counts():
    batch = _batch()
    a, b = TargetMetrics(), TargetMetrics()
    a.update(_prediction(batch, offsets=(1.0, 4.0)), batch)
    b.update(_prediction(batch, offsets=(3.0, 4.0)), batch)
    merged = TargetMetrics().merge(a).merge(b).compute()
    assert merged["min_fde"] == pytest.approx(2.0, abs=1e-5)
    assert merged["mr"] == pytest.approx(0.5)


def test_target_values_are_the_papers_g():
    batch = _batch()
    values = target_values(_prediction(batch, offsets=(0.5, 2.0), scale=0.5), batch)
    assert values.nll.tolist() == pytest.approx([0.5], abs=1e-6)
    assert values.au.tolist() == pytest.approx([0.5])
    assert values.valid.tolist() == [True]
