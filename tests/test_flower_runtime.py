"""The Flower runtime without a Flower server: its wire format, and its delivery over a
Grid stand-in whose nodes run the real ClientApp in this process (fast; no Ray)."""

from __future__ import annotations

import copy
import json
import math
import time
import uuid
from collections import OrderedDict
from dataclasses import dataclass, replace

import numpy as np
import pytest
import torch

pytest.importorskip("flwr")

from flower_support import max_excess, plain_round, secagg_bound
from fltp.fl import (
    ClientValues,
    Failure,
    FederatedConfig,
    LocalUpdateConfig,
    QueryReply,
    QueryTask,
    TrainReply,
    TrainStats,
    TrainTask,
    read_manifest,
    read_rounds,
    run_federated,
)
from fltp.fl.engine.aggregation import weighted_average
from fltp.fl.engine.checkpoint import checkpoint_path, load_checkpoint
from fltp.fl.engine.compression import PAYLOAD, encode_update
from fltp.fl.engine.runtimes.flower.runtime import FlowerRuntime, NodeInfo
from fltp.fl.engine.runtimes.flower.wire import (
    LAYOUT_KEY,
    TRAIN,
    WireError,
    payload_bytes,
    query_task_from,
    record_weights,
    reply_config,
    reply_from,
    task_config,
    train_task_from,
    update_record,
    weights_record,
)
from fltp.fl.engine.secagg import max_weight, quantisation_bound
from fltp.fl.engine.server import initial_model
from fltp.fl.experiments.flower_app.client_app import RESIDUAL_KEY, config_data, make_client_app
from fltp.fl.experiments.flower_app.data import client_from_config, synthetic_clients
from fltp.fl.experiments.flower_app.models import build_model, model_factory, model_spec
from fltp.fl.experiments.flower_app.server_app import settings_from_run_config
from fltp.model import save_scenes, synthetic_scenes
from flwr.app import Context, Error, Message, RecordDict

TINY = model_spec("tiny")
BIG_ID = 2**64 - 1  # node ids are unsigned 64-bit: beyond float64's exact integers


# --- the wire format ---------------------------------------------------------------------


def test_tasks_and_replies_round_trip():
    update = LocalUpdateConfig(epochs=2, batch_size=3, lr=1e-3, weight_decay=0.01, betas=(0.8, 0.95), eps=1e-7)
    t = TrainTask(4, "PIT-03", 17, 2**63 - 1, update, 12.5)
    assert train_task_from(task_config(t)) == t
    assert train_task_from(task_config(replace(t, timeout=None))).timeout is None
    coded = replace(t, compression="topk", topk_fraction=0.05)
    assert train_task_from(task_config(coded)) == coded
    q = QueryTask(4, "c1", 9, 8, "cpu", None, mc_passes=5, seed=2**63 - 1)
    assert query_task_from(task_config(q)) == q
    older = {k: v for k, v in task_config(q).items() if k not in ("mc-passes", "seed")}  # a server before MC dropout
    assert query_task_from(older) == replace(q, mc_passes=0, seed=0)
    with pytest.raises(WireError, match="wire format"):
        train_task_from({**task_config(t), "format": "other"})

    w = OrderedDict(a=torch.randn(3, 2), b=torch.tensor(7, dtype=torch.int64), c=torch.zeros(0), d=torch.ones(2).half())
    back = record_weights(weights_record(w))
    assert list(back) == list(w) and all(torch.equal(back[k], w[k]) and back[k].dtype == w[k].dtype for k in w)

    stats = TrainStats(0.5, 0.25, 3, 1.5, loss_sq=0.6)
    tr = reply_from(reply_config(TrainReply("c1", w, 5, stats)), weights_record(w))
    assert isinstance(tr, TrainReply) and tr.stats == stats and tr.num_scenes == 5
    older = {k: v for k, v in reply_config(TrainReply("c1", w, 5, stats)).items() if k != "loss-sq"}
    assert math.isnan(reply_from(older, weights_record(w)).stats.loss_sq)
    vr = reply_from(reply_config(QueryReply("c1", ClientValues(1.0, float("nan"), 2.0, 4, 0.1, epistemic=0.25))))
    assert isinstance(vr, QueryReply) and math.isnan(vr.values.au) and vr.values.nll == 1.0
    assert vr.values.epistemic == 0.25
    older = {k: v for k, v in reply_config(vr).items() if k != "epistemic"}
    assert math.isnan(reply_from(older).values.epistemic)
    enc, _ = encode_update("int8", w, OrderedDict((k, v + 1) if v.is_floating_point() else (k, v) for k, v in w.items()))
    back = reply_from(reply_config(TrainReply("c1", enc, 5, stats)), update=update_record(enc))
    assert back.weights.kind == "int8" and all(torch.equal(back.weights.arrays[a], enc.arrays[a]) for a in enc.arrays)
    with pytest.raises(WireError, match="no update"):
        reply_from(reply_config(TrainReply("c1", enc, 5, stats)), weights_record(w))
    f = Failure("c1", "timeout", "slow", 3.0)
    assert reply_from(reply_config(f)) == f
    with pytest.raises(WireError, match="no weights"):
        reply_from(reply_config(TrainReply("c1", w, 5, stats)))
    info = NodeInfo("c7", 12, 7, "synthetic", {"fltp": "0.1.0"})
    assert NodeInfo.from_config(info.config()) == info
    assert NodeInfo.from_config(replace(info, partition_id=None).config()).partition_id is None


