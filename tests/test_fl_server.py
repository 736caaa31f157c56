import json
import math
import time

import pandas as pd
import pytest
import torch
from fltp.fl import (
    FederatedConfig,
    InMemoryClient,
    InProcessRuntime,
    StaticPool,
    read_manifest,
    read_rounds,
    run_centralised,
    run_federated,
    run_local_only,
)
from fltp.fl.engine.server import initial_model
from fltp.fl.engine.testing import FaultInjector, tiny_model
from fltp.model import synthetic_scenes


def _clients(fleet):
    return [InMemoryClient(f"c{i}", s) for i, s in enumerate(fleet[0])]


CFG = FederatedConfig(
    strategy="alfltp-nll", rounds=3, f1=0.34, f2=0.67, epochs=1, batch_size=4, eval_every=2, progress=False, seed=11
)


def _same(a, b):
    return a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)


def test_run_records_rounds_manifest_and_checkpoint(fleet, tmp_path):
    res = run_federated(CFG, _clients(fleet), fleet[1], tmp_path / "run", tiny_model)
    assert res.rounds == 3 and (tmp_path / "run" / "checkpoints" / "last.pt").exists()
    df = pd.read_csv(tmp_path / "run" / "rounds.csv")
    assert list(df["round"]) == [0, 1, 2, 3]
    rounds = read_rounds(tmp_path / "run")
    r1, r2 = rounds.iloc[1], rounds.iloc[2]
    assert r1["candidates"] == [] and len(r1["selected"]) == 2  # round 1: FLTP, no query
    assert len(r2["candidates"]) == 4 and len(r2["candidate_values"]) == 4
    assert set(r2["selected"]) <= set(r2["candidates"])
    top = sorted(zip(r2["candidate_values"], r2["candidates"]), reverse=True)[:2]
    assert r2["selected"] == [c for _, c in top]  # highest NLL
    assert r2["selected_sizes"] == [3 + int(c[1:]) for c in r2["selected"]]
    assert math.isnan(r1["val_nll"]) and not math.isnan(r2["val_nll"]) and not math.isnan(rounds.iloc[3]["val_nll"])
    assert (rounds["download_bytes"].iloc[1:] > 0).all() and (rounds["seconds"].iloc[1:] > 0).all()
    assert rounds["train_reg"].iloc[1:].notna().all()
    m = read_manifest(tmp_path / "run")
    assert m["config"]["strategy"] == "alfltp-nll" and m["seeds"]["seed"] == 11
    assert m["strategy"]["params"]["metric"] == "nll" and "torch" in m["versions"] and m["data"]["fingerprint"]
    assert res.initial_metrics["nll"] == pytest.approx(rounds.iloc[0]["val_nll"])
    assert res.final_metrics["nll"] == pytest.approx(rounds.iloc[3]["val_nll"])


def test_same_seed_same_run(fleet, tmp_path):
    a = run_federated(CFG, _clients(fleet), fleet[1], tmp_path / "a", tiny_model)
    b = run_federated(CFG, _clients(fleet), fleet[1], tmp_path / "b", tiny_model)
    c = run_federated(CFG.with_(seed=12), _clients(fleet), fleet[1], tmp_path / "c", tiny_model)
    cols = ["candidates", "selected"]
    assert read_rounds(tmp_path / "a")[cols].equals(read_rounds(tmp_path / "b")[cols])
    assert _same(a.weights, b.weights)
    assert not _same(a.weights, c.weights)


class _Stop(Exception):
    pass


def _stop_after(k):
    def callback(record):
        if record.round == k:
            raise _Stop

    return callback


@pytest.mark.parametrize("strategy", ["alfltp-au", "loss_softmax", "epistemic", "oort"])
def test_resume_after_a_kill_equals_uninterrupted(fleet, tmp_path, strategy):
    cfg = CFG.with_(strategy=strategy, rounds=4)
    full = run_federated(cfg, _clients(fleet), fleet[1], tmp_path / "full", tiny_model)
    with pytest.raises(_Stop):
        run_federated(cfg, _clients(fleet), fleet[1], tmp_path / "cut", tiny_model, callbacks=[_stop_after(2)])
    assert list(read_rounds(tmp_path / "cut")["round"]) == [0, 1, 2]
    resumed = run_federated(cfg, _clients(fleet), fleet[1], tmp_path / "cut", tiny_model, resume=True)
    assert resumed.resumed_from == 2 and resumed.rounds == 4
    assert _same(full.weights, resumed.weights)
    cols = ["round", "candidates", "selected", "returned"]
    assert read_rounds(tmp_path / "full")[cols].equals(read_rounds(tmp_path / "cut")[cols])
    assert read_manifest(tmp_path / "cut")["resumed"][0]["after_round"] == 2
    # a finished run resumes to itself; more rounds may be added
    again = run_federated(cfg, _clients(fleet), fleet[1], tmp_path / "cut", tiny_model, resume=True)
    assert again.rounds == 4 and _same(again.weights, full.weights)


