"""Argoverse 2 motion-forecasting scenarios to :class:`~fltp.model.Scene`, read with pyarrow alone.

The layout as released: ``{train,val,test}/<scenario_id>/scenario_<scenario_id>.parquet``
beside ``log_map_archive_<scenario_id>.json`` (:mod:`.av2_map`). The parquet holds one row
per (track, timestep) with columns ``observed``, ``track_id``, ``object_type``,
``object_category`` (0 fragment, 1 unscored, 2 scored, 3 focal), ``timestep``,
``position_x``/``position_y``, ``heading``, ``velocity_x``/``velocity_y``, and, repeated on
every row, ``scenario_id``, ``start_timestamp``/``end_timestamp`` (ns),
``num_timestamps``, ``focal_track_id`` and ``city``.

One scenario becomes one scene of 50 observed and 60 future steps at 10 Hz (110 steps; a
test scenario has 50 timestamps, so its future is all unobserved), as v1.1 scenes are
made: the actors are the tracks with a row in the first 50 steps, ordered by their first
such row; the focal track is the target agent and the AV (track id ``"AV"``) the frame; the
headings are AV2's own, at each actor's last observed step; the lanes are those with a
centerline point within ``radius`` (L-infinity) of an actor present at step 49; and
:func:`fltp.model.scene_from_world` makes the frame, masks and edges. The scene's source
is the city (``austin``, ``dearborn``, ``miami``, ``palo-alto``, ``pittsburgh``,
``washington-dc``), its id the scenario id, its timestamp the start (s), and its meta the
split and the agent rows of the scored tracks (focal included) for multi-agent metrics.

A file that cannot make a scene (no focal track, a NaN position, a missing map, a missing
column, a truncated parquet) raises :class:`Av2DataError` naming the file, the field and the
fix; :func:`prepare` caches a split exactly as v1.1's (:mod:`.cache`).
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Final

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
from fltp.model import LOCAL_RADIUS, Scene, SceneError, scene_from_world

from .av2_map import LANE_TYPES, Av2MapError, read_log_map
from .cache import DEFAULT_SHARD_SIZE, OnError, PrepareReport, SourceDataError, prepare_shards

SPLITS: Final = ("train", "val", "test")
CITIES: Final = ("austin", "dearborn", "miami", "palo-alto", "pittsburgh", "washington-dc")
HISTORY: Final = 50
FUTURE: Final = 60
STEPS: Final = HISTORY + FUTURE
AV_TRACK_ID: Final = "AV"
FOCAL_TRACK: Final = 3
SCORED_TRACK: Final = 2
COLUMNS: Final[Mapping[str, pa.DataType]] = {
    "observed": pa.bool_(), "track_id": pa.string(), "object_type": pa.string(), "object_category": pa.int64(),
    "timestep": pa.int64(), "position_x": pa.float64(), "position_y": pa.float64(), "heading": pa.float64(),
    "velocity_x": pa.float64(), "velocity_y": pa.float64(), "scenario_id": pa.string(),
    "start_timestamp": pa.int64(), "end_timestamp": pa.int64(), "num_timestamps": pa.int64(),
    "focal_track_id": pa.string(), "city": pa.string(),
}
_STRINGS: Final = [c for c, t in COLUMNS.items() if t == pa.string()]  # read as dictionaries: as stored, cheaper
_SCHEMA: Final = pa.schema([(c, pa.dictionary(pa.int32(), t) if c in _STRINGS else t) for c, t in COLUMNS.items()])
_FIX: Final = "re-extract the scenario folder from the AV2 archive or remove it"


class Av2DataError(SourceDataError):
    """An AV2 scenario cannot become a scene; the message names the file, the field and the fix."""


@dataclass(frozen=True)
class Scenario:
    """One parquet's rows as arrays, tracks numbered by first row (``track_ids[code]``)."""

    scenario_id: str
    city: str
    focal_track_id: str
    start_timestamp: int  # ns
    num_timestamps: int
    track_ids: list[str]
    track_codes: np.ndarray  # [R] int64
    object_types: list[str]  # per track
    categories: np.ndarray  # per track, int64
    observed: np.ndarray  # [R] bool
    timesteps: np.ndarray  # [R] int64
    xy: np.ndarray  # [R, 2] float64
    heading: np.ndarray  # [R] float64
    velocity: np.ndarray  # [R, 2] float64


