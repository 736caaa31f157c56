"""The run directory: ``rounds.csv``, ``manifest.json`` and ``checkpoints/``.

``rounds.csv`` has one row per round (round 0 holds the initial model's validation metrics
when evaluation is on). List-valued columns (candidates, their values, selected clients,
their sizes, failures) hold JSON, so :func:`read_rounds` gives them back as lists/dicts;
plain ``pandas.read_csv`` reads the file too. Every file is written atomically.

The checkpoint's format is the engine's (:mod:`fltp.fl.engine.checkpoint`). A folder is an fltp run directory when its ``manifest.json``
says so (or, before the first manifest, when it has ``config.toml`` and fltp's lock file);
fltp writes into no other non-empty folder.
"""

from __future__ import annotations

import csv
import io
import json
import logging
import os
import platform
import sys
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

from fltp.model import atomic_write_text
from fltp.model.locks import LOCK_FILE, claimed_folder, is_locked_here
from fltp.model.scene_io import is_temp_file, remove_stale_temp_files

from ..engine.checkpoint import RunDirError, checkpoint_path
from ..engine.records import COLUMNS, JSON_COLUMNS, OLD_BYTE_COLUMNS

log = logging.getLogger(__name__)

ROUNDS_FILE = "rounds.csv"
MANIFEST_FILE = "manifest.json"
CONFIG_FILE = "config.toml"
RUN_FORMAT = "fltp-fl-run-v1"


def _cell(value: Any) -> Any:
    if isinstance(value, (list, tuple, dict)):
        return json.dumps(value)
    if value is None:
        return ""
    return value


def write_rounds(run_dir: str | os.PathLike[str], rows: Sequence[Mapping[str, Any]]) -> None:
    buf = io.StringIO()
    extra = sorted({k for r in rows for k in r} - set(COLUMNS))
    writer = csv.DictWriter(buf, fieldnames=[*COLUMNS, *extra], lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: _cell(v) for k, v in row.items()})
    atomic_write_text(Path(run_dir) / ROUNDS_FILE, buf.getvalue())


def read_rounds(run_dir: str | os.PathLike[str]):
    """``rounds.csv`` as a pandas DataFrame with the JSON columns decoded (and an older
    run's byte columns under the current names)."""
    import pandas as pd

    df = pd.read_csv(Path(run_dir) / ROUNDS_FILE)
    for old, new in OLD_BYTE_COLUMNS.items():  # an older run's file: its rows fill the current column
        if old in df:
            df[new] = df[new].fillna(df[old]) if new in df else df[old]
            df = df.drop(columns=old)
    for col in JSON_COLUMNS:
        if col in df:
            df[col] = df[col].map(lambda s: json.loads(s) if isinstance(s, str) and s else [])
    return df


