"""[tracking]: rounds.csv as TensorBoard events and MLflow metrics, read back through the
trackers' own readers and compared value by value; studies nest and tag their runs; off
writes nothing; a tracker that cannot be reached refuses the run before it writes."""

from __future__ import annotations

import json
import math
import os
import socket
import sys

import pandas as pd
import pytest
from fltp.fl.cli.main import main
from fltp.fl.experiments.run_dir import read_rounds

pytest.importorskip("tensorboard")
pytest.importorskip("mlflow")

os.environ.setdefault("MLFLOW_ALLOW_FILE_STORE", "true")

TINY = [
    "--set", "data.clients=3", "--set", "data.scenes_min=2", "--set", "data.scenes_max=4",
    "--set", "data.validation_scenes=4", "--set", "model.embed_dim=16", "--set", "model.num_heads=2",
    "--set", "model.num_temporal_layers=1", "--set", "model.num_global_layers=1",
    "--set", "fl.rounds=2", "--set", "fl.f1=0.5", "--set", "fl.f2=1.0", "--set", "fl.epochs=1",
    "--set", "fl.batch_size=4", "--set", "fl.progress=false",
]


def _scalar_cells(run) -> dict[str, dict[int, float]]:
    """rounds.csv's numeric cells: column -> round -> value."""
    frame = read_rounds(run)
    out: dict[str, dict[int, float]] = {}
    for column in frame.columns:
        if column == "round" or not pd.api.types.is_numeric_dtype(frame[column]) or frame[column].dtype == bool:
            continue
        cells = {int(r): float(v) for r, v in zip(frame["round"], frame[column]) if not math.isnan(v)}
        if cells:
            out[column] = cells
    return out


def _tensorboard(logdir) -> dict[str, dict[int, float]]:
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    events = EventAccumulator(str(logdir), size_guidance={"scalars": 0, "histograms": 0, "images": 0, "tensors": 0})
    events.Reload()
    return {tag: {e.step: e.value for e in events.Scalars(tag)} for tag in events.Tags()["scalars"]}, events


def _mlflow_runs(uri):
    from mlflow import MlflowClient

    client = MlflowClient(tracking_uri=uri)
    return client, client.search_runs([e.experiment_id for e in client.search_experiments()])


def _history(client, run_id, key) -> dict[int, float]:
    points = client.get_metric_history(run_id, key)
    assert len({p.step for p in points}) == len(points), f"{key}: a step logged twice"
    return {p.step: p.value for p in points}


def test_every_rounds_csv_value_reaches_tensorboard_and_mlflow_and_a_resume_goes_on(tmp_path):
    run, uri = tmp_path / "run", f"file:{tmp_path / 'mlruns'}"
    assert main(["--quiet", "train", "--out", str(run), *TINY, "--tensorboard", "--mlflow", uri]) == 0
    assert main(["--quiet", "train", "--resume", str(run), "--set", "fl.rounds=3"]) == 0  # config.toml keeps [tracking]
    csv = _scalar_cells(run)
    assert {"val_min_fde", "train_loss", "upload_bytes", "cv_min_fde"} <= set(csv) and max(csv["val_min_fde"]) == 3

    board, events = _tensorboard(run / "tensorboard")
    client, runs = _mlflow_runs(uri)
    assert len(runs) == 1  # the resumed run logged on into the same MLflow run
    logged = {key: _history(client, runs[0].info.run_id, key) for key in runs[0].data.metrics}
    for column, cells in csv.items():
        for tracker in (board, logged):
            got = tracker[column]
            if column.startswith("cv_"):  # constant velocity's round-0 line is drawn across every round
                assert set(got) == {0, 1, 2, 3} and set(got.values()) == {cells[0]}, column
            else:
                assert got == pytest.approx(cells, rel=1e-6), column
    # participation, config and the report's plots
    assert "selected_sizes" in events.Tags()["histograms"]
    assert {"config/text_summary", "participation/text_summary"} <= set(events.Tags()["tensors"])
    assert "plots/val_min_fde" in events.Tags()["images"]
    params = runs[0].data.params
    assert params["fl.f1"] == "0.5" and params["model.embed_dim"] == "16"
    artifacts = {a.path for a in client.list_artifacts(runs[0].info.run_id)}
    assert {"participation.json", "plots"} <= artifacts
    counts = json.loads((tmp_path / "mlruns" / runs[0].info.experiment_id / runs[0].info.run_id / "artifacts"
                         / "participation.json").read_text())
    selected = [c for row in read_rounds(run)["selected"] if isinstance(row, list) for c in row]
    assert counts == {c: selected.count(c) for c in set(selected)}


