"""``fltp demo --out DIR``: the main job end to end in minutes on a small CPU.

A fleet operator deploys a model trained on data collected beforehand, and federated rounds
adapt it as the fleet's traffic drifts. So the demo records two fleets of a shipped SUMO
scenario: a short pretraining fleet (another seed, departures of its own, no drift
schedule), on which a small
HiVT is trained centrally, and the drifting demo fleet, whose egos keep their own datasets.
From the pretrained model FLTP, ALFLTP-AU, ALFLTP-NLL, the local-only and the centralised
baselines adapt on the demo fleet with the recipe of :mod:`fltp.fl.experiments.recipe`; the pretrained
model itself (no adaptation) and the non-learned baselines (constant velocity, lane
following, nearest neighbour) are scored on the same held-out egos, and a report compares
them (curves with the reference lines, selection heatmaps, a table with each model's ratio to
constant velocity, a scene with its predicted modes, the fleet's data). ``--from-scratch``
trains every label from a fresh model instead, the paper's regime.
"""

from __future__ import annotations

import functools
import json
import logging
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from .recipe import ADAPTATION, ADAPTED_MODEL, CENTRALISED_MODEL, FAST_TRAINING, SMALL_MODEL
from .tracking import TrackingConfig, check_tracking

log = logging.getLogger(__name__)

#: sized for about 8 minutes on 2 CPU cores after set-up, two runs at a time (the README has the measurement)
DEMO_DEFAULTS: dict[str, Any] = {
    "scenario": "grid", "egos": 20, "duration": 300.0, "stride": 1.0, "rounds": 6, "seed": 0,
    "pretrain_duration": 600.0, "pretrain_rounds": 5,
}
#: the pretraining fleet's seed is the demo's plus this: a fleet disjoint from the demo's
PRETRAIN_SEED_OFFSET = 1000
#: two egos train per round for E = 4 epochs: with a budget of minutes, FedAvg progresses by
#: the local steps of a round, so few clients over many rounds learn more than many over few
DEMO_FL = {**FAST_TRAINING, "f1": 0.06, "f2": 0.15, "epochs": 4, "eval_every": 2}
#: from the pretrained model: E = 2 over a tenth of the egos a round at the recipe's adaptation
#: rates (as the selection study adapts), evaluated every other round
ADAPT_FL = {**DEMO_FL, **ADAPTATION, "f1": 0.1, "epochs": 2, "eval_every": 2}
DEMO_RUNS = (
    ("Constant velocity", {}, "constant_velocity"),
    ("Lane following", {}, "lane_following"),
    ("Nearest neighbour", {}, "nearest_neighbour"),
    ("Pretrained", {}, "pretrained"),
    ("Centralised", {"epochs": 1}, "centralised"),
    ("FLTP", {"strategy": "fltp"}, ""),
    ("ALFLTP-AU", {"strategy": "alfltp", "strategy_params": {"metric": "au"}}, ""),
    ("ALFLTP-NLL", {"strategy": "alfltp", "strategy_params": {"metric": "nll"}}, ""),
    ("Client 0 w/o FL", {"strategy": "fltp"}, "local_only"),
)


def default_workers(device: str = "cpu") -> int:
    """Two runs at once on a CPU with at least two cores: a small HiVT gains less from a
    second torch thread than from a second run in its own process; one on a GPU."""
    return 2 if device == "cpu" and (os.cpu_count() or 1) >= 2 else 1


@functools.lru_cache(maxsize=1)
def _recording(data_json: str) -> tuple[list, list]:
    """The recording's (clients, validation scenes), read once per process."""
    from .experiment import DataConfig, sumo_recording

    return sumo_recording(DataConfig(**json.loads(data_json)))


def _train(task: dict[str, Any]) -> dict[str, Any]:
    """Run or resume one demo run (a worker's entry point)."""
    from .experiment import config_from_dict, run_experiment

    clients, validation = _recording(task["data"])
    config = config_from_dict(task["doc"], where="demo")
    run_experiment(config, Path(task["run_dir"]), resume=task["resume"], clients=clients, validation=validation)
    return {"name": task["doc"]["name"]}


