"""Per-ego local datasets: scene shards plus the raw tracks, growing as the simulation runs.

On disk one ego (one client) is a folder::

    EGO/dataset.json            manifest: ego, source, shards and track parts, K_c, status
    EGO/scenes-00000.npz ...    scene shards (fltp.model.save_scenes), one per flush
    EGO/tracks-00000.parquet    raw tracks it sensed: step, time, track, type, x, y, heading

and a recording folder holds one such folder per ego and ``fleet.json``. Each flush writes
the new shard and track part first and the manifest last, every file atomically, so a crash
leaves every dataset readable: files the manifest does not name yet are ignored.
Without a folder the dataset keeps its scenes in memory.
"""

from __future__ import annotations

import json
import re
import warnings
import zlib
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, Final

import numpy as np

from ..model.scene import Scene, SceneBatch, collate
from ..model.scene_io import atomic_path, atomic_write_text, load_batch, load_scenes, save_scenes
from .schema import OBJECT_TYPES, CosimError

#: v2: positions are SUMO's own (front bumper), headings SUMO's angle, tracks split at jumps
DATASET_FORMAT: Final = "fltp-cosim-dataset-v2"
FLEET_FORMAT: Final = "fltp-cosim-fleet-v2"
_OLD_FORMATS: Final = ("fltp-cosim-dataset-v1", "fltp-cosim-fleet-v1")
MANIFEST: Final = "dataset.json"
FLEET_MANIFEST: Final = "fleet.json"


class RecordingWarning(UserWarning):
    """Part of a recording cannot be read; the message names the folder."""


def ego_folder_name(ego: str) -> str:
    """A file-system-safe folder name for an ego id (a checksum keeps altered names apart)."""
    safe = re.sub(r"[^A-Za-z0-9._-]", "_", ego)
    return safe if safe == ego and not safe.startswith(".") else f"{safe}-{zlib.crc32(ego.encode()):08x}"


