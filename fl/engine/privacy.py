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

``value_noise`` privatises what a value-reading strategy selects by (ALFLTP's NLL/AU,
Power-of-Choice's loss, epistemic's variance): each candidate's reported value is clipped
to ``value_range`` = [lo, hi] and gets Gaussian noise of std z_v · (hi - lo), hi - lo being
the most one client's value can move under zero-out adjacency, so the values are a
Gaussian mechanism of multiplier z_v and the selection from them is post-processing.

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
from fltp.model import require_extra
from torch import Tensor

from .rng import derive_seed
from .types import StateDict
from .update_steps import RoundInfo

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
    value_noise: float = 0.0  # z_v on the candidates' reported values; 0 = values not privatised
    value_range: tuple[float, float] | None = None  # [lo, hi] each value is clipped to (needed with value_noise)

    def __post_init__(self) -> None:
        for name in ("clip", "noise_multiplier", "delta", "target_quantile", "clip_lr", "clip_count_stddev",
                     "value_noise"):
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
        if self.value_noise < 0:
            raise ValueError(f"[fl.privacy] value_noise must be >= 0, got {self.value_noise:g}: the noise multiplier "
                             "of the reported selection values (e.g. value_noise = 1.0), or 0 to leave them as reported")
        if self.value_noise > 0 and self.clip == 0:
            raise ValueError("[fl.privacy] value_noise needs DP on, there is no epsilon to compose the values into: "
                             "set clip > 0 (and noise_multiplier), or value_noise = 0")
        if self.value_range is not None:
            object.__setattr__(self, "value_range", _value_range(self.value_range))
        elif self.value_noise > 0:
            raise ValueError("[fl.privacy] value_range is needed with value_noise > 0: set the interval each reported "
                             "value is clipped to, which scales the noise (e.g. value_range = [0.0, 10.0])")

    @property
    def enabled(self) -> bool:
        return self.clip > 0


def _value_range(value: Any) -> tuple[float, float]:
    bounds = list(value) if isinstance(value, (list, tuple)) else []
    if (len(bounds) != 2 or any(isinstance(b, bool) or not isinstance(b, (int, float)) or not math.isfinite(b)
                                for b in bounds) or not bounds[0] < bounds[1]):
        raise ValueError(f"[fl.privacy] value_range must be two finite numbers [lo, hi] with lo < hi, got {value!r} "
                         "(e.g. value_range = [0.0, 10.0])")
    return float(bounds[0]), float(bounds[1])


def combined_multiplier(*multipliers: float) -> float:
    """The multiplier of the one Gaussian mechanism that costs what the adaptive composition
    of Gaussians of ``multipliers`` does: a Gaussian's RDP at order α is α / (2z²) and RDP
    adds under composition, so z = (Σ z_i⁻²)^(-1/2); 0 (no privacy) if any is 0."""
    if any(z <= 0 for z in multipliers):
        return 0.0
    return sum(z ** -2 for z in multipliers) ** -0.5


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

    @property
    def value_std(self) -> float:
        """σ_v = z_v · (hi - lo): the noise on each reported value (0: not privatised)."""
        value_range = self.config.value_range
        return self.config.value_noise * (value_range[1] - value_range[0]) if value_range else 0.0

    def privatise_values(self, round_num: int, candidates: Sequence[str], values: Mapping[str, float]) -> dict[str, float]:
        """``values`` clipped to ``value_range`` plus N(0, σ_v²), drawn from (seed, round):
        one draw per candidate in ``candidates``' order, so a candidate's noise does not
        depend on which others answered."""
        assert self.config.value_range is not None  # PrivacyConfig requires it with value_noise
        lo, hi = self.config.value_range
        gen = torch.Generator().manual_seed(derive_seed(self.seed, round_num, "dp-values"))
        noise = torch.randn(len(candidates), generator=gen, dtype=torch.float64) * self.value_std
        return {cid: min(max(values[cid], lo), hi) + float(noise[i]) for i, cid in enumerate(candidates) if cid in values}

    def round_multiplier(self, values_noised: bool) -> float:
        """The multiplier the accountant composes for a round: z, or, where the selection read
        privatised values, z_eff = (z_v⁻² + z⁻²)^(-1/2): a candidate's value composed with
        its update (a candidate left untrained costs z_v alone, which is less)."""
        z = self.config.noise_multiplier
        return combined_multiplier(self.config.value_noise, z) if values_noised else z

    def record_values(self, q: float) -> dict[str, Any]:
        """Account a round whose privatised values were read but whose updates all failed:
        the values alone, a Gaussian of multiplier z_v; the round's ``rounds.csv`` entries."""
        self.accountant.record(q, self.config.value_noise)
        return {"epsilon": self.accountant.epsilon(), "dp_clip": self.clip, "dp_q": q,
                "dp_z": self.config.value_noise, "dp_value_std": self.value_std}

    def finish(
        self, round_num: int, mean: StateDict, names: Sequence[str], shares: Sequence[float],
        norms: Sequence[float], q: float, values_noised: bool = False,
    ) -> tuple[OrderedDict[str, Tensor], dict[str, Any]]:
        """Noise ``names`` in the average of the round's clipped updates (``shares``: each
        client's weight in it, ``norms``: its update's norm before clipping), adapt the clip,
        record the round with the accountant (``values_noised``: the selection read
        privatised values); the noised weights and the round's ``rounds.csv`` entries."""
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
        z_round = self.round_multiplier(values_noised)
        self.accountant.record(q, z_round)
        info = {"epsilon": self.accountant.epsilon(), "dp_clip": used_clip, "dp_noise_std": std, "dp_q": q,
                "dp_z": z_round, "dp_clipped": sum(1 for n in norms if n > used_clip)}
        if self.config.value_noise > 0:
            info["dp_value_std"] = self.value_std if values_noised else 0.0
        return noised, info

    def state_dict(self) -> dict[str, Any]:
        return {"clip": self.clip, "events": [list(e) for e in self.accountant.events]}

    def load_state_dict(self, state: Mapping[str, Any]) -> None:
        self.clip = float(state["clip"])
        self.accountant.load(state["events"])


