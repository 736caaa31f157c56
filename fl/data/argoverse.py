"""Argoverse v1.1 forecasting sequences to :class:`~fltp.model.Scene`, and the cached shards.

One CSV (columns TIMESTAMP, TRACK_ID, OBJECT_TYPE, X, Y, CITY_NAME) becomes one scene as in
HiVT's ``ArgoverseV1Dataset.process_argoverse``: the steps are the file's sorted distinct
timestamps; the actors are the tracks seen at one of the first 20, ordered by their first
row among those timestamps' rows; the lanes are the union of the lane queries around every
actor present at step 19 (see :mod:`.argoverse_map`), ordered by table row; and
:func:`fltp.model.scene_from_world` makes the frame, masks, headings and edges. A ``test``
(``test_obs``) file has 20 timestamps, so its future steps are all unobserved. The scene's
source is the city, its id the file's stem, its timestamp the first one.

HiVT takes the AV's 19th and 20th rows as steps 18 and 19; here they are the steps
themselves, which is the same whenever the AV is seen at every step (as in every v1.1 file).
A file HiVT would crash on or turn into a scene with NaN (no AV or AGENT, under 20
timestamps, a missing column, an unknown city, a NaN coordinate) raises
:class:`ArgoverseDataError` naming the file, the field and the fix.

:func:`prepare` does a whole split on a pool of processes (the maps are read once, in the
parent, and handed to each worker at its start) and caches the scenes in shards of at most
``shard_size`` scenes. ``manifest.json`` in the cache
lists the finished shards with their scene ids and cities and the files skipped, and is
rewritten atomically after each shard, so an interrupted run resumes where it stopped.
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

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.csv as pacsv
from fltp.model import (
    HISTORY_STEPS,
    LOCAL_RADIUS,
    TOTAL_STEPS,
    FltpError,
    Scene,
    SceneError,
    atomic_write_text,
    load_scenes,
    save_scenes,
    scene_from_world,
)

from .argoverse_map import CITY_IDS, CityMap, load_city_map, map_paths

log = logging.getLogger(__name__)

SPLIT_DIRS: Final[Mapping[str, str]] = {"train": "train", "val": "val", "test": "test_obs", "sample": "forecasting_sample"}
COLUMNS: Final = ("TIMESTAMP", "TRACK_ID", "OBJECT_TYPE", "X", "Y", "CITY_NAME")
OBJECT_TYPES: Final = ("AV", "AGENT", "OTHERS")
CACHE_FORMAT: Final = "fltp-argoverse-cache-v1"
MANIFEST_NAME: Final = "manifest.json"
DEFAULT_SHARD_SIZE: Final = 1000  # ~60 MB files; small enough that a split makes many shards for the pool
OnError = Literal["raise", "skip"]

_COLUMN_TYPES: Final = {
    "TIMESTAMP": pa.float64(), "TRACK_ID": pa.string(), "OBJECT_TYPE": pa.string(),
    "X": pa.float64(), "Y": pa.float64(), "CITY_NAME": pa.string(),
}
_FIX_FILE: Final = "re-extract the file from the v1.1 archive or remove it"


class ArgoverseDataError(FltpError, ValueError):
    """A forecasting file cannot become a scene; the message names the file, the field and the fix."""


@dataclass(frozen=True)
class RawSequence:
    """One CSV's rows as arrays, tracks numbered by first row (``track_ids[code]``)."""

    timestamps: np.ndarray  # [R] float64
    track_codes: np.ndarray  # [R] int64
    track_ids: list[str]
    object_types: np.ndarray  # [R] object (str)
    xy: np.ndarray  # [R, 2] float64
    cities: list[str]  # distinct CITY_NAME values


