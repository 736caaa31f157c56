"""A study spec: a base experiment, the strategies to compare, the seeds and a grid of fleet
factors, expanded into runs that share their data wherever the pairing needs it.

```toml
[data]                      # the base experiment, as for 'fltp train' / 'fltp run'
source = "sumo"             # with [cosim]: the study records one fleet per (cell, seed)
[cosim]
scenario = "grid"
egos = 8
duration = 180              # simulated seconds of each recording
[fl]
rounds = 10

[study]
seeds = 5                   # or a list, e.g. [0, 1, 2]
reference = "FLTP"          # paired differences are taken against this label
strategies = [
  "fltp", "alfltp-au", "local_only", "constant_velocity",          # short forms
  {label = "ALFLTP-AU f2=0.30", fl = {strategy = "alfltp-au", f2 = 0.30}},
]
[study.factors]
egos = [6, 12]
drift = ["none", "strong"]
```

A factor is one of :data:`FACTORS` or any ``table.key`` of the base experiment
(``model.dropout``, ``fl.f1``, ``fl.compression``, ``cosim.stride``); ``noise_multiplier``
sets ``[fl.privacy] noise_multiplier``, so privacy is an axis (the base sets ``clip``). Seed ``s`` seeds the fleet
(``cosim.seed``), the validation split (``data.seed``) and the run (``fl.seed``), so within
one (cell, seed) every strategy sees the same recording and the same validation egos. An
``online = true`` cell records its fleet for ``warmup + (rounds - 1) * advance`` seconds and
every run replays it round by round (``[data] source = "sumo-replay"``, :mod:`fltp.fl.experiments.replay`).
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from fltp.model import did_you_mean, slug

from ...engine.toml_compat import tomllib
from ..baselines import BASELINES
from ..experiment import CACHED_SOURCES, TOP_KEYS, ExperimentConfig, config_from_dict

STUDY_KEYS = ("seeds", "strategies", "factors", "reference", "rounds", "targets", "metric", "threads", "pretrain")
#: the keys of [study.pretrain]
PRETRAIN_KEYS = ("seed_offset", "drift", "duration", "rounds", "epochs", "dir", "cosim", "data", "fl", "model")
STRATEGY_KEYS = ("label", "fl", "baseline", "baseline_client", "model")
#: the drift factor's named levels: the scale of the scenario's schedule
DRIFT_LEVELS = {"none": 0.0, "mild": 0.5, "strong": 1.0}
#: named factors and the key each sets (see :func:`apply_factor` for the special ones)
FACTORS: dict[str, str] = {
    "scenario": "cosim.scenario",
    "egos": "cosim.egos",
    "penetration": "cosim.penetration",
    "drift": "cosim.schedule_strength",
    "radius": "cosim.radius",
    "position_noise": "cosim.position_noise",
    "miss_rate": "cosim.miss_rate",
    "unresponsive": "fl.unresponsive",
    "online": "data.source",
    "partition": "data.partition_scheme",
    "noise_multiplier": "fl.privacy.noise_multiplier",
    "byzantine": "fl.byzantine.share",
}
#: the short strategy forms that are baselines, and their labels
BASELINE_LABELS = {"local_only": "Local only", "centralised": "Centralised", "constant_velocity": "Constant velocity",
                   "lane_following": "Lane following", "nearest_neighbour": "Nearest neighbour",
                   "pretrained": "Pretrained"}
#: the short strategy forms and their labels (any other strategy name is its own label)
STRATEGY_LABELS = {
    "fltp": "FLTP", "alfltp-au": "ALFLTP-AU", "alfltp-nll": "ALFLTP-NLL", "uniform": "FedAvg-uniform",
    "power_of_choice": "Power-of-Choice", "loss_softmax": "Loss-softmax", "epistemic": "Epistemic", "oort": "Oort",
}
#: the metrics [study] metric may name (the headline of the paired tables and plots)
HEADLINE_METRICS = ("val_min_fde", "val_min_ade", "val_mr", "val_nll", "val_brier_min_fde")
#: the keys a seed sets
SEED_KEYS = ("fl.seed", "data.seed", "cosim.seed")


class StudySpecError(ValueError):
    """A study spec that cannot run; the message names the key and the fix."""




@dataclass(frozen=True)
class StrategyEntry:
    """One labelled arm of the study: [fl] overrides, or a baseline."""

    label: str
    fl: Mapping[str, Any] = field(default_factory=dict)
    baseline: str = ""
    baseline_client: str = ""
    model: Mapping[str, Any] = field(default_factory=dict)

    @property
    def trains_federated(self) -> bool:
        return not self.baseline


@dataclass(frozen=True)
class Cell:
    """One point of the factor grid."""

    levels: tuple[tuple[str, Any], ...]

    @property
    def name(self) -> str:
        return ",".join(f"{k}={v}" for k, v in self.levels) or "base"

    @property
    def slug(self) -> str:
        return "_".join(f"{slug(k)}-{slug(v)}" for k, v in self.levels) or "base"


@dataclass(frozen=True)
class RunSpec:
    """One run of the study: a cell, a seed, a strategy, and the experiment they make."""

    cell: Cell
    seed: int
    entry: StrategyEntry
    doc: Mapping[str, Any]  # the experiment document (config_from_dict input)
    recording: str = ""  # the recording folder it shares with its (cell, seed) at least; "" = none

    @property
    def run_id(self) -> str:
        return f"{self.cell.slug}/seed{self.seed}/{slug(self.entry.label)}"

    @property
    def pair_key(self) -> tuple[str, int]:
        return (self.cell.name, self.seed)


@dataclass(frozen=True)
class PretrainSpec:
    """``[study.pretrain]``: a centralised run per seed on a pretraining fleet disjoint from
    every cell's, whose final model is every label's w_0 (``[fl] init``) for that seed.

    By default the fleet is the study's own [cosim] with seed ``seed + seed_offset``, seeded
    departures of its own (:data:`~fltp.cosim.schema.OWN_TRAFFIC_ARGS`) and no drift schedule; ``cosim`` and ``data`` override its tables (``cosim = {scenario =
    "town"}`` pretrains on another scenario), ``dir`` pretrains on a given recording. The
    pretraining run is ``rounds`` rounds of ``epochs`` epochs over the pooled fleet, with the
    study's [fl] and [model] under the ``fl`` and ``model`` overrides (the architecture must
    stay the study's: only its weights are carried over)."""

    seed_offset: int = 1000
    drift: Any = "none"
    duration: float | None = None
    rounds: int = 8
    epochs: int = 1
    dir: str = ""
    cosim: Mapping[str, Any] = field(default_factory=dict)
    data: Mapping[str, Any] = field(default_factory=dict)
    fl: Mapping[str, Any] = field(default_factory=dict)
    model: Mapping[str, Any] = field(default_factory=dict)

    def document(self, base: Mapping[str, Any], seed: int) -> dict[str, Any]:
        """The pretraining run's experiment for ``seed``: every scene of its fleet trains."""
        doc = copy_document(base)
        data = {**doc.get("data", {}), "seed": int(seed) + self.seed_offset, "validation_fraction": 0.0,
                "validation_scenes": 0, **dict(self.data)}
        if self.dir:
            data.update(source="sumo", dir=self.dir)
            doc.pop("cosim", None)
        elif doc.get("cosim"):
            from fltp.cosim.schema import OWN_TRAFFIC_ARGS

            own = {"sumo_args": [*doc["cosim"].get("sumo_args", []), *OWN_TRAFFIC_ARGS]}
            doc["cosim"] = {**doc["cosim"], **own, **dict(self.cosim), "seed": int(seed) + self.seed_offset}
            apply_factor(doc, "drift", self.drift)
            if self.duration is not None:
                doc["cosim"]["duration"] = float(self.duration)
        if data.get("source") != "synthetic":
            data.pop("validation_scenes")
        doc["data"] = data
        doc["name"], doc["baseline"] = "Pretraining", "centralised"
        doc["fl"] = {**doc.get("fl", {}), "rounds": self.rounds, "epochs": self.epochs, "eval_every": 0,
                     "seed": int(seed), **dict(self.fl), "progress": False}
        doc["fl"].pop("init", None)
        doc["model"] = {**doc.get("model", {}), **dict(self.model)}
        return doc


