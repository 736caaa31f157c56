"""The one owner of the libsumo handle: the command, the seed, starting, stepping, closing.

All SUMO calls of a fleet go through :attr:`SumoDriver.sumo` (the ``libsumo`` module).
libsumo holds one simulation per process, so a second driver in the same process is refused;
run parallel scenarios in separate processes.
"""

from __future__ import annotations

import contextlib
import io
import logging
import os
import re
import sys
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path
from typing import Any, Final

from ..scenarios.registry import Scenario
from ..scenarios.sumo_tools import binary
from .schema import STEP_LENGTH, CosimError

log = logging.getLogger(__name__)

_ACTIVE: list[SumoDriver] = []

#: SUMO's messages (warnings, errors) of a run, in its output folder
SUMO_LOG: Final = "sumo.log"
# .sumocfg options that name an output file but do not end like one
_OUTPUT_FILES: Final = frozenset({"log", "message-log", "error-log", "netstate-dump", "save-configuration"})
_NUMBER_OR_BOOL: Final = re.compile(r"(true|false|on|off|yes|no|[-+]?[0-9.eE+-]+)", re.IGNORECASE)


def _libsumo() -> Any:
    # libsumo prints a notice about pyarrow's version on import; it concerns SUMO's own
    # parquet output only, which fltp does not use
    with contextlib.redirect_stdout(io.StringIO()):
        import libsumo

    return libsumo


