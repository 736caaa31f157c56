"""Replaying a recording on the online clock: the same rounds as the live fleet, scored on a
rolling window, and a study's online cells recorded once per (cell, seed)."""

import json
import math

import pandas as pd
import pytest
from fltp.cosim.dataset import open_recording
from fltp.cosim.schema import CosimError
from fltp.fl.cli.main import main
from fltp.fl.engine.clients import InMemoryClient, client_infos, fingerprint
from fltp.fl.experiments.replay import ReplayPool, RollingValidation

SMALL = ["--set", "model.embed_dim=16", "--set", "model.num_heads=2", "--set", "model.num_temporal_layers=1",
         "--set", "model.num_global_layers=1", "--set", "fl.rounds=3", "--set", "fl.f1=0.5", "--set", "fl.epochs=1",
         "--set", "fl.batch_size=8", "--set", "fl.progress=false", "--set", "fl.eval_every=1"]
#: every round's clock falls on the last step of a window (stride 2 s: windows end at 4.9 + 2k s),
#: so a rule off by one step (a scene counted at timestamp + 5 s) changes the counts
LIVE = ["--set", "data.validation_fraction=0.25", "--set", 'cosim.scenario="grid"', "--set", "cosim.egos=6",
        "--set", "cosim.stride=2.0", "--set", "cosim.warmup=40.9", "--set", "cosim.advance=16.0"]
#: a fleet with turnover: egos leave and join within five rounds
WARMUP, ADVANCE, ROUNDS = 40.9, 16.0, 5


def test_replaying_a_live_runs_recording_gives_its_rounds(tmp_path):
    live = tmp_path / "live"
    assert main(["--quiet", "run", "--set", 'data.source="sumo-online"', *LIVE, "--out", str(live), *SMALL]) == 0
    pool = ReplayPool(live / "fleet", 40.9, 16.0, 0.25, 0, log_path=tmp_path / "replayed.csv")
    rounds = pd.read_csv(live / "rounds.csv").set_index("round")
    for r in (1, 2, 3):
        sizes = {c.client_id: c.num_scenes for c in pool.available(r)}
        row = rounds.loc[r]
        assert row["num_available"] == len(sizes)
        assert {c: sizes[c] for c in json.loads(row["selected"])} == dict(
            zip(json.loads(row["selected"]), json.loads(row["selected_sizes"])))
    # clients, sizes, availability, validation flags and clock, round by round
    assert pd.read_csv(tmp_path / "replayed.csv").equals(pd.read_csv(live / "clients.csv"))
    data = json.loads((live / "manifest.json").read_text())["data"]
    ids = [s.scene_id for s in pool.validation]
    assert data["validation_fingerprint"] == fingerprint([], ids)
    assert data["fingerprint"] == fingerprint(client_infos(list(pool.available(1))), ids)

    # 'fltp run' replays it: the same training, and with a window over the whole warm-up the
    # same scores until the window moves past it
    replay = tmp_path / "replay"
    assert main(["--quiet", "run", "--set", 'data.source="sumo-replay"', "--set", f'data.dir="{live / "fleet"}"',
                 *LIVE, "--set", "cosim.eval_window=100.0", "--out", str(replay), *SMALL]) == 0
    assert not (replay / "fleet").exists()  # nothing simulated
    assert (replay / "clients.csv").read_text() == (live / "clients.csv").read_text()
    again = pd.read_csv(replay / "rounds.csv").set_index("round")
    for col in ("selected", "selected_sizes", "train_loss"):
        assert again.loc[[1, 2, 3], col].tolist() == rounds.loc[[1, 2, 3], col].tolist(), col
    assert again.loc[[0, 1], "val_min_fde"].tolist() == rounds.loc[[0, 1], "val_min_fde"].tolist()
    assert again.loc[3, "val_min_fde"] != rounds.loc[3, "val_min_fde"]  # later held-out scenes