@dataclass(frozen=True)
class StudySpec:
    """A parsed, validated study."""

    base: Mapping[str, Any]
    strategies: tuple[StrategyEntry, ...]
    seeds: tuple[int, ...]
    factors: tuple[tuple[str, tuple[Any, ...]], ...]
    reference: str
    metric: str = "val_min_fde"
    rounds: tuple[int, ...] = ()
    targets: Mapping[str, float] = field(default_factory=dict)
    #: torch threads of every run, whatever the executor: numerics follow the thread count
    threads: int = 1
    pretrain: PretrainSpec | None = None

    @property
    def labels(self) -> list[str]:
        return [e.label for e in self.strategies]

    def cells(self) -> list[Cell]:
        names = [name for name, _ in self.factors]
        return [Cell(tuple(zip(names, combo))) for combo in itertools.product(*(levels for _, levels in self.factors))]

    def records_fleets(self, doc: Mapping[str, Any]) -> bool:
        """Whether this experiment's data is a recording the study makes from [cosim] (an
        online cell's included: it replays one)."""
        data = doc.get("data", {})
        return data.get("source") in ("sumo", "sumo-replay") and bool(doc.get("cosim")) and not data.get("dir")

    def replay_span(self, doc: Mapping[str, Any]) -> float:
        """The seconds an online cell's recording simulates: the clock of the last round
        any label runs, warmup + (rounds - 1) * advance."""
        from ...engine.config import FederatedConfig
        from ..online import DEFAULT_ADVANCE, DEFAULT_WARMUP
        from ..replay import replay_duration

        cosim, fl = doc.get("cosim", {}), doc.get("fl", {})
        rounds = max(int({**fl, **dict(e.fl)}.get("rounds", FederatedConfig.rounds)) for e in self.strategies)
        return replay_duration(float(cosim.get("warmup", DEFAULT_WARMUP)), float(cosim.get("advance", DEFAULT_ADVANCE)),
                               rounds)

    def runs(self, recordings_root: str = "recordings", pretrain_root: str = "pretrain") -> list[RunSpec]:
        """Every (cell, seed, strategy), cells outermost, in spec order; with [study.pretrain]
        each starts from its seed's pretraining run in ``pretrain_root/seedS``."""
        out: list[RunSpec] = []
        for cell in self.cells():
            for seed in self.seeds:
                shared = cell_document(self.base, cell, seed)
                if self.pretrain is not None:
                    _set(shared, "fl.init", f"{pretrain_root}/seed{seed}")
                if shared.get("data", {}).get("source") == "sumo-replay" and shared.get("cosim"):
                    _set(shared, "cosim.duration", self.replay_span(shared))
                recording = f"{recordings_root}/{fleet_key(shared)}" if self.records_fleets(shared) else ""
                for entry in self.strategies:
                    out.append(RunSpec(cell, seed, entry, run_document(shared, entry, recording), recording))
        return out

    def pretrain_runs(self, recordings_root: str = "recordings") -> list[RunSpec]:
        """One pretraining run per seed (none without [study.pretrain]); run id ``seedS``."""
        if self.pretrain is None:
            return []
        out = []
        for seed in self.seeds:
            doc = self.pretrain.document(self.base, seed)
            recording = f"{recordings_root}/{fleet_key(doc)}" if self.records_fleets(doc) else ""
            if recording:
                doc["data"] = {**doc["data"], "dir": recording}
            entry = StrategyEntry("Pretraining", baseline="centralised")
            out.append(RunSpec(Cell((("pretrain", "centralised"),)), seed, entry, doc, recording))
        return out


