"""Running a study: data first (one recording per (cell, seed), one partition per (cell,
seed)), then every run as an ordinary run directory, on a local pool or a Ray cluster.

The study folder::

    DIR/study.toml              the spec as given (a rerun with another spec is refused)
    DIR/study.json              the manifest: runs, their status and seconds, the pairing proof
    DIR/recordings/HASH/        the fleet every strategy of a (cell, seed) trains and validates on,
                                named by its [cosim] table: cells that differ elsewhere share it
    DIR/pretrain/seedS/         with [study.pretrain]: the centralised run on the pretraining
                                fleet whose model every label of seed S starts from
    DIR/runs/CELL/seedS/LABEL/  one run directory per run, plus study_run.json once finished

Running the same command again resumes: finished runs (``study_run.json``) are skipped, a
half-finished run resumes from its checkpoint, a missing recording is made. Every run uses
``[study] threads`` torch threads whatever the executor and its worker count, so how a study
is launched does not change its numbers.
"""

from __future__ import annotations

import json
import logging
import os
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from fltp.model import atomic_write_text
from fltp.model.locks import LOCK_FILE, exclusive_lock

from ..executors import LocalExecutor, RayExecutor, set_threads
from ..run_dir import config_changes, cpu_model, is_run_dir, package_versions, read_manifest
from ..tracking import TrackingConfig
from .spec import RunSpec, StudySpec, experiment_config

log = logging.getLogger(__name__)

STUDY_FORMAT = "fltp-study-v1"
SPEC_FILE = "study.toml"
MANIFEST_FILE = "study.json"
RUN_MARKER = "study_run.json"
RECORDING_MARKER = "study_recording.json"


# ----------------------------------------------------------------------------- tasks


@dataclass(frozen=True)
class RecordTask:
    """One (cell, seed) recording to make: its folder, its [cosim] table, its length."""

    key: str
    out: str
    cosim: Mapping[str, Any]
    duration: float


@dataclass(frozen=True)
class RunTask:
    """One run directory to run or resume, with the study's torch threads."""

    run_id: str
    run_dir: str
    doc: Mapping[str, Any]
    threads: int

    @property
    def data_dir(self) -> str | None:
        return self.doc.get("data", {}).get("dir")

    @property
    def init(self) -> str | None:
        return self.doc.get("fl", {}).get("init")


def record_task(task: RecordTask) -> dict[str, Any]:
    """Make one (cell, seed) recording (a worker's entry point)."""
    from fltp.cosim.dataset import recording_fingerprint
    from fltp.cosim.fleet import record_fleet

    from ..online import fleet_config

    out = Path(task.out)
    t0 = time.perf_counter()
    try:
        record_fleet(out, fleet_config(dict(task.cosim)), float(task.duration), progress=False)
    except Exception as exc:  # noqa: BLE001 - reported per recording, the study goes on
        return {"key": task.key, "status": "failed", "error": f"{type(exc).__name__}: {exc}"}
    info = {"fingerprint": recording_fingerprint(out), "seconds": time.perf_counter() - t0, "duration": task.duration}
    atomic_write_text(out / RECORDING_MARKER, json.dumps(info, indent=1))
    return {"key": task.key, "status": "done", **info}


def run_task(task: RunTask) -> dict[str, Any]:
    """Run (or resume) one run directory (a worker's entry point), with the study's torch
    threads; never raises."""
    from ..experiment import run_experiment
    from ..online import run_online
    from ..replay import run_replay

    out = Path(task.run_dir)
    set_threads(task.threads)
    t0 = time.perf_counter()
    try:
        config = experiment_config(task.doc)
        resume = is_run_dir(out)
        runner = {"sumo-online": run_online, "sumo-replay": run_replay}.get(config.data.source, run_experiment)
        runner(config, out, resume=resume)
    except Exception as exc:
        log.debug("run %s failed", task.run_id, exc_info=True)
        return {"run_id": task.run_id, "status": "failed", "error": f"{type(exc).__name__}: {exc}"}
    seconds = time.perf_counter() - t0
    data = read_manifest(out).get("data", {})
    info = {"run_id": task.run_id, "status": "done", "seconds": seconds, "resumed": resume,
            "data_fingerprint": data.get("fingerprint"), "validation_fingerprint": data.get("validation_fingerprint")}
    atomic_write_text(out / RUN_MARKER, json.dumps(info, indent=1))
    return info


