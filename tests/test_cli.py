"""The fltp command line end to end on tiny inputs: configs, overrides, train, resume, report."""

import json
import os
import re
import sys

import pandas as pd
import pytest
from fltp.fl.cli.main import main
from fltp.fl.experiments.experiment import apply_overrides, load_config

TINY = [
    "--set", "data.clients=4", "--set", "data.scenes_min=4", "--set", "data.scenes_max=8",
    "--set", "data.validation_scenes=8",
    "--set", "model.embed_dim=16", "--set", "model.num_heads=2", "--set", "model.num_temporal_layers=1",
    "--set", "model.num_global_layers=1",
    "--set", "fl.rounds=2", "--set", "fl.f1=0.5", "--set", "fl.f2=1.0", "--set", "fl.epochs=1",
    "--set", "fl.batch_size=4", "--set", "fl.progress=false",
]


def test_version_and_help(capsys):
    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0
    assert capsys.readouterr().out.startswith("fltp ")
    with pytest.raises(SystemExit):
        main(["--help"])
    out = capsys.readouterr().out
    for command in ("train", "run", "demo", "report", "evaluate", "simulate", "scenarios", "argoverse", "av2", "model"):
        assert command in out


def test_command_sets_cpu_memory_defaults_but_keeps_the_users(monkeypatch):
    """The command enables torch's huge-page tensor allocation unless the user chose otherwise."""
    from fltp.model.memory import cpu_memory_env

    monkeypatch.delenv("THP_MEM_ALLOC_ENABLE", raising=False)
    with pytest.raises(SystemExit):
        main(["--version"])
    assert os.environ["THP_MEM_ALLOC_ENABLE"] == "1"
    monkeypatch.setenv("THP_MEM_ALLOC_ENABLE", "0")
    with pytest.raises(SystemExit):
        main(["--version"])
    assert os.environ["THP_MEM_ALLOC_ENABLE"] == "0"
    assert cpu_memory_env({"PATH": "/bin"})["PATH"] == "/bin"
    assert cpu_memory_env({"PATH": "/bin"})["THP_MEM_ALLOC_ENABLE"] == "1"
    assert cpu_memory_env({"THP_MEM_ALLOC_ENABLE": "0"})["THP_MEM_ALLOC_ENABLE"] == "0"


def test_overrides_parse_toml_values():
    doc = apply_overrides({"fl": {"rounds": 3}}, ["fl.rounds=7", "fl.strategy=alfltp", 'name="x y"', "fl.betas=[0.8, 0.9]"])
    assert doc == {"fl": {"rounds": 7, "strategy": "alfltp", "betas": [0.8, 0.9]}, "name": "x y"}


@pytest.mark.parametrize(
    "override, message",
    [
        ("fl.roundz=3", "did you mean 'rounds'"),
        ("flx.rounds=3", "did you mean 'fl'"),
        ("model.embed_dims=3", "did you mean 'embed_dim'"),
        ("data.sorce=\"sumo\"", "did you mean 'source'"),
        ("data.source=\"sumoo\"", "did you mean 'sumo'"),
        ("model.preset=\"hivt65\"", "did you mean 'hivt64'"),
        ("fl.rounds", "expected key=value"),
        ("baseline=\"local\"", "baseline 'local'"),
        ("runtime=\"flower-simulaton\"", "did you mean 'flower-simulation'"),
    ],
)
def test_bad_config_values_name_the_key(override, message):
    with pytest.raises(ValueError, match=message):
        load_config(None, [override])


