"""'fltp train' on Flower's simulation engine selects and trains as the in-process runtime does."""

import pandas as pd
import pytest
import torch

pytest.importorskip("flwr")

from fltp.fl.cli.main import main  # noqa: E402
from test_cli import TINY  # noqa: E402


def test_train_on_flower_simulation_matches_inprocess(tmp_path, monkeypatch):
    monkeypatch.setenv("FLWR_TELEMETRY_ENABLED", "0")
    monkeypatch.setenv("FLWR_HOME", str(tmp_path / "flwr-home"))
    # Flower's clients train on one torch thread; the in-process run must too for equal floats
    # (AdamW turns rounding noise in near-zero gradients into full-size steps).
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    common = ["train", "--set", "fl.strategy=\"alfltp\"", "--set", "fl.seed=5"] + TINY
    assert main(common + ["--out", str(tmp_path / "inproc")]) == 0
    assert main(common + ["--set", "runtime=\"flower-simulation\"", "--out", str(tmp_path / "flower")]) == 0
    torch.set_num_threads(threads)
    a, b = (pd.read_csv(tmp_path / name / "rounds.csv") for name in ("inproc", "flower"))
    assert a["selected"].tolist() == b["selected"].tolist()
    assert a["candidates"].tolist() == b["candidates"].tolist()
    assert a["val_min_fde"].tolist() == pytest.approx(b["val_min_fde"].tolist(), abs=1e-4)


def test_baselines_refuse_the_flower_runtime(tmp_path):
    assert main(["train", "--set", "runtime=\"flower-simulation\"", "--set", "baseline=\"local_only\"",
                 "--out", str(tmp_path / "x")] + TINY) == 2
