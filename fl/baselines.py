"""The paper's baselines, run by the same server loop (same optimiser, E, B, evaluation
schedule, run directory and resume).

* :func:`run_local_only`: one client trains on its own data every round ("Client 0 w/o
  FL"). FedAvg over one client returns that client's weights, so this is the ``fixed``
  strategy with that client; each round is E epochs from the previous round's weights with
  a fresh AdamW state, exactly as a federated client's update.
* :func:`run_centralised`: all training data pooled into one client trained every round (a
  round is E epochs over the pooled set).
* :func:`run_constant_velocity`: no training; the constant-velocity extrapolation
  (``fltp.model.ConstantVelocity``) scored on the validation set by the same metric code,
  written as a run directory whose only row is round 0, so reports draw it as a line.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Sequence
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from fltp.model import ConstantVelocity

from .clients import ClientData, PooledClient, fingerprint
from .config import FederatedConfig
from .local_update import evaluate
from .run_dir import RUN_FORMAT, package_versions, write_manifest, write_rounds
from .server import REFERENCE_METRICS, ModelFactory, RunResult, Validation, run_federated

POOLED_ID = "centralised"


def run_local_only(
    config: FederatedConfig,
    client: ClientData,
    validation: Validation,
    run_dir: str | Path,
    model_factory: ModelFactory,
    resume: bool = False,
    **kwargs: Any,
) -> RunResult:
    cfg = config.with_(strategy="fixed", strategy_params={"client_ids": [client.client_id]})
    return run_federated(cfg, [client], validation, run_dir, model_factory, resume, **kwargs)


def run_centralised(
    config: FederatedConfig,
    clients: Sequence[ClientData],
    validation: Validation,
    run_dir: str | Path,
    model_factory: ModelFactory,
    resume: bool = False,
    **kwargs: Any,
) -> RunResult:
    pooled = PooledClient(POOLED_ID, clients)
    cfg = config.with_(strategy="fixed", strategy_params={"client_ids": [POOLED_ID]})
    return run_federated(cfg, [pooled], validation, run_dir, model_factory, resume, **kwargs)


def run_constant_velocity(
    config: FederatedConfig, validation: Sequence[Any], run_dir: str | Path, on_start: Callable[[], None] | None = None
) -> RunResult:
    """Score the constant-velocity baseline on ``validation`` into ``run_dir`` (round 0 only);
    ``on_start`` runs once the checks have passed, before anything is written."""
    if not validation:
        raise ValueError("baseline = \"constant_velocity\" needs a validation set to score; the data gave none")
    run_dir = Path(run_dir)
    scored = evaluate(ConstantVelocity(), None, list(validation), config.eval_batch_size, config.device)
    if on_start is not None:
        on_start()
    metrics = {k: scored[k] for k in REFERENCE_METRICS}  # it has no uncertainty to score
    row = {"round": 0, "strategy": "constant_velocity", **{f"val_{k}": v for k, v in metrics.items()},
           **{f"cv_{k}": v for k, v in metrics.items()}}
    write_manifest(run_dir, {
        "format": RUN_FORMAT,
        "created": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        "config": config.to_dict(),
        "strategy": {"name": "constant_velocity", "class": ConstantVelocity.__name__, "params": {}},
        "data": {"validation_scenes": len(validation),
                 "validation_fingerprint": fingerprint([], [s.scene_id for s in validation])},
        "versions": package_versions(),
    })
    write_rounds(run_dir, [row])
    return RunResult(run_dir=run_dir, weights=OrderedDict(), rounds=0, history=[row],
                     initial_metrics=metrics, final_metrics=metrics)