# ----------------------------------------------------------------------------- documents


def fleet_key(doc: Mapping[str, Any]) -> str:
    """The name of the recording a document's [cosim] makes: a hash of the table (seed
    included), so cells that differ only outside [cosim] share one recording."""
    import hashlib
    import json

    text = json.dumps(dict(doc.get("cosim", {})), sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:12]


def _set(doc: dict[str, Any], key: str, value: Any) -> None:
    """Set ``table.key`` (or ``table.sub.key``) in ``doc``, copying the tables on the way so
    that documents sharing a nested table (``[fl.privacy]``) do not change each other."""
    *tables, name = key.split(".")
    target = doc
    for part in tables:
        target[part] = dict(target.get(part) or {})
        target = target[part]
    target[name] = value


def apply_factor(doc: dict[str, Any], name: str, level: Any) -> None:
    """Set one factor's level in an experiment document (in place)."""
    if name == "drift":
        _set(doc, "cosim.schedule_strength", DRIFT_LEVELS[level] if isinstance(level, str) else float(level))
    elif name == "egos":
        doc.setdefault("cosim", {}).pop("penetration", None)
        _set(doc, "cosim.egos", level)
    elif name == "penetration":
        doc.setdefault("cosim", {}).pop("egos", None)
        _set(doc, "cosim.penetration", level)
    elif name == "online":
        _set(doc, "data.source", "sumo-replay" if level else "sumo")
        if level:  # one recording as long as the rounds, replayed in every run (see StudySpec.runs)
            doc.setdefault("cosim", {}).pop("duration", None)
    elif name == "partition":
        _set(doc, "data.partition_scheme", str(level))
    else:
        _set(doc, FACTORS.get(name, name), level)


