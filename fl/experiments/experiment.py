"""An experiment: a TOML config of data, model and federated run, resolved into clients, a
validation set and a model, then run into a run directory.

```toml
name = "ALFLTP-AU"          # label in reports (default: from the strategy)
baseline = ""               # "", "local_only", "centralised", "constant_velocity", "lane_following",
                            # "nearest_neighbour" or "pretrained" (the [fl] init model, not adapted)

[data]
source = "sumo"             # synthetic | sumo | argoverse | av2
dir = "runs/sim"            # sumo: a recording from 'fltp simulate'

[model]
preset = "hivt64"           # then any HiVTConfig field, e.g. embed_dim = 32
precision = "fp32"          # fp32 | bf16 | fp16 (CUDA) | auto: how it runs, not what it is

[fl]
strategy = "alfltp"
rounds = 20
```

Overrides from the command line are ``table.key=value`` with a TOML value
(``fl.rounds=5``, ``model.dropout=0.2``, ``data.source="synthetic"``); unknown tables and
keys fail with the nearest valid name. Precedence: command line > file > defaults.
"""

from __future__ import annotations

import json
import logging
import os
import zlib
from dataclasses import asdict, dataclass, field, fields
from enum import Enum
from functools import partial
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

from fltp.model import Scene, atomic_write_text, did_you_mean, require_extra, synthetic_scenes
from fltp.model.hivt import HiVT, HiVTConfig

from ..engine.clients import ClientData, ClientPool, InMemoryClient, LazyClient
from ..engine.config import FederatedConfig
from ..engine.toml_compat import tomllib
from .baselines import (
    BASELINES,
    REFERENCE_BASELINES,
    Baseline,
    run_centralised,
    run_local_only,
    run_pretrained,
    run_reference_baseline,
)
from .run_dir import open_run_dir
from .run_report import EXPERIMENT_FILE, write_report
from .tracking import TRACKING_KEYS, Tracker, TrackingConfig, check_tracking
from .training import RunResult, run_federated

log = logging.getLogger(__name__)

TOP_KEYS = ("name", "baseline", "baseline_client", "runtime", "data", "model", "fl", "cosim", "tracking")
RUNTIMES = ("inprocess", "flower-simulation")


class Source(str, Enum):
    """``[data] source``: where a run's clients and validation scenes come from."""

    SYNTHETIC = "synthetic"
    SUMO = "sumo"
    ARGOVERSE = "argoverse"
    AV2 = "av2"
    SUMO_ONLINE = "sumo-online"
    SUMO_REPLAY = "sumo-replay"


SOURCES = tuple(s.value for s in Source)
#: the sources read from a scene cache and a partition manifest (fltp argoverse|av2 prepare|partition)
CACHED_SOURCES = (Source.ARGOVERSE.value, Source.AV2.value)




def check_keys(table: Mapping[str, Any], valid: Sequence[str], where: str) -> None:
    for key in table:
        if key not in valid:
            raise ValueError(f"unknown key {key!r} in {where}{did_you_mean(key, valid)} (valid: {', '.join(valid)})")


