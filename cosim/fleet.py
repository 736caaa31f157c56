"""A fleet of equipped vehicles in one SUMO scenario, stepped online; each ego is a client.

Usage (the FL loop drives this between rounds)::

    fleet = Fleet(FleetConfig("grid", egos=20, seed=1), out="runs/grid")  # out: optional
    update = fleet.advance(30.0)          # simulate 30 s; the datasets grow
    for ego, ds in fleet.clients().items():
        if ds.available and ds.num_scenes:
            batch = ds.load()             # a SceneBatch of its K_c scenes
    fleet.close()

An ego that leaves the network becomes unavailable (``available`` False, its data stays);
vehicles equipped later join as new clients (``update.joined``). With ``egos = N`` the
fleet keeps N egos driving (see :class:`FleetConfig`). An ego that leaves before it saw a
whole 5 s window with a target has no scene; :meth:`Fleet.summary` counts those apart.

A SUMO error during a run (a route naming an unknown edge, loaded after the start) ends it
with :class:`SumoRunError` once everything recorded until then is written, so the partial
recording stays readable.
"""

from __future__ import annotations

import contextlib
import gc
import logging
import math
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import Future
from pathlib import Path
from typing import Any

import numpy as np

from ..model.scene import TOTAL_STEPS
from ..scenarios.registry import Scenario, load_scenario
from .dataset import LocalDataset, ego_folder_name, write_fleet_manifest
from .driver import SumoDriver
from .extract import SceneExtractor, Window
from .lanes import LaneMap
from .recorder import FleetRecorder
from .schedule import DriftSchedule
from .schema import STEP_LENGTH, CosimError, EgoStatus, FleetConfig, FleetUpdate, SumoRunError

log = logging.getLogger(__name__)

_LANE_MAPS: dict[str, LaneMap] = {}


def lane_map_for(scenario: Scenario) -> LaneMap:
    """The lane map of a scenario's network (cached per file in this process)."""
    key = str(scenario.net_file)
    if key not in _LANE_MAPS:
        _LANE_MAPS[key] = LaneMap.from_net(scenario.net_file)
    return _LANE_MAPS[key]


