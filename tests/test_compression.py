"""Compressed uploads: round trips within their bounds, top-k error feedback, bytes counted."""

from collections import OrderedDict

import pytest
import torch
from fltp.fl import FederatedConfig, InMemoryClient, read_rounds, run_federated
from fltp.fl.aggregation import learned_names, state_bytes
from fltp.fl.compression import UploadCodec, encoded_bytes, roundtrip, topk_count
from fltp.fl.server import initial_model
from fltp.fl.testing import tiny_model

CFG = FederatedConfig(strategy="fltp", rounds=3, f1=0.5, epochs=1, batch_size=4, eval_every=3, progress=False, seed=2)


def _delta(n=5000, seed=0):
    return torch.randn(n, generator=torch.Generator().manual_seed(seed), dtype=torch.float64) * 1e-2


def test_fp16_and_int8_round_trips_stay_within_their_bounds():
    d = _delta()
    fp16 = roundtrip("fp16", d)
    assert ((fp16 - d).abs() <= d.abs() * 2.0 ** -11 + 2.0 ** -24).all()
    scale = float(d.abs().max()) / 127
    int8 = roundtrip("int8", d)
    assert ((int8 - d).abs() <= scale / 2 * (1 + 1e-6)).all()
    assert len(torch.unique(int8)) <= 255
    assert torch.equal(roundtrip("int8", torch.zeros(7, dtype=torch.float64)), torch.zeros(7, dtype=torch.float64))


def test_topk_sends_the_largest_entries_and_feeds_back_the_rest():
    ref = OrderedDict(w=torch.zeros(1000), steps=torch.tensor(3))
    codec = UploadCodec("topk", topk_fraction=0.01)
    first, second = _delta(1000, 1).float(), _delta(1000, 2).float()
    got1 = codec.transmit("a", ref, OrderedDict(w=first, steps=torch.tensor(9)))
    assert int((got1["w"] != 0).sum()) == topk_count(1000, 0.01) == 10
    assert set(got1["w"].nonzero().flatten().tolist()) == set(first.abs().topk(10).indices.tolist())
    assert int(got1["steps"]) == 3  # not learned: the server keeps its own
    residual = codec.residuals["a"]["w"]
    assert torch.allclose(residual + got1["w"], first)
    got2 = codec.transmit("a", ref, OrderedDict(w=second, steps=torch.tensor(9)))
    carried = second.double() + residual.double()  # the residual carries over into round 2
    assert set(got2["w"].nonzero().flatten().tolist()) == set(carried.abs().topk(10).indices.tolist())
    # nothing is lost: what was sent plus what is still held is what was meant to be sent
    assert torch.allclose(got1["w"] + got2["w"] + codec.residuals["a"]["w"], first + second, atol=1e-6)
    assert "b" not in codec.residuals
    codec.transmit("b", ref, OrderedDict(w=second, steps=torch.tensor(0)))  # another client, its own memory
    assert not torch.equal(codec.residuals["a"]["w"], codec.residuals["b"]["w"])


def test_wire_bytes_per_code():
    w = initial_model(tiny_model, 0).state_dict()
    shapes = [w[n].numel() for n in learned_names(w)]
    full = encoded_bytes("none", shapes)
    assert full == state_bytes(w)  # the tiny model holds only learned float32 tensors
    assert encoded_bytes("fp16", shapes) / full == 0.5
    assert encoded_bytes("int8", shapes) / full < 0.26
    assert encoded_bytes("topk", shapes, 0.01) / full <= 0.05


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
