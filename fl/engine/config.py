"""The configuration of a federated run: one dataclass that a TOML ``[fl]`` table maps onto.

Precedence is the caller's: ``FederatedConfig.from_dict(toml_table).merged(cli_overrides)``.
Unknown keys raise with the nearest valid key; so do unknown strategy parameters.

```toml
[fl]
strategy = "alfltp"
rounds = 250
f1 = 0.1
f2 = 0.15
eval_every = 5

[fl.strategy_params]
metric = "au"          # "nll" or "au"
reading = "candidates" # or "literal"
```
"""

from __future__ import annotations

import inspect
import os
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field, fields, replace
from typing import Any

import torch
from fltp.model import did_you_mean
from fltp.model.precision import PRECISIONS

from .aggregators import check_aggregation
from .compression import COMPRESSIONS, Compression
from .faults import ByzantineConfig
from .local_update import EVAL_METRICS, LocalUpdateConfig
from .lr_schedule import SCHEDULES, epoch_learning_rates
from .privacy import PrivacyConfig
from .secagg import SecAggConfig
from .server_optimizers import check_server_optimizer

#: one line per field, for --help and error messages
FIELD_HELP: dict[str, str] = {
    "strategy": (
        "client selection strategy: fltp, alfltp (alfltp-nll, alfltp-au), uniform, power_of_choice, loss_softmax, "
        "epistemic (MC-dropout endpoint variance), oort (statistical utility and exploration), fixed"
    ),
    "strategy_params": "extra strategy parameters, e.g. {metric = \"au\", reading = \"literal\"}",
    "rounds": "number of communication rounds R",
    "f1": "client sampling rate: floor(f1 * C) clients train per round",
    "f2": "candidate sampling rate (ALFLTP, Power-of-Choice, epistemic): floor(f2 * C) clients are valued",
    "epochs": "local epochs E",
    "batch_size": "local minibatch size B",
    "lr": "AdamW learning rate (the peak of a schedule)",
    "lr_schedule": "constant (the paper's) or cosine (the official HiVT's annealing over rounds x local epochs)",
    "lr_min": "the cosine schedule's final learning rate",
    "warmup_rounds": "rounds of linear learning-rate warm-up before the schedule",
    "output_lr_scale": "factor on the learning rate of HiVT's location output layer (1 = plain AdamW; see README)",
    "weight_decay": "AdamW weight decay (on HiVT's decay group only)",
    "betas": "AdamW betas",
    "eps": "AdamW epsilon",
    "eval_every": "evaluate the global model every k rounds (and after the last); 0 = never",
    "eval_batch_size": "batch size for evaluation and value queries",
    "seed": "seed of every random choice (selection, initial model, local updates)",
    "device": "torch device: cpu, cuda, cuda:1",
    "workers": "0 = clients run one after another here; N = in N worker processes",
    "timeout": "seconds a client task may take before it is left out of the round; 0 = no limit",
    "precision": "fp32, bf16, fp16 (CUDA) or auto: the forward passes of training, queries and evaluation (set it as [model] precision)",
    "unresponsive": "probability that a selected or queried client does not answer in a round (drawn per client and round from the seed)",
    "progress": "show a progress bar over rounds",
    "init": "start from these weights (a run directory or a checkpoint) instead of a fresh model; \"\" = fresh",
    "compression": "how clients encode their uploads: none, fp16, int8 or topk (with error feedback)",
    "topk_fraction": "the share of each tensor's entries a topk upload sends",
    "privacy": (
        "[fl.privacy] client-level DP-FedAvg: clip, noise_multiplier, delta, adaptive_clip, amplification, "
        "value_noise and value_range (privatised selection values)"
    ),
    "aggregation": "how the round's updates are combined: mean (K_c-weighted), median, trimmed_mean, krum, multi_krum",
    "aggregation_params": "the aggregation's parameters: trim (trimmed_mean), f and m (krum, multi_krum)",
    "server_optimizer": "an optimiser on the aggregated update: none, sgd_momentum (FedAvgM), adam, yogi, adagrad (FedOpt)",
    "server_optimizer_params": "its parameters: lr, momentum (sgd_momentum); lr, beta1, beta2, tau (adam, yogi, adagrad)",
    "byzantine": "[fl.byzantine] hostile clients for stress tests: share, attack (sign_flip, scale, random), scale",
    "proximal_mu": "FedProx: weight mu of the proximal term (mu / 2) |w - w_global|^2 in the local objective; 0 = off",
    "secagg": (
        "[fl.secagg] secure aggregation with Flower's SecAgg+ (Flower runtimes): enabled, num_shares, "
        "reconstruction_threshold, clipping_range, quantization_range"
    ),
}

