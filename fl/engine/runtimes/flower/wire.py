"""The Flower runtime's wire format: tasks, replies and weights as Flower records.

See :mod:`fltp.fl.engine.runtimes.flower.runtime` for what travels when."""

from __future__ import annotations

import json
import logging
import math
from collections import OrderedDict
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import torch

from ...compression import PAYLOAD, EncodedUpdate
from ...local_update import ClientValues, LocalUpdateConfig, TrainStats
from ...messages import Failure, QueryReply, QueryTask, TrainReply, TrainTask
from ...types import StateDict

log = logging.getLogger(__name__)

#: message types (Flower's "<category>.<action>"; "train" is "train.default")
INFO = "query.info"
VALUES = "query.values"
TRAIN = "train"

#: the version of the record layout below; a node that speaks another is left out
WIRE_FORMAT = "fltp-flower-v3"  # v2: weights packed into one array per dtype; v3: encoded updates

#: seconds a reply may take past its task's own limit (transfer, queueing)
DEFAULT_GRACE = 30.0


class WireError(ValueError):
    """A record does not hold what the fltp wire format says it should."""


# --- weights -------------------------------------------------------------------------------


#: the record key of the weights' layout (names, dtypes, shapes in order, as JSON bytes)
LAYOUT_KEY = "layout"


def weights_record(weights: StateDict) -> Any:
    """The weights as a Flower ``ArrayRecord`` of one flat array per dtype plus their layout
    (keys and order kept, dtypes exact). Flower moves every array as objects of their own,
    one request each between a SuperNode and its ClientApp process: a model's hundreds of
    small tensors sent one by one took seconds a message."""
    from flwr.app import Array, ArrayRecord

    layout, flat = [], {}
    for name, tensor in weights.items():
        if tensor.dtype == torch.bfloat16:
            raise WireError(f"weight {name!r}: bfloat16 has no NumPy dtype and cannot be sent; cast the model to float32")
        array = tensor.detach().cpu().numpy()
        layout.append([name, array.dtype.str, list(array.shape)])
        flat.setdefault(array.dtype.str, []).append(array.reshape(-1))
    record = ArrayRecord()
    record[LAYOUT_KEY] = Array(np.frombuffer(json.dumps(layout).encode(), dtype=np.uint8).copy())
    for dtype, parts in flat.items():
        record[dtype] = Array(np.concatenate(parts))
    return record


def record_weights(record: Any) -> OrderedDict[str, torch.Tensor]:
    """What :func:`weights_record` packed, as a CPU state dict (tensors own their memory)."""
    if LAYOUT_KEY not in record:
        raise WireError(f"weights record without its {LAYOUT_KEY!r} entry: the sender speaks another wire format")
    layout = _layout(record[LAYOUT_KEY].numpy())
    return _unpack(layout, {dtype: record[dtype].numpy() for dtype in {d for _, d, _ in layout}})


def arrays_weights(arrays: Sequence[np.ndarray]) -> OrderedDict[str, torch.Tensor]:
    """What :func:`weights_record` packed, from its arrays in order (the layout first), as
    legacy Flower ``Parameters`` carry them: numbered, without their names."""
    if not arrays:
        raise WireError("weights without their layout array: the sender speaks another wire format")
    return _unpack(_layout(arrays[0]), {a.dtype.str: a for a in arrays[1:]})


def _layout(array: np.ndarray) -> list[tuple[str, str, list[int]]]:
    """The (name, dtype, shape) entries of a packed layout array."""
    return json.loads(array.tobytes().decode())


def _unpack(layout: Sequence[tuple[str, str, list[int]]], flat: Mapping[str, np.ndarray]) -> OrderedDict[str, torch.Tensor]:
    offsets = dict.fromkeys(flat, 0)
    out: OrderedDict[str, torch.Tensor] = OrderedDict()
    for name, dtype, shape in layout:
        n = int(np.prod(shape, dtype=np.int64))
        part = flat[dtype][offsets[dtype]: offsets[dtype] + n]
        offsets[dtype] += n
        out[name] = torch.from_numpy(np.array(part, copy=True).reshape(shape))
    return out


