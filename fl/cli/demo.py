"""``fltp demo --out DIR``: the main job end to end (:mod:`fltp.fl.experiments.demo`)."""

from __future__ import annotations

import argparse

from ..experiments import demo
from ..experiments.demo import DEMO_DEFAULTS, run_demo
from ..experiments.tracking import add_tracking_args, tracking_table


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "demo", help="the main job: a SUMO fleet, four strategies, a report (minutes on a CPU)",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description=demo.__doc__,
        epilog="examples:\n  fltp demo --out runs/demo\n  fltp demo --out runs/demo --scenario town --egos 16 --rounds 10\n"
               "  fltp demo --out runs/demo-scratch --from-scratch",
    )
    p.add_argument("--out", required=True, help="folder for the recording, the runs and the report")
    p.add_argument("--scenario", default=DEMO_DEFAULTS["scenario"], help="shipped scenario (default grid)")
    p.add_argument("--egos", type=int, default=DEMO_DEFAULTS["egos"], help="egos driving at any time (default 20)")
    p.add_argument("--duration", type=float, default=DEMO_DEFAULTS["duration"], help="simulated seconds (default 300)")
    p.add_argument("--rounds", type=int, default=DEMO_DEFAULTS["rounds"], help="federated rounds (default 6)")
    p.add_argument("--seed", type=int, default=DEMO_DEFAULTS["seed"])
    p.add_argument("--from-scratch", action="store_true",
                   help="no pretraining: every label trains from a fresh model (the paper's regime)")
    p.add_argument("--device", default="cpu")
    p.add_argument("--workers", type=int, default=None,
                   help="runs trained at once, each with cores / workers torch threads (default: 2 on a CPU "
                        "with 2 or more cores, else 1)")
    add_tracking_args(p)
    p.set_defaults(func=_demo)


def _demo(args: argparse.Namespace) -> int:
    from ..engine.config import resolve_device

    resolve_device(args.device)
    path = run_demo(args.out, args.scenario, args.egos, args.duration, args.rounds, args.seed, args.device,
                    progress=not getattr(args, "quiet", False), workers=args.workers, from_scratch=args.from_scratch,
                    tracking=tracking_table(args))
    print(f"demo report: {path}")
    return 0
