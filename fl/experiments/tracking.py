"""A run's rounds in TensorBoard and MLflow, as it goes: where researchers already watch runs.

Off by default. ``[tracking] tensorboard = true`` writes event files into the run directory's
``tensorboard/`` (so ``tensorboard --logdir runs/`` finds every run below, live); a folder
instead writes the run into ``FOLDER/RUN_NAME``. ``[tracking] mlflow = URI`` logs to that
tracking server or, with a ``file:`` URI, a local store that needs none. Both need
``pip install 'fltp[tracking]'``.

A :class:`Tracker` is a round callback of the server loop: each round's ``rounds.csv`` row
goes out when it is written. Every numeric column is a scalar at step = round (under the
column's own name, so a tracker's curve and ``rounds.csv`` agree value by value), constant
velocity's round-0 reference is repeated every round as a line of its own, the selected
clients' sizes and the candidates' reported values are histograms (TensorBoard), and at the
end come the config as hyperparameters, how often each client trained and the report's
plots. A study nests one run per study run under a run of its own, tagged with cell, seed
and label. Tracking does not change what a run computes: a resume may switch it on or off.
"""

from __future__ import annotations

import json
import logging
import math
import os
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from fltp.model import FltpError, atomic_write_text, require_extra

log = logging.getLogger(__name__)

TRACKING_KEYS = ("tensorboard", "mlflow", "experiment", "run_name", "parent", "tags")
#: ``[tracking] tensorboard = true``: event files in the run directory's own sub-folder
IN_RUN_DIR = "run"
TENSORBOARD_DIR = "tensorboard"
#: the MLflow run a run directory logs to, so a resumed run goes on logging to the same one
STATE_FILE = "tracking.json"
DEFAULT_EXPERIMENT = "fltp"
#: how long a tracking server may take to answer the check before the run starts
CHECK_TIMEOUT_S = 5


@dataclass(frozen=True)
class TrackingConfig:
    """``[tracking]``: where a run's rounds go besides ``rounds.csv``."""

    tensorboard: str = ""  # "" off; "run" (= true): RUN/tensorboard; else a log folder, the run in FOLDER/run_name
    mlflow: str = ""  # an MLflow tracking URI ("" off); file:PATH needs no server
    experiment: str = ""  # the MLflow experiment (default "fltp")
    run_name: str = ""  # default: the run directory's name
    parent: str = ""  # an MLflow run id to nest this run under (set by studies)
    tags: Mapping[str, str] = field(default_factory=dict)

    @classmethod
    def from_dict(cls, table: Mapping[str, Any]) -> TrackingConfig:
        for key in table:
            if key not in TRACKING_KEYS:
                raise ValueError(f"unknown key {key!r} in [tracking] (valid: {', '.join(TRACKING_KEYS)})")
        doc = dict(table)
        board = doc.get("tensorboard", "")
        if isinstance(board, bool):
            doc["tensorboard"] = IN_RUN_DIR if board else ""
        for key in ("tensorboard", "mlflow", "experiment", "run_name", "parent"):
            if not isinstance(doc.get(key, ""), str):
                raise ValueError(f"[tracking] {key} = {doc[key]!r}: expected a string"
                                 + (" or true/false" if key == "tensorboard" else ""))
        tags = doc.get("tags", {})
        if not isinstance(tags, Mapping):
            raise ValueError(f"[tracking] tags = {tags!r}: expected a table of names to strings")
        doc["tags"] = {str(k): str(v) for k, v in tags.items()}
        return cls(**doc)

    @property
    def enabled(self) -> bool:
        return bool(self.tensorboard or self.mlflow)

    def to_dict(self) -> dict[str, Any]:
        return {k: (dict(v) if isinstance(v, Mapping) else v) for k, v in asdict(self).items()}


def add_tracking_args(parser: Any) -> None:
    """``--tensorboard [DIR]`` and ``--mlflow URI``, as on train, run, study and demo."""
    parser.add_argument("--tensorboard", nargs="?", const=IN_RUN_DIR, metavar="DIR",
                        help="log every round to TensorBoard: into each run directory's tensorboard/, or into DIR "
                             "(same as [tracking] tensorboard; needs fltp[tracking])")
    parser.add_argument("--mlflow", metavar="URI",
                        help="log every round to the MLflow tracking server at URI, or a local store (file:PATH) "
                             "(same as [tracking] mlflow; needs fltp[tracking])")


def tracking_table(args: Any) -> dict[str, str]:
    """The [tracking] keys that ``--tensorboard`` and ``--mlflow`` set."""
    return {k: v for k in ("tensorboard", "mlflow") if (v := getattr(args, k, None))}


