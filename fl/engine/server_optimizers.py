"""Server optimisers on the aggregated update (``[fl] server_optimizer``), as in Reddi et
al., "Adaptive Federated Optimization" (ICLR 2021), and written as Flower writes them
(``FedAvgM``, ``FedAdam``, ``FedYogi``, ``FedAdagrad``), so that the same updates give the
same weights:

* ``sgd_momentum`` (FedAvgM): g = w - mean, m = momentum m + g (m = g in the first step),
  w <- w - lr m;
* ``adam``, ``yogi``, ``adagrad`` (FedOpt): Δ = mean - w, m = β1 m + (1 - β1) Δ, and
  v = β2 v + (1 - β2) Δ² (Adam), v - (1 - β2) Δ² sign(v - Δ²) (Yogi), v + Δ² (Adagrad);
  w <- w + η m / (√v + τ), Adam's η bias-corrected as Flower's FedAdam does it
  (η √(1 - β2^(t+1)) / (1 - β1^(t+1)) in round t).

Each is an update step on the aggregate (:mod:`fltp.fl.engine.update_steps`) whose moments
are kept in float64 over the learned tensors and go into the server's checkpoint.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from collections.abc import Mapping, Sequence
from typing import Any

import torch
from fltp.model import did_you_mean
from torch import Tensor

from .types import StateDict
from .update_steps import RoundInfo

SERVER_OPTIMIZERS = ("none", "sgd_momentum", "adam", "yogi", "adagrad")
#: each optimiser's parameters and their defaults (Flower's), [fl.server_optimizer_params]
SERVER_OPTIMIZER_PARAMS: dict[str, dict[str, float]] = {
    "none": {},
    "sgd_momentum": {"lr": 1.0, "momentum": 0.9},
    "adam": {"lr": 0.1, "beta1": 0.9, "beta2": 0.99, "tau": 1e-9},
    "yogi": {"lr": 0.01, "beta1": 0.9, "beta2": 0.99, "tau": 1e-3},
    "adagrad": {"lr": 0.1, "beta1": 0.0, "tau": 1e-9},
}


def check_server_optimizer(name: str, params: Mapping[str, Any]) -> dict[str, float]:
    """The optimiser's parameters completed with the defaults; one line naming the key
    where they are wrong."""
    if name not in SERVER_OPTIMIZERS:
        raise ValueError(f"[fl] server_optimizer {name!r} is not one of {', '.join(SERVER_OPTIMIZERS)}"
                         f"{did_you_mean(str(name), SERVER_OPTIMIZERS)}")
    accepted = SERVER_OPTIMIZER_PARAMS[name]
    for key, value in params.items():
        if key not in accepted:
            raise ValueError(f"[fl.server_optimizer_params] {key!r} is not a parameter of {name}"
                             f"{did_you_mean(key, accepted)} (valid: {', '.join(accepted) or 'none'})")
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise ValueError(f"[fl.server_optimizer_params] {key} must be a number, got {value!r}")
    out = {k: float(v) for k, v in {**accepted, **params}.items()}
    if out.get("lr", 1.0) <= 0:
        raise ValueError(f"[fl.server_optimizer_params] lr must be > 0, got {out['lr']:g}")
    for key in ("momentum", "beta1", "beta2"):
        if key in out and not 0.0 <= out[key] < 1.0:
            raise ValueError(f"[fl.server_optimizer_params] {key} must be in [0, 1), got {out[key]:g}")
    if out.get("tau", 1.0) <= 0:
        raise ValueError(f"[fl.server_optimizer_params] tau must be > 0, got {out['tau']:g}")
    return out


class ServerOptimizer:
    """The update step that moves the global model by the optimiser's rule on the aggregate."""

    def __init__(self, name: str, params: Mapping[str, Any]) -> None:
        self.name = name
        self.params = check_server_optimizer(name, params)
        self.info = RoundInfo(0, ())
        self.m: dict[str, Tensor] = {}
        self.v: dict[str, Tensor] = {}

    def begin(self, info: RoundInfo) -> None:
        self.info = info

    def update(self, reference: StateDict, weights: StateDict) -> StateDict:
        return weights

    def aggregate(self, reference: StateDict, weights: StateDict, shares: Sequence[float]) -> tuple[StateDict, dict[str, Any]]:
        out = OrderedDict(weights)
        for name in self.info.names:
            w = reference[name].to(torch.float64)
            out[name] = self._move(name, w, weights[name].to(torch.float64) - w).to(reference[name].dtype)
        return out, {}

    def _move(self, name: str, w: Tensor, delta: Tensor) -> Tensor:
        p = self.params
        if self.name == "sgd_momentum":
            gradient = -delta
            self.m[name] = p["momentum"] * self.m[name] + gradient if name in self.m else gradient
            return w - p["lr"] * self.m[name]
        m = self.m.get(name, torch.zeros_like(delta))
        self.m[name] = p["beta1"] * m + (1 - p["beta1"]) * delta
        v = self.v.get(name, torch.zeros_like(delta))
        square = delta * delta
        if self.name == "adam":
            self.v[name] = p["beta2"] * v + (1 - p["beta2"]) * square
            t = self.info.round + 1.0
            lr = p["lr"] * math.sqrt(1 - p["beta2"] ** t) / (1 - p["beta1"] ** t)
        elif self.name == "yogi":
            self.v[name] = v - (1 - p["beta2"]) * square * torch.sign(v - square)
            lr = p["lr"]
        else:  # adagrad
            self.v[name] = v + square
            lr = p["lr"]
        return w + lr * self.m[name] / (self.v[name].sqrt() + p["tau"])

    def released_nothing(self) -> dict[str, Any]:
        return {}

    def state_dict(self) -> dict[str, Any]:
        return {"m": dict(self.m), "v": dict(self.v)}

    def load_state_dict(self, state: Mapping[str, Any]) -> None:
        self.m = dict(state.get("m", {}))
        self.v = dict(state.get("v", {}))
