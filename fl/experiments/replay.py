"""Online training on a finished fleet recording, replayed in simulated time.

Training does not act on the traffic, so what an online run (:mod:`fltp.fl.experiments.online`) sees
in round r is a function of the recording alone, and a study records each (cell, seed)'s
fleet once and replays it in every run (``[data] source = "sumo-replay"``, ``dir`` = the
recording, the clock from ``[cosim] warmup`` and ``advance``). Before round r the clock
reads ``warmup + (r - 1) * advance``, in whole 0.1 s steps as the live fleet advances, and
:class:`ReplayPool` gives what :class:`~fltp.fl.experiments.online.FleetPool` gives at that clock:

* an ego is a client from the step it was equipped (``joined_at`` in its ``dataset.json``)
  and available until the step it left (``left_at``);
* its dataset holds the scenes whose 5 s window had ended: a scene's timestamp is its
  window's first step, and the fleet appends the scene at the window's last step, 4.9 s
  later (a prefix of the dataset, which is in that order);
* egos are held out as the live fleet holds them out (the warm-up's by
  :func:`~fltp.fl.experiments.experiment.held_out_egos`, later ones by their draw), and ``validation``
  is what they recorded during the warm-up (the run's validation ids and fingerprint).

Evaluation rolls: round r is scored on the scenes the held-out egos recorded in the last
``[cosim] eval_window`` seconds (default 60) of its clock, round 0 on round 1's, so a drift
event shows in the validation curve (:class:`RollingValidation`). ``clients.csv`` logs every
client per round as the live pool does.
"""

from __future__ import annotations

import json
import logging
from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np
from fltp.cosim.dataset import FLEET_MANIFEST, LocalDataset, open_recording
from fltp.cosim.schema import STEP_LENGTH, CosimError, FleetConfig
from fltp.model import Scene, load_scenes
from fltp.model.scene import TOTAL_STEPS

from ..engine.clients import ClientData, LazyClient
from .experiment import (
    ExperimentConfig,
    check_keys,
    drawn_for_validation,
    held_out_egos,
    run_experiment,
)
from .online import DEFAULT_ADVANCE, DEFAULT_WARMUP, ONLINE_KEYS, online_run_dir, write_clients_log
from .training import RunResult

log = logging.getLogger(__name__)

#: seconds of recent held-out scenes each round is scored on, when [cosim] leaves eval_window unset
DEFAULT_EVAL_WINDOW = 60.0


def _steps(seconds: float) -> int:
    """Whole simulation steps in ``seconds``, rounded as :meth:`Fleet.advance` rounds them."""
    return round(float(seconds) / STEP_LENGTH)


#: one scene shard of an ego: its file and how many scenes it holds
Shard = tuple[Path, int]


def _scenes(shards: Sequence[Shard], lo: int, hi: int) -> list[Scene]:
    """Scenes ``lo`` to ``hi - 1`` of an ego's dataset, reading only the shards that hold them
    (a top-level function: a client's loader travels to worker processes)."""
    out: list[Scene] = []
    start = 0
    for path, count in shards:
        if start < hi and start + count > lo:
            scenes = load_scenes(path)
            out.extend(scenes[max(0, lo - start): hi - start])
        start += count
    return out


@dataclass(frozen=True)
class _Ego:
    """One recorded ego on the replay clock (steps since the recording's begin)."""

    id: str
    joined: int
    left: int | None
    ends: np.ndarray  # [K] the step each scene's window ended, in dataset order (non-decreasing)
    shards: tuple[Shard, ...]

    def scenes_by(self, step: int) -> int:
        """Scenes recorded by ``step``."""
        return int(np.searchsorted(self.ends, step, side="right"))


def _replayed(ds: LocalDataset, begin: float) -> _Ego:
    """An ego on the clock: its scenes' end steps come from the shards' timestamps alone, so
    no scene is built until a round reads it."""
    shards, ends = [], []
    for path in ds.shard_paths:
        with np.load(path, allow_pickle=False) as data:  # the timestamps alone, not the scenes
            stamps = np.asarray(data["timestamp"], dtype=np.float64)
        shards.append((path, int(stamps.size)))
        ends.append(np.rint((stamps - begin) / STEP_LENGTH).astype(np.int64) + TOTAL_STEPS - 1)
    end = np.concatenate(ends) if ends else np.zeros(0, dtype=np.int64)
    if np.any(np.diff(end) < 0):
        raise CosimError(f"{ds.root}: scenes out of recording order; this dataset cannot be replayed")
    left = None if ds.left_at is None else _steps(ds.left_at - begin)
    return _Ego(ds.id, _steps(ds.joined_at - begin), left, end, tuple(shards))