def check_tracking(config: TrackingConfig) -> None:
    """Refuse, before the run writes anything, a tracker that is not installed or a tracking
    server that does not answer (in one line)."""
    if config.tensorboard:
        require_extra("tensorboard", "tracking", "[tracking] tensorboard")
    if config.mlflow:
        require_extra("mlflow", "tracking", "[tracking] mlflow")
        if config.mlflow.startswith("file:"):  # MLflow 3 keeps its file store behind an opt-in: asking for one is it
            os.environ.setdefault("MLFLOW_ALLOW_FILE_STORE", "true")
        os.environ.setdefault("MLFLOW_HTTP_REQUEST_MAX_RETRIES", "0")
        os.environ.setdefault("MLFLOW_HTTP_REQUEST_TIMEOUT", str(CHECK_TIMEOUT_S))
        from mlflow import MlflowClient

        try:
            MlflowClient(tracking_uri=config.mlflow).search_experiments(max_results=1)
        except Exception as exc:  # noqa: BLE001 - any failure to answer is the same refusal
            reason = str(exc).splitlines()[0][:200] if str(exc) else type(exc).__name__
            raise FltpError(f"[tracking] mlflow = {config.mlflow!r}: the tracking server does not answer ({reason}); "
                            "start it, or log to a local store with a file: URI") from exc


def _scalars(row: Mapping[str, Any]) -> dict[str, float]:
    """The numeric cells of a round row (not the round itself, flags or JSON cells)."""
    out = {}
    for key, value in row.items():
        if key == "round" or isinstance(value, bool) or not isinstance(value, (int, float)):
            continue
        if math.isfinite(float(value)):
            out[key] = float(value)
    return out


def _flat(doc: Mapping[str, Any], prefix: str = "") -> dict[str, str]:
    out: dict[str, str] = {}
    for key, value in doc.items():
        name = f"{prefix}{key}"
        if isinstance(value, Mapping):
            out.update(_flat(value, f"{name}."))
        else:
            out[name] = json.dumps(value) if isinstance(value, (list, tuple)) else str(value)
    return out


class _TensorBoard:
    def __init__(self, logdir: Path) -> None:
        from torch.utils.tensorboard import SummaryWriter

        self.writer = SummaryWriter(log_dir=str(logdir))

    def round(self, step: int, scalars: Mapping[str, float], histograms: Mapping[str, Sequence[float]]) -> None:
        for key, value in scalars.items():
            self.writer.add_scalar(key, value, step)
        for key, values in histograms.items():
            self.writer.add_histogram(key, np.asarray(values), step)
        self.writer.flush()

    def finish(self, params: Mapping[str, str], participation: Mapping[str, int], images: Sequence[Path]) -> None:
        import matplotlib.image

        self.writer.add_text("config", "\n".join(f"    {k} = {v}" for k, v in params.items()))
        if participation:
            table = "| client | rounds trained |\n|---|---|\n" + "\n".join(f"| {c} | {n} |" for c, n in participation.items())
            self.writer.add_text("participation", table)
        for path in images:
            self.writer.add_image(f"plots/{path.stem}", matplotlib.image.imread(str(path))[..., :3], dataformats="HWC")
        self.writer.close()


def _read_state(folder: Path) -> dict[str, Any]:
    """``folder/tracking.json``, or nothing yet."""
    try:
        return dict(json.loads((folder / STATE_FILE).read_text()))
    except (OSError, ValueError):
        return {}


def _mlflow_run(config: TrackingConfig, state: dict[str, Any], name: str, tags: Mapping[str, str]) -> tuple[Any, str, bool]:
    """(client, run id, made now): the MLflow run ``state`` names for this URI (a resume goes
    on in it), else a new one in the config's experiment, recorded in ``state``."""
    from mlflow import MlflowClient

    client = MlflowClient(tracking_uri=config.mlflow)
    if state.get("mlflow_uri") == config.mlflow and state.get("mlflow_run_id"):
        return client, str(state["mlflow_run_id"]), False
    experiment = config.experiment or DEFAULT_EXPERIMENT
    found = client.get_experiment_by_name(experiment)
    experiment_id = found.experiment_id if found else client.create_experiment(experiment)
    run_id = client.create_run(experiment_id, run_name=name, tags=dict(tags)).info.run_id
    state.update(mlflow_uri=config.mlflow, mlflow_run_id=run_id)
    return client, run_id, True


def _log_params(client: Any, run_id: str, params: Mapping[str, str]) -> None:
    """``params`` in batches of MLflow's limit (100), each value cut to its 6,000 characters."""
    from mlflow.entities import Param

    batch = [Param(k, v[:6000]) for k, v in params.items()]
    for i in range(0, len(batch), 100):
        client.log_batch(run_id, params=batch[i:i + 100])


class _Mlflow:
    def __init__(self, config: TrackingConfig, name: str, state: dict[str, Any]) -> None:
        tags = {**config.tags, **({"mlflow.parentRunId": config.parent} if config.parent else {})}
        self.client, self.run_id, made = _mlflow_run(config, state, name, tags)
        if not made:
            self.client.update_run(self.run_id, status="RUNNING")  # a resumed run goes on in its MLflow run

    def round(self, step: int, scalars: Mapping[str, float], histograms: Mapping[str, Sequence[float]]) -> None:
        from mlflow.entities import Metric

        metrics = [Metric(k, v, 0, step) for k, v in scalars.items()]
        for i in range(0, len(metrics), 1000):  # MLflow takes at most 1,000 metrics a batch
            self.client.log_batch(self.run_id, metrics=metrics[i:i + 1000])

    def finish(self, params: Mapping[str, str], participation: Mapping[str, int], images: Sequence[Path]) -> None:
        logged = self.client.get_run(self.run_id).data.params
        _log_params(self.client, self.run_id, {k: v for k, v in params.items() if k not in logged})  # each once
        if participation:
            self.client.log_dict(self.run_id, dict(participation), "participation.json")
        for path in images:
            self.client.log_artifact(self.run_id, str(path), "plots")
        self.client.set_terminated(self.run_id)