def update_record(update: EncodedUpdate) -> Any:
    """An encoded update as an ``ArrayRecord``: its payload arrays, one Array each."""
    from flwr.app import Array, ArrayRecord

    record = ArrayRecord()
    for name, tensor in update.arrays.items():
        record[name] = Array(tensor.detach().cpu().numpy())
    return record


def record_update(kind: str, record: Any) -> EncodedUpdate:
    """The :class:`EncodedUpdate` of code ``kind`` that :func:`update_record` packed."""
    if kind not in PAYLOAD:
        raise WireError(f"unknown update code {kind!r}")
    missing = [a for a in PAYLOAD[kind] if a not in record]
    if missing:
        raise WireError(f"a {kind} update without its {', '.join(missing)} array(s)")
    return EncodedUpdate(kind, {a: torch.from_numpy(np.array(record[a].numpy(), copy=True)) for a in PAYLOAD[kind]})


def payload_bytes(record: Any) -> tuple[int, int]:
    """(bytes of an ``ArrayRecord``'s arrays, bytes of their serialized form on the wire:
    NumPy's .npy, a header of about 128 bytes an array)."""
    arrays = [record[k] for k in record]
    return sum(int(a.numpy().nbytes) for a in arrays), sum(len(a.data) for a in arrays)


# --- tasks ---------------------------------------------------------------------------------


def _opt(value: float | None) -> float:
    return float(value) if value else 0.0


def _none_if_zero(value: Any) -> float | None:
    value = float(value)
    return value if value > 0 else None


def task_config(task: TrainTask | QueryTask, model: str = "") -> dict[str, Any]:
    """A task as ``ConfigRecord`` values (``model``: an optional model description for
    the ClientApp, e.g. JSON)."""
    base: dict[str, Any] = {
        "format": WIRE_FORMAT,
        "round": int(task.round),
        "client-id": str(task.client_id),
        "num-scenes": int(task.num_scenes),
        "timeout": _opt(task.timeout),
        "model": model,
    }
    if isinstance(task, TrainTask):
        u = task.update
        base.update(
            {
                "seed": int(task.seed),
                "epochs": int(u.epochs),
                "batch-size": int(u.batch_size),
                "lr": float(u.lr),
                "epoch-lrs": [float(r) for r in u.epoch_lrs],
                "output-lr-scale": float(u.output_lr_scale),
                "weight-decay": float(u.weight_decay),
                "betas": [float(b) for b in u.betas],
                "eps": float(u.eps),
                "device": str(u.device),
                "precision": str(u.precision),
                "proximal-mu": float(u.proximal_mu),
                "compression": str(task.compression),
                "topk-fraction": float(task.topk_fraction),
            }
        )
    else:
        base.update(
            {"batch-size": int(task.batch_size), "device": str(task.device), "mc-passes": int(task.mc_passes),
             "seed": int(task.seed), "precision": str(task.precision)}
        )
    return base


def check_format(cfg: Mapping[str, Any], what: str) -> None:
    if cfg.get("format") != WIRE_FORMAT:
        raise WireError(f"{what}: wire format {cfg.get('format')!r}, expected {WIRE_FORMAT!r} (mismatched fltp versions?)")


def train_task_from(cfg: Mapping[str, Any]) -> TrainTask:
    check_format(cfg, "train task")
    update = LocalUpdateConfig(
        epochs=int(cfg["epochs"]), batch_size=int(cfg["batch-size"]), lr=float(cfg["lr"]),
        weight_decay=float(cfg["weight-decay"]), betas=tuple(float(b) for b in cfg["betas"]),  # type: ignore[arg-type]
        eps=float(cfg["eps"]), device=str(cfg["device"]),
        epoch_lrs=tuple(float(r) for r in cfg.get("epoch-lrs", [])),
        output_lr_scale=float(cfg.get("output-lr-scale", 1.0)),
        precision=str(cfg.get("precision", "fp32")),  # absent: an older server
        proximal_mu=float(cfg.get("proximal-mu", 0.0)),
    )
    return TrainTask(
        int(cfg["round"]), str(cfg["client-id"]), int(cfg["num-scenes"]), int(cfg["seed"]), update,
        _none_if_zero(cfg["timeout"]), compression=str(cfg.get("compression", "none")),
        topk_fraction=float(cfg.get("topk-fraction", 0.01)),
    )


