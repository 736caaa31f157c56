"""Client-level differential privacy for the server loop: DP-FedAvg with an accountant.

The mechanism (McMahan et al. 2018, "Learning differentially private recurrent language
models"), run by the server, so every runtime gets it:

1. each aggregated client's update Δ_c = w_c - w (over the floating-point tensors that are
   finite in the global model w) is scaled to L2 norm at most ``clip``;
2. the clipped updates are averaged with the server's weights s_c = K_c / ΣK;
3. Gaussian noise of standard deviation ``noise_multiplier · clip · max_c s_c`` is added to
   that average. With equal weights this is the textbook ``noise_multiplier · clip / m``.

Adjacency is *zero-out* at the client level (one client's update replaced by zero, the
selected set and its sizes K_c taken as given, as FLTP publishes K_c to pick clients):
under it the weighted sum's sensitivity is max_c s_c · clip, so the noise above is a
Gaussian mechanism with multiplier ``noise_multiplier`` in every round.

``adaptive_clip`` follows Andrew et al. 2021 ("Differentially private learning with
adaptive clipping"): the noised fraction b of clients whose update was within the clip
moves it geometrically, clip ← clip · exp(-clip_lr · (b - target_quantile)); the bit count
gets noise σ_b and the updates the multiplier z_Δ = (z⁻² - (2σ_b)⁻²)^(-1/2), so the pair
costs exactly what one Gaussian mechanism of multiplier z does.

The privacy cost is composed by ``dp-accounting``'s RDP accountant (``pip install
fltp[privacy]``); which sampling rate it may assume is :func:`amplification`'s call. Noise
is drawn from (seed, round), so reruns and resumed runs add the same noise.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import torch
from torch import Tensor

from .aggregation import StateDict
from .rng import derive_seed

if TYPE_CHECKING:
    from .clients import ClientInfo
    from .strategies import Strategy


AMPLIFICATION = ("auto", "none")
#: Rényi orders for the RDP accountant: integers, where its subsampled-Gaussian bound is
#: exact (fractional orders below 2 often fail to converge and are dropped by the library)
RDP_ORDERS = tuple(range(2, 257))


@dataclass(frozen=True)
class PrivacyConfig:
    """``[fl.privacy]``: clip = 0 turns DP off."""

    clip: float = 0.0
    noise_multiplier: float = 0.0
    delta: float = 1e-5
    adaptive_clip: bool = False
    target_quantile: float = 0.5
    clip_lr: float = 0.2
    clip_count_stddev: float = 0.0  # σ_b; 0 = max(m / 20, noise_multiplier), Andrew et al.'s m / 20 made valid
    amplification: str = "auto"  # auto: claim what the strategy's sampling supports; none: never

    def __post_init__(self) -> None:
        for name in ("clip", "noise_multiplier", "delta", "target_quantile", "clip_lr", "clip_count_stddev"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise ValueError(f"[fl.privacy] {name} must be a finite number, got {value!r}")
            object.__setattr__(self, name, float(value))
        if not isinstance(self.adaptive_clip, bool):
            raise ValueError(f"[fl.privacy] adaptive_clip must be true or false, got {self.adaptive_clip!r}")  # noqa: TRY004
        if self.clip < 0:
            raise ValueError(f"[fl.privacy] clip must be >= 0, got {self.clip:g}: set the L2 bound on a client's "
                             "update (e.g. clip = 1.0), or 0 to turn DP off")
        if self.noise_multiplier < 0:
            raise ValueError(f"[fl.privacy] noise_multiplier must be >= 0, got {self.noise_multiplier:g} "
                             "(e.g. noise_multiplier = 1.0)")
        if self.noise_multiplier > 0 and self.clip == 0:
            raise ValueError("[fl.privacy] noise_multiplier needs a clip: noise is scaled by it; set clip > 0")
        if not 0.0 < self.delta < 1.0:
            raise ValueError(f"[fl.privacy] delta must be in (0, 1), got {self.delta:g}: use about 1 / clients "
                             "or smaller (e.g. delta = 1e-5)")
        if not 0.0 < self.target_quantile < 1.0:
            raise ValueError(f"[fl.privacy] target_quantile must be in (0, 1), got {self.target_quantile:g}")
        if self.clip_lr <= 0:
            raise ValueError(f"[fl.privacy] clip_lr must be > 0, got {self.clip_lr:g} (Andrew et al. use 0.2)")
        if self.clip_count_stddev < 0 or 0 < 2 * self.clip_count_stddev <= self.noise_multiplier:
            raise ValueError(f"[fl.privacy] clip_count_stddev must be 0 (automatic) or > noise_multiplier / 2 = "
                             f"{self.noise_multiplier / 2:g}, got {self.clip_count_stddev:g}")
        if self.amplification not in AMPLIFICATION:
            raise ValueError(f"[fl.privacy] amplification {self.amplification!r} is not one of "
                             f"{', '.join(AMPLIFICATION)}")

    @property
    def enabled(self) -> bool:
        return self.clip > 0


# --- clipping and noise ---


def update_norm(reference: StateDict, weights: StateDict, names: Sequence[str]) -> float:
    """The L2 norm of ``weights - reference`` over ``names``, in float64."""
    total = sum(float((weights[n].double() - reference[n].double()).square().sum()) for n in names)
    return math.sqrt(total)


def clip_update(
    reference: StateDict, weights: StateDict, clip: float, names: Sequence[str], norm: float,
) -> OrderedDict[str, Tensor]:
    """``reference + Δ · min(1, clip / ||Δ||)``, given ``norm`` = ||Δ|| (:func:`update_norm`:
    the caller records it, so it is not computed twice); tensors outside ``names`` are the
    reference's."""
    scale = min(1.0, clip / norm) if norm > 0 else 1.0
    chosen = set(names)
    out: OrderedDict[str, Tensor] = OrderedDict()
    for n, ref in reference.items():
        if n in chosen:
            delta = weights[n].double() - ref.double()
            out[n] = (ref.double() + delta * scale).to(ref.dtype)
        else:
            out[n] = ref.clone()
    return out


