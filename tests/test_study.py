"""fltp study: the statistics against scipy, the spec's checks, the pairing, resume after a
kill, the shipped quick study end to end."""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from fltp.fl.cli.main import main
from fltp.fl.experiments.study import Study, StudySpecError, parse_spec, stats
from fltp.fl.experiments.study.spec import load_spec_text
from scipy import stats as sps

ROOT = Path(__file__).resolve().parents[1]

SYNTHETIC = """
[data]
source = "synthetic"
clients = 4
scenes_min = 4
scenes_max = 8
validation_scenes = 8

[model]
preset = "hivt64"
embed_dim = 16
num_heads = 2
num_temporal_layers = 1
num_global_layers = 1

[fl]
rounds = 2
f1 = 0.5
f2 = 1.0
epochs = 1
batch_size = 8

[study]
seeds = 2
strategies = ["fltp", "alfltp-au", "constant_velocity"]
"""


# ----------------------------------------------------------------------------- statistics


def test_t_interval_is_scipys():
    x = [2.0, 3.5, 1.0, 4.0, 2.5]
    got = stats.t_interval(x)
    low, high = sps.t.interval(0.95, 4, loc=np.mean(x), scale=sps.sem(x))
    assert (got.mean, got.low, got.high, got.n) == pytest.approx((2.6, low, high, 5))
    assert math.isnan(stats.t_interval([1.0]).low) and stats.t_interval([]).n == 0


def test_bootstrap_is_seeded_and_is_scipys_percentile_bootstrap():
    x = [0.3, -0.1, 0.5, 0.2, 0.4, 0.0]
    a, b = stats.bootstrap_interval(x, seed=7), stats.bootstrap_interval(x, seed=7)
    assert a == b
    ref = sps.bootstrap((np.array(x),), np.mean, n_resamples=stats.BOOTSTRAP_RESAMPLES, method="percentile",
                        rng=np.random.default_rng(7)).confidence_interval
    assert (a.low, a.high) == pytest.approx((ref.low, ref.high))
    assert a.low < np.mean(x) < a.high


def test_wilcoxon_and_its_floor_with_few_pairs():
    d = [0.5, 0.2, -0.1, 0.7, 0.3, 0.9]
    assert stats.wilcoxon_p(d) == pytest.approx(sps.wilcoxon(d).pvalue)
    # five pairs of one sign: the exact two-sided test cannot go below 2 / 2^5
    assert stats.wilcoxon_p([1, 2, 3, 4, 5]) == pytest.approx(0.0625) == stats.smallest_wilcoxon_p(5)
    assert stats.wilcoxon_p([0.0, 0.0, 0.0]) == 1.0 and math.isnan(stats.wilcoxon_p([1.0]))


def test_holm_by_hand():
    # sorted 0.01, 0.03, 0.04 -> 3*0.01, max(0.03, 2*0.03), max(0.06, 1*0.04)
    assert stats.holm([0.04, 0.01, 0.03]) == pytest.approx([0.06, 0.03, 0.06])
    out = stats.holm([0.5, float("nan"), 0.4])
    assert out[0] == pytest.approx(0.8) and math.isnan(out[1]) and out[2] == pytest.approx(0.8)


def test_gini_by_hand():
    assert stats.gini([3, 3, 3]) == 0.0
    assert stats.gini([0, 0, 6]) == pytest.approx(2 / 3)  # (n - 1) / n: one client takes every turn
    assert math.isnan(stats.gini([0, 0]))


# ----------------------------------------------------------------------------- the spec


def _spec(text: str = SYNTHETIC):
    return load_spec_text(text, "spec.toml")


@pytest.mark.parametrize("change, message", [
    ('strategies = ["fltp", "alfltp-au", "constant_velocity"]', None),
    ("strategies = []", "[study] strategies: an empty or missing list"),
])
def test_the_spec_parses_and_refuses_an_empty_strategy_list(change, message):
    text = SYNTHETIC.replace('strategies = ["fltp", "alfltp-au", "constant_velocity"]', change)
    if message is None:
        assert [e.label for e in _spec(text).strategies] == ["FLTP", "ALFLTP-AU", "Constant velocity"]
    else:
        with pytest.raises(StudySpecError, match=message.replace("[", r"\[").replace("]", r"\]")):
            _spec(text)


