"""The one owner of the libsumo handle: the command, the seed, starting, stepping, closing.

All SUMO calls of a fleet go through :attr:`SumoDriver.sumo` (the ``libsumo`` module).
libsumo holds one simulation per process, so a second driver in the same process is refused;
run parallel scenarios in separate processes.
"""

from __future__ import annotations

import contextlib
import io
import logging
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ..scenarios.registry import Scenario
from ..scenarios.sumo_tools import binary
from .schema import STEP_LENGTH, CosimError

log = logging.getLogger(__name__)

_ACTIVE: list[SumoDriver] = []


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
    """

    def __init__(
        self,
        scenario: Scenario,
        seed: int = 0,
        lanechange_duration: float = 2.0,
        time_to_teleport: float = 300.0,
        extra_args: Sequence[str] = (),
        warnings: bool = False,
    ) -> None:
        self.scenario = scenario
        self.seed = int(seed)
        self.lanechange_duration = lanechange_duration
        self.time_to_teleport = time_to_teleport
        self.extra_args = tuple(extra_args)
        self.warnings = warnings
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
            "--duration-log.disable", "true", "--no-warnings", "false" if self.warnings else "true",
        ]
        sublane = "lateral-resolution" in set_in_cfg
        if self.lanechange_duration > 0 and not sublane and "lanechange.duration" not in set_in_cfg:
            cmd += ["--lanechange.duration", str(self.lanechange_duration)]
        return cmd + list(self.extra_args)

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
        try:
            sumo.start(self.command)
        except Exception as exc:  # libsumo raises TraCIException or FatalTraCIError
            raise CosimError(f"{self.scenario.sumocfg}: SUMO could not load this scenario ({exc})") from exc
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

    def step(self) -> None:
        self.sumo.simulationStep()
        self.step_count += 1

    @property
    def finished(self) -> bool:
        """No vehicles left to run, or the configured end time reached."""
        if self.end is not None and self.time >= self.end - 1e-9:
            return True
        return self.sumo.simulation.getMinExpectedNumber() <= 0

    def close(self) -> None:
        if self.sumo is not None:
            try:
                self.sumo.close()
            finally:
                self.sumo = None
                if self in _ACTIVE:
                    _ACTIVE.remove(self)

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
