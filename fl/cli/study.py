"""``fltp study SPEC --out DIR``: run a study (or resume it) and write its report."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from ..experiments.study.spec import copy_document, parse_spec, read_spec_document
from ..experiments.tracking import add_tracking_args, tracking_table

#: what --quick keeps of a spec: a smoke test of every label in minutes
QUICK = {"seeds": 2, "levels": 1, "rounds": 2, "duration": 120.0}


def quick_document(doc: Mapping[str, Any]) -> dict[str, Any]:
    """The spec cut down by --quick: two seeds, each factor's first level, two rounds,
    recordings of at most two minutes."""
    out = copy_document(doc)
    study = out.setdefault("study", {})
    seeds = study.get("seeds", 5)
    study["seeds"] = list(seeds)[: QUICK["seeds"]] if isinstance(seeds, list) else min(int(seeds), QUICK["seeds"])
    study["factors"] = {k: list(v)[: QUICK["levels"]] for k, v in dict(study.get("factors", {})).items()}
    fl = out.setdefault("fl", {})
    fl["rounds"] = min(int(fl.get("rounds", 250)), QUICK["rounds"])
    if "cosim" in out and "duration" in out["cosim"]:
        out["cosim"]["duration"] = min(float(out["cosim"]["duration"]), QUICK["duration"])
    return out


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "study", help="compare strategies over seeds and fleet factors, with intervals and paired tests",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Run every (cell, seed, strategy) of a study spec as a run directory under DIR/runs, with one "
        "recording per (cell, seed) shared by its strategies, then write DIR/study.md (results, paired differences, "
        "claims), runs.csv, summary.csv, paired.csv and plots. The same command again resumes a killed study.",
        epilog="examples:\n  fltp study examples/study_quick.toml --out runs/study-quick --workers 2\n"
        "  fltp study examples/study_selection.toml --out runs/study --executor ray\n"
        "  fltp study my.toml --out runs/smoke --quick\n"
        "  fltp study examples/study_selection.toml --out runs/study --workers 2 --dry-run",
    )
    p.add_argument("spec", help="study spec (TOML: the base experiment plus [study])")
    p.add_argument("--out", required=True, help="study folder (new, empty, or this study's to resume)")
    p.add_argument("--workers", type=int, default=1, help="runs at once (local executor; default 1)")
    p.add_argument("--threads", type=int,
                   help="torch threads per run: sets [study] threads (default 1), which a resume cannot change")
    p.add_argument("--executor", choices=("local", "ray"), default="local",
                   help="local processes, or Ray tasks (RAY_ADDRESS for a cluster; the folder must be shared)")
    p.add_argument("--quick", action="store_true",
                   help="a smoke test: 2 seeds, each factor's first level, 2 rounds, recordings of <= 120 s")
    add_tracking_args(p)
    p.add_argument("--report-only", action="store_true", help="write the report of the finished runs, run nothing")
    p.add_argument("--dry-run", action="store_true",
                   help="print the runs, recordings and an estimated wall time (from a short timed probe); write nothing")
    p.set_defaults(func=_study)


def _study(args: argparse.Namespace) -> int:
    import tomli_w

    from ..experiments.executors import make_executor
    from ..experiments.study.report import write_study_report
    from ..experiments.study.runner import SPEC_FILE, Study

    path = Path(args.spec)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such study spec")
    if args.workers < 1:
        raise ValueError(f"--workers {args.workers}: at least 1")
    doc = read_spec_document(path.read_text(), str(path))
    if args.quick:
        doc = quick_document(doc)
    if args.threads is not None:
        doc.setdefault("study", {})["threads"] = args.threads
    if tracked := tracking_table(args):
        doc["tracking"] = {**doc.get("tracking", {}), **tracked}
    spec = parse_spec(doc, str(path))
    if args.dry_run:
        from ..experiments.study.estimate import describe, estimate, probe

        print("\n".join(describe(estimate(spec, args.workers, probe(spec)))))
        return 0
    study = Study(spec, tomli_w.dumps(doc), args.out)
    if args.report_only:
        if not (study.out / SPEC_FILE).is_file():
            raise ValueError(f"{study.out}: no study here to report on (no {SPEC_FILE})")
    else:
        study.check_folder()
        study.check_extras()
        manifest = study.execute(make_executor(args.executor, args.workers, spec.threads),
                                 progress=not getattr(args, "quiet", False))
        failed = [r for r in manifest["runs"] if r["status"] != "done"]
        if failed:
            print(f"fltp study: {len(failed)} run(s) did not finish (see {study.out / 'study.md'}); "
                  "run the same command again to retry them", file=sys.stderr)
    report = write_study_report(study)
    print(f"study report: {report}")
    return 0
