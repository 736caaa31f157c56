"""The scene cache every dataset reader fills: shards of scenes and a manifest, made in parallel.

A reader (:mod:`.argoverse` for v1.1, :mod:`.av2` for Argoverse 2) supplies the list of
input files and a picklable *builder*, a callable that turns one file into a
:class:`~fltp.model.Scene` or raises :class:`SourceDataError` (or ``FileNotFoundError``)
naming the file, the field and the fix. :func:`prepare_shards` then does the rest the same
way for both: the files are cut into shards of at most ``shard_size`` in a fixed order, a
pool of processes builds them (the builder is handed to each worker once, at its start),
and ``manifest.json`` lists the finished shards with their scene ids and cities and the
files skipped. The manifest is rewritten atomically after each shard, so an interrupted run
resumes where it stopped; a plan digest of the files and settings keeps a cache from being
resumed with other ones.
"""

from __future__ import annotations

import hashlib
import json
import logging
import multiprocessing as mp
import os
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Final, Literal

from fltp.model import FltpError, Scene, atomic_write_text, load_scenes, save_scenes

log = logging.getLogger(__name__)

CACHE_FORMAT: Final = "fltp-argoverse-cache-v1"  # the name predates AV2; both sources write it
MANIFEST_NAME: Final = "manifest.json"
DEFAULT_SHARD_SIZE: Final = 1000  # ~60 MB files; small enough that a split makes many shards for the pool
OnError = Literal["raise", "skip"]
SceneBuilder = Callable[[str], Scene]


class SourceDataError(FltpError, ValueError):
    """An input file cannot become a scene; the message names the file, the field and the fix."""


@dataclass
class PrepareReport:
    """What a prepare did: scenes written, files skipped (file -> reason), time."""

    cache_dir: Path
    split: str
    scenes: int = 0  # in the cache
    scenes_made: int = 0  # by this run (not in reused shards)
    skipped: dict[str, str] = field(default_factory=dict)
    shards_done: int = 0
    shards_total: int = 0
    shards_reused: int = 0
    seconds: float = 0.0  # all of it, map loading included
    map_load_s: float = 0.0
    workers: int = 1

    @property
    def scenes_per_s(self) -> float:
        """Scenes made per second once the maps are loaded (reused shards not counted)."""
        busy = self.seconds - self.map_load_s
        return self.scenes_made / busy if busy > 0 else 0.0


def _make_shard(task: tuple[str, list[str], str], build: SceneBuilder, tick: Callable[[], None]) -> dict[str, Any]:
    """Build one shard's scenes and write it; returns its manifest entry.

    A bad file never costs the shard's good ones: they are written either way, and the bad
    file is listed under ``skipped`` (skip mode) or ``failed`` (raise mode: the prepare then
    stops naming it, and redoes only this shard once it is fixed)."""
    shard_path, files, on_error = task
    scenes, bad = [], {}
    for f in files:
        try:
            scenes.append(build(f))
        except (SourceDataError, FileNotFoundError) as exc:
            bad[Path(f).name] = str(exc)
            if on_error == "skip":
                log.warning("skipped %s", exc)
        tick()
    if scenes:
        save_scenes(shard_path, scenes)
    entry: dict[str, Any] = {
        "file": Path(shard_path).name if scenes else None,
        "scenes": [[s.scene_id, s.source] for s in scenes],
        "skipped": bad if on_error == "skip" else {},
    }
    if on_error == "raise" and bad:
        entry["failed"] = bad
    return entry


# per-process state of the pool's workers: the builder, and the shared count of files done
_WORKER: dict[str, Any] = {}


def _init_worker(build: SceneBuilder, counter: Any) -> None:
    import torch

    torch.set_num_threads(1)  # one process per core
    _WORKER["build"], _WORKER["counter"] = build, counter


def _worker_shard(task: tuple[str, list[str], str]) -> dict[str, Any]:
    counter = _WORKER["counter"]

    def tick() -> None:
        with counter.get_lock():
            counter.value += 1

    return _make_shard(task, _WORKER["build"], tick)


def plan_digest(files: Sequence[Path], settings: str) -> str:
    """What a cache was made from: the settings string and the files' names, in order."""
    h = hashlib.sha256(settings.encode())
    for f in files:
        h.update(f.name.encode() + b"\0")
    return h.hexdigest()[:16]


