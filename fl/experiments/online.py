"""Online federated training on a running SUMO fleet: the simulation advances between rounds.

Before round ``r`` the fleet has simulated ``warmup + (r - 1) * advance`` seconds; each
ego's dataset (and so K_c) has grown, egos that left the network are no longer available,
and vehicles equipped meanwhile are new clients. A share of egos is held out: the scenes
they recorded during the warm-up are the validation set, every round (a replayed fleet,
:mod:`fltp.fl.experiments.replay`, scores each round on its held-out egos' recent scenes instead).
``clients.csv`` in the run directory logs every client's size and availability per round.
"""

from __future__ import annotations

import csv
import io
import logging
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import fields
from pathlib import Path
from typing import Any

from fltp.model import Scene, atomic_write_text

from ..engine.clients import ClientData, LazyClient
from .experiment import (
    ExperimentConfig,
    check_resume_config,
    drawn_for_validation,
    held_out_egos,
    run_experiment,
    write_config,
)
from .run_dir import clean_stale_files, open_run_dir
from .training import RunResult

log = logging.getLogger(__name__)

#: the [cosim] keys of the clock and the clients, not of the fleet (eval_window: replay only)
ONLINE_KEYS = ("warmup", "advance", "min_scenes", "eval_window")
#: seconds simulated before round 1, and between rounds, when [cosim] leaves them unset
DEFAULT_WARMUP, DEFAULT_ADVANCE = 120.0, 30.0


class FleetPool:
    """A :class:`~fltp.fl.engine.clients.ClientPool` over a live :class:`~fltp.cosim.fleet.Fleet`."""

    #: ``available(1)`` may be asked again (the server checks a resumed run's data with it)
    replays_rounds = True

    def __init__(self, fleet: Any, warmup: float, advance: float, validation_fraction: float, seed: int,
                 min_scenes: int = 1, log_path: Path | None = None, min_validation_egos: int = 2) -> None:
        self.fleet = fleet
        self.advance_s = float(advance)
        self.fraction = validation_fraction
        self.seed = seed
        self.min_scenes = int(min_scenes)
        self.log_path = log_path
        self._round = 1
        self._rows: list[dict[str, Any]] = []
        fleet.advance(warmup)
        #: the warm-up's egos held out (at least ``min_validation_egos`` with scenes); later egos by their draw
        self.held = held_out_egos({ego: ds.num_scenes for ego, ds in fleet.clients().items()}, validation_fraction,
                                  seed, min_validation_egos)
        self.validation: list[Scene] = [
            s for ego, ds in fleet.clients().items() if self._held(ego) for s in ds.scenes()
        ]
        self._log(1)

    def _held(self, ego: str) -> bool:
        return ego in self.held or drawn_for_validation(ego, self.fraction, self.seed)

    def _log(self, round_num: int) -> None:
        for ego, ds in self.fleet.clients().items():
            self._rows.append({"round": round_num, "client": ego, "num_scenes": ds.num_scenes,
                               "available": bool(ds.available), "validation": self._held(ego),
                               "sim_time": round(float(self.fleet.time), 1)})
        if self.log_path is not None:
            write_clients_log(self.log_path, self._rows)

    def available(self, round_num: int) -> Sequence[ClientData]:
        while self._round < round_num:
            self.fleet.advance(self.advance_s)
            self._round += 1
            self._log(self._round)
        return [
            LazyClient(ego, ds.num_scenes, ds.scenes)
            for ego, ds in self.fleet.clients(available_only=True).items()
            if not self._held(ego) and ds.num_scenes >= self.min_scenes
        ]


def write_clients_log(path: Path, rows: Sequence[Mapping[str, Any]]) -> None:
    """``clients.csv``: every client's size, availability and side, round by round (rewritten
    whole, atomically, after each round)."""
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=list(rows[0]), lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    atomic_write_text(path, buf.getvalue())


@contextmanager
def online_run_dir(out: Path, config: ExperimentConfig, resume: bool) -> Iterator[None]:
    """The run directory of a run on the online clock (a live fleet or a replayed one):
    locked, the resume config checked, and ``config.toml`` written as its marker before the
    fleet writes into it."""
    with open_run_dir(out, resume):
        if resume:
            check_resume_config(out, config)
            clean_stale_files(out)
        else:
            write_config(out / "config.toml", config)
        yield


def fleet_config(table: dict[str, Any]):
    """[cosim] minus the online keys, as a FleetConfig (unknown keys fail with the nearest)."""
    from fltp.cosim.schema import FleetConfig, TargetConfig

    from .experiment import check_keys

    valid = [f.name for f in fields(FleetConfig)] + list(ONLINE_KEYS)
    check_keys(table, valid, "[cosim]")
    kwargs = {k: v for k, v in table.items() if k not in ONLINE_KEYS}
    if "scenario" not in kwargs:
        raise ValueError("[cosim] needs scenario = a shipped name (see 'fltp scenarios list') or a .sumocfg")
    if isinstance(kwargs.get("target"), dict):
        kwargs["target"] = TargetConfig(**kwargs["target"])
    for key in ("equip_classes", "sumo_args"):
        if key in kwargs:
            kwargs[key] = tuple(kwargs[key])
    if kwargs.get("egos") is None and kwargs.get("penetration") is None:
        kwargs["egos"] = 10
    return FleetConfig(**kwargs)


def run_online(config: ExperimentConfig, out: str | Path, resume: bool = False, **kwargs: Any) -> RunResult:
    """Simulate and train interleaved. Resuming re-simulates the same fleet (same seed, same
    datasets) up to the checkpointed round, then goes on (a recording is replayed by
    :func:`fltp.fl.experiments.replay.run_replay`).

    The run directory, the resume config and [cosim] are checked before the simulation
    writes its recording into ``out/fleet``; ``kwargs`` go to
    :func:`~fltp.fl.experiments.training.run_federated` (e.g. a ``runtime``)."""
    from fltp.cosim.fleet import Fleet
    from fltp.scenarios.registry import load_scenario

    if config.data.source != "sumo-online":
        raise ValueError(f"'fltp run' trains on the live fleet of [cosim]: set [data] source = \"sumo-online\" "
                         f"(or \"sumo-replay\" with dir = a recording to replay; got {config.data.source!r})")
    table = dict(config.cosim)
    warmup = float(table.get("warmup", DEFAULT_WARMUP))
    advance = float(table.get("advance", DEFAULT_ADVANCE))
    fleet_cfg = fleet_config(table)
    load_scenario(fleet_cfg.scenario)  # an unknown or broken scenario is refused before anything is written
    out = Path(out)
    with online_run_dir(out, config, resume), Fleet(fleet_cfg, out=out / "fleet") as fleet:
        pool = FleetPool(fleet, warmup, advance, config.data.validation_fraction, config.data.seed,
                         int(table.get("min_scenes", 1)), log_path=out / "clients.csv",
                         min_validation_egos=config.data.min_validation_egos)
        if not pool.validation:
            log.warning("no held-out ego recorded a scene during the warm-up; evaluation is off")
        return run_experiment(config, out, resume=resume, clients=pool, validation=pool.validation, **kwargs)