def study_run(config: TrackingConfig, folder: Path, name: str, params: Mapping[str, Any]) -> str:
    """The id of the MLflow run that a study's runs nest under: made once, with the study's
    spec as parameters, and kept in ``folder/tracking.json`` for resumes."""
    check_tracking(config)
    state = _read_state(folder)
    client, run_id, made = _mlflow_run(config, state, name, {"fltp.study": name})
    if made:
        _log_params(client, run_id, _flat(params))
        atomic_write_text(folder / STATE_FILE, json.dumps(state))
    return run_id


class Tracker:
    """Sends a run's rounds to the trackers of ``config``. The sinks open at the first round
    (after the run's own checks, so a refused run leaves no event file or MLflow run);
    ``tracking.json`` in the run directory keeps the MLflow run and the last round sent, so a
    resumed run goes on where it stopped and sends no round twice."""

    def __init__(self, config: TrackingConfig, run_dir: str | os.PathLike[str], params: Mapping[str, Any]) -> None:
        self.config = config
        self.run_dir = Path(run_dir)
        self.name = config.run_name or self.run_dir.name
        self.params = _flat(params)
        self.reference: dict[str, float] = {}
        self.state: dict[str, Any] = {}
        self.sinks: list[Any] | None = None

    def _open(self) -> list[Any]:
        if self.sinks is None:
            self.state = _read_state(self.run_dir)
            sinks: list[Any] = []
            if self.config.tensorboard:
                root = self.config.tensorboard
                sinks.append(_TensorBoard(self.run_dir / TENSORBOARD_DIR if root == IN_RUN_DIR else Path(root) / self.name))
            if self.config.mlflow:
                sinks.append(_Mlflow(self.config, self.name, self.state))
            self.sinks = sinks
        return self.sinks

    @property
    def sent_through(self) -> int:
        """The last round sent (-1: none yet)."""
        return int(self.state.get("sent_through", -1))

    def __call__(self, record: Any) -> None:
        """The server loop's round callback (a :class:`~fltp.fl.engine.records.RoundRecord`): rounds.csv
        already holds the round, and the rows before it that were not sent (round 0's)."""
        if self.sinks is None:  # this process's first round: catch up from rounds.csv
            from .run_dir import read_rounds

            self._open()
            for row in read_rounds(self.run_dir).to_dict("records"):  # NaN cells: no scalar, no histogram
                if int(row["round"]) >= record.round:
                    continue
                if int(row["round"]) > self.sent_through:
                    self.log_row(row)
                else:  # sent before a resume: only its constant-velocity line is needed again
                    self._remember_reference(_scalars(row))
        self.log_row(record.row)

    def _remember_reference(self, scalars: Mapping[str, float]) -> None:
        self.reference.update({k: v for k, v in scalars.items() if k.startswith("cv_")})

    def log_row(self, row: Mapping[str, Any]) -> None:
        step = int(row.get("round", 0))
        scalars = _scalars(row)
        self._remember_reference(scalars)
        scalars.update(self.reference)  # constant velocity's round-0 line, drawn across every round
        histograms = {key: [float(v) for v in values] for key in ("selected_sizes", "candidate_values")
                      if isinstance(values := row.get(key), list) and values
                      and all(isinstance(v, (int, float)) for v in values)}
        self._each("round", step, scalars, histograms)
        self.state["sent_through"] = max(step, self.sent_through)
        atomic_write_text(self.run_dir / STATE_FILE, json.dumps(self.state))

    def _each(self, method: str, *args: Any) -> None:
        """Call ``method`` on every sink; a sink that fails is dropped with one warning, so a
        tracker going away mid-run does not stop the training (rounds.csv has every row)."""
        for sink in list(self._open()):
            try:
                getattr(sink, method)(*args)
            except Exception as exc:  # noqa: BLE001 - any tracker failure: warn and go on without it
                log.warning("tracking: %s stopped logging (%s: %s); rounds.csv has every round",
                            type(sink).__name__.strip("_"), type(exc).__name__, exc)
                self.sinks.remove(sink)  # type: ignore[union-attr]

    def finish(self, history: Iterable[Mapping[str, Any]], images: Sequence[Path] = ()) -> None:
        """Rows no round callback sent (round 0, a fixed baseline's only row), then the config,
        participation and ``images``; closes the sinks."""
        self._open()
        rows = sorted(history, key=lambda r: int(r.get("round", 0)))
        for row in rows:
            if int(row.get("round", 0)) > self.sent_through:
                self.log_row(row)
        participation = Counter(c for row in rows for c in (row.get("selected") or []) if isinstance(c, str))
        self._each("finish", self.params, dict(sorted(participation.items())), images)