def read_format_json(path: Path, fmt: str, missing: str, redo: str) -> dict[str, Any]:
    """A JSON document whose ``format`` field must be ``fmt``; errors name the file and say
    what to do (``missing``: the file is absent, ``redo``: it is unreadable or of another format)."""
    if not path.is_file():
        raise FileNotFoundError(f"{path}: {missing}")
    try:
        doc = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path}: not valid JSON ({exc}); {redo}") from exc
    if doc.get("format") != fmt:
        raise ValueError(f"{path}: field 'format' is {doc.get('format')!r}, expected {fmt!r}; {redo}")
    return doc


def read_cache_manifest(cache_dir: str | Path) -> dict[str, Any]:
    """The cache's manifest (finished shards, their scenes, the skipped files)."""
    return read_format_json(
        Path(cache_dir) / MANIFEST_NAME, CACHE_FORMAT,
        missing=f"no scene cache here; run 'fltp argoverse prepare ROOT --out {Path(cache_dir)}' "
        "(or 'fltp av2 prepare') first",
        redo="delete the cache folder and prepare it again",
    )


def write_cache_manifest(cache_dir: Path, manifest: Mapping[str, Any]) -> None:
    """Write the cache manifest atomically (compact: it lists every scene)."""
    atomic_write_text(cache_dir / MANIFEST_NAME, json.dumps(manifest, sort_keys=True, separators=(",", ":")))


def prepare_shards(
    files: Sequence[Path],
    split: str,
    cache_dir: str | Path,
    builder: Callable[[], SceneBuilder],
    settings: str,
    error: type[SourceDataError],
    workers: int | None = None,
    shard_size: int = DEFAULT_SHARD_SIZE,
    on_error: OnError = "raise",
    progress: bool = True,
    on_shard: Callable[[str], None] | None = None,
    label: str = "argoverse",
) -> PrepareReport:
    """Build ``files`` into scene shards under ``cache_dir`` (resumes a finished part).

    Parameters
    ----------
    builder : makes the scene builder; called (and timed as ``map_load_s``) only when some
        shard is left to build.
    settings : what else the scenes depend on (split, radius, ...), for the plan digest.
    error : the reader's error type, raised for the first bad file in raise mode.
    workers : processes (default: all cores); 1 runs in this process.
    on_error : "raise" stops at the first bad file; "skip" logs it, counts it in the report
        and the manifest, and goes on.
    on_shard : called with each finished shard's name after the manifest is written.
    label : the progress bar's name for the source.
    """
    if on_error not in ("raise", "skip"):
        raise ValueError(f"on_error must be 'raise' or 'skip', got {on_error!r}")
    if shard_size < 1:
        raise ValueError(f"shard_size must be >= 1, got {shard_size}")
    t0 = time.perf_counter()
    cache_dir = Path(cache_dir)
    digest = plan_digest(files, settings)
    shards = [files[i : i + shard_size] for i in range(0, len(files), shard_size)]
    names = [f"{split}-{k:05d}.npz" for k in range(len(shards))]

    manifest: dict[str, Any] = {"format": CACHE_FORMAT, "split": split, "plan": digest, "shard_size": shard_size,
                                "files": len(files), "shards_expected": len(shards), "shards": {}}
    if (cache_dir / MANIFEST_NAME).exists():
        old = read_cache_manifest(cache_dir)
        if old.get("plan") != digest:
            raise ValueError(
                f"{cache_dir / MANIFEST_NAME}: this cache was prepared from other files or settings "
                f"(split {old.get('split')!r}, {old.get('files')} files); use a new --out folder or delete this one"
            )
        manifest["shards"] = {k: _reusable(v, on_error) for k, v in old["shards"].items()
                              if (v["file"] is None or (cache_dir / v["file"]).is_file())
                              and not (v.get("failed") and on_error == "raise")}
    todo = [(str(cache_dir / n), [str(f) for f in fs], on_error)
            for n, fs in zip(names, shards) if n not in manifest["shards"]]
    report = PrepareReport(cache_dir, split, shards_total=len(shards), shards_reused=len(shards) - len(todo))
    cache_dir.mkdir(parents=True, exist_ok=True)

    workers = max(1, min(workers or os.cpu_count() or 1, len(todo) or 1))
    report.workers = workers
    done_files = sum(len(s) for n, s in zip(names, shards) if n in manifest["shards"])
    bar = _progress(len(files), done_files, f"{label} {split}", progress)

    def finish(name: str, entry: dict[str, Any]) -> None:
        manifest["shards"][name] = entry
        report.scenes_made += len(entry["scenes"])
        write_cache_manifest(cache_dir, manifest)
        if on_shard is not None:
            on_shard(name)

    build: SceneBuilder | None = None
    if todo:
        t_build = time.perf_counter()
        build = builder()
        report.map_load_s = time.perf_counter() - t_build
    try:
        if workers == 1:
            for task in todo:
                finish(Path(task[0]).name, _make_shard(task, build, lambda: bar.update(1)))  # type: ignore[arg-type]
                if manifest["shards"][Path(task[0]).name].get("failed"):
                    break
        elif todo:
            counter = mp.Value("q", 0)
            with mp.get_context().Pool(workers, _init_worker, (build, counter)) as pool:
                pending = {Path(t[0]).name: pool.apply_async(_worker_shard, (t,)) for t in todo}
                seen = 0
                while pending and not any(e.get("failed") for e in manifest["shards"].values()):
                    for name in [n for n, r in pending.items() if r.ready()]:
                        finish(name, pending.pop(name).get())
                    done = counter.value
                    bar.update(done - seen)
                    seen = done
                    if pending:
                        time.sleep(0.1)
    finally:
        bar.close()

    failed = {n: e for n, e in manifest["shards"].items() if e.get("failed")}
    if failed:
        name, entry = min(failed.items())
        first = next(iter(entry["failed"].values()))
        kept = (f"the shard's other {len(entry['scenes'])} scenes are kept in {cache_dir / name}"
                if entry["scenes"] and (cache_dir / name).is_file() else "nothing of that shard was written")
        raise error(
            f"{first} ({kept}; fix or remove the file and rerun to redo only that shard, or pass --on-error skip "
            "to leave it out)"
        )
    for entry in manifest["shards"].values():
        report.scenes += len(entry["scenes"])
        report.skipped.update(entry["skipped"])
    report.shards_done = len(manifest["shards"])
    report.seconds = time.perf_counter() - t0
    if report.skipped:
        log.warning("%s: %d file(s) skipped (listed in %s)", split, len(report.skipped), cache_dir / MANIFEST_NAME)
    return report


