"""Benchmark what HiVT learns on a SUMO fleet within a fixed CPU budget, against constant velocity.

A fixed recording (the shipped grid, 20 egos driving at any time, 600 s, a window every
second; a stable fifth of the egos held out for validation) is scored by the
constant-velocity baseline and trained on, with the recipe of ``fltp.fl.recipe``, by:

* ``centralised``: every training ego's scenes pooled, a round = E epochs over the pool;
* ``fltp``: FLTP, floor(f1 C) egos per round;
* ``local_only``: the first training ego alone ("Client 0 w/o FL") for as many rounds.

Every number is the validation set's target-agent metric of the final model. Targets:
centralised minFDE <= 0.6 x constant velocity's, FLTP <= 0.75 x.

Usage: ``python tools/bench_learning.py --json OUT.json [--recording DIR] [--out DIR]``
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import torch

METRICS = ("min_ade", "min_fde", "mr", "brier_min_fde")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--json", type=Path, required=True, help="where to write the results")
    p.add_argument("--recording", type=Path, help="reuse this recording instead of simulating one")
    p.add_argument("--out", type=Path, help="keep the recording and the run directories here")
    p.add_argument("--egos", type=int, default=20)
    p.add_argument("--duration", type=float, default=600.0)
    p.add_argument("--stride", type=float, default=1.0)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--central-rounds", type=int, default=6, help="centralised rounds (E epochs over the pool each)")
    p.add_argument("--central-epochs", type=int, default=1)
    p.add_argument("--rounds", type=int, default=60, help="FLTP and local-only rounds")
    p.add_argument("--epochs", type=int, default=4, help="FLTP and local-only local epochs E")
    p.add_argument("--f1", type=float, default=0.025, help="FLTP's client fraction (0.025: 2 of 80 egos per round)")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--runs", default="cv,centralised,fltp,local_only",
                   help="comma-separated subset of cv,centralised,fltp,local_only (cv is always scored)")
    args = p.parse_args(argv)
    torch.set_num_threads(args.threads)

    from fltp.cosim.fleet import record_fleet
    from fltp.cosim.schema import FleetConfig
    from fltp.fl.experiment import DataConfig, config_from_dict, run_experiment, sumo_recording
    from fltp.fl.recipe import FAST_TRAINING, SMALL_MODEL
    from fltp.fl.run_dir import cpu_model

    with tempfile.TemporaryDirectory() as tmp:
        out = args.out or Path(tmp)
        t0 = time.perf_counter()
        fleet = FleetConfig(scenario="grid", egos=args.egos, stride=args.stride, seed=args.seed)
        recording = args.recording or record_fleet(out / "recording", fleet, args.duration, progress=True)
        record_seconds = time.perf_counter() - t0
        data = {"source": "sumo", "dir": str(recording), "seed": args.seed, "validation_fraction": 0.2, "min_scenes": 4}
        clients, validation = sumo_recording(DataConfig(**data))
        fl_common = {**FAST_TRAINING, "seed": args.seed, "progress": True}
        runs = {
            "cv": ("constant_velocity", {"rounds": 1}),
            "centralised": ("centralised", {"rounds": args.central_rounds, "epochs": args.central_epochs}),
            "fltp": ("", {"strategy": "fltp", "rounds": args.rounds, "epochs": args.epochs, "f1": args.f1}),
            "local_only": ("local_only", {"rounds": args.rounds, "epochs": args.epochs}),
        }
        wanted = {"cv", *args.runs.split(",")}
        unknown = wanted - set(runs)
        if unknown:
            p.error(f"--runs: unknown {', '.join(sorted(unknown))} (choose from {', '.join(runs)})")
        results: dict[str, object] = {}
        for key, (baseline, fl) in runs.items():
            if key not in wanted:
                continue
            config = config_from_dict({"name": key, "baseline": baseline, "data": data, "model": dict(SMALL_MODEL),
                                       "fl": {**fl_common, **fl, "eval_every": fl["rounds"]}}, where="bench_learning")
            t = time.perf_counter()
            result = run_experiment(config, out / "runs" / key, clients=clients, validation=validation)
            results[f"{key}_seconds"] = time.perf_counter() - t
            for m in METRICS:
                results[f"{key}_{m}"] = result.final_metrics.get(m)
            print(f"{key}: minFDE {results[f'{key}_min_fde']:.3f} m in {results[f'{key}_seconds']:.0f} s", flush=True)
    cv = results["cv_min_fde"]
    summary = {
        **results,
        **{f"{k}_over_cv_min_fde": results[f"{k}_min_fde"] / cv for k in ("centralised", "fltp", "local_only")
           if f"{k}_min_fde" in results},
        "target_centralised_over_cv": 0.6,
        "target_fltp_over_cv": 0.75,
        "record_seconds": record_seconds,
        "total_seconds": time.perf_counter() - t0,
        "training_egos": len(clients),
        "training_scenes": sum(c.num_scenes for c in clients),
        "validation_scenes": len(validation),
        "recording": {"scenario": "grid", "egos": args.egos, "duration": args.duration, "stride": args.stride,
                      "seed": args.seed, "reused": bool(args.recording)},
        "fl": {"rounds": args.rounds, "epochs": args.epochs, "f1": args.f1, "central_rounds": args.central_rounds,
               "central_epochs": args.central_epochs, **FAST_TRAINING},
        "model": SMALL_MODEL,
        "cpu": cpu_model(),
        "torch_threads": torch.get_num_threads(),
        "torch": torch.__version__,
    }
    for key, target in (("centralised", 0.6), ("fltp", 0.75)):
        if f"{key}_over_cv_min_fde" in summary:
            summary[f"{key}_target_met"] = summary[f"{key}_over_cv_min_fde"] <= target
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(summary, indent=2) + "\n")
    print(json.dumps(summary, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