def copy_document(doc: Mapping[str, Any]) -> dict[str, Any]:
    """A copy of an experiment document whose tables can be changed without touching ``doc``."""
    return {k: dict(v) if isinstance(v, Mapping) else v for k, v in doc.items()}


def cell_document(base: Mapping[str, Any], cell: Cell, seed: int) -> dict[str, Any]:
    """The base experiment with a cell's levels and a seed applied (what every strategy of
    that (cell, seed) shares)."""
    doc = copy_document(base)
    for name, level in cell.levels:
        apply_factor(doc, name, level)
    for key in SEED_KEYS:
        table = key.split(".")[0]
        if table != "cosim" or doc.get("cosim"):
            _set(doc, key, int(seed))
    return doc


def run_document(shared: Mapping[str, Any], entry: StrategyEntry, recording: str) -> dict[str, Any]:
    """One strategy's experiment in a (cell, seed): its [fl] and [model] overrides, its
    baseline, the shared recording as its data."""
    doc = copy_document(shared)
    doc["name"] = entry.label
    doc["baseline"] = entry.baseline
    if entry.baseline_client:
        doc["baseline_client"] = entry.baseline_client
    fl = {**doc.get("fl", {}), **dict(entry.fl)}
    fl["progress"] = False
    doc["fl"] = fl
    if entry.model:
        doc["model"] = {**doc.get("model", {}), **dict(entry.model)}
    if recording:
        doc["data"] = {**doc["data"], "dir": recording}
    return doc


# ----------------------------------------------------------------------------- parsing