# ----------------------------------------------------------------------------- the study


def read_json(path: Path) -> dict[str, Any] | None:
    """A study file's JSON, or None where it is missing or unreadable (not written yet)."""
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


class Study:
    """A study folder: what is done, what to do, the manifest."""

    def __init__(self, spec: StudySpec, spec_text: str, out: str | os.PathLike[str]) -> None:
        self.spec = spec
        self.spec_text = spec_text
        self.out = Path(out).resolve()
        self.runs: list[RunSpec] = spec.runs(str(self.out / "recordings"), str(self.out / "pretrain"))
        #: one centralised run per seed whose model every label of the seed starts from
        self.pretrain_runs: list[RunSpec] = spec.pretrain_runs(str(self.out / "recordings"))
        #: per seed, the validation scenes its pretraining fleet holds too (identical queues at signals)
        self._shared: dict[int, int] = {}
        self._disjoint_key: str | None = None  # what that count was made from (see disjoint_key)
        self._prior_wall = 0.0
        #: run id -> its study_run.json (None: not finished), read once; this process's own
        #: finished runs are added as they return, so the manifest after each run reads nothing
        self._markers: dict[str, dict[str, Any] | None] = {}
        #: the base's [tracking], every run's (named, tagged and nested by _tracked)
        self.tracking = TrackingConfig.from_dict(spec.base.get("tracking", {}))
        #: the study's MLflow run, where [tracking] mlflow is set (see open_tracking)
        self.tracking_parent: str | None = None

    def run_dir(self, run: RunSpec) -> Path:
        if run in self.pretrain_runs:
            return self.out / "pretrain" / f"seed{run.seed}"
        return self.out / "runs" / run.run_id

    def finished(self, run: RunSpec) -> dict[str, Any] | None:
        if run.run_id not in self._markers:
            marker = read_json(self.run_dir(run) / RUN_MARKER)
            self._markers[run.run_id] = marker if marker and marker.get("status") == "done" else None
        return self._markers[run.run_id]

    def check_folder(self) -> None:
        """A new or empty folder, or this same study; anything else is refused before a write."""
        if not self.out.exists():
            return
        if not self.out.is_dir():
            raise ValueError(f"{self.out}: is a file; choose a folder for --out")
        stored = self.out / SPEC_FILE
        if stored.is_file():
            from .spec import load_spec_text

            old = load_spec_text(stored.read_text(), str(stored))
            untracked = lambda spec: {k: v for k, v in spec.base.items() if k != "tracking"}  # noqa: E731
            changed = config_changes(untracked(old) | {"study": _study_doc(old)},
                                     untracked(self.spec) | {"study": _study_doc(self.spec)})
            if changed:
                raise ValueError(f"{self.out}: holds a study with another spec; changed: {'; '.join(changed)}. "
                                 "Resume it with its own spec, or choose another --out")
            return
        if any(p.name != LOCK_FILE for p in self.out.iterdir()):  # a lone lock: a study killed at its start
            raise ValueError(f"{self.out}: not empty and not a study folder; choose a new or empty folder for --out")

    def check_extras(self) -> None:
        """Refuse, before the study writes anything, a run whose optional parts are not installed."""
        from ..experiment import check_extras
        from ..tracking import check_tracking

        for run in [*self.pretrain_runs, *self.runs]:
            check_extras(experiment_config(run.doc))
        check_tracking(self.tracking)

    # --- data ---

    def recording_tasks(self) -> list[RecordTask]:
        tasks: dict[str, RecordTask] = {}
        for run in [*self.pretrain_runs, *self.runs]:
            if not run.recording or run.recording in tasks:
                continue
            if read_json(Path(run.recording) / RECORDING_MARKER):
                continue
            cosim = dict(run.doc.get("cosim", {}))
            duration = float(cosim.pop("duration", 300.0))  # fleet_config drops the online keys itself
            tasks[run.recording] = RecordTask(run.recording, run.recording, cosim, duration)
        return list(tasks.values())

    def make_partitions(self) -> None:
        """Argoverse cells: one partition manifest per (cell, seed) of the cache's scenes."""
        from fltp.fl.experiments.data import cache_index
        from fltp.fl.experiments.data.partition import make_partition, write_partition

        made: set[Path] = set()
        for i, run in enumerate(self.runs):
            data = run.doc.get("data", {})
            scheme = data.get("partition_scheme")
            if scheme is None:
                continue
            path = self.out / "partitions" / run.cell.slug / f"seed{run.seed}.json"
            if path not in made and not path.is_file():
                name, _, option = str(scheme).partition(":")
                records = cache_index(data["cache"])
                clients = int(data.get("clients", 100))
                cities = len({r.city for r in records})  # v1.1 has two, AV2 six
                proportional = name == "city" and option == "proportional"
                partition = make_partition(records, name, seed=run.seed, clients_per_city=max(1, clients // cities),  # type: ignore[arg-type]
                                           num_clients=clients, alpha=float(option or 0.5) if name == "dirichlet" else 0.5,
                                           proportional=proportional)
                path.parent.mkdir(parents=True, exist_ok=True)
                write_partition(path, partition)
            made.add(path)
            doc = {**run.doc, "data": {k: v for k, v in data.items() if k != "partition_scheme"} | {"partition": str(path)}}
            self.runs[i] = RunSpec(run.cell, run.seed, run.entry, doc, run.recording)

    # --- running ---

    def run_tasks(self, runs: Sequence[RunSpec] | None = None) -> list[RunTask]:
        return [RunTask(self._task_id(r), str(self.run_dir(r)), self._tracked(r), self.spec.threads)
                for r in (self.runs if runs is None else runs) if not self.finished(r)]

    def _tracked(self, run: RunSpec) -> dict[str, Any]:
        """The run's document with its [tracking] named, tagged and nested under the study's
        MLflow run (tracking is not part of a run's results, so a resume may change it)."""
        if not self.tracking.enabled:
            return dict(run.doc)
        table = {**run.doc.get("tracking", {}), "run_name": self._task_id(run), "parent": self.tracking_parent or "",
                 "tags": {"study": self.out.name, "cell": run.cell.name, "seed": str(run.seed), "label": run.entry.label}}
        return {**run.doc, "tracking": table}

    def open_tracking(self) -> None:
        """The study's own MLflow run, the parent of every run's (kept in the study folder, so
        a resumed study nests its new runs under the same one)."""
        if not self.tracking.mlflow:
            return
        from ..tracking import study_run

        self.tracking_parent = study_run(self.tracking, self.out, self.out.name, {"study": _study_doc(self.spec)})

    def _task_id(self, run: RunSpec) -> str:
        return os.path.relpath(self.run_dir(run), self.out) if run in self.pretrain_runs else run.run_id

    def check_pretraining_disjoint(self) -> None:
        """Refuse a pretraining fleet that shares scenes with a run's validation set (content
        hashes, not ids: two fleets name their scenes alike), beyond the identical queues at
        signals that two fleets of one scenario record (``SHARED_SCENE_TOLERANCE``); the
        counts go into the manifest."""
        from ...engine.clients import scene_digests, shared_scenes
        from ..experiment import build_data
        from ..replay import ReplayPool

        if not self.pretrain_runs:
            return
        self._disjoint_key = self.disjoint_key()
        previous = {r.get("seed"): r for r in (read_json(self.out / MANIFEST_FILE) or {}).get("pretrain", [])}
        if all(previous.get(r.seed, {}).get("disjoint_key") == self._disjoint_key for r in self.pretrain_runs):
            self._shared = {r.seed: previous[r.seed]["shared_validation_scenes"] for r in self.pretrain_runs}
            return  # checked on these very recordings before: a resume does not read them all again
        validation: dict[str, tuple[str, set[str]]] = {}  # data document -> (where, digests)
        for run in self.runs:
            data = run.doc.get("data", {})
            key = json.dumps(data, sort_keys=True, default=str)
            if key not in validation and data.get("source") != "sumo-online":
                config = experiment_config(run.doc)
                scenes = (ReplayPool.from_config(config).held_out_scenes(config.fl.rounds)  # every round's window
                          if config.data.source == "sumo-replay" else build_data(config.data)[1])
                validation[key] = (f"{data.get('dir') or data.get('source')} (cell {run.cell.name}, seed {run.seed})",
                                   scene_digests(scenes))
        for run in self.pretrain_runs:
            clients, _ = build_data(experiment_config(run.doc).data)
            pretraining = scene_digests(s for c in clients for s in c.scenes())  # type: ignore[union-attr]
            source = run.doc["data"].get("dir") or run.doc["data"].get("source")
            self._shared[run.seed] = sum(
                shared_scenes(pretraining, digests, f"[study.pretrain]: the pretraining fleet of seed {run.seed} "
                                                    f"({source}) against the validation egos of {where}")
                for where, digests in validation.values())

    def disjoint_key(self) -> str:
        """What the disjointness check read: every run's data table and recording fingerprint."""
        import hashlib

        parts = sorted({json.dumps([r.doc.get("data", {}), (read_json(Path(r.recording) / RECORDING_MARKER) or {})
                                    .get("fingerprint") if r.recording else None], sort_keys=True, default=str)
                        for r in [*self.pretrain_runs, *self.runs]})
        return hashlib.sha256("\n".join(parts).encode()).hexdigest()[:16]

    def execute(self, executor: LocalExecutor | RayExecutor, progress: bool = True) -> dict[str, Any]:
        """Make what is missing, then run what is not finished; the manifest after each."""
        from tqdm.auto import tqdm

        self.out.mkdir(parents=True, exist_ok=True)
        with exclusive_lock(self.out, what="study directory"):
            if not (self.out / SPEC_FILE).is_file():
                atomic_write_text(self.out / SPEC_FILE, self.spec_text)
            self.open_tracking()
            t0 = time.perf_counter()
            self._prior_wall = float((read_json(self.out / MANIFEST_FILE) or {}).get("wall_seconds", 0.0))
            failed: dict[str, str] = {}
            _run_phase(executor, record_task, self.recording_tasks(), "recording", "key", failed, progress)
            self.make_partitions()
            self.check_pretraining_disjoint()
            pretraining = [t for t in self.run_tasks(self.pretrain_runs) if t.data_dir not in failed]
            _run_phase(executor, run_task, pretraining, "pretraining", "run_id", failed, progress)
            unready = {str(self.run_dir(r)) for r in self.pretrain_runs if not read_json(self.run_dir(r) / RUN_MARKER)}
            pending = self.run_tasks()
            tasks = [t for t in pending if t.data_dir not in failed  # its recording failed
                     and t.init not in unready]  # or its pretraining did
            done = len(self.runs) - len(pending)
            with tqdm(total=len(self.runs), initial=done, desc="study runs", unit="run", disable=not progress) as bar:
                for result in executor.map(run_task, tasks):
                    if result["status"] == "done":
                        self._markers[result["run_id"]] = result  # what run_task wrote as study_run.json
                    else:
                        failed[result["run_id"]] = result["error"]
                        log.error("run %s failed: %s", result["run_id"], result["error"])
                    bar.update()
                    bar.set_postfix_str(result["run_id"][-40:])
                    self.write_manifest(time.perf_counter() - t0, failed)
            return self.write_manifest(time.perf_counter() - t0, failed)

    # --- the manifest ---

    def pairing(self) -> list[dict[str, Any]]:
        """Per (cell, seed): the recording and validation fingerprints of its runs, and
        whether every strategy saw the same data."""
        rows = []
        by_pair: dict[tuple[str, int], list[RunSpec]] = {}
        for run in self.runs:
            by_pair.setdefault(run.pair_key, []).append(run)
        for (cell, seed), runs in by_pair.items():
            markers = {r.entry.label: self.finished(r) for r in runs}
            rec = read_json(Path(runs[0].recording) / RECORDING_MARKER) if runs[0].recording else None
            vals = {m.get("validation_fingerprint") for m in markers.values() if m}
            trains = {m.get("data_fingerprint") for r in runs if r.entry.trains_federated and (m := markers[r.entry.label])}
            rows.append({
                "cell": cell, "seed": seed, "recording": runs[0].recording and os.path.relpath(runs[0].recording, self.out),
                "recording_fingerprint": rec.get("fingerprint") if rec else None,
                "validation_fingerprints": sorted(v for v in vals if v), "train_data_fingerprints": sorted(t for t in trains if t),
                "runs_finished": sum(1 for m in markers.values() if m), "runs": len(runs),
                "paired": len(vals) <= 1 and len(trains) <= 1,
            })
        return rows

    def write_manifest(self, seconds: float, failed: Mapping[str, str]) -> dict[str, Any]:
        previous = read_json(self.out / MANIFEST_FILE) or {}
        runs = []
        for run in self.runs:
            marker = self.finished(run)
            runs.append({"run_id": run.run_id, "cell": run.cell.name, "levels": dict(run.cell.levels), "seed": run.seed,
                         "label": run.entry.label, "status": "done" if marker else ("failed" if run.run_id in failed else "todo"),
                         "seconds": marker.get("seconds") if marker else None,
                         **({"error": failed[run.run_id]} if run.run_id in failed else {})})
        pairs = self.pairing()
        seeds_distinct = _seeds_distinct(pairs)
        manifest = {
            "format": STUDY_FORMAT,
            "created": previous.get("created") or datetime.now(timezone.utc).isoformat(timespec="seconds"),
            "updated": datetime.now(timezone.utc).isoformat(timespec="seconds"),
            "labels": self.spec.labels, "reference": self.spec.reference, "seeds": list(self.spec.seeds),
            "factors": {k: list(v) for k, v in self.spec.factors},
            "cells": [c.name for c in self.spec.cells()],
            "threads": self.spec.threads,
            "regime": "pretrained" if self.pretrain_runs else "from scratch",
            "pretrain": [self._pretrain_record(r) for r in self.pretrain_runs],
            "runs": runs,
            "pairing": {"paired": all(p["paired"] for p in pairs) and seeds_distinct, "seeds_distinct": seeds_distinct,
                        "pairs": pairs},
            "failed_recordings": {k: v for k, v in failed.items() if k not in {r.run_id for r in self.runs}},
            "wall_seconds": self._prior_wall + seconds,  # over every session that ran this study
            "session_seconds": seconds,
            "cpu": cpu_model(), "cpu_count": os.cpu_count(), "versions": package_versions(),
        }
        atomic_write_text(self.out / MANIFEST_FILE, json.dumps(manifest, indent=1, default=str))
        return manifest


    def _pretrain_record(self, run: RunSpec) -> dict[str, Any]:
        marker = read_json(self.run_dir(run) / RUN_MARKER)
        return {"seed": run.seed, "run_dir": os.path.relpath(self.run_dir(run), self.out),
                "recording": run.recording and os.path.relpath(run.recording, self.out),
                "status": "done" if marker else "todo", "seconds": marker.get("seconds") if marker else None,
                "shared_validation_scenes": self._shared.get(run.seed),
                "disjoint_key": self._disjoint_key if run.seed in self._shared else None,
                "data_fingerprint": marker.get("data_fingerprint") if marker else None}


def _run_phase(executor: LocalExecutor | RayExecutor, fn: Callable[[Any], dict[str, Any]],
               tasks: Sequence[RecordTask | RunTask], what: str, key: str, failed: dict[str, str], progress: bool) -> None:
    """Run the tasks of one phase under a progress bar; failures go into ``failed`` by ``key``."""
    from tqdm.auto import tqdm

    if not tasks:
        return
    with tqdm(total=len(tasks), desc=what, unit="task", disable=not progress) as bar:
        for result in executor.map(fn, tasks):
            if result["status"] != "done":
                failed[result[key]] = result["error"]
                log.error("%s %s failed: %s", what, result[key], result["error"])
            bar.update()


def _seeds_distinct(pairs: Iterable[Mapping[str, Any]]) -> bool:
    """Within a cell, different seeds recorded different fleets (or, without recordings,
    held out different validation scenes)."""
    by_cell: dict[str, list[str]] = {}
    for p in pairs:
        key = p["recording_fingerprint"] or (p["validation_fingerprints"] or [None])[0]
        if key:
            by_cell.setdefault(p["cell"], []).append(key)
    return all(len(set(fps)) == len(fps) for fps in by_cell.values())


def _study_doc(spec: StudySpec) -> dict[str, Any]:
    return {"labels": spec.labels, "seeds": list(spec.seeds), "factors": {k: list(v) for k, v in spec.factors},
            "strategies": [{"label": e.label, "fl": dict(e.fl), "baseline": e.baseline, "model": dict(e.model)}
                           for e in spec.strategies],
            "reference": spec.reference, "metric": spec.metric, "rounds": list(spec.rounds), "targets": dict(spec.targets),
            "threads": spec.threads, "pretrain": asdict(spec.pretrain) if spec.pretrain else None}
