#!/usr/bin/env python3
"""Benchmark Argoverse v1.1 preprocessing on generated files in the v1.1 layout.

Writes a dataset (tests/argoverse_fixtures.py: both cities, road-grid maps of about 10,000
lanes each, sequences of 5-40 tracks over 50 timestamps), then times ``prepare`` on one
worker (``scenes_per_s_per_core``, after the one-time map load; HiVT's serial preprocessing
does about 20) and on all cores, and the stages of one scene on one core. Compare figures only from one run on an
otherwise idle machine.

    tools/bench_argoverse.py --scenes 1000 --json OUT.json
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests"))

from argoverse_fixtures import grid_lanes, scene_rows, write_csv, write_map
from results import publish

SPACING = 100.0  # m between roads: with a 30 m spread of the tracks, about as many lane
# vectors per scene as Argoverse has (150-600 in most scenes)


def make_bench_dataset(root: Path, scenes: int, extent: float, seed: int) -> None:
    import numpy as np

    for k, city in enumerate(("PIT", "MIA")):
        write_map(root / "map_files", city, grid_lanes(extent=extent, spacing=SPACING, seed=seed + k), seed=seed + k)
    rng = np.random.default_rng(seed)
    for i in range(scenes):
        city = ("PIT", "MIA")[i % 2]
        rows = scene_rows(rng, city, 50, (5, 40), extent, spacing=SPACING, spread=30.0)
        write_csv(root / "train" / "data" / f"{i + 1}.csv", rows)


def stage_times(root: Path, files: list[Path]) -> dict[str, float]:
    """Mean milliseconds per scene of each stage, on this process."""
    from fltp.fl.experiments.data import read_sequence, scene_from_csv
    from fltp.fl.experiments.data.argoverse import load_maps_present
    from fltp.model import save_scenes

    t0 = time.perf_counter()
    maps = load_maps_present(root / "map_files")
    t_maps = time.perf_counter() - t0
    t_read = t_scene = 0.0
    scenes = []
    for f in files:  # interleaved, so that a change in the machine's load hits both alike
        t0 = time.perf_counter()
        read_sequence(f)
        t1 = time.perf_counter()
        scenes.append(scene_from_csv(f, maps))
        t_read += t1 - t0
        t_scene += time.perf_counter() - t1
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        save_scenes(Path(tmp) / "s.npz", scenes)
        t_save = time.perf_counter() - t0
    n = len(files)
    return {
        "map_load_s": round(t_maps, 3),
        "csv_read_ms": round(1e3 * t_read / n, 3),
        "scene_total_ms": round(1e3 * t_scene / n, 3),  # CSV read included
        "shard_write_ms": round(1e3 * t_save / n, 3),
        "mean_agents": round(sum(s.num_agents for s in scenes) / n, 1),
        "mean_lane_vectors": round(sum(s.num_lanes for s in scenes) / n, 1),
        "mean_lane_actor_edges": round(sum(int(s.lane_actor_index.shape[1]) for s in scenes) / n, 1),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenes", type=int, default=1000)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--extent", type=float, default=2000.0, help="map side (m); 2000 gives ~8,400 lanes per city")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", default=None, help="write the figures here")
    parser.add_argument("--dir", default=None, help="work folder (default: a temporary one, removed)")
    args = parser.parse_args(argv)

    import torch
    from fltp.fl.experiments.data import prepare

    torch.set_num_threads(1)
    work = Path(args.dir) if args.dir else Path(tempfile.mkdtemp(prefix="bench-argoverse-"))
    try:
        root = work / "root"
        t0 = time.perf_counter()
        if not (root / "train" / "data").is_dir():
            make_bench_dataset(root, args.scenes, args.extent, args.seed)
        t_gen = time.perf_counter() - t0
        files = sorted((root / "train" / "data").glob("*.csv"))
        stages = stage_times(root, files[: min(200, len(files))])

        # work is shared out by shard: enough shards that every worker has some
        shard_size = max(1, min(2000, -(-len(files) // (4 * args.workers))))
        for old in work.glob("cache-*"):
            shutil.rmtree(old)  # time whole runs, not resumed ones
        # separate folders even for --workers 1: a shared one would be reused, not timed
        serial = prepare(root, "train", work / "cache-serial", workers=1, shard_size=shard_size, progress=False)
        parallel = prepare(root, "train", work / f"cache-parallel-{args.workers}", workers=args.workers,
                           shard_size=shard_size, progress=False)
        result = {
            "benchmark": "argoverse_prepare",
            "scenes": serial.scenes,
            "cpu_count": os.cpu_count(),
            "lanes_per_city": len(json.loads((root / "map_files" / "PIT_10314_tableidx_to_laneid_map.json").read_text())),
            "shard_size": shard_size,
            "generate_s": round(t_gen, 2),
            "serial_s": round(serial.seconds, 3),
            "map_load_s": round(serial.map_load_s, 3),
            "scenes_per_s_per_core": round(serial.scenes_per_s, 1),
            "workers": parallel.workers,
            "parallel_s": round(parallel.seconds, 3),
            "scenes_per_s": round(parallel.scenes_per_s, 1),
            "hivt_serial_scenes_per_s": 20,
            "target_scenes_per_s_per_core": 100,
            "stages": stages,
            "cache_mb": round(sum(p.stat().st_size for p in (work / "cache-serial").glob("*.npz")) / 2**20, 2),
        }
    finally:
        if not args.dir:
            shutil.rmtree(work, ignore_errors=True)
    publish(result, args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
