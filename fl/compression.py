"""Compressed uploads: what a client sends instead of its full weights, and what it costs.

A client sends its update Δ = w_c - w (over the learned tensors: floating point, finite in
the global model) in one of four codes:

``none``  float32 as it is (4 bytes an entry);
``fp16``  rounded to float16 (2 bytes an entry; relative error ≤ 2⁻¹¹ in float16's range);
``int8``  per tensor, q = round(Δ / s) with s = max|Δ| / 127 (1 byte an entry and one
          float32 scale; absolute error ≤ s / 2);
``topk``  per tensor, the ceil(topk_fraction · n) entries of largest magnitude of Δ + r as
          (float32 value, int32 index) pairs; r, the error-feedback residual, is what the
          client left unsent so far (Stich et al. 2018), and it carries over to the client's
          next round.

The server decodes and aggregates as before. Other tensors (integer counters, constant
masks) are not learned and not sent: the server keeps its own. :class:`UploadCodec` holds
the clients' residuals (each client's own memory, one model's size per client that has
trained) and is checkpointed with the server, so a resumed run sends what an uninterrupted
one does. The download (the global model) is sent in full.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from collections.abc import Mapping, Sequence
from typing import Any

import torch
from torch import Tensor

from .aggregation import StateDict, learned_names

COMPRESSIONS = ("none", "fp16", "int8", "topk")
_INDEX_BYTES = 4
_SCALE_BYTES = 4


def topk_count(numel: int, fraction: float) -> int:
    return max(1, math.ceil(fraction * numel))


def encoded_bytes(kind: str, shapes: Sequence[int], fraction: float = 0.01) -> int:
    """Bytes on the wire of one update whose learned tensors have ``shapes`` entries each."""
    if kind == "none":
        return sum(4 * n for n in shapes)
    if kind == "fp16":
        return sum(2 * n for n in shapes)
    if kind == "int8":
        return sum(n + _SCALE_BYTES for n in shapes)
    if kind == "topk":
        return sum(topk_count(n, fraction) * (4 + _INDEX_BYTES) for n in shapes)
    raise ValueError(f"unknown compression {kind!r}")


def roundtrip(kind: str, delta: Tensor, fraction: float = 0.01) -> Tensor:
    """``delta`` (float64) as the server decodes it after ``kind`` (top-k without memory)."""
    if kind == "none":
        return delta
    if kind == "fp16":
        return delta.half().double()
    if kind == "int8":
        top = float(delta.abs().max()) if delta.numel() else 0.0
        if top == 0.0:
            return torch.zeros_like(delta)
        scale = torch.tensor(top / 127.0, dtype=torch.float32).double()
        return torch.round(delta / scale).clamp_(-127, 127).to(torch.int8).double() * scale
    if kind == "topk":
        flat = delta.flatten().float()
        idx = flat.abs().topk(topk_count(flat.numel(), fraction)).indices
        out = torch.zeros_like(flat, dtype=torch.float64)
        out[idx] = flat[idx].double()
        return out.view_as(delta)
    raise ValueError(f"unknown compression {kind!r}")


class UploadCodec:
    """Encodes each client's upload (as the client would) and decodes it (as the server
    does), keeping the top-k residuals between rounds."""

    def __init__(self, kind: str, topk_fraction: float = 0.01) -> None:
        if kind not in COMPRESSIONS:
            raise ValueError(f"unknown compression {kind!r}")
        self.kind = kind
        self.fraction = topk_fraction
        self.residuals: dict[str, OrderedDict[str, Tensor]] = {}

    def wire_bytes(self, reference: StateDict, names: Sequence[str] | None = None) -> int:
        """Bytes one upload costs against the global model ``reference`` (``names``: its
        :func:`~fltp.fl.aggregation.learned_names`, where the caller has them)."""
        names = learned_names(reference) if names is None else names
        return encoded_bytes(self.kind, [reference[n].numel() for n in names], self.fraction)

    def transmit(
        self, client_id: str, reference: StateDict, weights: StateDict, names: Sequence[str] | None = None
    ) -> OrderedDict[str, Tensor]:
        """The weights the server reconstructs from ``client_id``'s compressed update
        (``names`` as for :meth:`wire_bytes`)."""
        out: OrderedDict[str, Tensor] = OrderedDict((n, t.clone()) for n, t in reference.items())
        memory = self.residuals.get(client_id, {}) if self.kind == "topk" else {}
        kept: OrderedDict[str, Tensor] = OrderedDict()
        for n in learned_names(reference) if names is None else names:
            ref = reference[n].double()
            delta = weights[n].double() - ref
            if n in memory:
                delta = delta + memory[n]
            sent = roundtrip(self.kind, delta, self.fraction)
            if self.kind == "topk":
                kept[n] = (delta - sent).float()
            out[n] = (ref + sent).to(reference[n].dtype)
        if self.kind == "topk":
            self.residuals[client_id] = kept
        return out

    def state_dict(self) -> dict[str, Any]:
        return {"residuals": {c: dict(r) for c, r in self.residuals.items()}}

    def load_state_dict(self, state: Mapping[str, Any]) -> None:
        self.residuals = {c: OrderedDict(r) for c, r in state["residuals"].items()}