# --- a Grid stand-in ---------------------------------------------------------------------


@pytest.fixture(autouse=True)
def _task_identity():
    """Messages take their run and sender from the process's task identity, which a
    SuperLink (or the simulation) sets; here the test plays the SuperLink."""
    from flwr.supercore.task_identity import TaskIdentity

    saved = (TaskIdentity._task_id, TaskIdentity._run_id, TaskIdentity._node_id)
    TaskIdentity.task_id, TaskIdentity.run_id, TaskIdentity.node_id = 1, 1, 0
    yield
    TaskIdentity._task_id, TaskIdentity._run_id, TaskIdentity._node_id = saved


class LoopbackGrid:
    """Nodes that run a ClientApp here when pulled, each keeping its context from one
    message to the next (as a SuperNode does within a run). ``silent`` nodes never answer;
    ``broken`` nodes answer with a Flower error; ``gone`` nodes are dropped from
    ``push_messages``. ``delivered`` and ``replies`` keep the messages that went each way."""

    def __init__(self, node_configs, client_app=None, silent=(), broken=(), gone=(), run_config=None):
        self.app = client_app or make_client_app()
        self.nodes = dict(node_configs)
        self.silent, self.broken, self.gone = set(silent), set(broken), set(gone)
        self.run_config = dict(run_config or {})
        self.inbox: dict[str, Message] = {}
        self.pushed = 0
        self.contexts = {
            node: Context(run_id=1, node_id=node, node_config=cfg, state=RecordDict(), run_config=self.run_config)
            for node, cfg in self.nodes.items()
        }
        self.delivered: list[Message] = []
        self.replies: list[Message] = []

    def get_node_ids(self):
        return list(self.nodes)

    def push_messages(self, messages):
        ids = []
        for m in messages:
            self.pushed += 1
            if m.metadata.dst_node_id not in self.nodes or m.metadata.dst_node_id in self.gone:
                continue  # dropped without a word, as a SuperLink does
            mid = uuid.uuid4().hex
            m.metadata.__dict__["_message_id"] = mid
            self.inbox[mid] = copy.deepcopy(m)  # a SuperLink keeps its own copy (SecAgg+ messages share records)
            ids.append(mid)
        return ids

    def pull_messages(self, message_ids):
        out = []
        for mid in list(message_ids):
            m = self.inbox.get(mid)
            node = m.metadata.dst_node_id
            if node in self.silent:
                continue
            del self.inbox[mid]
            if node in self.broken:
                out.append(Message(Error(code=5, reason="node went offline"), reply_to=m))
                continue
            self.delivered.append(m)
            reply = self.app(m, self.contexts[node])
            reply.metadata.__dict__["_message_id"] = uuid.uuid4().hex
            self.replies.append(reply)
            out.append(reply)
        return out


def _nodes(n, scenes=3, seed=20):
    # node ids: random-looking unsigned 64-bit numbers, in an order unrelated to the partitions
    ids = [BIG_ID - 7 * i for i in range(n)][::-1]
    # torch-threads 0: these "nodes" share the test's process; leave its torch threads alone
    return {
        nid: {"partition-id": i, "synthetic-scenes": scenes, "synthetic-seed": seed, "torch-threads": 0}
        for i, nid in enumerate(ids)
    }


CFG = FederatedConfig(
    strategy="alfltp-au", rounds=3, f1=0.5, f2=1.0, epochs=1, batch_size=2, eval_every=3, progress=False, seed=3
)


def _same(a, b):
    return a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)


def test_discovery_orders_clients_by_partition_and_reads_sizes():
    grid = LoopbackGrid(_nodes(4))
    clients = FlowerRuntime(grid).pool().available(1)
    assert [c.client_id for c in clients] == ["c0", "c1", "c2", "c3"]
    assert [c.num_scenes for c in clients] == [3, 4, 5, 3]
    assert all(isinstance(c.node_id, int) and c.node_id > 2**63 for c in clients)
    with pytest.raises(RuntimeError, match="its scenes stay"):
        clients[0].scenes()


