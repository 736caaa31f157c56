"""``fltp demo --out DIR``: the main job end to end in minutes on a small CPU.

A shipped SUMO scenario runs with a small ego fleet that records per-ego datasets; then
FLTP, ALFLTP-AU, ALFLTP-NLL and the local-only baseline train a small HiVT on them for a
few rounds, and a report compares them (curves, selection heatmaps, table, a scene with
its predicted modes, the fleet's data).
"""

from __future__ import annotations

import argparse
import logging
from pathlib import Path
from typing import Any

log = logging.getLogger(__name__)

#: the small defaults: a few minutes on 2 CPU cores
DEMO_DEFAULTS: dict[str, Any] = {
    "scenario": "grid", "egos": 10, "duration": 150.0, "stride": 2.0, "rounds": 20, "seed": 0,
}
DEMO_MODEL = {"embed_dim": 32, "num_heads": 4, "num_temporal_layers": 2, "num_global_layers": 1, "dropout": 0.1}
#: a higher learning rate than the paper's 5e-4, so that a small HiVT learns within minutes
DEMO_FL = {"f1": 0.5, "f2": 0.8, "epochs": 4, "batch_size": 16, "lr": 4e-3, "eval_every": 2}
DEMO_RUNS = (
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
    p.add_argument("--egos", type=int, default=DEMO_DEFAULTS["egos"], help="equipped vehicles (default 10)")
    p.add_argument("--duration", type=float, default=DEMO_DEFAULTS["duration"], help="simulated seconds (default 150)")
    p.add_argument("--rounds", type=int, default=DEMO_DEFAULTS["rounds"], help="federated rounds (default 20)")
    p.add_argument("--seed", type=int, default=DEMO_DEFAULTS["seed"])
    p.add_argument("--device", default="cpu")
    p.set_defaults(func=_demo)


def run_demo(out: str | Path, scenario: str = "grid", egos: int = 10, duration: float = 150.0, rounds: int = 20,
             seed: int = 0, device: str = "cpu", stride: float = 2.0, progress: bool = True) -> Path:
    """Record, train every strategy, report; returns the report's path. Resumable: a
    finished recording or run is kept and skipped when run again."""
    from tqdm.auto import tqdm

    from fltp.cosim.fleet import Fleet
    from fltp.cosim.schema import FleetConfig

    from .experiment import DataConfig, config_from_dict, run_experiment, sumo_recording
    from .run_dir import is_run_dir
    from .report import write_report

    out = Path(out)
    recording = out / "recording"
    if not (recording / "fleet.json").exists():
        cfg = FleetConfig(scenario=scenario, egos=egos, seed=seed, stride=stride)
        with Fleet(cfg, out=recording) as fleet:
            with tqdm(total=int(duration * 10), unit="step", desc=f"simulate {scenario}", disable=not progress) as bar:
                fleet.run(duration, progress=bar.update)
    data = {"source": "sumo", "dir": str(recording), "seed": seed, "validation_fraction": 0.2, "min_scenes": 4}
    clients, validation = sumo_recording(DataConfig(**data))  # read once, shared by every run
    run_dirs = []
    for label, fl_table, baseline in DEMO_RUNS:
        run_dir = out / "runs" / label.lower().replace(" ", "-").replace("/", "")
        doc = {
            "name": label, "baseline": baseline,
            "data": data,
            "model": dict(DEMO_MODEL),
            "fl": {**DEMO_FL, **fl_table, "rounds": rounds, "seed": seed, "device": device, "progress": progress},
        }
        config = config_from_dict(doc, where="demo")
        done = is_run_dir(run_dir)
        run_experiment(config, run_dir, resume=done, clients=clients, validation=validation)
        run_dirs.append(run_dir)
    extra = _scene_section(out, run_dirs[0], recording, validation, device)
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
