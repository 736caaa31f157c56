"""The federated server loop: select, deliver, aggregate, evaluate, record.

One round (Algorithms 1 and 2):

1. the pool gives the available clients and their sizes K_c;
2. ``strategy.select_candidates`` names the clients to value (ALFLTP from round 2,
   Power-of-Choice); the runtime delivers the value queries; under ``[fl.privacy]
   value_noise`` the values are clipped and noised before the strategy reads them;
3. ``strategy.select_train`` names the clients to train; the runtime delivers the train
   tasks, each seeded from (seed, round, client);
4. the replies, encoded by the clients as ``[fl] compression`` asks
   (:mod:`fltp.fl.engine.compression`), are decoded and checked
   (:func:`~fltp.fl.engine.aggregation.check_update`); each usable one goes through the
   round's update steps (under ``[fl.privacy]``, clipping) into the aggregator (the K_c
   weighted mean), and the aggregate through the steps again (noise and accounting): the
   update path of :mod:`fltp.fl.engine.update_steps`. A round where none passes keeps the
   previous global model. Under ``[fl.secagg]`` the runtime returns only the K_c-weighted
   mean update (SecAgg+, :mod:`fltp.fl.engine.runtimes.flower.secagg`) and per-client
   statistics, and the server adds the mean to the global model;
5. every ``eval_every`` rounds the global model is evaluated on the validation set (a
   rolling one, whose scenes move with the rounds: on that round's scenes);
6. the round's :class:`~fltp.fl.engine.records.RoundRecord` goes to every round callback of
   :meth:`FederatedServer.fit`: a run directory's checkpoint, ``rounds.csv``, manifest and
   progress bar are such callbacks (:mod:`fltp.fl.experiments.training`), so a killed run
   resumes where it stopped and ends with the same weights as an uninterrupted one.

All randomness is a function of (seed, round): see :mod:`fltp.fl.engine.rng`.
"""

from __future__ import annotations

import logging
import math
import time
from collections import OrderedDict
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
import torch
from fltp.model import ConstantVelocity, Scene
from torch import Tensor, nn

from .aggregation import add_delta, check_update, learned_names, state_bytes
from .aggregators import build_aggregator, check_round_size
from .clients import ClientData, ClientInfo, ClientPool, client_infos, fingerprint
from .compression import EncodedUpdate, decode_update
from .config import FederatedConfig, resolve_device
from .local_update import TrainStats, batches, cpu_state, evaluate
from .messages import Failure, QueryReply, QueryTask, SecureRound, TrainReply, TrainTask
from .privacy import DPFedAvg, DPStep, amplification
from .records import RoundRecord, current_row
from .rng import (
    client_draw,
    client_seed,
    derive_seed,
    global_rng_state,
    round_rng,
    set_global_rng_state,
)
from .runtimes import Runtime
from .runtimes.inprocess import ModelFactory
from .server_optimizers import ServerOptimizer
from .strategies import Strategy
from .types import StateDict
from .update_steps import Aggregator, RoundInfo, UpdateStep
from .warm_start import load_init

log = logging.getLogger(__name__)

Validation = Sequence[Scene] | ClientData | None
#: the constant-velocity baseline's metrics recorded at round 0 (as ``cv_<metric>``)
REFERENCE_METRICS = ("min_ade", "min_fde", "mr", "brier_min_fde")
#: bytes a value reply costs on the wire (four float64 values)
VALUE_REPLY_BYTES = 32


#: what :meth:`FederatedServer.fit` calls after each round, in order
RoundCallback = Callable[["FederatedServer", RoundRecord], None]


@dataclass
class _Round:
    """What a round gathers as it goes: the available clients, the failures, the bytes."""

    round: int
    by_id: dict[str, ClientData]
    infos: list[ClientInfo]
    failures: dict[str, str] = field(default_factory=dict)
    download_bytes: int = 0
    upload_bytes: int = 0
    #: the clients whose uploads were attacks ([fl.byzantine])
    hostile: list[str] = field(default_factory=list)
    sizes: dict[str, int] = field(init=False)  # K_c by client

    def __post_init__(self) -> None:
        self.sizes = {i.client_id: i.num_scenes for i in self.infos}