@dataclass(frozen=True)
class DataConfig:
    """Where the clients' data and the validation set come from."""

    #: synthetic | sumo (a recording) | argoverse (v1.1) | av2 (Argoverse 2) | sumo-online (the live [cosim] fleet of 'fltp run')
    #: | sumo-replay (the recording in dir replayed on the [cosim] warmup/advance clock: fltp.fl.experiments.replay)
    source: str = "synthetic"
    # synthetic: generated scenes, client sizes drawn in [scenes_min, scenes_max]
    clients: int = 8
    scenes_min: int = 8
    scenes_max: int = 40
    validation_scenes: int = 32
    seed: int = 0
    # sumo: a recording folder ('fltp simulate --out DIR'); egos held out for validation
    dir: str = ""
    validation_fraction: float = 0.2
    min_validation_egos: int = 2  # with validation_fraction > 0, at least this many egos with scenes are held out
    min_scenes: int = 1  # clients with fewer scenes are left out
    # argoverse, av2: a partition manifest ('fltp argoverse|av2 partition') and the validation cache
    partition: str = ""
    cache: str = ""
    validation_cache: str = ""
    validation_limit: int = 0  # 0 = the whole validation set

    def __post_init__(self) -> None:
        if self.source not in SOURCES:
            raise ValueError(f"[data] source {self.source!r} is not one of {', '.join(SOURCES)}{did_you_mean(self.source, SOURCES)}")
        if not 0.0 <= self.validation_fraction < 1.0:
            raise ValueError(f"[data] validation_fraction must be in [0, 1), got {self.validation_fraction}")
        if isinstance(self.min_validation_egos, bool) or not isinstance(self.min_validation_egos, int) \
                or self.min_validation_egos < 0:
            raise ValueError(f"[data] min_validation_egos must be an integer >= 0, got {self.min_validation_egos!r}")
        if self.source in (Source.SUMO, Source.SUMO_REPLAY) and not self.dir:
            raise ValueError(f"[data] source = \"{self.source}\" needs dir = a recording folder (make one with 'fltp simulate ... --out DIR')")
        if self.source in CACHED_SOURCES and not (self.partition and self.cache):
            raise ValueError(f"[data] source = \"{self.source}\" needs partition and cache "
                             f"(see 'fltp {self.source} prepare|partition')")
        if self.source == Source.SYNTHETIC:
            for name in ("clients", "scenes_min"):
                if getattr(self, name) < 1:
                    raise ValueError(f"[data] {name} must be >= 1, got {getattr(self, name)}")
            if self.scenes_min > self.scenes_max:
                raise ValueError(f"[data] scenes_min ({self.scenes_min}) must be <= scenes_max ({self.scenes_max})")
            if self.validation_scenes < 0:
                raise ValueError(f"[data] validation_scenes must be >= 0, got {self.validation_scenes}")


@dataclass(frozen=True)
class ExperimentConfig:
    name: str = ""
    baseline: str = ""
    baseline_client: str = ""
    #: inprocess (this process, or a pool of workers) or flower-simulation (Flower's Ray backend)
    runtime: str = "inprocess"
    data: DataConfig = field(default_factory=DataConfig)
    model: Mapping[str, Any] = field(default_factory=lambda: {"preset": "hivt64"})
    fl: FederatedConfig = field(default_factory=FederatedConfig)
    cosim: Mapping[str, Any] = field(default_factory=dict)
    #: where the rounds go besides rounds.csv (TensorBoard, MLflow); not part of the results
    tracking: TrackingConfig = field(default_factory=TrackingConfig)

    def __post_init__(self) -> None:
        if self.baseline not in BASELINES:
            raise ValueError(f"baseline {self.baseline!r} is not one of {', '.join(b for b in BASELINES if b)}{did_you_mean(self.baseline, BASELINES)}")
        if self.runtime not in RUNTIMES:
            raise ValueError(f"runtime {self.runtime!r} is not one of {', '.join(RUNTIMES)}{did_you_mean(self.runtime, RUNTIMES)}")
        if self.baseline == Baseline.PRETRAINED and not self.fl.init:
            raise ValueError("baseline = \"pretrained\" scores the model of [fl] init: set [fl] init to a run directory "
                             "or a checkpoint")
        if self.runtime != "inprocess" and self.baseline:
            raise ValueError(f"baseline {self.baseline!r} runs on the inprocess runtime only (runtime = {self.runtime!r})")
        if self.runtime == "inprocess" and self.fl.secagg.enabled:
            raise ValueError("[fl.secagg] enabled needs runtime = \"flower-simulation\" (or the Flower ServerApp): "
                             "the inprocess runtime runs no secure aggregation")
        self.hivt_config()  # validates [model]
        if self.data.source == Source.AV2 and self.fl.eval_metrics != "av2":  # AV2 runs report AV2's metrics too
            object.__setattr__(self, "fl", self.fl.with_(eval_metrics="av2"))

    def hivt_config(self) -> HiVTConfig:
        table = dict(self.model)
        preset = table.pop("preset", None)
        table.pop("precision", None)  # how the model runs, not what it is: see config_from_dict
        valid = ["preset", "precision", *(f.name for f in fields(HiVTConfig))]
        check_keys(table, valid, "[model]")
        if preset is not None:
            if preset not in HiVTConfig.PRESETS:
                raise ValueError(f"[model] preset {preset!r} is not one of {', '.join(HiVTConfig.PRESETS)}{did_you_mean(str(preset), list(HiVTConfig.PRESETS))}")
            return HiVTConfig.preset(preset, **table)
        return HiVTConfig(**table)

    def to_dict(self) -> dict[str, Any]:
        return {
            "name": self.name, "baseline": self.baseline, "baseline_client": self.baseline_client, "runtime": self.runtime,
            "data": asdict(self.data), "model": dict(self.model), "fl": self.fl.to_dict(), "cosim": dict(self.cosim),
            "tracking": self.tracking.to_dict(),
        }


