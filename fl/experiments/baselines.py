"""The paper's baselines, run by the same server loop (same optimiser, E, B, evaluation
schedule, run directory and resume).

* :func:`run_local_only`: one client trains on its own data every round ("Client 0 w/o
  FL"). FedAvg over one client returns that client's weights, so this is the ``fixed``
  strategy with that client; each round is E epochs from the previous round's weights with
  a fresh AdamW state, exactly as a federated client's update.
* :func:`run_centralised`: all training data pooled into one client trained every round (a
  round is E epochs over the pooled set).
* :func:`run_pretrained`: no training; the model of ``[fl] init`` scored as it is (the start
  every adapting label must improve on), written like the non-learned baselines.
* :func:`run_reference_baseline`: no federated training; a non-learned predictor
  (:data:`REFERENCE_BASELINES`: constant velocity, lane following, or nearest neighbour fitted
  on the training clients' scenes) scored on the validation set by the same metric code,
  written as a run directory whose only row is round 0, so reports draw it as a line.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Iterable, Sequence
from datetime import datetime, timezone
from enum import Enum
from pathlib import Path
from typing import Any

from fltp.model import ConstantVelocity, LaneFollowing, NearestNeighbour, Scene
from torch import nn

from ..engine.clients import ClientData, PooledClient, fingerprint
from ..engine.config import FederatedConfig
from ..engine.local_update import cpu_state, evaluate
from ..engine.server import REFERENCE_METRICS, ModelFactory, Validation, initial_model
from ..engine.warm_start import load_init
from .run_dir import RunManifest, package_versions, write_manifest, write_rounds
from .training import RunResult, run_federated

POOLED_ID = "centralised"


class Baseline(str, Enum):
    """A run's ``baseline``: "" trains federated; the others are the paper's and fltp's baselines."""

    FEDERATED = ""
    LOCAL_ONLY = "local_only"
    CENTRALISED = "centralised"
    CONSTANT_VELOCITY = "constant_velocity"
    LANE_FOLLOWING = "lane_following"
    NEAREST_NEIGHBOUR = "nearest_neighbour"
    PRETRAINED = "pretrained"


BASELINES = tuple(b.value for b in Baseline)
#: the non-learned baselines, each a run of its own
REFERENCE_BASELINES = (Baseline.CONSTANT_VELOCITY.value, Baseline.LANE_FOLLOWING.value, Baseline.NEAREST_NEIGHBOUR.value)
#: the baselines whose runs are round 0 alone, a fixed predictor: the non-learned ones and
#: the pretrained start model
FIXED_BASELINES = (*REFERENCE_BASELINES, Baseline.PRETRAINED.value)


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


def reference_model(name: str, training: Iterable[Scene] | None = None) -> tuple[nn.Module, dict[str, Any]]:
    """The baseline ``name`` ready to predict (nearest neighbour fitted on ``training``), and
    the parameters its manifest records."""
    if name == Baseline.CONSTANT_VELOCITY:
        return ConstantVelocity(), {}
    if name == "lane_following":
        return LaneFollowing(), {}
    if name == "nearest_neighbour":
        model = NearestNeighbour().fit(training if training is not None else [])
        return model, {"k": model.k, "max_trajectories": model.max_trajectories, "seed": model.seed,
                       "training_scenes": model.scenes_seen, "trajectories": model.num_trajectories}
    raise ValueError(f"reference baseline {name!r} is not one of {', '.join(REFERENCE_BASELINES)}")


def run_reference_baseline(
    name: str,
    config: FederatedConfig,
    validation: Sequence[Any],
    run_dir: str | Path,
    on_start: Callable[[], None] | None = None,
    training: Iterable[Scene] | None = None,
) -> RunResult:
    """Score the non-learned baseline ``name`` on ``validation`` into ``run_dir`` (round 0
    only); ``training`` fits nearest neighbour. ``on_start`` runs once the checks (and the
    fit) have passed, before anything is written."""
    if not validation:
        raise ValueError(f"baseline = \"{name}\" needs a validation set to score; the data gave none")
    model, params = reference_model(name, training)
    metrics = _displacement(model, config, validation)
    cv = metrics if name == Baseline.CONSTANT_VELOCITY else _displacement(ConstantVelocity(), config, validation)
    if on_start is not None:
        on_start()
    return _write_round_zero(run_dir, config, name, model, params, metrics, cv, validation)


def run_pretrained(
    config: FederatedConfig,
    validation: Sequence[Any],
    run_dir: str | Path,
    model_factory: ModelFactory,
    on_start: Callable[[], None] | None = None,
) -> RunResult:
    """Score the start model of ``[fl] init`` without adaptation, as the server scores a
    run's round 0 (same precision and metrics, uncertainty included): the line every
    adapting label must improve on."""
    if not config.init:
        raise ValueError("baseline = \"pretrained\" scores the model of [fl] init; set [fl] init to a run or checkpoint")
    if not validation:
        raise ValueError("baseline = \"pretrained\" needs a validation set to score; the data gave none")
    model = initial_model(model_factory, config.seed)
    weights, record = load_init(config.init, cpu_state(model))
    metrics = evaluate(model, weights, list(validation), config.eval_batch_size, config.device,
                       precision=config.precision, suite=config.eval_metrics)
    cv = _displacement(ConstantVelocity(), config, validation)
    if on_start is not None:
        on_start()
    return _write_round_zero(run_dir, config, "pretrained", model, {}, metrics, cv, validation, init=record)


def _displacement(predictor: nn.Module, config: FederatedConfig, validation: Sequence[Any]) -> dict[str, float]:
    """A fixed predictor's displacement metrics on ``validation`` (it has no uncertainty to
    score): a non-learned baseline's own, or the constant-velocity line every run carries."""
    scored = evaluate(predictor, None, list(validation), config.eval_batch_size, config.device)
    return {k: scored[k] for k in REFERENCE_METRICS}


def _write_round_zero(
    run_dir: str | Path, config: FederatedConfig, name: str, model: nn.Module, params: dict[str, Any],
    metrics: dict[str, float], cv: dict[str, float], validation: Sequence[Any], **extra: Any,
) -> RunResult:
    """A run directory whose only row is round 0: a fixed predictor scored once, which
    reports draw as a line."""
    run_dir = Path(run_dir)
    row = {"round": 0, "strategy": name, **{f"val_{k}": v for k, v in metrics.items()},
           **{f"cv_{k}": v for k, v in cv.items()}}
    write_manifest(run_dir, RunManifest.from_dict({
        "created": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        "config": config.to_dict(),
        "status": "finished",
        "strategy": {"name": name, "class": type(model).__name__, "params": params},
        "data": {"validation_scenes": len(validation),
                 "validation_fingerprint": fingerprint([], [s.scene_id for s in validation])},
        **extra,
        "versions": package_versions(),
    }))
    write_rounds(run_dir, [row])
    return RunResult(run_dir=run_dir, weights=OrderedDict(), rounds=0, history=[row],
                     initial_metrics=metrics, final_metrics=metrics)
