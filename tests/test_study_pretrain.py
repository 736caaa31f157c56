"""[study.pretrain] and [study] threads: one pretraining run per seed that every label of the
seed starts from, a refused overlap, the threads fixed by the spec, the dry run."""

from __future__ import annotations

import json

import pandas as pd
import pytest
import torch
from fltp.fl.cli.main import main
from fltp.fl.engine.checkpoint import checkpoint_path, load_checkpoint
from fltp.fl.experiments.study import Study, StudySpecError
from fltp.fl.experiments.study.spec import load_spec_text
from test_study import SYNTHETIC

PRETRAINED = SYNTHETIC + """
[study.pretrain]
rounds = 2
"""


def _init_of(run_dir):
    return json.loads((run_dir / "manifest.json").read_text())["init"]


def test_every_label_of_a_seed_starts_from_its_pretraining_run(tmp_path, monkeypatch):
    spec_file = tmp_path / "study.toml"
    spec_file.write_text(PRETRAINED)
    out = tmp_path / "study"
    assert main(["--quiet", "study", str(spec_file), "--out", str(out)]) == 0
    manifest = json.loads((out / "study.json").read_text())
    assert manifest["regime"] == "pretrained" and manifest["threads"] == 1
    assert [p["status"] for p in manifest["pretrain"]] == ["done", "done"]
    labels = {r["label"] for r in manifest["runs"]}
    assert labels == {"FLTP", "ALFLTP-AU", "Constant velocity", "Pretrained"}
    assert all(r["status"] == "done" for r in manifest["runs"])
    for seed in (0, 1):
        final = load_checkpoint(checkpoint_path(out / "pretrain" / f"seed{seed}"))["weights"]
        runs = [r for r in manifest["runs"] if r["seed"] == seed and r["label"] in ("FLTP", "ALFLTP-AU", "Pretrained")]
        inits = {_init_of(out / "runs" / r["run_id"])["fingerprint"] for r in runs}
        assert len(inits) == 1  # bit-identical start for every label of the seed
        from fltp.fl.engine.warm_start import weights_fingerprint

        assert inits == {weights_fingerprint(final)}
    a, b = ({_init_of(out / "runs" / r["run_id"])["fingerprint"] for r in manifest["runs"]
             if r["seed"] == s and r["label"] == "FLTP"} for s in (0, 1))
    assert a != b  # each seed its own pretraining
    # the pretrained label scores the start model: the federated runs' round 0 on the same scenes
    rounds = {r["label"]: pd.read_csv(out / "runs" / r["run_id"] / "rounds.csv") for r in manifest["runs"] if r["seed"] == 0}
    assert rounds["Pretrained"]["round"].tolist() == [0]
    assert rounds["Pretrained"]["val_min_fde"].iloc[0] == pytest.approx(rounds["FLTP"]["val_min_fde"].iloc[0])
    # the overlap check is kept with what it read; a resume on the same recordings trusts it
    assert len({p["disjoint_key"] for p in manifest["pretrain"]}) == 1 and manifest["pretrain"][0]["disjoint_key"]
    monkeypatch.setattr("fltp.fl.engine.clients.scene_digests", lambda *a, **k: pytest.fail("a resume hashed the scenes again"))
    assert main(["--quiet", "study", str(spec_file), "--out", str(out)]) == 0
    resumed = json.loads((out / "study.json").read_text())["pretrain"]
    assert [p["shared_validation_scenes"] for p in resumed] == [p["shared_validation_scenes"] for p in manifest["pretrain"]]


def test_a_pretraining_fleet_that_holds_validation_scenes_is_refused(tmp_path, capsys):
    from fltp.cosim.fleet import record_fleet
    from fltp.cosim.schema import FleetConfig

    recording = record_fleet(tmp_path / "rec", FleetConfig(scenario="grid", egos=6, seed=1), 40.0, progress=False)
    spec_file = tmp_path / "study.toml"
    spec_file.write_text(f"""
[data]
source = "sumo"
dir = "{recording}"
validation_fraction = 0.3
[fl]
rounds = 1
f1 = 0.5
epochs = 1
batch_size = 8
[model]
preset = "hivt64"
embed_dim = 16
num_heads = 2
num_temporal_layers = 1
num_global_layers = 1
[study]
seeds = 1
strategies = ["fltp", "constant_velocity"]
[study.pretrain]
dir = "{recording}"
rounds = 1
""")
    out = tmp_path / "study"
    assert main(["--quiet", "study", str(spec_file), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "shares" in err and str(recording) in err and "validation egos" in err
    assert not (out / "pretrain").exists() and not (out / "runs").exists()


def test_the_pretrained_label_needs_a_pretraining_table():
    with pytest.raises(StudySpecError, match=r"needs \[study.pretrain\]"):
        load_spec_text(SYNTHETIC.replace('"constant_velocity"]', '"constant_velocity", "pretrained"]'), "spec")
    with pytest.raises(StudySpecError, match="unknown key 'round'"):
        load_spec_text(SYNTHETIC + "\n[study.pretrain]\nround = 3\n", "spec")


def test_threads_are_the_specs_whatever_the_workers(tmp_path):
    spec = load_spec_text(SYNTHETIC.replace("seeds = 2", "seeds = 2\nthreads = 2"), "spec")
    study = Study(spec, "", tmp_path / "s")
    assert {t.threads for t in study.run_tasks()} == {2}
    with pytest.raises(StudySpecError, match="threads"):
        load_spec_text(SYNTHETIC.replace("seeds = 2", "seeds = 2\nthreads = 0"), "spec")


def test_a_resume_with_other_threads_is_refused(tmp_path):
    spec_file = tmp_path / "study.toml"
    spec_file.write_text(SYNTHETIC.replace("rounds = 2", "rounds = 1").replace("seeds = 2", "seeds = 1"))
    out = tmp_path / "study"
    assert main(["--quiet", "study", str(spec_file), "--out", str(out)]) == 0
    assert main(["--quiet", "study", str(spec_file), "--out", str(out), "--threads", "2"]) == 2


def test_workers_do_not_change_the_numbers(tmp_path):
    spec_file = tmp_path / "study.toml"
    spec_file.write_text(SYNTHETIC.replace('"alfltp-au", ', ""))
    for workers in ("1", "2"):
        assert main(["--quiet", "study", str(spec_file), "--out", str(tmp_path / workers), "--workers", workers]) == 0
    one, two = (pd.read_csv(tmp_path / w / "summary.csv") for w in ("1", "2"))
    timed = one["metric"].str.contains("seconds")  # wall clocks differ; every learned number must not
    assert timed.any() and len(one) == len(two)
    pd.testing.assert_frame_equal(one[~timed], two[~timed])


def test_the_dry_run_prints_and_writes_nothing(tmp_path, capsys):
    spec_file = tmp_path / "study.toml"
    spec_file.write_text(PRETRAINED)
    before = sorted(p.name for p in tmp_path.iterdir())
    assert main(["--quiet", "study", str(spec_file), "--out", str(tmp_path / "study"), "--dry-run"]) == 0
    printed = capsys.readouterr().out
    assert "8 runs (4 labels x 1 cells x 2 seeds)" in printed and "2 pretraining runs" in printed
    assert "estimated wall time" in printed
    assert sorted(p.name for p in tmp_path.iterdir()) == before
    assert torch.get_num_threads() >= 1
