"""Scene shards on disk, and atomic writes.

A shard is one ``.npz`` file holding many scenes packed as a :class:`SceneBatch` (a handful
of arrays, not one file per scene), so a client's local dataset is a few files that load
fast. Every write goes to a temporary file in the same folder and is renamed into place, so
a crash leaves either the old file or the new one, never half of one.
"""

from __future__ import annotations

import io
import json
import os
import re
import tempfile
import zipfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator, Sequence

import numpy as np
import torch

from .scene import Scene, SceneBatch, SceneError, collate

SHARD_FORMAT = "fltp-scenes-v1"
#: temporary files of :func:`atomic_path` are ``.NAME.XXXXXXXX.tmp`` beside the target
TEMP_SUFFIX = ".tmp"


def slug(text: object) -> str:
    """A file-name-safe form of a label, a level or a scene id (a SUMO scene id holds ``/``)."""
    out = re.sub(r"[^A-Za-z0-9.=+-]+", "-", str(text)).strip("-")
    return out or "x"


def current_umask() -> int:
    """The process's umask, read without changing it where Linux tells it (``/proc``)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("Umask:"):
                return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


@contextmanager
def atomic_path(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success it replaces ``path`` atomically.

    The temporary file gets the mode a plain ``open()`` would give (0666 minus the umask),
    not ``mkstemp``'s 0600, so shared caches and run folders stay readable to others."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=TEMP_SUFFIX, dir=path.parent)
    try:
        os.fchmod(fd, 0o666 & ~current_umask())
    finally:
        os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        with open(tmp_path, "rb+") as f:
            os.fsync(f.fileno())
        os.replace(tmp_path, path)
    except OSError as exc:
        if exc.filename is None and exc.errno is not None:  # a bare write error: name the file
            raise type(exc)(exc.errno, exc.strerror, str(path)) from exc
        raise
    finally:
        tmp_path.unlink(missing_ok=True)


def atomic_write_text(path: str | os.PathLike[str], text: str) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(text)


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes) -> None:
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)


def atomic_torch_save(path: str | os.PathLike[str], obj: object) -> None:
    """``torch.save`` to memory, then an atomic plain write: a full disk or a read-only folder
    then raises ``OSError`` with its errno and the file name, not torch's C++ writer error."""
    buf = io.BytesIO()
    torch.save(obj, buf)
    atomic_write_bytes(path, buf.getvalue())


def is_temp_file(path: Path) -> bool:
    """Whether ``path`` is named as :func:`atomic_path`'s temporary files (``.name.XXXX.tmp``)."""
    return path.is_file() and path.name.startswith(".") and path.name.endswith(TEMP_SUFFIX)


def remove_stale_temp_files(folder: str | os.PathLike[str]) -> list[Path]:
    """Delete the temporary files that writers killed mid-write left under ``folder``.

    Only safe while no other process writes there (hold the folder's lock)."""
    stale = [p for p in Path(folder).rglob(f".*{TEMP_SUFFIX}") if is_temp_file(p)]
    for p in stale:
        p.unlink(missing_ok=True)
    return stale


def save_scenes(path: str | os.PathLike[str], scenes: Sequence[Scene]) -> None:
    """Write scenes as one shard (atomically)."""
    batch = collate(scenes)
    arrays = {
        name: getattr(batch, name).numpy()
        for name in (
            "positions", "padding_mask", "bos_mask", "rotate_angles", "lane_positions", "lane_vectors",
            "is_intersections", "turn_directions", "traffic_controls", "lane_actor_index",
            "agent_index", "av_index", "agent_ptr", "lane_ptr", "origin", "theta", "timestamp",
        )
    }
    header = {"format": SHARD_FORMAT, "scene_ids": batch.scene_ids, "sources": batch.sources, "metas": batch.metas}
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as f:
            np.savez(f, header=np.array(json.dumps(header)), **arrays)


def load_batch(path: str | os.PathLike[str]) -> SceneBatch:
    """Read a shard as one batch."""
    try:
        with np.load(path, allow_pickle=False) as data:
            header = json.loads(str(data["header"]))
            arrays = {k: torch.from_numpy(data[k]) for k in data.files if k != "header"}
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile, json.JSONDecodeError) as exc:
        raise SceneError(f"{path}: not a readable scene shard ({type(exc).__name__}: {exc}); it may be truncated: re-create it") from exc
    if header.get("format") != SHARD_FORMAT:
        raise SceneError(f"{path}: field 'format' is {header.get('format')!r}, expected {SHARD_FORMAT!r}")
    counts = arrays["agent_ptr"][1:] - arrays["agent_ptr"][:-1]
    lane_counts = arrays["lane_ptr"][1:] - arrays["lane_ptr"][:-1]
    scenes = torch.arange(len(counts))
    return SceneBatch(
        **arrays,
        agent_batch=torch.repeat_interleave(scenes, counts),
        lane_batch=torch.repeat_interleave(scenes, lane_counts),
        scene_ids=tuple(header["scene_ids"]),
        sources=tuple(header["sources"]),
        metas=tuple(header["metas"]),
    )


def load_scenes(path: str | os.PathLike[str]) -> list[Scene]:
    """Read a shard back into validated scenes."""
    return load_batch(path).split()