class DPStep:
    """DP-FedAvg as an update step: each client's update clipped to the current clip, the
    aggregate noised and the round accounted (:meth:`DPFedAvg.finish`)."""

    def __init__(self, dp: DPFedAvg) -> None:
        self.dp = dp
        self.info = RoundInfo(0, ())
        self.norms: list[float] = []

    def begin(self, info: RoundInfo) -> None:
        self.info = info
        self.norms = []

    def update(self, reference: StateDict, weights: StateDict) -> StateDict:
        norm = update_norm(reference, weights, self.info.names)
        self.norms.append(norm)
        return clip_update(reference, weights, self.dp.clip, self.info.names, norm)

    def aggregate(self, reference: StateDict, weights: StateDict, shares: Sequence[float]) -> tuple[StateDict, dict[str, Any]]:
        return self.dp.finish(self.info.round, weights, self.info.names, shares, self.norms, self.info.sample_rate,
                              self.info.values_noised)

    def released_nothing(self) -> dict[str, Any]:
        """Only noised values, where the selection read them, cost privacy."""
        if self.info.values_noised:
            return self.dp.record_values(self.info.sample_rate)
        return {"epsilon": self.dp.accountant.epsilon(), "dp_clip": self.dp.clip}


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
    require_extra("dp_accounting", "privacy", "[fl.privacy] (its privacy accountant)")
    from dp_accounting.rdp import RdpAccountant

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


def amplification(
    config: PrivacyConfig, strategy: Strategy, clients: Sequence[ClientInfo], values_noised: bool = False,
) -> tuple[float, str]:
    """The sampling rate q the accountant may assume this round, and the rule that gave it
    (for the built-in strategies one rule a run, whose q may change with the round).

    Values not privatised: a strategy states the most any client's probability of being
    trained can be (:meth:`~fltp.fl.engine.strategies.Strategy.inclusion_bound`) only where its
    selection does not look at the clients' data; a strategy that reads values (ALFLTP's
    NLL/AU, Power-of-Choice, epistemic) gets q = 1 in every round: its ε is stated given who
    was selected, which leaves no secret sampling to amplify by. Loss softmax and Oort read
    training losses, which no setting privatises: q = 1 as well.

    Values privatised (``value_noise`` > 0; ``values_noised``: this round's selection read
    them): a client that is neither candidate nor trained contributes nothing; a
    candidate's value (Gaussian z_v) and, if trained, its update (Gaussian z) compose to
    z_eff (:meth:`DPFedAvg.round_multiplier`), and the choice from the noised values is
    post-processing. With candidates drawn without looking at the data, the round is then a
    Poisson-subsampled Gaussian (q, z_eff), q = the strategy's
    :meth:`~fltp.fl.engine.strategies.Strategy.candidate_inclusion_bound`; a strategy that states
    none is refused, its candidates might carry its data unnoised. Rounds without values
    (ALFLTP's round 1) claim :meth:`~fltp.fl.engine.strategies.Strategy.inclusion_bound` with z.
    """
    reads_values = strategy.value_kind is not None
    privatised = reads_values and config.value_noise > 0
    bound = strategy.candidate_inclusion_bound(clients) if values_noised else strategy.inclusion_bound(clients)
    if values_noised and bound is None:
        raise ValueError(f"[fl.privacy] value_noise: strategy {strategy.name} states no candidate_inclusion_bound, so "
                         "its candidates may depend on the clients' data and noised values would not bound what its "
                         "selection reveals; set value_noise = 0, or draw the candidates by size (alfltp, "
                         "power_of_choice, epistemic)")
    values_note = (f"; values privatised (value_noise z_v = {config.value_noise:g}): a round that selects from them "
                   f"costs z_eff = (z_v^-2 + z^-2)^-1/2 = "
                   f"{combined_multiplier(config.value_noise, config.noise_multiplier):g} (rounds.csv dp_z), the "
                   "selection inside epsilon" if privatised else "")
    if config.amplification == "none":
        return 1.0, ("none: [fl.privacy] amplification = \"none\" (every selected round counts in full, q = 1)"
                     + values_note)
    if bound is None and privatised:
        return 1.0, (f"none: {strategy.name} states no inclusion_bound for its rounds without values: q = 1 in those, "
                     "and their selection is outside the stated epsilon" + values_note)
    if bound is None or (reads_values and not privatised):
        return 1.0, (f"none: {strategy.name} selects from values the clients compute on their data, which are not "
                     "privatised; q = 1, and the selection itself is outside the stated epsilon")
    if privatised:
        return min(1.0, bound), (f"poisson: q = a bound on the largest probability that {strategy.name}'s "
                                 "data-independent candidate draw queries or trains any one client (in rounds without "
                                 "values: that it trains one), taken as a Poisson sampling rate (rounds.csv dp_q)"
                                 + values_note)
    return min(1.0, bound), (f"poisson: q = a bound on the largest probability that {strategy.name}'s "
                             "data-independent sampling trains any one client (rounds.csv dp_q), taken as a "
                             "Poisson sampling rate")