def _reusable(entry: dict[str, Any], on_error: str) -> dict[str, Any]:
    """A finished shard's entry for this prepare: in skip mode, files that failed an earlier
    raise-mode prepare count as skipped."""
    if not entry.get("failed"):
        return entry
    kept = {k: v for k, v in entry.items() if k != "failed"}
    return {**kept, "skipped": {**entry["skipped"], **entry["failed"]}}


def _progress(total: int, initial: int, desc: str, enabled: bool) -> Any:
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, desc=desc, unit="scene", disable=not enabled, dynamic_ncols=True)


@dataclass(frozen=True)
class SceneRecord:
    """Where one cached scene lives."""

    scene_id: str
    city: str
    shard: str  # file name within the cache
    row: int  # position within the shard


def cache_index(cache_dir: str | Path, require_complete: bool = False) -> list[SceneRecord]:
    """Every cached scene, in shard order; scene ids are checked to be unique. An unfinished
    cache (an interrupted prepare) is an error with ``require_complete``, else a warning."""
    manifest = read_cache_manifest(cache_dir)
    records: list[SceneRecord] = []
    for entry in sorted(manifest["shards"].values(), key=lambda e: e["file"] or ""):
        records += [SceneRecord(sid, city, entry["file"], row) for row, (sid, city) in enumerate(entry["scenes"])]
    ids = [r.scene_id for r in records]
    if len(set(ids)) != len(ids):
        raise ValueError(f"{Path(cache_dir)}: a scene id occurs twice in the cache; prepare one split per cache folder")
    expected = manifest["shards_expected"]
    if len(manifest["shards"]) < expected:
        message = (f"{Path(cache_dir)}: the cache is unfinished ({len(manifest['shards'])} of {expected} shards); "
                   "rerun the same prepare command to complete it")
        if require_complete:
            raise ValueError(message)
        log.warning(message)
    return records


def iter_cached(cache_dir: str | Path) -> Iterable[Scene]:
    """All cached scenes, shard by shard."""
    for entry in sorted(read_cache_manifest(cache_dir)["shards"].values(), key=lambda e: e["file"] or ""):
        if entry["file"]:
            yield from load_scenes(Path(cache_dir) / entry["file"])
