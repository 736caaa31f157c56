"""The messages a runtime moves between the server and the clients.

The server builds tasks, a runtime delivers them to clients and brings back replies or
failures; it decides nothing. Two kinds of task: ``query`` (ALFLTP's value phase,
Power-of-Choice's loss probe) and ``train`` (one local update). :func:`handle_train` and
:func:`handle_query` are the framework-free client handlers every runtime calls on the
client's side (the in-process runtime directly, a Flower ``ClientApp`` after unpacking).
"""

from __future__ import annotations

import time
from collections import OrderedDict
from dataclasses import dataclass, replace
from typing import Literal, Union

from torch import Tensor, nn

from .aggregation import check_update
from .clients import ClientData
from .compression import Compression, EncodedUpdate, Residual, encode_update
from .local_update import (
    ClientTimeout,
    ClientValues,
    LocalUpdateConfig,
    TrainStats,
    client_values,
    local_update,
)
from .types import StateDict

FailureKind = Literal["error", "timeout", "nonfinite", "shape"]


@dataclass(frozen=True)
class TrainTask:
    """Train client ``client_id`` on its first ``num_scenes`` scenes from the sent weights."""

    round: int
    client_id: str
    num_scenes: int  # K_c when the round selected it
    seed: int  # torch seed of this client-round
    update: LocalUpdateConfig
    timeout: float | None = None  # seconds; None = no limit
    compression: str = "none"  # how the client encodes its update (fltp.fl.engine.compression)
    topk_fraction: float = 0.01


@dataclass(frozen=True)
class QueryTask:
    """Compute client ``client_id``'s values under the sent weights."""

    round: int
    client_id: str
    num_scenes: int
    batch_size: int = 32
    device: str = "cpu"
    timeout: float | None = None
    mc_passes: int = 0  # MC-dropout passes for the epistemic value; 0 = not computed (NaN)
    seed: int = 0  # torch seed of the MC-dropout masks of this client-round
    precision: str = "fp32"  # of the forward passes (fltp.model.precision); the client resolves "auto"


@dataclass(frozen=True)
class TrainReply:
    client_id: str
    weights: OrderedDict[str, Tensor] | EncodedUpdate  # encoded where the task asked for compression
    num_scenes: int
    stats: TrainStats


@dataclass(frozen=True)
class QueryReply:
    client_id: str
    values: ClientValues


@dataclass(frozen=True)
class Failure:
    """A task that produced nothing usable; the round goes on without it."""

    client_id: str
    kind: FailureKind
    message: str
    seconds: float = 0.0

    def describe(self) -> str:
        return f"{self.kind}: {self.message}"


Reply = Union[TrainReply, QueryReply, Failure]


@dataclass(frozen=True)
class SecureRound:
    """A sum-only (SecAgg+) train phase: the server gets the mean, never one update.

    ``mean_delta``: the K_c-weighted mean of the returned clients' updates Δ_c = w_c - w
    over the learned tensors (float64), or None where there is none (the protocol stopped
    below its reconstruction threshold, or no client returned). ``replies``: one per task,
    in task order: a TrainReply with empty weights for a client whose update is in the mean
    (its K_c is the weight it stated), else a Failure. ``upload_bytes``: the masked vectors
    received; ``clipped``: the values the clients' quantisation clipped (0 keeps
    :func:`~fltp.fl.engine.secagg.quantisation_bound`)."""

    mean_delta: OrderedDict[str, Tensor] | None
    replies: list[TrainReply | Failure]
    upload_bytes: int = 0
    clipped: int = 0


def _deadline(timeout: float | None) -> float | None:
    return None if not timeout else time.monotonic() + float(timeout)


def _round_scenes(client: ClientData, num_scenes: int):
    scenes = list(client.scenes())
    if len(scenes) < num_scenes:
        raise ValueError(f"client has {len(scenes)} scenes, the round selected it with {num_scenes}")
    return scenes[:num_scenes]


def handle_train(model: nn.Module, weights: StateDict, client: ClientData, task: TrainTask) -> TrainReply:
    """The client's side of a train task: read its round's scenes, run the local update."""
    deadline = _deadline(task.timeout)
    scenes = _round_scenes(client, task.num_scenes)
    if deadline is not None and time.monotonic() > deadline:
        raise ClientTimeout("ran past its time budget while loading its scenes")
    result = local_update(model, weights, scenes, task.update, task.seed, deadline=deadline)
    return TrainReply(task.client_id, result.weights, result.num_scenes, result.stats)


def handle_query(model: nn.Module, weights: StateDict, client: ClientData, task: QueryTask) -> QueryReply:
    """The client's side of a value query."""
    deadline = _deadline(task.timeout)
    scenes = _round_scenes(client, task.num_scenes)
    values = client_values(
        model, weights, scenes, task.batch_size, task.device, deadline=deadline, mc_passes=task.mc_passes,
        mc_seed=task.seed, precision=task.precision,
    )
    return QueryReply(task.client_id, values)


def encode_reply(reply: TrainReply | Failure, reference: StateDict, task: TrainTask,
                 residual: Residual | None) -> tuple[TrainReply | Failure, Residual | None]:
    """A train reply as its client sends it under ``task.compression``, and the client's
    residual afterwards (failures, and replies under ``none``, go as they are; weights that
    do not fit the model become the client's failure, as the server's check would make them)."""
    if task.compression == Compression.NONE or not isinstance(reply, TrainReply):
        return reply, residual
    reason = check_update(reference, reply.weights)  # a client encodes only an update that fits
    if reason is not None:
        kind, _, message = reason.partition(": ")
        return Failure(reply.client_id, kind, message), residual  # type: ignore[arg-type]
    encoded, kept = encode_update(task.compression, reference, reply.weights, task.topk_fraction, residual)
    return replace(reply, weights=encoded), kept
