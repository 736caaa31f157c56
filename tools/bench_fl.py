"""Benchmark the federated server loop with real HiVT clients on generated scenes.

Measures, on the sequential in-process runtime:

* ``round_overhead_ratio``: wall time of rounds 2..R (selection, weight transfer,
  aggregation, rounds.csv and the atomic checkpoint included) over the sum of the trained
  clients' own local-update seconds in those rounds (target <= 1.05);
* ``peak_rss_mb``: the process's peak resident memory with all clients' scenes in memory
  (target <= 2048 MB for 100 HiVT-64 clients);
* with ``--aggregations``, ``round_overhead_ratio_<name>`` of each aggregation and server
  optimiser named (``trimmed_mean``, ``krum``, ``adam``, ...), the same run otherwise
  (targets: robust means <= 1.10, server optimisers <= 1.05).

Usage: ``python tools/bench_fl.py --json OUT.json [--clients 100 --rounds 4 --aggregations median,krum,adam ...]``
"""

from __future__ import annotations

import argparse
import resource
import sys
import tempfile
import time
from functools import partial
from pathlib import Path

import torch
from results import publish


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--json", type=Path, required=True, help="where to write the results")
    p.add_argument("--clients", type=int, default=100)
    p.add_argument("--scenes-per-client", type=int, default=8)
    p.add_argument("--rounds", type=int, default=4)
    p.add_argument("--f1", type=float, default=0.05)
    p.add_argument("--f2", type=float, default=0.1)
    p.add_argument("--strategy", default="fltp")
    p.add_argument("--epochs", type=int, default=1)
    p.add_argument("--batch-size", type=int, default=8)
    p.add_argument("--preset", default="hivt64")
    p.add_argument("--threads", type=int, default=0, help="torch threads (0 = leave as is)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--aggregations", default="",
                   help="comma-separated aggregations and server optimisers to time beside the mean")
    args = p.parse_args(argv)
    if args.rounds < 2:
        p.error("--rounds must be at least 2 (round 1 is warm-up)")
    if args.threads:
        torch.set_num_threads(args.threads)

    from fltp.fl import FederatedConfig, InMemoryClient, run_federated
    from fltp.model import synthetic_scenes
    from fltp.model.hivt import HiVT, HiVTConfig

    t0 = time.perf_counter()
    clients = [
        InMemoryClient(f"veh{i:03d}", synthetic_scenes(args.scenes_per_client, seed=args.seed * 100_003 + i))
        for i in range(args.clients)
    ]
    gen_seconds = time.perf_counter() - t0
    model_config = HiVTConfig.preset(args.preset)
    factory = partial(HiVT, model_config)
    cfg = FederatedConfig(
        strategy=args.strategy, rounds=args.rounds, f1=args.f1, f2=args.f2, epochs=args.epochs,
        batch_size=args.batch_size, eval_every=0, seed=args.seed, progress=False,
    )
    from fltp.fl.engine.aggregators import AGGREGATIONS
    from fltp.fl.engine.server_optimizers import SERVER_OPTIMIZERS

    def timed_run(fl_config: FederatedConfig):
        """(the run's result, its seconds, the wall and client seconds of rounds 2..R)."""
        ends: dict[int, float] = {}
        with tempfile.TemporaryDirectory() as tmp:
            t_run = time.perf_counter()
            result = run_federated(fl_config, clients, None, Path(tmp) / "run", factory,
                                   callbacks=[lambda rec: ends.__setitem__(rec.round, time.perf_counter())])
            seconds = time.perf_counter() - t_run
        timed = [r for r in result.history if r.get("round", 0) >= 2]
        return result, seconds, ends[args.rounds] - ends[1], sum(r["client_seconds"] for r in timed)

    result, run_seconds, wall, client = timed_run(cfg)
    extra: dict[str, float | None] = {}
    for name in filter(None, args.aggregations.split(",")):
        if name in AGGREGATIONS:
            variant = cfg.with_(aggregation=name)
        elif name in SERVER_OPTIMIZERS:
            variant = cfg.with_(server_optimizer=name)
        else:
            p.error(f"--aggregations: {name!r} is neither an aggregation ({', '.join(AGGREGATIONS)}) "
                    f"nor a server optimiser ({', '.join(SERVER_OPTIMIZERS)})")
        _, _, wall_v, client_v = timed_run(variant)
        extra[f"round_overhead_ratio_{name}"] = wall_v / client_v if client_v else None
    rows = [r for r in result.history if r.get("round", 0) > 0]
    timed = [r for r in rows if r["round"] >= 2]
    peak_rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    out = {
        "round_overhead_ratio": wall / client if client else None,
        **extra,
        "peak_rss_mb": peak_rss_mb,
        "rounds": args.rounds,
        "clients": args.clients,
        "clients_per_round": len(rows[-1]["selected"]),
        "scenes_per_client": args.scenes_per_client,
        "strategy": args.strategy,
        "model": args.preset,
        "model_parameters": sum(p.numel() for p in factory().parameters()),
        "epochs": args.epochs,
        "batch_size": args.batch_size,
        "timed_rounds_wall_seconds": wall,
        "timed_rounds_client_seconds": client,
        "mean_round_seconds": wall / len(timed),
        "run_seconds": run_seconds,
        "scene_generation_seconds": gen_seconds,
        "torch_threads": torch.get_num_threads(),
        "device": "cpu",
        "torch": torch.__version__,
    }
    publish(out, args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
