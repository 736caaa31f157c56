#!/usr/bin/env python3
"""Benchmark HiVT: training and inference throughput and peak memory on generated scenes.

Each model is measured in a fresh process (so ``peak_rss_mb`` is that model's own peak):
a few warm-up steps, then the median over ``--steps`` steps of a full training step (forward,
HiVT loss, backward, AdamW) and of an inference pass. With ``--repeat N`` the models run N
times each, alternately, and the best speed and the worst peak RSS are reported (all runs
are listed too), besides the ratio of each of our runs to the official run after it and the
median of those ratios. With ``--official-repo`` the official HiVT (torch_geometric; its
interpreter given by ``--official-python``) is measured on the same scenes in the same run,
since timings on a shared machine are only comparable side by side.

Ours also gets a roofline (fp32 on a CPU): ``gflop_per_step`` (PyTorch's flop counter over
one training step), ``achieved_gflops`` (that over the median step time),
``gemm_peak_gflops`` (the best fp32 product at the model's width, measured in the same
process) and ``gemm_peak_share``, the part of that peak the step reaches.

Every model runs under the process settings the ``fltp`` command applies
(:mod:`fltp.model.memory`: huge-page allocation of large CPU tensors), and ``--plain-runs``
more times without them (``plain_process`` in the JSON)::

    python tools/bench_model.py --json bench.json
    python tools/bench_model.py --json bench.json --official-repo HIVT_CHECKOUT \\
        --official-python OFFICIAL_VENV/bin/python
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import math
import os
import platform
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import torch
from results import publish

TOOLS = Path(__file__).resolve().parent


def _golden_tool() -> Any:
    """tools/make_hivt_golden.py as a module (its official-model harness and fltp loader)."""
    spec = importlib.util.spec_from_file_location("make_hivt_golden", TOOLS / "make_hivt_golden.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _peak_rss_mb() -> float:
    kib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return kib / 1024.0 if platform.system() != "Darwin" else kib / 1024.0**2


def _sync(device: torch.device) -> None:
    if device.type == "cuda":
        torch.cuda.synchronize(device)


def gemm_peak_gflops(width: int, rows: int = 30000, repeats: int = 20) -> float:
    """The best fp32 GFLOP/s of a [rows x width] . [width x width] product on this process's
    threads: the matrix products at the model's width, the ceiling of its training step."""
    a, b = torch.randn(rows, width), torch.randn(width, width)
    torch.mm(a, b)  # warm-up
    best = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        torch.mm(a, b)
        best = min(best, time.perf_counter() - start)
    return 2.0 * rows * width * width / best / 1e9


def step_gflop(step: Any) -> float:
    """The floating-point operations of one call of ``step`` (PyTorch's flop counter: the
    matrix products and convolutions, forward and backward), in GFLOP."""
    from torch.utils.flop_counter import FlopCounterMode

    with FlopCounterMode(display=False) as counter:
        step()
    return counter.get_total_flops() / 1e9


def _layers(args: argparse.Namespace) -> dict[str, Any]:
    """The recipe's layer counts, heads and dropout where ``--recipe-model`` asks (the width
    stays ``--embed-dim``'s)."""
    if not args.recipe_model:
        return {}
    from fltp.fl.experiments.recipe import ADAPTED_MODEL

    return {k: v for k, v in ADAPTED_MODEL.items() if k != "embed_dim"}