#: fields that may differ when a run is resumed (they do not change its results)
RESUMABLE_CHANGES = frozenset({"rounds", "workers", "device", "timeout", "progress", "eval_batch_size", "eval_metrics"})




@dataclass(frozen=True)
class FederatedConfig:
    """A federated run (paper defaults)."""

    strategy: str = "fltp"
    strategy_params: Mapping[str, Any] = field(default_factory=dict)
    rounds: int = 250
    f1: float = 0.1
    f2: float = 0.15
    epochs: int = 4
    batch_size: int = 32
    lr: float = 5e-4
    lr_schedule: str = "constant"
    lr_min: float = 0.0
    warmup_rounds: int = 0
    output_lr_scale: float = 1.0
    weight_decay: float = 1e-4
    betas: tuple[float, float] = (0.9, 0.999)
    eps: float = 1e-8
    eval_every: int = 1
    eval_batch_size: int = 32
    eval_metrics: str = "target"
    seed: int = 0
    device: str = "cpu"
    workers: int = 0
    timeout: float = 0.0
    unresponsive: float = 0.0
    precision: str = "fp32"
    progress: bool = True
    compression: str = "none"
    topk_fraction: float = 0.01
    privacy: PrivacyConfig = field(default_factory=PrivacyConfig)
    secagg: SecAggConfig = field(default_factory=SecAggConfig)
    #: w_0 from trained weights (a run directory or a checkpoint); "" = a fresh model (the paper's regime)
    init: str = ""
    aggregation: str = "mean"
    aggregation_params: Mapping[str, Any] = field(default_factory=dict)
    server_optimizer: str = "none"
    server_optimizer_params: Mapping[str, Any] = field(default_factory=dict)
    proximal_mu: float = 0.0
    byzantine: ByzantineConfig = field(default_factory=ByzantineConfig)

    def __post_init__(self) -> None:
        object.__setattr__(self, "strategy_params", dict(self.strategy_params))
        object.__setattr__(self, "aggregation_params", dict(self.aggregation_params))
        object.__setattr__(self, "server_optimizer_params", dict(self.server_optimizer_params))
        object.__setattr__(self, "privacy", _table(self.privacy, PrivacyConfig, "privacy"))
        object.__setattr__(self, "secagg", _table(self.secagg, SecAggConfig, "secagg"))
        object.__setattr__(self, "byzantine", _table(self.byzantine, ByzantineConfig, "byzantine"))
        object.__setattr__(self, "betas", tuple(float(b) for b in self.betas))
        ints = ("rounds", "epochs", "batch_size", "eval_every", "eval_batch_size", "seed", "workers", "warmup_rounds")
        for name in ints:
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int):
                raise ValueError(f"[fl] {name} must be an integer, got {value!r}")
        for name in ("f1", "f2", "lr", "lr_min", "output_lr_scale", "weight_decay", "eps", "timeout", "unresponsive",
                     "topk_fraction", "proximal_mu"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ValueError(f"[fl] {name} must be a number, got {value!r}")
            object.__setattr__(self, name, float(value))
        if not isinstance(self.init, str):
            raise ValueError(f"[fl] init must be a path (a run directory or a checkpoint) or \"\", got {self.init!r}")
        if not isinstance(self.progress, bool):
            raise ValueError(f"[fl] progress must be true or false, got {self.progress!r}")
        if self.rounds < 1:
            raise ValueError(f"[fl] rounds must be >= 1, got {self.rounds}")
        for name in ("f1", "f2"):
            if not 0.0 < getattr(self, name) <= 1.0:
                raise ValueError(f"[fl] {name} must be in (0, 1], got {getattr(self, name)}")
        if self.precision not in PRECISIONS:
            raise ValueError(f"precision {self.precision!r} is not one of {', '.join(PRECISIONS)}"
                             f"{did_you_mean(str(self.precision), list(PRECISIONS))}")
        if not 0.0 <= self.unresponsive < 1.0:
            raise ValueError(f"[fl] unresponsive must be in [0, 1), got {self.unresponsive}")
        if self.eval_every < 0 or self.workers < 0 or self.timeout < 0 or self.warmup_rounds < 0:
            raise ValueError("[fl] eval_every, workers, timeout and warmup_rounds must be >= 0")
        if self.lr_schedule not in SCHEDULES:
            raise ValueError(f"[fl] lr_schedule {self.lr_schedule!r} is not one of {', '.join(SCHEDULES)}"
                             f"{did_you_mean(str(self.lr_schedule), list(SCHEDULES))}")
        if not 0.0 <= self.lr_min <= self.lr:
            raise ValueError(f"[fl] lr_min must be in [0, lr = {self.lr}], got {self.lr_min}")
        if len(self.betas) != 2 or not all(0.0 <= b < 1.0 for b in self.betas):
            raise ValueError(f"[fl] betas must be two numbers in [0, 1), got {self.betas}")
        if self.eval_metrics not in EVAL_METRICS:
            raise ValueError(f"[fl] eval_metrics {self.eval_metrics!r} is not one of {', '.join(EVAL_METRICS)}"
                             f"{did_you_mean(str(self.eval_metrics), list(EVAL_METRICS))}")
        if self.compression not in COMPRESSIONS:
            raise ValueError(f"[fl] compression {self.compression!r} is not one of {', '.join(COMPRESSIONS)}"
                             f"{did_you_mean(str(self.compression), list(COMPRESSIONS))}")
        if not 0.0 < self.topk_fraction <= 1.0:
            raise ValueError(f"[fl] topk_fraction must be in (0, 1], got {self.topk_fraction:g} (e.g. 0.01 sends 1%)")
        check_aggregation(self.aggregation, self.aggregation_params)
        check_server_optimizer(self.server_optimizer, self.server_optimizer_params)
        self._check_secagg()
        if self.aggregation != "mean" and self.privacy.enabled:
            raise ValueError(f"[fl] aggregation = {self.aggregation!r} cannot run with [fl.privacy] clip > 0: DP-FedAvg's "
                             "noise is calibrated to the mean of the clipped updates; use aggregation = \"mean\"")
        self.local_update()  # validates epochs, batch_size, lr, weight_decay, proximal_mu
        self.build_strategy()  # validates the strategy name and parameters

    def _check_secagg(self) -> None:
        """Refuse what a sum-only round cannot do: it never sees one client's update."""
        if not self.secagg.enabled:
            return
        if self.compression != Compression.NONE:
            raise ValueError(f"[fl.secagg] enabled needs [fl] compression = \"none\" (got {self.compression!r}): masked "
                             "sums need dense updates, and SecAgg+ quantises them itself")
        if self.aggregation != "mean":
            raise ValueError(f"[fl.secagg] enabled needs [fl] aggregation = \"mean\" (got {self.aggregation!r}): a "
                             "sum-only round never sees the single updates a robust rule compares")
        if self.byzantine.enabled:
            raise ValueError("[fl.secagg] enabled cannot run with [fl.byzantine] share > 0: fltp plays the hostile "
                             "uploads where the server receives them, which a sum-only round never does")
        if self.privacy.enabled:
            raise ValueError("[fl.secagg] enabled cannot run with [fl.privacy] clip > 0: DP-FedAvg clips every single "
                             "update on the server, which a sum-only round never sees; set clip = 0 or turn secagg off")

    # --- building from and to dicts ---

    @classmethod
    def field_names(cls) -> list[str]:
        return [f.name for f in fields(cls)]

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], table: str = "fl") -> FederatedConfig:
        """Build from a TOML table; unknown keys raise with the nearest valid one."""
        valid = cls.field_names()
        for key in data:
            if key not in valid:
                raise ValueError(f"unknown key {key!r} in [{table}]{did_you_mean(key, valid)} (valid: {', '.join(valid)})")
        return cls(**dict(data))

    @classmethod
    def from_toml(cls, path: str | os.PathLike[str], table: str = "fl") -> FederatedConfig:
        from .toml_compat import tomllib

        with open(path, "rb") as f:
            doc = tomllib.load(f)
        return cls.from_dict(doc.get(table, {}), table=table)

    def merged(self, overrides: Mapping[str, Any]) -> FederatedConfig:
        """A copy with ``overrides`` applied (e.g. from the command line); unknown keys raise."""
        data = self.to_dict()
        valid = self.field_names()
        for key in overrides:
            if key not in valid:
                raise ValueError(f"unknown key {key!r} in [fl]{did_you_mean(key, valid)}")
        data.update(overrides)
        return FederatedConfig.from_dict(data)

    def to_dict(self) -> dict[str, Any]:
        data = asdict(self)
        data["betas"] = list(self.betas)
        data["strategy_params"] = dict(self.strategy_params)
        return data

    # --- what the server needs ---

    def local_update(self, round_num: int = 1) -> LocalUpdateConfig:
        """ClientUpdate's settings in round ``round_num``: the schedule's rate per local epoch."""
        rates = epoch_learning_rates(
            self.lr_schedule, self.lr, self.lr_min, self.rounds, self.epochs, self.warmup_rounds, round_num
        )
        return LocalUpdateConfig(
            epochs=self.epochs, batch_size=self.batch_size, lr=rates[0], weight_decay=self.weight_decay,
            betas=self.betas, eps=self.eps, device=self.device, output_lr_scale=self.output_lr_scale,
            epoch_lrs=() if self.lr_schedule == "constant" and not self.warmup_rounds else rates,
            precision=self.precision, proximal_mu=self.proximal_mu,
        )

    def strategy_arguments(self) -> dict[str, Any]:
        """strategy_params plus f1 and f2 where the strategy takes them and they are not set."""
        from .strategies import strategy_parameters

        accepted = strategy_parameters(self.strategy)
        params = dict(self.strategy_params)
        for name in ("f1", "f2"):
            if name in accepted and name not in params:
                params[name] = getattr(self, name)
        return params

    def build_strategy(self):
        from .strategies import build_strategy

        return build_strategy(self.strategy, self.strategy_arguments())

    def with_(self, **changes: Any) -> FederatedConfig:
        return replace(self, **changes)


