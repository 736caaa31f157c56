"""The client's side, as pure functions of (model, weights, scenes, config, seed).

* :func:`local_update`: ClientUpdate of Algorithm 1. It starts from the global weights with
  a fresh AdamW state and runs E epochs over shuffled minibatches of B scenes, minimising
  L_reg + L_cls (``fltp.model.losses.hivt_loss``). Weight decay follows HiVT's
  ``configure_optimizers``: weights of Linear, Conv, MultiheadAttention, LSTM and GRU
  layers decay; biases, LayerNorm/BatchNorm/Embedding weights and bare parameters do not.
* :func:`client_values`: ALFLTP's G_c(D_c, w), the mean over the client's scenes of the
  target agent's NLL and AU (and the mean training loss, for Power-of-Choice), in eval mode
  without gradients; on request also the MC-dropout epistemic uncertainty of the target's
  predicted endpoint (the ``epistemic`` strategy).
* :func:`evaluate`: target-agent metrics (``TargetMetrics``) over a validation set.

``model`` is a working copy: its parameters are overwritten with ``weights`` first, so the
caller can reuse one module for every client.
"""

from __future__ import annotations

import math
import time
from collections import OrderedDict
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager, nullcontext
from dataclasses import dataclass

import numpy as np
import torch
from fltp.model import Scene, SceneBatch, collate
from fltp.model.outputs import Prediction
from fltp.model.precision import PRECISIONS, autocast, grad_scaler, resolve_precision
from torch import Tensor, nn

from .types import StateDict

#: layers whose weights decay (HiVT's whitelist)
DECAY_MODULES: tuple[type[nn.Module], ...] = (
    nn.Linear, nn.Conv1d, nn.Conv2d, nn.Conv3d, nn.MultiheadAttention, nn.LSTM, nn.GRU,
)


class ClientTimeout(RuntimeError):
    """The client ran past its time budget."""


@dataclass(frozen=True)
class LocalUpdateConfig:
    """ClientUpdate's hyper-parameters (paper defaults)."""

    epochs: int = 4  # E
    batch_size: int = 32  # B
    lr: float = 5e-4  # eta
    weight_decay: float = 1e-4  # lambda
    betas: tuple[float, float] = (0.9, 0.999)
    eps: float = 1e-8
    device: str = "cpu"
    #: one learning rate per epoch (a schedule's slice for this round); empty = ``lr`` throughout
    epoch_lrs: tuple[float, ...] = ()
    #: factor on the rate of the model's location output layer (``REGRESSION_OUTPUT``); see
    #: :func:`make_optimizer`
    output_lr_scale: float = 1.0
    #: fp32, bf16, fp16 (CUDA) or auto (bf16 on a CUDA device that has it, else fp32); the
    #: client resolves it on its own device (see fltp.model.precision)
    precision: str = "fp32"
    #: FedProx's mu: (mu / 2) |w - w_global|^2 joins the loss, which keeps a client with
    #: data unlike the fleet's near the global model (0 = plain FedAvg)
    proximal_mu: float = 0.0

    def __post_init__(self) -> None:
        if self.epochs < 1 or self.batch_size < 1:
            raise ValueError(f"epochs and batch_size must be >= 1, got {self.epochs} and {self.batch_size}")
        if self.lr <= 0 or self.weight_decay < 0:
            raise ValueError(f"lr must be > 0 and weight_decay >= 0, got {self.lr} and {self.weight_decay}")
        object.__setattr__(self, "betas", tuple(float(b) for b in self.betas))
        object.__setattr__(self, "epoch_lrs", tuple(float(r) for r in self.epoch_lrs))
        if self.epoch_lrs and (len(self.epoch_lrs) != self.epochs or min(self.epoch_lrs) < 0):
            raise ValueError(f"epoch_lrs must hold {self.epochs} rates >= 0, got {self.epoch_lrs}")
        if not self.proximal_mu >= 0:
            raise ValueError(f"proximal_mu must be >= 0, got {self.proximal_mu}")
        if not self.output_lr_scale > 0:
            raise ValueError(f"output_lr_scale must be > 0, got {self.output_lr_scale}")
        if self.precision not in PRECISIONS:
            raise ValueError(f"precision must be one of {', '.join(PRECISIONS)}, got {self.precision!r}")

    def epoch_lr(self, epoch: int) -> float:
        """The learning rate of local epoch ``epoch`` (0-based)."""
        return self.epoch_lrs[epoch] if self.epoch_lrs else self.lr


