"""A whole federation on this machine: Flower's simulation runtime (Ray backend).

:func:`simulate` runs the ServerApp in this process and one virtual SuperNode per
client, its ClientApp in a Ray actor. Defaults suit small machines: one CPU per client
(so at most ``os.cpu_count()`` clients train at once), no GPU, torch set to one thread
in every client, Ray's dashboard off. The same run from the command line is
``flwr run`` with a simulation connection (see ``docs/flower.md``).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from fltp.fl.engine.checkpoint import checkpoint_path, load_checkpoint
from fltp.fl.engine.clients import ClientData
from fltp.fl.engine.config import FederatedConfig
from fltp.fl.engine.records import RoundRecord
from fltp.fl.engine.server import Validation
from fltp.fl.experiments.training import RunResult
from flwr.app import Context

from .client_app import config_data, make_client_app
from .data import synthetic_client
from .server_app import make_server_app


class ByPartition:
    """Data for a simulated node: ``client_of(partition_id)`` (picklable for Ray)."""

    def __init__(self, client_of: Callable[[int], ClientData], source: str = "partition") -> None:
        self.client_of = client_of
        self.source = source
        self._cache: dict[int, ClientData] = {}

    def __call__(self, context: Context) -> tuple[ClientData, int | None, str]:
        pid = int(context.node_config["partition-id"])
        if pid not in self._cache:
            self._cache[pid] = self.client_of(pid)
        return self._cache[pid], pid, self.source

    def __getstate__(self) -> dict[str, Any]:
        return {"client_of": self.client_of, "source": self.source, "_cache": {}}


class Synthetic:
    """Generated clients: node ``N`` serves :func:`~fltp.fl.experiments.flower_app.data.synthetic_client`."""

    def __init__(self, base_scenes: int = 4, seed: int = 0) -> None:
        self.base_scenes = int(base_scenes)
        self.seed = int(seed)

    def __call__(self, partition_id: int) -> ClientData:
        return synthetic_client(partition_id, self.base_scenes, self.seed)


class RoundWeights:
    """A run callback that keeps every round's global weights (a sum-only run's rounds can
    then be checked one by one): ``folder/round-N.pt``, from the checkpoint just written."""

    def __init__(self, run_dir: str | Path, folder: str | Path) -> None:
        self.run_dir = Path(run_dir)
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)

    def __call__(self, record: RoundRecord) -> None:
        import torch

        weights = load_checkpoint(checkpoint_path(self.run_dir))["weights"]
        torch.save(dict(weights), self.folder / f"round-{record.round}.pt")


def backend_config(cpus_per_client: float = 1.0, num_cpus: int | None = None, gpus_per_client: float = 0.0) -> dict[str, Any]:
    """Ray settings: ``cpus_per_client`` CPUs per ClientApp out of ``num_cpus`` (default:
    all of this machine's)."""
    return {
        "client_resources": {"num_cpus": float(cpus_per_client), "num_gpus": float(gpus_per_client)},
        "init_args": {"num_cpus": int(num_cpus or os.cpu_count() or 1)},
    }


def simulate(
    *,
    num_clients: int,
    config: FederatedConfig,
    run_dir: str | Path,
    model: str,
    validation: Validation = None,
    data: Callable[[int], ClientData] | None = None,
    cpus_per_client: float = 1.0,
    num_cpus: int | None = None,
    backend: Mapping[str, Any] | None = None,
    verbose: bool = False,
    **serve_settings: Any,
) -> RunResult:
    """Run :func:`fltp.fl.run_federated` on ``num_clients`` simulated SuperNodes.

    ``data(partition_id)`` gives node ``partition_id`` its client (default: the node
    config, which simulation fills with ``partition-id`` only). ``model`` is a
    :func:`~fltp.fl.experiments.flower_app.models.model_spec`. ``backend`` replaces
    :func:`backend_config`. Other keyword arguments go to
    :func:`~fltp.fl.experiments.flower_app.server_app.serve`.
    """
    from flwr.simulation import run_simulation

    os.environ.setdefault("FLWR_TELEMETRY_ENABLED", "0")
    results: list[RunResult] = []
    settings = {"min_nodes": num_clients, **serve_settings}
    server_app = make_server_app(results, config=config, run_dir=run_dir, model=model, validation=validation, **settings)
    client_app = make_client_app(ByPartition(data) if data is not None else config_data)
    bc = dict(backend) if backend is not None else backend_config(cpus_per_client, num_cpus)
    run_simulation(
        server_app=server_app, client_app=client_app, num_supernodes=num_clients, backend_config=bc,  # type: ignore[arg-type]
        verbose_logging=verbose,
    )
    if not results:
        raise RuntimeError("the Flower simulation ended without a result (see the log above)")
    return results[0]


def main(argv: list[str] | None = None) -> int:
    """``python -m fltp.fl.experiments.flower_app.simulation``: a simulated run over generated clients
    (tests and benchmarks run it in a child process, so Ray never outlives them)."""
    import argparse
    import json

    import torch

    parser = argparse.ArgumentParser(prog="python -m fltp.fl.experiments.flower_app.simulation", description=main.__doc__)
    parser.add_argument("--clients", type=int, default=3, help="simulated SuperNodes (one client each)")
    parser.add_argument("--scenes", type=int, default=4, help="base scenes per generated client")
    parser.add_argument("--data-seed", type=int, default=0)
    parser.add_argument("--config", default="{}", help="FederatedConfig fields as JSON")
    parser.add_argument("--model", default="", help="a model description (JSON); default: a small HiVT")
    parser.add_argument("--validation", type=int, default=0, help="generated validation scenes")
    parser.add_argument("--run-dir", required=True)
    parser.add_argument("--weights", help="write the final weights here (torch.save)")
    parser.add_argument("--num-cpus", type=int, default=None, help="CPUs Ray may use (default: all)")
    parser.add_argument("--round-weights", help="write each round's global weights to this folder (round-N.pt)")
    args = parser.parse_args(argv)
    from fltp.model import synthetic_scenes

    from .data import SYNTHETIC_KWARGS
    from .models import model_spec

    config = FederatedConfig.from_dict({"progress": False, **json.loads(args.config)})
    model = args.model or model_spec("hivt", embed_dim=16, num_heads=2, num_temporal_layers=1, num_global_layers=1, num_modes=2)
    validation = synthetic_scenes(args.validation, seed=999, **SYNTHETIC_KWARGS) if args.validation else None
    result = simulate(
        num_clients=args.clients, config=config, run_dir=args.run_dir, model=model, validation=validation,
        data=Synthetic(args.scenes, args.data_seed), num_cpus=args.num_cpus,
        callbacks=[RoundWeights(args.run_dir, args.round_weights)] if args.round_weights else (),
    )
    if args.weights:
        torch.save(dict(result.weights), args.weights)
    print(json.dumps({"rounds": result.rounds, "run_dir": str(result.run_dir)}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
