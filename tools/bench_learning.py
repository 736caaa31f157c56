"""Benchmark what HiVT learns on a SUMO fleet within a fixed CPU budget, against constant velocity.

A fixed recording (the shipped grid, 20 egos driving at any time, 600 s, a window every
second; a stable fifth of the egos held out for validation) is scored by the
constant-velocity baseline and trained on, with the recipe of ``fltp.fl.experiments.recipe`` (its
``CENTRALISED_MODEL`` for the centralised run), by:

* ``centralised``: every training ego's scenes pooled, a round = E epochs over the pool;
* ``fltp``: FLTP, floor(f1 C) egos per round;
* ``local_only``: the first training ego alone ("Client 0 w/o FL") for as many rounds.

With ``--init``, the pretrained regime too: a second recording of the grid (seed
``--record-seed`` + 1000, no drift schedule) trains the centralised recipe model of each
seed (``pretrain``), and FLTP adapts it on the first recording for ``--init-rounds`` rounds
at the recipe's adaptation rates and model, without dropout (``fltp_init``), beside the from-scratch figures.

Every number is the validation set's target-agent metric of the final model. Each trained
run repeats for every seed of ``--seeds`` (the initial model, the shuffling, the dropout
masks and FLTP's draws; the recording stays the same): a single seed moves minFDE by up to a
third, so ``{run}_min_fde`` is the median over the seeds, with the seeds' values and range
beside it. The runs go ``--workers`` at a time, in processes sharing the cores; with
``--out``, a run already finished there (same config) is read back rather than run again, so
an interrupted bench continues. Targets, on the medians: centralised minFDE <= 0.6 x constant
velocity's, FLTP <= 0.75 x.

Usage: ``python tools/bench_learning.py --json OUT.json [--seeds 0,1,2] [--init] [--recording DIR] [--out DIR]``
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

from results import publish

METRICS = ("min_ade", "min_fde", "mr", "brier_min_fde")
TARGETS = {"centralised": 0.6, "fltp": 0.75}


def data_config(recording: Path, validation_fraction: float = 0.2) -> dict[str, Any]:
    return {"source": "sumo", "dir": str(recording), "seed": 0, "validation_fraction": validation_fraction,
            "min_scenes": 4}


def train(task: dict[str, Any]) -> dict[str, Any]:
    """One (run, seed) in a worker: the run's final validation metrics and its seconds (its
    rounds' own seconds, which a run read back from ``--out`` keeps)."""
    from fltp.fl.experiments.baselines import FIXED_BASELINES
    from fltp.fl.experiments.experiment import (
        DataConfig,
        config_from_dict,
        run_experiment,
        sumo_recording,
    )
    from fltp.fl.experiments.run_dir import read_rounds

    out = Path(task["out"])
    if task["config"]["baseline"] in FIXED_BASELINES and (out / "rounds.csv").is_file():  # scored before: read back
        row = read_rounds(out).iloc[0]
        return {"key": task["key"], "seed": task["seed"], "seconds": 0.0, **{m: float(row[f"val_{m}"]) for m in METRICS}}
    clients, validation = sumo_recording(DataConfig(**task["config"]["data"]))
    config = config_from_dict(task["config"], where="bench_learning")
    t = time.perf_counter()
    result = run_experiment(config, out, resume=(out / "rounds.csv").is_file(), clients=clients, validation=validation)
    if not validation:  # a pretraining run: nothing held out to score
        return {"key": task["key"], "seed": task["seed"], "seconds": time.perf_counter() - t, **dict.fromkeys(METRICS)}
    round_seconds = [r["seconds"] for r in result.history if r.get("round", 0) > 0 and math.isfinite(r.get("seconds", math.nan))]
    seconds = sum(round_seconds) if round_seconds else time.perf_counter() - t
    metrics = {m: result.final_metrics.get(m) for m in METRICS}
    print(f"{task['key']} seed {task['seed']}: minFDE {metrics['min_fde']:.3f} m in {seconds:.0f} s", flush=True)
    return {"key": task["key"], "seed": task["seed"], "seconds": seconds, **metrics,
            "start_min_fde": result.initial_metrics.get("min_fde")}


