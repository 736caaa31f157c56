"""Compressed uploads: what a client sends instead of its full weights, and what it costs.

A client sends its update Δ = w_c - w (over the learned tensors: floating point, finite in
the global model, in the model's order) as an :class:`EncodedUpdate`, whose flat arrays are
the payload on the wire:

``none``  no encoding: the full weights (4 bytes an entry of float32);
``fp16``  ``values``: Δ in float16 (2 bytes an entry; relative error ≤ 2⁻¹¹ in float16's range);
``int8``  ``values``: per tensor q = round(Δ / s), s = max|Δ| / 127, as int8, and ``scales``:
          one float32 s a tensor (1 byte an entry plus 4 a tensor; absolute error ≤ s / 2);
``topk``  per tensor, the ceil(topk_fraction · n) entries of largest magnitude of Δ + r:
          ``values`` (float32) and ``indices`` (int32, within the tensor). r, the
          error-feedback residual, is what the client left unsent so far (Stich et al. 2018):
          the client keeps it for its next round.

:func:`encode_update` runs on the client's side of a runtime, with the client's residual;
:func:`decode_update` on the server, which keeps its own copy of the tensors that are not
learned (integer counters, constant masks: they are not sent). The download (the global
model) is sent in full: a client needs it exactly, and one that has not trained for rounds
holds no earlier model a delta could refer to.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from enum import Enum

import torch
from torch import Tensor

from .aggregation import learned_names
from .types import StateDict


class Compression(str, Enum):
    """``[fl] compression``: how a client encodes its upload."""

    NONE = "none"
    FP16 = "fp16"
    INT8 = "int8"
    TOPK = "topk"


COMPRESSIONS = tuple(c.value for c in Compression)
#: the payload arrays of each code, in the order they go on the wire
PAYLOAD = {"fp16": ("values",), "int8": ("values", "scales"), "topk": ("values", "indices")}
_DTYPES = {("fp16", "values"): torch.float16, ("int8", "values"): torch.int8, ("int8", "scales"): torch.float32,
           ("topk", "values"): torch.float32, ("topk", "indices"): torch.int32}

Residual = Mapping[str, Tensor]


def topk_count(numel: int, fraction: float) -> int:
    return max(1, math.ceil(fraction * numel))


@dataclass(frozen=True)
class EncodedUpdate:
    """A client's update as its code sends it: ``arrays`` are the payload (flat tensors,
    :data:`PAYLOAD`), over the learned tensors of the global model it was trained from."""

    kind: str
    arrays: Mapping[str, Tensor]

    @property
    def nbytes(self) -> int:
        """The payload's bytes: what the upload costs on the wire (framing aside)."""
        return sum(t.numel() * t.element_size() for t in self.arrays.values())


def _int8(delta: Tensor) -> tuple[Tensor, Tensor]:
    """(q, s) of one tensor's Δ (float64): int8 entries and their float32 scale."""
    top = float(delta.abs().max()) if delta.numel() else 0.0
    scale = torch.tensor(top / 127.0, dtype=torch.float32)
    if top == 0.0:
        return torch.zeros(delta.numel(), dtype=torch.int8), scale
    q = torch.round(delta.flatten() / scale.double()).clamp_(-127, 127).to(torch.int8)
    return q, scale


def _topk(delta: Tensor, fraction: float) -> tuple[Tensor, Tensor]:
    """(values, indices) of the largest entries of one tensor's Δ (float64)."""
    flat = delta.flatten().float()
    idx = flat.abs().topk(topk_count(flat.numel(), fraction)).indices
    return flat[idx], idx.to(torch.int32)


def encode_update(
    kind: str, reference: StateDict, weights: StateDict, fraction: float = 0.01, residual: Residual | None = None,
) -> tuple[EncodedUpdate, OrderedDict[str, Tensor] | None]:
    """The client's side: ``weights - reference`` (plus ``residual``, top-k only) encoded,
    and the residual to keep for the next round (None but for top-k)."""
    if kind not in PAYLOAD:
        raise ValueError(f"cannot encode an update as {kind!r}; codes: {', '.join(PAYLOAD)}")
    parts: dict[str, list[Tensor]] = {a: [] for a in PAYLOAD[kind]}
    kept: OrderedDict[str, Tensor] = OrderedDict()
    memory = residual or {}
    for n in learned_names(reference):
        delta = weights[n].double() - reference[n].double()
        if kind == "fp16":
            parts["values"].append(delta.flatten().half())
        elif kind == "int8":
            q, scale = _int8(delta)
            parts["values"].append(q)
            parts["scales"].append(scale.reshape(1))
        else:
            if n in memory:
                delta = delta + memory[n]
            values, idx = _topk(delta, fraction)
            sent = torch.zeros(delta.numel(), dtype=torch.float64)
            sent[idx.long()] = values.double()
            kept[n] = (delta - sent.view_as(delta)).float()
            parts["values"].append(values)
            parts["indices"].append(idx)
    arrays = {a: torch.cat(p) if p else torch.zeros(0, dtype=_DTYPES[kind, a]) for a, p in parts.items()}
    return EncodedUpdate(kind, arrays), (kept if kind == "topk" else None)


def _check_payload(update: EncodedUpdate, sizes: Sequence[int], fraction: float) -> None:
    if set(update.arrays) != set(PAYLOAD[update.kind]):
        raise ValueError(f"a {update.kind} update holds {sorted(update.arrays)}, expected {list(PAYLOAD[update.kind])}")
    per_tensor = {"fp16": list(sizes), "int8": list(sizes), "topk": [topk_count(n, fraction) for n in sizes]}[update.kind]
    for name, array in update.arrays.items():
        want = len(sizes) if name == "scales" else sum(per_tensor)
        if array.dtype != _DTYPES[update.kind, name] or array.dim() != 1 or array.numel() != want:
            raise ValueError(f"{update.kind} {name!r} is {array.dtype} of shape {tuple(array.shape)}, expected "
                             f"{_DTYPES[update.kind, name]} of {want} entries")


def decode_update(
    update: EncodedUpdate, reference: StateDict, fraction: float = 0.01, names: Sequence[str] | None = None,
) -> OrderedDict[str, Tensor]:
    """The server's side: the weights ``update`` encodes against ``reference`` (tensors that
    are not learned are the reference's; ``names``: its learned tensors, where the caller
    has them). A payload that does not fit raises ValueError."""
    names = learned_names(reference) if names is None else names
    if update.kind not in PAYLOAD:
        raise ValueError(f"unknown update code {update.kind!r}")
    _check_payload(update, [reference[n].numel() for n in names], fraction)
    out: OrderedDict[str, Tensor] = OrderedDict((n, t.clone()) for n, t in reference.items())
    values = update.arrays["values"]
    at = 0
    for i, n in enumerate(names):
        ref = reference[n].double()
        if update.kind == "topk":
            k = topk_count(ref.numel(), fraction)
            idx = update.arrays["indices"][at: at + k].long()
            if k and (int(idx.min()) < 0 or int(idx.max()) >= ref.numel()):
                raise ValueError(f"top-k indices of {n!r} fall outside its {ref.numel()} entries")
            sent = torch.zeros(ref.numel(), dtype=torch.float64)
            sent[idx] = values[at: at + k].double()
        else:
            k = ref.numel()
            sent = values[at: at + k].double()
            if update.kind == "int8":
                sent = sent * update.arrays["scales"][i].double()
        at += k
        out[n] = (ref + sent.view_as(ref)).to(reference[n].dtype)
    return out
