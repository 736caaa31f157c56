"""HiVT: equality with the official implementation, shapes, masks, invariances, modes."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import torch
from fltp.model import Lane, Scene, collate, scene_from_world, synthetic_scene, synthetic_scenes
from fltp.model.hivt import HiVT, HiVTConfig
from fltp.model.local_encoder import scene_pairs
from fltp.model.losses import hivt_loss

DATA = Path(__file__).parent / "data"
TINY = HiVTConfig(embed_dim=16, num_heads=4, num_temporal_layers=2, num_global_layers=1)
DEVICES = ["cpu"] + (["cuda"] if torch.cuda.is_available() else [])


def _golden(name: str) -> tuple[HiVT, dict]:
    record = torch.load(DATA / f"hivt_golden_{name}.pt", weights_only=False)
    assert record["format"] == "fltp-hivt-golden/1"
    model = HiVT(HiVTConfig(**record["config"]))
    model.load_state_dict({k: v.float() for k, v in record["state_dict"].items()}, strict=True)
    return model.eval(), record


@pytest.mark.parametrize("name", ["small", "norotate", "hivt64"])
@pytest.mark.parametrize("device", DEVICES)
def test_matches_official_outputs(name: str, device: str) -> None:
    model, record = _golden(name)
    model.to(device)
    batch = collate([Scene(**s) for s in record["scenes"]]).to(device)
    with torch.no_grad():
        pred = model(batch)
    for field in ("loc", "scale", "pi"):
        got, want = getattr(pred, field).cpu(), record[field]
        assert got.shape == want.shape, field
        diff = (got - want).abs().max().item()
        assert diff <= 1e-5, f"{name} {field}: max abs difference {diff:.3g} from the official HiVT"


def test_matches_official_gradients() -> None:
    model, record = _golden("small")
    batch = collate([Scene(**s) for s in record["scenes"]])
    pred = model(batch)
    coef = record["coef"]
    objective = (pred.loc * coef["loc"]).sum() + (pred.scale * coef["scale"]).sum() + (pred.pi * coef["pi"]).sum()
    objective.backward()
    grads = dict(model.named_parameters())
    assert set(grads) == set(record["grads"])
    for key, want in record["grads"].items():
        got, want = grads[key].grad, want.float()
        # the reference is stored in float16: compare to its precision
        err = (got - want).abs().max().item()
        assert err <= 2e-3 * want.abs().max().item() + 1e-4, f"gradient of {key}: max error {err:.3g}"


def test_recomputed_and_kept_activations_give_the_same_gradients(monkeypatch: pytest.MonkeyPatch) -> None:
    """The whole model's gradients do not depend on whether its edge layers keep their
    activations or recompute them in chunks (the path big batches take)."""
    from fltp.model import embedding, local_encoder

    model, record = _golden("small")  # in eval mode: no dropout, whose masks depend on the chunks
    batch = collate([Scene(**s) for s in record["scenes"]])
    assert embedding.keeps_edge_activations(batch.lane_actor_index.shape[1], model.config.embed_dim)

    def grads() -> dict[str, torch.Tensor]:
        model.zero_grad()
        torch.manual_seed(3)
        pred = model(batch)
        (pred.loc.square().mean() + pred.scale.mean() + pred.pi.square().mean()).backward()
        return {k: p.grad.clone() for k, p in model.named_parameters()}

    kept = grads()
    monkeypatch.setattr(embedding, "KEEP_EDGE_ELEMENTS", 0)
    for encoder in (local_encoder.AAEncoder, local_encoder.ALEncoder):
        monkeypatch.setattr(encoder, "edge_chunk_size", 7)  # several chunks per layer
    recomputed = grads()
    for key, want in kept.items():
        assert torch.allclose(recomputed[key], want, atol=1e-6, rtol=1e-5), key


def test_shapes_and_positive_scales(scenes: list[Scene]) -> None:
    torch.manual_seed(0)
    cfg = HiVTConfig(embed_dim=16, num_heads=4, num_temporal_layers=1, num_global_layers=1, num_modes=4)
    batch = collate(scenes)
    pred = HiVT(cfg).eval()(batch)
    n = batch.num_agents
    assert pred.loc.shape == (4, n, 30, 2) and pred.scale.shape == (4, n, 30, 2)
    assert pred.pi.shape == (n, 4)
    assert bool((pred.scale >= cfg.min_scale).all())
    assert bool(torch.isfinite(pred.loc).all() and torch.isfinite(pred.pi).all())


def test_forward_leaves_batch_untouched(scenes: list[Scene]) -> None:
    batch = collate(scenes[:3])
    before = {k: v.clone() for k, v in vars(batch).items() if isinstance(v, torch.Tensor)}
    HiVT(TINY).train()(batch).loc.sum().backward()
    for k, v in vars(batch).items():
        if isinstance(v, torch.Tensor):
            assert torch.equal(v, before[k]), k


def test_scene_pairs_are_permutations() -> None:
    ptr = torch.tensor([0, 3, 4, 6])
    src, dst = scene_pairs(ptr)
    want = [(0, 1), (0, 2), (1, 0), (1, 2), (2, 0), (2, 1), (4, 5), (5, 4)]
    assert list(zip(src.tolist(), dst.tolist())) == want


def test_batching_does_not_mix_scenes(scenes: list[Scene]) -> None:
    model = HiVT(TINY).eval()
    with torch.no_grad():
        together = model(collate(scenes[:3]))
        alone = [model(collate([s])) for s in scenes[:3]]
    assert torch.allclose(together.loc, torch.cat([p.loc for p in alone], dim=1), atol=1e-5)
    assert torch.allclose(together.pi, torch.cat([p.pi for p in alone], dim=0), atol=1e-5)


def test_padded_steps_are_ignored(scenes: list[Scene]) -> None:
    """Positions at padded steps reach nothing: changing them changes no prediction."""
    scene = scenes[0]
    pad = scene.padding_mask.clone()
    pad[3, :10] = True  # agent 3 unseen for its first 10 steps
    hist = pad[:, :20]
    bos = torch.zeros_like(scene.bos_mask)
    bos[:, 0] = ~hist[:, 0]
    bos[:, 1:] = hist[:, :-1] & ~hist[:, 1:]
    base = scene.with_(padding_mask=pad, bos_mask=bos, positions=torch.where(pad.unsqueeze(-1), 0.0, scene.positions))
    moved = base.with_(positions=torch.where(pad.unsqueeze(-1), torch.randn_like(base.positions) * 30, base.positions))
    model = HiVT(TINY).eval()
    with torch.no_grad():
        a, b = model(collate([base])), model(collate([moved]))
    assert torch.allclose(a.loc, b.loc, atol=1e-5) and torch.allclose(a.pi, b.pi, atol=1e-5)


def test_far_agents_do_not_interact_locally() -> None:
    """An agent beyond the local radius of everyone at every step only reaches the others
    through the global interactor; with no global layers it reaches nobody."""
    rng = np.random.default_rng(0)
    t = np.arange(50) * 0.1
    tracks = np.stack([np.stack([5 * t + dx, np.full(50, dy)], -1) for dx, dy in [(0, 0), (3, 4), (-6, 2)]])
    far = np.stack([5 * t + 500.0, np.full(50, 300.0)], -1)[None]
    observed = np.ones((4, 50), dtype=bool)
    lanes = [Lane(np.stack([np.linspace(-20, 60, 40), np.zeros(40)], -1))]
    base = scene_from_world("a", "T", np.concatenate([tracks, far]), observed, 0, 1, lanes)
    far2 = far + rng.normal(0, 1.0, far.shape)
    other = scene_from_world("b", "T", np.concatenate([tracks, far2]), observed, 0, 1, lanes)
    model = HiVT(HiVTConfig(embed_dim=16, num_heads=4, num_temporal_layers=1, num_global_layers=0)).eval()
    with torch.no_grad():
        a, b = model(collate([base])), model(collate([other]))
    assert torch.allclose(a.loc[:, :3], b.loc[:, :3], atol=1e-5)
    assert not torch.allclose(a.loc[:, 3], b.loc[:, 3], atol=1e-3)


def _world_scene(scene_id: str, angle: float, shift: tuple[float, float]) -> Scene:
    rng = np.random.default_rng(5)
    n = 8
    t = np.arange(50) * 0.1
    heading = rng.uniform(-np.pi, np.pi, n)
    speed = rng.uniform(2, 12, n)
    start = rng.uniform(-30, 30, (n, 2))
    tracks = start[:, None] + (speed * np.stack([np.cos(heading), np.sin(heading)], -1).T).T[:, None] * t[None, :, None]
    tracks += 0.5 * np.sin(t)[None, :, None] * rng.normal(size=(n, 1, 2))
    observed = np.ones((n, 50), dtype=bool)
    observed[5, :7] = False
    observed[6, 15:] = False
    lanes = [Lane(np.stack([np.linspace(-50, 50, 30), 3 * k + np.sin(np.linspace(0, 3, 30))], -1),
                  is_intersection=k == 1, turn_direction=k % 3, traffic_control=k == 2) for k in range(4)]
    c, s = math.cos(angle), math.sin(angle)
    rot = np.array([[c, s], [-s, c]])
    move = lambda xy: xy @ rot + np.asarray(shift)
    return scene_from_world(scene_id, "T", move(tracks), observed, 0, 1,
                            [Lane(move(lane.centerline), lane.is_intersection, lane.turn_direction,
                                  lane.traffic_control) for lane in lanes])


def test_invariant_to_world_rotation_and_translation() -> None:
    a = _world_scene("a", 0.0, (0.0, 0.0))
    b = _world_scene("b", 1.1, (37.5, -12.25))  # float32 world coordinates stay exact enough
    torch.manual_seed(1)
    model = HiVT(TINY).eval()
    with torch.no_grad():
        pa, pb = model(collate([a])), model(collate([b]))
    assert torch.allclose(pa.loc, pb.loc, atol=1e-4)
    assert torch.allclose(pa.scale, pb.scale, atol=1e-4)
    assert torch.allclose(pa.pi, pb.pi, atol=1e-4)


def test_dropout_in_train_mode_only(scenes: list[Scene]) -> None:
    batch = collate(scenes[:2])
    model = HiVT(TINY)
    model.eval()
    with torch.no_grad():
        e1, e2 = model(batch), model(batch)
    assert torch.equal(e1.loc, e2.loc) and torch.equal(e1.pi, e2.pi)
    model.train()
    with torch.no_grad():
        t1, t2 = model(batch), model(batch)
    assert not torch.allclose(t1.loc, t2.loc)
    no_dropout = HiVT(HiVTConfig(**{**TINY.to_dict(), "dropout": 0.0}))
    no_dropout.load_state_dict(model.state_dict())
    with torch.no_grad():
        assert torch.allclose(no_dropout.train()(batch).loc, no_dropout.eval()(batch).loc, atol=1e-6)


def test_small_model_overfits() -> None:
    torch.manual_seed(0)
    batch = collate(synthetic_scenes(3, seed=11, agents=(4, 8), lane_vectors=(40, 80)))
    model = HiVT(HiVTConfig(embed_dim=32, num_heads=4, num_temporal_layers=1, num_global_layers=1, dropout=0.0))
    opt = torch.optim.AdamW(model.parameters(), lr=5e-3)
    targets, valid = batch.local_future_targets(), ~batch.padding_mask[:, 20:]

    def best_ade(loc: torch.Tensor) -> float:
        err = (torch.linalg.vector_norm(loc - targets, dim=-1) * valid).sum(-1) / valid.sum(-1).clamp(min=1)
        return err.min(dim=0).values[valid.any(-1)].mean().item()

    losses, ades = [], []
    for _ in range(60):
        opt.zero_grad()
        pred = model(batch)
        loss = hivt_loss(pred, batch).total
        loss.backward()
        opt.step()
        losses.append(loss.item())
        ades.append(best_ade(pred.loc.detach()))
    # the Laplace NLL can go negative as the fit tightens, so compare differences for it
    assert losses[-1] < losses[0] - 2.0, (losses[0], losses[-1])
    assert ades[-1] < ades[0] / 2.5, (ades[0], ades[-1])


@pytest.mark.parametrize("device", DEVICES)
def test_runs_on_device(device: str) -> None:
    batch = collate([synthetic_scene(4, agents=(3, 6), lane_vectors=(40, 80))]).to(device)
    model = HiVT(TINY).to(device)
    pred = model(batch)
    assert pred.loc.device.type == device
    hivt_loss(pred, batch).total.backward()


def test_config_presets_and_errors() -> None:
    assert HiVTConfig.preset("hivt64").embed_dim == 64
    assert HiVTConfig.preset("HiVT128", dropout=0.2).embed_dim == 128
    assert HiVT(HiVTConfig.preset("hivt64")).num_parameters == 653_369
    with pytest.raises(ValueError, match="unknown preset"):
        HiVTConfig.preset("hivt256")
    with pytest.raises(ValueError, match="multiple of 'num_heads'"):
        HiVTConfig(embed_dim=30, num_heads=8)
    with pytest.raises(ValueError, match="unknown field"):
        HiVTConfig.from_dict({"embed_dim": 64, "lr": 1e-3})
    assert HiVTConfig.from_dict({"embed_dim": "64", "rotate": "False"}, strict=True).rotate is False


def test_keep_mask_rate() -> None:
    from fltp.model.embedding import keep_mask

    x = torch.empty(2_000_000)
    for p in (0.1, 0.37, 0.5):
        torch.manual_seed(0)
        rate = keep_mask(x, p).float().mean().item()
        assert abs(rate - (1 - p)) < 2e-3, (p, rate)
    torch.manual_seed(3)
    a = keep_mask(x, 0.1)
    torch.manual_seed(3)
    assert torch.equal(a, keep_mask(x, 0.1))  # replayable from torch's seed


def test_fused_dropouts_match_autograd() -> None:
    from fltp.model.embedding import dropout, keep_mask, relu_dropout

    x = torch.randn(300, 40, dtype=torch.float64, requires_grad=True)
    g = torch.randn(300, 40, dtype=torch.float64)
    for fused, plain in ((dropout, lambda v: v), (relu_dropout, torch.relu)):
        torch.manual_seed(5)
        out = fused(x, 0.2, True)
        (gx,) = torch.autograd.grad(out, x, g)
        torch.manual_seed(5)
        keep = keep_mask(x, 0.2)
        ref = plain(x) * keep / 0.8
        (gref,) = torch.autograd.grad(ref, x, g)
        assert torch.allclose(out, ref) and torch.allclose(gx, gref)


#: (dtype, allclose tolerances): fp64 checks the mathematics; fp32 the products and broadcasts
#: that the CPU paths choose for fp32 only (transposed batched products, per-head broadcasts)
DTYPE_TOLERANCES = [
    pytest.param(torch.float64, {}, id="fp64"),
    pytest.param(torch.float32, {"rtol": 1e-4, "atol": 1e-5}, id="fp32"),
]


@pytest.mark.parametrize("dtype,tol", DTYPE_TOLERANCES)
@pytest.mark.parametrize("input_grad", [False, True])
def test_narrow_linear_matches_autograd(input_grad: bool, dtype: torch.dtype, tol: dict) -> None:
    """The first layer of an embedding (2-D inputs) has torch's linear gradients, its weight
    gradient computed transposed; under autocast torch's own linear runs."""
    from fltp.model.embedding import linear

    torch.manual_seed(0)
    lin = torch.nn.Linear(2, 16).to(dtype)
    x = torch.randn(3, 5, 2, dtype=dtype, requires_grad=input_grad)
    g = torch.randn(3, 5, 16, dtype=dtype)
    out = linear(x, lin)
    assert type(out.grad_fn).__name__ == "_NarrowLinearBackward"
    wrt = (lin.weight, lin.bias, *((x,) if input_grad else ()))
    grads = torch.autograd.grad(out, wrt, g)
    ref = torch.nn.functional.linear(x, lin.weight, lin.bias)
    assert torch.allclose(out, ref, **tol)
    for a, b in zip(grads, torch.autograd.grad(ref, wrt, g)):
        assert a.shape == b.shape and torch.allclose(a, b, **tol)
    with torch.autocast("cpu", dtype=torch.bfloat16):
        assert linear(x.float(), lin.float()).dtype == torch.bfloat16