@dataclass(frozen=True)
class TrainStats:
    """What one local update reports besides its weights."""

    reg: float  # mean L_reg over the steps
    cls: float  # mean L_cls over the steps
    steps: int
    seconds: float  # the client's own training time
    #: mean over the steps of the squared batch loss (L_reg + L_cls)^2, for Oort's
    #: sqrt(mean loss^2): at batch granularity, since HiVT's loss is already a batch mean
    #: (per-scene losses are never formed); NaN where not reported (an older client)
    loss_sq: float = math.nan

    @property
    def loss(self) -> float:
        return self.reg + self.cls


@dataclass(frozen=True)
class LocalResult:
    weights: OrderedDict[str, Tensor]  # on the CPU
    num_scenes: int  # K_c
    stats: TrainStats


@dataclass(frozen=True)
class ClientValues:
    """A client's values under a model: means over its scenes."""

    nll: float  # target-agent Laplace NLL of the best mode (G with u = NLL)
    au: float  # target-agent mean Laplace scale of the best mode (G with u = AU)
    loss: float  # L_reg + L_cls, batches weighted by their scene counts
    num_scenes: int
    seconds: float = 0.0
    #: MC-dropout variance (m^2) of the target's expected endpoint; NaN when not asked for
    epistemic: float = math.nan


def parameter_groups(model: nn.Module, weight_decay: float) -> list[dict]:
    """AdamW groups as HiVT's ``configure_optimizers`` builds them: (decay, no decay).

    A parameter decays if its name contains "weight" (not "bias") and the module that owns
    it is one of :data:`DECAY_MODULES`; everything else (biases, norm and embedding weights,
    bare parameters such as learned tokens) does not.
    """
    decay: dict[str, nn.Parameter] = {}
    no_decay: dict[str, nn.Parameter] = {}
    seen: set[int] = set()
    for module_name, module in model.named_modules():
        for param_name, param in module.named_parameters(recurse=False):
            if id(param) in seen or not param.requires_grad:
                continue
            seen.add(id(param))
            full = f"{module_name}.{param_name}" if module_name else param_name
            if "bias" not in param_name and "weight" in param_name and isinstance(module, DECAY_MODULES):
                decay[full] = param
            else:
                no_decay[full] = param
    return [
        {"params": [decay[k] for k in sorted(decay)], "weight_decay": weight_decay, "names": sorted(decay)},
        {"params": [no_decay[k] for k in sorted(no_decay)], "weight_decay": 0.0, "names": sorted(no_decay)},
    ]


def make_optimizer(model: nn.Module, config: LocalUpdateConfig) -> torch.optim.AdamW:
    """AdamW over HiVT's (decay, no decay) groups; each group's ``lr_scale`` multiplies the rate.

    With ``output_lr_scale`` != 1 the model's location output layer (its ``REGRESSION_OUTPUT``
    attribute names it) gets its own groups at that factor. Why: Adam moves each weight by
    about the rate per step, and that layer must grow from its initial +-0.1 to weights that
    output tens of metres, so at HiVT's rates a freshly initialised model spends its first
    thousands of steps predicting too short; a larger rate on that one layer closes the gap
    in a few hundred steps. Every other layer keeps the schedule's rate.
    """
    prefix = getattr(model, "REGRESSION_OUTPUT", None)
    groups = []
    for g in parameter_groups(model, config.weight_decay):
        by_name = dict(zip(g["names"], g["params"]))
        fast = {n for n in g["names"] if prefix and config.output_lr_scale != 1.0 and n.startswith(prefix + ".")}
        for names, scale in (([n for n in g["names"] if n not in fast], 1.0), (sorted(fast), config.output_lr_scale)):
            if names:
                groups.append({"params": [by_name[n] for n in names], "weight_decay": g["weight_decay"],
                               "lr": config.lr * scale, "lr_scale": scale})
    return torch.optim.AdamW(groups, lr=config.lr, betas=config.betas, eps=config.eps, weight_decay=config.weight_decay)


