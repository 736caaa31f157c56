"""Flower simulation (Ray backend) runs the same server loop as the in-process runtime:
same seed and data, same clients selected every round, same final weights."""

from __future__ import annotations

import contextlib
import json

import pytest
import torch

pytest.importorskip("flwr")
pytest.importorskip("ray")

from flower_support import (
    flower_env,
    max_excess,
    plain_round,
    python,
    run_bounded,
    secagg_bound,
    tail,
)
from fltp.fl import FederatedConfig, read_rounds, run_federated
from fltp.fl.engine.aggregation import weighted_average
from fltp.fl.engine.server import initial_model
from fltp.fl.experiments.flower_app.data import SYNTHETIC_KWARGS, synthetic_clients
from fltp.fl.experiments.flower_app.models import model_factory, model_spec
from fltp.model import synthetic_scenes

pytestmark = pytest.mark.slow

CFG = FederatedConfig(
    strategy="alfltp-nll", rounds=3, f1=0.5, f2=1.0, epochs=1, batch_size=2, eval_every=3, progress=False, seed=5
)
MODEL = model_spec("hivt", embed_dim=16, num_heads=2, num_temporal_layers=1, num_global_layers=1, num_modes=2)
CLIENTS, SCENES, DATA_SEED, VAL = 4, 2, 40, 3


def _simulate(tmp_path, cfg, *options):
    """The simulated run, in a child process, into ``tmp_path / "flower"``."""
    cmd = [
        python(), "-m", "fltp.fl.experiments.flower_app.simulation", "--clients", str(CLIENTS), "--scenes", str(SCENES),
        "--data-seed", str(DATA_SEED), "--config", json.dumps(cfg.to_dict()), "--model", MODEL,
        "--validation", str(VAL), "--run-dir", str(tmp_path / "flower"), *options,
    ]
    log = tmp_path / "simulation.log"
    rc = run_bounded(cmd, flower_env(tmp_path / "flwr-home"), timeout=170, log=log)
    assert rc == 0, tail(log)


@contextlib.contextmanager
def _one_thread():
    """Torch on one thread, as in every simulated client."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        yield
    finally:
        torch.set_num_threads(threads)


def _simulate_and_run_inprocess(tmp_path, cfg):
    """The simulated run and the in-process one; the final weights of both."""
    weights = tmp_path / "flower.pt"
    _simulate(tmp_path, cfg, "--weights", str(weights))
    with _one_thread():
        clients = synthetic_clients(CLIENTS, SCENES, DATA_SEED)
        val = synthetic_scenes(VAL, seed=999, **SYNTHETIC_KWARGS)
        ref = run_federated(cfg, clients, val, tmp_path / "inprocess", model_factory(MODEL))
    return torch.load(weights, weights_only=True), ref.weights


def _close(got, ref):
    assert got.keys() == ref.keys()
    for k, v in ref.items():
        assert got[k].dtype == v.dtype and got[k].shape == v.shape, k
        torch.testing.assert_close(got[k], v, rtol=1e-4, atol=1e-5, msg=k)


def test_simulation_selects_and_ends_like_inprocess(tmp_path):
    got, ref = _simulate_and_run_inprocess(tmp_path, CFG)

    cols = ["round", "candidates", "selected", "selected_sizes", "returned", "failures"]
    a, b = read_rounds(tmp_path / "inprocess")[cols], read_rounds(tmp_path / "flower")[cols]
    assert a.equals(b), f"in-process:\n{a}\nFlower:\n{b}"
    assert any(len(c) for c in b["candidates"])  # the value phase ran over Flower too
    _close(got, ref)
    manifest = json.loads((tmp_path / "flower" / "manifest.json").read_text())
    assert manifest["runtime"]["name"] == "flower" and len(manifest["runtime"]["clients"]) == CLIENTS
    assert manifest["data"]["fingerprint"] == json.loads((tmp_path / "inprocess" / "manifest.json").read_text())["data"]["fingerprint"]


def test_simulated_topk_clients_keep_their_residuals_and_send_only_the_payload(tmp_path):
    """Top-k with error feedback over Ray: each simulated ClientApp keeps its residual in
    context.state between rounds, so the weights are the in-process run's (within the
    tolerance above); the train replies carried exactly the bytes rounds.csv counts."""
    cfg = CFG.with_(strategy="fltp", f1=1.0, compression="topk", topk_fraction=0.05)
    got, ref = _simulate_and_run_inprocess(tmp_path, cfg)
    _close(got, ref)
    cols = ["round", "selected", "upload_bytes", "download_bytes"]
    a, b = read_rounds(tmp_path / "inprocess")[cols], read_rounds(tmp_path / "flower")[cols]
    assert a.equals(b), f"in-process:\n{a}\nFlower:\n{b}"
    messages = json.loads((tmp_path / "flower" / "manifest.json").read_text())["runtime"]["messages"]
    assert messages["array_bytes_received"] == b["upload_bytes"].sum() > 0  # fltp: train replies only carry arrays


def test_simulated_secagg_run_selects_as_the_plain_run_and_each_round_is_within_the_bound(tmp_path):
    """Flower's SecAgg+ over Ray: the plain run's candidates and selections every round,
    and each round's model is the plain K_c-weighted mean of the same clients' updates from
    the same weights within the quantisation bound (never bit-equal: it was quantised; a
    wrong, unweighted mean would be outside it). (The runs' end weights are not compared:
    AdamW's first step is lr * sign(g), and a 1e-6 change of the weights flips the sign of a
    gradient entry near zero, so two rounds on can be up to 2 lr apart.)"""
    cfg = CFG.with_(secagg={"enabled": True, "clipping_range": 1.0})
    q = cfg.secagg.quantization_range
    kept = tmp_path / "rounds"
    _simulate(tmp_path, cfg, "--round-weights", str(kept))
    with _one_thread():
        clients, factory = synthetic_clients(CLIENTS, SCENES, DATA_SEED), model_factory(MODEL)
        val = synthetic_scenes(VAL, seed=999, **SYNTHETIC_KWARGS)
        run_federated(CFG, clients, val, tmp_path / "inprocess", factory)
        rounds = read_rounds(tmp_path / "flower")
        cols = ["round", "candidates", "selected", "selected_sizes", "returned", "failures"]
        assert read_rounds(tmp_path / "inprocess")[cols].equals(rounds[cols])
        before = initial_model(factory, cfg.seed).state_dict()
        for _, row in rounds.iloc[1:].iterrows():
            after = torch.load(kept / f"round-{row['round']}.pt", weights_only=True)
            mean, replies = plain_round(cfg, clients, before, int(row["round"]), row["selected"], factory)
            bound = secagg_bound(row["selected_sizes"], 1.0, q)
            excess, largest = max_excess(after, mean, bound)
            assert excess <= 0 < largest, (row["round"], excess, largest, bound)
            assert max_excess(weighted_average((r.weights, 1) for r in replies), mean, bound)[0] > 0
            assert row["secagg_clipped"] == 0
            before = after