def add_noise(weights: StateDict, names: Sequence[str], std: float, seed: int) -> OrderedDict[str, Tensor]:
    """``weights`` plus N(0, std²) on every entry of ``names``, drawn from ``seed``."""
    gen = torch.Generator().manual_seed(seed)
    out = OrderedDict(weights)
    for n in names:
        t = weights[n]
        noise = torch.randn(t.shape, generator=gen, dtype=torch.float64) * std
        out[n] = (t.double() + noise).to(t.dtype)
    return out


# --- the mechanism's per-run state ---


class DPFedAvg:
    """Clip, noise and account, one round at a time; its state (the current clip and the
    accountant's history) goes into the server's checkpoint."""

    def __init__(self, config: PrivacyConfig, seed: int) -> None:
        self.config = config
        self.seed = seed
        self.clip = config.clip
        self.accountant = Accountant(config.delta)

    def count_stddev(self, m: int) -> float:
        """σ_b of the clipped-count query (adaptive clipping only)."""
        cfg = self.config
        if not cfg.adaptive_clip:
            return 0.0
        return cfg.clip_count_stddev or max(m / 20.0, cfg.noise_multiplier)

    def update_multiplier(self, m: int) -> float:
        """z_Δ: what is left of the noise multiplier for the updates once the count query has
        had its share (the whole of it without adaptive clipping)."""
        z = self.config.noise_multiplier
        sigma_b = self.count_stddev(m)
        if z == 0 or sigma_b == 0:
            return z
        return (z ** -2 - (2 * sigma_b) ** -2) ** -0.5

    def finish(
        self, round_num: int, mean: StateDict, names: Sequence[str], shares: Sequence[float],
        norms: Sequence[float], q: float,
    ) -> tuple[OrderedDict[str, Tensor], dict[str, Any]]:
        """Noise ``names`` in the average of the round's clipped updates (``shares``: each
        client's weight in it, ``norms``: its update's norm before clipping), adapt the clip,
        record the round with the accountant; the noised weights and the round's
        ``rounds.csv`` entries."""
        m = len(norms)
        z_update = self.update_multiplier(m)
        std = z_update * self.clip * max(shares)
        noised = add_noise(mean, names, std, derive_seed(self.seed, round_num, "dp-noise")) if std > 0 else OrderedDict(mean)
        used_clip = self.clip
        if self.config.adaptive_clip:
            gen = torch.Generator().manual_seed(derive_seed(self.seed, round_num, "dp-clip-count"))
            count = sum(1.0 for n in norms if n <= self.clip)
            count += float(torch.randn((), generator=gen, dtype=torch.float64)) * self.count_stddev(m)
            self.clip *= math.exp(-self.config.clip_lr * (count / m - self.config.target_quantile))
        self.accountant.record(q, self.config.noise_multiplier)
        info = {"epsilon": self.accountant.epsilon(), "dp_clip": used_clip, "dp_noise_std": std, "dp_q": q,
                "dp_clipped": sum(1 for n in norms if n > used_clip)}
        return noised, info

    def state_dict(self) -> dict[str, Any]:
        return {"clip": self.clip, "events": [list(e) for e in self.accountant.events]}

    def load_state_dict(self, state: Mapping[str, Any]) -> None:
        self.clip = float(state["clip"])
        self.accountant.load(state["events"])


