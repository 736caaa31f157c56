#!/usr/bin/env python3
"""Benchmark Argoverse 2 preprocessing on generated scenarios in the released layout.

Writes scenarios (tests/av2_fixtures.py: ~50 tracks over 110 steps and ~150 lane segments
of 3-11 boundary points each, six cities), then times ``fltp.fl.experiments.data.av2.prepare`` on one
worker and one thread (``scenes_per_s_per_core``, wall time: parquet, map JSON,
centerlines, lane query and scene, shard writing included; ``scenes_per_cpu_s``, the same
over the process's CPU time, which a busy machine inflates less) and the stages of one
scene. The timed run is repeated (``--repeat``) and the median reported beside every run,
since one pass over a few hundred files moves by 20% on a shared machine; the load average
is recorded beside the figures: compare wall times only from runs on an idle machine.

    tools/bench_av2.py --scenes 300 --json OUT.json
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests"))

from av2_fixtures import CITIES, make_dataset
from results import publish


def stage_times(folders: list[Path]) -> dict[str, float]:
    """Mean milliseconds per scenario of each stage, and the scenes' mean sizes."""
    from fltp.fl.experiments.data.av2 import read_scenario, scenario_paths, scene_from_scenario
    from fltp.fl.experiments.data.av2_map import read_log_map

    t_parquet = t_map = t_scene = 0.0
    scenes = []
    for folder in folders:  # interleaved, so that a change in the machine's load hits all alike
        parquet, map_json = scenario_paths(folder)
        t0 = time.perf_counter()
        read_scenario(parquet)
        t1 = time.perf_counter()
        read_log_map(map_json)
        t2 = time.perf_counter()
        scenes.append(scene_from_scenario(folder))
        t3 = time.perf_counter()
        t_parquet, t_map, t_scene = t_parquet + t1 - t0, t_map + t2 - t1, t_scene + t3 - t2
    n = len(folders)
    return {
        "parquet_read_ms": round(1e3 * t_parquet / n, 3),
        "map_read_ms": round(1e3 * t_map / n, 3),  # JSON, centerlines and turn directions
        "scene_total_ms": round(1e3 * t_scene / n, 3),  # both reads included
        "mean_agents": round(sum(s.num_agents for s in scenes) / n, 1),
        "mean_lane_vectors": round(sum(s.num_lanes for s in scenes) / n, 1),
        "mean_lane_actor_edges": round(sum(int(s.lane_actor_index.shape[1]) for s in scenes) / n, 1),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenes", type=int, default=300)
    parser.add_argument("--tracks", type=int, default=50, help="tracks per scenario")
    parser.add_argument("--segments", type=int, default=150, help="lane segments per scenario map")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--repeat", type=int, default=3, help="timed preparations of the whole split (median reported)")
    parser.add_argument("--json", default=None, help="write the figures here")
    parser.add_argument("--dir", default=None, help="work folder (default: a temporary one, removed)")
    args = parser.parse_args(argv)

    import torch
    from fltp.fl.experiments.data.av2 import prepare, scene_from_scenario, split_folders
    from fltp.fl.experiments.run_dir import cpu_model

    torch.set_num_threads(1)
    work = Path(args.dir) if args.dir else Path(tempfile.mkdtemp(prefix="bench-av2-"))
    try:
        root = work / "root"
        t0 = time.perf_counter()
        if not (root / "train").is_dir():
            per_city = [(c, args.scenes // len(CITIES) + (k < args.scenes % len(CITIES))) for k, c in enumerate(CITIES)]
            make_dataset(root, per_city, "train", seed=args.seed, num_tracks=args.tracks, num_segments=args.segments)
        t_gen = time.perf_counter() - t0
        folders = split_folders(root, "train")
        scene_from_scenario(folders[0])  # the one-off imports (pyarrow's pandas shim, msgspec) out of the timing
        load_before = os.getloadavg()[0]
        runs = []
        for _ in range(max(1, args.repeat)):
            shutil.rmtree(work / "cache", ignore_errors=True)  # time a whole run, not a resumed one
            os.sync()  # the last run's shards written back first, not during this one
            cpu0 = time.process_time()
            report = prepare(root, "train", work / "cache", workers=1, shard_size=100, progress=False)
            runs.append((report.seconds, time.process_time() - cpu0))
        serial_s, cpu_s = statistics.median(r[0] for r in runs), statistics.median(r[1] for r in runs)
        load_after = os.getloadavg()[0]
        stages = stage_times(folders[: min(100, len(folders))])  # after: as a user's prepare, the runs start first
        result = {
            "benchmark": "av2_prepare",
            "scenes": report.scenes,
            "tracks_per_scenario": args.tracks,
            "segments_per_scenario": args.segments,
            "scenario_mb": round(sum(f.stat().st_size for d in folders for f in d.iterdir()) / len(folders) / 2**20, 3),
            "cpu": cpu_model(),
            "cpu_count": os.cpu_count(),
            "load_average_1min": [round(load_before, 2), round(load_after, 2)],
            "threads": 1,
            "generate_s": round(t_gen, 2),
            "repeat": len(runs),
            "serial_s": round(serial_s, 3),  # the median run's
            "scenes_per_s_per_core": round(report.scenes / serial_s, 1),
            "scenes_per_s_per_core_runs": [round(report.scenes / r[0], 1) for r in runs],
            "cpu_s": round(cpu_s, 3),  # this process's CPU time: what a core of its own would take
            "scenes_per_cpu_s": round(report.scenes / cpu_s, 1),
            "target_scenes_per_s_per_core": 100,
            "stages": stages,
            "cache_mb": round(sum(p.stat().st_size for p in (work / "cache").glob("*.npz")) / 2**20, 2),
        }
    finally:
        if not args.dir:
            shutil.rmtree(work, ignore_errors=True)
    publish(result, args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