def _parse_value(text: str) -> Any:
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text  # a bare word: take it as a string


def apply_overrides(doc: Mapping[str, Any], overrides: Sequence[str]) -> dict[str, Any]:
    """``table.key=value`` strings merged over a config document."""
    out = {k: dict(v) if isinstance(v, Mapping) else v for k, v in doc.items()}
    for item in overrides:
        key, sep, value = item.partition("=")
        if not sep:
            raise ValueError(f"--set {item!r}: expected key=value, e.g. fl.rounds=5")
        parts = key.strip().split(".")
        if parts[0] not in TOP_KEYS:
            raise ValueError(f"--set {item!r}: unknown table or key {parts[0]!r}{did_you_mean(parts[0], TOP_KEYS)}")
        target = out
        for part in parts[:-1]:
            target = target.setdefault(part, {})
            if not isinstance(target, dict):
                raise ValueError(f"--set {item!r}: {part!r} is not a table")
        target[parts[-1]] = _parse_value(value.strip())
    return out


def config_from_dict(doc: Mapping[str, Any], where: str = "config") -> ExperimentConfig:
    check_keys(doc, TOP_KEYS, where)
    data = dict(doc.get("data", {}))
    check_keys(data, [f.name for f in fields(DataConfig)], "[data]")
    fl_table = dict(doc.get("fl", {}))
    model = dict(doc.get("model", {"preset": "hivt64"}))
    if "precision" in model:  # [model] precision is where users set it; the run carries it in [fl]
        if "precision" in fl_table and fl_table["precision"] != model["precision"]:
            raise ValueError(f"[model] precision = {model['precision']!r} and [fl] precision = "
                             f"{fl_table['precision']!r} disagree; set it once, as [model] precision")
        fl_table["precision"] = model["precision"]
    return ExperimentConfig(
        name=str(doc.get("name", "")),
        baseline=str(doc.get("baseline", "")),
        baseline_client=str(doc.get("baseline_client", "")),
        runtime=str(doc.get("runtime", "inprocess")),
        data=DataConfig(**data),
        model=model,
        fl=FederatedConfig.from_dict(fl_table),
        cosim=dict(doc.get("cosim", {})),
        tracking=TrackingConfig.from_dict(doc.get("tracking", {})),
    )


def load_config(path: str | os.PathLike[str] | None, overrides: Sequence[str] = ()) -> ExperimentConfig:
    """Read a TOML config (or start from defaults with ``path=None``) and apply overrides."""
    doc: dict[str, Any] = {}
    if path is not None:
        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(f"{path}: no such config file")
        try:
            doc = tomllib.loads(path.read_text())
        except tomllib.TOMLDecodeError as exc:
            raise ValueError(f"{path}: not valid TOML ({exc})") from exc
    return config_from_dict(apply_overrides(doc, overrides), where=str(path or "config"))


