"""Mixed precision: bf16 autocast through HiVT's hand-written backward passes, fp32 outputs,
weights and losses, the auto rule, and the setting's way from the config to the clients."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest
import torch
from fltp.fl import FederatedConfig, InMemoryClient, read_manifest, run_federated
from fltp.fl.engine.local_update import LocalUpdateConfig, cpu_state, evaluate, local_update
from fltp.fl.engine.testing import tiny_model
from fltp.fl.experiments.experiment import config_from_dict
from fltp.model import collate, synthetic_scenes
from fltp.model import precision as prec
from fltp.model.hivt import HiVT, HiVTConfig
from fltp.model.losses import hivt_loss


@pytest.fixture(scope="module")
def batch():
    return collate(synthetic_scenes(8, seed=5, agents=(4, 12), lane_vectors=(30, 80)))


def _grads(model, batch, dtype):
    model.zero_grad(set_to_none=True)
    torch.manual_seed(0)  # the same dropout masks in both precisions
    with torch.autocast("cpu", dtype=torch.bfloat16, enabled=dtype == "bf16"):
        pred = model(batch)
    loss = hivt_loss(pred, batch).total
    loss.backward()
    return float(loss.detach()), torch.cat([p.grad.flatten() for p in model.parameters() if p.grad is not None]), pred


@pytest.mark.parametrize("dropout, similarity", [(0.0, 0.99), (0.1, 0.95)])
def test_bf16_training_step_runs_through_the_custom_backward_passes(batch, dropout, similarity):
    """The gradient in bf16 points where fp32's does, for the median of three initialisations
    (with dropout the masks are the same, but bf16 flips some ReLU signs: 0.98-0.998 measured
    on 15 seeds, with one at 0.93; two fp32 seeds agree at about 0.5)."""
    similarities = []
    for seed in (1, 2, 3):
        torch.manual_seed(seed)
        model = HiVT(HiVTConfig.preset("hivt64", dropout=dropout)).train()
        loss32, g32, _ = _grads(model, batch, "fp32")
        loss16, g16, pred = _grads(model, batch, "bf16")
        assert pred.loc.dtype == pred.scale.dtype == pred.pi.dtype == torch.float32  # losses and metrics in fp32
        assert g16.dtype == torch.float32 and all(p.dtype == torch.float32 for p in model.parameters())
        assert abs(loss16 - loss32) / loss32 < 1e-2
        assert not torch.equal(g32, g16)  # bf16 did run
        similarities.append(float(torch.nn.functional.cosine_similarity(g32, g16, dim=0)))
    assert sorted(similarities)[1] > similarity


def test_bf16_eval_outputs_are_within_the_documented_tolerance_of_fp32(batch):
    torch.manual_seed(2)
    model = HiVT(HiVTConfig.preset("hivt64")).eval()
    with torch.no_grad():
        ref = model(batch)
        with prec.autocast("cpu", "bf16"):
            low = model(batch)
    diff = (ref.loc - low.loc).abs()
    assert float(diff.mean()) < 0.02 and float(diff.max()) < 0.2  # metres; README states these bounds
    assert float((ref.pi.softmax(-1) - low.pi.softmax(-1)).abs().max()) < 0.02


def test_edge_attention_mixes_no_dtypes_in_bf16_and_sums_over_edges_in_fp32():
    """An elementwise op over bf16 and fp32 operands runs several times slower than either
    alone; the edge attention's forward and backward have none, and accumulate over edges
    in fp32."""
    from fltp.model.embedding import _attention_backward, _attention_forward
    from torch.utils._python_dispatch import TorchDispatchMode

    floats = {torch.float32, torch.bfloat16}

    class MixedOps(TorchDispatchMode):
        def __init__(self) -> None:
            super().__init__()
            self.found: list[str] = []

        def __torch_dispatch__(self, func, types, args=(), kwargs=None):
            dtypes = {a.dtype for a in args if isinstance(a, torch.Tensor)} & floats
            if len(dtypes) > 1:
                self.found.append(func.__name__)
            return func(*args, **(kwargs or {}))

    g = torch.Generator().manual_seed(0)
    rows, edges, dim = 30, 200, 64
    query, key, value = (torch.randn(n, dim, generator=g).bfloat16() for n in (rows, edges, edges))
    index = torch.randint(0, rows, (edges,), generator=g)
    with MixedOps() as mode:
        out, alpha, keep = _attention_forward(query, key, value, index, 8, 0.1)
        grads = _attention_backward(torch.randn(rows, dim, generator=g), query, key, value, index, alpha, keep, 8, 0.1)
    assert mode.found == []
    assert out.dtype == alpha.dtype == torch.float32
    assert [t.dtype for t in grads] == [torch.bfloat16] * 3
    ref, _, _ = _attention_forward(query.float(), key.float(), value.float(), index, 8, 0.0)
    low, _, _ = _attention_forward(query, key, value, index, 8, 0.0)
    assert float((ref - low).abs().max()) < 0.05 * float(ref.abs().max())


def test_auto_stays_fp32_on_cpus_and_says_why(monkeypatch):
    """bf16 with HiVT's varying shapes measured slower than fp32 on an AMX CPU, so auto keeps
    fp32 there and names the flags it saw; bf16 asked for on a CPU without bf16 units runs,
    with a warning that it is emulated."""
    monkeypatch.setattr(prec, "cpu_flags", lambda: frozenset({"avx2", "amx_bf16"}))
    got = prec.resolve_precision("auto", "cpu")
    assert got.name == "fp32" and "amx_bf16" in got.reason and "slower" in got.reason
    assert prec.resolve_precision("bf16", "cpu").reason == "requested"
    monkeypatch.setattr(prec, "cpu_flags", lambda: frozenset({"avx2"}))
    assert "no amx_bf16 or avx512_bf16" in prec.resolve_precision("auto", "cpu").reason
    with pytest.warns(UserWarning, match="emulated"):
        emulated = prec.resolve_precision("bf16", "cpu")
    assert emulated.name == "bf16" and "no amx_bf16 or avx512_bf16" in emulated.reason
    with pytest.raises(prec.PrecisionError, match="'fp16' needs a CUDA device"):
        prec.resolve_precision("fp16", "cpu")
    with pytest.raises(prec.PrecisionError, match="not one of"):
        prec.resolve_precision("int8", "cpu")
    assert prec.grad_scaler("cpu", "bf16") is None


def test_a_bf16_local_update_keeps_fp32_weights_and_differs_from_fp32():
    scenes = synthetic_scenes(6, seed=9)
    model = tiny_model()
    start = cpu_state(model)
    out = {p: local_update(model, start, scenes, LocalUpdateConfig(epochs=1, batch_size=3, precision=p), seed=3)
           for p in ("fp32", "bf16")}
    assert all(t.dtype == start[k].dtype for k, t in out["bf16"].weights.items())
    moved = max(float((out["bf16"].weights[k] - out["fp32"].weights[k]).abs().max()) for k in start
                if start[k].is_floating_point())
    assert 0 < moved < 0.05
    m32 = evaluate(model, out["fp32"].weights, scenes, 3)
    m16 = evaluate(model, out["fp32"].weights, scenes, 3, precision="bf16")
    assert m16["min_fde"] == pytest.approx(m32["min_fde"], rel=0.05)


def test_model_precision_reaches_the_run_and_its_manifest(tmp_path, monkeypatch):
    monkeypatch.setattr(prec, "cpu_flags", lambda: frozenset({"avx512_bf16"}))  # no emulation warning
    doc = {"model": {"preset": "hivt64", "embed_dim": 16, "num_heads": 2, "precision": "bf16"}, "fl": {"rounds": 1}}
    config = config_from_dict(doc)
    assert config.fl.precision == "bf16" and config.hivt_config().embed_dim == 16
    with pytest.raises(ValueError, match="disagree"):
        config_from_dict({**doc, "fl": {"precision": "fp32"}})
    cfg = FederatedConfig(rounds=1, f1=1.0, epochs=1, batch_size=4, precision="bf16", progress=False)
    clients = [InMemoryClient("a", synthetic_scenes(4, seed=1))]
    run_federated(cfg, clients, synthetic_scenes(4, seed=2), tmp_path / "run", tiny_model)
    assert read_manifest(tmp_path / "run")["precision"] == {"requested": "bf16", "used": "bf16", "reason": "requested"}


_KERNEL_CACHE_PROBE = """
import ctypes, torch
torch.set_num_threads(1)
libc = ctypes.CDLL("libc.so.6")
def resident_mb():
    libc.malloc_trim(0)
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096 / 2**20
w = torch.randn(32, 32, dtype=torch.bfloat16, requires_grad=True)
for i in range(400):
    if i == 100:
        start = resident_mb()
    x = torch.randn(500 + 7 * i, 32, dtype=torch.bfloat16, requires_grad=True)
    torch.nn.functional.linear(x, w).sum().backward()
print(resident_mb() - start)
"""


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc and glibc's malloc_trim")
def test_process_settings_bound_the_kernels_bf16_keeps_per_matrix_shape():
    """bf16 products of 300 new shapes (as HiVT's batches bring) leave the resident size flat
    under fltp's process settings; without them oneDNN and ideep keep a kernel per shape."""
    from fltp.model.memory import CPU_MEMORY_ENV, cpu_memory_env

    plain = {k: v for k, v in os.environ.items() if k not in CPU_MEMORY_ENV}

    def growth(env: dict[str, str]) -> float:
        out = subprocess.run([sys.executable, "-c", _KERNEL_CACHE_PROBE], env=env, capture_output=True, text=True,
                             check=True)
        return float(out.stdout.split()[-1])

    unbounded = growth(plain)
    if unbounded < 150:
        pytest.skip(f"this CPU's bf16 products keep no kernel per shape (grew {unbounded:.0f} MB without the settings)")
    assert growth(cpu_memory_env(plain)) < 40
