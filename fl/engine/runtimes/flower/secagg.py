"""SecAgg+ train phases on the Flower runtime: Flower's own ``SecAggPlusWorkflow`` runs them.

The protocol and all its cryptography are Flower's (``flwr.server.workflow.SecAggPlusWorkflow``
on the server, ``flwr.client.mod.secaggplus_mod`` on the clients); fltp feeds and reads it:

* :class:`ChosenTasks`, a legacy ``flwr.server.strategy.Strategy`` whose ``configure_fit``
  returns exactly the train tasks the server loop built (selection stays the server's, so a
  SecAgg+ run selects as a plain one) and whose ``aggregate_fit`` keeps what the workflow
  hands it: the unmasked K_c-weighted mean of the updates Δ and each client's unmasked
  ``FitRes`` metrics (its training statistics, or why it failed);
* :class:`StageGrid`, the Grid the workflow talks to: each of its four stages goes through
  :meth:`FlowerRuntime.exchange <fltp.fl.engine.runtimes.flower.runtime.FlowerRuntime.exchange>`, so the
  runtime's pull back-off, per-task time limits and failure accounting hold (a Grid's own
  ``send_and_receive`` pulls every 3 s on a deployment) and a node that drops out is named.

A client whose local update fails sends a zero update with weight 0 (see
:mod:`fltp.fl.experiments.flower_app.client_app`): it adds exactly nothing to the sum and the round
keeps its dropout tolerance for nodes that really vanish.
"""

from __future__ import annotations

import json
import logging
from collections import OrderedDict
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
import torch
from flwr.server.strategy import Strategy

from ...aggregation import learned_names
from ...clients import ClientData
from ...messages import Failure, SecureRound, TrainReply, TrainTask
from ...secagg import SecAggConfig, max_weight
from ...types import StateDict
from .wire import check_format, reply_from, task_config, train_stats, weights_record

if TYPE_CHECKING:
    from .runtime import FlowerRuntime

log = logging.getLogger(__name__)

#: the FitIns config key of the task: JSON, as a legacy config holds scalars only
TASK_KEY = "task"
#: the task's extra entries a client needs to count the values SecAgg+ clips
MAX_WEIGHT_KEY, CLIPPING_KEY = "secagg-max-weight", "secagg-clipping-range"
#: the FitRes metric of that count
CLIPPED_KEY = "secagg-clipped"


def secure_task_config(task: TrainTask, model: str, weight: int, clipping_range: float) -> dict[str, str]:
    """A train task as the FitIns config of a SecAgg+ round."""
    cfg = {**task_config(task, model), MAX_WEIGHT_KEY: int(weight), CLIPPING_KEY: float(clipping_range)}
    return {TASK_KEY: json.dumps(cfg)}


class ChosenTasks(Strategy):  # type: ignore[misc]
    """The legacy Strategy the workflow asks: it selects nothing and aggregates nothing."""

    def __init__(self, tasks: Sequence[tuple[Any, dict[str, str]]]) -> None:
        self.tasks = list(tasks)  # (ClientProxy, FitIns config) pairs
        self.results: list[tuple[Any, Any]] | None = None  # (ClientProxy, FitRes); None: never aggregated

    def initialize_parameters(self, client_manager: Any) -> None:
        return None

    def configure_fit(self, server_round: int, parameters: Any, client_manager: Any) -> list[tuple[Any, Any]]:
        from flwr.common import FitIns

        return [(proxy, FitIns(parameters, config)) for proxy, config in self.tasks]

    def aggregate_fit(self, server_round: int, results: list[tuple[Any, Any]], failures: list[Any]) -> tuple[None, dict]:
        self.results = list(results)
        return None, {}

    def configure_evaluate(self, server_round: int, parameters: Any, client_manager: Any) -> list:
        return []

    def aggregate_evaluate(self, server_round: int, results: list, failures: list) -> tuple[None, dict]:
        return None, {}

    def evaluate(self, server_round: int, parameters: Any) -> None:
        return None