def read_sequence(path: str | Path) -> RawSequence:
    """Parse one forecasting CSV, checking its columns and values."""
    path = Path(path)
    try:
        table = pacsv.read_csv(
            path,
            read_options=pacsv.ReadOptions(use_threads=False),
            convert_options=pacsv.ConvertOptions(column_types=_COLUMN_TYPES, strings_can_be_null=True),
        )
    except FileNotFoundError:
        raise FileNotFoundError(f"{path}: forecasting file not found") from None
    except (pa.ArrowInvalid, OSError) as exc:
        raise ArgoverseDataError(f"{path}: not a readable forecasting CSV ({exc}); {_FIX_FILE}") from exc
    missing = [c for c in COLUMNS if c not in table.column_names]
    if missing:
        raise ArgoverseDataError(
            f"{path}: column(s) {', '.join(missing)} missing (the header must hold {', '.join(COLUMNS)}); {_FIX_FILE}"
        )
    if table.num_rows == 0:
        raise ArgoverseDataError(f"{path}: no rows; {_FIX_FILE}")
    for name in COLUMNS:
        col = table[name]
        bad = col.null_count
        if pa.types.is_floating(col.type) and not bad:
            bad = int(np.count_nonzero(~np.isfinite(col.to_numpy())))
        if bad:
            raise ArgoverseDataError(f"{path}: field {name!r} is empty, NaN or infinite in {bad} row(s); {_FIX_FILE}")
    kinds = set(pc.unique(table["OBJECT_TYPE"]).to_pylist()) - set(OBJECT_TYPES)
    if kinds:
        raise ArgoverseDataError(
            f"{path}: field 'OBJECT_TYPE' holds {sorted(kinds)}, expected {', '.join(OBJECT_TYPES)}; {_FIX_FILE}"
        )
    tracks = pc.dictionary_encode(table["TRACK_ID"]).combine_chunks()
    cities = pc.unique(table["CITY_NAME"]).to_pylist()
    return RawSequence(
        timestamps=table["TIMESTAMP"].to_numpy(),
        track_codes=tracks.indices.to_numpy().astype(np.int64),
        track_ids=tracks.dictionary.to_pylist(),
        object_types=table["OBJECT_TYPE"].to_numpy(zero_copy_only=False),
        xy=np.stack([table["X"].to_numpy(), table["Y"].to_numpy()], axis=1),
        cities=[str(c) for c in cities],
    )


def _track_of(path: Path, seq: RawSequence, kind: str, actor_of: np.ndarray) -> int:
    """The actor row of the AV or AGENT track (HiVT: the first such row's track)."""
    rows = np.flatnonzero(seq.object_types == kind)
    if not rows.size:
        raise ArgoverseDataError(f"{path}: field 'OBJECT_TYPE' has no {kind} row; every v1.1 sequence has one; {_FIX_FILE}")
    codes = np.unique(seq.track_codes[rows])
    if codes.size > 1:
        names = ", ".join(seq.track_ids[c] for c in codes[:3])
        raise ArgoverseDataError(f"{path}: field 'OBJECT_TYPE' marks {codes.size} tracks as {kind} ({names}); expected one; {_FIX_FILE}")
    actor = int(actor_of[codes[0]])
    if actor < 0:
        raise ArgoverseDataError(
            f"{path}: the {kind} track {seq.track_ids[codes[0]]} is not seen in the first {HISTORY_STEPS} timestamps "
            f"(field 'TIMESTAMP'); {_FIX_FILE}"
        )
    return actor


