"""``fltp simulate SCENARIO --egos N --duration T --out DIR``: record per-ego datasets offline."""

from __future__ import annotations

import argparse
import logging
from pathlib import Path

from fltp.model.locks import LOCK_FILE, claimed_folder

from .schema import TARGET_POLICIES, FleetConfig, TargetConfig

log = logging.getLogger(__name__)


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "simulate",
        help="run a SUMO scenario with an ego fleet and write one dataset per ego",
        description="Run a SUMO scenario; every equipped vehicle records the agents around it into\n"
        "its own dataset (scene shards + raw tracks) under --out.\n\n"
        "--egos N keeps N equipped vehicles driving at once: when one leaves the network\n"
        "another takes its place, so a run records many more than N egos (the summary\n"
        "counts those that saw no scene). SUMO's messages go to OUT/sumo.log, and the\n"
        "outputs the scenario's .sumocfg asks for are written into OUT.",
        epilog="examples:\n  fltp simulate grid --egos 20 --duration 300 --out runs/grid\n"
        "  fltp simulate my.sumocfg --penetration 0.1 --duration 600 --out runs/mine",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("scenario", help="shipped scenario name (see 'fltp scenarios list'), folder, scenario.toml or .sumocfg")
    size = p.add_mutually_exclusive_group(required=True)
    size.add_argument("--egos", type=int, help="equipped vehicles driving at once, replaced as they leave")
    size.add_argument("--penetration", type=float, help="share of departing vehicles that are equipped (0-1]")
    p.add_argument("--duration", type=float, required=True, help="simulated seconds")
    p.add_argument("--out", required=True, help="recording folder (one sub-folder per ego)")
    p.add_argument("--seed", type=int, default=0, help="SUMO and fleet seed (default 0)")
    p.add_argument("--radius", type=float, default=50.0, help="sensing radius in m (default 50)")
    p.add_argument("--stride", type=float, default=1.0, help="seconds between window starts (default 1)")
    p.add_argument("--noise", type=float, default=0.0, help="position noise std of other agents in m (default 0)")
    p.add_argument("--miss-rate", type=float, default=0.0, help="probability of missing an agent at a step (default 0)")
    p.add_argument("--target", choices=TARGET_POLICIES, default="interesting", help="target agent policy")
    p.add_argument("--no-persons", action="store_true", help="do not record pedestrians")
    p.add_argument("--no-schedule", action="store_true", help="ignore the scenario's drift schedule")
    p.add_argument("--schedule-strength", type=float, default=1.0, metavar="S",
                   help="scale the schedule's changes: 1 as written (default), 0.5 halfway, 0 none")
    p.add_argument("--workers", type=int, default=0, help="scene extraction processes (default 0: in process)")
    p.add_argument("--flush-every", type=float, default=60.0, help="simulated seconds between writes (default 60)")
    p.add_argument("--quiet", dest="simulate_quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=_simulate)


def _check_empty(out: Path) -> None:
    from .schema import CosimError

    if out.exists() and (not out.is_dir() or any(p.name != LOCK_FILE for p in out.iterdir())):
        raise CosimError(f"{out}: exists and is not an empty folder; a recording needs a new or empty "
                         "--out (choose another, or delete this one to record it again)")


def _simulate(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from .driver import SUMO_LOG
    from .fleet import Fleet
    from .schema import STEP_LENGTH, CosimError

    if args.duration <= 0:
        raise CosimError(f"option '--duration' = {args.duration!r}: must be a positive number of seconds")
    if args.flush_every <= 0:
        raise CosimError(f"option '--flush-every' = {args.flush_every!r}: must be > 0 s")
    config = FleetConfig(
        scenario=args.scenario,
        egos=args.egos,
        penetration=args.penetration,
        seed=args.seed,
        radius=args.radius,
        stride=args.stride,
        persons=not args.no_persons,
        position_noise=args.noise,
        miss_rate=args.miss_rate,
        target=TargetConfig(policy=args.target),
        workers=args.workers,
        schedule=not args.no_schedule,
        schedule_strength=args.schedule_strength,
    )
    quiet = bool(getattr(args, "quiet", False) or args.simulate_quiet)
    out = Path(args.out)
    with claimed_folder(out, "recording folder", lambda: _check_empty(out)):  # a second simulate into OUT fails at once
        with Fleet(config, out=args.out) as fleet:
            total = int(round(args.duration / STEP_LENGTH))
            with tqdm(total=total, unit="step", disable=quiet, desc=f"simulate {fleet.scenario.name}") as bar:
                fleet.run(args.duration, chunk=args.flush_every, progress=bar.update)
    s = fleet.summary()
    print(
        f"{fleet.scenario.name}: {s['simulated_s']:g} s simulated (from {s['begin_s']:g} s), "
        f"{s['vehicles_drove']} vehicles drove, {s['road_users_recorded']} road users recorded; "
        f"{s['egos']} egos, {s['egos_with_scenes']} with scenes ({s['egos_without_scenes']} without), "
        f"{s['scenes']} scenes; {s['track_splits']} tracks split at jumps, {s['teleports']} teleports; "
        f"{s['sumo_warnings']} SUMO warnings in {Path(args.out) / SUMO_LOG}; written to {args.out}"
    )
    return 0