def _entry(item: Any, index: int) -> StrategyEntry:
    where = f"[study] strategies[{index}]"
    if isinstance(item, str):
        if item in BASELINE_LABELS:
            return StrategyEntry(BASELINE_LABELS[item], baseline=item)
        return StrategyEntry(STRATEGY_LABELS.get(item, item), fl={"strategy": item})
    if not isinstance(item, Mapping):
        raise StudySpecError(f"{where}: expected a strategy name or a table {{label = ..., fl = {{...}}}}, got {item!r}")
    for key in item:
        if key not in STRATEGY_KEYS:
            raise StudySpecError(f"{where}: unknown key {key!r}{did_you_mean(key, STRATEGY_KEYS)} (valid: {', '.join(STRATEGY_KEYS)})")
    label = item.get("label")
    if not isinstance(label, str) or not label.strip():
        raise StudySpecError(f"{where}: needs label = \"a name for the reports\"")
    baseline = str(item.get("baseline", ""))
    if baseline not in BASELINES:
        raise StudySpecError(f"{where}: baseline {baseline!r} is not one of {', '.join(b for b in BASELINES if b)}"
                             f"{did_you_mean(baseline, BASELINES)}")
    for key in ("fl", "model"):
        if not isinstance(item.get(key, {}), Mapping):
            raise StudySpecError(f"{where}: {key} must be a table of [{key}] keys, got {item[key]!r}")
    return StrategyEntry(label.strip(), dict(item.get("fl", {})), baseline, str(item.get("baseline_client", "")),
                         dict(item.get("model", {})))


def _seeds(value: Any) -> tuple[int, ...]:
    if isinstance(value, bool):
        raise StudySpecError(f"[study] seeds: a count or a list of integers, got {value!r}")
    if isinstance(value, int):
        if value < 1:
            raise StudySpecError(f"[study] seeds = {value}: at least 1 seed")
        return tuple(range(value))
    if not isinstance(value, Sequence) or isinstance(value, str) or not value:
        raise StudySpecError(f"[study] seeds: a count (e.g. 5) or a non-empty list of integers, got {value!r}")
    if not all(isinstance(s, int) and not isinstance(s, bool) for s in value):
        raise StudySpecError(f"[study] seeds: every seed must be an integer, got {list(value)!r}")
    repeated = sorted({s for s in value if list(value).count(s) > 1})
    if repeated:
        raise StudySpecError(f"[study] seeds: {repeated} repeated; each seed once (a repeated seed is the same run)")
    return tuple(value)


def _factors(table: Any) -> tuple[tuple[str, tuple[Any, ...]], ...]:
    if not isinstance(table, Mapping):
        raise StudySpecError(f"[study] factors: a table of factor = [levels], got {table!r}")
    out = []
    flat: dict[str, Any] = {}
    for name, levels in table.items():  # TOML reads fl.f1 = [...] as a table fl = {f1 = [...]}
        if isinstance(levels, Mapping):
            flat.update({f"{name}.{key}": value for key, value in levels.items()})
        else:
            flat[name] = levels
    for name, levels in flat.items():
        where = f"[study.factors] {name}"
        if name not in FACTORS:
            table_name = name.split(".")[0]
            if "." not in name or table_name not in ("data", "model", "fl", "cosim"):
                hint = (" (the probability that a client does not answer a round is the factor 'unresponsive')"
                        if name == "availability" else did_you_mean(name, list(FACTORS)))
                raise StudySpecError(f"{where}: unknown factor{hint}; factors: {', '.join(FACTORS)}, or any "
                                     "table.key of [data], [model], [fl], [cosim] (e.g. fl.f1)")
            if name in SEED_KEYS:
                raise StudySpecError(f"{where}: seeds are set by [study] seeds, not by a factor")
        if isinstance(levels, (str, bytes)) or not isinstance(levels, Sequence) or not levels:
            raise StudySpecError(f"{where}: a non-empty list of levels, got {levels!r}")
        if len({repr(v) for v in levels}) != len(levels):
            raise StudySpecError(f"{where}: levels {list(levels)!r} repeat one")
        if name == "drift":
            for level in levels:
                if isinstance(level, str) and level not in DRIFT_LEVELS:
                    raise StudySpecError(f"{where}: level {level!r} is not one of {', '.join(DRIFT_LEVELS)} or a number >= 0")
        if name == "online" and not all(isinstance(v, bool) for v in levels):
            raise StudySpecError(f"{where}: levels are true (a recording replayed round by round, as 'fltp run' "
                                 f"trains live) and false (a recording), got {list(levels)!r}")
        out.append((str(name), tuple(levels)))
    return tuple(out)


