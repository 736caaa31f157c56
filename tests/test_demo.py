"""The main job end to end: a real SUMO fleet, a pretrained start, the strategies adapting it
for real, the baselines on the same egos, the report."""

import json

import pandas as pd
from fltp.fl.experiments.baselines import FIXED_BASELINES
from fltp.fl.experiments.demo import DEMO_RUNS, run_demo

SMALL = {"egos": 6, "duration": 70.0, "rounds": 2, "progress": False, "pretrain_duration": 60.0, "pretrain_rounds": 1}


def test_demo_finishes_with_every_strategy_in_the_report(tmp_path):
    report = run_demo(tmp_path / "demo", **SMALL)
    text = report.read_text()
    summary = pd.read_csv(tmp_path / "demo" / "summary.csv")
    labels = [label for label, _, _ in DEMO_RUNS]
    assert sorted(summary["model"]) == sorted(labels)
    rounds = summary.set_index("model")["round"]
    fixed = [label for label, _, baseline in DEMO_RUNS if baseline in FIXED_BASELINES]
    assert rounds.drop(fixed).eq(2).all() and rounds[fixed].eq(0).all() and summary["min_fde"].notna().all()
    assert "### Against constant velocity" in text and "pretrained on a separate fleet" in text
    for label in labels:
        assert f"**{label}**" in text
    for name in ("curves.png", "scene_prediction.png", "fleet_map.png", "dataset_growth.png", "selection_fltp.png"):
        assert (tmp_path / "demo" / "plots" / name).stat().st_size > 2_000, name
    # every label starts from the one pretrained model, which is also scored unadapted
    init = {json.loads((run / "manifest.json").read_text()).get("init", {}).get("fingerprint")
            for run in (tmp_path / "demo" / "runs").iterdir() if run.name not in ("constant-velocity", "lane-following",
                                                                              "nearest-neighbour")}
    assert len(init) == 1 and None not in init
    fltp = pd.read_csv(tmp_path / "demo" / "runs" / "fltp" / "rounds.csv")
    pretrained = pd.read_csv(tmp_path / "demo" / "runs" / "pretrained" / "rounds.csv")
    assert fltp["val_min_fde"].iloc[0] == pretrained["val_min_fde"].iloc[0]
    # every run directory is complete and holds its own report
    for run in (tmp_path / "demo" / "runs").iterdir():
        trained = not run.name.startswith(("constant-velocity", "lane-following", "nearest-neighbour", "pretrained"))
        for name in ("config.toml", "manifest.json", "rounds.csv", "report.md", *(["checkpoints/last.pt"] * trained)):
            assert (run / name).exists(), f"{run.name}/{name}"
    # running it again reuses the recordings and the finished runs
    again = run_demo(tmp_path / "demo", **SMALL)
    assert again == report


def test_demo_from_scratch_has_no_pretraining(tmp_path):
    run_demo(tmp_path / "demo", **SMALL, from_scratch=True)
    summary = pd.read_csv(tmp_path / "demo" / "summary.csv")
    assert "Pretrained" not in set(summary["model"]) and not (tmp_path / "demo" / "pretrain").exists()
    manifest = json.loads((tmp_path / "demo" / "runs" / "fltp" / "manifest.json").read_text())
    assert manifest["init"] is None