def cpu_state(model: nn.Module) -> OrderedDict[str, Tensor]:
    """A detached CPU copy of the model's state dict."""
    return OrderedDict((k, v.detach().to("cpu", copy=True)) for k, v in model.state_dict().items())


def load_weights(model: nn.Module, weights: StateDict) -> None:
    model.load_state_dict(weights, strict=True)


def batches(scenes: Sequence[Scene], batch_size: int, order: Sequence[int] | None = None) -> Iterator[SceneBatch]:
    """Collated minibatches of ``batch_size`` scenes (the last may be smaller)."""
    idx = list(range(len(scenes))) if order is None else list(order)
    for start in range(0, len(idx), batch_size):
        yield collate([scenes[i] for i in idx[start : start + batch_size]])


def proximal_term(anchor: Sequence[tuple[Tensor, Tensor]], mu: float) -> Tensor:
    """FedProx's (mu / 2) sum |w - w_global|^2 over the trainable parameters (``anchor``:
    each parameter with its value at the start of the round)."""
    return (mu / 2) * sum(((p - p0) ** 2).sum() for p, p0 in anchor)


def local_update(
    model: nn.Module,
    weights: StateDict,
    scenes: Sequence[Scene],
    config: LocalUpdateConfig,
    seed: int,
    deadline: float | None = None,
) -> LocalResult:
    """E epochs of AdamW from ``weights`` over ``scenes``; deterministic given ``seed`` (it
    seeds torch's global generator, which dropout draws from, and the shuffling).

    ``deadline`` (a ``time.monotonic()`` value) is checked before every step and raises
    :class:`ClientTimeout` once passed.
    """
    from fltp.model.losses import hivt_loss

    if not scenes:
        raise ValueError("local_update: the client has no scenes")
    if deadline is not None and time.monotonic() > deadline:  # before touching torch's RNG
        raise ClientTimeout("ran past its time budget before training")
    t0 = time.perf_counter()
    device = torch.device(config.device)
    model.to(device)
    load_weights(model, weights)
    model.train()
    optimizer = make_optimizer(model, config)
    used = resolve_precision(config.precision, device)
    scaler = grad_scaler(device, used)
    torch.manual_seed(seed)
    shuffle = np.random.default_rng(seed)
    anchor = [(p, p.detach().clone()) for p in model.parameters() if p.requires_grad] if config.proximal_mu > 0 else []
    reg_sum = cls_sum = sq_sum = 0.0
    steps = 0
    for epoch in range(config.epochs):
        for group in optimizer.param_groups:
            group["lr"] = config.epoch_lr(epoch) * group["lr_scale"]
        for batch in batches(scenes, config.batch_size, shuffle.permutation(len(scenes))):
            if deadline is not None and time.monotonic() > deadline:
                raise ClientTimeout(f"ran past its time budget after {steps} steps")
            batch = batch.to(device)
            with autocast(device, used):
                pred = model(batch)
            terms = hivt_loss(pred, batch)  # fp32: the model's outputs are fp32
            loss = terms.total + proximal_term(anchor, config.proximal_mu) if anchor else terms.total
            optimizer.zero_grad(set_to_none=True)
            if scaler is None:
                loss.backward()
                optimizer.step()
            else:
                scaler.scale(loss).backward()
                scaler.step(optimizer)
                scaler.update()
            reg, cls = float(terms.reg.detach()), float(terms.cls.detach())
            reg_sum += reg
            cls_sum += cls
            sq_sum += (reg + cls) ** 2
            steps += 1
    weights_out = cpu_state(model)
    seconds = time.perf_counter() - t0
    return LocalResult(
        weights=weights_out,
        num_scenes=len(scenes),
        stats=TrainStats(
            reg=reg_sum / steps, cls=cls_sum / steps, steps=steps, seconds=seconds, loss_sq=sq_sum / steps
        ),
    )


