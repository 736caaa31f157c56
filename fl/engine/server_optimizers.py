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
are kept in float64, one flat vector over the learned tensors, and go into the server's
checkpoint.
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
    """The update step that moves the global model by the optimiser's rule on the aggregate.
    The learned tensors are moved as one flat float64 vector: a few passes over it instead
    of a dozen small operations per tensor."""

    def __init__(self, name: str, params: Mapping[str, Any]) -> None:
        self.name = name
        self.params = check_server_optimizer(name, params)
        self.info = RoundInfo(0, ())
        self.m: Tensor | None = None
        self.v: Tensor | None = None

    def begin(self, info: RoundInfo) -> None:
        self.info = info

    def update(self, reference: StateDict, weights: StateDict) -> StateDict:
        return weights

    def aggregate(self, reference: StateDict, weights: StateDict, shares: Sequence[float]) -> tuple[StateDict, dict[str, Any]]:
        names = list(self.info.names)
        w = torch.cat([reference[n].reshape(-1).to(torch.float64) for n in names])
        moved = self._move(w, torch.cat([weights[n].reshape(-1).to(torch.float64) for n in names]) - w)
        out = OrderedDict(weights)
        at = 0
        for n in names:
            size = reference[n].numel()
            out[n] = moved[at: at + size].view(reference[n].shape).to(reference[n].dtype)
            at += size
        return out, {}

    def _move(self, w: Tensor, delta: Tensor) -> Tensor:
        p = self.params
        if self.name == "sgd_momentum":
            gradient = -delta
            self.m = gradient if self.m is None else self.m.mul_(p["momentum"]).add_(gradient)
            return w - p["lr"] * self.m
        m = torch.zeros_like(delta) if self.m is None else self.m
        self.m = m.mul_(p["beta1"]).add_(delta, alpha=1 - p["beta1"])
        v = torch.zeros_like(delta) if self.v is None else self.v
        square = delta * delta
        if self.name == "adam":
            self.v = v.mul_(p["beta2"]).add_(square, alpha=1 - p["beta2"])
            t = self.info.round + 1.0
            lr = p["lr"] * math.sqrt(1 - p["beta2"] ** t) / (1 - p["beta1"] ** t)
        elif self.name == "yogi":
            self.v = v.sub_(torch.sign(v - square).mul_(square), alpha=1 - p["beta2"])
            lr = p["lr"]
        else:  # adagrad
            self.v = v.add_(square)
            lr = p["lr"]
        return w.addcdiv_(self.m, self.v.sqrt().add_(p["tau"]), value=lr)

    def released_nothing(self) -> dict[str, Any]:
        return {}

    def state_dict(self) -> dict[str, Any]:
        return {"m": self.m, "v": self.v}

    def load_state_dict(self, state: Mapping[str, Any]) -> None:
        self.m = state.get("m")
        self.v = state.get("v")
