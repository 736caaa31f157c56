"""The ``fltp`` command line.

Each package contributes its subcommands through a ``register(subparsers)`` function in its
own ``cli`` module; this module only assembles them, so packages stay independent.
"""

from __future__ import annotations

import argparse
import errno
import importlib
import logging
import pickle
import sys
import traceback
import zipfile
from importlib.metadata import PackageNotFoundError, version
from typing import Sequence

from fltp.model.errors import FltpError
from fltp.model.memory import apply_cpu_memory_settings

# modules whose ``register(subparsers)`` adds subcommands; missing ones are skipped
_COMMAND_MODULES = (
    "fltp.cosim.cli",
    "fltp.scenarios.cli",
    "fltp.fl.cli.train",
    "fltp.fl.cli.data",
    "fltp.model.cli",
    "fltp.fl.cli.demo",
    "fltp.fl.cli.study",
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
        "HiVT trained with FLTP/ALFLTP on SUMO fleets, Argoverse v1.1 or Argoverse 2.",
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
    except _expected_errors() as exc:
        # Expected failures carry the file, the field and the fix; the traceback only on request.
        if args.log_level == "DEBUG":
            traceback.print_exc()
        out = getattr(args, "out", None) or getattr(args, "resume", None)
        print(f"fltp: error: {describe_error(exc, out, resumable=args.command == 'run')}", file=sys.stderr)
        return 2


def _sumo_errors() -> tuple[type[BaseException], ...]:
    """libsumo's and traci's exception types, where they are installed."""
    found: list[type[BaseException]] = []
    for module, names in (("libsumo", ("TraCIException", "FatalTraCIError")), ("traci.exceptions", ("TraCIException", "FatalTraCIError"))):
        try:
            mod = importlib.import_module(module)
        except ImportError:
            continue
        found += [getattr(mod, n) for n in names if isinstance(getattr(mod, n, None), type)]
    return tuple(found)


def _expected_errors() -> tuple[type[BaseException], ...]:
    return (FltpError, ValueError, RuntimeError, OSError, EOFError, zipfile.BadZipFile, pickle.UnpicklingError,
            *_sumo_errors())


#: what to do about an OSError, by errno
_OS_HINTS = {
    errno.ENOSPC: "the disk is full: free space or choose a folder on another disk",
    errno.EDQUOT: "the disk quota is used up: free space or choose another folder",
    errno.EACCES: "check the permissions, or choose a folder you can write to",
    errno.EPERM: "check the permissions, or choose a folder you can write to",
    errno.EROFS: "the file system is read-only: choose a writable folder",
    errno.EFBIG: "the file exceeds the size limit (ulimit -f): raise it or write less",
    errno.ENOENT: "check the path",
    errno.ENOTDIR: "a part of the path is a file, not a folder: check the path",
    errno.EISDIR: "the path is a folder, not a file: check the path",
}


def describe_error(exc: BaseException, out: str | None = None, resumable: bool = False) -> str:
    """One line: what failed, which file, what to do (``out``: the command's output folder;
    ``resumable``: whether ``--resume`` continues it)."""
    if isinstance(exc, OSError) and exc.errno is not None:
        where = exc.filename if exc.filename is not None else "a file"
        hint = _OS_HINTS.get(exc.errno, "check the file and the folder")
        target = f" -> {exc.filename2}" if exc.filename2 else ""
        return f"{where}{target}: {exc.strerror or exc}; {hint}"
    if isinstance(exc, _sumo_errors()):
        kept = f"; the files written so far under {out} stay readable" if out else ""
        resume = f" and continue with --resume {out}" if out and resumable else ""
        return f"SUMO failed: {exc}{kept}; fix the scenario (routes, network){resume}"
    if isinstance(exc, (zipfile.BadZipFile, EOFError, pickle.UnpicklingError)):
        return f"a file is truncated or not in fltp's format ({type(exc).__name__}: {exc}); re-create it"
    return str(exc).strip() or type(exc).__name__


if __name__ == "__main__":
    sys.exit(main())