def run_demo(out: str | Path, scenario: str = "grid", egos: int = 20, duration: float = 300.0, rounds: int = 6,
             seed: int = 0, device: str = "cpu", stride: float = 1.0, progress: bool = True,
             workers: int | None = None, from_scratch: bool = False,
             pretrain_duration: float = DEMO_DEFAULTS["pretrain_duration"],
             pretrain_rounds: int = DEMO_DEFAULTS["pretrain_rounds"],
             tracking: Mapping[str, Any] | None = None) -> Path:
    """Record, pretrain (unless ``from_scratch``), adapt or train every label (``workers``
    runs at once, :func:`default_workers` if None), report; returns the report's path.
    Resumable: a finished recording or run is kept and skipped when run again. ``tracking``:
    a [tracking] table for every run (each named by its label, tagged ``demo``)."""
    from fltp.cosim.schema import OWN_TRAFFIC_ARGS, FleetConfig
    from tqdm.auto import tqdm

    from .baselines import FIXED_BASELINES
    from .executors import make_executor
    from .run_dir import is_run_dir
    from .run_report import write_report

    out = Path(out)
    check_tracking(TrackingConfig.from_dict(tracking or {}))  # before the first write
    workers = default_workers(device) if workers is None else max(1, workers)
    pretraining = FleetConfig(scenario=scenario, egos=egos, stride=stride, seed=seed + PRETRAIN_SEED_OFFSET,
                              schedule_strength=0.0, sumo_args=OWN_TRAFFIC_ARGS)
    fleets = [(out / "recording", FleetConfig(scenario=scenario, egos=egos, seed=seed, stride=stride), duration)]
    if not from_scratch:
        fleets.append((out / "pretrain-recording", pretraining, pretrain_duration))
    _record_all(fleets, workers, progress)
    recording = out / "recording"
    data = {"source": "sumo", "dir": str(recording), "seed": seed, "validation_fraction": 0.2, "min_scenes": 4}
    data_json = json.dumps(data, sort_keys=True)
    _, validation = _recording(data_json)  # read once per process, shared by its runs
    fl_base = DEMO_FL if from_scratch else ADAPT_FL
    init = "" if from_scratch else str(_pretrain(out, out / "pretrain-recording", pretrain_rounds, seed, device,
                                                 progress, validation))
    run_dirs: dict[str, Path] = {}  # label -> its run directory
    tasks = []
    for label, fl_table, baseline in DEMO_RUNS:
        if from_scratch and baseline == "pretrained":
            continue
        run_dir = out / "runs" / label.lower().replace(" ", "-").replace("/", "")
        doc = {
            "name": label, "baseline": baseline,
            "data": data,
            "model": dict(CENTRALISED_MODEL if baseline == "centralised" else SMALL_MODEL if from_scratch else ADAPTED_MODEL),
            "fl": {**fl_base, "rounds": rounds, **fl_table, "seed": seed, "device": device, "init": init,
                   "progress": progress and workers == 1},  # one bar per run only when they run in turn
        }
        if tracking:
            doc["tracking"] = {**tracking, "run_name": label, "tags": {"demo": out.name, "label": label}}
        done = is_run_dir(run_dir)
        run_dirs[label] = run_dir
        if not (done and baseline in FIXED_BASELINES):  # a fixed baseline is one evaluation, kept once made
            tasks.append({"doc": doc, "data": data_json, "run_dir": str(run_dir), "resume": done})
    tasks.sort(key=_expected_cost, reverse=True)  # longest first: two workers finish together
    executor = make_executor("local", max(1, min(workers, len(tasks))))
    with tqdm(total=len(tasks), desc="demo runs", unit="run", disable=not progress or workers == 1) as bar:
        for result in executor.map(_train, tasks):
            bar.update()
            bar.set_postfix_str(result["name"])
    extra = _scene_section(out, run_dirs["FLTP"], recording, validation, device)
    regime = "from scratch" if from_scratch else "from a model pretrained on a separate fleet"
    return write_report(list(run_dirs.values()), out, title=f"fltp demo: {scenario}, {egos} egos, {duration:g} s, {rounds} rounds, "
                        f"{regime}", extra_sections=extra)