@dataclass
class _Collected:
    """A round's collected updates: the aggregator holding them (or the secure sum in their
    place), and each returned client's training statistics and K_c, in reply order."""

    aggregator: Aggregator
    secure: SecureRound | None = None
    stats: dict[str, TrainStats] = field(default_factory=dict)
    scenes: dict[str, int] = field(default_factory=dict)


def initial_model(model_factory: ModelFactory, seed: int) -> nn.Module:
    """The model w_0: ``model_factory()`` with torch seeded from the run's seed."""
    torch.manual_seed(derive_seed(seed, 0, "init"))
    return model_factory()


#: validation sets up to this many scenes are collated once and kept; larger ones are
#: collated batch by batch at every evaluation (and a lazy client is re-read), so memory does
#: not double for a full Argoverse validation split
PRECOLLATE_MAX_SCENES = 2048


def _is_client(validation: Validation) -> bool:
    return isinstance(validation, ClientData) and not isinstance(validation, (list, tuple))


def _mean(values: Sequence[float]) -> float | None:
    vals = [v for v in values if math.isfinite(v)]
    return float(np.mean(vals)) if vals else None


class FederatedServer:
    """The server's state and one method per round; :meth:`fit` runs the rounds
    (:func:`fltp.fl.experiments.training.run_federated`, into a run directory).

    The strategy decides, ``runtime`` delivers; nothing here depends on where clients run.
    """

    def __init__(
        self,
        config: FederatedConfig,
        pool: ClientPool,
        validation: Validation,
        model_factory: ModelFactory,
        runtime: Runtime,
        strategy: Strategy | None = None,
    ) -> None:
        if config.secagg.enabled and not hasattr(runtime, "train_secure"):
            raise ValueError(f"[fl.secagg] enabled needs a Flower runtime; {type(runtime).__name__} runs no secure "
                             "aggregation (use runtime = \"flower-simulation\" or the Flower ServerApp)")
        self.config = config
        self.pool = pool
        self.device = resolve_device(config.device)
        self.strategy = strategy or config.build_strategy()
        self.strategy_label = config.strategy if strategy is None else strategy.name
        self.runtime = runtime
        self.model = initial_model(model_factory, config.seed).to(self.device)
        self.weights: OrderedDict[str, Tensor] = cpu_state(self.model)
        #: where w_0 came from (``[fl] init``): None for a fresh model
        self.init: dict[str, Any] | None = None
        if config.init:
            self.weights, self.init = load_init(config.init, self.weights)
            self.model.load_state_dict(self.weights)
        self.model_bytes = state_bytes(self.weights)
        self.validation = validation
        val_scenes: Sequence[Scene] = (
            [] if validation is None else validation.scenes() if _is_client(validation) else validation  # type: ignore[union-attr]
        )
        self.validation_ids = [s.scene_id for s in val_scenes]
        self.validation_fingerprint = fingerprint([], self.validation_ids)
        self.has_validation = bool(self.validation_ids)
        #: a validation set that moves with the rounds (a replayed fleet's rolling window,
        #: :class:`fltp.fl.experiments.replay.RollingValidation`): round r is scored on ``at_round(r)``
        self.rolling: Callable[[int], Sequence[Scene]] | None = getattr(validation, "at_round", None)
        # small sets are collated once: evaluation runs many times over the same scenes
        self.validation_batches = (
            list(batches(val_scenes, config.eval_batch_size))
            if 0 < len(val_scenes) <= PRECOLLATE_MAX_SCENES and self.rolling is None
            else []
        )
        del val_scenes
        self.round = 0
        self.history: list[dict[str, Any]] = []
        self.round1_infos: list[Any] | None = None
        self.dp = DPFedAvg(config.privacy, config.seed) if config.privacy.enabled else None
        self.server_optimizer = (ServerOptimizer(config.server_optimizer, config.server_optimizer_params)
                                 if config.server_optimizer != "none" else None)
        #: what every usable update and the aggregate go through (:mod:`fltp.fl.engine.update_steps`),
        #: in order: DP's clipping and noise, then the server optimiser
        self.update_steps: list[UpdateStep] = [step for step in (DPStep(self.dp) if self.dp is not None else None,
                                                                 self.server_optimizer) if step is not None]
        self.privacy_rule: str | None = None  # which amplification rule the accountant used
        if hasattr(runtime, "load_client_state"):  # a runtime that plays the clients starts them afresh
            runtime.load_client_state({})

    # --- evaluation ---

    def evaluate(self, model: nn.Module | None = None, round_num: int | None = None) -> dict[str, float]:
        """Metrics of the global model (or of ``model``, as it is) on the validation set, or
        on round ``round_num``'s scenes of a rolling one (none where its window is empty)."""
        if not self.has_validation:
            return {}
        if self.rolling is not None and round_num is not None:
            data = self.rolling(round_num)
            if not data:
                return {}
        elif self.validation_batches:
            data: Any = self.validation_batches
        else:
            data = self.validation.scenes() if _is_client(self.validation) else self.validation  # type: ignore[union-attr]
        if model is not None:
            return evaluate(model, None, data, self.config.eval_batch_size, str(self.device))
        return evaluate(self.model, self.weights, data, self.config.eval_batch_size, str(self.device),
                        precision=self.config.precision, suite=self.config.eval_metrics)

    def evaluate_reference(self, round_num: int | None = None) -> dict[str, float]:
        """The constant-velocity baseline on the validation set: the line a model must beat
        (displacement metrics only; the baseline has no uncertainty to score)."""
        metrics = self.evaluate(ConstantVelocity(), round_num)
        return {k: metrics[k] for k in REFERENCE_METRICS if k in metrics}

    def _due(self, round_num: int) -> bool:
        every = self.config.eval_every
        return every > 0 and (round_num % every == 0 or round_num == self.config.rounds)

    # --- one round ---

    def run_round(self, round_num: int) -> RoundRecord:
        """One round: the value phase, the selection, the update collection, the aggregation,
        the evaluation; the round's record (also appended to :attr:`history` as its row)."""
        t0 = time.perf_counter()
        available = list(self.pool.available(round_num))
        ctx = _Round(round_num, {c.client_id: c for c in available}, client_infos(available))
        if round_num == 1:
            self.round1_infos = ctx.infos
        candidates, values, query_seconds = self._value_phase(ctx)
        info = self._privatise(ctx, candidates, values)
        selected = self.strategy.select_train(round_num, ctx.infos, round_rng(self.config.seed, round_num, "train"), values)
        self._check_ids(selected, ctx.sizes, "select_train")
        collected = self._collect_updates(ctx, selected, info)
        extra = self._aggregate(ctx, selected, collected)
        self.strategy.observe_train(round_num, collected.stats, collected.scenes)
        metrics = self.evaluate(round_num=round_num) if self._due(round_num) else {}
        stats = list(collected.stats.values())
        record = RoundRecord(
            round=round_num, strategy=self.strategy_label, num_available=len(ctx.infos),
            candidates=list(candidates), candidate_values=[values.get(c) for c in candidates],
            selected=list(selected), selected_sizes=[ctx.sizes[c] for c in selected],
            returned=list(collected.stats), failures=ctx.failures,
            train_reg=_mean([s.reg for s in stats]), train_cls=_mean([s.cls for s in stats]),
            train_steps=sum(s.steps for s in stats), metrics=metrics, extra=extra,
            download_bytes=ctx.download_bytes, upload_bytes=ctx.upload_bytes,
            client_seconds=sum(s.seconds for s in stats), query_seconds=query_seconds,
            seconds=time.perf_counter() - t0,
        )
        self.round = round_num
        self.history.append(record.row)
        return record

    def _value_phase(self, ctx: _Round) -> tuple[list[str], dict[str, float], float]:
        """The candidates, their finite values of the strategy's kind (NaN for a strategy that
        reads none), and the seconds the queries took."""
        cfg = self.config
        candidates = self.strategy.select_candidates(ctx.round, ctx.infos, round_rng(cfg.seed, ctx.round, "candidates"))
        self._check_ids(candidates, ctx.sizes, "select_candidates")
        reported: dict[str, Any] = {}
        t0 = time.perf_counter()
        if candidates:
            options = self.strategy.query_options()
            tasks = [
                QueryTask(ctx.round, cid, ctx.sizes[cid], cfg.eval_batch_size, cfg.device, cfg.timeout or None,
                          seed=derive_seed(cfg.seed, ctx.round, "query", cid), precision=cfg.precision, **options)
                for cid in self._answering(candidates, ctx.round, ctx.failures, "query")
            ]
            ctx.download_bytes += self.model_bytes * len(tasks)
            for reply in self.runtime.query(self.weights, tasks, ctx.by_id):
                if isinstance(reply, Failure):
                    ctx.failures[reply.client_id] = "query " + reply.describe()
                    continue
                if not isinstance(reply, QueryReply) or reply.client_id not in candidates:
                    log.warning("round %d: dropping an unexpected query reply %r", ctx.round, type(reply).__name__)
                    continue
                ctx.upload_bytes += VALUE_REPLY_BYTES
                reported[reply.client_id] = reply.values
        seconds = time.perf_counter() - t0
        kind = self.strategy.value_kind
        values: dict[str, float] = {}
        for cid, v in reported.items():
            value = float(getattr(v, kind)) if kind else float("nan")
            if kind and not math.isfinite(value):
                ctx.failures[cid] = f"query nonfinite: {kind} = {value}"
                continue
            values[cid] = value
        return list(candidates), values, seconds

    def _privatise(self, ctx: _Round, candidates: Sequence[str], values: dict[str, float]) -> RoundInfo:
        """Under DP: the round's sampling rate for the accountant, and the values noised in
        place before the strategy reads them (here, so every runtime gets it); the round's
        :class:`RoundInfo` for the update steps."""
        q, values_noised = 1.0, False  # a round without clients releases nothing
        if self.dp is not None and ctx.infos:
            values_noised = self.config.privacy.value_noise > 0 and self.strategy.value_kind is not None and bool(values)
            q, rule = amplification(self.config.privacy, self.strategy, ctx.infos, values_noised)  # may refuse
            if rule != self.privacy_rule:
                log.info("DP accounting: amplification %s", rule)
                self.privacy_rule = rule
            if values_noised:  # in candidate order, as the strategy reads them
                noised = self.dp.privatise_values(ctx.round, candidates, values)
                values.clear()
                values.update(noised)
        return RoundInfo(ctx.round, learned_names(self.weights), q, values_noised)

    def _collect_updates(self, ctx: _Round, selected: Sequence[str], info: RoundInfo) -> _Collected:
        """Deliver the train tasks and take each usable reply through the update path:
        decoded, checked, through every update step, into the aggregator; or, under
        ``[fl.secagg]``, the runtime's secure sum in place of all of it."""
        cfg = self.config
        tasks = [
            TrainTask(ctx.round, cid, ctx.sizes[cid], client_seed(cfg.seed, ctx.round, cid), cfg.local_update(ctx.round),
                      cfg.timeout or None, compression=cfg.compression, topk_fraction=cfg.topk_fraction)
            for cid in self._answering(selected, ctx.round, ctx.failures, "train")
        ]
        ctx.download_bytes += self.model_bytes * len(tasks)
        reason = check_round_size(cfg.aggregation, cfg.aggregation_params, len(selected)) if selected else None
        if reason is not None:
            raise ValueError(reason)
        for step in self.update_steps:
            step.begin(info)
        out = _Collected(build_aggregator(cfg.aggregation, cfg.aggregation_params))
        if cfg.secagg.enabled:
            out.secure = self._train_secure(ctx.round, tasks, ctx.by_id, ctx.sizes)
            ctx.upload_bytes += out.secure.upload_bytes
        replies = out.secure.replies if out.secure is not None else self.runtime.train(self.weights, tasks, ctx.by_id)
        for reply in replies:
            if isinstance(reply, Failure):
                ctx.failures[reply.client_id] = reply.describe()
                log.warning("round %d: client %s left out (%s)", ctx.round, reply.client_id, reply.describe())
                continue
            if not isinstance(reply, TrainReply) or reply.client_id not in selected or reply.client_id in out.stats:
                log.warning("round %d: dropping an unexpected train reply %r", ctx.round, type(reply).__name__)
                continue
            if out.secure is None:  # a sum-only round has no single update to check, transform or add
                weights, reason = self._receive(ctx, reply, info.names)
                if reason is not None:
                    ctx.failures[reply.client_id] = reason
                    log.warning("round %d: client %s left out (%s)", ctx.round, reply.client_id, reason)
                    continue
                for step in self.update_steps:
                    weights = step.update(self.weights, weights)
                out.aggregator.add(weights, reply.num_scenes)
            out.stats[reply.client_id] = reply.stats
            out.scenes[reply.client_id] = reply.num_scenes
        return out

    def _receive(self, ctx: _Round, reply: TrainReply, names: Sequence[str]) -> tuple[Any, str | None]:
        """A reply's weights as the server can aggregate them, or why it cannot (a hostile
        client's upload is its attack, ``[fl.byzantine]``)."""
        weights, reason, received = self._decode(reply, names)
        ctx.upload_bytes += received
        hostile = self.config.byzantine
        if reason is None and hostile.is_hostile(self.config.seed, reply.client_id) and not check_update(self.weights, weights):
            weights = hostile.attack_weights(self.weights, weights, names, self.config.seed, ctx.round, reply.client_id)
            ctx.hostile.append(reply.client_id)
        if reason is None:
            reason = check_update(self.weights, weights)
        if reason is None and (bad := _size_reason(reply, ctx.sizes)):
            reason = f"shape: {bad}"
        return weights, reason

    def _aggregate(self, ctx: _Round, selected: Sequence[str], collected: _Collected) -> dict[str, Any]:
        """The new global model from what was collected, through every update step on the
        aggregate (the previous one where nothing usable came back); the entries the steps
        and the secure sum record."""
        extra: dict[str, Any] = {}
        secure, aggregator = collected.secure, collected.aggregator
        weights: StateDict | None = None
        if secure is not None:
            if secure.mean_delta is not None and collected.stats:
                weights = add_delta(self.weights, secure.mean_delta)
            elif selected:
                log.warning("round %d: secure aggregation gave no update; keeping the previous global model", ctx.round)
        elif aggregator.count:
            weights = aggregator.result()
        elif selected:
            log.warning("round %d: no client returned usable weights; keeping the previous global model", ctx.round)
        if weights is not None:
            total = sum(collected.scenes.values())
            shares = [collected.scenes[c] / total for c in collected.stats]
            for step in self.update_steps:
                weights, entries = step.aggregate(self.weights, weights, shares)
                extra.update(entries)
            self.weights = OrderedDict(weights)
        if not extra:
            for step in self.update_steps:
                extra.update(step.released_nothing())
        if secure is not None:
            extra["secagg_clipped"] = secure.clipped
        if self.config.byzantine.enabled:  # of the returned updates, how many were attacks
            extra["byzantine_returned"] = sum(1 for c in ctx.hostile if c in collected.stats)
        return extra

    def _train_secure(
        self, round_num: int, tasks: Sequence[TrainTask], by_id: Mapping[str, ClientData], sizes: Mapping[str, int]
    ) -> SecureRound:
        """The train phase through the runtime's secure aggregation. A client that states a
        weight K_c outside (0, its selected size] is in the sum with it, so the whole
        aggregate is discarded (the plain run leaves out only that client)."""
        secure: SecureRound = self.runtime.train_secure(self.weights, tasks, by_id, self.config.secagg)  # type: ignore[attr-defined]
        bad = next(((r.client_id, reason) for r in secure.replies if isinstance(r, TrainReply)
                    for reason in [_size_reason(r, sizes)] if reason), None)
        if secure.clipped:
            log.warning("round %d: SecAgg+ clipped %d update values to [fl.secagg] clipping_range = %g; raise it",
                        round_num, secure.clipped, self.config.secagg.clipping_range)
        if bad is None:
            return secure
        cid, reason = bad
        replies = [r if isinstance(r, Failure) else
                   Failure(r.client_id, "shape", reason if r.client_id == cid else f"aggregate discarded: client {cid} {reason}")
                   for r in secure.replies]
        return replace(secure, mean_delta=None, replies=replies)

    def _decode(self, reply: TrainReply, names: Sequence[str]) -> tuple[Any, str | None, int]:
        """A train reply's weights as the server reads them, why they cannot be used (or
        None), and the bytes its upload cost: the encoded payload, or the full weights."""
        kind = self.config.compression
        if isinstance(reply.weights, EncodedUpdate):
            if reply.weights.kind != kind:
                return None, f"shape: a {reply.weights.kind} update where [fl] compression is {kind}", reply.weights.nbytes
            try:
                return decode_update(reply.weights, self.weights, self.config.topk_fraction, names), None, reply.weights.nbytes
            except ValueError as exc:
                return None, f"shape: {exc}", reply.weights.nbytes
        if not isinstance(reply.weights, Mapping):
            return None, f"shape: weights must be a mapping of tensors, got {type(reply.weights).__name__}", 0
        if kind != "none":
            return None, f"shape: full weights where [fl] compression is {kind}", state_bytes(reply.weights)
        return reply.weights, None, state_bytes(reply.weights)

    def _answering(self, ids: Sequence[str], round_num: int, failures: dict[str, str], phase: str) -> list[str]:
        """The clients of ``ids`` that answer this round; the others (``[fl] unresponsive``)
        are logged as failures. The bytes sent to them are not counted: nothing was sent."""
        p = self.config.unresponsive
        if p <= 0:
            return list(ids)
        lost = {c for c in ids if client_draw(self.config.seed, round_num, "unresponsive", c) < p}
        for cid in lost:
            failures[cid] = f"{phase} unresponsive"
        return [c for c in ids if c not in lost]

    @staticmethod
    def _check_ids(ids: Sequence[str], sizes: Mapping[str, int], where: str) -> None:
        unknown = [c for c in ids if c not in sizes]
        if unknown or len(set(ids)) != len(ids):
            raise RuntimeError(f"strategy.{where} returned unknown or repeated clients: {list(ids)[:10]}")

    # --- checkpoints ---

    def fit(self, rounds: int, callbacks: Sequence[RoundCallback] = ()) -> None:
        """Run the rounds after :attr:`round` up to ``rounds``, each followed by every callback
        in order (checkpoints, logs, progress: the caller's); an exception in one stops the
        loop after that round."""
        for r in range(self.round + 1, rounds + 1):
            record = self.run_round(r)
            for callback in callbacks:
                callback(self, record)

    def state(self) -> dict[str, Any]:
        return {
            "round": self.round,
            "weights": self.weights,
            "strategy_name": self.strategy.name,
            "strategy": self.strategy.state_dict(),
            "rng": global_rng_state(),
            "history": self.history,
            "config": self.config.to_dict(),
            # a pool that changes over rounds (a SUMO fleet) may keep its own state
            "pool": self.pool.state_dict() if hasattr(self.pool, "state_dict") else None,
            "privacy": self.dp.state_dict() if self.dp is not None else None,
            "server_optimizer": self.server_optimizer.state_dict() if self.server_optimizer is not None else None,
            # what the clients keep between rounds, where the runtime plays them (in-process)
            "clients": self.runtime.client_state() if hasattr(self.runtime, "client_state") else None,
        }

    def load_state(self, state: Mapping[str, Any]) -> None:
        reason = check_update(self.weights, state["weights"])
        if reason is not None:
            raise ValueError(f"checkpoint weights do not fit the model ({reason}); was it made with another model?")
        self.weights = OrderedDict(state["weights"])
        self.strategy.load_state_dict(state["strategy"])
        set_global_rng_state(state.get("rng", {}))
        self.history = [current_row(r) for r in state["history"]]
        self.round = int(state["round"])
        if state.get("pool") is not None and hasattr(self.pool, "load_state_dict"):
            self.pool.load_state_dict(state["pool"])
        if self.dp is not None:
            self.dp.load_state_dict(state["privacy"])
        if self.server_optimizer is not None and state.get("server_optimizer") is not None:
            self.server_optimizer.load_state_dict(state["server_optimizer"])
        if hasattr(self.runtime, "load_client_state"):
            self.runtime.load_client_state(_client_state(state))


def _size_reason(reply: TrainReply, sizes: Mapping[str, int]) -> str | None:
    """Why a reply's stated K_c cannot weigh its update (or None): at most its selected size."""
    if 0 < reply.num_scenes <= sizes[reply.client_id]:
        return None
    return f"reported {reply.num_scenes} scenes, selected with {sizes[reply.client_id]}"


def _client_state(state: Mapping[str, Any]) -> Mapping[str, Any]:
    """The clients' memory in a checkpoint; one written before the clients kept it holds
    the top-k residuals under the server's ``compression`` entry."""
    if state.get("clients") is not None:
        return state["clients"]
    return state.get("compression") or {}
