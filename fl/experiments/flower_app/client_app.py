"""The fltp ClientApp: unpack a message, call the framework-free handler, pack the reply.

Three message types (see :mod:`fltp.fl.engine.runtimes.flower`): ``query.info`` answers which
client this node serves and its size K_c; ``query.values`` runs
:func:`~fltp.fl.engine.messages.handle_query`; ``train`` runs
:func:`~fltp.fl.engine.messages.handle_train`. Both go through
:func:`~fltp.fl.engine.runtimes.call_client`, so an exception or a blown time budget comes back
as a :class:`~fltp.fl.engine.messages.Failure` exactly as in-process.

A train task that asks for compression gets the update encoded here, on the client
(:func:`~fltp.fl.engine.messages.encode_reply`); the top-k residual the client keeps for its
next round lives in the ClientApp's ``context.state`` (record ``fltp.residual``), which the
SuperNode, or the simulation, hands to the next message of the same run. A new run (a
resumed one included) starts with none.

Under ``[fl.secagg]`` the train handler's mod (:func:`secure_mod`) runs Flower's
``secaggplus_mod`` for the SecAgg+ messages only; the task of its masking stage comes as a
legacy FitIns and is answered as a legacy FitRes (:func:`_run_secure_task`), see
:mod:`fltp.fl.engine.runtimes.flower.secagg`.

The node's data comes from its node config (:mod:`.data`); the model from the
description the server sends with each task (:mod:`.models`). ``torch-threads`` in the
node config (default 1; 0 leaves torch alone) sets torch's threads: simulation runs one
client per CPU.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
import torch
from fltp.fl.engine.aggregation import check_update, learned_names
from fltp.fl.engine.clients import ClientData
from fltp.fl.engine.compression import EncodedUpdate, Residual
from fltp.fl.engine.messages import Failure, TrainReply, encode_reply, handle_query, handle_train
from fltp.fl.engine.rng import derive_seed
from fltp.fl.engine.runtimes import call_client
from fltp.fl.engine.runtimes.flower.runtime import NodeInfo
from fltp.fl.engine.runtimes.flower.secagg import (
    CLIPPED_KEY,
    CLIPPING_KEY,
    MAX_WEIGHT_KEY,
    TASK_KEY,
)
from fltp.fl.engine.runtimes.flower.wire import (
    arrays_weights,
    query_task_from,
    record_weights,
    reply_config,
    train_task_from,
    update_record,
    weights_record,
)
from flwr.app import ConfigRecord, Context, Message, RecordDict
from flwr.clientapp import ClientApp
from torch import nn

from .data import client_from_config
from .models import build_model

DataFn = Callable[[Context], tuple[ClientData, "int | None", str]]

_MODELS: dict[str, nn.Module] = {}  # per process: model description -> working copy
_CLIENTS: dict[str, tuple[ClientData, int | None, str]] = {}  # per process: node config -> client
_THREADS: list[int] = []
#: the context.state record that holds this client's top-k residual
RESIDUAL_KEY = "fltp.residual"
#: the config record of a legacy FitIns: a SecAgg+ round's train task
SECURE_CONFIG = "fitins.config"


def _versions() -> dict[str, str]:
    from importlib.metadata import PackageNotFoundError, version

    out = {}
    for name in ("fltp", "flwr", "torch"):
        try:
            out[name] = version(name)
        except PackageNotFoundError:
            out[name] = "unknown"
    return out


def _set_threads(context: Context) -> None:
    threads = int(context.node_config.get("torch-threads", 1))
    if threads > 0 and _THREADS != [threads]:
        torch.set_num_threads(threads)
        _THREADS[:] = [threads]


def config_data(context: Context) -> tuple[ClientData, int | None, str]:
    """The client this node serves, from its node config and the run config (cached per
    process, except for data that can grow: an ego's recording is re-read each time)."""
    key = json.dumps([sorted(context.node_config.items()), sorted(context.run_config.items())], default=str)
    if key not in _CLIENTS:
        _CLIENTS[key] = client_from_config(context.node_config, context.run_config)
    return _CLIENTS[key]


def _model(description: str, factory: Callable[[], nn.Module] | None) -> nn.Module:
    key = description if factory is None else f"factory:{id(factory)}"
    if key not in _MODELS:
        if factory is None and not description:
            raise ValueError("the task carries no model description and this ClientApp has no model factory")
        _MODELS[key] = factory() if factory is not None else build_model(description)
    return _MODELS[key]


def _reply(msg: Message, reply: Any) -> Message:
    content = RecordDict({"reply": ConfigRecord(reply_config(reply))})
    if isinstance(reply, TrainReply):
        if isinstance(reply.weights, EncodedUpdate):
            content["update"] = update_record(reply.weights)
        else:
            content["weights"] = weights_record(reply.weights)
    return Message(content, reply_to=msg)


def _residual(context: Context) -> Residual | None:
    record = context.state.get(RESIDUAL_KEY)
    return None if record is None else record_weights(record)


def _keep_residual(context: Context, residual: Residual | None) -> None:
    if residual is not None:
        context.state[RESIDUAL_KEY] = weights_record(residual)


def _encoded(reply: Any, weights: Any, task: Any, context: Context) -> Any:
    """The reply as this client sends it, keeping its residual in ``context.state``."""
    reply, kept = encode_reply(reply, weights, task, _residual(context))
    _keep_residual(context, kept)
    return reply


def _answer(
    kind: str, cfg: Any, weights_of: Callable[[], Any], context: Context, data_fn: DataFn,
    factory: Callable[[], nn.Module] | None,
) -> tuple[Any, Any, Any]:
    """(task, weights or None, the handler's reply or Failure) for a task's config."""
    t0 = time.monotonic()
    task = train_task_from(cfg) if kind == "train" else query_task_from(cfg)
    try:
        _set_threads(context)
        client, _, _ = data_fn(context)
        if client.client_id != task.client_id:
            raise ValueError(f"this node serves client {client.client_id!r}, not {task.client_id!r}")
        model = _model(str(cfg.get("model", "")), factory)
        weights = weights_of()
    except Exception as exc:  # noqa: BLE001 - reported as the client's failure, not a crashed ClientApp
        return task, None, Failure(task.client_id, "error", f"{type(exc).__name__}: {exc}", time.monotonic() - t0)
    handler = handle_train if kind == "train" else handle_query
    return task, weights, call_client(handler, model, weights, client, task)


def _run_task(
    msg: Message, context: Context, kind: str, data_fn: DataFn, factory: Callable[[], nn.Module] | None
) -> Message:
    task, weights, reply = _answer(kind, msg.content["task"], lambda: record_weights(msg.content["arrays"]),
                                   context, data_fn, factory)
    if kind == "train" and weights is not None:
        reply = _encoded(reply, weights, task, context)
    return _reply(msg, reply)


# --- SecAgg+ ---------------------------------------------------------------------------


def secure_mod(msg: Message, context: Context, call_next: Callable[[Message, Context], Message]) -> Message:
    """The train handler's mod: SecAgg+ messages (those with its config record) go to
    Flower's ``secaggplus_mod``, which takes every train message it sees, so plain train
    tasks go straight to the handler. Its stochastic rounding draws from NumPy's global
    generator: for the stage that quantises it is seeded from the task's own seed and
    restored afterwards, so a rerun sends, and the server unmasks, the same values."""
    from flwr.client.mod import secaggplus_mod
    from flwr.common.secure_aggregation.secaggplus_constants import RECORD_KEY_CONFIGS, Key, Stage

    configs = msg.content.config_records.get(RECORD_KEY_CONFIGS)
    if configs is None:
        return call_next(msg, context)
    seed = _rounding_seed(msg) if configs.get(Key.STAGE) == Stage.COLLECT_MASKED_VECTORS else None
    if seed is None:
        return secaggplus_mod(msg, context, call_next)
    saved = np.random.get_state()
    np.random.seed(seed)
    try:
        return secaggplus_mod(msg, context, call_next)
    finally:
        np.random.set_state(saved)


def _secure_config(msg: Message) -> dict[str, Any]:
    return json.loads(str(msg.content.config_records[SECURE_CONFIG][TASK_KEY]))


def _rounding_seed(msg: Message) -> int | None:
    """The seed of a client-round's quantisation, from its task (None: no readable task)."""
    try:
        cfg = _secure_config(msg)
        return derive_seed(int(cfg["seed"]), int(cfg["round"]), "secagg-rounding") % 2**32
    except (KeyError, TypeError, ValueError):
        return None


def _run_secure_task(
    msg: Message, context: Context, data_fn: DataFn, factory: Callable[[], nn.Module] | None
) -> Message:
    """A SecAgg+ train task, answered as the legacy FitRes ``secaggplus_mod`` masks: the
    update Δ = w_c - w over the learned tensors as one flat float64 array, K_c as
    ``num_examples``; the statistics (or the failure) travel unmasked in its metrics, with
    the count of values the quantisation will clip. A failed update is a zero update of
    weight 0: it adds nothing to the sum. Unreadable weights raise (the node drops out)."""
    from flwr.common import Code, FitRes, Status, ndarrays_to_parameters, parameters_to_ndarrays
    from flwr.compat.common import recorddict_compat as compat

    cfg = _secure_config(msg)
    weights = arrays_weights(parameters_to_ndarrays(compat.recorddict_to_fitins(msg.content, keep_input=True).parameters))
    names = learned_names(weights)
    _, _, reply = _answer("train", cfg, lambda: weights, context, data_fn, factory)
    reason = check_update(weights, reply.weights) if isinstance(reply, TrainReply) else None
    if reason is not None:
        kind, _, message = reason.partition(": ")
        reply = Failure(reply.client_id, kind, message)  # type: ignore[arg-type]
    delta, count, clipped = np.zeros(sum(weights[n].numel() for n in names)), 0, 0
    if isinstance(reply, TrainReply):
        delta = torch.cat([(reply.weights[n].double() - weights[n].double()).reshape(-1) for n in names]).numpy()
        count = int(reply.num_scenes)
        scale = count / float(cfg[MAX_WEIGHT_KEY])
        clipped = int(np.count_nonzero(np.abs(delta * scale) > float(cfg[CLIPPING_KEY])))
    fitres = FitRes(Status(Code.OK, ""), ndarrays_to_parameters([delta]), count, {**reply_config(reply), CLIPPED_KEY: clipped})
    return Message(compat.fitres_to_recorddict(fitres, keep_input=False), reply_to=msg)


def make_client_app(
    data: DataFn | None = None, model_factory: Callable[[], nn.Module] | None = None
) -> ClientApp:
    """A ClientApp; ``data(context) -> (client, partition id, source)`` replaces the node
    config lookup and ``model_factory`` the model description (both for Python use, e.g.
    a simulation over clients built in code). Both must be picklable for Ray."""
    data_fn = data or config_data
    client_app = ClientApp()

    @client_app.query("info")
    def info(msg: Message, context: Context) -> Message:
        client, pid, source = data_fn(context)
        node = NodeInfo(client.client_id, int(client.num_scenes), pid, source, _versions())
        return Message(RecordDict({"reply": ConfigRecord(node.config())}), reply_to=msg)

    @client_app.query("values")
    def values(msg: Message, context: Context) -> Message:
        return _run_task(msg, context, "query", data_fn, model_factory)

    @client_app.train(mods=[secure_mod])
    def train(msg: Message, context: Context) -> Message:
        if SECURE_CONFIG in msg.content.config_records:  # a SecAgg+ round's task, as a legacy FitIns
            return _run_secure_task(msg, context, data_fn, model_factory)
        return _run_task(msg, context, "train", data_fn, model_factory)

    return client_app


def describe_node(node_config: Mapping[str, Any]) -> str:
    """One line on what a node config serves (for logs and docs)."""
    client, pid, source = client_from_config(node_config)
    return f"{source} client {client.client_id!r} ({client.num_scenes} scenes, partition id {pid})"


#: the ClientApp ``flwr run`` loads (``fltp.fl.experiments.flower_app.client_app:app``)
app = make_client_app()