def scene_from_csv(
    path: str | Path, maps: Mapping[str, CityMap], split: str = "train", radius: float = LOCAL_RADIUS
) -> Scene:
    """One forecasting CSV as a scene (see the module); raises :class:`ArgoverseDataError`."""
    path = Path(path)
    seq = read_sequence(path)
    if len(seq.cities) != 1:
        raise ArgoverseDataError(f"{path}: field 'CITY_NAME' holds {sorted(seq.cities)}; a sequence lies in one city; {_FIX_FILE}")
    city = seq.cities[0]
    if city not in CITY_IDS:
        raise ArgoverseDataError(f"{path}: field 'CITY_NAME' is {city!r}, expected one of {', '.join(sorted(CITY_IDS))}; {_FIX_FILE}")
    if city not in maps:
        raise ArgoverseDataError(f"{path}: field 'CITY_NAME' is {city}, whose map {map_paths('map_files', city)[0]} is not loaded; add it")
    stamps = np.unique(seq.timestamps)  # sorted
    if stamps.size < HISTORY_STEPS or stamps.size > TOTAL_STEPS:
        raise ArgoverseDataError(
            f"{path}: field 'TIMESTAMP' has {stamps.size} distinct values; a sequence needs {HISTORY_STEPS} "
            f"(test) to {TOTAL_STEPS} (train, val); {_FIX_FILE}"
        )
    steps = np.searchsorted(stamps, seq.timestamps)

    # actors: tracks seen in the first 20 timestamps, by their first row among those rows
    hist = steps < HISTORY_STEPS
    codes, first_row = np.unique(seq.track_codes[hist], return_index=True)
    order = codes[np.argsort(first_row, kind="stable")]
    actor_of = np.full(len(seq.track_ids), -1, dtype=np.int64)
    actor_of[order] = np.arange(order.size)
    actors = actor_of[seq.track_codes]
    keep = actors >= 0
    rows_actor, rows_step = actors[keep], steps[keep]
    n = int(order.size)
    flat = rows_actor * TOTAL_STEPS + rows_step
    if np.unique(flat).size != flat.size:
        dup = np.flatnonzero(np.bincount(flat) > 1)[0]
        raise ArgoverseDataError(
            f"{path}: track {seq.track_ids[order[dup // TOTAL_STEPS]]} has two rows at field 'TIMESTAMP' "
            f"{stamps[dup % TOTAL_STEPS]!r}; {_FIX_FILE}"
        )
    tracks = np.zeros((n, TOTAL_STEPS, 2), dtype=np.float64)
    observed = np.zeros((n, TOTAL_STEPS), dtype=bool)
    tracks[rows_actor, rows_step] = seq.xy[keep]
    observed[rows_actor, rows_step] = True

    av_index = _track_of(path, seq, "AV", actor_of)
    agent_index = _track_of(path, seq, "AGENT", actor_of)
    if av_index == agent_index:
        raise ArgoverseDataError(f"{path}: field 'OBJECT_TYPE' marks one track as both AV and AGENT; {_FIX_FILE}")
    if not observed[av_index, HISTORY_STEPS - 2 : HISTORY_STEPS].all():
        raise ArgoverseDataError(
            f"{path}: the AV is not seen at both timestamps {HISTORY_STEPS - 2} and {HISTORY_STEPS - 1} "
            f"(field 'TIMESTAMP'), so the scene has no frame; {_FIX_FILE}"
        )

    city_map = maps[city]
    present = observed[:, HISTORY_STEPS - 1]
    # HiVT queries with float32 positions, so the query box bounds are float32 too
    rows = city_map.lane_rows_near(tracks[present, HISTORY_STEPS - 1].astype(np.float32), radius)
    try:
        return scene_from_world(
            scene_id=path.stem, source=city, tracks=tracks, observed=observed, av_index=av_index,
            agent_index=agent_index, lanes=city_map.lanes_at(rows), radius=radius,
            timestamp=float(stamps[0]), meta={"split": split},
        )
    except SceneError as exc:
        raise ArgoverseDataError(f"{path}: {exc}") from exc


# ---------------------------------------------------------------- the split and its cache


def split_files(root: str | Path, split: str) -> list[Path]:
    """The split's CSVs in a fixed order (numeric stems numerically, then the rest by name)."""
    if split not in SPLIT_DIRS:
        raise ValueError(f"unknown split {split!r}; choose one of {', '.join(SPLIT_DIRS)}")
    data = Path(root) / SPLIT_DIRS[split] / "data"
    if not data.is_dir():
        raise FileNotFoundError(
            f"{data}: split folder not found; extract forecasting_{split}_v1.1.tar.gz under {Path(root)} "
            f"so that {SPLIT_DIRS[split]}/data/*.csv exists"
        )
    files = [p for p in data.iterdir() if p.suffix == ".csv"]
    if not files:
        raise FileNotFoundError(f"{data}: no .csv files; extract the {split} split there")
    return sorted(files, key=lambda p: (0, int(p.stem), "") if p.stem.isdigit() else (1, 0, p.name))