@pytest.fixture(scope="module")
def fleet_rounds(tmp_path_factory):
    """A live fleet driven by FleetPool through ROUNDS rounds: its recording, clients.csv, and
    per round each client's scene ids; the validation scene ids."""
    from fltp.cosim.fleet import Fleet
    from fltp.fl.experiments.online import FleetPool, fleet_config

    root = tmp_path_factory.mktemp("fleet")
    config = fleet_config({"scenario": "highway", "egos": 5, "stride": 1.0, "seed": 3})
    seen = {}
    with Fleet(config, out=root / "rec") as fleet:
        pool = FleetPool(fleet, WARMUP, ADVANCE, 0.25, 3, log_path=root / "clients.csv")
        validation = [s.scene_id for s in pool.validation]
        for r in range(1, ROUNDS + 1):
            seen[r] = [(c.client_id, [s.scene_id for s in c.scenes()]) for c in pool.available(r)]
    return root, seen, validation


def test_the_replay_follows_the_live_pool_through_departures_and_joins(fleet_rounds, tmp_path):
    root, seen, validation = fleet_rounds
    clients = pd.read_csv(root / "clients.csv")
    assert not clients["available"].all()  # egos left ...
    assert clients.groupby("round")["client"].count().is_monotonic_increasing  # ... and new ones joined
    assert clients.groupby("round")["client"].count().iloc[-1] > clients.groupby("round")["client"].count().iloc[0]
    pool = ReplayPool(root / "rec", WARMUP, ADVANCE, 0.25, 3, log_path=tmp_path / "clients.csv")
    assert [s.scene_id for s in pool.validation] == validation
    for r in range(1, ROUNDS + 1):
        assert [(c.client_id, [s.scene_id for s in c.scenes()]) for c in pool.available(r)] == seen[r], r
    assert pd.read_csv(tmp_path / "clients.csv").equals(clients)
    with pytest.raises(CosimError, match="record it longer"):
        pool.available(ROUNDS + 1)


def test_the_rolling_window_holds_only_the_held_out_egos_recent_scenes(fleet_rounds):
    root, _, _ = fleet_rounds
    held = set(pd.read_csv(root / "clients.csv").query("validation")["client"])
    scenes = [s for ego, ds in open_recording(root / "rec").items() if ego in held for s in ds.scenes()]
    window = 10.0
    pool = ReplayPool(root / "rec", WARMUP, ADVANCE, 0.25, 3, eval_window=window)
    sizes = []
    for r in range(ROUNDS + 1):
        clock = WARMUP + (max(r, 1) - 1) * ADVANCE
        got = pool.validation.at_round(r)
        for s in got:  # recorded (window complete, 4.9 s after its first step) within the window
            assert clock - window < s.timestamp + 4.9 <= clock + 1e-6, (r, s.scene_id, s.timestamp)
        expected = {s.scene_id for s in scenes if clock - window + 1e-6 < s.timestamp + 4.9 <= clock + 1e-6}
        assert {s.scene_id for s in got} == expected
        sizes.append(len(got))
    assert min(sizes[1:]) > 0
    everything = {s.scene_id for s in scenes if s.timestamp + 4.9 <= WARMUP + (ROUNDS - 1) * ADVANCE + 1e-6}
    assert sizes[-1] < len(everything)  # older scenes dropped out
    assert {s.scene_id for s in pool.validation} == {s.scene_id for s in scenes if s.timestamp + 4.9 <= WARMUP + 1e-6}