class LocalDataset:
    """One client's data: the scenes its ego recorded (``K_c = num_scenes``).

    Read side (the FL loop): :attr:`id`, :attr:`available`, :attr:`num_scenes`,
    :meth:`scenes`, :meth:`load`, :meth:`tracks`. The fleet writes through :meth:`add` and
    :meth:`flush`.
    """

    def __init__(
        self,
        ego: str,
        source: str,
        root: str | Path | None = None,
        joined_at: float = 0.0,
        scenario: str = "",
    ) -> None:
        self.id = ego
        self.source = source
        self.scenario = scenario
        self.root = Path(root) if root is not None else None
        self.joined_at = float(joined_at)
        self.left_at: float | None = None
        self.available = True
        self._shards: list[dict[str, Any]] = []  # {"file", "count", "t_min", "t_max"}
        self._track_parts: list[str] = []
        self._memory: list[Scene] = []  # scenes not on disk (all of them without a root)
        self._pending_rows: list[dict[str, np.ndarray]] = []
        self._num_flushed = 0
        self._written: dict[str, Any] | None = None  # the manifest last written

    # ------------------------------------------------------------------ reading

    @property
    def num_scenes(self) -> int:
        return self._num_flushed + len(self._memory)

    def __len__(self) -> int:
        return self.num_scenes

    def __repr__(self) -> str:
        state = "available" if self.available else f"left at {self.left_at:g} s"
        return f"LocalDataset({self.id!r}, source={self.source!r}, scenes={self.num_scenes}, {state})"

    @property
    def shard_paths(self) -> list[Path]:
        if self.root is None:
            return []
        return [self.root / s["file"] for s in self._shards]

    def scenes(self, since: float | None = None) -> list[Scene]:
        """All scenes in recording order; with ``since``, only those whose window starts at or
        after that SUMO time."""
        out: list[Scene] = []
        for s, path in zip(self._shards, self.shard_paths):
            if since is not None and s["t_max"] < since:
                continue
            out.extend(load_scenes(path))
        out.extend(self._memory)
        if since is not None:
            out = [s for s in out if s.timestamp >= since]
        return out

    def load(self) -> SceneBatch:
        """All scenes as one batch (shards concatenated without validating scene by scene)."""
        if not self.num_scenes:
            raise CosimError(f"client {self.id!r} has no scenes yet")
        if self._memory or len(self._shards) != 1:
            return collate(self.scenes())
        return load_batch(self.shard_paths[0])

    def tracks(self) -> Any:
        """The raw tracks on disk as a pandas DataFrame (columns: step, time, track, type,
        x, y, heading, is_ego)."""
        import pandas as pd

        if self.root is None or not self._track_parts:
            return pd.DataFrame(columns=["step", "time", "track", "type", "x", "y", "heading", "is_ego"])
        return pd.concat([pd.read_parquet(self.root / p) for p in self._track_parts], ignore_index=True)

    # ------------------------------------------------------------------ writing

    def add(self, scenes: Sequence[Scene]) -> None:
        self._memory.extend(scenes)

    def mark_left(self, time: float) -> None:
        """The ego left the network at SUMO ``time``: the client is no longer available."""
        self.available, self.left_at = False, float(time)

    def add_rows(self, rows: Mapping[str, np.ndarray]) -> None:
        """Raw track rows to write at the next flush (only kept with a root)."""
        if self.root is not None and len(rows["step"]):
            self._pending_rows.append(dict(rows))

    def flush(self) -> None:
        """Write the new scenes and tracks, then the manifest (no-op without a root)."""
        if self.root is None:
            return
        self.root.mkdir(parents=True, exist_ok=True)
        if self._memory:
            name = f"scenes-{len(self._shards):05d}.npz"
            save_scenes(self.root / name, self._memory)
            ts = [s.timestamp for s in self._memory]
            self._shards.append({"file": name, "count": len(self._memory), "t_min": min(ts), "t_max": max(ts)})
            self._num_flushed += len(self._memory)
            self._memory = []
        if self._pending_rows:
            name = f"tracks-{len(self._track_parts):05d}.parquet"
            _write_parquet(self.root / name, self._pending_rows)
            self._track_parts.append(name)
            self._pending_rows = []
        manifest = self._manifest()
        if manifest != self._written:  # unchanged datasets (egos long gone) are not rewritten
            atomic_write_text(self.root / MANIFEST, json.dumps(manifest, indent=1))
            self._written = manifest

    def _manifest(self) -> dict[str, Any]:
        return {
            "format": DATASET_FORMAT,
            "ego": self.id,
            "source": self.source,
            "scenario": self.scenario,
            "num_scenes": self._num_flushed,
            "available": self.available,
            "joined_at": self.joined_at,
            "left_at": self.left_at,
            "shards": [dict(s) for s in self._shards],
            "tracks": list(self._track_parts),
        }

    @classmethod
    def open(cls, root: str | Path) -> LocalDataset:
        """A dataset folder written by a fleet (read-only use)."""
        root = Path(root)
        path = root / MANIFEST
        try:
            data = json.loads(path.read_text())
        except FileNotFoundError:
            raise CosimError(f"{root}: not a recorded dataset (no {MANIFEST})") from None
        except (OSError, json.JSONDecodeError) as exc:
            raise CosimError(f"{path}: unreadable manifest ({exc})") from exc
        _check_format(path, data, DATASET_FORMAT)
        ds = cls(data["ego"], data["source"], root, joined_at=data.get("joined_at", 0.0), scenario=data.get("scenario", ""))
        ds.left_at = data.get("left_at")
        ds.available = bool(data.get("available", False))
        ds._written = data
        ds._shards = list(data["shards"])
        ds._track_parts = list(data["tracks"])
        ds._num_flushed = int(sum(s["count"] for s in ds._shards))
        return ds


