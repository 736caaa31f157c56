"""What a study will cost before it runs (``fltp study --dry-run``): its runs, recordings and
pretraining runs, and a wall-time estimate from a short timed probe on this machine.

The probe simulates two minutes of the first recording's fleet in a temporary folder (SUMO's
seconds per simulated second, and the scenes an ego records per second in the second minute,
once the network has filled), and times training steps and a forward pass of the study's
model on those later scenes at its batch size with the study's threads.
A run's cost is then its scene-passes: FedAvg trains about f1 of the training scenes E
times a round, local-only one ego's, centralised all of them; evaluation and value queries
are forward passes. The estimate is a rate times a count, good to a factor of about 1.5:
fleets grow with traffic, and egos drive in and out.
"""

from __future__ import annotations

import math
import tempfile
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ...engine.config import FederatedConfig
from ..baselines import FIXED_BASELINES
from ..online import DEFAULT_ADVANCE, DEFAULT_WARMUP
from .spec import RunSpec, StudySpec, experiment_config

#: simulated seconds of the SUMO probe, and from when its scene rate is read
PROBE_SECONDS = 120.0
STEADY_FROM = 60.0
#: seconds of a scene window (20 + 30 steps at 10 Hz): an ego records nothing before it
WINDOW_SECONDS = 5.0
#: strategies whose candidates run a forward pass each round
QUERYING = ("alfltp", "alfltp-au", "alfltp-nll", "power_of_choice", "epistemic")


@dataclass(frozen=True)
class Probe:
    """Rates measured on this machine."""

    sim_wall_per_second: float  # wall seconds per simulated second, per ego driving at once
    scenes_per_ego_second: float  # scenes a driving ego records per simulated second at a 1 s stride
    turnover_per_second: float  # egos that drive in (beyond the first ones) per simulated second, per ego
    train_seconds_per_scene: float  # one training pass of one scene
    eval_seconds_per_scene: float  # one forward pass of one scene


def _fleet_egos(cosim: Mapping[str, Any]) -> float:
    return float(cosim.get("egos") or 10)


def probe(spec: StudySpec) -> Probe:
    """Time SUMO (if the study records fleets) and the study's model on this machine."""
    import torch
    from fltp.model import collate, synthetic_scenes
    from fltp.model.hivt import HiVT
    from fltp.model.losses import hivt_loss

    first = spec.runs("recordings")[0]
    sim = (0.0, 0.0, 0.0)
    scenes = []
    if first.recording:
        sim, scenes = _probe_sumo(first)
    config = experiment_config(first.doc)
    batch_size = config.fl.batch_size
    if len(scenes) < batch_size:
        scenes = synthetic_scenes(batch_size, seed=0)
    threads = torch.get_num_threads()
    torch.set_num_threads(spec.threads)
    try:
        model = HiVT(config.hivt_config())
        optimizer = torch.optim.AdamW(model.parameters(), lr=1e-4)
        batch = collate(scenes[:batch_size])
        steps = []
        for _ in range(3):  # the first step warms the allocator up
            t = time.perf_counter()
            terms = hivt_loss(model(batch), batch)
            optimizer.zero_grad()
            terms.total.backward()
            optimizer.step()
            steps.append(time.perf_counter() - t)
        model.eval()
        with torch.no_grad():
            t = time.perf_counter()
            model(batch)
            forward = time.perf_counter() - t
    finally:
        torch.set_num_threads(threads)
    return Probe(*sim, min(steps[1:]) / batch_size, forward / batch_size)


def _probe_sumo(run: RunSpec) -> tuple[tuple[float, float, float], list]:
    from fltp.cosim.dataset import open_recording
    from fltp.cosim.fleet import record_fleet

    from ..online import fleet_config

    cosim = {k: v for k, v in run.doc["cosim"].items() if k != "duration"}
    egos = _fleet_egos(cosim)
    with tempfile.TemporaryDirectory(prefix="fltp-probe-") as tmp:
        t = time.perf_counter()
        record_fleet(Path(tmp) / "probe", fleet_config(dict(cosim)), PROBE_SECONDS, progress=False)
        wall = time.perf_counter() - t
        datasets = open_recording(Path(tmp) / "probe")
        scenes = [s for ds in datasets.values() for s in ds.scenes() if s.timestamp >= STEADY_FROM]
        recording_egos = len(datasets)
    # scenes per ego-second at a stride of 1 s, so fleets of other strides scale from it
    per_second = len(scenes) * float(cosim.get("stride", 1.0)) / (egos * (PROBE_SECONDS - WINDOW_SECONDS - STEADY_FROM))
    turnover = max(0.0, recording_egos - egos) / PROBE_SECONDS / egos
    return (wall / PROBE_SECONDS / egos, per_second, turnover), scenes