@dataclass
class PrepareReport:
    """What :func:`prepare` did: scenes written, files skipped (file -> reason), time."""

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


def load_maps_present(map_dir: str | Path) -> dict[str, CityMap]:
    """The maps of the v1.1 cities whose vector map XML is in ``map_dir`` (at least one)."""
    cities = [c for c in sorted(CITY_IDS) if map_paths(map_dir, c)[0].is_file()]
    if not cities:
        expected = ", ".join(p.name for c in sorted(CITY_IDS) for p in map_paths(map_dir, c)[:1])
        raise FileNotFoundError(f"{map_dir}: no vector map ({expected}); extract the v1.1 map_files there")
    return {c: load_city_map(map_dir, c) for c in cities}


def _make_shard(
    task: tuple[str, list[str], str, str, float], maps: Mapping[str, CityMap], tick: Callable[[], None]
) -> dict[str, Any]:
    """Build one shard's scenes and write it; returns its manifest entry.

    A bad file never costs the shard's good ones: they are written either way, and the bad
    file is listed under ``skipped`` (skip mode) or ``failed`` (raise mode: :func:`prepare`
    then stops naming it, and redoes only this shard once it is fixed)."""
    shard_path, files, split, on_error, radius = task
    scenes, bad = [], {}
    for f in files:
        try:
            scenes.append(scene_from_csv(f, maps, split, radius))
        except (ArgoverseDataError, FileNotFoundError) as exc:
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


# per-process state of the pool's workers: the maps, and the shared count of files done
_WORKER: dict[str, Any] = {}


def _init_worker(maps: Mapping[str, CityMap], counter: Any) -> None:
    import torch

    torch.set_num_threads(1)  # one process per core
    _WORKER["maps"], _WORKER["counter"] = maps, counter


def _worker_shard(task: tuple[str, list[str], str, str, float]) -> dict[str, Any]:
    counter = _WORKER["counter"]

    def tick() -> None:
        with counter.get_lock():
            counter.value += 1

    return _make_shard(task, _WORKER["maps"], tick)


def _plan_digest(files: Sequence[Path], split: str, shard_size: int, radius: float) -> str:
    h = hashlib.sha256(f"{split}|{shard_size}|{radius}|".encode())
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


def read_manifest(cache_dir: str | Path) -> dict[str, Any]:
    """The cache's manifest (finished shards, their scenes, the skipped files)."""
    return read_format_json(
        Path(cache_dir) / MANIFEST_NAME, CACHE_FORMAT,
        missing=f"no scene cache here; run 'fltp argoverse prepare ROOT --out {Path(cache_dir)}' first",
        redo="delete the cache folder and prepare it again",
    )


def write_manifest(cache_dir: Path, manifest: Mapping[str, Any]) -> None:
    """Write the cache manifest atomically (compact: it lists every scene)."""
    atomic_write_text(cache_dir / MANIFEST_NAME, json.dumps(manifest, sort_keys=True, separators=(",", ":")))