def test_same_run_as_inprocess(tmp_path):
    ref = run_federated(CFG, synthetic_clients(4, 3, 20), None, tmp_path / "ref", model_factory(TINY))
    grid = LoopbackGrid(_nodes(4))
    runtime = FlowerRuntime(grid, model=TINY, poll_interval=0.001)
    got = run_federated(CFG, runtime.pool(), None, tmp_path / "flower", model_factory(TINY), runtime=runtime)
    cols = ["round", "candidates", "selected", "selected_sizes", "returned", "failures", "train_loss"]
    assert read_rounds(tmp_path / "ref")[cols].equals(read_rounds(tmp_path / "flower")[cols])
    assert _same(ref.weights, got.weights)
    assert runtime.stats.replies == runtime.stats.sent and runtime.stats.dropped == 0


def test_dp_and_compressed_run_on_flower_equals_inprocess(tmp_path):
    """DP-FedAvg and top-k uploads live in the server loop: over Flower they clip, noise,
    account and keep residuals exactly as in-process."""
    cfg = CFG.with_(strategy="fltp", privacy={"clip": 0.1, "noise_multiplier": 1.0, "adaptive_clip": True},
                    compression="topk", topk_fraction=0.1)
    ref = run_federated(cfg, synthetic_clients(4, 3, 20), None, tmp_path / "ref", model_factory(TINY))
    runtime = FlowerRuntime(LoopbackGrid(_nodes(4)), model=TINY, poll_interval=0.001)
    got = run_federated(cfg, runtime.pool(), None, tmp_path / "flower", model_factory(TINY), runtime=runtime)
    cols = ["selected", "epsilon", "dp_q", "dp_clip", "dp_noise_std", "upload_bytes", "download_bytes"]
    assert read_rounds(tmp_path / "ref")[cols].equals(read_rounds(tmp_path / "flower")[cols])
    assert _same(ref.weights, got.weights)


def test_privatised_values_on_flower_equal_inprocess(tmp_path):
    """The selection values are clipped and noised in the server loop: over Flower ALFLTP
    sees, selects from and accounts the same noised values as in-process."""
    cfg = CFG.with_(privacy={"clip": 0.1, "noise_multiplier": 1.0, "value_noise": 1.0, "value_range": [0.0, 5.0]})
    ref = run_federated(cfg, synthetic_clients(4, 3, 20), None, tmp_path / "ref", model_factory(TINY))
    runtime = FlowerRuntime(LoopbackGrid(_nodes(4)), model=TINY, poll_interval=0.001)
    got = run_federated(cfg, runtime.pool(), None, tmp_path / "flower", model_factory(TINY), runtime=runtime)
    cols = ["candidates", "candidate_values", "selected", "epsilon", "dp_q", "dp_z", "dp_value_std"]
    assert read_rounds(tmp_path / "ref")[cols].equals(read_rounds(tmp_path / "flower")[cols])
    assert list(read_rounds(tmp_path / "ref")["dp_value_std"]) == [0.0, 5.0, 5.0]  # round 1 reads no values
    assert _same(ref.weights, got.weights)


@pytest.mark.parametrize("kind", ["int8", "topk"])
def test_compressed_replies_carry_the_payload_and_the_byte_counts_are_its_size(tmp_path, kind):
    """The ClientApp encodes (keeping top-k residuals in its context.state), the message
    carries only the payload, the server decodes: the same weights as in-process, and
    rounds.csv's byte counts are the arrays the messages carried."""
    cfg = CFG.with_(strategy="fltp", f1=1.0, compression=kind, topk_fraction=0.05)
    ref = run_federated(cfg, synthetic_clients(4, 3, 20), None, tmp_path / "ref", model_factory(TINY))
    grid = LoopbackGrid(_nodes(4))
    runtime = FlowerRuntime(grid, model=TINY, poll_interval=0.001)
    got = run_federated(cfg, runtime.pool(), None, tmp_path / "flower", model_factory(TINY), runtime=runtime)
    assert _same(ref.weights, got.weights)
    rounds = read_rounds(tmp_path / "flower").set_index("round")
    assert rounds[["upload_bytes", "download_bytes"]].equals(read_rounds(tmp_path / "ref").set_index("round")[
        ["upload_bytes", "download_bytes"]])
    replies = [m for m in grid.replies if m.metadata.message_type == TRAIN]
    tasks = [m for m in grid.delivered if m.metadata.message_type == TRAIN]
    assert replies and all("weights" not in m.content and set(m.content["update"]) == set(PAYLOAD[kind])
                           for m in replies)
    layout = int(tasks[0].content["arrays"][LAYOUT_KEY].numpy().nbytes)
    for r, row in rounds.iterrows():
        up = sum(payload_bytes(m.content["update"])[0] for m in replies if m.metadata.group_id == str(r))
        down = sum(payload_bytes(m.content["arrays"])[0] - layout for m in tasks if m.metadata.group_id == str(r))
        assert (row["upload_bytes"], row["download_bytes"]) == (up, down)
    assert runtime.stats.array_bytes_received == rounds["upload_bytes"].sum()
    assert runtime.stats.array_bytes_sent == rounds["download_bytes"].sum() + layout * len(tasks)
    assert 0 < runtime.stats.wire_bytes_received - runtime.stats.array_bytes_received <= 128 * 2 * len(replies)
    kept = [RESIDUAL_KEY in c.state for c in grid.contexts.values()]
    assert all(kept) if kind == "topk" else not any(kept)