def test_missing_and_malformed_config_files(tmp_path):
    with pytest.raises(FileNotFoundError, match="no such config"):
        load_config(tmp_path / "absent.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("[fl\nrounds = 3")
    with pytest.raises(ValueError, match="bad.toml: not valid TOML"):
        load_config(bad)


def test_cli_errors_are_short_and_say_what_to_do(capsys, tmp_path):
    assert main(["train", "--set", "fl.roundz=1", "--out", str(tmp_path / "r")]) == 2
    assert "did you mean 'rounds'" in capsys.readouterr().err
    assert main(["train", "--device", "cuda:7", "--out", str(tmp_path / "r")] + TINY) == 2
    assert "--device cuda:7" in capsys.readouterr().err


@pytest.mark.parametrize("blocked, setting, extra", [
    ("dp_accounting", ["--set", "fl.privacy.clip=1.0"], "privacy"),
    ("flwr", ["--set", 'runtime="flower-simulation"'], "flower"),
    ("flwr", ["--set", 'runtime="flower-simulation"', "--set", "fl.secagg.enabled=true"], "flower"),
])
def test_a_missing_extra_is_one_line_and_writes_nothing(blocked, setting, extra, tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, blocked, None)  # as if not installed: its import fails
    assert main(["train", "--out", str(tmp_path / "r")] + TINY + setting) == 2
    err = capsys.readouterr().err
    assert err.startswith("fltp: error: ") and err.count("\n") == 1 and f"pip install 'fltp[{extra}]'" in err
    assert not (tmp_path / "r").exists()


def test_train_resume_report_evaluate(tmp_path, capsys):
    run = tmp_path / "run"
    config = tmp_path / "exp.toml"
    config.write_text('name = "tiny FLTP"\n[fl]\nstrategy = "fltp"\nseed = 3\n')
    assert main(["train", str(config), "--out", str(run)] + TINY) == 0
    for name in ("config.toml", "manifest.json", "rounds.csv", "experiment.json", "checkpoints/last.pt"):
        assert (run / name).exists(), name
    rounds = pd.read_csv(run / "rounds.csv")
    assert rounds["round"].tolist() == [0, 1, 2]
    versions = json.loads((run / "manifest.json").read_text())["versions"]
    assert re.fullmatch(r"[0-9a-f]{40}(\+dirty)?|unknown", versions["git_revision"]) and versions["torch"]
    # the resolved config is complete and reloads to the same run
    resolved = load_config(run / "config.toml")
    assert resolved.fl.rounds == 2 and resolved.name == "tiny FLTP" and resolved.hivt_config().embed_dim == 16
    # a second train into the same folder refuses; --resume with more rounds continues
    assert main(["train", str(config), "--out", str(run)] + TINY) == 2
    assert "already holds a run" in capsys.readouterr().err
    assert main(["train", "--resume", str(run), "--set", "fl.rounds=3"]) == 0
    assert pd.read_csv(run / "rounds.csv")["round"].tolist() == [0, 1, 2, 3]

    report_dir = tmp_path / "report"
    assert main(["report", str(run), "--out", str(report_dir)]) == 0
    text = (report_dir / "report.md").read_text()
    assert "tiny FLTP" in text and "plots/curves.png" in text
    summary = pd.read_csv(report_dir / "summary.csv")
    assert summary["model"].tolist() == ["tiny FLTP", "Constant velocity (round-0 reference)"]
    assert summary["round"].tolist() == [3, 0] and "### Against constant velocity" in text
    assert (report_dir / "plots" / "val_min_fde.png").stat().st_size > 0

    capsys.readouterr()
    out_json = tmp_path / "metrics.json"
    assert main(["evaluate", str(run), "--data", "synthetic:6", "--json", str(out_json), "--plot", "1"]) == 0
    metrics = json.loads(out_json.read_text())
    assert metrics["scenes"] == 6 and metrics["min_fde"] > 0
    assert list((run / "plots").glob("scene_0_*.png"))
    # SUMO's scene ids hold a "/" (ego/time): the plot's file name must not become a folder
    from fltp.model import save_scenes, synthetic_scene

    save_scenes(tmp_path / "sumo-like.npz", [synthetic_scene(5, scene_id="GRD/p0_1@0000230")])
    assert main(["evaluate", str(run), "--data", str(tmp_path / "sumo-like.npz"), "--plot", "1"]) == 0
    assert (run / "plots" / "scene_0_GRD-p0-1-0000230.png").stat().st_size > 0