def _check_format(path: Path, data: Mapping[str, Any], expected: str) -> None:
    found = data.get("format")
    if found in _OLD_FORMATS:
        raise CosimError(
            f"{path}: recorded by an older fltp (format {found!r}: scene frames from displacements, "
            f"unfiltered jumps); re-simulate with `fltp simulate`"
        )
    if found != expected:
        raise CosimError(f"{path}: field 'format' is {found!r}, expected {expected!r}")


def _write_parquet(path: Path, parts: list[dict[str, np.ndarray]]) -> None:
    import pyarrow as pa
    import pyarrow.parquet as pq

    cols = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    names = [t.value for t in OBJECT_TYPES]
    table = pa.table(
        {
            "step": pa.array(cols["step"], pa.int64()),
            "time": pa.array(cols["time"], pa.float64()),
            "track": pa.array(cols["track"], pa.string()).dictionary_encode(),
            "type": pa.DictionaryArray.from_arrays(pa.array(cols["type"].astype(np.int32)), pa.array(names)),
            "x": pa.array(cols["x"], pa.float64()),
            "y": pa.array(cols["y"], pa.float64()),
            "heading": pa.array(cols["heading"], pa.float32()),
            "is_ego": pa.array(cols["is_ego"], pa.bool_()),
        }
    )
    with atomic_path(path) as tmp:
        pq.write_table(table, tmp, compression="zstd")


def write_fleet_manifest(root: Path, info: Mapping[str, Any], egos: Sequence[LocalDataset]) -> None:
    data = dict(info)
    data["format"] = FLEET_FORMAT
    data["egos"] = {ds.id: ds.root.name if ds.root else None for ds in egos}
    atomic_write_text(root / FLEET_MANIFEST, json.dumps(data, indent=1))


def open_recording(root: str | Path) -> dict[str, LocalDataset]:
    """A recorded folder (``fltp simulate --out DIR``) as clients: ego id -> dataset.

    Ego folders are found through ``fleet.json``, or by their manifests when it is missing
    (a crash before the first fleet manifest). A folder without ``dataset.json`` (an ego
    whose first write did not finish) is skipped with a :class:`RecordingWarning` naming it.
    """
    root = Path(root)
    if not root.is_dir():
        raise CosimError(f"{root}: no such recording folder")
    folders: list[Path]
    fleet = root / FLEET_MANIFEST
    if fleet.is_file():
        try:
            data = json.loads(fleet.read_text())
        except (OSError, json.JSONDecodeError) as exc:
            raise CosimError(f"{fleet}: unreadable fleet manifest ({exc})") from exc
        _check_format(fleet, data, FLEET_FORMAT)
        folders = [root / name for name in data.get("egos", {}).values() if name]
        # egos that joined after the last fleet manifest
        known = set(folders)
        folders += [p.parent for p in sorted(root.glob(f"*/{MANIFEST}")) if p.parent not in known]
    else:
        folders = [p.parent for p in sorted(root.glob(f"*/{MANIFEST}"))]
    listed = set(folders)
    for folder in [*folders, *sorted(p for p in root.iterdir() if p.is_dir() and p not in listed)]:
        if not (folder / MANIFEST).is_file():
            warnings.warn(
                f"{folder}: no {MANIFEST}, so this ego folder is skipped (its first write did not finish; "
                f"re-simulate to include it)",
                RecordingWarning,
                stacklevel=2,
            )
    folders = [f for f in folders if (f / MANIFEST).is_file()]
    if not folders:
        raise CosimError(f"{root}: holds no recorded datasets (no */{MANIFEST})")
    out = {}
    for folder in folders:
        ds = LocalDataset.open(folder)
        out[ds.id] = ds
    return out


def recording_fingerprint(root: str | Path) -> str:
    """A short hash of a recording's ego manifests (ids, sizes, shards): two folders with
    the same fingerprint hold the same datasets."""
    import hashlib

    root = Path(root)
    h = hashlib.sha256()
    for path in sorted(root.glob(f"*/{MANIFEST}")):
        h.update(f"{path.parent.name}\x1f".encode())
        h.update(path.read_bytes())
    return h.hexdigest()[:16]