@pytest.mark.parametrize("strategy", ["epistemic", "oort"])
def test_selectors_that_need_the_new_fields_run_as_inprocess(tmp_path, strategy):
    """The epistemic value (asked for with mc-passes, sent back as epistemic) and Oort's
    loss-sq cross the wire: the choices and values equal the in-process run's."""
    cfg = CFG.with_(strategy=strategy, strategy_params={"cutoff": 1.0} if strategy == "oort" else {})
    run_federated(cfg, synthetic_clients(4, 3, 20), None, tmp_path / "ref", model_factory(TINY))
    runtime = FlowerRuntime(LoopbackGrid(_nodes(4)), model=TINY, poll_interval=0.001)
    run_federated(cfg, runtime.pool(), None, tmp_path / "flower", model_factory(TINY), runtime=runtime)
    cols = ["round", "candidates", "candidate_values", "selected", "failures", "train_loss"]
    ref, got = read_rounds(tmp_path / "ref")[cols], read_rounds(tmp_path / "flower")[cols]
    assert ref.equals(got)
    if strategy == "epistemic":
        assert all(v > 0 for v in ref.iloc[-1]["candidate_values"])


def test_a_robust_aggregation_with_a_server_optimizer_and_fedprox_runs_as_inprocess(tmp_path):
    """Aggregation and the server optimiser are the server loop's: on the Flower runtime the
    same replies give the same weights; FedProx's mu crosses the wire to the ClientApps."""
    cfg = CFG.with_(aggregation="trimmed_mean", aggregation_params={"trim": 0.25}, server_optimizer="adam",
                    server_optimizer_params={"lr": 0.01}, proximal_mu=0.05)
    ref = run_federated(cfg, synthetic_clients(4, 3, 20), None, tmp_path / "ref", model_factory(TINY))
    runtime = FlowerRuntime(LoopbackGrid(_nodes(4)), model=TINY, poll_interval=0.001)
    got = run_federated(cfg, runtime.pool(), None, tmp_path / "flower", model_factory(TINY), runtime=runtime)
    for name, t in ref.weights.items():
        assert torch.equal(t, got.weights[name]), name


def test_missing_replies_become_client_failures(tmp_path):
    nodes = _nodes(4)
    ids = list(nodes)
    silent, broken = ids[1], ids[2]
    grid = LoopbackGrid(nodes)
    runtime = FlowerRuntime(grid, model=TINY, poll_interval=0.001, hello_timeout=5.0)
    clients = {c.client_id: c for c in runtime.pool().available(1)}
    gone_client = replace(clients["c3"], node_id=12345)  # a node the SuperLink does not know
    grid.silent, grid.broken = {silent}, {broken}
    weights = build_model(TINY).state_dict()
    update = LocalUpdateConfig(epochs=1, batch_size=2)
    tasks = [TrainTask(1, c, clients[c].num_scenes, 1, update, 3.0) for c in ("c0", "c1", "c2", "c3")]
    runtime.grace = 0.0
    replies = list(runtime.train(weights, tasks, {**clients, "c3": gone_client}))
    assert [r.client_id for r in replies] == ["c0", "c1", "c2", "c3"]  # one per task, in order
    assert isinstance(replies[0], TrainReply)
    assert isinstance(replies[1], Failure) and replies[1].kind == "timeout"
    assert isinstance(replies[2], Failure) and replies[2].kind == "error" and "offline" in replies[2].message
    assert isinstance(replies[3], Failure) and replies[3].kind == "error" and "not delivered" in replies[3].message
    assert runtime.stats.sent == 4 + 4 and runtime.stats.dropped == 1 and runtime.stats.timeouts == 1
    assert runtime.missed == {silent}  # its task timed out: the next hello waits for it briefly only


def test_silent_node_is_left_out_of_the_round(tmp_path):
    nodes = _nodes(4)
    grid = LoopbackGrid(nodes, silent={list(nodes)[1]})
    runtime = FlowerRuntime(grid, model=TINY, poll_interval=0.001, hello_timeout=0.3)
    clients = runtime.pool().available(1)
    assert [c.client_id for c in clients] == ["c0", "c2", "c3"]


