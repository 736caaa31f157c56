#!/usr/bin/env python
"""Benchmark: the same few rounds in-process and on Flower's simulation runtime (Ray).

    python tools/bench_flower.py --json OUT.json [--clients 4] [--rounds 3] [--scenes 4]

Both runs use the same config, seed, generated clients and small HiVT, with torch at one
thread (as in every simulated client). JSON keys:

* ``inprocess_s``: wall time of ``run_federated`` with the in-process runtime;
* ``flower_sim_s``: wall time of the same run on the simulation, Ray's start included;
* ``flower_startup_s``: of that, the time outside the rounds (Ray's start and stop);
* ``flower_warmup_s``: round 1's extra time (Ray actors import fltp and build models);
* ``per_round_overhead_s``: mean extra seconds of the later rounds (Flower round minus
  in-process round, from ``rounds.csv``): the hello, packing, polling, actor calls;
* ``same_selection``/``max_abs_weight_diff``: the two runs agree.

Needs the ``flower`` extra.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import tempfile
import time
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--json", required=True, help="write the results here")
    parser.add_argument("--clients", type=int, default=4)
    parser.add_argument("--rounds", type=int, default=4)
    parser.add_argument("--scenes", type=int, default=4, help="base scenes per client")
    parser.add_argument("--strategy", default="alfltp-nll")
    parser.add_argument("--num-cpus", type=int, default=None, help="CPUs Ray may use (default: all)")
    args = parser.parse_args(argv)
    os.environ.setdefault("FLWR_TELEMETRY_ENABLED", "0")

    import torch
    from fltp.fl import FederatedConfig, read_rounds, run_federated
    from fltp.fl.flower_app.data import synthetic_clients
    from fltp.fl.flower_app.models import model_factory, model_spec
    from fltp.fl.flower_app.simulation import Synthetic, simulate

    torch.set_num_threads(1)
    cfg = FederatedConfig(
        strategy=args.strategy, rounds=args.rounds, f1=0.5, f2=1.0, epochs=1, batch_size=4, eval_every=0,
        progress=False, seed=0,
    )
    model = model_spec("hivt", embed_dim=16, num_heads=2, num_temporal_layers=1, num_global_layers=1, num_modes=2)
    with tempfile.TemporaryDirectory(prefix="bench-flower-") as tmp:
        tmp_path = Path(tmp)
        os.environ.setdefault("FLWR_HOME", str(tmp_path / "flwr-home"))
        t0 = time.perf_counter()
        ref = run_federated(cfg, synthetic_clients(args.clients, args.scenes), None, tmp_path / "inprocess", model_factory(model))
        inprocess_s = time.perf_counter() - t0
        t0 = time.perf_counter()
        got = simulate(
            num_clients=args.clients, config=cfg, run_dir=tmp_path / "flower", model=model,
            data=Synthetic(args.scenes), num_cpus=args.num_cpus,
        )
        flower_s = time.perf_counter() - t0
        a, b = read_rounds(tmp_path / "inprocess"), read_rounds(tmp_path / "flower")
        a, b = a[a["round"] > 0], b[b["round"] > 0]
        extra = b["seconds"].to_numpy() - a["seconds"].to_numpy()
        per_round = float(extra[1:].mean()) if len(extra) > 1 else float(extra[0])
        same = a["selected"].tolist() == b["selected"].tolist() and a["candidates"].tolist() == b["candidates"].tolist()
        diff = max(float((ref.weights[k].double() - got.weights[k].double()).abs().max()) for k in ref.weights)
        out = {
            "inprocess_s": round(inprocess_s, 3),
            "flower_sim_s": round(flower_s, 3),
            "flower_startup_s": round(flower_s - float(b["seconds"].sum()), 3),
            "flower_warmup_s": round(float(extra[0]), 3),
            "per_round_overhead_s": round(per_round, 3),
            "inprocess_round_s": round(float(a["seconds"].mean()), 3),
            "flower_round_s": round(float(b["seconds"].mean()), 3),
            "same_selection": bool(same),
            "max_abs_weight_diff": diff,
            "clients": args.clients,
            "rounds": args.rounds,
            "strategy": args.strategy,
            "model": json.loads(model),
            "cpus": os.cpu_count(),
            "python": sys.version.split()[0],
            "platform": platform.platform(),
            "torch": torch.__version__,
        }
    Path(args.json).write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