class Fleet:
    """Equipped vehicles recording their surroundings into per-ego datasets.

    Parameters
    ----------
    config : the fleet (scenario, size or penetration, seed, sensing, noise, ...).
    out : folder to persist every dataset in (appended at each :meth:`advance`); None keeps
        the scenes in memory.
    """

    def __init__(self, config: FleetConfig, out: str | Path | None = None) -> None:
        self.config = config
        self.scenario = load_scenario(config.scenario)
        self.label = config.label or self.scenario.label
        self.out = Path(out) if out is not None else None
        self.lane_map = lane_map_for(self.scenario)
        self.driver = SumoDriver(
            self.scenario,
            seed=config.seed,
            lanechange_duration=config.lanechange_duration,
            time_to_teleport=config.time_to_teleport,
            extra_args=config.sumo_args,
            warnings=config.sumo_warnings,
            out=self.out,
        )
        self._datasets: dict[str, LocalDataset] = {}
        self._equip_rng = np.random.default_rng([config.seed, 0xE9])
        self._pending: list[Future] = []
        self._recorder: FleetRecorder | None = None
        self._schedule: DriftSchedule | None = None
        self._extractor: SceneExtractor | None = None
        self._finished = False
        self._closed = False
        self._last_new: dict[str, int] = {}
        self._departed: dict[str, int] = {}  # vehicles driving -> their departure step
        self._drove = 0  # vehicles that drove so far

    # ------------------------------------------------------------------ lifecycle

    def start(self) -> None:
        """Start SUMO (done by the first :meth:`advance` otherwise)."""
        if self.driver.running:
            return
        if self._closed:
            raise CosimError("this fleet is closed; make a new Fleet to simulate again")
        self.driver.start()
        try:
            sumo = self.driver.sumo
            cfg = self.config
            self._schedule = DriftSchedule(
                self.scenario.schedule if cfg.schedule and cfg.schedule_strength > 0 else (), seed=cfg.seed,
                strength=cfg.schedule_strength, where=str(self.scenario.folder or self.scenario.sumocfg)
            )
            self._schedule.check(sumo, self.scenario.route_files)
            self._recorder = FleetRecorder(
                sumo, cfg.radius, persons=cfg.persons, position_noise=cfg.position_noise,
                miss_rate=cfg.miss_rate, seed=cfg.seed, keep_rows=self.out is not None,
            )
            self._departed = {vid: -1 for vid in sumo.vehicle.getIDList()}  # a loaded state's vehicles
            self._drove = len(self._departed)
            self._extractor = SceneExtractor(self.lane_map, self.label, cfg.target, workers=cfg.workers)
        except BaseException:
            self.driver.close()
            raise

    def close(self) -> None:
        """Collect outstanding scenes, write everything, stop SUMO and the workers."""
        if self._closed:
            return
        try:
            if self.driver.running:
                self._collect()
                self._flush()
        finally:
            self._closed = True
            self.driver.close()
            if self._extractor is not None:
                self._extractor.close()
        if self.out is not None and self._recorder is not None:
            self._write_fleet_manifest()  # SUMO writes its log out at closing: the final warning count

    def __enter__(self) -> Fleet:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # ------------------------------------------------------------------ state

    @property
    def time(self) -> float:
        """SUMO time (s)."""
        return self.driver.time

    @property
    def finished(self) -> bool:
        return self._finished

    def clients(self, available_only: bool = False) -> dict[str, LocalDataset]:
        """Ego id -> its dataset, in the order the egos joined."""
        return {k: v for k, v in self._datasets.items() if v.available or not available_only}

    def status(self) -> list[EgoStatus]:
        """Every client's state after the last :meth:`advance`."""
        return [
            EgoStatus(ds.id, ds.available, ds.num_scenes, self._last_new.get(ds.id, 0), ds.joined_at, ds.left_at)
            for ds in self._datasets.values()
        ]

    @property
    def num_vehicles(self) -> int:
        return int(self.driver.sumo.vehicle.getIDCount()) if self.driver.running else 0

    # ------------------------------------------------------------------ stepping

    def advance(self, seconds: float, progress: Callable[[int], Any] | None = None) -> FleetUpdate:
        """Simulate ``seconds`` more (stops early when the simulation ends), record, extract
        the completed windows and append them to the datasets (and to disk with ``out``).
        ``progress(steps)`` is called now and then with the steps done since its last call."""
        if not math.isfinite(seconds) or seconds < 0:
            raise CosimError(f"advance({seconds!r}): seconds must be a number >= 0")
        self.start()
        assert self._recorder is not None and self._schedule is not None and self._extractor is not None
        sumo, rec, sched = self.driver.sumo, self._recorder, self._schedule
        steps = int(round(seconds / STEP_LENGTH))
        stride = self.config.stride_steps
        before = {k: v.num_scenes for k, v in self._datasets.items()}
        joined: list[str] = []
        left: list[str] = []
        done = 0
        reported = 0
        windows: list[Window] = []
        # every step makes some 1,000 short-lived dicts that form no cycles; the collections
        # they trigger (each walks every object in the process) cost a tenth of the overhead
        with _cyclic_gc_paused(), self._sumo_errors():
            for _ in range(steps):
                if self.driver.finished:
                    self._finished = True
                    break
                self.driver.step()
                step, now = self.driver.step_count, self.driver.time
                departed = sumo.simulation.getDepartedIDList()
                with self.driver.quiet():  # rerouting warns where no route exists
                    sched.apply(sumo, now, departed)
                arrived = sumo.simulation.getArrivedIDList()
                for vid in arrived:
                    self._departed.pop(vid, None)
                    if vid in rec.egos and rec.egos[vid].active:
                        rec.remove_ego(vid, step, now)
                        self._datasets[vid].mark_left(now)
                        left.append(vid)
                teleports = sumo.simulation.getStartingTeleportIDList()
                if teleports:
                    rec.teleported(teleports, step)
                rec.record(step)
                if (step - (TOTAL_STEPS - 1)) % stride == 0:
                    windows.extend(rec.windows(step, self.driver.begin))
                    if len(windows) >= 32 or self.config.workers == 0:
                        self._pending.append(self._extractor.submit(windows))
                        windows = []
                if departed:
                    self._drove += len(departed)
                    self._departed.update(dict.fromkeys(departed, step))
                    joined.extend(self._equip(departed, step, now))
                if arrived and self.config.egos is not None and len(rec.active) < self.config.egos:
                    joined.extend(self._replace(step, now))
                done += 1
                if progress is not None and done - reported >= 100:
                    progress(done - reported)
                    reported = done
        if windows:
            self._pending.append(self._extractor.submit(windows))
        if self.driver.finished:
            self._finished = True
        self._collect()
        self._flush()
        if progress is not None and done > reported:
            progress(done - reported)
        new = {k: v.num_scenes - before.get(k, 0) for k, v in self._datasets.items()}
        self._last_new = new
        return FleetUpdate(
            time=self.time,
            steps=done,
            joined=tuple(joined),
            left=tuple(left),
            new_scenes={k: n for k, n in new.items() if n},
            vehicles=self.num_vehicles,
            finished=self._finished,
            track_splits=rec.jumps,
        )

    def run(self, duration: float, chunk: float = 60.0, progress: Callable[[int], Any] | None = None) -> FleetUpdate:
        """Advance ``duration`` seconds in chunks of ``chunk`` (one flush each); the last update."""
        remaining = duration
        update = None
        while remaining > 1e-9 and not self._finished:
            part = min(chunk, remaining)
            update = self.advance(part, progress=progress)
            remaining -= part
        return update if update is not None else self.advance(0.0)

    def equip(self, vehicle_ids: Sequence[str]) -> list[str]:
        """Equip vehicles already driving, now (departing vehicles are equipped automatically).
        The fleet size still caps the count; the penetration draw is skipped. Returns the
        new egos; they record from the next step."""
        self.start()
        present = set(self.driver.sumo.vehicle.getIDList())
        missing = [v for v in vehicle_ids if v not in present]
        if missing:
            raise CosimError(f"equip: vehicle(s) {', '.join(missing[:5])} are not in the network")
        return self._equip(list(vehicle_ids), self.driver.step_count, self.time, draw=False)

    def summary(self) -> dict[str, Any]:
        """What the run did so far, as ``fltp simulate`` prints it and ``fleet.json`` keeps it
        (SUMO writes its log out when it closes: the warning count is final after :meth:`close`)."""
        rec = self._recorder
        with_data = sum(ds.num_scenes > 0 for ds in self._datasets.values())
        return {
            "simulated_s": round(self.driver.simulated, 6),
            "begin_s": self.driver.begin,
            "vehicles_drove": self._drove,
            "road_users_recorded": rec.num_tracked if rec else 0,
            "egos": len(self._datasets),
            "egos_with_scenes": with_data,
            "egos_without_scenes": len(self._datasets) - with_data,
            "scenes": sum(ds.num_scenes for ds in self._datasets.values()),
            "track_splits": rec.jumps if rec else 0,
            "teleports": rec.teleports if rec else 0,
            "sumo_warnings": self.driver.warning_count(),
        }

    # ------------------------------------------------------------------ internals

    @contextlib.contextmanager
    def _sumo_errors(self) -> Iterator[None]:
        """Turn a SUMO error mid-run into :class:`SumoRunError` after writing what was recorded."""
        sumo = self.driver.sumo
        try:
            yield
        except (sumo.TraCIException, sumo.FatalTraCIError) as exc:
            self._finished = True
            where = self.out if self.out is not None else "memory"
            try:
                self._collect()
                self._flush()
            finally:
                self._closed = True
                with contextlib.suppress(Exception):  # SUMO may be past closing cleanly
                    self.driver.close()
                if self._extractor is not None:
                    self._extractor.close()
            log_hint = f"; SUMO's messages are in {self.driver.log_path}" if self.driver.log_path else ""
            raise SumoRunError(
                f"scenario {self.scenario.name!r} ({self.scenario.sumocfg.name}): SUMO stopped at {self.time:g} s "
                f"with an error ({str(exc).strip()}); the partial recording in {where} is readable{log_hint}"
            ) from exc

    def _equip(self, departed: Sequence[str], step: int, now: float, draw: bool = True) -> list[str]:
        assert self._recorder is not None
        cfg, sumo, rec = self.config, self.driver.sumo, self._recorder
        joined = []
        for vid in departed:
            if vid in rec.egos:
                continue
            if cfg.egos is not None and len(rec.active) >= cfg.egos:
                break
            if sumo.vehicle.getVehicleClass(vid) not in cfg.equip_classes:
                continue
            if draw and cfg.penetration is not None and self._equip_rng.random() >= cfg.penetration:
                continue
            rec.add_ego(vid, step + 1, now)
            root = self.out / ego_folder_name(vid) if self.out is not None else None
            self._datasets[vid] = LocalDataset(vid, self.label, root, joined_at=now, scenario=self.scenario.name)
            joined.append(vid)
        return joined

    def _replace(self, step: int, now: float) -> list[str]:
        """Egos that left are replaced by the eligible vehicles that departed last."""
        rec = self._recorder
        assert rec is not None
        latest = sorted((v for v in self._departed if v not in rec.egos), key=self._departed.__getitem__, reverse=True)
        return self._equip(latest, step, now)

    def _collect(self) -> None:
        pending, self._pending = self._pending, []
        for fut in pending:
            for scene in fut.result():
                self._datasets[scene.meta["ego"]].add([scene])

    def _flush(self) -> None:
        if self.out is None or self._recorder is None:
            return
        rec = self._recorder
        rows = rec.take_rows()
        if len(rows):
            order = np.argsort(rows.slot, kind="stable")
            steps, agent, xy, heading, otype, is_self, slot = (
                a[order] for a in (rows.step, rows.agent, rows.xy, rows.heading, rows.otype, rows.is_self, rows.slot)
            )
            names = np.array([rec.track_name(i) for i in range(int(agent.max()) + 1)] if agent.size else [], dtype=object)
            by_slot = {r.slot: r.ego for r in rec.egos.values()}
            bounds = np.flatnonzero(np.diff(slot)) + 1
            for a, b in zip(np.concatenate([[0], bounds]), np.concatenate([bounds, [len(slot)]])):
                if b <= a:
                    continue
                ds = self._datasets[by_slot[int(slot[a])]]
                ds.add_rows({
                    "step": steps[a:b],
                    "time": self.driver.begin + steps[a:b] * STEP_LENGTH,
                    "track": names[agent[a:b]],
                    "type": otype[a:b],
                    "x": xy[a:b, 0],
                    "y": xy[a:b, 1],
                    "heading": heading[a:b],
                    "is_ego": is_self[a:b],
                })
        for ds in self._datasets.values():
            ds.flush()
        self._write_fleet_manifest()

    def _write_fleet_manifest(self) -> None:
        assert self.out is not None
        self.out.mkdir(parents=True, exist_ok=True)
        write_fleet_manifest(
            self.out,
            {
                # a spec load_scenario resolves: the shipped name, else the folder or config
                "scenario": self.scenario.name if self.scenario.shipped else str(self.scenario.folder or self.scenario.sumocfg),
                "label": self.label,
                "sumocfg": self.scenario.sumocfg.name,
                "time": self.time,
                "finished": self._finished,
                "summary": self.summary(),
                "config": self.config.to_dict(),
            },
            list(self._datasets.values()),
        )


