"""Compressed uploads: round trips within their bounds, top-k error feedback kept by the
client, payloads that do not fit refused, bytes counted from the payload, old runs resumed."""

from collections import OrderedDict

import pytest
import torch
from fltp.fl import FederatedConfig, InMemoryClient, read_rounds, run_federated
from fltp.fl.engine.aggregation import learned_names, state_bytes
from fltp.fl.engine.checkpoint import checkpoint_path, load_checkpoint, save_checkpoint
from fltp.fl.engine.compression import EncodedUpdate, decode_update, encode_update, topk_count
from fltp.fl.engine.runtimes import InProcessRuntime
from fltp.fl.engine.server import initial_model
from fltp.fl.engine.testing import tiny_model
from fltp.fl.experiments.run_dir import write_rounds

CFG = FederatedConfig(strategy="fltp", rounds=3, f1=0.5, epochs=1, batch_size=4, eval_every=3, progress=False, seed=2)


def _delta(n=5000, seed=0):
    return torch.randn(n, generator=torch.Generator().manual_seed(seed), dtype=torch.float64) * 1e-2


def _round_trip(kind, delta, fraction=0.01):
    ref = OrderedDict(w=torch.zeros(delta.numel(), dtype=torch.float64))
    encoded, _ = encode_update(kind, ref, OrderedDict(w=delta), fraction)
    return decode_update(encoded, ref, fraction)["w"], encoded


def test_fp16_and_int8_round_trips_stay_within_their_bounds():
    d = _delta()
    fp16, enc = _round_trip("fp16", d)
    assert ((fp16 - d).abs() <= d.abs() * 2.0 ** -11 + 2.0 ** -24).all()
    assert enc.arrays["values"].dtype == torch.float16 and enc.nbytes == 2 * d.numel()
    scale = float(d.abs().max()) / 127
    int8, enc = _round_trip("int8", d)
    assert ((int8 - d).abs() <= scale / 2 * (1 + 1e-6)).all()
    assert len(torch.unique(int8)) <= 255
    assert enc.arrays["values"].dtype == torch.int8 and enc.nbytes == d.numel() + 4
    zero, _ = _round_trip("int8", torch.zeros(7, dtype=torch.float64))
    assert torch.equal(zero, torch.zeros(7, dtype=torch.float64))


def test_topk_sends_the_largest_entries_and_feeds_back_the_rest():
    ref = OrderedDict(w=torch.zeros(1000), steps=torch.tensor(3))
    first, second = _delta(1000, 1).float(), _delta(1000, 2).float()
    enc1, residual = encode_update("topk", ref, OrderedDict(w=first, steps=torch.tensor(9)), 0.01)
    assert enc1.nbytes == topk_count(1000, 0.01) * 8 == 80  # float32 values, int32 indices
    got1 = decode_update(enc1, ref, 0.01)
    assert int((got1["w"] != 0).sum()) == 10
    assert set(got1["w"].nonzero().flatten().tolist()) == set(first.abs().topk(10).indices.tolist())
    assert int(got1["steps"]) == 3  # not learned: the server keeps its own
    assert torch.allclose(residual["w"] + got1["w"], first)
    enc2, residual2 = encode_update("topk", ref, OrderedDict(w=second, steps=torch.tensor(9)), 0.01, residual)
    got2 = decode_update(enc2, ref, 0.01)
    carried = second.double() + residual["w"].double()  # the residual carries over into round 2
    assert set(got2["w"].nonzero().flatten().tolist()) == set(carried.abs().topk(10).indices.tolist())
    # nothing is lost: what was sent plus what is still held is what was meant to be sent
    assert torch.allclose(got1["w"] + got2["w"] + residual2["w"], first + second, atol=1e-6)


def test_payloads_that_do_not_fit_are_refused():
    ref = OrderedDict(w=torch.zeros(100))
    enc, _ = encode_update("topk", ref, OrderedDict(w=_delta(100).float()), 0.1)
    short = EncodedUpdate("topk", {**enc.arrays, "values": enc.arrays["values"][:-1]})
    with pytest.raises(ValueError, match="expected torch.float32 of 10 entries"):
        decode_update(short, ref, 0.1)
    outside = EncodedUpdate("topk", {**enc.arrays, "indices": enc.arrays["indices"] + 100})
    with pytest.raises(ValueError, match="outside its 100 entries"):
        decode_update(outside, ref, 0.1)
    with pytest.raises(ValueError, match="expected"):
        decode_update(EncodedUpdate("int8", {"values": torch.zeros(100, dtype=torch.int8)}), ref)