def test_tracking_off_writes_nothing_of_its_own(tmp_path):
    run = tmp_path / "run"
    assert main(["--quiet", "train", "--out", str(run), *TINY, "--set", "fl.rounds=1"]) == 0
    assert not (run / "tensorboard").exists() and not (run / "tracking.json").exists()
    assert not list(tmp_path.glob("mlruns"))


def test_a_tracking_server_that_does_not_answer_refuses_the_run_before_it_writes(tmp_path, capsys):
    with socket.socket() as s:  # a port nobody listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    run = tmp_path / "run"
    assert main(["--quiet", "train", "--out", str(run), *TINY, "--mlflow", f"http://127.0.0.1:{port}"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("fltp: error: [tracking] mlflow") and "does not answer" in err and err.count("\n") == 1
    assert not run.exists()


def test_a_missing_tracking_extra_is_one_line(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "tensorboard", None)
    assert main(["--quiet", "train", "--out", str(tmp_path / "r"), *TINY, "--tensorboard"]) == 2
    assert "pip install 'fltp[tracking]'" in capsys.readouterr().err
    assert not (tmp_path / "r").exists()


STUDY = """
[data]
source = "synthetic"
clients = 4
scenes_min = 4
scenes_max = 8
validation_scenes = 8

[model]
embed_dim = 16
num_heads = 2
num_temporal_layers = 1
num_global_layers = 1

[fl]
rounds = 1
f1 = 0.5
epochs = 1
batch_size = 8

[study]
seeds = 2
strategies = ["fltp", "constant_velocity"]
"""


def test_a_study_nests_its_runs_under_its_own_and_tags_them(tmp_path):
    spec, out, uri = tmp_path / "study.toml", tmp_path / "study", f"file:{tmp_path / 'mlruns'}"
    spec.write_text(STUDY)
    assert main(["--quiet", "study", str(spec), "--out", str(out), "--mlflow", uri, "--tensorboard"]) == 0
    client, runs = _mlflow_runs(uri)
    parents = [r for r in runs if "mlflow.parentRunId" not in r.data.tags]
    children = [r for r in runs if "mlflow.parentRunId" in r.data.tags]
    assert len(parents) == 1 and parents[0].info.run_name == "study" and len(children) == 4
    assert {r.data.tags["mlflow.parentRunId"] for r in children} == {parents[0].info.run_id}
    tags = sorted((r.data.tags["label"], r.data.tags["seed"], r.data.tags["cell"]) for r in children)
    assert [t[:2] for t in tags] == [("Constant velocity", "0"), ("Constant velocity", "1"), ("FLTP", "0"), ("FLTP", "1")]
    manifest = json.loads((out / "study.json").read_text())
    for r in manifest["runs"]:  # tensorboard --logdir STUDY finds every run
        board, _ = _tensorboard(out / "runs" / r["run_id"] / "tensorboard")
        assert "val_min_fde" in board or "cv_min_fde" in board
    # resumed with tracking switched off: the same study, nothing rerun
    assert main(["--quiet", "study", str(spec), "--out", str(out)]) == 0
    assert len(_mlflow_runs(uri)[1]) == 5
