"""Learning-rate schedules over rounds x local epochs, and their use by the client update."""

import math

import pytest
import torch
from fltp.fl.engine.config import FederatedConfig
from fltp.fl.engine.local_update import LocalUpdateConfig, local_update
from fltp.fl.engine.lr_schedule import epoch_learning_rates
from fltp.model import HiVT, HiVTConfig, synthetic_scenes


def test_cosine_spans_every_local_epoch_of_the_run():
    rounds, epochs, lr = 5, 2, 1e-3
    rates = [x for r in range(1, rounds + 1) for x in epoch_learning_rates("cosine", lr, 0.0, rounds, epochs, 0, r)]
    # global epoch g of R E = 10 runs at lr * (1 + cos(pi g / 10)) / 2, as CosineAnnealingLR(T_max=10)
    assert rates == pytest.approx([lr * 0.5 * (1 + math.cos(math.pi * g / 10)) for g in range(10)])
    assert rates[0] == lr and all(a > b for a, b in zip(rates, rates[1:]))


def test_warmup_then_cosine_down_to_the_floor():
    rates = [x for r in range(1, 5) for x in epoch_learning_rates("cosine", 1.0, 0.1, 4, 2, 1, r)]
    assert rates[:2] == pytest.approx([0.5, 1.0])  # one round (two epochs) of linear warm-up
    assert rates[2] == pytest.approx(1.0)
    assert rates[-1] > 0.1 and min(rates[2:]) >= 0.1


def test_constant_is_the_papers_fixed_rate():
    cfg = FederatedConfig(lr=5e-4)
    update = cfg.local_update(7)
    assert update.lr == 5e-4 and update.epoch_lrs == ()


def test_config_hands_each_round_its_slice():
    cfg = FederatedConfig(rounds=4, epochs=3, lr=2e-3, lr_schedule="cosine")
    assert cfg.local_update(1).epoch_lrs[0] == pytest.approx(2e-3)
    assert cfg.local_update(4).epoch_lrs == pytest.approx(epoch_learning_rates("cosine", 2e-3, 0.0, 4, 3, 0, 4))
    with pytest.raises(ValueError, match="lr_schedule 'cosin' is not one of constant, cosine; did you mean 'cosine'"):
        FederatedConfig(lr_schedule="cosin")
    with pytest.raises(ValueError, match="lr_min"):
        FederatedConfig(lr=1e-3, lr_min=1e-2)


def test_local_update_runs_each_epoch_at_its_rate():
    """An epoch at rate 0 leaves the weights alone; the same update at a positive rate does not."""
    scenes = synthetic_scenes(4, seed=3, agents=(3, 5), lane_vectors=(10, 20))
    torch.manual_seed(0)
    model = HiVT(HiVTConfig(embed_dim=16, num_heads=2, num_temporal_layers=1, num_global_layers=1))
    weights = {k: v.clone() for k, v in model.state_dict().items()}
    frozen = local_update(model, weights, scenes, LocalUpdateConfig(epochs=2, lr=1e-3, epoch_lrs=(0.0, 0.0), weight_decay=0.0), seed=1)
    assert all(torch.equal(frozen.weights[k], weights[k]) for k in weights)
    moved = local_update(model, weights, scenes, LocalUpdateConfig(epochs=2, lr=1e-3, epoch_lrs=(0.0, 1e-3), weight_decay=0.0), seed=1)
    assert any(not torch.equal(moved.weights[k], weights[k]) for k in weights)
    with pytest.raises(ValueError, match="epoch_lrs must hold 2 rates"):
        LocalUpdateConfig(epochs=2, epoch_lrs=(1e-3,))