def scenario_paths(folder: str | Path) -> tuple[Path, Path]:
    """The parquet and the map JSON of a scenario folder (named by its scenario id)."""
    folder = Path(folder)
    return folder / f"scenario_{folder.name}.parquet", folder / f"log_map_archive_{folder.name}.json"


def _single(path: Path, table: pa.Table, name: str) -> object:
    column = table[name]
    if column.num_chunks == 1 and not column.null_count and pa.types.is_dictionary(column.type):
        stored = column.chunk(0).dictionary  # as released: a dictionary of one entry, nothing to scan
        if len(stored) == 1:
            return stored[0].as_py()
    values = column.unique().to_pylist()
    if len(values) != 1 or values[0] is None:
        raise Av2DataError(f"{path}: field {name!r} holds {values[:3]}, one value for the whole scenario expected; {_FIX}")
    return values[0]


def _per_track(column: pa.DictionaryArray, first: np.ndarray) -> list[str]:
    """A string column's value at each track's first row (looked up in the stored dictionary)."""
    names = [str(t) for t in column.dictionary.to_pylist()]
    return [names[i] for i in column.indices.to_numpy()[first].tolist()]


def read_scenario(path: str | Path) -> Scenario:
    """Parse one scenario parquet, checking its columns and values."""
    path = Path(path)
    try:
        parquet = pq.ParquetFile(path, read_dictionary=_STRINGS)
        names = set(parquet.schema_arrow.names)
        missing = [c for c in COLUMNS if c not in names]
        if missing:
            raise Av2DataError(
                f"{path}: column(s) {', '.join(missing)} missing (an AV2 scenario has {', '.join(COLUMNS)}); {_FIX}"
            )
        table = parquet.read(columns=list(COLUMNS), use_threads=False)
        if not table.schema.equals(_SCHEMA):  # as released, it already is
            table = table.cast(_SCHEMA)
    except FileNotFoundError:
        raise FileNotFoundError(f"{path}: scenario parquet not found; {_FIX}") from None
    except (pa.ArrowInvalid, pa.ArrowNotImplementedError, OSError) as exc:
        raise Av2DataError(f"{path}: not a readable scenario parquet, perhaps truncated ({exc}); {_FIX}") from exc
    if table.num_rows == 0:
        raise Av2DataError(f"{path}: no rows; {_FIX}")
    for name in ("observed", "track_id", "object_type", "object_category", "timestep", "position_x", "position_y"):
        col = table[name]
        bad = col.null_count
        if pa.types.is_floating(col.type) and not bad:
            bad = int(np.count_nonzero(~np.isfinite(col.to_numpy())))
        if bad:
            raise Av2DataError(f"{path}: field {name!r} is empty, NaN or infinite in {bad} row(s); {_FIX}")
    tracks = table["track_id"].combine_chunks()
    codes = tracks.indices.to_numpy().astype(np.int64)
    used, first = np.unique(codes, return_index=True)  # each track's first row, by code
    if used.size != len(tracks.dictionary) or not np.all(np.diff(first) > 0):  # not numbered by first row
        tracks = tracks.dictionary.take(tracks.indices).dictionary_encode()
        codes = tracks.indices.to_numpy().astype(np.int64)
        first = np.unique(codes, return_index=True)[1]

    def num(name: str) -> np.ndarray:
        return table[name].to_numpy(zero_copy_only=False)

    return Scenario(
        scenario_id=str(_single(path, table, "scenario_id")),
        city=str(_single(path, table, "city")),
        focal_track_id=str(_single(path, table, "focal_track_id")),
        start_timestamp=int(_single(path, table, "start_timestamp")),  # type: ignore[call-overload]
        num_timestamps=int(_single(path, table, "num_timestamps")),  # type: ignore[call-overload]
        track_ids=[str(t) for t in tracks.dictionary.to_pylist()],
        track_codes=codes,
        object_types=_per_track(table["object_type"].combine_chunks(), first),
        categories=num("object_category")[first].astype(np.int64),
        observed=num("observed").astype(bool),
        timesteps=num("timestep").astype(np.int64),
        xy=np.stack([num("position_x"), num("position_y")], axis=1),
        heading=num("heading").astype(np.float64),
        velocity=np.stack([num("velocity_x"), num("velocity_y")], axis=1).astype(np.float64),
    )


