"""Small stand-ins for tests and benchmarks: a tiny trajectory predictor and fault injection.

:class:`TinyPredictor` has HiVT's interface (``forward(SceneBatch) -> Prediction``) at a
fraction of its cost, so server-loop tests run in seconds. :class:`FaultInjector` wraps the
train handler and makes chosen clients fail in each way the server must survive.
"""

from __future__ import annotations

import time
from collections import OrderedDict
from collections.abc import Mapping
from dataclasses import dataclass, field, replace

import torch
import torch.nn.functional as F
from fltp.model import FUTURE_STEPS, HISTORY_STEPS, SceneBatch
from fltp.model.outputs import Prediction
from torch import nn

from .messages import TrainTask, handle_train


class TinyPredictor(nn.Module):
    """Per agent, an MLP from its observed motion (in its own frame) to F Laplace modes."""

    def __init__(
        self, hidden: int = 32, num_modes: int = 2, dropout: float = 0.1,
        historical_steps: int = HISTORY_STEPS, future_steps: int = FUTURE_STEPS,
    ) -> None:
        super().__init__()
        self.num_modes, self.historical_steps, self.future_steps = num_modes, historical_steps, future_steps
        self.encoder = nn.Sequential(nn.Linear(historical_steps * 2 + 1, hidden), nn.ReLU(), nn.Dropout(dropout))
        self.norm = nn.LayerNorm(hidden)
        self.token = nn.Parameter(torch.zeros(hidden))  # a bare parameter (no weight decay)
        self.loc = nn.Linear(hidden, num_modes * future_steps * 2)
        self.scale = nn.Linear(hidden, num_modes * future_steps * 2)
        self.pi = nn.Linear(hidden, num_modes)

    def forward(self, batch: SceneBatch) -> Prediction:
        h, f = self.historical_steps, self.future_steps
        disp = torch.bmm(batch.history_displacements(), batch.agent_rotations())  # [N, H, 2]
        missing = batch.padding_mask[:, h - 1 : h].float()  # [N, 1]
        z = self.norm(self.encoder(torch.cat([disp.flatten(1), missing], dim=1)) + self.token)
        n = z.shape[0]
        loc = self.loc(z).view(n, self.num_modes, f, 2).transpose(0, 1)
        loc = loc.cumsum(dim=2)  # predict step displacements
        scale = F.elu(self.scale(z).view(n, self.num_modes, f, 2).transpose(0, 1)) + 1.0 + 1e-3
        return Prediction(loc=loc, scale=scale, pi=self.pi(z))


def tiny_model() -> TinyPredictor:
    """A picklable model factory for tests."""
    return TinyPredictor()


@dataclass(frozen=True)
class FaultInjector:
    """A train handler that makes chosen clients fail; the others train normally.

    ``faults`` maps client ids to "raise", "timeout" (sleep ``sleep`` seconds first), "nan"
    (NaN in the returned weights), "shape" (one tensor truncated) or "keys" (a tensor
    missing). Picklable, so it works with worker processes too.
    """

    faults: Mapping[str, str] = field(default_factory=dict)
    sleep: float = 2.0

    def __call__(self, model: nn.Module, weights, client, task: TrainTask):
        kind = self.faults.get(task.client_id)
        if kind == "raise":
            raise RuntimeError(f"injected failure in client {task.client_id}")
        if kind == "timeout":
            time.sleep(self.sleep)
            if task.timeout:  # the sleep counts against the task's limit
                task = replace(task, timeout=max(task.timeout - self.sleep, 1e-9))
        reply = handle_train(model, weights, client, task)
        w = OrderedDict(reply.weights)
        name = next(k for k, v in w.items() if v.is_floating_point() and v.numel() > 1)
        if kind == "nan":
            w[name] = torch.full_like(w[name], float("nan"))
        elif kind == "shape":
            w[name] = w[name].flatten()[:-1].clone()
        elif kind == "keys":
            del w[name]
        return replace(reply, weights=w)
