"""Soak test of an online run: SIGKILL and resume it at random points, with client faults.

An online run (what ``fltp run`` does: a SUMO fleet whose egos join and leave, HiVT trained
between simulation steps) of ``--rounds`` rounds runs once uninterrupted and once in a child
process that is killed with SIGKILL at ``--kills`` random moments (in a round, in a checkpoint
write, in the warm-up) and resumed each time. Every ``--fault-every`` rounds a few of the
selected clients fail (an exception, NaN weights, a wrong shape, missing keys, in turn).
The interrupted run must end with the same weights and the same rounds.csv rows, once each.

    python tools/soak.py --json docs/bench/soak.json

Writes JSON: rounds_completed, kills, resumes, final_weights_equal_uninterrupted,
rows_duplicated, rows_missing, rows_equal_uninterrupted, faults_recorded, the egos seen,
left and joined, seconds.
A benchmark tool, not a test: a few minutes on two cores.
"""

from __future__ import annotations

import argparse
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from functools import partial
from pathlib import Path

from results import publish

FAULT_KINDS = ("raise", "nan", "shape", "keys")


def overrides(rounds: int) -> list[str]:
    """A small online run: the grid scenario, 6 egos replaced as they leave, a tiny HiVT."""
    return [
        'data.source="sumo-online"', "data.validation_fraction=0.25",
        'cosim.scenario="grid"', "cosim.egos=6", "cosim.stride=4.0", "cosim.warmup=30.0", "cosim.advance=6.0",
        "model.embed_dim=16", "model.num_heads=2", "model.num_temporal_layers=1", "model.num_global_layers=1",
        f"fl.rounds={rounds}", "fl.f1=0.5", "fl.epochs=1", "fl.batch_size=8", "fl.eval_every=10",
        "fl.progress=false", "fl.seed=7",
    ]