def worker(args: argparse.Namespace) -> dict[str, Any]:
    """Measure one model in this process; returns the result record."""
    torch.set_num_threads(args.threads)
    golden = _golden_tool()  # also makes fltp.model importable where fltp is not installed
    from fltp.model import collate, synthetic_scenes
    from fltp.model.hivt import HiVT, HiVTConfig
    from fltp.model.losses import hivt_loss
    from fltp.model.outputs import Prediction
    from fltp.model.precision import autocast

    device = torch.device(args.device)
    precision = args.precision if args.worker == "ours" else "fp32"  # the official model runs as released
    torch.manual_seed(args.seed)
    cfg = HiVTConfig.preset("hivt64", embed_dim=args.embed_dim, **_layers(args))
    scenes = synthetic_scenes(args.batch_size * args.batches, seed=args.seed)
    groups = [scenes[i * args.batch_size : (i + 1) * args.batch_size] for i in range(args.batches)]
    batches = [collate(g).to(device) for g in groups]

    if args.worker == "ours":
        model: torch.nn.Module = HiVT(cfg).to(device)
        inputs: list[Any] = batches

        def predict(data: Any) -> Prediction:
            return model(data)
    else:
        from torch_geometric.data import Batch  # type: ignore[import-not-found]

        official = golden.load_official(Path(args.official_repo).resolve())
        model = golden.OfficialHiVT(official, cfg).to(device)
        inputs = [Batch.from_data_list([golden.to_temporal_data(official, s) for s in g]).to(device) for g in groups]

        def predict(data: Any) -> Prediction:
            y_hat, pi = model(data)
            return Prediction(loc=y_hat[..., :2], scale=y_hat[..., 2:], pi=pi)

    optimizer = torch.optim.AdamW(model.parameters(), lr=5e-4, weight_decay=1e-4)

    def train_step(i: int) -> float:
        k = i % len(batches)
        _sync(device)
        start = time.perf_counter()
        optimizer.zero_grad(set_to_none=True)
        with autocast(device, precision):
            pred = predict(inputs[k])
        loss = hivt_loss(pred, batches[k]).total
        loss.backward()
        optimizer.step()
        _sync(device)
        return time.perf_counter() - start

    def infer_step(i: int) -> float:
        k = i % len(batches)
        _sync(device)
        start = time.perf_counter()
        with torch.inference_mode(), autocast(device, precision):
            predict(inputs[k])
        _sync(device)
        return time.perf_counter() - start

    model.train()
    for i in range(args.warmup):
        train_step(i)
    train_times = [train_step(i) for i in range(args.steps)]
    model.eval()
    for i in range(args.warmup):
        infer_step(i)
    infer_times = [infer_step(i) for i in range(args.steps)]
    agents = statistics.mean(b.num_agents for b in batches)
    roofline: dict[str, float] = {}
    if args.worker == "ours" and device.type == "cpu" and precision == "fp32":
        model.train()
        gflop = step_gflop(lambda: train_step(0))
        achieved = gflop / statistics.median(train_times)
        peak = gemm_peak_gflops(args.embed_dim)
        roofline = {"gflop_per_step": round(gflop, 2), "achieved_gflops": round(achieved, 1),
                    "gemm_peak_gflops": round(peak, 1), "gemm_peak_share": round(achieved / peak, 3)}
    return {
        **roofline,
        "model": args.worker,
        "precision": precision,
        "train_scenes_per_s": args.batch_size / statistics.median(train_times),
        "infer_scenes_per_s": args.batch_size / statistics.median(infer_times),
        "train_step_s": statistics.median(train_times),
        "infer_step_s": statistics.median(infer_times),
        "peak_rss_mb": _peak_rss_mb(),
        "parameters": sum(p.numel() for p in model.parameters()),
        "agents_per_batch": agents,
    }


