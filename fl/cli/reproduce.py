"""``fltp argoverse reproduce``: the paper's experiments, one or all, and their report."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..experiments import reproduce
from ..experiments.reproduce import PAPER_EXPERIMENTS, PAPER_FIGURES, REPORT_ROUNDS, run_paper


def register(subparsers: argparse._SubParsersAction) -> None:
    """Adds ``reproduce`` under ``fltp argoverse``."""
    p = subparsers.add_parser(
        "reproduce", help="run the paper's experiments (one, or all) and report them",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description=reproduce.__doc__,
        epilog="examples:\n  fltp argoverse reproduce --experiment fltp --cache cache/train "
        "--partition cache/train/partition-city.json --val-cache cache/val --out runs/paper --device cuda\n"
        "  fltp argoverse reproduce --experiment all ... --estimate-only",
    )
    p.add_argument("--experiment", default="all", help=f"one of {', '.join(PAPER_EXPERIMENTS)}, or all")
    p.add_argument("--cache", required=True, help="prepared training cache ('fltp argoverse prepare --split train')")
    p.add_argument("--partition", required=True, help="partition manifest ('fltp argoverse partition --scheme city')")
    p.add_argument("--val-cache", required=True, help="prepared validation cache ('fltp argoverse prepare --split val')")
    p.add_argument("--out", required=True, help="folder of the run directories and the report")
    p.add_argument("--device", default="cuda" if _cuda() else "cpu", help="torch device (default: cuda when present)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a config value, e.g. --set fl.rounds=10")
    p.add_argument("--estimate-only", action="store_true", help="print the compute estimates and stop")
    p.set_defaults(func=_reproduce)


def _cuda() -> bool:
    import torch

    return torch.cuda.is_available()


def _reproduce(args: argparse.Namespace) -> int:
    from ..engine.config import resolve_device
    from ..experiments.run_report import write_report

    resolve_device(args.device)
    keys = list(PAPER_EXPERIMENTS) if args.experiment == "all" else [args.experiment]
    out = Path(args.out)
    run_paper(keys, out, args.partition, args.cache, args.val_cache, args.device, args.overrides,
                         args.seed, args.estimate_only)
    if not args.estimate_only:
        # every finished paper run under --out, so that one-experiment invocations add up
        done = [out / key for key in PAPER_EXPERIMENTS if (out / key / "rounds.csv").exists()]
        path = write_report(done, out, rounds=list(REPORT_ROUNDS), title="The paper's Argoverse experiments",
                            figures=PAPER_FIGURES)
        print(f"report: {path}")
    return 0

