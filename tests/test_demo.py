"""The main job end to end: a real SUMO fleet, four strategies trained for real, the report."""

import pandas as pd

from fltp.fl.demo import DEMO_RUNS, run_demo


def test_demo_finishes_with_every_strategy_in_the_report(tmp_path):
    report = run_demo(tmp_path / "demo", egos=6, duration=70.0, rounds=2, progress=False)
    text = report.read_text()
    summary = pd.read_csv(tmp_path / "demo" / "summary.csv")
    labels = [label for label, _, _ in DEMO_RUNS]
    assert sorted(summary["model"]) == sorted(labels)
    rounds = summary.set_index("model")["round"]
    assert rounds.drop(["Constant velocity", "Centralised"]).eq(2).all() and summary["min_fde"].notna().all()
    assert rounds["Constant velocity"] == 0 and rounds["Centralised"] == 6  # its own 6 epochs
    assert "### Against constant velocity" in text
    for label in labels:
        assert f"**{label}**" in text
    for name in ("curves.png", "scene_prediction.png", "fleet_map.png", "dataset_growth.png", "selection_fltp.png"):
        assert (tmp_path / "demo" / "plots" / name).stat().st_size > 2_000, name
    # every run directory is complete and holds its own report
    for run in (tmp_path / "demo" / "runs").iterdir():
        trained = run.name != "constant-velocity"  # it trains nothing, so it has no checkpoint
        for name in ("config.toml", "manifest.json", "rounds.csv", "report.md", *(["checkpoints/last.pt"] * trained)):
            assert (run / name).exists(), f"{run.name}/{name}"
    # running it again reuses the recording and the finished runs
    again = run_demo(tmp_path / "demo", egos=6, duration=70.0, rounds=2, progress=False)
    assert again == report
