#!/usr/bin/env python
"""Benchmark the co-simulation: bare libsumo stepping vs the same steps with a recording fleet.

One run generates a large signalised grid with pedestrians, warms it up once until about
2,000 vehicles drive, and saves SUMO's state. Then, ``--rounds`` times and alternating (so
both see the same machine load), it loads that state and simulates the same ``--steps``:

* bare: ``simulationStep`` only;
* recording: a fleet of ``--egos`` egos (context subscriptions for vehicles and persons,
  numpy recording, window cutting), with the windows set aside;
* the sensing alone, in two designs: ``context`` (what the fleet does: one context
  subscription per ego and domain, their results read each step) and ``all_positions``
  (every vehicle and person subscribed alone, all results read in one call per domain each
  step, the egos' neighbours found in a numpy grid of cells as wide as the radius).

The ratio of the medians to bare is each one's overhead. The windows set aside are then turned
into scenes in this one process (scenes per second per core), and one more run shows the
fleet as the FL loop uses it, extracting in ``--workers`` processes. Usage::

    tools/bench_cosim.py --json OUT.json [--egos 50] [--steps 300] [--rounds 3]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from concurrent.futures import Future

import numpy as np
import torch
from results import publish

PREROLL_STEPS = 60  # after loading the state, so egos have full windows when timing starts


def _timed(fn) -> tuple[float, float]:
    t, c = time.perf_counter(), time.process_time()
    fn()
    return time.perf_counter() - t, time.process_time() - c


def bench_bare(scenario, seed: int, state: str, steps: int) -> dict:
    from fltp.cosim.driver import SumoDriver

    drv = SumoDriver(scenario, seed=seed, extra_args=("--load-state", state))
    drv.start()
    for _ in range(PREROLL_STEPS):
        drv.step()
    vehicles = drv.sumo.vehicle.getIDCount()

    def run() -> None:
        for _ in range(steps):
            drv.step()

    wall, cpu = _timed(run)
    drv.close()
    return {"wall_s": wall, "cpu_s": cpu, "vehicles": vehicles}


def grid_neighbours(points: np.ndarray, centres: np.ndarray, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """(centre row, point row) of every point within ``radius`` of a centre, through a grid
    of ``radius``-wide cells (a centre's neighbours lie in its cell and the 8 around it)."""
    wide = 1 << 32

    def key(cells: np.ndarray) -> np.ndarray:
        return cells[..., 0] * wide + cells[..., 1]

    cell = np.floor(points / radius).astype(np.int64)
    order = np.argsort(key(cell))
    sorted_keys = key(cell)[order]
    around = np.array([(dx, dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1)], dtype=np.int64)
    probe = key(np.floor(centres / radius).astype(np.int64)[:, None, :] + around).ravel()  # [C * 9]
    lo = np.searchsorted(sorted_keys, probe)
    count = np.searchsorted(sorted_keys, probe, side="right") - lo
    owner = np.repeat(np.repeat(np.arange(len(centres)), 9), count)
    start = np.repeat(lo, count) + np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)
    rows = order[start]
    d = points[rows] - centres[owner]
    inside = d[:, 0] ** 2 + d[:, 1] ** 2 <= radius * radius
    return owner[inside], rows[inside]


def bench_sensing(scenario, seed: int, state: str, egos: int, steps: int, radius: float, design: str) -> dict:
    """The sensing alone (no recorder): ``context`` or ``all_positions`` (see the module doc)."""
    import itertools
    import operator

    from fltp.cosim.driver import SumoDriver

    drv = SumoDriver(scenario, seed=seed, extra_args=("--load-state", state))
    drv.start()
    sumo, tc = drv.sumo, drv.sumo.constants
    for _ in range(PREROLL_STEPS):
        drv.step()
    variables = [tc.VAR_POSITION, tc.VAR_ANGLE]
    cars = [v for v in sumo.vehicle.getIDList() if sumo.vehicle.getVehicleClass(v) == "passenger"][:egos]
    if design == "context":
        for ego in cars:
            sumo.vehicle.subscribeContext(ego, tc.CMD_GET_VEHICLE_VARIABLE, radius, variables)
            sumo.vehicle.subscribeContext(ego, tc.CMD_GET_PERSON_VARIABLE, radius, variables)
    else:
        for vid in sumo.vehicle.getIDList():
            sumo.vehicle.subscribe(vid, variables)
        for pid in sumo.person.getIDList():
            sumo.person.subscribe(pid, variables)
    get_pos, get_angle = operator.itemgetter(tc.VAR_POSITION), operator.itemgetter(tc.VAR_ANGLE)
    seen = [0]

    def run() -> None:
        for _ in range(steps):
            drv.step()
            if design == "context":
                results = [sumo.vehicle.getContextSubscriptionResults(e) for e in cars]
                seen[0] += sum(map(len, results))
                continue
            for vid in sumo.simulation.getDepartedIDList():
                sumo.vehicle.subscribe(vid, variables)
            for pid in sumo.simulation.getDepartedPersonIDList():
                sumo.person.subscribe(pid, variables)
            vehicles, persons = sumo.vehicle.getAllSubscriptionResults(), sumo.person.getAllSubscriptionResults()
            values = list(itertools.chain(vehicles.values(), persons.values()))
            xy = np.fromiter(itertools.chain.from_iterable(map(get_pos, values)), np.float64, 2 * len(values))
            np.fromiter(map(get_angle, values), np.float64, len(values))
            xy = xy.reshape(-1, 2)
            row = {vid: i for i, vid in enumerate(vehicles)}
            centres = xy[[row[e] for e in cars if e in row]]
            seen[0] += grid_neighbours(xy, centres, radius)[0].size

    wall, cpu = _timed(run)
    drv.close()
    return {"wall_s": wall, "cpu_s": cpu, "rows_per_step": seen[0] / steps}