def cpu_model() -> str:
    """The CPU's model name (speeds differ by CPU kind, so results record it)."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def package_versions() -> dict[str, str]:
    from importlib.metadata import PackageNotFoundError, version

    out = {"python": sys.version.split()[0], "platform": platform.platform(), "cpu": cpu_model()}
    for name in ("fltp", "torch", "numpy", "pandas", "libsumo", "flwr"):
        try:
            out[name] = version(name)
        except PackageNotFoundError:
            out[name] = "unknown"
    out["git_revision"] = git_revision()
    return out


def git_revision() -> str:
    """The source checkout's commit (with ``+dirty`` for uncommitted changes), or "unknown"
    for an installed copy that is not a git checkout."""
    import subprocess

    source = Path(__file__).resolve().parent
    try:
        rev = subprocess.run(["git", "rev-parse", "HEAD"], cwd=source, capture_output=True, text=True, timeout=5)
        if rev.returncode != 0:
            return "unknown"
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=source,
                               capture_output=True, text=True, timeout=5)
        return rev.stdout.strip() + ("+dirty" if dirty.stdout.strip() else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


@dataclass
class RunManifest:
    """``manifest.json``: what made a run (config, strategy, seeds, start weights, model,
    precision, data fingerprints, package versions) and how far it got (``status``,
    ``resumed``); keys other writers add (the Flower ServerApp's ``runtime``) stay in
    :attr:`extra` as they are."""

    config: dict[str, Any]
    format: str = RUN_FORMAT
    created: str = ""
    status: str = "running"
    strategy: dict[str, Any] = field(default_factory=dict)
    seeds: dict[str, Any] = field(default_factory=dict)
    #: where w_0 came from ([fl] init); None for a fresh model
    init: dict[str, Any] | None = None
    model: dict[str, Any] = field(default_factory=dict)
    precision: dict[str, Any] = field(default_factory=dict)
    data: dict[str, Any] = field(default_factory=dict)
    versions: dict[str, Any] = field(default_factory=dict)
    privacy: dict[str, Any] | None = None
    resumed: list[dict[str, Any]] = field(default_factory=list)
    extra: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def from_dict(cls, doc: Mapping[str, Any]) -> RunManifest:
        known = {f.name for f in fields(cls)} - {"extra"}
        return cls(**{k: v for k, v in doc.items() if k in known},
                   extra={k: v for k, v in doc.items() if k not in known})

    @classmethod
    def read(cls, run_dir: str | os.PathLike[str]) -> RunManifest:
        return cls.from_dict(read_manifest(run_dir))

    def to_dict(self) -> dict[str, Any]:
        doc = {f.name: getattr(self, f.name) for f in fields(self) if f.name != "extra"}
        if self.privacy is None:
            del doc["privacy"]
        if not self.resumed:
            del doc["resumed"]
        return {**doc, **self.extra}


def write_manifest(run_dir: str | os.PathLike[str], manifest: Mapping[str, Any] | RunManifest) -> None:
    doc = manifest.to_dict() if isinstance(manifest, RunManifest) else manifest
    atomic_write_text(Path(run_dir) / MANIFEST_FILE, json.dumps(doc, indent=2, sort_keys=True, default=str) + "\n")


def read_manifest(run_dir: str | os.PathLike[str]) -> dict[str, Any]:
    path = Path(run_dir) / MANIFEST_FILE
    try:
        manifest = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise RunDirError(f"{path}: not valid JSON ({exc}); restore it from a backup or start a new run") from exc
    if not isinstance(manifest, dict):
        raise RunDirError(f"{path}: not an fltp run manifest (a JSON object); restore it or start a new run")
    return manifest


def is_run_dir(folder: str | os.PathLike[str]) -> bool:
    """Whether ``folder`` is (the start of) an fltp run directory."""
    folder = Path(folder)
    try:
        manifest = json.loads((folder / MANIFEST_FILE).read_text())
        if isinstance(manifest, dict) and manifest.get("format") == RUN_FORMAT:
            return True
    except (OSError, ValueError):
        pass
    return (folder / CONFIG_FILE).is_file() and (folder / LOCK_FILE).is_file()


# ----------------------------------------------------------------------------- the folder


def check_out_dir(out: str | os.PathLike[str], resume: bool) -> None:
    """Refuse a folder fltp must not write into, before anything is written.

    A new run needs a new or empty folder (what a run killed before its first file was
    complete leaves, its lock file and the temporary files of interrupted writes, counts as
    empty); ``resume`` needs a run directory whose progress is intact."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise RunDirError(f"{out}: exists and is not a folder; choose another --out")
    if resume:
        if not (out / CONFIG_FILE).is_file():
            raise RunDirError(f"{out}: not an fltp run directory (no {CONFIG_FILE}); check the path given to --resume")
        ckpt = checkpoint_path(out)
        if not ckpt.is_file() and (out / ROUNDS_FILE).is_file():
            raise RunDirError(
                f"{ckpt}: missing, but {out / ROUNDS_FILE} records finished rounds; resuming would start over and "
                "lose them: restore the checkpoint, or start a new run with another --out"
            )
        return
    if not out.exists() or _holds_nothing(out):
        return
    if is_run_dir(out):
        raise RunDirError(f"{out}: already holds a run; use --resume {out} to continue it, or choose another --out")
    raise RunDirError(
        f"{out}: not empty and not an fltp run directory; fltp writes only into a new or empty folder "
        "so as not to touch your files: choose another --out"
    )


@contextmanager
def open_run_dir(out: str | os.PathLike[str], resume: bool) -> Iterator[Path]:
    """Check ``out`` (:func:`check_out_dir`), create it and hold its lock for the block.

    A second writer fails with the holder's pid; if the block fails before writing anything,
    the folders this created are removed again, so a refusal leaves the disk as it was.
    Re-entrant: inside a block already holding ``out``, it checks nothing again."""
    out = Path(out)
    if is_locked_here(out):
        yield out
        return
    with claimed_folder(out, "run directory", lambda: check_out_dir(out, resume)):
        if not resume:
            clean_stale_files(out)  # a killed start's half-written files, if any: nothing else is here
        yield out


def _holds_nothing(out: Path) -> bool:
    """Whether ``out`` holds nothing but what a run killed before its first complete file
    leaves: the lock file and, beside it, temporary files of interrupted writes. Without the
    lock file, a ``.name.tmp`` is somebody else's and the folder is not empty."""
    rest = [p for p in out.iterdir() if p.name != LOCK_FILE]
    return not rest or ((out / LOCK_FILE).is_file()
                        and all(map(is_temp_file, rest)))


def clean_stale_files(run_dir: str | os.PathLike[str]) -> None:
    """Remove temporary files that a killed writer left (call while holding the lock)."""
    stale = remove_stale_temp_files(run_dir)
    if stale:
        log.info("%s: removed %d stale temporary file(s) of an interrupted write", run_dir, len(stale))


def config_changes(old: Mapping[str, Any], new: Mapping[str, Any], resumable: frozenset[str] = frozenset()) -> list[str]:
    """The keys (``name``, ``model.dropout``, ``cosim.seed``) whose values differ between two
    config documents, as ``key (old -> new)``, leaving out the ``resumable`` dotted keys."""
    flat_old, flat_new = _flatten(old), _flatten(new)
    return [
        f"{key} ({flat_old.get(key)!r} -> {flat_new.get(key)!r})"
        for key in sorted(set(flat_old) | set(flat_new))
        if key not in resumable and flat_old.get(key) != flat_new.get(key)
    ]


def _flatten(doc: Mapping[str, Any]) -> dict[str, Any]:
    """Top-level keys, and the tables' keys as ``table.key``."""
    out: dict[str, Any] = {}
    for key, value in doc.items():
        if isinstance(value, Mapping):
            out.update({f"{key}.{k}": _normal(v) for k, v in value.items()})
        else:
            out[key] = _normal(value)
    return out


def _normal(value: Any) -> Any:
    """Tuples as lists (TOML has only arrays), so a round trip through config.toml is no change."""
    if isinstance(value, (list, tuple)):
        return [_normal(v) for v in value]
    if isinstance(value, Mapping):
        return {k: _normal(v) for k, v in value.items()}
    return value