def _row_of(path: Path, sc: Scenario, track_id: str, field: str, actor_of: np.ndarray) -> int:
    try:
        code = sc.track_ids.index(track_id)
    except ValueError:
        raise Av2DataError(f"{path}: field {field!r} names track {track_id!r}, which has no rows; {_FIX}") from None
    if actor_of[code] < 0:
        raise Av2DataError(f"{path}: track {track_id!r} ({field}) has no row in the first {HISTORY} timesteps; {_FIX}")
    return int(actor_of[code])


def scene_from_scenario(
    folder: str | Path, split: str = "train", radius: float = LOCAL_RADIUS, lane_types: Collection[str] = LANE_TYPES
) -> Scene:
    """One scenario folder as a scene (see the module); raises :class:`Av2DataError`."""
    parquet, map_json = scenario_paths(folder)
    try:
        sc = read_scenario(parquet)
    except FileNotFoundError as exc:
        raise Av2DataError(str(exc)) from exc
    if sc.city not in CITIES:
        raise Av2DataError(f"{parquet}: field 'city' is {sc.city!r}, expected one of {', '.join(CITIES)}; {_FIX}")
    if not (sc.num_timestamps == HISTORY or sc.num_timestamps == STEPS) or sc.timesteps.max() >= sc.num_timestamps:
        raise Av2DataError(
            f"{parquet}: field 'num_timestamps' is {sc.num_timestamps} with timesteps up to {sc.timesteps.max()}; "
            f"a scenario has {HISTORY} (test) or {STEPS} (train, val); {_FIX}"
        )
    if sc.timesteps.min() < 0:
        raise Av2DataError(f"{parquet}: field 'timestep' holds {sc.timesteps.min()}; timesteps start at 0; {_FIX}")
    focal = np.flatnonzero(sc.categories == FOCAL_TRACK)
    if focal.size != 1 or sc.track_ids[focal[0]] != sc.focal_track_id:
        found = [sc.track_ids[c] for c in focal[:3]]
        raise Av2DataError(
            f"{parquet}: field 'object_category' marks {found or 'no track'} as FOCAL_TRACK (3), field 'focal_track_id' "
            f"names {sc.focal_track_id!r}; a scenario has exactly that one focal track; {_FIX}"
        )

    # actors: tracks with a row in the first 50 steps, by their first such row
    hist = sc.timesteps < HISTORY
    codes, first_row = np.unique(sc.track_codes[hist], return_index=True)
    order = codes[np.argsort(first_row, kind="stable")]
    actor_of = np.full(len(sc.track_ids), -1, dtype=np.int64)
    actor_of[order] = np.arange(order.size)
    actors = actor_of[sc.track_codes]
    keep = actors >= 0
    rows_actor, rows_step = actors[keep], sc.timesteps[keep]
    n = int(order.size)
    flat = rows_actor * STEPS + rows_step
    per_slot = np.bincount(flat, minlength=n * STEPS)
    if per_slot.max(initial=0) > 1:
        dup = np.flatnonzero(per_slot > 1)[0]
        raise Av2DataError(f"{parquet}: track {sc.track_ids[order[dup // STEPS]]!r} has two rows at field 'timestep' "
                           f"{dup % STEPS}; {_FIX}")
    tracks = np.zeros((n, STEPS, 2))
    observed = np.zeros((n, STEPS), dtype=bool)
    heading = np.full((n, STEPS), np.nan)
    tracks[rows_actor, rows_step] = sc.xy[keep]
    observed[rows_actor, rows_step] = True
    heading[rows_actor, rows_step] = sc.heading[keep]
    last = HISTORY - 1 - np.argmax(observed[:, HISTORY - 1 :: -1], axis=1)  # each actor's last observed step

    av_index = _row_of(parquet, sc, AV_TRACK_ID, "track_id", actor_of)
    agent_index = _row_of(parquet, sc, sc.focal_track_id, "focal_track_id", actor_of)
    if not observed[av_index, HISTORY - 2 : HISTORY].all():
        raise Av2DataError(f"{parquet}: the AV has no row at field 'timestep' {HISTORY - 2} or {HISTORY - 1}, "
                           f"so the scene has no frame; {_FIX}")
    categories = sc.categories[order]
    scored = np.flatnonzero((categories == FOCAL_TRACK) | (categories == SCORED_TRACK))

    try:
        log_map = read_log_map(map_json)
    except (Av2MapError, FileNotFoundError) as exc:
        raise Av2DataError(str(exc)) from exc
    present = observed[:, HISTORY - 1]
    rows = log_map.lane_rows_near(tracks[present, HISTORY - 1], radius, lane_types)
    try:
        return scene_from_world(
            scene_id=sc.scenario_id, source=sc.city, tracks=tracks, observed=observed, av_index=av_index,
            agent_index=agent_index, lanes=log_map.lanes_at(rows), radius=radius,
            timestamp=sc.start_timestamp * 1e-9, headings=heading[np.arange(n), last],
            meta={"split": split, "scored_agents": " ".join(str(int(r)) for r in scored)},
            historical_steps=HISTORY,
        )
    except SceneError as exc:
        raise Av2DataError(f"{parquet}: {exc}") from exc