def query_task_from(cfg: Mapping[str, Any]) -> QueryTask:
    check_format(cfg, "query task")
    return QueryTask(
        int(cfg["round"]), str(cfg["client-id"]), int(cfg["num-scenes"]), int(cfg["batch-size"]),
        str(cfg["device"]), _none_if_zero(cfg["timeout"]),
        mc_passes=int(cfg.get("mc-passes", 0)), seed=int(cfg.get("seed", 0)),  # absent: an older server
        precision=str(cfg.get("precision", "fp32")),
    )


# --- replies -------------------------------------------------------------------------------


def reply_config(reply: TrainReply | QueryReply | Failure) -> dict[str, Any]:
    """A reply (or a client-side failure) as ``ConfigRecord`` values."""
    base: dict[str, Any] = {"format": WIRE_FORMAT, "client-id": str(reply.client_id)}
    if isinstance(reply, Failure):
        base.update({"kind": "failure", "failure": reply.kind, "message": reply.message, "seconds": float(reply.seconds)})
    elif isinstance(reply, TrainReply):
        s = reply.stats
        base.update(
            {"kind": "train", "num-scenes": int(reply.num_scenes), "reg": float(s.reg), "cls": float(s.cls),
             "steps": int(s.steps), "seconds": float(s.seconds), "loss-sq": float(s.loss_sq),
             "compression": reply.weights.kind if isinstance(reply.weights, EncodedUpdate) else "none"}
        )
    else:
        v = reply.values
        base.update(
            {"kind": "values", "nll": float(v.nll), "au": float(v.au), "loss": float(v.loss),
             "num-scenes": int(v.num_scenes), "seconds": float(v.seconds), "epistemic": float(v.epistemic)}
        )
    return base


def reply_from(cfg: Mapping[str, Any], weights: Any = None, update: Any = None) -> TrainReply | QueryReply | Failure:
    """The reply a ``ConfigRecord`` (and, for training, the ``ArrayRecord`` of its weights
    or of its encoded update) holds."""
    check_format(cfg, "reply")
    cid = str(cfg["client-id"])
    kind = cfg["kind"]
    if kind == "failure":
        fkind = str(cfg["failure"])
        if fkind not in ("error", "timeout", "nonfinite", "shape"):
            fkind = "error"
        return Failure(cid, fkind, str(cfg["message"]), float(cfg["seconds"]))  # type: ignore[arg-type]
    if kind == "train":
        code = str(cfg.get("compression", "none"))
        if (weights if code == "none" else update) is None:
            raise WireError(f"train reply of client {cid!r} holds no {'weights' if code == 'none' else 'update'}")
        sent = record_weights(weights) if code == "none" else record_update(code, update)
        return TrainReply(cid, sent, int(cfg["num-scenes"]), train_stats(cfg))
    if kind == "values":
        values = ClientValues(
            float(cfg["nll"]), float(cfg["au"]), float(cfg["loss"]), int(cfg["num-scenes"]), float(cfg["seconds"]),
            float(cfg.get("epistemic", math.nan)),  # a node without it: NaN, a failed value
        )
        return QueryReply(cid, values)
    raise WireError(f"reply of client {cid!r} has unknown kind {kind!r}")


def train_stats(cfg: Mapping[str, Any]) -> TrainStats:
    """The training statistics of a train reply's ``ConfigRecord`` values."""
    return TrainStats(
        float(cfg["reg"]), float(cfg["cls"]), int(cfg["steps"]), float(cfg["seconds"]),
        float(cfg.get("loss-sq", math.nan)),  # a node without it: NaN, "not reported"
    )