def test_a_node_that_missed_the_hello_is_waited_for_briefly_until_it_answers():
    nodes = _nodes(3)
    dead = list(nodes)[1]
    grid = LoopbackGrid(nodes, silent={dead})  # killed: the SuperLink still lists its id
    runtime = FlowerRuntime(grid, model=TINY, poll_interval=0.001, hello_timeout=0.3)
    pool = runtime.pool(every=1)
    assert [c.client_id for c in pool.available(1)] == ["c0", "c2"]
    assert runtime.missed == {dead}
    runtime.hello_timeout = 5.0  # a long wait for the others; the dead node's stays short
    t0 = time.monotonic()
    assert [c.client_id for c in pool.available(2)] == ["c0", "c2"]
    assert time.monotonic() - t0 < 1.0 + 0.5  # MISSED_HELLO_WAIT, not hello_timeout
    grid.silent = set()  # it was only slow: it answers and is back
    assert [c.client_id for c in pool.available(3)] == ["c0", "c1", "c2"] and runtime.missed == set()
    # nobody answers (the SuperLink or every node is slow): nobody is marked
    grid.silent = set(nodes)
    runtime.hello_timeout = 0.2
    assert pool.available(4) == [] and runtime.missed == set()
    # a killed node's id the SuperLink has dropped is forgotten
    grid.silent = {dead}
    pool.available(5)
    del grid.nodes[dead]
    pool.available(6)
    assert runtime.missed == set()


def test_a_deployment_tracks_its_rounds_from_the_run_config(tmp_path):
    pytest.importorskip("tensorboard")
    from fltp.fl.experiments.flower_app.server_app import serve

    settings = settings_from_run_config({"run-dir": str(tmp_path / "run"), "tracking.tensorboard": "run"})
    assert settings["tracking"].tensorboard == "run"
    serve(LoopbackGrid(_nodes(2)), config=CFG.with_(rounds=1, eval_every=0), run_dir=tmp_path / "run", model=TINY,
          poll_interval=0.001, tracking=settings["tracking"])
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    events = EventAccumulator(str(tmp_path / "run" / "tensorboard"))
    events.Reload()
    assert [e.step for e in events.Scalars("train_loss")] == [1]
    assert events.Scalars("train_loss")[0].value == pytest.approx(float(read_rounds(tmp_path / "run")["train_loss"][0]))


def test_the_run_config_sets_the_hello_timeout():
    assert "hello_timeout" not in settings_from_run_config({"run-dir": "r", "fl.timeout": 20.0})  # serve: fl.timeout
    assert settings_from_run_config({"run-dir": "r", "hello-timeout": 7.5})["hello_timeout"] == 7.5


def test_client_side_errors_come_back_as_failures(tmp_path):
    nodes = _nodes(3)
    shard = tmp_path / "bad.npz"
    save_scenes(shard, synthetic_scenes(2, seed=1, agents=(3, 5), lane_vectors=(20, 30)))
    grid = LoopbackGrid(nodes)
    runtime = FlowerRuntime(grid, model=TINY, poll_interval=0.001)
    clients = {c.client_id: c for c in runtime.pool().available(1)}
    weights = build_model(TINY).state_dict()
    update = LocalUpdateConfig(epochs=1, batch_size=2)
    # c0 is asked for more scenes than it has; c1 is asked as if it were c2 (misrouted)
    tasks = [TrainTask(1, "c0", 99, 1, update), TrainTask(1, "c1", 4, 1, update)]
    misrouted = {"c0": clients["c0"], "c1": replace(clients["c1"], node_id=clients["c2"].node_id)}
    replies = list(runtime.train(weights, tasks, misrouted))
    assert isinstance(replies[0], Failure) and replies[0].kind == "error" and "99" in replies[0].message
    assert isinstance(replies[1], Failure) and "serves client 'c2'" in replies[1].message
    queries = [QueryTask(1, "c1", clients["c1"].num_scenes, 4)]
    (value,) = runtime.query(weights, queries, clients)
    assert isinstance(value, QueryReply) and math.isfinite(value.values.nll)


def test_node_config_data_sources(tmp_path):
    shard = tmp_path / "ego7.npz"
    save_scenes(shard, synthetic_scenes(3, seed=2, agents=(3, 5), lane_vectors=(20, 30)))
    client, pid, source = client_from_config({"shards": str(shard)})
    assert (client.client_id, client.num_scenes, pid, source) == ("ego7", 3, None, "shards")
    client, pid, source = client_from_config({"partition-id": 2}, {"synthetic-scenes": 4})
    assert (client.client_id, client.num_scenes, pid, source) == ("c2", 6, 2, "synthetic")
    with pytest.raises(FileNotFoundError):
        client_from_config({"shards": str(tmp_path / "missing.npz")})
    from fltp.cosim.dataset import LocalDataset

    ego = LocalDataset("veh 3", "sumo", root=tmp_path / "ego")
    ego.add(synthetic_scenes(2, seed=5, agents=(3, 5), lane_vectors=(20, 30)))
    ego.flush()
    client, pid, source = client_from_config({"ego-dir": str(tmp_path / "ego")})
    assert (client.client_id, client.num_scenes, pid, source) == ("veh 3", 2, None, "ego")
    ego.add(synthetic_scenes(1, seed=6, agents=(3, 5), lane_vectors=(20, 30)))
    ego.flush()
    assert client.num_scenes == 3 and len(client.scenes()) == 3  # the recording grew
    with pytest.raises(ValueError, match="names no data"):
        client_from_config({"partition-id": 0})