class RollingValidation(list):
    """The warm-up's held-out scenes (what the run's fingerprint names and a fixed baseline
    scores) that also know each round's window: :class:`~fltp.fl.engine.server.FederatedServer`
    scores round r on ``at_round(r)``."""

    def __init__(self, scenes: Sequence[Scene], window: Callable[[int], list[Scene]]) -> None:
        super().__init__(scenes)
        self._window = window

    def at_round(self, round_num: int) -> list[Scene]:
        return self._window(round_num)


class ReplayPool:
    """A :class:`~fltp.fl.engine.clients.ClientPool` over a recording, replayed on the online clock.

    Parameters as :class:`~fltp.fl.experiments.online.FleetPool`'s, with the recording folder for the
    fleet and ``eval_window``, the seconds of recent held-out scenes each round is scored on.
    Refuses a recording that ends before a round's clock (unless its simulation finished:
    then, as a live fleet, the clock stops there)."""

    #: ``available(r)`` is a function of r alone
    replays_rounds = True

    def __init__(self, recording: str | Path, warmup: float, advance: float, validation_fraction: float, seed: int,
                 min_scenes: int = 1, log_path: Path | None = None, min_validation_egos: int = 2,
                 eval_window: float = DEFAULT_EVAL_WINDOW) -> None:
        if not eval_window > 0:
            raise ValueError(f"[cosim] eval_window must be > 0 seconds, got {eval_window!r}")
        self.recording = Path(recording)
        fleet_file = self.recording / FLEET_MANIFEST
        try:
            fleet = json.loads(fleet_file.read_text())
        except (OSError, ValueError) as exc:
            raise CosimError(f"{fleet_file}: a replay needs the fleet manifest of a finished recording ({exc})") from exc
        summary = fleet.get("summary", {})
        self.begin = float(summary.get("begin_s", 0.0))
        self.end = _steps(float(summary.get("simulated_s", 0.0)))
        self.finished = bool(fleet.get("finished"))
        self.warmup, self.advance = _steps(warmup), _steps(advance)
        self.window = _steps(eval_window)
        self.fraction, self.seed, self.min_scenes = validation_fraction, seed, int(min_scenes)
        self.log_path = log_path
        self.egos = [_replayed(ds, self.begin) for ds in open_recording(self.recording).values()]  # in joining order
        start = self.clock(1)
        #: the warm-up's egos held out (at least ``min_validation_egos`` with scenes); later egos by their draw
        self.held = held_out_egos({e.id: e.scenes_by(start) for e in self.egos if e.joined <= start},
                                  validation_fraction, seed, min_validation_egos)
        warm = [s for e in self.egos if e.joined <= start and self._held(e.id) for s in _scenes(e.shards, 0, e.scenes_by(start))]
        self.validation = RollingValidation(warm, self.window_scenes)
        self._rows: list[dict[str, Any]] = []
        self._logged = 0
        self._window_cache: tuple[int, list[Scene]] | None = None

    def clock(self, round_num: int) -> int:
        """The step the fleet has simulated to before round ``round_num`` (round 0: round 1's)."""
        step = self.warmup + (max(1, round_num) - 1) * self.advance
        if step > self.end and not self.finished:
            raise CosimError(
                f"{self.recording}: a recording of {self.end * STEP_LENGTH:g} s; round {round_num} needs "
                f"{step * STEP_LENGTH:g} s (warmup + (rounds - 1) * advance): record it longer")
        return min(step, self.end)

    def _held(self, ego: str) -> bool:
        return ego in self.held or drawn_for_validation(ego, self.fraction, self.seed)

    def available(self, round_num: int) -> Sequence[ClientData]:
        while self._logged < round_num:
            self._logged += 1
            self._log(self._logged)
        step = self.clock(round_num)
        out: list[ClientData] = []
        for e in self.egos:
            n = e.scenes_by(step)
            if e.joined <= step and (e.left is None or e.left > step) and not self._held(e.id) and n >= self.min_scenes:
                out.append(LazyClient(e.id, n, partial(_scenes, e.shards, 0, n)))
        return out

    def window_scenes(self, round_num: int) -> list[Scene]:
        """The held-out egos' scenes recorded in the last ``eval_window`` seconds of round
        ``round_num``'s clock, in joining order (the last round's kept: evaluation asks twice)."""
        step = self.clock(round_num)
        if self._window_cache is None or self._window_cache[0] != step:
            scenes = [s for e in self.egos if e.joined <= step and self._held(e.id)
                      for s in _scenes(e.shards, e.scenes_by(step - self.window), e.scenes_by(step))]
            if not scenes:
                log.warning("round %d: the held-out egos recorded no scene in the last %g s; it is not scored",
                            round_num, self.window * STEP_LENGTH)
            self._window_cache = (step, scenes)
        return self._window_cache[1]

    def _log(self, round_num: int) -> None:
        step = self.clock(round_num)
        for e in self.egos:
            if e.joined <= step:
                self._rows.append({"round": round_num, "client": e.id, "num_scenes": e.scenes_by(step),
                                   "available": e.left is None or e.left > step, "validation": self._held(e.id),
                                   "sim_time": round(float(self.begin + step * STEP_LENGTH), 1)})
        if self.log_path is not None and self._rows:
            write_clients_log(self.log_path, self._rows)

    @classmethod
    def from_config(cls, config: ExperimentConfig, log_path: Path | None = None) -> ReplayPool:
        """The pool of a ``sumo-replay`` experiment: ``[data] dir`` on the ``[cosim]`` clock."""
        table = dict(config.cosim)
        check_keys(table, [*(f.name for f in fields(FleetConfig)), *ONLINE_KEYS, "duration"], "[cosim]")
        data = config.data
        return cls(data.dir, float(table.get("warmup", DEFAULT_WARMUP)), float(table.get("advance", DEFAULT_ADVANCE)),
                   data.validation_fraction, data.seed, int(table.get("min_scenes", 1)), log_path=log_path,
                   min_validation_egos=data.min_validation_egos,
                   eval_window=float(table.get("eval_window", DEFAULT_EVAL_WINDOW)))

    def held_out_scenes(self, rounds: int) -> list[Scene]:
        """Every scene the held-out egos recorded by round ``rounds``' clock: all that any
        round's validation may draw on."""
        step = self.clock(rounds)
        return [s for e in self.egos if e.joined <= step and self._held(e.id) for s in _scenes(e.shards, 0, e.scenes_by(step))]