class StageGrid:
    """The workflow's Grid: its stages' messages go through the runtime's exchange.
    ``limits``: node id -> seconds for the stage that trains; the key stages get the
    runtime's ``hello_timeout``. ``lost``: node id -> (failure kind, why) for nodes that
    did not answer a stage; ``upload_bytes``: the masked vectors received."""

    def __init__(self, runtime: FlowerRuntime, limits: Mapping[int, float | None]) -> None:
        self.runtime = runtime
        self.limits = dict(limits)
        self.lost: dict[int, tuple[str, str]] = {}
        self.stage = ""
        self.answered = 0
        self.upload_bytes = 0

    def send_and_receive(self, messages: Any, *, timeout: float | None = None) -> list[Any]:
        """The replies that came back (the workflow's ``timeout`` gives way to the limits)."""
        from flwr.common.secure_aggregation.secaggplus_constants import (
            RECORD_KEY_CONFIGS,
            Key,
            Stage,
        )

        msgs = list(messages)
        if msgs:
            self.stage = str(msgs[0].content.config_records[RECORD_KEY_CONFIGS][Key.STAGE])
        trains = self.stage == Stage.COLLECT_MASKED_VECTORS
        limits = [self.limits[m.metadata.dst_node_id] if trains else self.runtime.hello_timeout for m in msgs]
        replies = []
        for i, (outcome, payload) in self.runtime.exchange(msgs, limits):
            if outcome != "reply":
                self.lost.setdefault(msgs[i].metadata.dst_node_id, (outcome, f"{payload} (SecAgg+ {self.stage} stage)"))
                continue
            replies.append(payload)
            if trains:
                masked = payload.content.config_records[RECORD_KEY_CONFIGS].get(Key.MASKED_PARAMETERS, [])
                self.upload_bytes += sum(len(b) for b in masked)
        self.answered = len(replies)
        return replies


def train_secure(
    runtime: FlowerRuntime, weights: StateDict, tasks: Sequence[TrainTask], clients: Mapping[str, ClientData],
    config: SecAggConfig,
) -> SecureRound:
    """One train phase through SecAgg+: the mean update and a reply or Failure per task."""
    nodes = {t.client_id: getattr(clients.get(t.client_id), "node_id", None) for t in tasks}
    sendable = [t for t in tasks if isinstance(nodes[t.client_id], int)]
    if len(sendable) < 2:
        why = f"SecAgg+ needs at least 2 clients a round, {len(sendable)} could be sent the task"
        return SecureRound(None, [_unsent(t, nodes) or Failure(t.client_id, "error", why) for t in tasks])
    config.check_clients(len(sendable))
    grid = StageGrid(runtime, {nodes[t.client_id]: runtime._limit(t) for t in sendable})
    halted = (f"SecAgg+ stopped at its {{}} stage below the reconstruction threshold ({{}} of {len(sendable)} "
              "clients answered): no update this round")
    try:
        strategy = _run_workflow(runtime, grid, weights, sendable, nodes, config)
        halted = halted.format(grid.stage, grid.answered)
    except (KeyError, TypeError, ValueError) as exc:  # a malformed reply fails the round, not the run
        log.warning("SecAgg+ stopped at its %s stage: %s: %s", grid.stage, type(exc).__name__, exc)
        strategy, halted = ChosenTasks([]), f"SecAgg+ stopped at its {grid.stage} stage: {type(exc).__name__}: {exc}"
    results = {proxy.node_id: fitres for proxy, fitres in strategy.results or []}
    replies: list[TrainReply | Failure] = []
    for t in tasks:
        node = nodes[t.client_id]
        if node in results:
            replies.append(_read(t, results[node]))
        elif node in grid.lost:
            kind, why = grid.lost[node]
            replies.append(Failure(t.client_id, kind, why))  # type: ignore[arg-type]
        else:
            replies.append(_unsent(t, nodes) or Failure(t.client_id, "error", halted))
    clipped = sum(int(f.metrics.get(CLIPPED_KEY, 0)) for f in results.values())
    stated = {t.client_id: int(results[nodes[t.client_id]].num_examples) for t in tasks if nodes[t.client_id] in results}
    mean, replies = _mean(weights, replies, stated, next(iter(results.values()), None))
    return SecureRound(mean, replies, grid.upload_bytes, clipped)


def _unsent(task: TrainTask, nodes: Mapping[str, Any]) -> Failure | None:
    if isinstance(nodes[task.client_id], int):
        return None
    return Failure(task.client_id, "error", "client is not served by any SuperNode this round")