def test_run_config_maps_onto_the_fl_config(tmp_path):
    s = settings_from_run_config(
        {"run-dir": str(tmp_path), "fl.strategy": "alfltp", "fl.strategy-params.metric": "au", "fl.rounds": 4,
         "fl.batch-size": 8, "model.name": "hivt", "model.embed-dim": 16, "model.num-heads": 2,
         "validation.synthetic": 2, "min-nodes": 3, "fl.aggregation": "krum", "fl.aggregation-params.f": 1,
         "fl.server-optimizer": "yogi", "fl.server-optimizer-params.lr": 0.02}
    )
    cfg = s["config"]
    assert (cfg.strategy, cfg.rounds, cfg.batch_size, dict(cfg.strategy_params)) == ("alfltp", 4, 8, {"metric": "au"})
    assert (cfg.aggregation, dict(cfg.aggregation_params)) == ("krum", {"f": 1})
    assert (cfg.server_optimizer, dict(cfg.server_optimizer_params)) == ("yogi", {"lr": 0.02})
    assert len(s["validation"]) == 2 and s["min_nodes"] == 3
    assert build_model(s["model"]).__class__.__name__ == "HiVT"
    with pytest.raises(ValueError, match="unknown key"):
        settings_from_run_config({"run-dir": "x", "fl.roundz": 3})
    with pytest.raises(ValueError, match="unknown key"):
        settings_from_run_config({"run-dir": "x", "rounds": 3})


def test_hello_every_k_rounds():
    grid = LoopbackGrid(_nodes(2))
    runtime = FlowerRuntime(grid, model=TINY, poll_interval=0.001)
    pool = runtime.pool(every=2)
    for r in (1, 1, 2, 3, 4):
        pool.available(r)
    assert grid.pushed == 2 * 2  # rounds 1 and 3
    once = FlowerRuntime(grid, poll_interval=0.001).pool(every=0)
    for r in (5, 6, 7):
        once.available(r)
    assert grid.pushed == 2 * 3


def test_example_app_config_and_overrides(tmp_path):
    """The example app's run config, and the SUMO overrides fused over it as ``flwr run``
    does (unknown keys fail there), both map onto a valid run."""
    from pathlib import Path

    import tomllib
    from flwr.common.config import flatten_dict, fuse_dicts

    app = Path(__file__).resolve().parents[1] / "examples" / "flower"
    project = tomllib.loads((app / "pyproject.toml").read_text())
    assert project["tool"]["flwr"]["app"]["components"] == {
        "serverapp": "fltp.fl.experiments.flower_app.server_app:app", "clientapp": "fltp.fl.experiments.flower_app.client_app:app",
    }
    base = flatten_dict(project["tool"]["flwr"]["app"]["config"])
    s = settings_from_run_config(base)
    assert s["config"].strategy == "alfltp-nll" and len(s["validation"]) == 4
    sumo = flatten_dict(tomllib.loads((app / "sumo-run.toml").read_text()))
    fused = fuse_dicts(base, sumo)  # raises on a key the app does not declare
    fused["validation.shards"] = ""  # the example's shard paths do not exist here
    s = settings_from_run_config(fused)
    assert (s["config"].strategy, s["config"].rounds, s["min_nodes"]) == ("alfltp-au", 250, 10)
    assert json.loads(s["model"])["params"]["embed_dim"] == 64


class _Stop(Exception):
    pass


def test_resume_over_flower_equals_uninterrupted(tmp_path):
    cfg = CFG.with_(rounds=3)

    def run(run_dir, **kw):
        runtime = FlowerRuntime(LoopbackGrid(_nodes(4)), model=TINY, poll_interval=0.001)
        return run_federated(cfg, runtime.pool(), None, run_dir, model_factory(TINY), runtime=runtime, **kw)

    def stop_after_2(record):
        if record.round == 2:
            raise _Stop

    full = run(tmp_path / "full")
    with pytest.raises(_Stop):
        run(tmp_path / "cut", callbacks=[stop_after_2])
    from fltp.fl.experiments.run_report import load_run

    # a ServerApp that died leaves its run marked incomplete (flwr run's exit code does not say)
    assert load_run(tmp_path / "cut").incomplete.startswith("incomplete: stopped after round 2 of 3")
    resumed = run(tmp_path / "cut", resume=True)
    assert resumed.resumed_from == 2 and _same(full.weights, resumed.weights)
    assert load_run(tmp_path / "cut").incomplete == "" and read_manifest(tmp_path / "cut")["status"] == "finished"
    cols = ["round", "candidates", "selected", "returned"]
    assert read_rounds(tmp_path / "full")[cols].equals(read_rounds(tmp_path / "cut")[cols])


