"""'fltp run': SUMO and federated training interleaved; client data grows between rounds."""

import json

import pandas as pd
from fltp.fl.cli.main import main

SMALL = ["--set", "model.embed_dim=16", "--set", "model.num_heads=2", "--set", "model.num_temporal_layers=1",
         "--set", "model.num_global_layers=1", "--set", "fl.rounds=3", "--set", "fl.f1=0.5", "--set", "fl.epochs=1",
         "--set", "fl.batch_size=8", "--set", "fl.progress=false"]


def test_online_run_grows_client_data_between_rounds(tmp_path):
    out = tmp_path / "online"
    args = ["--quiet", "run", "--set", 'data.source="sumo-online"', "--set", "data.validation_fraction=0.25",
            "--set", 'cosim.scenario="grid"', "--set", "cosim.egos=6", "--set", "cosim.stride=2.0",
            "--set", "cosim.warmup=40.0", "--set", "cosim.advance=15.0", "--out", str(out)] + SMALL
    assert main(args) == 0
    clients = pd.read_csv(out / "clients.csv")
    assert sorted(clients["round"].unique()) == [1, 2, 3]
    # the simulation advanced 15 s between rounds and the datasets grew with it
    times = clients.groupby("round")["sim_time"].max()
    assert times[2] - times[1] == 15.0 and times[3] - times[2] == 15.0
    sizes = clients.pivot_table(index="client", columns="round", values="num_scenes")
    grown = sizes.dropna()
    assert (grown[3] >= grown[1]).all() and (grown[3] > grown[1]).any()
    rounds = pd.read_csv(out / "rounds.csv")
    assert rounds["round"].tolist() == [0, 1, 2, 3]
    # the trained clients' K_c are their sizes when the round selected them
    row = rounds[rounds["round"] == 3].iloc[0]
    for cid, k in zip(json.loads(row["selected"]), json.loads(row["selected_sizes"])):
        assert k == int(sizes.loc[cid, 3])
    assert (out / "fleet" / "fleet.json").exists()


def test_online_run_needs_the_online_source(tmp_path, capsys):
    assert main(["run", "--set", 'cosim.scenario="grid"', "--out", str(tmp_path / "x")]) == 2
    assert "sumo-online" in capsys.readouterr().err


def test_online_resume_equals_uninterrupted(tmp_path):
    import torch
    from fltp.fl.engine.checkpoint import checkpoint_path, load_checkpoint

    base = ["--quiet", "run", "--set", 'data.source="sumo-online"', "--set", "data.validation_fraction=0.25",
            "--set", 'cosim.scenario="grid"', "--set", "cosim.egos=5", "--set", "cosim.stride=2.0",
            "--set", "cosim.warmup=30.0", "--set", "cosim.advance=10.0"] + SMALL
    assert main(base + ["--out", str(tmp_path / "whole")]) == 0
    assert main(base + ["--set", "fl.rounds=2", "--out", str(tmp_path / "cut")]) == 0
    assert main(["--quiet", "run", "--resume", str(tmp_path / "cut"), "--set", "fl.rounds=3"]) == 0
    trained = pd.read_csv(tmp_path / "whole" / "rounds.csv").query("round > 0")["returned"]
    assert len(trained) == 3 and all(json.loads(cell) for cell in trained)  # every round trained someone
    whole = load_checkpoint(checkpoint_path(tmp_path / "whole"))["weights"]
    resumed = load_checkpoint(checkpoint_path(tmp_path / "cut"))["weights"]
    assert whole.keys() == resumed.keys()
    assert all(torch.equal(whole[k], resumed[k]) for k in whole)