def test_resume_guards(fleet, tmp_path):
    run_federated(CFG.with_(rounds=1), _clients(fleet), fleet[1], tmp_path / "r", tiny_model)
    with pytest.raises(ValueError, match="already holds a run"):
        run_federated(CFG.with_(rounds=1), _clients(fleet), fleet[1], tmp_path / "r", tiny_model)
    with pytest.raises(ValueError, match="changed: lr"):
        run_federated(CFG.with_(rounds=2, lr=1e-3), _clients(fleet), fleet[1], tmp_path / "r", tiny_model, resume=True)
    more = run_federated(CFG.with_(rounds=2), _clients(fleet), fleet[1], tmp_path / "r", tiny_model, resume=True)
    assert more.rounds == 2


class _Broken(InMemoryClient):
    def scenes(self):
        raise OSError("disk gone")


@pytest.mark.parametrize("kind", ["raise", "timeout", "nan", "shape", "keys", "data"])
def test_a_faulty_client_is_left_out_and_the_run_goes_on(fleet, tmp_path, kind):
    clients = _clients(fleet)
    if kind == "data":
        clients[5] = _Broken("c5", fleet[0][5])
    cfg = FederatedConfig(strategy="fltp", rounds=1, f1=1.0, epochs=1, batch_size=4, eval_every=0,
                          progress=False, timeout=3.0 if kind == "timeout" else 0.0)
    runtime = InProcessRuntime(tiny_model, train_fn=FaultInjector({"c5": kind}, sleep=3.5))
    res = run_federated(cfg, clients, None, tmp_path / kind, tiny_model, runtime=runtime)
    rounds = read_rounds(tmp_path / kind)
    for _, row in rounds.iterrows():
        assert sorted(row["selected"]) == [f"c{i}" for i in range(6)]
        assert "c5" not in row["returned"] and len(row["returned"]) == 5
        expected = {"raise": "error", "data": "error", "timeout": "timeout", "nan": "nonfinite"}.get(kind, "shape")
        assert row["failures"]["c5"].startswith(expected)
    # the aggregate is that of the five good clients
    good = run_federated(cfg, clients[:5], None, tmp_path / f"{kind}-good", tiny_model)
    assert all(torch.allclose(res.weights[k], good.weights[k], atol=1e-6) for k in good.weights)


def test_a_client_that_never_returns_is_abandoned(fleet, tmp_path):
    cfg = FederatedConfig(strategy="fltp", rounds=1, f1=1.0, epochs=1, batch_size=4, eval_every=0,
                          progress=False, timeout=2.0)
    runtime = InProcessRuntime(tiny_model, train_fn=FaultInjector({"c1": "timeout"}, sleep=30.0), grace=0.5)
    t0 = time.monotonic()
    run_federated(cfg, _clients(fleet), None, tmp_path / "stuck", tiny_model, runtime=runtime)
    assert time.monotonic() - t0 < 25.0
    row = read_rounds(tmp_path / "stuck").iloc[0]
    assert row["failures"]["c1"].startswith("timeout") and "abandoned" in row["failures"]["c1"]
    assert len(row["returned"]) == 5


def test_a_round_where_all_fail_keeps_the_previous_model(fleet, tmp_path):
    cfg = FederatedConfig(strategy="fltp", rounds=2, f1=0.5, epochs=1, batch_size=4, eval_every=0, progress=False)
    runtime = InProcessRuntime(tiny_model, train_fn=FaultInjector({f"c{i}": "raise" for i in range(6)}))
    res = run_federated(cfg, _clients(fleet), None, tmp_path / "fail", tiny_model, runtime=runtime)
    w0 = initial_model(tiny_model, cfg.seed).state_dict()
    assert _same(res.weights, w0)
    rounds = read_rounds(tmp_path / "fail")
    assert all(len(r) == 3 and not ret for r, ret in zip(rounds["failures"], rounds["returned"]))


def test_availability_and_growing_datasets(fleet, tmp_path):
    clients = _clients(fleet)
    extra = synthetic_scenes(4, seed=555, agents=(3, 8), lane_vectors=(20, 60))

    def grow(record):
        if record.round == 1:
            clients[0].add(extra)

    pool = StaticPool(clients, availability=lambda r, cid: not (r == 2 and cid in ("c4", "c5")))
    cfg = FederatedConfig(strategy="fixed", strategy_params={"client_ids": ["c0", "c4"]}, rounds=2, epochs=1,
                          batch_size=4, eval_every=0, progress=False)
    run_federated(cfg, pool, None, tmp_path / "grow", tiny_model, callbacks=[grow])
    rounds = read_rounds(tmp_path / "grow")
    assert list(rounds["num_available"]) == [6, 4]
    assert rounds["selected"].tolist() == [["c0", "c4"], ["c0"]]
    assert rounds["selected_sizes"].tolist() == [[3, 7], [7]]