def test_supernode_launcher_reads_its_poll_interval(monkeypatch):
    from fltp.fl.experiments.flower_app.supernode import POLL_INTERVAL, CappedTime, poll_interval

    monkeypatch.delenv("FLTP_SUPERNODE_POLL_INTERVAL", raising=False)
    assert poll_interval() == POLL_INTERVAL
    monkeypatch.setenv("FLTP_SUPERNODE_POLL_INTERVAL", "0.25")
    assert poll_interval() == 0.25
    for bad in ("0", "fast", "5"):
        monkeypatch.setenv("FLTP_SUPERNODE_POLL_INTERVAL", bad)
        with pytest.raises(SystemExit, match=r"FLTP_SUPERNODE_POLL_INTERVAL=.*give seconds in \(0, 3\]"):
            poll_interval()
    capped = CappedTime(0.001)
    assert capped.monotonic() > 0  # the rest of the time module is the real one


# --- secure aggregation (Flower's SecAgg+ on both sides, over the stand-in Grid) ------------

SECAGG = {"enabled": True, "clipping_range": 1.0}
Q = 2**22  # [fl.secagg] quantization_range's default


def _secure_run(tmp_path, name, cfg, grid=None, callbacks=(), **kw):
    """A run over the stand-in Grid; its result, every round's weights and its rows."""
    runtime = FlowerRuntime(grid or LoopbackGrid(_nodes(4)), model=TINY, poll_interval=0.001)
    kept = []

    def keep(record):
        kept.append(load_checkpoint(checkpoint_path(tmp_path / name))["weights"])

    result = run_federated(cfg, runtime.pool(), None, tmp_path / name, model_factory(TINY), runtime=runtime,
                           callbacks=[keep, *callbacks], **kw)
    return result, kept, read_rounds(tmp_path / name)


def test_secagg_rounds_equal_the_plain_rounds_within_the_quantisation_bound(tmp_path):
    """ALFLTP over SecAgg+: the same candidates and selections as the plain run, and every
    round's model is the plain K_c-weighted mean of the same clients' updates from the same
    weights, to within the quantisation bound; a wrong mean (unweighted) is far outside it."""
    plain = CFG.with_(strategy="alfltp-nll")  # (AU's median makes exact ties of two middle values)
    cfg = plain.with_(secagg=SECAGG)
    run_federated(plain, synthetic_clients(4, 3, 20), None, tmp_path / "plain", model_factory(TINY))
    _, kept, rounds = _secure_run(tmp_path, "secure", cfg)
    cols = ["round", "candidates", "selected", "selected_sizes", "returned", "failures"]
    assert read_rounds(tmp_path / "plain")[cols].equals(rounds[cols])
    assert list(rounds["secagg_clipped"]) == [0, 0, 0]
    clients, factory = synthetic_clients(4, 3, 20), model_factory(TINY)
    before = initial_model(factory, cfg.seed).state_dict()
    for (_, row), after in zip(rounds.iterrows(), kept):
        mean, replies = plain_round(cfg, clients, before, int(row["round"]), row["selected"], factory)
        bound = secagg_bound(row["selected_sizes"], 1.0, Q)
        assert bound == quantisation_bound(row["selected_sizes"], max_weight(row["selected_sizes"]), 1.0, Q)
        excess, largest = max_excess(after, mean, bound)
        assert excess <= 0 < largest, (excess, largest, bound)  # within the bound, and quantised (not the plain path)
        unweighted = weighted_average((r.weights, 1) for r in replies)
        assert max_excess(unweighted, mean, bound)[0] > 0  # the check would see a wrong mean
        before = after


def test_secagg_reruns_and_resumes_bit_identically(tmp_path):
    """The clients' stochastic rounding is seeded from their tasks: reruns and a resumed
    run unmask exactly the same sums (the masks and keys are fresh each time)."""
    cfg = CFG.with_(strategy="fltp", f1=0.75, rounds=2, eval_every=0, secagg=SECAGG)
    first, _, _ = _secure_run(tmp_path, "first", cfg)
    np.random.seed(1)  # a ClientApp process's global generator is anywhere (Flower's rounding draws from it)
    again, _, _ = _secure_run(tmp_path, "again", cfg)
    assert _same(first.weights, again.weights)

    def stop_after_1(record):
        raise _Stop

    with pytest.raises(_Stop):
        _secure_run(tmp_path, "cut", cfg, callbacks=[stop_after_1])
    np.random.seed(2)
    resumed, _, _ = _secure_run(tmp_path, "cut", cfg, resume=True)
    assert resumed.resumed_from == 1 and _same(first.weights, resumed.weights)


