import math

import pytest
import torch
from fltp.fl.engine.local_update import (
    ClientTimeout,
    LocalUpdateConfig,
    client_values,
    cpu_state,
    evaluate,
    local_update,
    make_optimizer,
    parameter_groups,
)
from fltp.fl.engine.testing import TinyPredictor
from torch import nn

CFG = LocalUpdateConfig(epochs=2, batch_size=3)


class _Mixed(nn.Module):
    def __init__(self):
        super().__init__()
        self.lin = nn.Linear(3, 3)
        self.attn = nn.MultiheadAttention(4, 2)
        self.lstm = nn.LSTM(3, 3)
        self.norm = nn.LayerNorm(3)
        self.emb = nn.Embedding(5, 3)
        self.bn = nn.BatchNorm1d(3)
        self.conv = nn.Conv1d(3, 3, 1)
        self.token = nn.Parameter(torch.zeros(3))


def test_parameter_groups_follow_hivt():
    decay, no_decay = parameter_groups(_Mixed(), 1e-4)
    assert decay["weight_decay"] == 1e-4 and no_decay["weight_decay"] == 0.0
    assert set(decay["names"]) == {
        "lin.weight", "attn.in_proj_weight", "attn.out_proj.weight", "lstm.weight_ih_l0", "lstm.weight_hh_l0",
        "conv.weight",
    }
    assert {"lin.bias", "attn.in_proj_bias", "lstm.bias_ih_l0", "norm.weight", "emb.weight", "bn.weight", "token"} <= set(
        no_decay["names"]
    )
    model = _Mixed()
    n_params = sum(1 for _ in model.parameters())
    assert sum(len(g["params"]) for g in make_optimizer(model, CFG).param_groups) == n_params


def test_parameter_groups_cover_hivt():
    hivt = pytest.importorskip("fltp.model.hivt")
    model = hivt.HiVT(hivt.HiVTConfig(embed_dim=16, num_heads=2, num_temporal_layers=1, num_global_layers=1))
    decay, no_decay = parameter_groups(model, 1e-4)
    names = {n for n, _ in model.named_parameters()}
    assert set(decay["names"]) | set(no_decay["names"]) == names
    assert not set(decay["names"]) & set(no_decay["names"])
    assert all("bias" not in n for n in decay["names"])
    assert any("norm" in n and n.endswith("weight") for n in no_decay["names"])


def test_local_update_is_deterministic_and_starts_from_the_given_weights(scenes):
    model = TinyPredictor()
    w0 = cpu_state(model)
    a = local_update(model, w0, scenes, CFG, seed=7)
    # the working copy now holds a's weights; a second update must start from w0 again
    b = local_update(model, w0, scenes, CFG, seed=7)
    c = local_update(TinyPredictor(), w0, scenes, CFG, seed=8)
    assert all(torch.equal(a.weights[k], b.weights[k]) for k in a.weights)
    assert any(not torch.equal(a.weights[k], c.weights[k]) for k in a.weights)
    assert any(not torch.equal(a.weights[k], w0[k]) for k in w0)
    assert a.num_scenes == len(scenes)
    assert a.stats.steps == 2 * math.ceil(len(scenes) / 3)
    assert a.stats.seconds > 0 and math.isfinite(a.stats.reg) and math.isfinite(a.stats.cls)
    assert all(v.device.type == "cpu" for v in a.weights.values())


def test_local_update_reduces_the_loss(scenes):
    model = TinyPredictor(dropout=0.0)
    w0 = cpu_state(model)
    before = evaluate(model, w0, scenes, 8)["loss"]
    out = local_update(model, w0, scenes, LocalUpdateConfig(epochs=15, batch_size=4, lr=3e-3), seed=0)
    after = evaluate(model, out.weights, scenes, 8)["loss"]
    assert after < before


def test_local_update_deadline(scenes):
    with pytest.raises(ClientTimeout):
        local_update(TinyPredictor(), cpu_state(TinyPredictor()), scenes, CFG, seed=0, deadline=0.0)


def test_local_update_rejects_empty():
    with pytest.raises(ValueError, match="no scenes"):
        local_update(TinyPredictor(), cpu_state(TinyPredictor()), [], CFG, seed=0)


def test_client_values_are_scene_means_of_target_values(scenes):
    from fltp.model import collate
    from fltp.model.metrics import target_values

    model = TinyPredictor()
    w = cpu_state(model)
    v = client_values(model, w, scenes, batch_size=3)
    model.eval()
    with torch.no_grad():
        batch = collate(scenes)
        tv = target_values(model(batch), batch)
    assert v.nll == pytest.approx(float(tv.nll[tv.valid].mean()), rel=1e-5)
    assert v.au == pytest.approx(float(tv.au[tv.valid].mean()), rel=1e-5)
    assert v.num_scenes == len(scenes) and math.isfinite(v.loss)


def test_evaluate_reports_target_metrics(scenes):
    model = TinyPredictor()
    m = evaluate(model, cpu_state(model), scenes, 4)
    for key in ("nll", "au", "min_ade", "min_fde", "mr", "brier_min_fde", "coverage_50", "coverage_90", "loss"):
        assert key in m and math.isfinite(m[key])


def test_local_update_config_validates():
    with pytest.raises(ValueError):
        LocalUpdateConfig(epochs=0)
    with pytest.raises(ValueError):
        LocalUpdateConfig(lr=0)


def test_output_layer_gets_its_own_rate():
    """With output_lr_scale the location output layer (and nothing else) runs at that factor,
    in both of HiVT's weight-decay groups."""
    from fltp.model import HiVT, HiVTConfig

    model = HiVT(HiVTConfig(embed_dim=16, num_heads=2, num_temporal_layers=1, num_global_layers=1))
    names = {id(p): n for n, p in model.named_parameters()}
    opt = make_optimizer(model, LocalUpdateConfig(lr=1e-3, output_lr_scale=10.0))
    fast = {names[id(p)] for g in opt.param_groups if g["lr_scale"] == 10.0 for p in g["params"]}
    assert fast == {f"{HiVT.REGRESSION_OUTPUT}.weight", f"{HiVT.REGRESSION_OUTPUT}.bias"}
    assert {g["lr"] for g in opt.param_groups} == {1e-3, 1e-2}
    assert sum(len(g["params"]) for g in opt.param_groups) == len(names)
    plain = make_optimizer(model, LocalUpdateConfig(lr=1e-3))
    assert {g["lr_scale"] for g in plain.param_groups} == {1.0}
