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
* ``same_selection``/``max_abs_weight_diff``: the two runs agree;
* ``deployment_round_overhead_s``: mean extra seconds of a loopback deployment's rounds
  (a SuperLink and two SuperNodes started by :mod:`fltp.fl.experiments.flower_app.supernode`, which
  caps the SuperNode's idle waits, in ``--isolation process``, each served by the warm
  executor of :mod:`fltp.fl.experiments.flower_app.executor`; round 1 left out) over the in-process
  rounds of the same run (``deployment_inprocess_round_s``, measured just before, on the
  same machine); ``deployment_flower_supernode_round_overhead_s``: the same with Flower's
  ``flower-supernode`` (3 s idle sleep); ``deployment_subprocess_round_overhead_s``: Flower's
  ``flower-supernode`` in its default ``subprocess`` isolation (a new ClientApp process
  per message), for comparison. All with ``--deploy-strategy`` (default fltp) and
  ``hello-every = 0`` (a fixed federation: one message per node a round).

Needs the ``flower`` extra.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from results import publish

APP = Path(__file__).resolve().parents[1] / "examples" / "flower"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _wait_for_port(port: int, timeout: float = 60.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        with socket.socket() as s:
            if s.connect_ex(("127.0.0.1", port)) == 0:
                return
        time.sleep(0.2)
    raise RuntimeError(f"nothing listens on 127.0.0.1:{port} after {timeout:g} s")


def deploy(tmp: Path, clients: int, scenes: int, rounds: int, strategy: str, warm: bool, fast: bool) -> Path:
    """One insecure loopback deployment run into ``tmp/run`` (``warm``: process isolation
    with the warm executor; ``fast``: fltp's SuperNode launcher); the processes it starts
    are stopped (by their process groups) before it returns."""
    home = tmp / "flwr-home"
    home.mkdir(parents=True)
    env = {**os.environ, "FLWR_HOME": str(home), "FLWR_TELEMETRY_ENABLED": "0", "PYTHONUNBUFFERED": "1",
           "PATH": os.pathsep.join([str(Path(sys.executable).parent), os.environ.get("PATH", "")])}
    port = _free_port()
    (home / "config.toml").write_text(f'[superlink]\ndefault = "local"\n\n[superlink.local]\n'
                                      f'address = "127.0.0.1:{port}"\ninsecure = true\n')
    bin_dir = Path(sys.executable).parent
    procs: list[subprocess.Popen] = []

    def start(cmd: list[str], name: str) -> None:
        with open(tmp / f"{name}.log", "wb") as log:
            procs.append(subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True))

    try:
        start([str(bin_dir / "flower-superlink"), "--insecure", "--host", "127.0.0.1", "--port", str(port),
               "--disable-runtime-dependency-installation"], "superlink")
        _wait_for_port(port)
        for i in range(clients):
            api = _free_port()
            supernode = [sys.executable, "-m", "fltp.fl.experiments.flower_app.supernode"] if fast else [str(bin_dir / "flower-supernode")]
            start([*supernode, "--insecure", "--superlink", f"127.0.0.1:{port}",
                   "--port", str(api), "--node-config", f"partition-id={i} synthetic-scenes={scenes}",
                   *(["--isolation", "process"] if warm else [])], f"supernode{i}")
            if warm:
                _wait_for_port(api)
                start([sys.executable, "-m", "fltp.fl.experiments.flower_app.executor", "--runtime-api-address",
                       f"127.0.0.1:{api}", "--insecure"], f"executor{i}")
        run_dir = tmp / "run"
        overrides = (f'run-dir="{run_dir}" fl.rounds={rounds} fl.strategy="{strategy}" fl.eval-every=0 '
                     f'min-nodes={clients} hello-every=0')
        with open(tmp / "run.log", "wb") as log:
            subprocess.run([str(bin_dir / "flwr"), "run", str(APP), "local", "--run-config", overrides, "--stream"],
                           env=env, stdout=log, stderr=subprocess.STDOUT, timeout=1800, check=True)
        deadline = time.monotonic() + 60  # the last files land as the ServerApp exits
        while time.monotonic() < deadline and not (run_dir / "manifest.json").exists():
            time.sleep(0.5)
        return run_dir
    finally:
        for proc in reversed(procs):
            try:
                os.killpg(proc.pid, signal.SIGTERM)
                proc.wait(10)
            except (ProcessLookupError, subprocess.TimeoutExpired):
                os.killpg(proc.pid, signal.SIGKILL)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--json", required=True, help="write the results here")
    parser.add_argument("--clients", type=int, default=4)
    parser.add_argument("--rounds", type=int, default=4)
    parser.add_argument("--scenes", type=int, default=4, help="base scenes per client")
    parser.add_argument("--strategy", default="alfltp-nll")
    parser.add_argument("--num-cpus", type=int, default=None, help="CPUs Ray may use (default: all)")
    parser.add_argument("--deploy-strategy", default="fltp", help="the strategy of the deployment runs")
    parser.add_argument("--deploy-rounds", type=int, default=4)
    parser.add_argument("--skip-subprocess", action="store_true", help="skip the slow default-isolation deployment")
    parser.add_argument("--skip-flower-supernode", action="store_true",
                        help="skip the deployment on Flower's own flower-supernode")
    args = parser.parse_args(argv)
    os.environ.setdefault("FLWR_TELEMETRY_ENABLED", "0")

    import torch
    from fltp.fl import FederatedConfig, read_rounds, run_federated
    from fltp.fl.experiments.flower_app.data import synthetic_clients
    from fltp.fl.experiments.flower_app.models import model_factory, model_spec
    from fltp.fl.experiments.flower_app.simulation import Synthetic, simulate
    from fltp.fl.experiments.run_dir import package_versions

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
        dcfg = cfg.with_(strategy=args.deploy_strategy, rounds=args.deploy_rounds)
        dclients = synthetic_clients(2, args.scenes)
        run_federated(dcfg, dclients, None, tmp_path / "inprocess-deploy", model_factory(model))
        base = read_rounds(tmp_path / "inprocess-deploy")
        base = base[base["round"] > 1]["seconds"].to_numpy()

        def overhead(warm: bool, fast: bool) -> float:
            folder = tmp_path / f"deploy-{'warm' if warm else 'subprocess'}-{'fltp' if fast else 'flower'}"
            folder.mkdir()
            rows = read_rounds(deploy(folder, 2, args.scenes, args.deploy_rounds, args.deploy_strategy, warm, fast))
            return float((rows[rows["round"] > 1]["seconds"].to_numpy() - base).mean())

        deployment = overhead(warm=True, fast=True)
        flower_supernode = None if args.skip_flower_supernode else overhead(warm=True, fast=False)
        subprocess_overhead = None if args.skip_subprocess else overhead(warm=False, fast=False)
        out = {
            "inprocess_s": round(inprocess_s, 3),
            "flower_sim_s": round(flower_s, 3),
            "flower_startup_s": round(flower_s - float(b["seconds"].sum()), 3),
            "flower_warmup_s": round(float(extra[0]), 3),
            "per_round_overhead_s": round(per_round, 3),
            "inprocess_round_s": round(float(a["seconds"].mean()), 3),
            "flower_round_s": round(float(b["seconds"].mean()), 3),
            "deployment_inprocess_round_s": round(float(base.mean()), 3),
            "deployment_round_overhead_s": round(deployment, 3),
            "deployment_flower_supernode_round_overhead_s": None if flower_supernode is None else round(flower_supernode, 3),
            "deployment_subprocess_round_overhead_s": None if subprocess_overhead is None else round(subprocess_overhead, 3),
            "deployment_strategy": args.deploy_strategy,
            "deployment_rounds": args.deploy_rounds,
            "same_selection": bool(same),
            "max_abs_weight_diff": diff,
            "clients": args.clients,
            "rounds": args.rounds,
            "strategy": args.strategy,
            "model": json.loads(model),
            "cpus": os.cpu_count(),
            **package_versions(),  # python, platform, cpu, torch and the other packages, git revision
        }
    publish(out, args.json)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