# ---------------------------------------------------------------- the split and its cache


def split_folders(root: str | Path, split: str) -> list[Path]:
    """The split's scenario folders, by name."""
    if split not in SPLITS:
        raise ValueError(f"unknown split {split!r}; choose one of {', '.join(SPLITS)}")
    data = Path(root) / split
    if not data.is_dir():
        raise FileNotFoundError(
            f"{data}: split folder not found; extract the AV2 motion-forecasting {split} archive under {Path(root)} "
            f"so that {split}/<scenario_id>/scenario_<scenario_id>.parquet exists"
        )
    folders = sorted(p for p in data.iterdir() if p.is_dir())
    if not folders:
        raise FileNotFoundError(f"{data}: no scenario folders; extract the {split} split there")
    return folders


@dataclass(frozen=True)
class ScenarioScenes:
    """The AV2 scene builder of :func:`prepare` (picklable for the pool)."""

    split: str
    radius: float
    lane_types: tuple[str, ...]

    def __call__(self, folder: str) -> Scene:
        return scene_from_scenario(folder, self.split, self.radius, self.lane_types)


def prepare(
    root: str | Path,
    split: str,
    cache_dir: str | Path,
    workers: int | None = None,
    shard_size: int = DEFAULT_SHARD_SIZE,
    on_error: OnError = "raise",
    radius: float = LOCAL_RADIUS,
    lane_types: Collection[str] = LANE_TYPES,
    progress: bool = True,
    limit: int | None = None,
    on_shard: Callable[[str], None] | None = None,
) -> PrepareReport:
    """Preprocess an AV2 split (``root/{train,val,test}/<id>/``) into scene shards under
    ``cache_dir``; resumable, parallel, as :func:`fltp.fl.experiments.data.argoverse.prepare`."""
    unknown = sorted(set(lane_types) - set(LANE_TYPES))
    if unknown or not lane_types:
        raise ValueError(f"lane_types {sorted(lane_types)}: choose some of {', '.join(LANE_TYPES)}")
    types = tuple(t for t in LANE_TYPES if t in lane_types)
    folders = split_folders(root, split)[:limit]
    return prepare_shards(
        folders, split, cache_dir, lambda: ScenarioScenes(split, radius, types),
        settings=f"av2|{split}|{shard_size}|{radius}|{','.join(types)}|", error=Av2DataError, workers=workers,
        shard_size=shard_size, on_error=on_error, progress=progress, on_shard=on_shard, label="av2",
    )