def bench_fleet(
    scenario_dir: str, seed: int, state: str, egos: int, steps: int, workers: int, collect: bool, breakdown: bool = False,
    radius: float = 50.0,
) -> dict:
    from fltp.cosim.fleet import Fleet
    from fltp.cosim.schema import FleetConfig

    cfg = FleetConfig(scenario_dir, egos=egos, seed=seed, workers=workers, schedule=False, radius=radius,
                      sumo_args=("--load-state", state))
    fleet = Fleet(cfg)
    fleet.start()
    windows: list = []
    if collect:
        def submit(ws):  # set the windows aside: the recording cost alone
            windows.extend(ws)
            fut: Future = Future()
            fut.set_result([])
            return fut

        fleet._extractor.submit = submit  # type: ignore[method-assign]
    sumo = fleet.driver.sumo
    cars = [v for v in sumo.vehicle.getIDList() if sumo.vehicle.getVehicleClass(v) == "passenger"]
    fleet.equip(cars[:egos])
    fleet.advance(PREROLL_STEPS * 0.1)
    windows.clear()
    active = len(fleet._recorder.active)
    parts: dict[str, float] = {}
    original_get = sumo.vehicle.getContextSubscriptionResults
    if breakdown:  # CPU time per part; the wrappers cost a few microseconds per step
        rec = fleet._recorder

        def timed(name, fn):
            parts[name] = 0.0

            def wrapper(*a, **k):
                c = time.process_time()
                out = fn(*a, **k)
                parts[name] += time.process_time() - c
                return out

            return wrapper

        sumo.vehicle.getContextSubscriptionResults = timed("libsumo_results", sumo.vehicle.getContextSubscriptionResults)
        rec.record = timed("record_total", rec.record)
        rec.windows = timed("window_cutting", rec.windows)
        fleet.driver.step = timed("sumo_step", fleet.driver.step)
    holder = {}
    wall, cpu = _timed(lambda: holder.update(u=fleet.advance(steps * 0.1)))
    vehicles = fleet.num_vehicles
    fleet.close()
    if breakdown:
        sumo.vehicle.getContextSubscriptionResults = original_get
    return {"wall_s": wall, "cpu_s": cpu, "egos": active, "windows": windows,
            "scenes": holder["u"].total_new_scenes, "vehicles_end": vehicles,
            "parts_ms": {k: 1000 * v / steps for k, v in parts.items()}}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--json", required=True, help="write the results here")
    ap.add_argument("--egos", type=int, default=50)
    ap.add_argument("--steps", type=int, default=300, help="timed steps (0.1 s each) per run")
    ap.add_argument("--rounds", type=int, default=5, help="alternating bare/recording runs")
    ap.add_argument("--warmup", type=int, default=1800, help="steps before the saved state (fills the network)")
    ap.add_argument("--demand", type=float, default=10.0, help="demand scale of the generated grid")
    ap.add_argument("--size", type=int, default=10, help="grid junctions per side")
    ap.add_argument("--workers", type=int, default=1, help="extraction processes in the full run (0: skip it)")
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--radius", type=float, default=50.0, help="sensing radius of every ego (m)")
    args = ap.parse_args(argv)
    torch.set_num_threads(1)

    from fltp.cosim.driver import SumoDriver
    from fltp.cosim.extract import windows_to_scenes
    from fltp.cosim.fleet import lane_map_for
    from fltp.fl.experiments.run_dir import cpu_model
    from fltp.scenarios.generate import generate

    with tempfile.TemporaryDirectory(prefix="fltp-bench-") as tmp:
        scen_dir = os.path.join(tmp, "bench")
        scenario = generate("grid", args.seed, scen_dir, duration=900.0, demand=args.demand, size=args.size)
        state = os.path.join(tmp, "state.xml.gz")
        with SumoDriver(scenario, seed=args.seed) as drv:
            for _ in range(args.warmup):
                drv.step()
            drv.sumo.simulation.saveState(state)
        bare, rec, context, all_positions = [], [], [], []
        for _ in range(args.rounds):
            bare.append(bench_bare(scenario, args.seed, state, args.steps))
            rec.append(bench_fleet(scen_dir, args.seed, state, args.egos, args.steps, workers=0, collect=True, radius=args.radius))
            context.append(bench_sensing(scenario, args.seed, state, args.egos, args.steps, args.radius, "context"))
            all_positions.append(bench_sensing(scenario, args.seed, state, args.egos, args.steps, args.radius, "all_positions"))
        parts = bench_fleet(scen_dir, args.seed, state, args.egos, args.steps, 0, True, breakdown=True, radius=args.radius)["parts_ms"]
        full = None
        if args.workers > 0:
            full = bench_fleet(scen_dir, args.seed, state, args.egos, args.steps, workers=args.workers, collect=False, radius=args.radius)
        windows = rec[-1]["windows"]
        lane_map = lane_map_for(scenario)
        holder = {}
        ext_wall, ext_cpu = _timed(lambda: holder.update(s=windows_to_scenes(windows, lane_map, scenario.label)))
        scenes = holder["s"]

    def med(runs: list[dict], key: str) -> float:
        return statistics.median(r[key] for r in runs)

    n = args.steps
    result = {
        "vehicles": bare[0]["vehicles"],
        "vehicles_end": rec[-1]["vehicles_end"],
        "egos": rec[-1]["egos"],
        "radius_m": args.radius,
        "steps": n,
        "rounds": args.rounds,
        "bare_step_ms": 1000 * med(bare, "wall_s") / n,
        "recording_step_ms": 1000 * med(rec, "wall_s") / n,
        "recording_overhead_ratio": med(rec, "wall_s") / med(bare, "wall_s"),
        "recording_overhead_ratio_cpu": med(rec, "cpu_s") / med(bare, "cpu_s"),
        "recording_overhead_ratios_per_round": [r["wall_s"] / b["wall_s"] for b, r in zip(bare, rec)],
        "recording_overhead_ratio_of_minima": min(r["wall_s"] for r in rec) / min(b["wall_s"] for b in bare),
        "sensing_overhead_ratio": {
            "context": med(context, "wall_s") / med(bare, "wall_s"),
            "all_positions": med(all_positions, "wall_s") / med(bare, "wall_s"),
        },
        "sensing_overhead_ratio_cpu": {
            "context": med(context, "cpu_s") / med(bare, "cpu_s"),
            "all_positions": med(all_positions, "cpu_s") / med(bare, "cpu_s"),
        },
        "sensing_rows_per_step": {"context": context[-1]["rows_per_step"], "all_positions": all_positions[-1]["rows_per_step"]},
        "recording_breakdown_cpu_ms_per_step": {
            "bare_sumo_step": 1000 * med(bare, "cpu_s") / n,
            "sumo_step_with_subscriptions": parts["sumo_step"],
            "libsumo_subscription_results_to_python": parts["libsumo_results"],
            "fltp_recording_numpy": parts["record_total"] - parts["libsumo_results"],
            "fltp_window_cutting": parts["window_cutting"],
        },
        "full_step_ms": 1000 * full["wall_s"] / n if full else None,
        "full_overhead_ratio": full["wall_s"] / med(bare, "wall_s") if full else None,
        "full_workers": args.workers,
        "full_scenes": full["scenes"] if full else None,
        "windows_recorded": len(windows),
        "scene_extraction_per_s": len(scenes) / ext_cpu if ext_cpu > 0 else None,
        "scene_extraction_per_s_wall": len(scenes) / ext_wall if ext_wall > 0 else None,
        "extraction_scenes": len(scenes),
        "mean_agents": sum(s.num_agents for s in scenes) / max(len(scenes), 1),
        "mean_lane_vectors": sum(s.num_lanes for s in scenes) / max(len(scenes), 1),
        "cpu_count": os.cpu_count(),
        "cpu_model": cpu_model(),
        "load_average_1min": os.getloadavg()[0],
        "note": (
            "bare and recording alternate from one saved SUMO state; ratios are of the medians (wall "
            "clock; *_cpu: this process's CPU time). recording = stepping + context subscriptions + numpy "
            "recording + window cutting; scene extraction is timed separately in one process (per core: "
            "CPU time); full = the fleet as the FL loop runs it, extracting in worker processes"
        ),
    }
    publish(result, args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