def parse_spec(doc: Mapping[str, Any], where: str = "study spec") -> StudySpec:
    """Validate a study document (a TOML file's contents): every run's experiment is built
    once here, so a bad key fails before anything is written."""
    study = doc.get("study")
    if not isinstance(study, Mapping):
        raise StudySpecError(f"{where}: no [study] table; add [study] with strategies = [...] (see examples/study_quick.toml)")
    for key in study:
        if key not in STUDY_KEYS:
            raise StudySpecError(f"[study]: unknown key {key!r}{did_you_mean(key, STUDY_KEYS)} (valid: {', '.join(STUDY_KEYS)})")
    for key in doc:
        if key != "study" and key not in TOP_KEYS:
            raise StudySpecError(f"{where}: unknown table or key {key!r}{did_you_mean(key, TOP_KEYS)}")
    items = study.get("strategies")
    if not isinstance(items, Sequence) or isinstance(items, str) or not items:
        raise StudySpecError("[study] strategies: an empty or missing list; name at least one, e.g. "
                             "strategies = [\"fltp\", \"alfltp-au\", \"constant_velocity\"]")
    entries = tuple(_entry(item, i) for i, item in enumerate(items))
    labels = [e.label for e in entries]
    repeated = sorted({x for x in labels if labels.count(x) > 1})
    if repeated:
        raise StudySpecError(f"[study] strategies: label(s) {repeated} used twice; give each entry its own label")
    reference = str(study.get("reference") or next((e.label for e in entries if e.trains_federated), labels[0]))
    if reference not in labels:
        raise StudySpecError(f"[study] reference {reference!r} is not a strategy label{did_you_mean(reference, labels)} "
                             f"(labels: {', '.join(labels)})")
    rounds = study.get("rounds", [])
    if not isinstance(rounds, Sequence) or not all(isinstance(r, int) and r >= 0 for r in rounds):
        raise StudySpecError(f"[study] rounds: a list of round numbers for the tables, got {rounds!r}")
    targets = study.get("targets", {})
    if not isinstance(targets, Mapping) or not all(isinstance(v, (int, float)) for v in targets.values()):
        raise StudySpecError(f"[study] targets: a table metric = value (rounds-to-target), got {targets!r}")
    metric = str(study.get("metric", "val_min_fde"))
    if metric not in HEADLINE_METRICS:
        raise StudySpecError(f"[study] metric {metric!r}: choose one of {', '.join(HEADLINE_METRICS)}"
                             f"{did_you_mean(metric, HEADLINE_METRICS)}")
    base = {k: v for k, v in doc.items() if k != "study"}
    threads = study.get("threads", 1)
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise StudySpecError(f"[study] threads: torch threads per run, an integer >= 1, got {threads!r}")
    pretrain = _pretrain(study.get("pretrain"))
    if pretrain is None and any(e.baseline == "pretrained" for e in entries):
        raise StudySpecError("[study] strategies: \"pretrained\" scores the start model, and needs [study.pretrain]")
    if pretrain is not None and not any(e.baseline == "pretrained" for e in entries):
        entries = (*entries, StrategyEntry(BASELINE_LABELS["pretrained"], baseline="pretrained"))
    factors = _factors(study.get("factors", {}))
    if any(name == "partition" for name, _ in factors) and base.get("data", {}).get("source") not in CACHED_SOURCES:
        raise StudySpecError("[study.factors] partition: partitions are of Argoverse data; set [data] source = "
                             "\"argoverse\" or \"av2\" with cache and validation_cache")
    spec = StudySpec(
        base=base, strategies=entries, seeds=_seeds(study.get("seeds", 5)), factors=factors,
        reference=reference, metric=metric, rounds=tuple(rounds),
        targets={str(k): float(v) for k, v in targets.items()}, threads=threads, pretrain=pretrain,
    )
    _check_runs(spec)
    return spec