@pytest.mark.parametrize("dtype,tol", DTYPE_TOLERANCES)
@pytest.mark.parametrize("last_only", [False, True])
def test_temporal_layer_matches_autograd(last_only: bool, dtype: torch.dtype, tol: dict) -> None:
    """The CPU training path of a temporal layer (recomputing norms and attention in the
    backward pass) has the outputs and gradients of the plain composition, dropout included."""
    from fltp.model.embedding import dropout, feed_forward, keep_mask
    from fltp.model.temporal_encoder import TemporalEncoderLayer, _heads, _merge

    torch.manual_seed(0)
    layer = TemporalEncoderLayer(16, num_heads=4, dropout=0.2).to(dtype).train()
    with torch.no_grad():
        for norm in (layer.norm1, layer.norm2):
            norm.weight.uniform_(0.5, 1.5)
            norm.bias.normal_()
        layer.self_attn.in_proj_bias.normal_()
    x = torch.randn(3, 6, 16, dtype=dtype, requires_grad=True)
    wrt = (x, *layer.parameters())
    torch.manual_seed(7)
    out = layer(x, last_only=last_only)
    g = torch.randn_like(out)
    grads = torch.autograd.grad(out, wrt, g)

    def reference(x: torch.Tensor) -> torch.Tensor:
        attn, d = layer.self_attn, 16
        q, k, v = torch.nn.functional.linear(layer.norm1(x), attn.in_proj_weight, attn.in_proj_bias).split(d, -1)
        if last_only:
            q = q[:, -1:]
        scores = _heads(q, 4) @ _heads(k, 4).transpose(-2, -1) / 2.0  # sqrt of the head width 4
        if not last_only:
            scores = scores.masked_fill(torch.ones(6, 6, dtype=torch.bool).triu(1), float("-inf"))
        w = torch.softmax(scores, dim=-1)
        w = w * keep_mask(w, 0.2) / 0.8
        o = dropout(attn.out_proj(_merge(w @ _heads(v, 4))), 0.2, True)
        y = (x[:, -1:] if last_only else x) + o
        return feed_forward(y, layer.norm2, layer.linear1, 0.2, layer.linear2, 0.2, True)

    torch.manual_seed(7)
    ref = reference(x)
    ref_grads = torch.autograd.grad(ref, wrt, g)
    assert torch.allclose(out, ref, **tol)
    for a, b in zip(grads, ref_grads):
        assert torch.allclose(a, b, **tol)
    with torch.no_grad():  # inference: the same attention without autograd, the same values
        layer.eval()
        fused = layer(x, last_only=last_only)
    layer.eval()
    assert torch.allclose(fused, layer(x, last_only=last_only), **tol)