def write_config(path: str | os.PathLike[str], config: ExperimentConfig) -> None:
    """The resolved config as TOML (what ran, defaults included)."""
    import tomli_w

    def clean(v: Any) -> Any:
        if isinstance(v, Mapping):
            return {k: clean(x) for k, x in v.items() if x is not None}
        if isinstance(v, tuple):
            return [clean(x) for x in v]
        return v

    atomic_write_text(path, tomli_w.dumps(clean(config.to_dict())))


# ----------------------------------------------------------------------------- data sources


def _rank(client_id: str, seed: int) -> int:
    """A client's stable draw in [0, 10000) from (seed, id): the validation split's order."""
    return zlib.crc32(f"{seed}:{client_id}".encode()) % 10_000


def drawn_for_validation(client_id: str, fraction: float, seed: int) -> bool:
    """Whether a client belongs to the validation side by its draw alone."""
    return _rank(client_id, seed) < fraction * 10_000


def held_out_egos(sizes: Mapping[str, int], fraction: float, seed: int, minimum: int) -> set[str]:
    """The egos held out for validation: those whose draw falls into ``fraction``, topped up
    with the next egos in draw order (among those with scenes) until ``minimum`` of them hold
    scenes, so that a small fleet or an unlucky hash never leaves a seed without validation
    egos. None with ``fraction = 0``."""
    if fraction <= 0:
        return set()
    ranked = sorted(sizes, key=lambda e: (_rank(e, seed), e))
    held = {e for e in ranked if drawn_for_validation(e, fraction, seed)}
    missing = minimum - sum(1 for e in held if sizes[e] > 0)
    return held | set([e for e in ranked if e not in held and sizes[e] > 0][: max(0, missing)])


def synthetic_data(cfg: DataConfig) -> tuple[list[ClientData], list[Scene]]:
    """Clients of generated scenes whose sizes differ (K_c drawn per client)."""
    import numpy as np

    rng = np.random.default_rng(cfg.seed)
    clients: list[ClientData] = []
    for c in range(cfg.clients):
        count = int(rng.integers(cfg.scenes_min, cfg.scenes_max + 1))
        clients.append(InMemoryClient(f"client{c}", synthetic_scenes(count, seed=cfg.seed * 7919 + c + 1, source=f"SYN{c % 2}")))
    validation = synthetic_scenes(cfg.validation_scenes, seed=cfg.seed * 7919 + 10_007, source="SYN")
    return clients, validation


def sumo_recording(cfg: DataConfig) -> tuple[list[ClientData], list[Scene]]:
    """A recorded fleet: the egos as clients, a stable share of egos held out for validation."""
    from fltp.cosim.dataset import open_recording

    datasets = open_recording(cfg.dir)
    unread = sorted(p.name for p in Path(cfg.dir).iterdir() if p.is_dir() and not (p / "dataset.json").is_file())
    if unread:
        log.warning("%s: %d folder(s) without dataset.json are not egos and are left out: %s", cfg.dir, len(unread),
                    ", ".join(unread[:5]))
    clients: list[ClientData] = []
    validation: list[Scene] = []
    held = held_out_egos({ego: ds.num_scenes for ego, ds in datasets.items()}, cfg.validation_fraction, cfg.seed,
                         cfg.min_validation_egos)
    for ego, ds in datasets.items():
        if ego in held:
            validation.extend(ds.scenes())
        elif ds.num_scenes >= cfg.min_scenes:
            clients.append(LazyClient(ego, ds.num_scenes, ds.scenes))
    if not clients:
        raise ValueError(f"{cfg.dir}: no ego has >= {cfg.min_scenes} scenes outside the validation share; simulate longer or with more egos")
    if not validation and cfg.validation_fraction > 0:
        raise ValueError(f"{cfg.dir}: no ego fell into the validation share ({cfg.validation_fraction}); raise data.validation_fraction or record more egos")
    return clients, validation