def _simulated_seconds(doc: Mapping[str, Any]) -> float:
    """The seconds a run's fleet simulates: a live fleet's warm-up and every round's advance,
    else its recording's duration."""
    cosim = doc.get("cosim", {})
    if doc.get("data", {}).get("source") == "sumo-online":
        rounds = int(doc.get("fl", {}).get("rounds", FederatedConfig.rounds))
        return float(cosim.get("warmup", DEFAULT_WARMUP)) + float(cosim.get("advance", DEFAULT_ADVANCE)) * rounds
    return float(cosim.get("duration", 300.0))


def _data_sizes(run: RunSpec, rates: Probe) -> tuple[float, float, float]:
    """(training scenes, validation scenes, training clients) the run's data will hold."""
    doc = run.doc
    data = doc.get("data", {})
    if data.get("source") == "synthetic":
        clients = float(data.get("clients", 8))
        per = (float(data.get("scenes_min", 8)) + float(data.get("scenes_max", 40))) / 2
        return clients * per, float(data.get("validation_scenes", 32)), clients
    cosim = doc.get("cosim", {})
    egos = _fleet_egos(cosim)
    duration = _simulated_seconds(doc)
    scenes = rates.scenes_per_ego_second / float(cosim.get("stride", 1.0)) * egos * max(0.0, duration - WINDOW_SECONDS)
    fraction = float(data.get("validation_fraction", 0.2))
    clients = max(1.0, egos * (1 + rates.turnover_per_second * duration) * (1 - fraction))
    return scenes * (1 - fraction), scenes * fraction, clients


def run_seconds(run: RunSpec, rates: Probe) -> float:
    """The estimated seconds of one run at the probe's rates."""
    config = experiment_config(run.doc)
    fl = config.fl
    train, val, clients = _data_sizes(run, rates)
    evals = (fl.rounds // fl.eval_every + 2) if fl.eval_every else 0
    forward = evals * val * rates.eval_seconds_per_scene
    baseline = config.baseline
    if baseline in FIXED_BASELINES:
        return val * rates.eval_seconds_per_scene
    if baseline == "centralised":
        passes = fl.rounds * fl.epochs * train
    elif baseline == "local_only":
        passes = fl.rounds * fl.epochs * train / clients
    else:
        per_round = max(1, math.floor(fl.f1 * clients)) * train / clients
        passes = fl.rounds * fl.epochs * per_round
        if fl.strategy in QUERYING:
            forward += (fl.rounds - 1) * max(1, math.floor(fl.f2 * clients)) * train / clients * rates.eval_seconds_per_scene
    return passes * rates.train_seconds_per_scene + forward


def estimate(spec: StudySpec, workers: int, rates: Probe) -> dict[str, Any]:
    """Counts and estimated wall seconds per phase, with ``workers`` runs at once."""
    runs = spec.runs("recordings")
    pretraining = spec.pretrain_runs("recordings")
    recordings: dict[str, float] = {}
    online = [r for r in runs if r.doc.get("data", {}).get("source") == "sumo-online"]
    for run in [*pretraining, *runs]:  # a recording once per fleet; a live fleet simulates inside its run
        key = run.run_id if run in online else run.recording
        if key and key not in recordings:
            recordings[key] = _simulated_seconds(run.doc) * _fleet_egos(run.doc["cosim"]) * rates.sim_wall_per_second
    phases = {
        "recordings": sum(recordings.values()),
        "pretraining": sum(run_seconds(r, rates) for r in pretraining),
        "runs": sum(run_seconds(r, rates) for r in runs),
    }
    return {
        "runs": len(runs), "recordings": len(recordings) - len(online), "pretraining_runs": len(pretraining),
        "labels": len(spec.strategies), "cells": len(spec.cells()), "seeds": len(spec.seeds), "workers": workers,
        "threads": spec.threads, "seconds": {k: v / workers for k, v in phases.items()},
        "total_seconds": sum(phases.values()) / workers, "probe": rates,
    }


def describe(plan: Mapping[str, Any]) -> Sequence[str]:
    """The dry run's printed lines."""
    rates: Probe = plan["probe"]
    mins = {k: v / 60 for k, v in plan["seconds"].items()}
    return [
        f"{plan['runs']} runs ({plan['labels']} labels x {plan['cells']} cells x {plan['seeds']} seeds), "
        f"{plan['recordings']} recordings, {plan['pretraining_runs']} pretraining runs; "
        f"{plan['workers']} at once, {plan['threads']} torch thread(s) each",
        f"probe: a training pass {rates.train_seconds_per_scene * 1e3:.1f} ms a scene, a forward pass "
        f"{rates.eval_seconds_per_scene * 1e3:.1f} ms"
        + (f", SUMO {rates.sim_wall_per_second * 1e3:.1f} ms a simulated second per ego, "
           f"{rates.scenes_per_ego_second:.2f} scenes per ego-second at a 1 s stride" if rates.sim_wall_per_second else ""),
        f"estimated wall time: {sum(mins.values()):.0f} min (recordings {mins['recordings']:.0f}, pretraining "
        f"{mins['pretraining']:.0f}, runs {mins['runs']:.0f}); nothing was written",
    ]