def _run_workflow(
    runtime: FlowerRuntime, grid: StageGrid, weights: StateDict, tasks: Sequence[TrainTask], nodes: Mapping[str, Any],
    config: SecAggConfig,
) -> ChosenTasks:
    """Run Flower's SecAgg+ workflow on ``tasks``; the strategy that saw its result."""
    from flwr.app import ConfigRecord, Context, RecordDict
    from flwr.server import SimpleClientManager
    from flwr.server.compat import LegacyContext
    from flwr.server.compat.grid_client_proxy import GridClientProxy
    from flwr.server.workflow import SecAggPlusWorkflow
    from flwr.server.workflow.constant import MAIN_CONFIGS_RECORD, MAIN_PARAMS_RECORD, Key

    weight = max_weight([t.num_scenes for t in tasks])
    manager = SimpleClientManager()
    chosen = []
    for t in tasks:
        proxy = GridClientProxy(nodes[t.client_id], grid, run_id=0)  # type: ignore[arg-type]
        manager.register(proxy)
        chosen.append((proxy, secure_task_config(t, runtime.model, weight, config.clipping_range)))
    strategy = ChosenTasks(chosen)
    context = LegacyContext(Context(run_id=0, node_id=0, node_config={}, state=RecordDict(), run_config={}),
                            strategy=strategy, client_manager=manager)
    context.state.config_records[MAIN_CONFIGS_RECORD] = ConfigRecord({Key.CURRENT_ROUND: int(tasks[0].round)})
    context.state.array_records[MAIN_PARAMS_RECORD] = weights_record(weights)
    SecAggPlusWorkflow(max_weight=float(weight), **config.workflow_arguments())(grid, context)  # type: ignore[arg-type]
    return strategy


def _read(task: TrainTask, fitres: Any) -> TrainReply | Failure:
    """A client's FitRes as its reply: its statistics (or its failure) travel unmasked in
    the metrics; its weight K_c is the ``num_examples`` its masked vector was scaled by."""
    try:
        cfg = dict(fitres.metrics)
        check_format(cfg, "secure train reply")
        if cfg.get("kind") == "failure":
            reply: TrainReply | Failure = reply_from(cfg)  # type: ignore[assignment]
        else:
            reply = TrainReply(str(cfg["client-id"]), OrderedDict(), int(fitres.num_examples), train_stats(cfg))
    except (KeyError, TypeError, ValueError) as exc:
        return Failure(task.client_id, "error", f"unreadable reply: {type(exc).__name__}: {exc}")
    if reply.client_id != task.client_id:
        return Failure(task.client_id, "error", f"reply names client {reply.client_id!r}")
    return reply


def _mean(
    weights: StateDict, replies: list[TrainReply | Failure], stated: Mapping[str, int], fitres: Any
) -> tuple[OrderedDict[str, torch.Tensor] | None, list[TrainReply | Failure]]:
    """The unmasked mean as tensors of the learned names. None where no update is in it, or,
    with every reply then a Failure, where the sum holds a weight the server cannot account
    for (a failed or unreadable reply that stated K_c > 0) or does not fit the model."""
    if not any(isinstance(r, TrainReply) for r in replies):
        return None, replies
    from flwr.common import parameters_to_ndarrays

    why = next((f"client {r.client_id} is in the sum with K_c = {stated[r.client_id]} but {r.describe()}"
                for r in replies if isinstance(r, Failure) and stated.get(r.client_id, 0) != 0), None)
    names = learned_names(weights)
    arrays = parameters_to_ndarrays(fitres.parameters)
    flat = np.concatenate([a.reshape(-1) for a in arrays]) if arrays else np.zeros(0)
    count = sum(weights[n].numel() for n in names)
    if why is None and flat.size != count:
        why = f"the unmasked mean has {flat.size} values, the model's learned tensors {count}"
    if why is not None:
        return None, [r if isinstance(r, Failure) else Failure(r.client_id, "shape", f"aggregate discarded: {why}")
                      for r in replies]
    mean: OrderedDict[str, torch.Tensor] = OrderedDict()
    offset = 0
    for name in names:
        n = weights[name].numel()
        mean[name] = torch.from_numpy(flat[offset: offset + n].astype(np.float64)).reshape(weights[name].shape)
        offset += n
    return mean, replies
