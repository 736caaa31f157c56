"""A federated run into a run directory: the engine's loop with the run directory's
round callbacks.

After every round, in order: the manifest gains what round 1 and the privacy accounting
tell (:class:`ManifestWriter`), the checkpoint and ``rounds.csv`` are written
(:class:`RoundLog`: checkpoint first, so a kill between the two leaves ``rounds.csv`` a
round behind, which a resume rewrites from the checkpoint's log, never rounds without a
checkpoint), the progress bar moves, and the caller's callbacks run. A killed run resumes
where it stopped and ends with the same weights as an uninterrupted one.
"""

from __future__ import annotations

import logging
from collections import OrderedDict
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import torch
from fltp.model.precision import resolve_precision
from torch import Tensor

from ..engine.checkpoint import RunDirError, checkpoint_path, load_checkpoint, save_checkpoint
from ..engine.clients import ClientData, ClientPool, StaticPool, as_pool, client_infos, fingerprint
from ..engine.config import RESUMABLE_CHANGES, FederatedConfig
from ..engine.records import RoundRecord
from ..engine.rng import derive_seed
from ..engine.runtimes import InProcessRuntime, Runtime
from ..engine.runtimes.inprocess import ModelFactory
from ..engine.server import FederatedServer, Validation
from ..engine.strategies import Strategy
from ..engine.warm_start import check_init_unchanged
from .run_dir import RunManifest, package_versions, read_manifest, write_manifest, write_rounds

log = logging.getLogger(__name__)


@dataclass
class RunResult:
    run_dir: Path
    weights: OrderedDict[str, Tensor]  # the final global model, on the CPU
    rounds: int  # rounds completed
    history: list[dict[str, Any]]  # the rows of rounds.csv
    initial_metrics: dict[str, float] = field(default_factory=dict)
    final_metrics: dict[str, float] = field(default_factory=dict)
    resumed_from: int = 0  # the round the run resumed after (0 = fresh)


def _check_data(run_dir: Path, manifest: Mapping[str, Any], pool: ClientPool, validation_ids: Sequence[str]) -> None:
    """Refuse to resume on other data than the run's: its round-1 clients and validation set
    must have the fingerprint in the manifest (checked where round 1 can be asked again)."""
    recorded = (manifest.get("data") or {}).get("fingerprint")
    if recorded is None or not (isinstance(pool, StaticPool) or getattr(pool, "replays_rounds", False)):
        return
    now = fingerprint(client_infos(list(pool.available(1))), validation_ids)
    if now != recorded:
        raise RunDirError(
            f"{run_dir}: cannot resume on different data: the clients and validation scenes have fingerprint {now}, "
            f"the run was made on {recorded} (manifest.json 'data'); point [data] at the run's data or start a new run"
        )


def _config_differences(old: Mapping[str, Any], new: Mapping[str, Any]) -> list[str]:
    defaults = FederatedConfig().to_dict()
    old = {**defaults, **old}  # a run made before a key existed had its default
    for table in ("privacy", "secagg"):  # so did one made before a key of the table
        old[table] = {**defaults[table], **old[table]}
    keys = sorted(set(old) | set(new))
    return [k for k in keys if k not in RESUMABLE_CHANGES and old.get(k) != new.get(k)]


def _precision_record(requested: str, device: torch.device) -> dict[str, str]:
    """What precision the server's evaluation uses and why (clients resolve "auto" on their
    own device; on one machine they agree)."""
    used = resolve_precision(requested, device)
    return {"requested": requested, "used": used.name, "reason": used.reason}


def _now() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="seconds")


def new_manifest(config: FederatedConfig, server: FederatedServer) -> RunManifest:
    """A fresh run's manifest (its data section is completed after round 1)."""
    return RunManifest(
        config=config.to_dict(), created=_now(),
        strategy={"name": server.strategy.name, "class": type(server.strategy).__name__, "params": server.strategy.params()},
        seeds={"seed": config.seed, "init": derive_seed(config.seed, 0, "init")},
        init=server.init,
        model={"class": type(server.model).__name__, "parameters": sum(p.numel() for p in server.model.parameters()),
               "bytes": server.model_bytes},
        precision=_precision_record(config.precision, server.device),
        data={"validation_scenes": len(server.validation_ids), "validation_fingerprint": server.validation_fingerprint},
        versions=package_versions(),
    )