def argoverse_data(cfg: DataConfig) -> tuple[list[ClientData], list[Scene]]:
    """An Argoverse (v1.1 or 2) partition (client -> scene ids) over the preprocessed shards;
    the validation set from a cache of the val split."""
    from itertools import islice

    from fltp.fl.experiments.data import iter_cached, open_partition

    clients: list[ClientData] = [
        LazyClient(cid, len(data), data.load) for cid, data in open_partition(cfg.partition, cfg.cache).items()
    ]
    validation: list[Scene] = []
    if cfg.validation_cache:
        validation = list(islice(iter_cached(cfg.validation_cache), cfg.validation_limit or None))
    return clients, validation


def build_data(cfg: DataConfig) -> tuple[list[ClientData] | ClientPool, list[Scene]]:
    if cfg.source in (Source.SUMO_ONLINE, Source.SUMO_REPLAY):
        raise ValueError(f"[data] source = \"{cfg.source}\" gives its clients round by round: use 'fltp run', not 'fltp train'")
    if cfg.source == Source.SYNTHETIC:
        return synthetic_data(cfg)
    if cfg.source == Source.SUMO:
        return sumo_recording(cfg)
    return argoverse_data(cfg)


# ----------------------------------------------------------------------------- running


def run_experiment(
    config: ExperimentConfig,
    out: str | os.PathLike[str],
    resume: bool = False,
    clients: list[ClientData] | ClientPool | None = None,
    validation: Sequence[Scene] | None = None,
    **kwargs: Any,
) -> RunResult:
    """Run one experiment into ``out`` (``config.toml``, ``experiment.json``, the run files).

    ``clients``/``validation`` replace the ones ``config.data`` describes (online runs pass
    a growing pool)."""
    out = Path(out)
    with open_run_dir(out, resume):
        return _run_checked(config, out, resume, clients, validation, **kwargs)


def check_resume_config(out: Path, config: ExperimentConfig) -> None:
    """Refuse to resume ``out`` with a config that differs from its ``config.toml`` in any table
    (only the [fl] keys that leave the results unchanged may differ)."""
    from ..engine.config import RESUMABLE_CHANGES
    from .run_dir import config_changes

    stored = load_config(out / "config.toml")
    resumable = frozenset(f"fl.{k}" for k in RESUMABLE_CHANGES) | {f"tracking.{k}" for k in TRACKING_KEYS}
    changed = config_changes(stored.to_dict(), config.to_dict(), resumable)
    if changed:
        raise ValueError(
            f"{out}: cannot resume with a different config; changed: {'; '.join(changed)} "
            f"(only fl.{', fl.'.join(sorted(RESUMABLE_CHANGES))} may change); start a new run with another --out"
        )