@dataclass(frozen=True)
class RoundFaults:
    """A train handler: in every ``every``-th round, about a third of the selected clients fail
    (chosen by a hash of round and client, so both runs fail the same clients)."""

    every: int

    def __call__(self, model, weights, client, task):
        from fltp.fl.engine.rng import derive_seed
        from fltp.fl.engine.testing import FaultInjector

        faults = {}
        if task.round % self.every == 0 and derive_seed(0, task.round, "soak", task.client_id) % 3 == 0:
            faults[task.client_id] = FAULT_KINDS[(task.round // self.every) % len(FAULT_KINDS)]
        return FaultInjector(faults)(model, weights, client, task)


def child(out: str, rounds: int, fault_every: int, resume: bool) -> None:
    """One run (or resume) of the online experiment with faults injected."""
    from fltp.fl.engine.runtimes import InProcessRuntime
    from fltp.fl.experiments.experiment import load_config
    from fltp.fl.experiments.online import run_online
    from fltp.model.hivt import HiVT

    config = load_config(None, overrides(rounds))
    runtime = InProcessRuntime(partial(HiVT, config.hivt_config()), train_fn=RoundFaults(fault_every))
    run_online(config, out, resume=resume, runtime=runtime)


def _child_cmd(out: Path, args: argparse.Namespace, resume: bool) -> list[str]:
    cmd = [sys.executable, __file__, "--child", str(out), "--rounds", str(args.rounds), "--fault-every", str(args.fault_every)]
    return cmd + (["--resume"] if resume else [])


def _rounds_done(out: Path) -> int:
    """The last round in rounds.csv so far (0 when there is none yet)."""
    try:
        last = (out / "rounds.csv").read_text().splitlines()[-1]
        return int(last.split(",", 1)[0])
    except (OSError, IndexError, ValueError):
        return 0


def interrupted(out: Path, args: argparse.Namespace, rng: random.Random, log) -> tuple[int, int]:
    """The run killed at ``args.kills`` random rounds (and a random moment within them) and
    resumed after each kill; returns (kills, resumes)."""
    targets = sorted(rng.sample(range(1, args.rounds - 1), args.kills))
    kills = resumes = 0
    while True:
        proc = subprocess.Popen(_child_cmd(out, args, resume=resumes > 0), stdout=log, stderr=subprocess.STDOUT)
        target = targets[kills] if kills < len(targets) else None
        killed = False
        while proc.poll() is None:
            if target is not None and _rounds_done(out) >= target:
                time.sleep(rng.uniform(0.0, 1.5))  # somewhere in the next round or its checkpoint write
                if proc.poll() is None:
                    proc.send_signal(signal.SIGKILL)
                    killed = True
                    kills += 1
                    print(f"killed after round {_rounds_done(out)} (target {target})", file=sys.stderr)
                break
            time.sleep(0.05)
        proc.wait()
        if not killed:
            if proc.returncode != 0:
                raise SystemExit(f"the run failed with exit code {proc.returncode}; see {log.name}")
            return kills, resumes
        resumes += 1


def compare(whole: Path, cut: Path) -> dict[str, object]:
    import pandas as pd
    import torch
    from fltp.fl.engine.checkpoint import checkpoint_path, load_checkpoint
    from fltp.fl.experiments.run_dir import read_rounds

    a = load_checkpoint(checkpoint_path(whole))["weights"]
    b = load_checkpoint(checkpoint_path(cut))["weights"]
    rows = pd.read_csv(cut / "rounds.csv")["round"].tolist()
    expected = list(range(len(pd.read_csv(whole / "rounds.csv"))))
    clients = pd.read_csv(cut / "clients.csv")
    gone = clients.groupby("client")["available"].min()
    cols = ["round", "candidates", "selected", "selected_sizes", "returned", "failures", "train_steps"]
    ra, rb = read_rounds(whole)[cols], read_rounds(cut)[cols]
    return {
        "rounds_completed": int(max(rows)),
        "final_weights_equal_uninterrupted": a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a),
        "rows_duplicated": len(rows) - len(set(rows)),
        "rows_missing": len(set(expected) - set(rows)),
        "rows_equal_uninterrupted": bool(ra.equals(rb)),
        "faults_recorded": int(sum(len(f) for f in read_rounds(cut)["failures"])),
        "egos_seen": int(clients["client"].nunique()),
        "egos_left": int((~gone.astype(bool)).sum()),
        "egos_joined_after_round_1": int(clients["client"].nunique() - clients.query("round == 1")["client"].nunique()),
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--json", dest="json_out", help="write the result here")
    parser.add_argument("--rounds", type=int, default=40)
    parser.add_argument("--kills", type=int, default=3)
    parser.add_argument("--fault-every", type=int, default=3, help="inject client faults every N rounds")
    parser.add_argument("--seed", type=int, default=0, help="seed of the kill points")
    parser.add_argument("--dir", help="work folder (default: a temporary one, removed after)")
    parser.add_argument("--child", metavar="OUT", help=argparse.SUPPRESS)
    parser.add_argument("--resume", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(args.child, args.rounds, args.fault_every, args.resume)
        return 0
    if not 1 <= args.kills <= args.rounds - 2:
        parser.error("--kills must be between 1 and rounds - 2")
    work = Path(args.dir) if args.dir else Path(tempfile.mkdtemp(prefix="fltp-soak-"))
    t0 = time.perf_counter()
    try:
        for name in ("whole", "cut"):
            shutil.rmtree(work / name, ignore_errors=True)
        with open(work / "soak.log", "w") as log:
            t_whole = time.perf_counter()
            subprocess.run(_child_cmd(work / "whole", args, False), stdout=log, stderr=subprocess.STDOUT, check=True)
            t_whole = time.perf_counter() - t_whole
            kills, resumes = interrupted(work / "cut", args, random.Random(args.seed), log)
        result = {
            "benchmark": "soak_online",
            "rounds": args.rounds, "kills": kills, "resumes": resumes,
            **compare(work / "whole", work / "cut"),
            "fault_every": args.fault_every,
            "uninterrupted_s": round(t_whole, 1),
            "seconds": round(time.perf_counter() - t0, 1),
            "cpu_count": os.cpu_count(),
            "overrides": overrides(args.rounds),
        }
    finally:
        if not args.dir:
            shutil.rmtree(work, ignore_errors=True)
    publish(result, args.json_out, indent=1)
    ok = result["final_weights_equal_uninterrupted"] and not result["rows_duplicated"] and not result["rows_missing"]
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