def run_plans(args: argparse.Namespace) -> dict[str, tuple[str, dict[str, Any]]]:
    """run key -> (baseline, [fl] fields)."""
    from fltp.fl.experiments.recipe import ADAPTATION

    return {
        "cv": ("constant_velocity", {"rounds": 1}),
        "centralised": ("centralised", {"rounds": args.central_rounds, "epochs": args.central_epochs}),
        "fltp": ("", {"strategy": "fltp", "rounds": args.rounds, "epochs": args.epochs, "f1": args.f1}),
        "local_only": ("local_only", {"rounds": args.rounds, "epochs": args.epochs}),
        "pretrain": ("centralised", {"rounds": args.central_rounds, "epochs": args.central_epochs}),
        "fltp_init": ("", {**ADAPTATION, "strategy": "fltp", "rounds": args.init_rounds, "epochs": args.epochs,
                           "f1": args.f1}),
    }


def summarise(results: list[dict[str, Any]], key: str) -> dict[str, Any]:
    """Median, per-seed values and range of one run's metrics."""
    mine = sorted((r for r in results if r["key"] == key), key=lambda r: r["seed"])
    out: dict[str, Any] = {f"{key}_seconds": sum(r["seconds"] for r in mine)}
    for m in METRICS:
        values = [r[m] for r in mine]
        out[f"{key}_{m}"] = statistics.median(values)
        if key != "cv":
            out[f"{key}_{m}_by_seed"] = values
            out[f"{key}_{m}_range"] = [min(values), max(values)]
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--json", type=Path, required=True, help="where to write the results")
    p.add_argument("--recording", type=Path, help="reuse this recording instead of simulating one")
    p.add_argument("--out", type=Path, help="keep the recording and the run directories here")
    p.add_argument("--egos", type=int, default=20)
    p.add_argument("--duration", type=float, default=600.0)
    p.add_argument("--stride", type=float, default=1.0)
    p.add_argument("--record-seed", type=int, default=0, help="the recording's seed")
    p.add_argument("--seeds", default="0,1,2", help="comma-separated training seeds; medians over them are reported")
    p.add_argument("--init", action="store_true",
                   help="also pretrain centrally on a second recording and adapt it with FLTP (fltp_init)")
    p.add_argument("--init-rounds", type=int, default=20, help="FLTP rounds from the pretrained start")
    p.add_argument("--central-rounds", type=int, default=8, help="centralised rounds (E epochs over the pool each)")
    p.add_argument("--central-epochs", type=int, default=1)
    p.add_argument("--rounds", type=int, default=60, help="FLTP and local-only rounds")
    p.add_argument("--epochs", type=int, default=4, help="FLTP and local-only local epochs E")
    p.add_argument("--f1", type=float, default=0.025, help="FLTP's client fraction (0.025: 2 of 80 egos per round)")
    p.add_argument("--workers", type=int, default=3,
                   help="runs at once, each with max(1, cores // workers) torch threads (default 3: a seed's three "
                        "trained runs share the cores, which one thread each cannot split evenly over two)")
    p.add_argument("--runs", default="cv,centralised,fltp,local_only",
                   help="comma-separated subset of cv,centralised,fltp,local_only (cv is always scored)")
    args = p.parse_args(argv)
    plans = run_plans(args)
    wanted = {"cv", *args.runs.split(","), *(("pretrain", "fltp_init") if args.init else ())}
    unknown = wanted - set(plans)
    if unknown:
        p.error(f"--runs: unknown {', '.join(sorted(unknown))} (choose from cv,centralised,fltp,local_only)")
    try:
        seeds = sorted({int(s) for s in args.seeds.split(",")})
    except ValueError:
        p.error(f"--seeds {args.seeds!r}: give whole numbers separated by commas, e.g. 0,1,2")

    from fltp.cosim.fleet import record_fleet
    from fltp.cosim.schema import FleetConfig
    from fltp.fl.experiments.executors import make_executor
    from fltp.fl.experiments.recipe import (
        ADAPTED_MODEL,
        CENTRALISED_MODEL,
        FAST_TRAINING,
        SMALL_MODEL,
    )
    from fltp.fl.experiments.run_dir import package_versions

    with tempfile.TemporaryDirectory() as tmp:
        out = args.out or Path(tmp)
        t0 = time.perf_counter()
        fleet = FleetConfig(scenario="grid", egos=args.egos, stride=args.stride, seed=args.record_seed)
        recording = args.recording or record_fleet(out / "recording", fleet, args.duration, progress=True)
        pretraining = None
        if args.init:
            pretraining = record_fleet(out / "pretrain-recording", replace(fleet, seed=args.record_seed + 1000,
                                                                           schedule_strength=0.0),
                                       args.duration, progress=True)
        record_seconds = time.perf_counter() - t0
        data = data_config(recording)

        def task(key: str, seed: int) -> dict[str, Any]:
            baseline, fl = plans[key]
            model = (CENTRALISED_MODEL if key in ("centralised", "pretrain")
                     else ADAPTED_MODEL if key == "fltp_init" else SMALL_MODEL)
            init = {"init": str(out / "runs" / f"pretrain_s{seed}")} if key == "fltp_init" else {}
            config = {"name": key, "baseline": baseline, "model": dict(model),
                      "data": data_config(pretraining, 0.0) if key == "pretrain" else data,
                      "fl": {**FAST_TRAINING, "seed": seed, "progress": False, **fl, **init, "eval_every": fl["rounds"]}}
            return {"key": key, "seed": seed, "config": config, "out": str(out / "runs" / f"{key}_s{seed}")}

        first = [task(k, s) for k in plans if k in wanted and k != "fltp_init" for s in (seeds if k != "cv" else seeds[:1])]
        first.sort(key=lambda t: t["key"] == "cv")  # the long runs first, the trivial one last
        executor = make_executor("local", args.workers)
        t1 = time.perf_counter()
        results = list(executor.map(train, first))
        if args.init:  # from the pretrained models, once they exist
            results += list(executor.map(train, [task("fltp_init", s) for s in seeds]))
        train_wall = time.perf_counter() - t1
        training_egos, validation_scenes, training_scenes = describe(data)
    summary: dict[str, Any] = {}
    for key in plans:
        if key == "pretrain" and key in wanted:  # scored only through fltp_init's start
            summary["pretrain_seconds"] = sum(r["seconds"] for r in results if r["key"] == key)
        elif key in wanted:
            summary.update(summarise(results, key))
    if "fltp_init" in wanted:  # the pretrained model before adaptation, on the same validation egos
        starts = [r["start_min_fde"] for r in results if r["key"] == "fltp_init"]
        summary["pretrained_min_fde"] = statistics.median(starts)
        summary["pretrained_min_fde_range"] = [min(starts), max(starts)]
    cv = summary["cv_min_fde"]
    for key in ("centralised", "fltp", "local_only", "fltp_init", "pretrained"):
        if f"{key}_min_fde" in summary:
            summary[f"{key}_over_cv_min_fde"] = summary[f"{key}_min_fde"] / cv
            summary[f"{key}_over_cv_min_fde_range"] = [v / cv for v in summary[f"{key}_min_fde_range"]]
    for key, target in TARGETS.items():
        summary[f"target_{key}_over_cv"] = target
        if key in wanted:
            summary[f"{key}_target_met"] = summary[f"{key}_over_cv_min_fde"] <= target
    summary.update({
        "seeds": seeds,
        "workers": args.workers,
        "record_seconds": record_seconds,
        "train_wall_seconds": train_wall,
        # the budget of one seed's bench: its share of the runs' wall time, plus the recording
        "seconds_per_seed": record_seconds + train_wall / len(seeds),
        "total_seconds": time.perf_counter() - t0,
        "training_egos": training_egos,
        "training_scenes": training_scenes,
        "validation_scenes": validation_scenes,
        "recording": {"scenario": "grid", "egos": args.egos, "duration": args.duration, "stride": args.stride,
                      "seed": args.record_seed, "reused": bool(args.recording)},
        "fl": {"rounds": args.rounds, "epochs": args.epochs, "f1": args.f1, "central_rounds": args.central_rounds,
               "central_epochs": args.central_epochs, **FAST_TRAINING},
        "init": {"rounds": args.init_rounds, **plans["fltp_init"][1]} if args.init else None,
        "model": SMALL_MODEL,
        "centralised_model": CENTRALISED_MODEL,
        "adapted_model": ADAPTED_MODEL,
        "cores": os.cpu_count(),
        "torch_threads_per_run": max(1, (os.cpu_count() or 1) // max(1, args.workers)),
        **package_versions(),  # python, platform, cpu, torch and the other packages, git revision
    })
    publish(summary, args.json)
    return 0


def describe(data: dict[str, Any]) -> tuple[int, int, int]:
    """(training egos, validation scenes, training scenes) of the recording."""
    from fltp.fl.experiments.experiment import DataConfig, sumo_recording

    clients, validation = sumo_recording(DataConfig(**data))
    return len(clients), len(validation), sum(c.num_scenes for c in clients)


if __name__ == "__main__":
    sys.exit(main())