def mc_dropout_mode(model: nn.Module) -> None:
    """Dropout on, everything else as in eval mode.

    HiVT's blocks apply their fused dropout when the *block* is in train mode (the
    ``nn.Dropout`` modules only hold the rates), so switching the ``nn.Dropout`` modules
    alone would leave it deterministic. The model goes to train mode instead, and the only
    layers whose train mode does more than drop out, normalisation with running statistics
    (BatchNorm, InstanceNorm), go back to eval. Call under ``torch.no_grad()``.
    """
    model.train()
    for module in model.modules():
        if isinstance(module, nn.modules.batchnorm._NormBase):
            module.eval()


def expected_endpoints(pred: Prediction, batch: SceneBatch) -> Tensor:
    """[S, 2] each target agent's mixture mean at the last future step, sum_f softmax(pi)_f
    loc_f (in the agent's own frame): smooth in the weights, unlike the best mode's
    endpoint, which jumps when two modes swap rank between passes."""
    idx = batch.agent_index
    weights = torch.softmax(pred.pi[idx], dim=-1)  # [S, F]
    return torch.einsum("sf,fsd->sd", weights, pred.loc[:, idx, -1])


def endpoint_variance(model: nn.Module, batch: SceneBatch, passes: int, deadline: float | None = None) -> Tensor:
    """[S] the trace of the 2x2 covariance (m^2, unbiased, over ``passes`` MC-dropout forward
    passes) of each target's expected endpoint. Draws dropout masks from torch's generators:
    seed them around the call. Leaves the model in eval mode."""
    mc_dropout_mode(model)
    try:
        ends = []
        for _ in range(passes):
            if deadline is not None and time.monotonic() > deadline:
                raise ClientTimeout("ran past its time budget during the MC-dropout passes")
            ends.append(expected_endpoints(model(batch), batch).double())
    finally:
        model.eval()
    x = torch.stack(ends)  # [K, S, 2]
    return (x - x.mean(dim=0)).square().sum(dim=(0, 2)) / (passes - 1)


@contextmanager
def seeded_torch(device: torch.device, seed: int) -> Iterator[None]:
    """A block whose torch draws on ``device`` (and the CPU, where HiVT's CPU dropout draws)
    start from ``seed``; the generators are restored after it, so the draws of the rest of
    the process (a local update's dropout, a test's) are the same with or without it."""
    cuda = device.type == "cuda"
    with torch.random.fork_rng(devices=[device] if cuda else [], device_type="cuda"):
        torch.default_generator.manual_seed(seed)
        if cuda:
            with torch.cuda.device(device):
                torch.cuda.manual_seed(seed)
        yield