def _expected_cost(task: Mapping[str, Any]) -> int:
    """A run's rank by cost: the centralised run trains on every ego, ALFLTP also queries
    its candidates, the local-only ego trains alone, a fixed predictor is one evaluation."""
    from .baselines import FIXED_BASELINES

    doc = task["doc"]
    if doc["baseline"] in FIXED_BASELINES:
        return 0
    if doc["baseline"] == "local_only":
        return 1
    return {"centralised": 4}.get(doc["baseline"], 3 if doc["fl"].get("strategy") == "alfltp" else 2)


def _record(task: tuple[Path, Any, float, bool]) -> dict[str, Any]:
    """Record one fleet (a worker's entry point: libsumo runs one simulation a process)."""
    from fltp.cosim.fleet import record_fleet

    out, fleet, duration, progress = task
    return {"recording": str(record_fleet(out, fleet, duration, progress=progress))}


def _record_all(fleets: list[tuple[Path, Any, float]], workers: int, progress: bool) -> None:
    """Record the demo's fleets, side by side where two workers may run (one bar per fleet
    only when they run in turn)."""
    from tqdm.auto import tqdm

    from .executors import make_executor

    parallel = min(workers, len(fleets))
    done = make_executor("local", parallel).map(_record, [(*f, progress and parallel == 1) for f in fleets])
    for _ in tqdm(done, total=len(fleets), desc="record fleets", unit="fleet", disable=not progress or parallel == 1):
        pass


def _pretrain(out: Path, recording: Path, rounds: int, seed: int, device: str, progress: bool,
              validation: list) -> Path:
    """The centralised model every label starts from, trained for ``rounds`` epochs on a fleet
    of its own that shares no more scenes with the validation egos than identical queues at
    signals (:data:`~fltp.fl.engine.clients.SHARED_SCENE_TOLERANCE`)."""
    from ..engine.clients import scene_digests, shared_scenes
    from .experiment import config_from_dict, run_experiment
    from .run_dir import is_run_dir

    data = {"source": "sumo", "dir": str(recording), "seed": seed, "validation_fraction": 0.0, "min_scenes": 1}
    clients, _ = _recording(json.dumps(data, sort_keys=True))
    shared_scenes(scene_digests(s for c in clients for s in c.scenes()), scene_digests(validation),
                  f"{recording} against the demo's validation egos")
    run_dir = out / "pretrain"
    doc = {"name": "Pretraining", "baseline": "centralised", "data": data, "model": dict(CENTRALISED_MODEL),
           "fl": {**FAST_TRAINING, "rounds": rounds, "epochs": 1, "eval_every": 0,
                  "seed": seed, "device": device, "progress": progress}}
    # a finished run resumes to nothing: it is read back
    run_experiment(config_from_dict(doc, where="demo"), run_dir, resume=is_run_dir(run_dir), clients=clients,
                   validation=[])
    return run_dir


def _scene_section(out: Path, run_dir: Path, recording: Path, validation: list, device: str) -> list[str]:
    """A validation scene with FLTP's predicted modes, and the fleet's data."""
    import torch
    from fltp.model import collate
    from fltp.model.plots import plot_scene

    from .evaluate import load_model

    plots = out / "plots"
    plots.mkdir(parents=True, exist_ok=True)
    section = ["## A scene and the fleet\n"]
    if validation:
        model = load_model(run_dir).to(device).eval()
        batch = collate(validation[:1]).to(device)
        with torch.no_grad():
            pred = model(batch)
        path = plots / "scene_prediction.png"
        plot_scene(batch, 0, pred, path, title=f"FLTP on {batch.scene_ids[0]}")
        section.append(f"![scene](plots/{path.name})\n")
    try:
        from fltp.cosim.plots import plot_fleet_map, plot_growth
    except ImportError:
        return section
    for name, fn in (("fleet_map.png", plot_fleet_map), ("dataset_growth.png", plot_growth)):
        fn(recording, plots / name)
        section.append(f"![{name[:-4]}](plots/{name})\n")
    return section
