"""docs/benchmarks.md is what tools/bench_docs.py makes of the JSON files beside it, and every
file names its CPU and when it was measured."""

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_the_benchmark_page_is_generated_from_the_json_files():
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "bench_docs.py"), "--check"],
                          capture_output=True, text=True, check=False)
    assert proc.returncode == 0, proc.stderr


def test_every_benchmark_file_names_its_cpu_and_its_time():
    for path in sorted((ROOT / "docs" / "bench").glob("*.json")):
        doc = json.loads(path.read_text())
        assert isinstance(doc.get("cpu"), str) and doc["cpu"], path.name
        assert isinstance(doc.get("measured"), str), path.name


def test_every_benchmark_file_is_shown():
    sys.path.insert(0, str(ROOT / "tools"))
    try:
        import bench_docs
    finally:
        sys.path.remove(str(ROOT / "tools"))
    shown = {p.name for b in bench_docs.BENCHMARKS for p in (ROOT / "docs" / "bench").glob(b.files)}
    assert shown == {p.name for p in (ROOT / "docs" / "bench").glob("*.json")}