class Accountant:
    """The rounds' (sampling rate, noise multiplier) history and its ε at ``delta``; each
    round is composed as it is recorded, so a long run costs one composition a round (the
    history is what the checkpoint keeps)."""

    def __init__(self, delta: float) -> None:
        self.delta = delta
        self.events: list[tuple[float, float]] = []
        self._rdp = _rdp_accountant()

    def record(self, q: float, noise_multiplier: float) -> None:
        event = (float(q), float(noise_multiplier))
        self.events.append(event)
        _compose(self._rdp, [event])

    def load(self, events: Sequence[Sequence[float]]) -> None:
        self.events = [(float(q), float(z)) for q, z in events]
        self._rdp = _rdp_accountant()
        _compose(self._rdp, self.events)

    def epsilon(self) -> float:
        """ε of all recorded rounds at ``delta`` (inf where a round had no noise)."""
        if not self.events:
            return 0.0
        if any(z <= 0 for _, z in self.events):
            return math.inf
        return float(self._rdp.get_epsilon(self.delta))


def _rdp_accountant() -> Any:
    try:
        from dp_accounting.rdp import RdpAccountant
    except ModuleNotFoundError as exc:
        raise ModuleNotFoundError("DP accounting needs dp-accounting: pip install 'fltp[privacy]'") from exc
    return RdpAccountant(orders=list(RDP_ORDERS))


def _compose(accountant: Any, events: Sequence[tuple[float, float]]) -> None:
    """Compose Poisson-subsampled Gaussian mechanisms (q, z), one a round and one at a time,
    so a reloaded history sums to exactly the uninterrupted one (rounds without noise are
    left to :meth:`Accountant.epsilon`)."""
    import dp_accounting

    for q, z in events:
        if z > 0:
            gaussian = dp_accounting.GaussianDpEvent(z)
            accountant.compose(gaussian if q >= 1.0 else dp_accounting.PoissonSampledDpEvent(q, gaussian))


def epsilon(events: Sequence[tuple[float, float]], delta: float) -> float:
    """ε at ``delta`` of the rounds ``events`` (q, z), by dp-accounting's RDP accountant."""
    accountant = Accountant(delta)
    accountant.load(events)
    return accountant.epsilon()


# --- what selection lets the accountant claim ---


def amplification(config: PrivacyConfig, strategy: Strategy, clients: Sequence[ClientInfo]) -> tuple[float, str]:
    """The sampling rate q the accountant may assume this round, and the rule that gave it.

    A strategy states the most any client's inclusion probability can be
    (:meth:`~fltp.fl.strategies.Strategy.inclusion_bound`) only where its selection does
    not look at the clients' data; the others (ALFLTP's NLL/AU, Power-of-Choice, loss
    softmax, epistemic, Oort) return None, and the round is accounted with q = 1.
    """
    if config.amplification == "none":
        return 1.0, "none: [fl.privacy] amplification = \"none\" (every selected round counts in full, q = 1)"
    bound = strategy.inclusion_bound(clients)
    if bound is None:
        return 1.0, (f"none: {strategy.name} selects from values the clients compute on their data, which are not "
                     "privatised; q = 1, and the selection itself is outside the stated epsilon")
    return min(1.0, bound), (f"poisson: q = a bound on the largest probability that {strategy.name}'s "
                             "data-independent sampling trains any one client (rounds.csv dp_q), taken as a "
                             "Poisson sampling rate")
