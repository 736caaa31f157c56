"""Federated learning for trajectory prediction, in three layers that import only downward:

* :mod:`fltp.fl.engine`: the server loop, the client side, strategies, aggregation and the
  update steps, runtimes (in-process, Flower) and the wire format;
* :mod:`fltp.fl.experiments`: configs, data sources, run directories, baselines, online and
  replayed fleets, the paper's reproduction, the demo, studies and reports;
* :mod:`fltp.fl.cli`: the ``fltp`` command.

Entry point: :func:`run_federated` (and the baselines :func:`run_local_only`,
:func:`run_centralised`). A run is configured by :class:`FederatedConfig` (the ``[fl]``
TOML table), reads clients from a :class:`ClientPool` and records into a run directory.
The names below are loaded on first use, so importing :mod:`fltp.fl` loads nothing else.
"""

from __future__ import annotations

import importlib
from typing import Any

#: each re-exported name -> the module that defines it
_EXPORTS = {
    "ClientData": ".engine.clients",
    "ClientInfo": ".engine.clients",
    "ClientPool": ".engine.clients",
    "InMemoryClient": ".engine.clients",
    "LazyClient": ".engine.clients",
    "PooledClient": ".engine.clients",
    "ShardClient": ".engine.clients",
    "StaticPool": ".engine.clients",
    "as_pool": ".engine.clients",
    "client_infos": ".engine.clients",
    "ClientTimeout": ".engine.local_update",
    "ClientValues": ".engine.local_update",
    "LocalResult": ".engine.local_update",
    "LocalUpdateConfig": ".engine.local_update",
    "TrainStats": ".engine.local_update",
    "client_values": ".engine.local_update",
    "evaluate": ".engine.local_update",
    "local_update": ".engine.local_update",
    "parameter_groups": ".engine.local_update",
    "Failure": ".engine.messages",
    "QueryReply": ".engine.messages",
    "QueryTask": ".engine.messages",
    "TrainReply": ".engine.messages",
    "TrainTask": ".engine.messages",
    "handle_query": ".engine.messages",
    "handle_train": ".engine.messages",
    "FederatedConfig": ".engine.config",
    "resolve_device": ".engine.config",
    "FederatedServer": ".engine.server",
    "RoundRecord": ".engine.records",
    "initial_model": ".engine.server",
    "InProcessRuntime": ".engine.runtimes",
    "Runtime": ".engine.runtimes",
    "RunResult": ".experiments.training",
    "run_federated": ".experiments.training",
    "Strategy": ".engine.strategies",
    "build_strategy": ".engine.strategies",
    "strategy_names": ".engine.strategies",
    "WeightedMean": ".engine.aggregation",
    "aggregation_weights": ".engine.aggregation",
    "check_update": ".engine.aggregation",
    "state_bytes": ".engine.aggregation",
    "weighted_average": ".engine.aggregation",
    "client_seed": ".engine.rng",
    "derive_seed": ".engine.rng",
    "round_rng": ".engine.rng",
    "inclusion_probabilities": ".engine.sampling",
    "num_to_select": ".engine.sampling",
    "sample_without_replacement": ".engine.sampling",
    "read_manifest": ".experiments.run_dir",
    "read_rounds": ".experiments.run_dir",
    "run_centralised": ".experiments.baselines",
    "run_local_only": ".experiments.baselines",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name not in _EXPORTS:
        raise AttributeError(f"module 'fltp.fl' has no attribute {name!r}")
    value = getattr(importlib.import_module(_EXPORTS[name], __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_EXPORTS})