def run_replay(config: ExperimentConfig, out: str | Path, resume: bool = False, **kwargs: Any) -> RunResult:
    """Train on ``[data] dir`` replayed round by round (``[data] source = "sumo-replay"``):
    the rounds see what :func:`~fltp.fl.experiments.online.run_online` sees on that fleet live, and are
    scored on the rolling window. The recording is read, and checked to span the rounds,
    before anything is written; resuming replays the same rounds. ``kwargs`` go to
    :func:`~fltp.fl.experiments.training.run_federated`."""
    if config.data.source != "sumo-replay":
        raise ValueError(f"run_replay replays [data] dir: set [data] source = \"sumo-replay\" (got {config.data.source!r})")
    out = Path(out)
    pool = ReplayPool.from_config(config, log_path=out / "clients.csv")
    pool.clock(config.fl.rounds)
    with online_run_dir(out, config, resume):  # config.toml before clients.csv
        if not pool.validation:
            log.warning("no held-out ego recorded a scene during the warm-up; evaluation is off")
        return run_experiment(config, out, resume=resume, clients=pool, validation=pool.validation, **kwargs)


def replay_duration(warmup: float, advance: float, rounds: int) -> float:
    """The seconds a recording must simulate for ``rounds`` replayed rounds: the last
    round's clock, in the replay's whole steps."""
    return (_steps(warmup) + (max(1, rounds) - 1) * _steps(advance)) * STEP_LENGTH