@contextlib.contextmanager
def _cyclic_gc_paused() -> Iterator[None]:
    """Pause Python's cyclic garbage collector (reference counting still frees everything)."""
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()


def record_fleet(out: str | Path, config: FleetConfig, duration: float, progress: bool = True) -> Path:
    """Simulate ``duration`` seconds of ``config`` into the recording folder ``out``, or keep
    ``out`` when it already holds that recording (a finished one, or one of that length).
    A recording cut short, or of another length, is refused with the fix."""
    import json

    from tqdm.auto import tqdm

    out = Path(out)
    fleet_file = out / "fleet.json"
    if fleet_file.exists():
        fleet = json.loads(fleet_file.read_text())
        simulated = float(fleet.get("summary", {}).get("simulated_s", 0.0))
        if not (fleet.get("finished") or simulated >= duration - 1e-6):
            raise CosimError(f"{out}: a recording of {simulated:g} s, not {duration:g} s (its simulation was "
                             "interrupted, or it was made for another duration); delete the folder to record it again")
        return out
    bar = tqdm(total=round(duration / STEP_LENGTH), unit="step", desc=f"simulate {Path(config.scenario).name}",
               disable=not progress, leave=False)
    with Fleet(config, out=out) as fleet, bar:
        fleet.run(duration, progress=bar.update)
    return out
