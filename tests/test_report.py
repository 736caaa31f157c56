"""Reports from hand-made run directories: labels, means over seeds, the paper's numbers."""

import json

import pandas as pd
import pytest
from fltp.fl.experiments.run_dir import write_rounds
from fltp.fl.experiments.run_report import run_label, write_report


def _run(path, strategy, seed, fde_at_50, params=None, f2=0.15):
    path.mkdir(parents=True)
    config = {"strategy": strategy, "strategy_params": params or {}, "f2": f2, "seed": seed}
    (path / "manifest.json").write_text(json.dumps({"config": config}))
    rows = [{"round": 0, "strategy": strategy, "val_min_fde": 9.0, "val_min_ade": 5.0, "val_mr": 0.9, "val_nll": 3.0}]
    for r in (25, 50):
        rows.append({"round": r, "strategy": strategy, "candidates": ["c1", "c2"], "selected": ["c2"],
                     "selected_sizes": [7], "train_reg": 1.0, "val_min_fde": fde_at_50 if r == 50 else 2.0,
                     "val_min_ade": 1.0, "val_mr": 0.2, "val_nll": 0.7})
    write_rounds(path, rows)
    return path


def test_labels_follow_the_papers_names():
    assert run_label({"config": {"strategy": "alfltp", "strategy_params": {"metric": "au"}, "f2": 0.3}}) == "ALFLTP-AU(f2=0.30)"
    assert run_label({"config": {"strategy": "alfltp-nll", "f2": 0.15}}) == "ALFLTP-NLL(f2=0.15)"
    assert run_label({"config": {"strategy": "fltp"}}) == "FLTP"
    assert run_label({"config": {"strategy": "fltp"}}, {"label": "mine"}) == "mine"


def test_report_means_over_seeds_beside_the_paper(tmp_path):
    runs = [
        _run(tmp_path / "fltp-0", "fltp", 0, 1.2),
        _run(tmp_path / "fltp-1", "fltp", 1, 1.4),
        _run(tmp_path / "au", "alfltp", 0, 1.1, {"metric": "au"}),
    ]
    report = write_report(runs, tmp_path / "out", rounds=[50], figures={"FLTP vs ALFLTP-AU": ["FLTP", "ALFLTP-AU(f2=0.15)"]})
    table = pd.read_csv(tmp_path / "out" / "summary.csv").set_index("model")
    assert table.loc["FLTP", "seeds"] == 2
    assert table.loc["FLTP", "min_fde"] == pytest.approx(1.3)
    assert table.loc["FLTP", "paper_min_fde"] == pytest.approx(1.318)
    assert table.loc["ALFLTP-AU(f2=0.15)", "paper_mr"] == pytest.approx(0.139)
    text = report.read_text()
    assert "seeds [0, 1]" in text and "figure_1.png" in text
    for name in ("curves.png", "val_min_fde.png", "selection_au.png", "figure_1.png"):
        assert (tmp_path / "out" / "plots" / name).stat().st_size > 2_000


def test_report_needs_run_directories(tmp_path):
    with pytest.raises(FileNotFoundError, match="no rounds.csv"):
        write_report([tmp_path], tmp_path / "out")


def test_constant_velocity_reference_is_in_table_and_verdict(tmp_path):
    """Round-0 cv_* columns give a reference row and a verdict per label; a
    constant_velocity run replaces the reference and is drawn as a line, not a curve."""
    run = _run(tmp_path / "fltp", "fltp", 0, 1.2)
    rows = pd.read_csv(run / "rounds.csv").to_dict("records")
    rows[0].update({"cv_min_fde": 2.4, "cv_min_ade": 1.1, "cv_mr": 0.3})
    write_rounds(run, rows)
    report = write_report([run], tmp_path / "out").read_text()
    table = pd.read_csv(tmp_path / "out" / "summary.csv").set_index("model")
    ref = table.loc["Constant velocity (round-0 reference)"]
    assert ref["min_fde"] == pytest.approx(2.4) and pd.isna(ref["nll"])
    assert "minFDE 0.50x" in report and "beats it on minFDE" in report

    cv = tmp_path / "cv"
    cv.mkdir()
    (cv / "manifest.json").write_text(json.dumps({"config": {"strategy": "fixed"}}))
    (cv / "experiment.json").write_text(json.dumps({"label": "Constant velocity", "baseline": "constant_velocity"}))
    write_rounds(cv, [{"round": 0, "val_min_fde": 3.0, "val_min_ade": 1.5, "val_mr": 0.4}])
    slow = _run(tmp_path / "slow", "uniform", 0, 3.5)
    report = write_report([cv, slow], tmp_path / "out2").read_text()
    table = pd.read_csv(tmp_path / "out2" / "summary.csv").set_index("model")
    assert "Constant velocity (round-0 reference)" not in table.index
    assert table.loc["Constant velocity", "min_fde"] == pytest.approx(3.0) and pd.isna(table.loc["Constant velocity", "nll"])
    assert "FedAvg-uniform** (round 50): minFDE 1.17x" in report and "does not beat it" in report