@torch.no_grad()
def client_values(
    model: nn.Module,
    weights: StateDict | None,
    scenes: Sequence[Scene],
    batch_size: int = 32,
    device: str = "cpu",
    deadline: float | None = None,
    mc_passes: int = 0,
    mc_seed: int = 0,
    precision: str = "fp32",
) -> ClientValues:
    """G_c(D_c, w) for NLL and AU (means over scenes whose target has a valid future) and the
    mean loss, in eval mode without gradients.

    ``mc_passes`` > 0 (at least 2) also gives ``epistemic``: the mean over those scenes of
    :func:`endpoint_variance` over ``mc_passes`` MC-dropout passes, their masks drawn from
    ``mc_seed`` (so a rerun gives the same value) without moving torch's global generators.
    It costs ``mc_passes`` extra forward passes per batch; 0 (default) skips it (NaN)."""
    from fltp.model.losses import hivt_loss
    from fltp.model.metrics import target_values

    if not scenes:
        raise ValueError("client_values: the client has no scenes")
    if mc_passes < 0 or mc_passes == 1:
        raise ValueError(f"client_values: mc_passes must be 0 (off) or at least 2, got {mc_passes}")
    t0 = time.perf_counter()
    dev = torch.device(device)
    model.to(dev)
    if weights is not None:
        load_weights(model, weights)
    model.eval()
    nll_sum = au_sum = loss_sum = epi_sum = 0.0
    counted = 0
    used = resolve_precision(precision, dev)
    with seeded_torch(dev, mc_seed) if mc_passes else nullcontext(), autocast(dev, used):
        for batch in batches(scenes, batch_size):
            if deadline is not None and time.monotonic() > deadline:
                raise ClientTimeout("ran past its time budget while computing values")
            batch = batch.to(dev)
            pred = model(batch)
            tv = target_values(pred, batch)
            valid = tv.valid
            nll_sum += float(tv.nll[valid].sum())
            au_sum += float(tv.au[valid].sum())
            counted += int(valid.sum())
            loss_sum += float(hivt_loss(pred, batch).total) * batch.num_scenes
            if mc_passes:
                epi_sum += float(endpoint_variance(model, batch, mc_passes, deadline)[valid].sum())
    n = len(scenes)
    return ClientValues(
        nll=nll_sum / counted if counted else math.nan,
        au=au_sum / counted if counted else math.nan,
        loss=loss_sum / n,
        num_scenes=n,
        seconds=time.perf_counter() - t0,
        epistemic=epi_sum / counted if mc_passes and counted else math.nan,
    )


#: what :func:`evaluate` can record: the target-agent metrics ("target"), or those and
#: Argoverse 2's K = 1 ones ("av2")
EVAL_METRICS = ("target", "av2")
#: Argoverse 2's K = 1 metrics (the most likely mode of the target agent) that ``suite="av2"``
#: adds; the target metrics min_ade, min_fde, mr and brier_min_fde are AV2's at K = all modes
AV2_K1_METRICS = ("k1_min_ade", "k1_min_fde", "k1_mr")


def _k1_metrics(forecast: Mapping[str, float]) -> dict[str, float]:
    """``ForecastMetrics``' K = 1 values under the names of :data:`AV2_K1_METRICS`."""
    return {name: forecast.get(f"{name[3:]}_1", math.nan) for name in AV2_K1_METRICS}


@torch.no_grad()
def evaluate(
    model: nn.Module,
    weights: StateDict | None,
    data: Sequence[Scene] | Sequence[SceneBatch],
    batch_size: int = 32,
    device: str = "cpu",
    precision: str = "fp32",
    suite: str = "target",
) -> dict[str, float]:
    """``TargetMetrics`` (nll, au, min_ade, min_fde, mr, brier_min_fde, coverage_50/90) and
    the mean loss over ``data``: scenes, or batches already collated; ``suite="av2"`` adds
    :data:`AV2_K1_METRICS`. The forward pass runs in ``precision``; the metrics in fp32."""
    from fltp.model.losses import hivt_loss
    from fltp.model.metrics import ForecastMetrics, TargetMetrics

    if suite not in EVAL_METRICS:
        raise ValueError(f"evaluate: suite must be one of {', '.join(EVAL_METRICS)}, got {suite!r}")

    dev = torch.device(device)
    model.to(dev)
    if weights is not None:
        load_weights(model, weights)
    model.eval()
    metrics = TargetMetrics()
    forecast = ForecastMetrics() if suite == "av2" else None
    loss_sum, n = 0.0, 0
    items = list(data)
    it = items if items and isinstance(items[0], SceneBatch) else batches(items, batch_size)  # type: ignore[arg-type]
    used = resolve_precision(precision, dev)
    for batch in it:
        batch = batch.to(dev)
        with autocast(dev, used):
            pred = model(batch)
        metrics.update(pred, batch)
        if forecast is not None:
            forecast.update(pred, batch)
        loss_sum += float(hivt_loss(pred, batch).total) * batch.num_scenes
        n += batch.num_scenes
    out = metrics.compute()
    if forecast is not None:
        out.update(_k1_metrics(forecast.compute()))
    out["loss"] = loss_sum / n if n else math.nan
    return out