def _pretrain(table: Any) -> PretrainSpec | None:
    """[study.pretrain] as a :class:`PretrainSpec` (None where the table is absent)."""
    if table is None:
        return None
    if not isinstance(table, Mapping):
        raise StudySpecError(f"[study] pretrain: a table [study.pretrain] (e.g. rounds = 8), got {table!r}")
    for key in table:
        if key not in PRETRAIN_KEYS:
            raise StudySpecError(f"[study.pretrain]: unknown key {key!r}{did_you_mean(key, PRETRAIN_KEYS)} "
                                 f"(valid: {', '.join(PRETRAIN_KEYS)})")
    for key in ("cosim", "data", "fl", "model"):
        if not isinstance(table.get(key, {}), Mapping):
            raise StudySpecError(f"[study.pretrain] {key}: a table of [{key}] keys, got {table[key]!r}")
    for key in ("seed_offset", "rounds", "epochs"):
        value = table.get(key, 1)
        if isinstance(value, bool) or not isinstance(value, int) or value < (0 if key == "seed_offset" else 1):
            raise StudySpecError(f"[study.pretrain] {key}: an integer >= {0 if key == 'seed_offset' else 1}, got {value!r}")
    drift = table.get("drift", "none")
    if isinstance(drift, str) and drift not in DRIFT_LEVELS:
        raise StudySpecError(f"[study.pretrain] drift: one of {', '.join(DRIFT_LEVELS)} or a number >= 0, got {drift!r}")
    return PretrainSpec(**{k: dict(v) if isinstance(v, Mapping) else v for k, v in table.items()})


def _check_runs(spec: StudySpec) -> None:
    """Build each distinct experiment once; an error names the cell and the label."""
    seed = spec.seeds[0]
    for run in spec.pretrain_runs("recordings"):  # a SUMO pretraining run has its dir: a recording's or [study.pretrain]'s
        try:
            experiment_config(run.doc)
        except (ValueError, TypeError) as exc:
            raise StudySpecError(f"[study.pretrain]: {exc}") from exc
    for cell in spec.cells():
        shared = cell_document(spec.base, cell, seed)
        if spec.pretrain is not None:
            _set(shared, "fl.init", "pretrain")
        for entry in spec.strategies:
            doc = run_document(shared, entry, "recording" if spec.records_fleets(shared) else "")
            try:
                experiment_config(doc)
            except (ValueError, TypeError) as exc:
                raise StudySpecError(f"[study] cell {cell.name}, strategy {entry.label!r}: {exc}") from exc


def experiment_config(doc: Mapping[str, Any]) -> ExperimentConfig:
    """The experiment of one run (the study's own [cosim] keys and the partition scheme are
    handled by the study, not by the experiment)."""
    doc = copy_document(doc)
    cosim = doc.get("cosim", {})
    source, data_dir = doc.get("data", {}).get("source"), doc.get("data", {}).get("dir")
    if (cosim and source == "sumo") or (source == "sumo-replay" and (cosim or not data_dir)):
        from ..online import fleet_config

        fleet_config({k: v for k, v in cosim.items() if k != "duration"})  # validates [cosim]
    data = doc.get("data", {})
    if "partition_scheme" in data:
        data = {k: v for k, v in data.items() if k != "partition_scheme"}
        data.setdefault("partition", "partition.json")
        doc["data"] = data
    return config_from_dict(doc, where="study")


def read_spec_document(text: str, where: str) -> dict[str, Any]:
    """A spec's TOML as a document (``where`` names it in the error)."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise StudySpecError(f"{where}: not valid TOML ({exc})") from exc


def load_spec_text(text: str, where: str) -> StudySpec:
    return parse_spec(read_spec_document(text, where), where)
