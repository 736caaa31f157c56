"""``fltp train``, ``fltp run``, ``fltp evaluate`` and ``fltp report``."""

from __future__ import annotations

import argparse
import json
import logging
from pathlib import Path

from fltp.model.precision import PRECISIONS

from ..experiments.tracking import add_tracking_args, tracking_table

log = logging.getLogger(__name__)

_RAW = argparse.RawDescriptionHelpFormatter


def _add_config_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("config", nargs="?", help="TOML config (tables [data], [model], [fl], [cosim]); omit for defaults")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a config value, e.g. --set fl.rounds=5 --set model.embed_dim=32 (repeatable)")
    p.add_argument("--out", help="run directory (default runs/<name or strategy>)")
    p.add_argument("--resume", metavar="RUN_DIR", help="continue the run in RUN_DIR with its own config.toml")
    p.add_argument("--device", help="torch device (cpu, cuda, cuda:1); same as --set fl.device=...")
    p.add_argument("--precision", choices=PRECISIONS,
                   help="fp32, bf16 (CPUs with AMX/AVX512-BF16, CUDA), fp16 (CUDA) or auto; same as --set model.precision=...")
    add_tracking_args(p)


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "train", help="a federated run from a TOML config", formatter_class=_RAW,
        description="Train HiVT federatedly (FLTP, ALFLTP, baselines) on recorded SUMO fleets, Argoverse "
        "partitions or generated scenes; writes config.toml, manifest.json, rounds.csv, checkpoints/.",
        epilog="examples:\n  fltp train my.toml --out runs/alfltp\n"
        "  fltp train --set data.source=\"sumo\" --set data.dir=\"runs/sim\" --set fl.strategy=\"alfltp\" "
        "--set fl.rounds=10 --out runs/a\n  fltp train --resume runs/a",
    )
    _add_config_args(p)
    p.set_defaults(func=_train)

    p = subparsers.add_parser(
        "run", help="SUMO and federated training interleaved (online: data grows between rounds)",
        formatter_class=_RAW,
        description="Simulate a SUMO scenario while training: before each round the simulation advances "
        "[cosim] advance seconds, every ego's dataset grows, egos that left drop out and new ones join.",
        epilog="example:\n  fltp run online.toml --out runs/online\n"
        "  fltp run --set cosim.scenario=\"grid\" --set cosim.egos=12 --set fl.rounds=5 --out runs/online",
    )
    _add_config_args(p)
    p.set_defaults(func=_run_online)

    p = subparsers.add_parser(
        "evaluate", help="metrics of a run's (or checkpoint's) model on a dataset", formatter_class=_RAW,
        description="Evaluate the final global model of RUN_DIR (or a model checkpoint) on scenes: a "
        "SUMO recording, a scene shard or shard folder, or generated scenes.",
        epilog="examples:\n  fltp evaluate runs/a --data runs/sim\n  fltp evaluate runs/a --data synthetic:64",
    )
    p.add_argument("target", metavar="RUN_DIR|CKPT")
    p.add_argument("--data", required=True, help="recording folder, shard file/folder, or synthetic:N")
    p.add_argument("--device", default="cpu")
    p.add_argument("--batch-size", type=int, default=32)
    p.add_argument("--precision", choices=PRECISIONS, default="fp32", help="of the forward passes (default fp32)")
    p.add_argument("--json", dest="json_out", help="also write the metrics to this JSON file")
    p.add_argument("--plot", type=int, default=0, metavar="K", help="also draw K scenes with their predictions")
    p.set_defaults(func=_evaluate)

    p = subparsers.add_parser(
        "report", help="tables and plots comparing run directories", formatter_class=_RAW,
        description="Round-wise curves (L_reg, minADE, minFDE, MR, NLL) per label with bands over seeds, "
        "selection heatmaps, a table at chosen rounds beside the paper's numbers, report.md.",
        epilog="example:\n  fltp report runs/fltp runs/alfltp-au runs/alfltp-nll --out runs/report --rounds 50 150 250",
    )
    p.add_argument("runs", nargs="+", metavar="RUN_DIR")
    p.add_argument("--out", required=True)
    p.add_argument("--rounds", type=int, nargs="*", help="rounds for the table (default: the last evaluated)")
    p.set_defaults(func=_report)


def _resolve(args: argparse.Namespace):
    from ..experiments.experiment import load_config

    overrides = list(args.overrides) + [f"tracking.{k}={json.dumps(v)}" for k, v in tracking_table(args).items()]
    if args.resume:
        run_dir = Path(args.resume)
        if not (run_dir / "config.toml").is_file():
            raise FileNotFoundError(f"{run_dir}: no config.toml; is this a run directory?")
        extra = ([f'fl.device="{args.device}"'] if args.device else []) + (
            [f'model.precision="{args.precision}"'] if args.precision else [])  # a changed precision is refused
        config = load_config(run_dir / "config.toml", overrides + extra)
        return config, run_dir
    if args.device:
        overrides.append(f'fl.device="{args.device}"')
    if args.precision:
        overrides.append(f'model.precision="{args.precision}"')
    if getattr(args, "quiet", False):
        overrides.append("fl.progress=false")
    config = load_config(args.config, overrides)
    out = Path(args.out or f"runs/{config.name or config.fl.strategy}")
    return config, out


def _summary(result) -> None:
    final = result.final_metrics
    initial = result.initial_metrics
    shown = ", ".join(f"{k} {initial.get(k, float('nan')):.3f} -> {final[k]:.3f}" for k in ("min_ade", "min_fde", "mr", "nll") if k in final)
    print(f"{result.run_dir}: {result.rounds} rounds" + (f"; {shown}" if shown else ""))


def _train(args: argparse.Namespace) -> int:
    from ..engine.config import resolve_device
    from ..experiments.experiment import run_experiment

    config, out = _resolve(args)
    resolve_device(config.fl.device)
    _summary(run_experiment(config, out, resume=bool(args.resume)))
    return 0


def _run_online(args: argparse.Namespace) -> int:
    from ..engine.config import resolve_device
    from ..experiments.online import run_online
    from ..experiments.replay import run_replay

    config, out = _resolve(args)
    resolve_device(config.fl.device)
    run = run_replay if config.data.source == "sumo-replay" else run_online
    _summary(run(config, out, resume=bool(args.resume)))
    return 0


def _evaluate(args: argparse.Namespace) -> int:
    from ..experiments.evaluate import evaluate_target

    metrics = evaluate_target(args.target, args.data, device=args.device, batch_size=args.batch_size, plots=args.plot,
                              precision=args.precision)
    print(json.dumps(metrics, indent=1))
    if args.json_out:
        from fltp.model import atomic_write_text

        atomic_write_text(args.json_out, json.dumps(metrics, indent=1))
    return 0


def _report(args: argparse.Namespace) -> int:
    from ..experiments.run_report import check_report_dir, write_report

    check_report_dir(args.out)
    path = write_report(args.runs, args.out, rounds=args.rounds)
    print(f"report written to {path}")
    return 0