class _DropsAt:
    """The ClientApp, except that node ``node`` answers SecAgg+'s ``stage`` with a Flower
    error (it went offline in the middle of the protocol)."""

    def __init__(self, node, stage, app=None):
        self.node, self.stage, self.app = node, stage, app or make_client_app()

    def __call__(self, msg, context):
        configs = msg.content.config_records.get("secaggplus_configs")
        if msg.metadata.dst_node_id == self.node and configs is not None and configs.get("stage") == self.stage:
            return Message(Error(code=5, reason="node went offline"), reply_to=msg)
        return self.app(msg, context)


@dataclass(frozen=True)
class _Unreadable:
    """A client whose scenes cannot be read (its local update fails)."""

    client_id: str
    num_scenes: int

    def scenes(self):
        raise OSError("disk gone")


def _unreadable(cid):
    def data(context):
        client, pid, source = config_data(context)
        return (_Unreadable(cid, client.num_scenes) if client.client_id == cid else client), pid, source

    return data


def test_secagg_client_failure_and_dropout_are_failure_rows(tmp_path):
    """c1's local update fails (it sends a zero update of weight 0) and c2's node goes
    offline while the others mask: both are failure rows, and the model is the plain mean
    of c0's and c3's updates within the bound (Flower unmasks around the dropout)."""
    cfg = CFG.with_(strategy="fltp", f1=1.0, rounds=1, eval_every=0, secagg=SECAGG)
    nodes = _nodes(4)
    app = _DropsAt(list(nodes)[2], "collect_masked_vectors", make_client_app(_unreadable("c1")))
    got, _, rounds = _secure_run(tmp_path, "secure", cfg, LoopbackGrid(nodes, client_app=app))
    row = rounds.iloc[0]
    assert row["returned"] == ["c0", "c3"] and set(row["failures"]) == {"c1", "c2"}
    assert row["failures"]["c1"].startswith("error: OSError: disk gone")
    assert "node went offline" in row["failures"]["c2"] and "collect_masked_vectors" in row["failures"]["c2"]
    factory = model_factory(TINY)
    mean, _ = plain_round(cfg, synthetic_clients(4, 3, 20), initial_model(factory, cfg.seed).state_dict(), 1,
                          ["c0", "c3"], factory)
    sizes = dict(zip(row["selected"], row["selected_sizes"]))
    bound = secagg_bound([sizes["c0"], sizes["c3"]], 1.0, Q, selected=row["selected_sizes"], senders=3)
    excess, largest = max_excess(got.weights, mean, bound)
    assert excess <= 0 < largest


def test_secagg_round_below_the_reconstruction_threshold_keeps_the_model(tmp_path):
    """With every share needed (threshold 1.0), one node offline stops SecAgg+: the round
    is logged with every client a failure and the model unchanged; so is a round with one
    client (SecAgg+ needs two)."""
    cfg = CFG.with_(strategy="fltp", f1=1.0, rounds=1, eval_every=0,
                    secagg={**SECAGG, "reconstruction_threshold": 1.0})
    nodes = _nodes(4)
    got, _, rounds = _secure_run(tmp_path, "halted", cfg,
                                 LoopbackGrid(nodes, client_app=_DropsAt(list(nodes)[2], "collect_masked_vectors")))
    w0 = initial_model(model_factory(TINY), cfg.seed).state_dict()
    row = rounds.iloc[0]
    assert _same(got.weights, w0) and row["returned"] == [] and set(row["failures"]) == {"c0", "c1", "c2", "c3"}
    assert "node went offline" in row["failures"]["c2"]
    assert all("below the reconstruction threshold" in row["failures"][c] for c in ("c0", "c1", "c3"))
    assert row["train_loss"] is None or math.isnan(row["train_loss"])
    one, _, rounds = _secure_run(tmp_path, "one", cfg.with_(f1=0.25))
    assert _same(one.weights, w0) and "at least 2 clients" in next(iter(rounds.iloc[0]["failures"].values()))


def test_secagg_config_reaches_the_flower_run(tmp_path):
    """(The ClientApp's SecAgg+ mod passes plain train tasks through: the tests above run with it.)"""
    s = settings_from_run_config({"run-dir": str(tmp_path), "fl.secagg.enabled": True, "fl.secagg.num-shares": 3,
                                  "fl.secagg.reconstruction-threshold": 2})
    assert (s["config"].secagg.enabled, s["config"].secagg.num_shares, s["config"].secagg.reconstruction_threshold) == (
        True, 3, 2)
    with pytest.raises(ValueError, match=r"unknown key 'clip' in \[fl.secagg\]"):
        settings_from_run_config({"run-dir": "x", "fl.secagg.clip": 1.0})
    with pytest.raises(ValueError, match=r"\[fl.secagg\] enabled needs a Flower runtime"):
        run_federated(CFG.with_(secagg=SECAGG), synthetic_clients(2, 3), None, tmp_path / "inprocess",
                      model_factory(TINY))