def test_baselines(fleet, tmp_path):
    cfg = FederatedConfig(rounds=2, epochs=1, batch_size=4, eval_every=1, progress=False)
    clients = _clients(fleet)
    local = run_local_only(cfg, clients[0], fleet[1], tmp_path / "local", tiny_model)
    assert read_rounds(tmp_path / "local")["selected"].tolist()[1:] == [["c0"], ["c0"]]
    assert math.isfinite(local.final_metrics["nll"])
    run_centralised(cfg, clients, fleet[1], tmp_path / "central", tiny_model)
    sizes = read_rounds(tmp_path / "central")["selected_sizes"].tolist()[1:]
    assert sizes == [[sum(3 + i for i in range(6))]] * 2


def test_worker_processes_match_the_sequential_runtime_and_survive_a_hung_client(fleet, tmp_path):
    cfg = FederatedConfig(strategy="fltp", rounds=2, f1=0.5, epochs=1, batch_size=4, eval_every=0, progress=False)
    seq = run_federated(cfg, _clients(fleet), None, tmp_path / "seq", tiny_model)
    par = run_federated(cfg.with_(workers=2), _clients(fleet), None, tmp_path / "par", tiny_model)
    assert read_rounds(tmp_path / "seq")["selected"].equals(read_rounds(tmp_path / "par")["selected"])
    assert all(torch.allclose(seq.weights[k], par.weights[k], atol=1e-6) for k in seq.weights)
    # a client that never answers: its worker is stopped, the others still aggregate
    hung = cfg.with_(f1=1.0, rounds=1, timeout=6.0, workers=2)
    with InProcessRuntime(tiny_model, workers=2, train_fn=FaultInjector({"c2": "timeout"}, sleep=60.0), grace=0.5) as rt:
        run_federated(hung, _clients(fleet), None, tmp_path / "hung", tiny_model, runtime=rt)
    row = read_rounds(tmp_path / "hung").iloc[0]
    assert row["failures"]["c2"].startswith("timeout") and len(row["returned"]) == 5


def test_a_short_fltp_run_with_hivt_improves_validation(tmp_path):
    hivt = pytest.importorskip("fltp.model.hivt")
    from functools import partial

    factory = partial(hivt.HiVT, hivt.HiVTConfig(embed_dim=16, num_heads=2, num_temporal_layers=1, num_global_layers=1))
    kw = dict(agents=(4, 10), lane_vectors=(30, 80))
    clients = [InMemoryClient(f"v{i}", synthetic_scenes(6, seed=200 + i, **kw)) for i in range(4)]
    val = synthetic_scenes(6, seed=300, **kw)
    cfg = FederatedConfig(strategy="fltp", rounds=3, f1=0.5, epochs=2, batch_size=3, lr=2e-3, eval_every=3,
                          progress=False)
    res = run_federated(cfg, clients, val, tmp_path / "hivt", factory)
    assert res.final_metrics["nll"] < res.initial_metrics["nll"]
    assert res.final_metrics["min_ade"] < res.initial_metrics["min_ade"]
    assert res.final_metrics["min_fde"] < res.initial_metrics["min_fde"]
    assert json.loads((tmp_path / "hivt" / "manifest.json").read_text())["model"]["class"] == "HiVT"


class _CountingPool(StaticPool):
    """A pool with state: how many rounds it has served (as a SUMO fleet would keep time)."""

    def __init__(self, clients):
        super().__init__(clients)
        self.served = 0

    def available(self, round_num):
        self.served += 1
        return super().available(round_num)

    def state_dict(self):
        return {"served": self.served}

    def load_state_dict(self, state):
        self.served = state["served"]


def test_pool_state_is_checkpointed(fleet, tmp_path):
    cfg = FederatedConfig(strategy="fltp", rounds=3, f1=0.34, epochs=1, batch_size=4, eval_every=0, progress=False)
    with pytest.raises(_Stop):
        run_federated(cfg, _CountingPool(_clients(fleet)), None, tmp_path / "p", tiny_model, callbacks=[_stop_after(2)])
    pool = _CountingPool(_clients(fleet))
    run_federated(cfg, pool, None, tmp_path / "p", tiny_model, resume=True)
    assert pool.served == 3


def test_unresponsive_clients_are_the_same_whichever_strategy_runs(fleet, tmp_path):
    """[fl] unresponsive: a selected client fails to answer with a probability drawn from
    (seed, round, client), so two strategies on one seed lose the same clients."""
    from fltp.fl.engine.rng import client_draw

    cfg = CFG.with_(unresponsive=0.5, rounds=4, f1=0.67, eval_every=0)
    runs = {s: run_federated(cfg.with_(strategy=s), _clients(fleet), fleet[1], tmp_path / s, tiny_model).history
            for s in ("fltp", "uniform")}
    lost_any = False
    for rows in runs.values():
        for row in rows:
            lost = {c for c, why in row["failures"].items() if why == "train unresponsive"}
            lost_any |= bool(lost)
            for cid in row["selected"]:
                gone = client_draw(cfg.seed, row["round"], "unresponsive", cid) < 0.5
                assert (cid in lost) == gone and (cid in row["returned"]) != gone
    assert lost_any
    with pytest.raises(ValueError, match="unresponsive must be in"):
        CFG.with_(unresponsive=1.0)
