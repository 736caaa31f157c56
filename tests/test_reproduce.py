"""The paper's Argoverse path end to end on generated v1.1 files: prepare, partition, a
two-round FLTP run through 'fltp argoverse reproduce', and the report beside the paper."""

import pandas as pd
import pytest
from argoverse_fixtures import make_dataset
from fltp.fl.cli.main import main
from fltp.fl.experiments.experiment import config_from_dict
from fltp.fl.experiments.reproduce import PAPER_EXPERIMENTS, experiment_doc

SMALL = ["--set", "model.embed_dim=16", "--set", "model.num_heads=2", "--set", "model.num_temporal_layers=1",
         "--set", "model.num_global_layers=1", "--set", "fl.rounds=2", "--set", "fl.f1=0.5", "--set", "fl.epochs=1",
         "--set", "fl.batch_size=4", "--set", "fl.eval_every=1", "--set", "fl.progress=false"]


def test_paper_configs_hold_the_papers_setup():
    for key, spec in PAPER_EXPERIMENTS.items():
        config = config_from_dict(experiment_doc(key, "p.json", "cache", "val", "cpu"))
        fl = config.fl
        assert (fl.rounds, fl.f1, fl.epochs, fl.batch_size, fl.lr, fl.weight_decay) == (250, 0.1, 4, 32, 5e-4, 1e-4)
        assert config.hivt_config().embed_dim == 64 and config.hivt_config().dropout == 0.1
        assert config.name == spec["name"]
    assert config_from_dict(experiment_doc("alfltp-au-0.30", "p", "c", "v", "cpu")).fl.f2 == pytest.approx(0.30)
    with pytest.raises(ValueError, match="unknown experiment"):
        experiment_doc("fedprox", "p", "c", "v", "cpu")


def test_argoverse_whole_path(tmp_path, capsys):
    root = make_dataset(tmp_path / "av", splits={"train": 16, "val": 6}, tracks=(5, 12))
    train, val, part = tmp_path / "train", tmp_path / "val", tmp_path / "part.json"
    assert main(["--quiet", "argoverse", "prepare", str(root), "--split", "train", "--out", str(train), "--workers", "1"]) == 0
    assert main(["--quiet", "argoverse", "prepare", str(root), "--split", "val", "--out", str(val), "--workers", "1"]) == 0
    assert main(["--quiet", "argoverse", "partition", str(train), "--scheme", "city", "--clients-per-city", "2",
                 "--out", str(part)]) == 0
    out = tmp_path / "paper"
    args = ["--quiet", "argoverse", "reproduce", "--experiment", "fltp", "--cache", str(train), "--partition", str(part),
            "--val-cache", str(val), "--out", str(out), "--device", "cpu"]
    capsys.readouterr()
    assert main(args + SMALL) == 0
    printed = capsys.readouterr().out
    assert "FLTP: 4 clients" in printed and "scene passes" in printed and " h" in printed
    rounds = pd.read_csv(out / "fltp" / "rounds.csv")
    assert rounds["round"].tolist() == [0, 1, 2]
    assert rounds.loc[1, "num_available"] == 4
    summary = pd.read_csv(out / "summary.csv")
    assert summary["model"].tolist() == ["FLTP", "Constant velocity (round-0 reference)"]
    assert "FLTP" in (out / "report.md").read_text()
    # a second experiment adds to the same report, with the paper's FLTP-vs-client-0 figure
    client0 = [a if a != "fltp" else "client0" for a in args]
    assert main(client0 + SMALL) == 0
    summary = pd.read_csv(out / "summary.csv")
    assert summary["model"].tolist() == ["FLTP", "Client 0 w/o FL", "Constant velocity (round-0 reference)"]
    assert summary["paper_min_fde"].isna().all()  # the paper has no round-2 numbers to set beside these
    assert (out / "plots" / "figure_1.png").stat().st_size > 2_000
    assert "figure_1.png" in (out / "report.md").read_text()
