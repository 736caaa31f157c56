"""The paper's baselines, run by the same server loop (same optimiser, E, B, evaluation
schedule, run directory and resume).

* :func:`run_local_only`: one client trains on its own data every round ("Client 0 w/o
  FL"). FedAvg over one client returns that client's weights, so this is the ``fixed``
  strategy with that client; each round is E epochs from the previous round's weights with
  a fresh AdamW state, exactly as a federated client's update.
* :func:`run_centralised`: all training data pooled into one client trained every round (a
  round is E epochs over the pooled set).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from .clients import ClientData, PooledClient
from .config import FederatedConfig
from .server import ModelFactory, RunResult, Validation, run_federated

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