def prepare(
    root: str | Path,
    split: str,
    cache_dir: str | Path,
    workers: int | None = None,
    shard_size: int = DEFAULT_SHARD_SIZE,
    on_error: OnError = "raise",
    map_dir: str | Path | None = None,
    radius: float = LOCAL_RADIUS,
    progress: bool = True,
    limit: int | None = None,
    on_shard: Callable[[str], None] | None = None,
) -> PrepareReport:
    """Preprocess a split into scene shards under ``cache_dir`` (resumes a finished part).

    Parameters
    ----------
    root : the dataset root, holding ``{train,val,test_obs}/data/*.csv`` and (unless
        ``map_dir`` is given) ``map_files/``.
    workers : processes (default: all cores); 1 runs in this process.
    on_error : "raise" stops at the first bad file; "skip" logs it, counts it in the report
        and the manifest, and goes on.
    limit : only the first ``limit`` files (for trials).
    on_shard : called with each finished shard's name after the manifest is written.
    """
    if on_error not in ("raise", "skip"):
        raise ValueError(f"on_error must be 'raise' or 'skip', got {on_error!r}")
    if shard_size < 1:
        raise ValueError(f"shard_size must be >= 1, got {shard_size}")
    t0 = time.perf_counter()
    cache_dir = Path(cache_dir)
    files = split_files(root, split)[:limit]
    map_dir = Path(map_dir) if map_dir is not None else Path(root) / "map_files"
    if not map_dir.is_dir():
        raise FileNotFoundError(f"{map_dir}: map folder not found; extract the v1.1 map_files under the dataset root or pass --map-dir")
    digest = _plan_digest(files, split, shard_size, radius)
    shards = [files[i : i + shard_size] for i in range(0, len(files), shard_size)]
    names = [f"{split}-{k:05d}.npz" for k in range(len(shards))]

    manifest: dict[str, Any] = {"format": CACHE_FORMAT, "split": split, "plan": digest, "shard_size": shard_size,
                                "files": len(files), "shards_expected": len(shards), "shards": {}}
    if (cache_dir / MANIFEST_NAME).exists():
        old = read_manifest(cache_dir)
        if old.get("plan") != digest:
            raise ValueError(
                f"{cache_dir / MANIFEST_NAME}: this cache was prepared from other files or settings "
                f"(split {old.get('split')!r}, {old.get('files')} files); use a new --out folder or delete this one"
            )
        manifest["shards"] = {k: _reusable(v, on_error) for k, v in old["shards"].items()
                              if (v["file"] is None or (cache_dir / v["file"]).is_file())
                              and not (v.get("failed") and on_error == "raise")}
    todo = [(str(cache_dir / n), [str(f) for f in fs], split, on_error, radius)
            for n, fs in zip(names, shards) if n not in manifest["shards"]]
    report = PrepareReport(cache_dir, split, shards_total=len(shards), shards_reused=len(shards) - len(todo))
    cache_dir.mkdir(parents=True, exist_ok=True)

    workers = max(1, min(workers or os.cpu_count() or 1, len(todo) or 1))
    report.workers = workers
    done_files = sum(len(s) for n, s in zip(names, shards) if n in manifest["shards"])
    bar = _progress(len(files), done_files, split, progress)

    def finish(name: str, entry: dict[str, Any]) -> None:
        manifest["shards"][name] = entry
        report.scenes_made += len(entry["scenes"])
        write_manifest(cache_dir, manifest)
        if on_shard is not None:
            on_shard(name)

    t_maps = time.perf_counter()
    maps = load_maps_present(map_dir) if todo else {}
    report.map_load_s = time.perf_counter() - t_maps
    try:
        if workers == 1:
            for task in todo:
                finish(Path(task[0]).name, _make_shard(task, maps, lambda: bar.update(1)))
                if manifest["shards"][Path(task[0]).name].get("failed"):
                    break
        else:
            counter = mp.Value("q", 0)
            with mp.get_context().Pool(workers, _init_worker, (maps, counter)) as pool:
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
        raise ArgoverseDataError(
            f"{first} (the shard's other {len(entry['scenes'])} scenes are kept in {cache_dir / name}; fix or remove "
            "the file and rerun to redo only that shard, or pass --on-error skip to leave it out)"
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


def _progress(total: int, initial: int, split: str, enabled: bool) -> Any:
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, desc=f"argoverse {split}", unit="scene", disable=not enabled,
                dynamic_ncols=True)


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
    manifest = read_manifest(cache_dir)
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
    for entry in sorted(read_manifest(cache_dir)["shards"].values(), key=lambda e: e["file"] or ""):
        if entry["file"]:
            yield from load_scenes(Path(cache_dir) / entry["file"])
