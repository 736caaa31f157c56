"""One writer per folder: an exclusive ``fcntl.flock`` on a lock file inside it.

A run, a study or a recording folder is written by one process at a time; a second
writer fails at once with a one-line error naming the holder's pid. The lock is an
open file description, so the kernel releases it when the holder exits, even on SIGKILL;
the lock file itself stays (removing it would race with a process about to lock it).
Locks are re-entrant within a process, so nested helpers (``fltp run`` around the federated
run it starts) can each hold the folder.
"""

from __future__ import annotations

import fcntl
import os
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

from .errors import FltpError

LOCK_FILE = ".fltp.lock"

# this process's held locks: resolved folder -> [fd, depth]
_held: dict[Path, list[int]] = {}


class FolderLocked(FltpError):
    """Another process holds the folder's lock."""


def lock_holder(folder: str | os.PathLike[str], name: str = LOCK_FILE) -> str:
    """The pid recorded in the folder's lock file ("unknown" if unreadable)."""
    try:
        return (Path(folder) / name).read_text().strip() or "unknown"
    except OSError:
        return "unknown"


def is_locked_here(folder: str | os.PathLike[str]) -> bool:
    """Whether this process holds ``folder``'s lock."""
    return Path(folder).resolve() in _held


def probe_lock(folder: str | os.PathLike[str], what: str = "run directory", name: str = LOCK_FILE) -> None:
    """Raise :class:`FolderLocked` if another process holds ``folder``'s lock; writes nothing."""
    path = Path(folder) / name
    try:
        fd = os.open(path, os.O_RDONLY)
    except FileNotFoundError:
        return
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        raise _locked(Path(folder), what, name) from None
    finally:
        os.close(fd)


def _locked(folder: Path, what: str, name: str) -> FolderLocked:
    return FolderLocked(
        f"{folder}: this {what} is in use by fltp process {lock_holder(folder, name)} (lock file {folder / name}); "
        "wait for it to finish or stop it, or choose another folder"
    )


@contextmanager
def exclusive_lock(folder: str | os.PathLike[str], what: str = "run directory", name: str = LOCK_FILE) -> Iterator[Path]:
    """Hold ``folder/name`` exclusively for the ``with`` block (``folder`` must exist).

    Raises :class:`FolderLocked` naming the holder's pid when another process has it; the
    lock file is then left as it was."""
    folder = Path(folder)
    key = folder.resolve()
    if key in _held:
        _held[key][1] += 1
        try:
            yield folder / name
        finally:
            _held[key][1] -= 1
        return
    path = folder / name
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o666)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(fd)
        raise _locked(folder, what, name) from None
    try:
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()}\n".encode())
        _held[key] = [fd, 1]
        yield path
    finally:
        _held.pop(key, None)
        os.close(fd)


@contextmanager
def claimed_folder(folder: str | os.PathLike[str], what: str, check: Callable[[], None]) -> Iterator[Path]:
    """Create ``folder`` and hold its lock for the block, for a writer that must find it fit
    (``check`` raises to refuse): a running writer is named first, and ``check`` runs before
    and again under the lock (a writer may have come and gone in between). If the block fails
    before writing anything, the lock file and the folders this made are removed again, so a
    refusal leaves the disk as it was."""
    folder = Path(folder)
    if (folder / LOCK_FILE).is_file():
        probe_lock(folder, what)
    check()
    created = [p for p in (folder, *folder.parents) if not p.exists()]
    had_lock = (folder / LOCK_FILE).exists()
    folder.mkdir(parents=True, exist_ok=True)
    try:
        with exclusive_lock(folder, what):
            check()
            yield folder
    except BaseException:
        if not [p for p in folder.iterdir() if p.name != LOCK_FILE]:
            if not had_lock:
                (folder / LOCK_FILE).unlink(missing_ok=True)
            for p in created:  # deepest first
                try:
                    p.rmdir()
                except OSError:
                    break
        raise
