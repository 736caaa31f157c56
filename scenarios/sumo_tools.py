"""Where the SUMO programs and tools of the ``eclipse-sumo`` package are, and running them.

``import libsumo`` may point ``SUMO_HOME`` at a data-only folder, so nothing here trusts that
variable: the binaries come from the ``sumo`` package itself (``sumo.SUMO_HOME``).
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path


class SumoToolError(RuntimeError):
    """A SUMO program is missing or failed; the message names it and shows its output."""


def sumo_home() -> Path:
    """The ``eclipse-sumo`` package's SUMO installation (binaries, tools, data)."""
    try:
        import sumo  # the eclipse-sumo wheel
    except ImportError as exc:  # pragma: no cover
        raise SumoToolError("the 'eclipse-sumo' package is not installed: pip install eclipse-sumo") from exc
    home = getattr(sumo, "SUMO_HOME", None)
    if not home or not (Path(home) / "bin").is_dir():
        raise SumoToolError("the installed 'sumo' package is not eclipse-sumo (no SUMO_HOME/bin); reinstall eclipse-sumo")
    return Path(home)


def binary(name: str) -> Path:
    """Path of a SUMO program such as ``netgenerate`` or ``duarouter``."""
    for candidate in (sumo_home() / "bin" / name, sumo_home() / "bin" / f"{name}.exe"):
        if candidate.is_file():
            return candidate
    raise SumoToolError(f"SUMO program {name!r} not found in {sumo_home() / 'bin'}; reinstall eclipse-sumo")


def tool(relpath: str) -> Path:
    """Path of a SUMO Python tool such as ``randomTrips.py``."""
    path = sumo_home() / "tools" / relpath
    if not path.is_file():
        raise SumoToolError(f"SUMO tool {relpath!r} not found in {sumo_home() / 'tools'}; reinstall eclipse-sumo")
    return path


def run(args: Sequence[str | os.PathLike[str]], cwd: str | os.PathLike[str] | None = None) -> str:
    """Run a SUMO program or tool (``.py`` files run under this Python); return its output."""
    argv = [str(a) for a in args]
    if argv[0].endswith(".py"):
        argv = [sys.executable, *argv]
    env = dict(os.environ, SUMO_HOME=str(sumo_home()))
    proc = subprocess.run(argv, cwd=cwd, env=env, capture_output=True, text=True)
    if proc.returncode != 0:
        name = Path(argv[1] if argv[0] == sys.executable else argv[0]).name
        out = (proc.stdout + proc.stderr).strip()[-2000:]
        raise SumoToolError(f"{name} failed (exit {proc.returncode}):\n{out}")
    return proc.stdout + proc.stderr


_HEADER = re.compile(r"<!--.*?-->\s*", re.DOTALL)


def strip_header(path: str | os.PathLike[str]) -> None:
    """Drop the comment blocks SUMO writes (they hold the date and absolute paths), so a
    generated file depends on its inputs and seed only."""
    p = Path(path)
    text = p.read_text()
    p.write_text(_HEADER.sub("", text))
