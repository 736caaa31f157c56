"""The paper's Argoverse experiments, one command each or all at once.

Setup (the paper's): HiVT-64, AdamW lr 5e-4, weight decay 1e-4, dropout 0.1, B 32, E 4,
250 rounds, C = 100 clients (50 PIT + 50 MIA), f1 = 0.1; FLTP, ALFLTP-NLL and ALFLTP-AU
with f2 = 0.15 and 0.30, client 0 without FL, and centralised HiVT. Before a run starts a
compute estimate is printed: scene passes (scenes x epochs x rounds) and the time they take
at the speed of a short measured warm-up on this machine, since the full reproduction is
GPU-days. ``fltp report`` then sets the runs beside the paper's table.
"""

from __future__ import annotations

import logging
import time
from pathlib import Path
from typing import Any

log = logging.getLogger(__name__)

PAPER_FL = {"rounds": 250, "f1": 0.1, "epochs": 4, "batch_size": 32, "lr": 5e-4, "weight_decay": 1e-4, "eval_every": 10}
PAPER_EXPERIMENTS: dict[str, dict[str, Any]] = {
    "fltp": {"name": "FLTP", "fl": {"strategy": "fltp"}},
    "alfltp-nll-0.15": {"name": "ALFLTP-NLL(f2=0.15)", "fl": {"strategy": "alfltp", "f2": 0.15, "strategy_params": {"metric": "nll"}}},
    "alfltp-nll-0.30": {"name": "ALFLTP-NLL(f2=0.30)", "fl": {"strategy": "alfltp", "f2": 0.30, "strategy_params": {"metric": "nll"}}},
    "alfltp-au-0.15": {"name": "ALFLTP-AU(f2=0.15)", "fl": {"strategy": "alfltp", "f2": 0.15, "strategy_params": {"metric": "au"}}},
    "alfltp-au-0.30": {"name": "ALFLTP-AU(f2=0.30)", "fl": {"strategy": "alfltp", "f2": 0.30, "strategy_params": {"metric": "au"}}},
    "client0": {"name": "Client 0 w/o FL", "baseline": "local_only", "fl": {"strategy": "fltp"}},
    "centralised": {"name": "Centralized HiVT", "baseline": "centralised", "fl": {"strategy": "fltp"}},
}
REPORT_ROUNDS = (50, 150, 250)
#: the paper's round-wise comparisons
PAPER_FIGURES = {
    "FLTP vs client 0 without FL": ["FLTP", "Client 0 w/o FL"],
    "FLTP vs ALFLTP-NLL": ["FLTP", "ALFLTP-NLL(f2=0.15)", "ALFLTP-NLL(f2=0.30)"],
    "FLTP vs ALFLTP-AU": ["FLTP", "ALFLTP-AU(f2=0.15)", "ALFLTP-AU(f2=0.30)"],
}


def experiment_doc(key: str, partition: str, cache: str, validation_cache: str, device: str, seed: int = 0) -> dict[str, Any]:
    """The full config document of one paper experiment."""
    if key not in PAPER_EXPERIMENTS:
        raise ValueError(f"unknown experiment {key!r}; choose one of {', '.join(PAPER_EXPERIMENTS)} or all")
    spec = PAPER_EXPERIMENTS[key]
    fl = {**PAPER_FL, **spec["fl"], "seed": seed, "device": device}
    fl["strategy_params"] = dict(fl.get("strategy_params", {}))
    return {
        "name": spec["name"],
        "baseline": spec.get("baseline", ""),
        "data": {"source": "argoverse", "partition": partition, "cache": cache, "validation_cache": validation_cache, "seed": seed},
        "model": {"preset": "hivt64", "dropout": 0.1},
        "fl": fl,
    }


def compute_estimate(config: Any, clients: list, measure_steps: int = 3) -> dict[str, float]:
    """Scene passes of the run and the time they would take at a measured training speed."""
    import torch
    from fltp.model import collate
    from fltp.model.hivt import HiVT
    from fltp.model.losses import hivt_loss

    fl = config.fl
    sizes = [c.num_scenes for c in clients]
    total = sum(sizes)
    if config.baseline == "centralised":
        per_round = total
    elif config.baseline == "local_only":
        per_round = sizes[0]
    else:
        per_round = int(fl.f1 * len(clients)) * (total / max(len(clients), 1))
    passes = per_round * fl.epochs * fl.rounds
    sample = next(c for c in clients if c.num_scenes).scenes()[: fl.batch_size]
    device = torch.device(fl.device)
    model = HiVT(config.hivt_config()).to(device).train()
    opt = torch.optim.AdamW(model.parameters(), lr=fl.lr)
    batch = collate(sample).to(device)
    times = []
    for _ in range(measure_steps + 1):
        t0 = time.perf_counter()
        opt.zero_grad()
        hivt_loss(model(batch), batch).total.backward()
        opt.step()
        if device.type == "cuda":
            torch.cuda.synchronize()
        times.append(time.perf_counter() - t0)
    speed = len(sample) / (sorted(times[1:])[len(times[1:]) // 2])
    return {"scene_passes": float(passes), "train_scenes_per_s": speed, "hours": passes / speed / 3600.0}


def run_paper(keys: list[str], out: Path, partition: str, cache: str, validation_cache: str, device: str,
              overrides: list[str], seed: int = 0, estimate_only: bool = False) -> list[Path]:
    from .experiment import apply_overrides, build_data, config_from_dict, run_experiment
    from .run_dir import is_run_dir

    run_dirs = []
    loaded: dict = {}  # data config -> (clients, validation): the experiments share their data
    for key in keys:
        config = config_from_dict(apply_overrides(experiment_doc(key, partition, cache, validation_cache, device, seed), overrides))
        if config.data not in loaded:
            loaded[config.data] = build_data(config.data)
        clients, validation = loaded[config.data]
        est = compute_estimate(config, list(clients))
        print(f"{config.name}: {len(clients)} clients, {est['scene_passes']:.3g} scene passes "
              f"({config.fl.rounds} rounds x E {config.fl.epochs}); at {est['train_scenes_per_s']:.1f} scenes/s "
              f"on {config.fl.device} about {est['hours']:.1f} h")
        run_dir = out / key
        run_dirs.append(run_dir)
        if estimate_only:
            continue
        run_experiment(config, run_dir, resume=is_run_dir(run_dir), clients=clients, validation=validation)
    return run_dirs
