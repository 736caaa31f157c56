"""``fltp scenarios list`` and ``fltp scenarios generate KIND --seed S --out DIR``."""

from __future__ import annotations

import argparse

from .generate import KINDS, generate
from .registry import list_scenarios


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "scenarios",
        help="list the shipped SUMO scenarios or generate a new one",
        description="Shipped SUMO scenarios and the scenario generator.",
    )
    sub = p.add_subparsers(dest="scenarios_command", metavar="ACTION")
    ls = sub.add_parser("list", help="list the shipped scenarios", description="List the shipped scenarios.")
    ls.set_defaults(func=_list)
    gen = sub.add_parser(
        "generate",
        help="generate a scenario folder with netgenerate/netconvert, randomTrips.py and duarouter",
        description="Generate a scenario (network, time-varying demand, .sumocfg, scenario.toml) "
        "deterministically from a seed.",
        epilog="example: fltp scenarios generate grid --seed 3 --out scenarios/grid3",
    )
    gen.add_argument("kind", choices=KINDS, help="network kind")
    gen.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    gen.add_argument("--out", required=True, help="folder to write the scenario into")
    gen.add_argument("--duration", type=float, default=600.0, help="simulated seconds of demand (default 600)")
    gen.add_argument("--demand", type=float, default=1.0, help="scale of every demand phase (default 1)")
    gen.add_argument("--size", type=int, default=None, help="grid junctions per side, town iterations or highway ramps")
    gen.add_argument("--name", default=None, help="file stem and scenario name (default: the kind)")
    gen.set_defaults(func=_generate)
    p.set_defaults(func=lambda args: (p.print_help(), 0)[1])


def _list(args: argparse.Namespace) -> int:
    for s in list_scenarios():
        print(f"{s.name:10s} {s.label:5s} {s.sumocfg.name:20s} {s.description}")
    return 0


def _generate(args: argparse.Namespace) -> int:
    s = generate(args.kind, args.seed, args.out, duration=args.duration, demand=args.demand, size=args.size, name=args.name)
    print(f"wrote scenario {s.name!r} (label {s.label}) to {s.folder}: {s.sumocfg.name}")
    return 0
