"""The ``fltp`` command line.

Each package contributes its subcommands through a ``register(subparsers)`` function in its
own ``cli`` module; this module only assembles them, so packages stay independent.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import sys
from importlib.metadata import PackageNotFoundError, version
from typing import Sequence

from ..model.memory import apply_cpu_memory_settings

# modules whose ``register(subparsers)`` adds subcommands; missing ones are skipped
_COMMAND_MODULES = (
    "fltp.cosim.cli",
    "fltp.scenarios.cli",
    "fltp.fl.train_cli",
    "fltp.fl.data.cli",
    "fltp.model.cli",
    "fltp.fl.demo",
)


def _version() -> str:
    try:
        return version("fltp")
    except PackageNotFoundError:
        return "unknown"


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="fltp",
        description="Federated trajectory prediction for connected autonomous vehicles: "
        "HiVT trained with FLTP/ALFLTP on SUMO fleets or Argoverse v1.1.",
        epilog="Run 'fltp COMMAND --help' for a command's options and examples.",
    )
    parser.add_argument("--version", action="version", version=f"fltp {_version()}")
    parser.add_argument("--log-level", default="INFO", choices=["DEBUG", "INFO", "WARNING", "ERROR"])
    parser.add_argument("--quiet", action="store_true", help="no progress bars, warnings and errors only")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in _COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name and name.startswith(exc.name):
                continue
            raise
        module.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    apply_cpu_memory_settings()  # before any tensor exists: torch reads it at its first allocation
    parser = build_parser()
    args = parser.parse_args(argv)
    level = logging.WARNING if args.quiet else getattr(logging, args.log_level)
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s")
    if not getattr(args, "func", None):
        parser.print_help()
        return 0
    try:
        return int(args.func(args) or 0)
    except (ValueError, FileNotFoundError, RuntimeError) as exc:
        # Library errors carry the file, the field and the fix; show them without a traceback.
        if args.log_level == "DEBUG":
            raise
        print(f"fltp: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