@pytest.mark.parametrize("extra, key", [
    ("seeds = [1, 2, 1]", "[study] seeds: [1] repeated"),
    ("[study.factors]\nsensing = [30, 50]", "[study.factors] sensing: unknown factor"),
    ("[study.factors]\navailability = [0.0, 0.2]", "the factor 'unresponsive'"),
    ("[study.factors]\ndrift = [\"none\", \"wild\"]", "level 'wild' is not one of none, mild, strong"),
    ("[study.factors]\nfl.seed = [1, 2]", "seeds are set by [study] seeds"),
    ("[study.factors]\nfl.roundz = [1, 2]", "unknown key 'roundz' in [fl]; did you mean 'rounds'?"),
    ("reference = \"FLPT\"", "reference 'FLPT' is not a strategy label; did you mean 'FLTP'?"),
    ("sedes = 3", "[study]: unknown key 'sedes'; did you mean 'seeds'?"),
])
def test_bad_specs_name_the_key(extra, key):
    text = SYNTHETIC.replace("seeds = 2\n", "") if extra.startswith("seeds") else SYNTHETIC
    with pytest.raises(StudySpecError) as info:
        _spec(text + extra + "\n")
    assert key in str(info.value)


def test_a_bad_spec_is_one_line_and_writes_nothing(tmp_path, capsys):
    spec = tmp_path / "bad.toml"
    spec.write_text(SYNTHETIC + "[study.factors]\nsensing = [30, 50]\n")
    assert main(["study", str(spec), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("fltp: error: [study.factors] sensing: unknown factor")
    assert not (tmp_path / "out").exists()


def test_cells_share_a_recording_when_only_the_fleet_table_matters():
    text = """
[cosim]
scenario = "grid"
egos = 4
duration = 60.0
[data]
source = "sumo"
[fl]
rounds = 1
[study]
seeds = [0, 1]
strategies = ["fltp", "local_only"]
[study.factors]
unresponsive = [0.0, 0.5]
egos = [4, 6]
"""
    spec = _spec(text)
    runs = spec.runs("rec")
    assert len(runs) == 4 * 2 * 2
    by_pair: dict = {}
    for r in runs:
        by_pair.setdefault(r.pair_key, set()).add(r.recording)
    assert all(len(v) == 1 for v in by_pair.values())  # every strategy of a (cell, seed): one recording
    recordings = {r.recording for r in runs}
    assert len(recordings) == 2 * 2  # seeds x egos; the unresponsive levels share the fleets
    first = next(r for r in runs if r.cell.name == "unresponsive=0.5,egos=6" and r.seed == 1)
    assert first.doc["cosim"]["egos"] == 6 and first.doc["cosim"]["seed"] == 1 and first.doc["fl"]["unresponsive"] == 0.5
    assert first.doc["data"]["dir"] == first.recording and first.doc["data"]["seed"] == 1


def test_drift_levels_scale_the_schedule():
    text = SYNTHETIC.replace("[data]", "[cosim]\nscenario = \"grid\"\negos = 4\n\n[data]").replace(
        'source = "synthetic"', 'source = "sumo"') + "[study.factors]\ndrift = [\"none\", \"mild\", 2.0]\n"
    strengths = sorted({r.doc["cosim"]["schedule_strength"] for r in _spec(text).runs("rec")})
    assert strengths == [0.0, 0.5, 2.0]


# ----------------------------------------------------------------------------- running


def test_a_synthetic_study_is_paired_and_resumes_without_redoing_runs(tmp_path):
    spec_file = tmp_path / "study.toml"
    spec_file.write_text(SYNTHETIC)
    out = tmp_path / "study"
    assert main(["--quiet", "study", str(spec_file), "--out", str(out)]) == 0
    manifest = json.loads((out / "study.json").read_text())
    assert [r["status"] for r in manifest["runs"]] == ["done"] * 6
    pairs = manifest["pairing"]["pairs"]
    assert manifest["pairing"]["paired"] and manifest["pairing"]["seeds_distinct"]
    assert all(len(p["validation_fingerprints"]) == 1 for p in pairs)
    assert pairs[0]["validation_fingerprints"] != pairs[1]["validation_fingerprints"]
    # the fingerprints come from the runs themselves
    for r in manifest["runs"]:
        run_manifest = json.loads((out / "runs" / r["run_id"] / "manifest.json").read_text())
        pair = next(p for p in pairs if p["seed"] == r["seed"])
        assert run_manifest["data"]["validation_fingerprint"] == pair["validation_fingerprints"][0]
    marker = out / "runs" / manifest["runs"][0]["run_id"] / "study_run.json"
    before = marker.stat().st_mtime_ns
    assert main(["--quiet", "study", str(spec_file), "--out", str(out)]) == 0
    assert marker.stat().st_mtime_ns == before  # finished runs are skipped
    summary = __import__("pandas").read_csv(out / "summary.csv")
    assert {"label", "cell", "metric", "round", "mean", "ci_low", "ci_high", "n"} <= set(summary.columns)
    assert set(summary["n"]) == {2}
    # a changed spec is refused, naming the change
    spec_file.write_text(SYNTHETIC.replace("rounds = 2", "rounds = 3"))
    assert main(["study", str(spec_file), "--out", str(out)]) == 2


def _wait_for(path_glob: Path, pattern: str, timeout: float) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if list(path_glob.glob(pattern)):
            return True
        time.sleep(0.2)
    return False


@pytest.mark.slow
def test_the_quick_study_end_to_end_killed_and_resumed(tmp_path):
    """examples/study_quick.toml with two workers, SIGKILLed once its first run finished, then
    resumed: finished runs are kept, the rest complete, the report has every section."""
    out = tmp_path / "quick"
    cmd = [sys.executable, "-m", "fltp.fl.cli.main", "--quiet", "study", str(ROOT / "examples" / "study_quick.toml"),
           "--out", str(out), "--workers", "2"]
    env = {**os.environ, "FLWR_TELEMETRY_ENABLED": "0"}
    proc = subprocess.Popen(cmd, start_new_session=True, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        assert _wait_for(out / "runs", "*/seed*/*/study_run.json", 240), "no run finished in time"
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    kept = {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/seed*/*/study_run.json")}
    assert kept
    done = subprocess.run(cmd, check=False, env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    assert all(p.stat().st_mtime_ns == t for p, t in kept.items())
    manifest = json.loads((out / "study.json").read_text())
    assert len(manifest["runs"]) == 24 and all(r["status"] == "done" for r in manifest["runs"])
    assert manifest["pairing"]["paired"] and manifest["pairing"]["seeds_distinct"]
    report = (out / "study.md").read_text()
    for section in ("## Results", "## Paired differences", "## Claims", "## Participation and selection"):
        assert section in report
    assert "FL beats local-only" in report and "Constant velocity" in report
    for name in ("runs.csv", "summary.csv", "paired.csv", "participation.csv", "plots/forest.png"):
        assert (out / name).is_file(), name


@pytest.mark.slow
def test_the_ray_executor_runs_a_study(tmp_path):
    pytest.importorskip("ray")
    spec_file = tmp_path / "study.toml"
    spec_file.write_text(SYNTHETIC.replace("seeds = 2", "seeds = 1"))
    out = tmp_path / "ray"
    assert main(["--quiet", "study", str(spec_file), "--out", str(out), "--executor", "ray"]) == 0
    manifest = json.loads((out / "study.json").read_text())
    assert [r["status"] for r in manifest["runs"]] == ["done"] * 3


def test_spec_survives_a_round_trip_through_the_stored_toml(tmp_path):
    import tomli_w

    spec = _spec()
    study = Study(spec, tomli_w.dumps(__import__("tomllib").loads(SYNTHETIC)), tmp_path / "s")
    study.out.mkdir()
    (study.out / "study.toml").write_text(study.spec_text)
    study.check_folder()  # the same spec: accepted
    assert parse_spec(__import__("tomllib").loads(study.spec_text)).labels == spec.labels


def test_an_argoverse_study_makes_one_partition_per_scheme_and_seed(tmp_path):
    from argoverse_fixtures import make_dataset
    from fltp.fl.experiments.data import prepare

    root = make_dataset(tmp_path / "av", {"train": 16, "val": 4}, tracks=(3, 8))
    for split in ("train", "val"):
        prepare(root, split, tmp_path / f"cache-{split}", workers=1, shard_size=8, progress=False)
    text = SYNTHETIC.replace(
        'source = "synthetic"\nclients = 4\nscenes_min = 4\nscenes_max = 8\nvalidation_scenes = 8',
        f'source = "argoverse"\nclients = 4\ncache = "{tmp_path / "cache-train"}"\n'
        f'validation_cache = "{tmp_path / "cache-val"}"',
    ).replace("seeds = 2", "seeds = 1").replace("rounds = 2", "rounds = 1")
    spec_file = tmp_path / "study.toml"
    spec_file.write_text(text + '[study.factors]\npartition = ["city", "dirichlet:2.0"]\n')
    out = tmp_path / "study"
    assert main(["--quiet", "study", str(spec_file), "--out", str(out)]) == 0
    manifest = json.loads((out / "study.json").read_text())
    assert [r["status"] for r in manifest["runs"]] == ["done"] * 6
    made = sorted(p.relative_to(out / "partitions").as_posix() for p in (out / "partitions").rglob("*.json"))
    assert made == ["partition-city/seed0.json", "partition-dirichlet-2.0/seed0.json"]
    city = json.loads((out / "partitions" / "partition-city" / "seed0.json").read_text())
    assert city["scheme"] == "city" and len(city["clients"]) == 4
    with pytest.raises(StudySpecError, match="partitions are of Argoverse data"):
        _spec(SYNTHETIC + '[study.factors]\npartition = ["city"]\n')
