"""bf16 against fp32 in training: the same seed, model and generated scenes, N AdamW steps in
each precision, then the validation minFDE of both.

* ``relative_loss_gap``: |mean loss of the last 50 steps, bf16 - fp32| / fp32 (target <= 0.02);
* ``min_fde_ratio``: bf16's validation minFDE / fp32's after the N steps (target within 3%);
* ``speedup``: fp32's step time / bf16's (median; the runs take their steps in turn, so both see
  the same machine load).

    python tools/bench_precision.py --json docs/bench/precision.json
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import torch
from results import publish


class Run:
    """One precision's training run. Runs step in turn, each on its own random stream (its
    dropout masks), so the two see the same machine load and the same masks as if run alone."""

    def __init__(self, precision: str, batches: list, args: argparse.Namespace) -> None:
        from fltp.fl.engine.local_update import LocalUpdateConfig, make_optimizer
        from fltp.model.hivt import HiVT, HiVTConfig

        self.precision, self.batches, self.args = precision, batches, args
        torch.manual_seed(args.seed)
        self.model = HiVT(HiVTConfig.preset("hivt64", embed_dim=args.embed_dim)).train()
        self.optimizer = make_optimizer(self.model, LocalUpdateConfig(lr=args.lr, batch_size=args.batch_size))
        torch.manual_seed(args.seed + 1)  # the same dropout masks in both precisions
        self.rng = torch.get_rng_state()
        self.losses: list[float] = []
        self.times: list[float] = []

    def step(self, i: int) -> None:
        from fltp.model.losses import hivt_loss
        from fltp.model.precision import autocast

        torch.set_rng_state(self.rng)
        batch = self.batches[i % len(self.batches)]
        t0 = time.perf_counter()
        with autocast("cpu", self.precision):
            pred = self.model(batch)
        loss = hivt_loss(pred, batch).total
        self.optimizer.zero_grad(set_to_none=True)
        loss.backward()
        self.optimizer.step()
        self.times.append(time.perf_counter() - t0)
        self.losses.append(float(loss.detach()))
        self.rng = torch.get_rng_state()

    def result(self, validation: list) -> dict:
        from fltp.fl.engine.local_update import evaluate

        metrics = evaluate(self.model, None, validation, self.args.batch_size, precision=self.precision)
        return {"last_losses_mean": statistics.mean(self.losses[-50:]), "first_loss": self.losses[0],
                "step_s": statistics.median(self.times), "val_min_fde": metrics["min_fde"],
                "val_min_ade": metrics["min_ade"]}


def train_both(args: argparse.Namespace) -> tuple[dict, dict]:
    """fp32 and bf16 trained step by step in turn: (fp32's result, bf16's)."""
    from fltp.model import collate, synthetic_scenes

    scenes = synthetic_scenes(args.batch_size * args.batches, seed=args.seed)
    batches = [collate(scenes[i * args.batch_size:(i + 1) * args.batch_size]) for i in range(args.batches)]
    runs = [Run("fp32", batches, args), Run("bf16", batches, args)]
    for i in range(args.steps):
        for run in runs:
            run.step(i)
    validation = synthetic_scenes(args.validation, seed=args.seed + 10_000)
    fp32, bf16 = (run.result(validation) for run in runs)
    return fp32, bf16


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--steps", type=int, default=300)
    p.add_argument("--batch-size", type=int, default=16)
    p.add_argument("--batches", type=int, default=16, help="distinct batches cycled through")
    p.add_argument("--embed-dim", type=int, default=64)
    p.add_argument("--lr", type=float, default=5e-4)
    p.add_argument("--validation", type=int, default=128)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", type=Path)
    args = p.parse_args(argv)
    from fltp.fl.experiments.run_dir import cpu_model
    from fltp.model.memory import CPU_MEMORY_ENV, apply_cpu_memory_settings
    from fltp.model.precision import cpu_flags

    apply_cpu_memory_settings()  # the fltp command's process settings, before any tensor exists
    torch.set_num_threads(args.threads)

    fp32, bf16 = train_both(args)
    result = {
        "cpu": cpu_model(), "cpu_bf16_flags": sorted(f for f in cpu_flags() if "bf16" in f), "threads": args.threads,
        "steps": args.steps, "batch_size": args.batch_size, "embed_dim": args.embed_dim, "torch": torch.__version__,
        "schedule": "alternating steps", "process_settings": dict(CPU_MEMORY_ENV), "fp32": fp32, "bf16": bf16,
        "relative_loss_gap": abs(bf16["last_losses_mean"] - fp32["last_losses_mean"]) / abs(fp32["last_losses_mean"]),
        "min_fde_ratio": bf16["val_min_fde"] / fp32["val_min_fde"],
        "speedup": fp32["step_s"] / bf16["step_s"],
    }
    publish(result, args.json, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
