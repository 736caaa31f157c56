"""tools/bench_model.py's roofline: the flop count of a training step, the achieved rate and
the GEMM peak at the model's width, measured in the same process."""

import importlib.util
import json
import sys
from pathlib import Path

import torch

TOOLS = Path(__file__).resolve().parents[1] / "tools"


def _bench():
    spec = importlib.util.spec_from_file_location("bench_model", TOOLS / "bench_model.py")
    module = importlib.util.module_from_spec(spec)
    sys.path.insert(0, str(TOOLS))
    try:
        spec.loader.exec_module(module)
    finally:
        sys.path.remove(str(TOOLS))
    return module


def test_the_flop_count_of_a_product_is_two_m_n_k():
    a, b = torch.randn(64, 32), torch.randn(32, 16)
    assert _bench().step_gflop(lambda: torch.mm(a, b)) * 1e9 == 2 * 64 * 32 * 16


def test_a_small_models_roofline_is_sane(tmp_path):
    bench = _bench()
    out = tmp_path / "b.json"
    bench.main(["--json", str(out), "--embed-dim", "16", "--batch-size", "4", "--batches", "2", "--steps", "2",
                "--warmup", "1", "--threads", "1", "--plain-runs", "0"])
    result = json.loads(out.read_text())
    assert result["gflop_per_step"] > 0 and result["gemm_peak_gflops"] > 0
    share = result["achieved_gflops"] / result["gemm_peak_gflops"]
    assert 0 < result["gemm_peak_share"] < 1  # a training step reaches less than its products' peak
    assert abs(result["gemm_peak_share"] - share) <= 0.05 * share + 1e-3
