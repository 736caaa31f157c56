"""Federated learning: the server loop, client selection strategies, the local update, runtimes.

Entry point: :func:`run_federated` (and the baselines :func:`run_local_only`,
:func:`run_centralised`). A run is configured by :class:`FederatedConfig` (the ``[fl]``
TOML table), reads clients from a :class:`ClientPool` and records into a run directory.
"""

from .aggregation import (
    WeightedMean,
    aggregation_weights,
    check_update,
    state_bytes,
    weighted_average,
)
from .baselines import run_centralised, run_local_only
from .clients import (
    ClientData,
    ClientInfo,
    ClientPool,
    InMemoryClient,
    LazyClient,
    PooledClient,
    ShardClient,
    StaticPool,
    as_pool,
    client_infos,
)
from .config import FederatedConfig, resolve_device
from .local_update import (
    ClientTimeout,
    ClientValues,
    LocalResult,
    LocalUpdateConfig,
    TrainStats,
    client_values,
    evaluate,
    local_update,
    parameter_groups,
)
from .messages import (
    Failure,
    QueryReply,
    QueryTask,
    TrainReply,
    TrainTask,
    handle_query,
    handle_train,
)
from .rng import client_seed, derive_seed, round_rng
from .run_dir import read_manifest, read_rounds
from .runtimes import InProcessRuntime, Runtime
from .sampling import inclusion_probabilities, num_to_select, sample_without_replacement
from .server import FederatedServer, RoundRecord, RunResult, initial_model, run_federated
from .strategies import Strategy, build_strategy, strategy_names

__all__ = [
    "ClientData", "ClientInfo", "ClientPool", "ClientTimeout", "ClientValues", "Failure", "FederatedConfig",
    "FederatedServer", "InMemoryClient", "InProcessRuntime", "LazyClient", "LocalResult", "LocalUpdateConfig",
    "PooledClient", "QueryReply", "QueryTask", "RoundRecord", "RunResult", "Runtime", "ShardClient", "StaticPool",
    "Strategy", "TrainReply", "TrainStats", "TrainTask", "WeightedMean", "aggregation_weights", "as_pool",
    "build_strategy", "check_update", "client_infos", "client_seed", "client_values", "derive_seed", "evaluate",
    "handle_query", "handle_train", "inclusion_probabilities", "initial_model", "local_update", "num_to_select",
    "parameter_groups", "read_manifest", "read_rounds", "resolve_device", "round_rng", "run_centralised",
    "run_federated", "run_local_only", "sample_without_replacement", "state_bytes", "strategy_names",
    "weighted_average",
]