def _table(value: Any, cls: type, name: str) -> Any:
    """``value`` as the dataclass ``cls`` of table ``[fl.<name>]``; unknown keys raise with the nearest."""
    if isinstance(value, cls):
        return value
    if not isinstance(value, Mapping):
        # a ValueError like every config error: the CLI reports those in one line
        raise ValueError(f"[fl] {name} must be a table ([fl.{name}]), got {value!r}")  # noqa: TRY004
    valid = [f.name for f in fields(cls)]
    for key in value:
        if key not in valid:
            raise ValueError(f"unknown key {key!r} in [fl.{name}]{did_you_mean(key, valid)} (valid: {', '.join(valid)})")
    return cls(**dict(value))


def resolve_device(name: str) -> torch.device:
    """The torch device for ``name``; a clear error if it is not there."""
    try:
        device = torch.device(name)
    except (RuntimeError, TypeError) as exc:
        raise ValueError(f"[fl] device {name!r} is not a torch device (use cpu, cuda or cuda:N)") from exc
    if device.type == "cuda":
        if not torch.cuda.is_available():
            raise RuntimeError(
                f"--device {name}: CUDA is not available here (torch {torch.__version__} sees no GPU "
                "or was built without CUDA); use --device cpu"
            )
        if device.index is not None and device.index >= torch.cuda.device_count():
            raise RuntimeError(f"--device {name}: only {torch.cuda.device_count()} CUDA device(s) here")
    elif device.type == "mps":
        if not (getattr(torch.backends, "mps", None) and torch.backends.mps.is_available()):
            raise RuntimeError(f"--device {name}: MPS is not available here; use --device cpu")
    elif device.type != "cpu":
        raise ValueError(f"[fl] device {name!r}: use cpu, cuda or cuda:N")
    return device


def signature_defaults(obj: Any) -> dict[str, Any]:
    """Default keyword values of a callable (for documentation)."""
    return {
        k: v.default for k, v in inspect.signature(obj).parameters.items() if v.default is not inspect.Parameter.empty
    }
