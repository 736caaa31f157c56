"""The study runner's own cost: the quick study with --workers 1 and --workers 2 (one torch
thread per run in both) on this machine, one after the other in one process.

* ``parallel_efficiency``: (wall time with 1 worker / wall time with 2) / 2;
* ``overhead_ratio``: the 1-worker study's wall time / the sum of its runs' own wall times
  (what the study adds: recordings, scheduling, manifests, the report).

    python tools/bench_study.py --json docs/bench/study.json
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from results import publish

ROOT = Path(__file__).resolve().parents[1]


def _study(spec: Path, out: Path, workers: int) -> dict:
    cmd = [sys.executable, "-m", "fltp.fl.cli.main", "--quiet", "study", str(spec), "--out", str(out),
           "--workers", str(workers), "--threads", "1"]
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    manifest = json.loads((out / "study.json").read_text())
    runs = [r["seconds"] for r in manifest["runs"] if r["status"] == "done"]
    recordings = [json.loads(p.read_text())["seconds"] for p in (out / "recordings").glob("*/study_recording.json")]
    return {"workers": workers, "wall_s": wall, "runs": len(runs), "runs_s": sum(runs), "recordings_s": sum(recordings),
            "paired": manifest["pairing"]["paired"]}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--spec", type=Path, default=ROOT / "examples" / "study_quick.toml")
    p.add_argument("--json", type=Path, help="write the figures here")
    args = p.parse_args(argv)
    from fltp.fl.experiments.run_dir import cpu_model

    with tempfile.TemporaryDirectory() as tmp:
        one = _study(args.spec, Path(tmp) / "w1", 1)
        two = _study(args.spec, Path(tmp) / "w2", 2)
    result = {
        "spec": str(args.spec.relative_to(ROOT)) if args.spec.is_relative_to(ROOT) else str(args.spec),
        "cpu": cpu_model(), "cpu_count": __import__("os").cpu_count(),
        "workers_1": one, "workers_2": two,
        "parallel_efficiency": (one["wall_s"] / two["wall_s"]) / 2,
        "overhead_ratio": one["wall_s"] / one["runs_s"],
        "quick_study_minutes_workers_2": two["wall_s"] / 60,
    }
    publish(result, args.json, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