def _run_checked(
    config: ExperimentConfig, out: Path, resume: bool, clients: list[ClientData] | ClientPool | None,
    validation: Sequence[Scene] | None, **kwargs: Any,
) -> RunResult:
    """:func:`run_experiment` inside the run directory's lock: everything is checked before
    ``config.toml`` and the other run files are written."""
    from .run_dir import clean_stale_files

    if resume:
        check_resume_config(out, config)
    check_extras(config)
    check_tracking(config.tracking)
    if clients is None:
        clients, built_validation = build_data(config.data)
        validation = built_validation if validation is None else validation
    factory = partial(HiVT, config.hivt_config())
    if not resume and (out / "rounds.csv").exists():
        raise ValueError(f"{out} already holds a run; use --resume to continue it or choose another --out")

    def start() -> None:
        if resume:
            clean_stale_files(out)
        write_config(out / "config.toml", config)
        atomic_write_text(out / EXPERIMENT_FILE, json.dumps({"label": config.name, "baseline": config.baseline}, indent=1))

    tracker = Tracker(config.tracking, out, config.to_dict()) if config.tracking.enabled else None
    if tracker is not None:
        kwargs["callbacks"] = [*kwargs.get("callbacks", ()), tracker]
    # a rolling validation (fltp.fl.experiments.replay) stays itself: the server scores each round on its window
    fl, val = config.fl, validation if hasattr(validation, "at_round") else list(validation or [])
    if config.baseline:
        pool = list(clients.available(1)) if hasattr(clients, "available") else list(clients)  # type: ignore[union-attr]
    if config.baseline == Baseline.LOCAL_ONLY:
        chosen = next((c for c in pool if c.client_id == config.baseline_client), None) if config.baseline_client else pool[0]
        if chosen is None:
            raise ValueError(f"baseline_client {config.baseline_client!r} is not a client (first ones: {[c.client_id for c in pool[:5]]})")
        result = run_local_only(fl, chosen, val, out, factory, resume, on_start=start, **kwargs)
    elif config.baseline == Baseline.CENTRALISED:
        result = run_centralised(fl, pool, val, out, factory, resume, on_start=start, **kwargs)
    elif config.baseline in REFERENCE_BASELINES:
        training = (s for c in pool for s in c.scenes())  # nearest neighbour's: read client by client while fitting
        result = run_reference_baseline(config.baseline, fl, val, out, on_start=start, training=training)
    elif config.baseline == Baseline.PRETRAINED:
        result = run_pretrained(fl, val, out, factory, on_start=start)
    elif config.runtime == "flower-simulation":
        result = _flower_simulation(config, clients, val, out, resume, on_start=start, callbacks=kwargs.get("callbacks", ()))
    else:
        result = run_federated(fl, clients, val, out, factory, resume, on_start=start, **kwargs)
    report = write_report([out], out, title=f"fltp run: {config.name or config.fl.strategy}")
    if tracker is not None:
        tracker.finish(result.history, sorted((report.parent / "plots").glob("*.png")))
    return result


def check_extras(config: ExperimentConfig) -> None:
    """Refuse, before anything is written, a config whose optional parts are not installed."""
    if config.runtime == "flower-simulation":
        require_extra("flwr", "flower", 'runtime = "flower-simulation"')
        require_extra("ray", "flower", 'runtime = "flower-simulation"')
    if config.fl.secagg.enabled:
        require_extra("flwr", "flower", "[fl.secagg] enabled")
    if config.fl.privacy.enabled:
        require_extra("dp_accounting", "privacy", "[fl.privacy] (its privacy accountant)")


class _DataClients:
    """Client ``partition_id`` of a data config, built where it is called (a Ray actor) and
    picklable without the clients themselves."""

    def __init__(self, data: DataConfig) -> None:
        self.data = data
        self._clients: list[ClientData] | None = None

    def __call__(self, partition_id: int) -> ClientData:
        if self._clients is None:
            self._clients = list(build_data(self.data)[0])  # type: ignore[arg-type]
        return self._clients[partition_id]

    def __getstate__(self) -> dict[str, Any]:
        return {"data": self.data, "_clients": None}


def _flower_simulation(config: ExperimentConfig, clients: Any, validation: list[Scene], out: Path, resume: bool,
                       on_start: Callable[[], None], callbacks: Sequence[Any] = ()) -> RunResult:
    """The same run on Flower's simulation engine, one simulated SuperNode per client; the
    run's files are written by ``on_start`` once the ServerApp's checks have passed."""
    from .flower_app.models import model_spec
    from .flower_app.simulation import simulate

    if hasattr(clients, "available"):
        raise ValueError("runtime = \"flower-simulation\" runs on a fixed set of clients; use the inprocess runtime for live fleets")
    spec = model_spec("hivt", **asdict(config.hivt_config()))
    return simulate(num_clients=len(clients), config=config.fl, run_dir=out, model=spec,
                    validation=validation or None, data=_DataClients(config.data), resume=resume, on_start=on_start,
                    callbacks=callbacks)