def test_payload_bytes_per_code():
    w = initial_model(tiny_model, 0).state_dict()
    trained = OrderedDict((k, v + 0.01) for k, v in w.items())
    full = state_bytes(w)
    assert sum(w[n].numel() * 4 for n in learned_names(w)) == full  # the tiny model holds only learned float32 tensors
    sizes = {kind: encode_update(kind, w, trained, 0.01)[0].nbytes for kind in ("fp16", "int8", "topk")}
    assert sizes["fp16"] / full == 0.5
    assert sizes["int8"] / full < 0.26
    assert sizes["topk"] / full <= 0.05


@pytest.mark.parametrize("kind, ratio", [("fp16", 0.5), ("int8", 0.26), ("topk", 0.05)])
def test_runs_count_compressed_uploads_and_full_downloads(fleet, tmp_path, kind, ratio):
    clients = [InMemoryClient(f"c{i}", s) for i, s in enumerate(fleet[0])]
    plain = run_federated(CFG, clients, fleet[1], tmp_path / "plain", tiny_model)
    coded = run_federated(CFG.with_(compression=kind), clients, fleet[1], tmp_path / kind, tiny_model)
    a, b = read_rounds(tmp_path / "plain").iloc[1:], read_rounds(tmp_path / kind).iloc[1:]
    assert (b["download_bytes"] == a["download_bytes"]).all()
    assert (b["upload_bytes"] <= a["upload_bytes"] * ratio).all() and (b["upload_bytes"] > 0).all()
    assert list(a["selected"]) == list(b["selected"])
    diff = max(float((plain.weights[k] - coded.weights[k]).abs().max()) for k in plain.weights)
    assert 0 < diff < (1e-2 if kind == "fp16" else 1.0)


def test_the_runtime_keeps_the_residuals_and_starts_each_run_without_them(fleet, tmp_path):
    """Top-k memory is the clients': the in-process runtime holds it per client, and a
    runtime handed to a new run starts its clients afresh (the same run twice is the same)."""
    cfg = CFG.with_(compression="topk", topk_fraction=0.05, f1=1.0, rounds=2)
    clients = [InMemoryClient(f"c{i}", s) for i, s in enumerate(fleet[0])]
    with InProcessRuntime(tiny_model) as runtime:
        first = run_federated(cfg, clients, None, tmp_path / "a", tiny_model, runtime=runtime)
        assert sorted(runtime.residuals) == [c.client_id for c in clients]
        again = run_federated(cfg, clients, None, tmp_path / "b", tiny_model, runtime=runtime)
    assert all(torch.equal(first.weights[k], again.weights[k]) for k in first.weights)
    saved = load_checkpoint(checkpoint_path(tmp_path / "b"))
    assert saved["clients"]["residuals"].keys() == runtime.residuals.keys()


def test_a_run_from_before_the_clients_kept_their_residuals_resumes_exactly(fleet, tmp_path):
    """An older checkpoint held the residuals in the server's "compression" entry and its
    rows both byte pairs: it resumes to the uninterrupted run, with one pair of columns."""
    cfg = CFG.with_(rounds=4, compression="topk", topk_fraction=0.2, f1=1.0)
    clients = [InMemoryClient(f"c{i}", s) for i, s in enumerate(fleet[0])]
    full = run_federated(cfg, clients, fleet[1], tmp_path / "full", tiny_model)
    run_federated(cfg.with_(rounds=2), clients, fleet[1], tmp_path / "cut", tiny_model)
    ckpt = checkpoint_path(tmp_path / "cut")
    state = load_checkpoint(ckpt)
    state["compression"] = state.pop("clients")
    state["history"] = [{**r, "bytes_sent": r.get("download_bytes"), "bytes_received": r.get("upload_bytes")}
                        for r in state["history"]]
    save_checkpoint(ckpt, state)
    write_rounds(tmp_path / "cut", state["history"])
    assert "bytes_sent" not in read_rounds(tmp_path / "cut").columns  # the file has both pairs: one is read
    resumed = run_federated(cfg, clients, fleet[1], tmp_path / "cut", tiny_model, resume=True)
    assert all(torch.equal(full.weights[k], resumed.weights[k]) for k in full.weights)
    a, b = read_rounds(tmp_path / "full"), read_rounds(tmp_path / "cut")
    assert "bytes_sent" not in b.columns and "bytes_received" not in b.columns
    assert a[["selected", "download_bytes", "upload_bytes"]].equals(b[["selected", "download_bytes", "upload_bytes"]])


def test_read_rounds_names_an_older_runs_byte_columns_as_now(tmp_path):
    write_rounds(tmp_path, [{"round": 1, "bytes_sent": 10, "bytes_received": 4}])
    rounds = read_rounds(tmp_path)
    assert rounds[["download_bytes", "upload_bytes"]].iloc[0].tolist() == [10, 4]
    assert "bytes_sent" not in rounds.columns