@pytest.mark.parametrize("last_only", [False, True])
def test_cpu_attention_matches_the_fused_attention_other_devices_use(last_only: bool) -> None:
    from fltp.model.temporal_encoder import _attention, _heads, _join_heads, _merge, _scaled_heads

    torch.manual_seed(0)
    q, k, v = (torch.randn(5, 7, 16, dtype=torch.float64) for _ in range(3))
    if last_only:
        q = q[:, -1:]
    ours = _join_heads(_attention(*_scaled_heads(q, k, v, 4), not last_only, 0.0)[0], 4)
    fused = torch.nn.functional.scaled_dot_product_attention(_heads(q, 4), _heads(k, 4), _heads(v, 4),
                                                             is_causal=not last_only)
    assert torch.allclose(ours, _merge(fused))


def test_segment_softmax_matches_dense() -> None:
    from fltp.model.embedding import segment_softmax

    scores = torch.randn(50, 3) * 20
    index = torch.randint(0, 6, (50,))
    out = segment_softmax(scores, index, 7)
    for seg in range(7):
        rows = index == seg
        if rows.any():
            assert torch.allclose(out[rows], torch.softmax(scores[rows], dim=0), atol=1e-6)


def _reference_edge_attention(q, k, v, index, heads: int, p: float):
    """HiVT's graph attention in plain autograd: per-head scores, softmax per target, dropout."""
    from fltp.model.embedding import keep_mask, segment_softmax

    e, d = k.shape
    score = (q[index] * k).view(e, heads, d // heads).sum(-1) / math.sqrt(d // heads)
    alpha = segment_softmax(score, index, q.shape[0])
    weights = alpha * keep_mask(alpha, p) / (1 - p) if p > 0 else alpha
    msg = (v.view(e, heads, d // heads) * weights[..., None]).view(e, d)
    return torch.zeros_like(q).index_add(0, index, msg)


@pytest.mark.parametrize("dtype,tol", DTYPE_TOLERANCES)
@pytest.mark.parametrize("keep", [True, False])
def test_edge_attention_gradients(keep: bool, dtype: torch.dtype, tol: dict) -> None:
    """Both backward paths (activations kept, or recomputed) have the plain composition's gradients."""
    from fltp.model.embedding import embedded_edge_attention

    def identity(k_: torch.Tensor, v_: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return k_ * 1.0, v_ * 1.0

    torch.manual_seed(0)
    q = torch.randn(6, 8, dtype=dtype, requires_grad=True)
    k, v = (torch.randn(30, 8, dtype=dtype, requires_grad=True) for _ in range(2))
    index = torch.randint(0, 5, (30,))  # row 5 gets no edges
    attend = lambda a, b, c, p: embedded_edge_attention(identity, [], (b, c), a, index, 2, p, True, keep)  # noqa: E731
    if dtype == torch.float64:
        assert torch.autograd.gradcheck(lambda a, b, c: attend(a, b, c, 0.0), (q, k, v))

    g = torch.randn(6, 8, dtype=dtype)
    torch.manual_seed(4)
    out = attend(q, k, v, 0.25)
    grads = torch.autograd.grad(out, (q, k, v), g)
    torch.manual_seed(4)
    ref = _reference_edge_attention(q, k, v, index, 2, 0.25)
    ref_grads = torch.autograd.grad(ref, (q, k, v), g)
    assert torch.allclose(out, ref, **tol)
    for a, b in zip(grads, ref_grads):
        assert torch.allclose(a, b, **tol)


@pytest.mark.parametrize("keep", [True, False])
def test_embedded_edge_attention_matches_autograd(keep: bool) -> None:
    """Keeping or recomputing the edge embedding in the backward pass gives the gradients of
    plain autograd, dropout on the weights included (same masks from the same seed)."""
    from fltp.model.embedding import embedded_edge_attention

    torch.manual_seed(0)
    lin = torch.nn.Linear(3, 16).double()
    table = torch.randn(4, 16, dtype=torch.float64, requires_grad=True)
    x = torch.randn(40, 3, dtype=torch.float64)
    lane = torch.randint(0, 4, (40,))
    q = torch.randn(7, 16, dtype=torch.float64, requires_grad=True)
    index = torch.randint(0, 6, (40,))  # row 6 gets no edges
    g = torch.randn(7, 16, dtype=torch.float64)

    def embed(x_: torch.Tensor, lane_: torch.Tensor, table_: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        h = torch.tanh(lin(x_)) + table_.index_select(0, lane_)
        return h * 2.0, h.square()

    wrt = (q, table, lin.weight, lin.bias)
    torch.manual_seed(9)
    out = embedded_edge_attention(embed, list(lin.parameters()), (x, lane, table), q, index, 4, 0.3, True, keep)
    grads = torch.autograd.grad(out, wrt, g)
    torch.manual_seed(9)
    ref = _reference_edge_attention(q, *embed(x, lane, table), index, 4, 0.3)
    ref_grads = torch.autograd.grad(ref, wrt, g)
    assert torch.allclose(out, ref)
    for a, b in zip(grads, ref_grads):
        assert torch.allclose(a, b)
    with torch.no_grad():  # inference takes the direct path, without dropout
        assert torch.allclose(embedded_edge_attention(embed, [], (x, lane, table), q, index, 4, 0.3, False),
                              _reference_edge_attention(q, *embed(x, lane, table), index, 4, 0.0))


def test_feed_forward_matches_autograd() -> None:
    """The memory-light feed-forward block has the gradients of the plain composition."""
    from fltp.model.embedding import dropout, feed_forward, relu_dropout

    torch.manual_seed(0)
    norm, lin1, lin2 = torch.nn.LayerNorm(8).double(), torch.nn.Linear(8, 32).double(), torch.nn.Linear(32, 8).double()
    with torch.no_grad():
        norm.weight.uniform_(0.5, 1.5)
        norm.bias.normal_()
    x = torch.randn(5, 7, 8, dtype=torch.float64, requires_grad=True)
    g = torch.randn(5, 7, 8, dtype=torch.float64)
    wrt = (x, *norm.parameters(), *lin1.parameters(), *lin2.parameters())
    for training in (True, False):
        torch.manual_seed(4)
        out = feed_forward(x, norm, lin1, 0.2, lin2, 0.3, training)
        grads = torch.autograd.grad(out, wrt, g)
        torch.manual_seed(4)
        ref = x + dropout(lin2(relu_dropout(lin1(norm(x)), 0.2, training)), 0.3, training)
        ref_grads = torch.autograd.grad(ref, wrt, g)
        assert torch.allclose(out, ref)
        for a, b in zip(grads, ref_grads):
            assert torch.allclose(a, b)
