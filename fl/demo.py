"""``fltp demo --out DIR``: the main job end to end in minutes on a small CPU.

A shipped SUMO scenario runs with an ego fleet that records per-ego datasets; then FLTP,
ALFLTP-AU, ALFLTP-NLL and the local-only baseline train a small HiVT on them with the
recipe of :mod:`fltp.fl.recipe`, the constant-velocity baseline is scored on the same
held-out egos, and a report compares them (curves with the constant-velocity line,
selection heatmaps, a table with each model's ratio to constant velocity, a scene with its
predicted modes, the fleet's data).
"""

from __future__ import annotations

import argparse
import logging
from pathlib import Path
from typing import Any

from .recipe import CENTRALISED_MODEL, FAST_TRAINING, SMALL_MODEL

log = logging.getLogger(__name__)

#: sized to finish in 7.5 to 10.5 minutes on 2 CPU cores after set-up (README: measured run times)
DEMO_DEFAULTS: dict[str, Any] = {
    "scenario": "grid", "egos": 20, "duration": 300.0, "stride": 1.0, "rounds": 6, "seed": 0,
}
#: two egos train per round for E = 4 epochs: with a budget of minutes, FedAvg progresses by
#: the local steps of a round, so few clients over many rounds learn more than many over few
DEMO_FL = {**FAST_TRAINING, "f1": 0.06, "f2": 0.15, "epochs": 4, "eval_every": 2}
DEMO_RUNS = (
    ("Constant velocity", {}, "constant_velocity"),
    ("Centralised", {"rounds": 6, "epochs": 1, "eval_every": 1}, "centralised"),
    ("FLTP", {"strategy": "fltp"}, ""),
    ("ALFLTP-AU", {"strategy": "alfltp", "strategy_params": {"metric": "au"}}, ""),
    ("ALFLTP-NLL", {"strategy": "alfltp", "strategy_params": {"metric": "nll"}}, ""),
    ("Client 0 w/o FL", {"strategy": "fltp"}, "local_only"),
)


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "demo", help="the main job: a SUMO fleet, four strategies, a report (minutes on a CPU)",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description=__doc__,
        epilog="examples:\n  fltp demo --out runs/demo\n  fltp demo --out runs/demo --scenario town --egos 16 --rounds 10",
    )
    p.add_argument("--out", required=True, help="folder for the recording, the runs and the report")
    p.add_argument("--scenario", default=DEMO_DEFAULTS["scenario"], help="shipped scenario (default grid)")
    p.add_argument("--egos", type=int, default=DEMO_DEFAULTS["egos"], help="egos driving at any time (default 20)")
    p.add_argument("--duration", type=float, default=DEMO_DEFAULTS["duration"], help="simulated seconds (default 300)")
    p.add_argument("--rounds", type=int, default=DEMO_DEFAULTS["rounds"], help="federated rounds (default 6)")
    p.add_argument("--seed", type=int, default=DEMO_DEFAULTS["seed"])
    p.add_argument("--device", default="cpu")
    p.set_defaults(func=_demo)


def run_demo(out: str | Path, scenario: str = "grid", egos: int = 20, duration: float = 300.0, rounds: int = 6,
             seed: int = 0, device: str = "cpu", stride: float = 1.0, progress: bool = True) -> Path:
    """Record, train every strategy, report; returns the report's path. Resumable: a
    finished recording or run is kept and skipped when run again."""
    from .experiment import DataConfig, config_from_dict, run_experiment, sumo_recording
    from .run_dir import is_run_dir
    from .report import write_report

    out = Path(out)
    from fltp.cosim.fleet import record_fleet
    from fltp.cosim.schema import FleetConfig

    recording = record_fleet(out / "recording", FleetConfig(scenario=scenario, egos=egos, seed=seed, stride=stride),
                             duration, progress=progress)
    data = {"source": "sumo", "dir": str(recording), "seed": seed, "validation_fraction": 0.2, "min_scenes": 4}
    clients, validation = sumo_recording(DataConfig(**data))  # read once, shared by every run
    run_dirs = []
    for label, fl_table, baseline in DEMO_RUNS:
        run_dir = out / "runs" / label.lower().replace(" ", "-").replace("/", "")
        doc = {
            "name": label, "baseline": baseline,
            "data": data,
            "model": dict(CENTRALISED_MODEL if baseline == "centralised" else SMALL_MODEL),
            "fl": {**DEMO_FL, "rounds": rounds, **fl_table, "seed": seed, "device": device, "progress": progress},
        }
        config = config_from_dict(doc, where="demo")
        done = is_run_dir(run_dir)
        run_dirs.append(run_dir)
        if done and baseline == "constant_velocity":
            continue  # nothing trained: its one row is final
        run_experiment(config, run_dir, resume=done, clients=clients, validation=validation)
    fltp_run = run_dirs[[label for label, _, _ in DEMO_RUNS].index("FLTP")]
    extra = _scene_section(out, fltp_run, recording, validation, device)
    return write_report(run_dirs, out, title=f"fltp demo: {scenario}, {egos} egos, {duration:g} s, {rounds} rounds",
                        extra_sections=extra)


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


def _demo(args: argparse.Namespace) -> int:
    from .config import resolve_device

    resolve_device(args.device)
    path = run_demo(args.out, args.scenario, args.egos, args.duration, args.rounds, args.seed, args.device,
                    progress=not getattr(args, "quiet", False))
    print(f"demo report: {path}")
    return 0