@dataclass
class ManifestWriter:
    """Round callback: the data fingerprint after round 1, the privacy record when it first
    applies or changes; ``finish`` marks the run finished."""

    run_dir: Path
    manifest: RunManifest

    def start(self) -> None:
        # "running" until the last round is in: a run whose process died (a killed Flower
        # ServerApp, whose `flwr run` still exits 0) reads as incomplete
        self.manifest.status = "running"
        write_manifest(self.run_dir, self.manifest)

    def __call__(self, server: FederatedServer, record: RoundRecord) -> None:
        if record.round == 1 and server.round1_infos is not None:
            infos = server.round1_infos
            self.manifest.data = {
                "fingerprint": fingerprint(infos, server.validation_ids),
                "clients_round_1": len(infos),
                "scenes_round_1": sum(i.num_scenes for i in infos),
                "validation_scenes": len(server.validation_ids),
                "validation_fingerprint": server.validation_fingerprint,
            }
            write_manifest(self.run_dir, self.manifest)
        if server.dp is not None and (self.manifest.privacy or {}).get("amplification") != server.privacy_rule:
            privacy = {"mechanism": "DP-FedAvg (client-level, zero-out adjacency), RDP accountant",
                       "amplification": server.privacy_rule, "delta": server.config.privacy.delta}
            if server.config.privacy.value_noise > 0:  # the selection values' own Gaussian mechanism
                privacy["values"] = {"value_noise": server.config.privacy.value_noise,
                                     "value_range": server.config.privacy.value_range, "std": server.dp.value_std}
            self.manifest.privacy = privacy
            write_manifest(self.run_dir, self.manifest)

    def finish(self) -> None:
        self.manifest.status = "finished"
        write_manifest(self.run_dir, self.manifest)


@dataclass
class RoundLog:
    """Round callback: the checkpoint, then ``rounds.csv``."""

    run_dir: Path

    def __call__(self, server: FederatedServer, record: RoundRecord) -> None:
        save_checkpoint(checkpoint_path(self.run_dir), server.state())
        write_rounds(self.run_dir, server.history)


class ProgressBar:
    """Round callback: a bar over the run's rounds, with the last training loss (and
    validation NLL where evaluated)."""

    def __init__(self, server: FederatedServer, rounds: int, enabled: bool) -> None:
        from tqdm.auto import tqdm

        self.bar = tqdm(total=rounds, initial=server.round, desc=f"fl {server.strategy.name}", unit="round",
                        disable=not enabled, leave=False)

    def __call__(self, server: FederatedServer, record: RoundRecord) -> None:
        post = {"loss": record.row["train_loss"], "val_nll": record.row.get("val_nll")}
        self.bar.update()
        self.bar.set_postfix({k: f"{v:.3f}" for k, v in post.items() if v is not None})

    def close(self) -> None:
        self.bar.close()


def _caller(callback: Callable[[RoundRecord], None]) -> Callable[[FederatedServer, RoundRecord], None]:
    return lambda _server, record: callback(record)