def test_the_server_scores_each_round_on_its_window(tmp_path):
    from functools import partial

    from fltp.fl.engine.config import FederatedConfig
    from fltp.fl.engine.local_update import evaluate
    from fltp.fl.experiments.training import run_federated
    from fltp.model import ConstantVelocity, synthetic_scenes
    from fltp.model.hivt import HiVT, HiVTConfig

    warm, first, later = synthetic_scenes(6, seed=1), synthetic_scenes(5, seed=2), synthetic_scenes(7, seed=3)
    asked = []

    def window(r):
        asked.append(r)
        return {0: first, 1: first, 2: []}.get(r, later)

    clients = [InMemoryClient(f"c{i}", synthetic_scenes(8, seed=10 + i)) for i in range(2)]
    config = FederatedConfig(rounds=3, f1=1.0, epochs=1, batch_size=4, progress=False, eval_every=1)
    model = partial(HiVT, HiVTConfig(embed_dim=16, num_heads=2, num_temporal_layers=1, num_global_layers=1))
    result = run_federated(config, clients, RollingValidation(warm, window), tmp_path / "run", model)
    assert sorted(set(asked)) == [0, 1, 2, 3]
    cv = evaluate(ConstantVelocity(), None, first, config.eval_batch_size)["min_fde"]
    assert result.history[0]["cv_min_fde"] == pytest.approx(cv)  # round 0: its window, not the warm-up
    assert "val_min_fde" not in result.history[2]  # an empty window is not scored
    assert all(math.isfinite(result.history[r]["val_min_fde"]) for r in (0, 1, 3))


SPEC = """
[cosim]
scenario = "grid"
egos = 5
stride = 2.0
warmup = 30.0
advance = 10.0
eval_window = 20.0
[data]
source = "sumo"
validation_fraction = 0.25
[model]
embed_dim = 16
num_heads = 2
num_temporal_layers = 1
num_global_layers = 1
[fl]
rounds = 3
f1 = 0.5
epochs = 1
batch_size = 8
eval_every = 1
[study]
seeds = [0, 1]
strategies = ["fltp", "local_only", "constant_velocity"]
[study.factors]
online = [true]
"""


def test_an_online_cell_records_its_fleet_as_long_as_its_longest_label():
    from fltp.fl.experiments.study.analysis import event_rounds
    from fltp.fl.experiments.study.spec import load_spec_text

    text = SPEC.replace('"local_only"', '{label = "long", fl = {strategy = "fltp", rounds = 6}}')
    text = text.replace("online = [true]", 'online = [true]\ndrift = ["strong"]')
    runs = load_spec_text(text, "spec.toml").runs("rec")
    assert {r.doc["data"]["source"] for r in runs} == {"sumo-replay"}
    assert [r.doc["cosim"]["duration"] for r in runs] == pytest.approx([30.0 + 5 * 10.0] * len(runs))
    assert all(r.doc["data"]["dir"] == r.recording for r in runs)
    assert len({r.recording for r in runs}) == 2  # one per seed
    doc = {**runs[0].doc, "fl": {"rounds": 40}}
    events = event_rounds(doc)  # the schedule's events on the replay clock, as on the live one
    assert events and events == event_rounds({**doc, "data": {"source": "sumo-online"}})


def test_an_online_study_records_once_per_cell_and_seed_and_its_runs_are_paired(tmp_path):
    spec = tmp_path / "study.toml"
    spec.write_text(SPEC)
    out = tmp_path / "study"
    assert main(["--quiet", "study", str(spec), "--out", str(out)]) == 0
    manifest = json.loads((out / "study.json").read_text())
    assert all(r["status"] == "done" for r in manifest["runs"]) and len(manifest["runs"]) == 6
    recordings = sorted((out / "recordings").iterdir())
    assert len(recordings) == 2
    for rec in recordings:
        assert json.loads((rec / "fleet.json").read_text())["summary"]["simulated_s"] == pytest.approx(50.0)
    assert not list((out / "runs").glob("*/seed*/*/fleet"))  # no run simulated
    assert manifest["pairing"]["paired"] and manifest["pairing"]["seeds_distinct"]
    for pair in manifest["pairing"]["pairs"]:
        assert pair["runs_finished"] == 3 and pair["recording_fingerprint"]
        assert len(pair["validation_fingerprints"]) == 1 and len(pair["train_data_fingerprints"]) == 1
        seed = out / "runs" / "online-True" / f"seed{pair['seed']}"
        # the same replay: a baseline asks for round 1 only
        assert (seed / "FLTP" / "clients.csv").read_text().startswith((seed / "Local-only" / "clients.csv").read_text())
        curve = pd.read_csv(seed / "FLTP" / "rounds.csv")["val_min_fde"]
        assert curve.notna().all() and curve.nunique() > 1