def _run_worker(python: str, kind: str, args: argparse.Namespace, env: dict[str, str]) -> dict[str, Any]:
    cmd = [
        python, str(Path(__file__).resolve()), "--worker", kind,
        "--embed-dim", str(args.embed_dim), "--batch-size", str(args.batch_size),
        *(["--recipe-model"] if args.recipe_model else []),
        "--steps", str(args.steps), "--warmup", str(args.warmup), "--batches", str(args.batches),
        "--threads", str(args.threads), "--seed", str(args.seed), "--device", args.device,
        "--precision", args.precision,
    ]
    if args.official_repo:
        cmd += ["--official-repo", str(args.official_repo)]
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False, env=env)
    if proc.returncode != 0:
        raise RuntimeError(f"bench worker {kind!r} failed:\n{proc.stderr[-4000:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--json", type=Path, help="write the results here")
    parser.add_argument("--embed-dim", type=int, default=64)
    parser.add_argument("--recipe-model", action="store_true",
                        help="the recipe's small HiVT (fltp.fl.experiments.recipe: 2 temporal layers, 1 global, "
                             "4 heads, no dropout; --embed-dim 32 for its width), as the selection study trains it")
    parser.add_argument("--batch-size", type=int, default=32)
    parser.add_argument("--steps", type=int, default=10, help="timed steps (median)")
    parser.add_argument("--warmup", type=int, default=2)
    parser.add_argument("--batches", type=int, default=4, help="distinct batches cycled through")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--repeat", type=int, default=1,
                        help="runs per model, alternating; the best is reported (shared machines)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--device", default="cpu")
    parser.add_argument("--precision", default="fp32", choices=["fp32", "bf16", "fp16"],
                        help="of our model's forward passes (the official model runs fp32)")
    parser.add_argument("--official-repo", type=Path, help="checkout of ZikangZhou/HiVT to compare against")
    parser.add_argument("--official-python", default=sys.executable,
                        help="interpreter with torch_geometric for the official model")
    parser.add_argument("--plain-runs", type=int, default=1,
                        help="runs per model without fltp's process settings, for comparison")
    parser.add_argument("--worker", choices=["ours", "official"], help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.steps < 1 or args.repeat < 1:
        parser.error("--steps and --repeat must be >= 1")

    if args.worker:
        print(json.dumps(worker(args)))
        return 0

    from fltp.fl.experiments.run_dir import cpu_model
    from fltp.model.memory import CPU_MEMORY_ENV, cpu_memory_env
    from fltp.model.precision import cpu_flags

    # Both models run under the process settings the fltp command applies (huge-page tensor
    # allocation), and --plain-runs more times without them, for comparison.
    fltp_env = cpu_memory_env()
    plain_env = {k: v for k, v in os.environ.items() if k not in CPU_MEMORY_ENV}
    # Alternate the models and keep each one's best run: on a shared machine the best of a few
    # runs is the least disturbed estimate, and alternating exposes both to the same load.
    runs: dict[str, list[dict[str, Any]]] = {"ours": [], "official": [], "ours_plain": [], "official_plain": []}
    schedule = [(fltp_env, "")] * args.repeat + [(plain_env, "_plain")] * args.plain_runs
    for env, suffix in schedule:
        runs["ours" + suffix].append(_run_worker(sys.executable, "ours", args, env))
        if args.official_repo:
            runs["official" + suffix].append(_run_worker(args.official_python, "official", args, env))

    def best(kind: str) -> dict[str, Any]:
        rec = max(runs[kind], key=lambda r: r["train_scenes_per_s"])
        rec = dict(rec, infer_scenes_per_s=max(r["infer_scenes_per_s"] for r in runs[kind]))
        rec["peak_rss_mb"] = max(r["peak_rss_mb"] for r in runs[kind])
        return rec

    ours = best("ours")
    result: dict[str, Any] = {
        **{k: ours[k] for k in ("gflop_per_step", "achieved_gflops", "gemm_peak_gflops", "gemm_peak_share") if k in ours},
        "train_scenes_per_s": round(ours["train_scenes_per_s"], 2),
        "infer_scenes_per_s": round(ours["infer_scenes_per_s"], 2),
        "peak_rss_mb": round(ours["peak_rss_mb"], 1),
        "embed_dim": args.embed_dim,
        "recipe_model": args.recipe_model,
        "batch_size": args.batch_size,
        "steps": args.steps,
        "repeat": args.repeat,
        "parameters": ours["parameters"],
        "agents_per_batch": round(ours["agents_per_batch"], 1),
        "threads": args.threads,
        "torch": torch.__version__,
        "device": args.device if args.device != "cpu" else f"cpu ({platform.processor() or platform.machine()})",
        "precision": args.precision,
        "cpu_model": cpu_model(),
        "cpu_flags": sorted(f for f in cpu_flags() if f.startswith(("avx", "amx", "fma", "sse4"))),
        "process_settings": dict(CPU_MEMORY_ENV),
        "runs": {k: [{m: round(r[m], 2) for m in ("train_scenes_per_s", "infer_scenes_per_s", "peak_rss_mb")}
                     for r in v] for k, v in runs.items() if v},
    }
    if runs["ours_plain"]:
        plain = best("ours_plain")
        result["plain_process"] = {m: round(plain[m], 2) for m in ("train_scenes_per_s", "infer_scenes_per_s", "peak_rss_mb")}
    if args.official_repo:
        off = best("official")
        result["official"] = {k: round(v, 2) if isinstance(v, float) else v for k, v in off.items() if k != "model"}
        # the ratio of the bests, and each run of ours over the official run right after it: on a
        # host whose speed drifts within minutes the median of these pairs is the steadier one
        for metric in ("train", "infer"):
            key = f"{metric}_scenes_per_s"
            result[f"{metric}_speedup"] = round(ours[key] / off[key], 2)
            pairs = [a[key] / b[key] for a, b in zip(runs["ours"], runs["official"])]
            result[f"{metric}_speedup_pairs"] = [round(r, 3) for r in pairs]
            result[f"{metric}_speedup_median_pair"] = round(statistics.median(pairs), 3)
        if runs["official_plain"]:
            plain = best("official_plain")
            result["official"]["plain_process"] = {
                m: round(plain[m], 2) for m in ("train_scenes_per_s", "infer_scenes_per_s", "peak_rss_mb")
            }
    publish(result, args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