class SumoDriver:
    """Builds the SUMO command for a scenario and runs it through libsumo.

    The scenario's ``.sumocfg`` is used unchanged; the command line adds the seed, the 0.1 s
    step, ``--time-to-teleport`` and (unless the config already sets it or uses the sublane
    model) ``--lanechange.duration``, so lane changes are continuous rather than 3 m jumps.

    With ``out`` SUMO's messages go to ``out/sumo.log`` (warnings included; SUMO also writes
    each one to stderr, which is pointed at the null device while SUMO starts, steps and
    closes, two ``dup2`` calls a step, so they do not flood the console) and every output
    file the config asks for (tripinfo, summary, fcd, logs, ...) is written into ``out``
    under its own file name, never beside the scenario; without it those outputs go to a
    temporary folder removed at :meth:`close`.
    """

    def __init__(
        self,
        scenario: Scenario,
        seed: int = 0,
        lanechange_duration: float = 2.0,
        time_to_teleport: float = 300.0,
        extra_args: Sequence[str] = (),
        warnings: bool = False,
        out: str | Path | None = None,
    ) -> None:
        self.scenario = scenario
        self.seed = int(seed)
        self.lanechange_duration = lanechange_duration
        self.time_to_teleport = time_to_teleport
        self.extra_args = tuple(extra_args)
        self.warnings = warnings
        self.out = Path(out) if out is not None else None
        self._scratch: tempfile.TemporaryDirectory | None = None
        self._muted: tuple[int, int] | None = None  # (null device, saved stderr) while SUMO runs with out
        self.sumo: Any = None
        self.step_count = 0
        self.begin = 0.0
        self.end: float | None = None

    @property
    def command(self) -> list[str]:
        cfg = self.scenario.sumocfg
        set_in_cfg = _config_keys(cfg)
        cmd = [
            str(binary("sumo")), "-c", str(cfg), "--seed", str(self.seed), "--step-length", str(STEP_LENGTH),
            "--time-to-teleport", str(self.time_to_teleport), "--no-step-log", "true",
            "--duration-log.disable", "true",
            "--no-warnings", "false" if self.warnings or self.out is not None else "true",
        ]
        outputs = output_options(cfg)
        if outputs or self.out is not None:
            folder = self._output_folder()
            for key, value in outputs.items():
                if not (key == "log" and self.out is not None):  # that one is sumo.log
                    cmd += [f"--{key}", str(folder / Path(value).name)]
            if "/" in set_in_cfg.get("output-prefix", ""):
                cmd += ["--output-prefix", ""]
        if self.out is not None:
            cmd += ["--log", str(self.out / SUMO_LOG)]
        sublane = "lateral-resolution" in set_in_cfg
        if self.lanechange_duration > 0 and not sublane and "lanechange.duration" not in set_in_cfg:
            cmd += ["--lanechange.duration", str(self.lanechange_duration)]
        return cmd + list(self.extra_args)

    def _output_folder(self) -> Path:
        if self.out is not None:
            self.out.mkdir(parents=True, exist_ok=True)
            return self.out.resolve()
        if self._scratch is None:
            self._scratch = tempfile.TemporaryDirectory(prefix="fltp-sumo-outputs-")
        return Path(self._scratch.name)

    @property
    def log_path(self) -> Path | None:
        return self.out / SUMO_LOG if self.out is not None else None

    def warning_count(self) -> int:
        """Warnings SUMO wrote to ``out/sumo.log`` so far (0 without ``out``)."""
        path = self.log_path
        if path is None or not path.is_file():
            return 0
        with path.open(errors="replace") as f:
            return sum(line.startswith("Warning:") for line in f)

    @property
    def running(self) -> bool:
        return self.sumo is not None

    def start(self) -> None:
        if self.running:
            return
        if _ACTIVE:
            raise CosimError(
                "libsumo holds one simulation per process and one is already running "
                f"({_ACTIVE[0].scenario.name!r}); close that fleet first, or run scenarios in separate processes"
            )
        sumo = _libsumo()
        if self.out is not None and not self.warnings:
            self._muted = (os.open(os.devnull, os.O_WRONLY), os.dup(2))
        try:
            with self.quiet():
                sumo.start(self.command)
        except Exception as exc:  # libsumo raises TraCIException or FatalTraCIError
            self._unmute()
            where = f"; see {self.log_path}" if self.log_path is not None else ""
            raise CosimError(f"{self.scenario.sumocfg}: SUMO could not load this scenario ({exc}){where}") from exc
        self.sumo = sumo
        _ACTIVE.append(self)
        self.begin = float(sumo.simulation.getTime())
        self.step_count = 0
        end = _config_keys(self.scenario.sumocfg).get("end")
        self.end = float(end) if end not in (None, "", "-1") else None

    @property
    def time(self) -> float:
        """SUMO time (s) after the last step."""
        return self.begin + self.step_count * STEP_LENGTH

    @property
    def simulated(self) -> float:
        """Seconds simulated since the config's begin time."""
        return self.step_count * STEP_LENGTH

    def step(self) -> None:
        if self._muted is None:
            self.sumo.simulationStep()
        else:
            with self.quiet():
                self.sumo.simulationStep()
        self.step_count += 1

    @contextlib.contextmanager
    def quiet(self) -> Any:
        """Send SUMO's console copy of its messages to the null device (they are in sumo.log);
        for calls that may warn (stepping, rerouting)."""
        if self._muted is None:
            yield
            return
        sys.stderr.flush()
        os.dup2(self._muted[0], 2)
        try:
            yield
        finally:
            os.dup2(self._muted[1], 2)

    def _unmute(self) -> None:
        if self._muted is not None:
            for fd in self._muted:
                os.close(fd)
            self._muted = None

    @property
    def finished(self) -> bool:
        """No vehicles left to run, or the configured end time reached."""
        if self.end is not None and self.time >= self.end - 1e-9:
            return True
        return self.sumo.simulation.getMinExpectedNumber() <= 0

    def close(self) -> None:
        try:
            if self.sumo is not None:
                try:
                    with self.quiet():
                        self.sumo.close()
                finally:
                    self._unmute()
                    self.sumo = None
                    if self in _ACTIVE:
                        _ACTIVE.remove(self)
        finally:
            if self._scratch is not None:
                self._scratch.cleanup()
                self._scratch = None

    def __enter__(self) -> SumoDriver:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _config_keys(cfg: Path) -> dict[str, str]:
    """Option name -> value of a ``.sumocfg``."""
    try:
        root = ET.parse(cfg).getroot()
    except (OSError, ET.ParseError) as exc:
        raise CosimError(f"{cfg}: not a readable SUMO config ({exc})") from exc
    return {el.tag: el.get("value", "") for el in root.iter() if el.get("value") is not None}


def output_options(cfg: Path) -> dict[str, str]:
    """Option -> file of every output a ``.sumocfg`` asks for: the file options of its
    ``<output>`` and ``<report>`` sections and any ``*-output``/``*-log`` option elsewhere."""
    try:
        root = ET.parse(cfg).getroot()
    except (OSError, ET.ParseError) as exc:
        raise CosimError(f"{cfg}: not a readable SUMO config ({exc})") from exc
    out = {}
    for section in root:
        for el in section:
            key, value = el.tag, el.get("value", "")
            named = key in _OUTPUT_FILES or key.endswith(("-output", "-log"))
            in_output = section.tag in ("output", "report") and "." not in key and not key.startswith(("output-", "write-"))
            if value and (named or in_output) and not _NUMBER_OR_BOOL.fullmatch(value):
                out[key] = value
    return out
