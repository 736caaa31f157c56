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

:func:`prepare` does a whole split through :func:`.cache.prepare_shards` (parallel,
resumable, with a manifest; the maps are read once, in the parent, and handed to each
worker at its start).
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Final

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.csv as pacsv
from fltp.model import HISTORY_STEPS, LOCAL_RADIUS, TOTAL_STEPS, Scene, SceneError, scene_from_world

from .argoverse_map import CITY_IDS, CityMap, load_city_map, map_paths
from .cache import (
    CACHE_FORMAT,
    DEFAULT_SHARD_SIZE,
    MANIFEST_NAME,
    OnError,
    PrepareReport,
    SceneRecord,
    SourceDataError,
    cache_index,
    iter_cached,
    prepare_shards,
    read_cache_manifest,
    read_format_json,
    write_cache_manifest,
)

log = logging.getLogger(__name__)

SPLIT_DIRS: Final[Mapping[str, str]] = {"train": "train", "val": "val", "test": "test_obs", "sample": "forecasting_sample"}
COLUMNS: Final = ("TIMESTAMP", "TRACK_ID", "OBJECT_TYPE", "X", "Y", "CITY_NAME")
OBJECT_TYPES: Final = ("AV", "AGENT", "OTHERS")

_COLUMN_TYPES: Final = {
    "TIMESTAMP": pa.float64(), "TRACK_ID": pa.string(), "OBJECT_TYPE": pa.string(),
    "X": pa.float64(), "Y": pa.float64(), "CITY_NAME": pa.string(),
}
_FIX_FILE: Final = "re-extract the file from the v1.1 archive or remove it"


class ArgoverseDataError(SourceDataError):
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


def load_maps_present(map_dir: str | Path) -> dict[str, CityMap]:
    """The maps of the v1.1 cities whose vector map XML is in ``map_dir`` (at least one)."""
    cities = [c for c in sorted(CITY_IDS) if map_paths(map_dir, c)[0].is_file()]
    if not cities:
        expected = ", ".join(p.name for c in sorted(CITY_IDS) for p in map_paths(map_dir, c)[:1])
        raise FileNotFoundError(f"{map_dir}: no vector map ({expected}); extract the v1.1 map_files there")
    return {c: load_city_map(map_dir, c) for c in cities}


@dataclass(frozen=True)
class CsvScenes:
    """The v1.1 scene builder of :func:`prepare`: picklable, so each worker gets the maps once."""

    maps: Mapping[str, CityMap]
    split: str
    radius: float

    def __call__(self, path: str) -> Scene:
        return scene_from_csv(path, self.maps, self.split, self.radius)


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
    files = split_files(root, split)[:limit]
    map_dir = Path(map_dir) if map_dir is not None else Path(root) / "map_files"
    if not map_dir.is_dir():
        raise FileNotFoundError(f"{map_dir}: map folder not found; extract the v1.1 map_files under the dataset root or pass --map-dir")
    return prepare_shards(
        files, split, cache_dir, lambda: CsvScenes(load_maps_present(map_dir), split, radius),
        settings=f"{split}|{shard_size}|{radius}|", error=ArgoverseDataError, workers=workers,
        shard_size=shard_size, on_error=on_error, progress=progress, on_shard=on_shard,
    )


__all__ = [
    "CACHE_FORMAT", "DEFAULT_SHARD_SIZE", "MANIFEST_NAME", "SPLIT_DIRS", "ArgoverseDataError", "CsvScenes",
    "PrepareReport", "RawSequence", "SceneRecord", "cache_index", "iter_cached", "load_maps_present", "prepare",
    "read_format_json", "read_cache_manifest", "read_sequence", "scene_from_csv", "split_files", "write_cache_manifest",
]