def run_federated(
    config: FederatedConfig,
    clients: ClientPool | Sequence[ClientData],
    validation: Validation,
    run_dir: str | Path,
    model_factory: ModelFactory,
    resume: bool = False,
    *,
    runtime: Runtime | None = None,
    strategy: Strategy | None = None,
    callbacks: Sequence[Callable[[RoundRecord], None]] = (),
    on_start: Callable[[], None] | None = None,
) -> RunResult:
    """Run (or resume) a federated training into ``run_dir``.

    ``clients``: a :class:`ClientPool` or a list of clients (all available every round).
    ``validation``: scenes (or a client) to evaluate the global model on; None = no
    evaluation. ``model_factory``: builds the model (e.g. ``partial(HiVT, cfg)``); it is
    called with torch seeded from the run's seed, so w_0 is reproducible; with
    ``workers > 0`` it must be picklable. ``runtime``: default
    :class:`~fltp.fl.engine.runtimes.InProcessRuntime` with ``config.workers``. ``resume``: continue
    from ``run_dir/checkpoints/last.pt`` (a fresh start if there is none); without it, a
    run directory that already holds a run is an error. ``callbacks`` are called after each
    round's checkpoint is written (an exception there stops the run; it can be resumed).
    ``on_start`` is called once every check has passed, before the first write.
    """
    run_dir = Path(run_dir)
    ckpt_file = checkpoint_path(run_dir)
    if not resume and (ckpt_file.exists() or (run_dir / "rounds.csv").exists()):
        raise ValueError(f"{run_dir} already holds a run; pass resume=True to continue it or choose a new directory")
    if resume and not ckpt_file.exists() and (run_dir / "rounds.csv").exists():
        raise RunDirError(f"{ckpt_file}: missing, but rounds.csv records finished rounds; restore the checkpoint "
                          "or start a new run in another directory")
    pool = as_pool(clients)
    own_runtime = runtime is None
    runtime = runtime or InProcessRuntime(model_factory, workers=config.workers)
    try:
        state = load_checkpoint(ckpt_file) if resume and ckpt_file.exists() else None
        if state is not None:  # before the server is built: a changed [fl] init must be named as a change
            diff = _config_differences(state["config"], config.to_dict())
            if diff:
                raise ValueError(
                    f"{run_dir}: cannot resume with a different config; changed: {', '.join(diff)} "
                    f"(only {', '.join(sorted(RESUMABLE_CHANGES))} may change)"
                )
        server = FederatedServer(config, pool, validation, model_factory, runtime, strategy)
        resumed_from = 0
        manifest: RunManifest
        if state is not None:
            previous = read_manifest(run_dir) if (run_dir / "manifest.json").exists() else {}
            _check_data(run_dir, previous, pool, server.validation_ids)
            check_init_unchanged(run_dir, previous, server.init)
            server.load_state(state)
            resumed_from = server.round
            manifest = RunManifest.from_dict({**previous, "config": config.to_dict()})
            manifest.resumed.append({"after_round": resumed_from, "at": _now()})
            log.info("resuming %s after round %d", run_dir, resumed_from)
        else:
            manifest = new_manifest(config, server)
        if on_start is not None:
            on_start()
        writer = ManifestWriter(run_dir, manifest)
        writer.start()
        initial: dict[str, float] = {}
        if server.round == 0 and config.eval_every > 0 and server.has_validation:
            initial = server.evaluate(round_num=0)
            reference = server.evaluate_reference(round_num=0)
            server.history.append({"round": 0, "strategy": server.strategy_label, **{f"val_{k}": v for k, v in initial.items()},
                                   **{f"cv_{k}": v for k, v in reference.items()}})
        elif server.history and server.history[0].get("round") == 0:
            initial = {k[4:]: v for k, v in server.history[0].items() if k.startswith("val_")}
        bar = ProgressBar(server, config.rounds, config.progress)
        try:
            server.fit(config.rounds, [writer, RoundLog(run_dir), bar, *map(_caller, callbacks)])
        finally:
            bar.close()
        writer.finish()
        final = {}
        for row in reversed(server.history):
            if row.get("round", 0) > 0 and "val_nll" in row and row["val_nll"] is not None:
                final = {k[4:]: v for k, v in row.items() if k.startswith("val_")}
                break
        return RunResult(
            run_dir=run_dir, weights=OrderedDict(server.weights), rounds=server.round, history=list(server.history),
            initial_metrics=initial, final_metrics=final, resumed_from=resumed_from,
        )
    finally:
        if own_runtime:
            runtime.close()
