"""From a study's run directories to tidy tables: every value of every run, per-run
quantities (final value, area under the curve, rounds to a target, instability), intervals
over seeds, paired differences against the reference, participation and selection.

All tables are pandas frames and are written as CSV. The pairs of a comparison are the
(cell, seed)s in which both labels finished; a run of a fixed predictor (round 0 only: a
non-learned baseline, or the pretrained start model scored without adaptation) counts at
every round, as the fixed predictor it is.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ...engine.config import FederatedConfig
from ...engine.local_update import AV2_K1_METRICS
from ..baselines import FIXED_BASELINES, REFERENCE_BASELINES
from ..online import DEFAULT_ADVANCE, DEFAULT_WARMUP
from ..run_dir import read_rounds
from . import stats
from .runner import Study
from .spec import RunSpec

#: the per-round columns kept in runs.csv
ROUND_METRICS = ("val_min_ade", "val_min_fde", "val_mr", "val_nll", "val_brier_min_fde", "val_loss", "train_reg", "train_loss")
#: the per-round columns of Argoverse 2 runs kept beside them (AV2's K = 1 metrics)
AV2_ROUND_METRICS = tuple(f"val_{m}" for m in AV2_K1_METRICS)
#: lower is better for every metric the study compares
DISPLACEMENT = ("val_min_ade", "val_min_fde", "val_mr")
#: baselines that learn nothing from the fleet: the floor a trained model has to beat
NON_LEARNED = REFERENCE_BASELINES
#: the baseline that scores the start model without adaptation: a trained-model reference
START_MODEL = "pretrained"
#: baselines whose runs are round 0 only and count at every round
FIXED = FIXED_BASELINES
#: the data sources whose rounds run on the online clock: a live fleet, or a recording replayed on it
ONLINE_SOURCES = ("sumo-online", "sumo-replay")
#: a run has recovered from a drift event once its minFDE is within this share of the pre-event value
RECOVERY_TOLERANCE = 0.05

log = logging.getLogger(__name__)


@dataclass
class StudyData:
    """A study's finished runs, loaded."""

    study: Study
    rounds: dict[str, pd.DataFrame]  # run id -> rounds.csv
    meta: pd.DataFrame  # one row per finished run: run_id, cell, seed, label, factor levels

    @property
    def final_round(self) -> int:
        trained = [int(df["round"].max()) for df in self.rounds.values() if int(df["round"].max()) > 0]
        return max(trained) if trained else 0


def load(study: Study) -> StudyData:
    rows, rounds = [], {}
    for run in study.runs:
        if not study.finished(run):
            continue
        rounds[run.run_id] = read_rounds(study.run_dir(run))
        rows.append({"run_id": run.run_id, "cell": run.cell.name, "seed": run.seed, "label": run.entry.label,
                     "baseline": run.entry.baseline, **{f"factor_{k}": v for k, v in run.cell.levels}})
    return StudyData(study, rounds, pd.DataFrame(rows, columns=["run_id", "cell", "seed", "label", "baseline"] + [
        f"factor_{k}" for k, _ in study.spec.factors]))


# ----------------------------------------------------------------------------- tidy values


def tidy_rounds(data: StudyData) -> pd.DataFrame:
    """runs.csv: one row per run x round x metric, with the cell's factor levels, the label
    and the seed."""
    frames = []
    for _, meta in data.meta.iterrows():
        df = data.rounds[meta["run_id"]]
        cols = [c for c in (*ROUND_METRICS, *AV2_ROUND_METRICS) if c in df]
        long = df[["round", *cols]].melt(id_vars="round", var_name="metric", value_name="value").dropna(subset=["value"])
        for key, value in meta.items():
            long[key] = value
        frames.append(long)
    columns = [*data.meta.columns, "round", "metric", "value"]
    return pd.concat(frames, ignore_index=True)[columns] if frames else pd.DataFrame(columns=columns)


def value_at(df: pd.DataFrame, metric: str, round_num: int) -> float:
    """A run's ``metric`` at ``round_num`` (a round-0-only run: its one value)."""
    if metric not in df:
        return math.nan
    if int(df["round"].max()) == 0:
        series = df[metric].dropna()
        return float(series.iloc[0]) if len(series) else math.nan
    hit = df.loc[df["round"] == round_num, metric].dropna()
    return float(hit.iloc[0]) if len(hit) else math.nan


def _curve(df: pd.DataFrame, metric: str, first: int = 1) -> pd.Series:
    if metric not in df:
        return pd.Series(dtype=float)
    return df.loc[df["round"] >= first, ["round", metric]].dropna().set_index("round")[metric]


def area_under(df: pd.DataFrame, metric: str) -> float:
    """The curve's mean height over its rounds (trapezoid area / span): lower = lower sooner.
    A round-0-only run: its one value."""
    if int(df["round"].max()) == 0:
        return value_at(df, metric, 0)
    curve = _curve(df, metric)
    if len(curve) < 2:
        return float(curve.iloc[0]) if len(curve) else math.nan
    x = curve.index.to_numpy(dtype=float)
    return float(np.trapezoid(curve.to_numpy(dtype=float), x) / (x[-1] - x[0]))


def rounds_to(df: pd.DataFrame, metric: str, target: float) -> float:
    """The first evaluated round at which ``metric`` <= ``target``; NaN if never."""
    curve = _curve(df, metric)
    hit = curve[curve <= target]
    return float(hit.index[0]) if len(hit) else math.nan


def instability(df: pd.DataFrame, metric: str) -> float:
    """Mean |change| of ``metric`` between consecutive recorded rounds, relative to its mean:
    how much the round-wise curve jumps (the paper's "stable round-wise performance")."""
    curve = _curve(df, metric)
    if len(curve) < 3:
        return math.nan
    values = curve.to_numpy(dtype=float)
    return float(np.abs(np.diff(values)).mean() / abs(values.mean()))


def recovery_rounds(curve: pd.Series, event_round: int, tolerance: float = RECOVERY_TOLERANCE) -> tuple[float, bool]:
    """Rounds after a drift event until the curve (index = round, values = minFDE) is back
    within ``tolerance`` of its pre-event value (its last value at or before
    ``event_round``), and whether that went unseen (censored): a curve that never comes back
    gives the rounds from the event to its last evaluated round, censored. NaN (censored)
    where the curve has no value at or before the event or none after it."""
    curve = curve.dropna().sort_index()
    before, after = curve[curve.index <= event_round], curve[curve.index > event_round]
    if before.empty or after.empty:
        return math.nan, True
    back = after[after <= (1.0 + tolerance) * float(before.iloc[-1])]
    if len(back):
        return float(back.index[0] - event_round), False
    return float(after.index[-1] - event_round), True


@cache
def drift_times(scenario: str) -> tuple[float, ...]:
    """The simulated times (s) at which a scenario's drift schedule changes the traffic:
    every event's ``at`` and, for an event that ends, its ``until``. A scenario that cannot
    be loaded here (a folder of another machine) gives none, with a warning."""
    from fltp.scenarios.registry import ScenarioError, load_scenario

    try:
        events = load_scenario(scenario).schedule
    except ScenarioError as exc:
        log.warning("no drift events for scenario %r: %s", scenario, exc)
        return ()
    times = {float(e.at) for e in events} | {float(e.params["until"]) for e in events if "until" in e.params}
    return tuple(sorted(times))


def event_rounds(run_doc: Mapping[str, Any]) -> list[int]:
    """The rounds after which a drift event reaches an online run's training data (and a
    replayed run's rolling validation, which ends at the same clock): round r
    trains on a fleet that has simulated ``warmup + (r - 1) * advance`` seconds, so an event
    at time t falls after round ``floor((t - warmup) / advance) + 1``, the last round whose
    data predates it. Only events a later round sees count (not those during the warm-up,
    which shape every round's data, nor those after the last round); events falling after
    the same round are one. Recorded (non-online) runs have no rounds-to-time mapping: none."""
    cosim = run_doc.get("cosim") or {}
    if run_doc.get("data", {}).get("source") not in ONLINE_SOURCES or not cosim.get("schedule", True) \
            or float(cosim.get("schedule_strength", 1.0)) <= 0 or "scenario" not in cosim:
        return []
    warmup = float(cosim.get("warmup", DEFAULT_WARMUP))
    advance = float(cosim.get("advance", DEFAULT_ADVANCE))
    last = int(run_doc.get("fl", {}).get("rounds", FederatedConfig.rounds))
    rounds = {math.floor((t - warmup) / advance) + 1 for t in drift_times(str(cosim["scenario"])) if t >= warmup}
    return sorted(r for r in rounds if r < last)


def quantities(data: StudyData) -> pd.DataFrame:
    """Per run: final value of each metric, area under each curve, rounds to each target
    (default target for a displacement metric: its (cell, seed)'s constant-velocity value,
    so "rounds to beat constant velocity"), instability of L_reg and of minFDE, and for a
    learned model final minFDE against the best non-learned baseline and the pretrained start
    model of its (cell, seed) (:func:`against_baselines`). An online run with drift events
    (:func:`event_rounds`) adds the rounds it takes to recover from an event, the mean over
    the schedule's events (each event weighs alike; an unrecovered one counts its rounds to
    the end), and the share of its events it did not recover from by the end. A replayed
    online run (a study's online cell) scores each round on its held-out egos' scenes of the
    last ``[cosim] eval_window`` seconds, so this measures how long the model takes to be
    back to its pre-event error on the drifted fleet; a live one (``sumo-online``) validates
    on the warm-up's scenes, the pre-drift fleet."""
    spec = data.study.spec
    final = data.final_round
    docs = {run.run_id: run.doc for run in data.study.runs}
    cv = data.meta[data.meta["baseline"] == "constant_velocity"]
    cv_value = {(m["cell"], m["seed"]): data.rounds[m["run_id"]] for _, m in cv.iterrows()}
    rows = []
    for _, meta in data.meta.iterrows():
        df = data.rounds[meta["run_id"]]
        base = {k: meta[k] for k in data.meta.columns}
        out: dict[str, float] = {}
        for metric in (*ROUND_METRICS, *(m for m in AV2_ROUND_METRICS if m in df)):
            out[f"final:{metric}"] = value_at(df, metric, final)
            out[f"auc:{metric}"] = area_under(df, metric)
        for metric in DISPLACEMENT:
            target = spec.targets.get(metric)
            if target is None and (meta["cell"], meta["seed"]) in cv_value:
                target = value_at(cv_value[(meta["cell"], meta["seed"])], metric, 0)
            if target is not None and meta["baseline"] not in FIXED:
                reached = rounds_to(df, metric, target)
                out[f"rounds_to_target:{metric}"] = reached  # NaN where never reached: see reached_target
                out[f"reached_target:{metric}"] = float(math.isfinite(reached))
        for metric in ("train_reg", "val_min_fde"):
            out[f"instability:{metric}"] = instability(df, metric)
        for col in ("download_bytes", "upload_bytes", "client_seconds", "seconds"):
            out[f"total:{col}"] = float(df[col].sum()) if col in df else math.nan
        events = event_rounds(docs.get(meta["run_id"], {})) if meta["baseline"] not in FIXED else []
        recoveries = [recovery_rounds(_curve(df, "val_min_fde", first=0), e) for e in events]
        recoveries = [(r, c) for r, c in recoveries if math.isfinite(r)]
        if recoveries:
            out["recovery_rounds:val_min_fde"] = float(np.mean([r for r, _ in recoveries]))
            out["recovery_censored:val_min_fde"] = float(np.mean([c for _, c in recoveries]))
        rows += [{**base, "quantity": k, "value": v} for k, v in out.items()]
    table = pd.DataFrame(rows)
    if table.empty:
        return table
    finals = table[table["quantity"] == "final:val_min_fde"]
    against = against_baselines(finals.rename(columns={"value": "val_min_fde"}))
    extra = [against[[*data.meta.columns, column]].rename(columns={column: "value"})
             .assign(quantity=f"{column}:val_min_fde").dropna(subset=["value"])
             for column in ("ratio_best_baseline", "vs_pretrained")]
    return pd.concat([table, *extra], ignore_index=True)


def values_at_round(data: StudyData, metric: str, round_num: int) -> pd.DataFrame:
    """Every finished run's ``metric`` at ``round_num`` (a fixed predictor: its one value):
    the run's meta columns and a column named ``metric``."""
    values = [value_at(data.rounds[m["run_id"]], metric, round_num) for _, m in data.meta.iterrows()]
    return data.meta.assign(**{metric: values})


def against_baselines(values: pd.DataFrame, metric: str = "val_min_fde") -> pd.DataFrame:
    """For every learned label (any baseline but a non-learned one) of each (cell, seed):
    ``ratio_best_baseline`` = its ``metric`` / the lowest of the non-learned baselines'
    there (below 1: it beats every one), with ``best_baseline`` naming that baseline's
    label; and, except for the start model itself, ``vs_pretrained`` = (value - the
    pretrained start model's) / the start model's, its gain from adapting (below 0: better).
    NaN where the (cell, seed) has no such run."""
    def best(group: pd.DataFrame) -> pd.Series:
        fixed = group[group["baseline"].isin(NON_LEARNED)].dropna(subset=[metric])
        start = group.loc[group["baseline"] == START_MODEL, metric].dropna()
        row = fixed.loc[fixed[metric].idxmin()] if len(fixed) else None
        return pd.Series({"best_value": row[metric] if row is not None else math.nan,
                          "best_baseline": row["label"] if row is not None else None,
                          "start_value": float(start.mean()) if len(start) else math.nan})

    learned = values[~values["baseline"].isin(NON_LEARNED)]
    if learned.empty:
        return learned.assign(best_baseline=None, ratio_best_baseline=math.nan, vs_pretrained=math.nan)
    refs = values.groupby(["cell", "seed"]).apply(best, include_groups=False).reset_index()
    out = learned.merge(refs, on=["cell", "seed"], how="left")
    out["ratio_best_baseline"] = out[metric] / out["best_value"]
    gain = (out[metric] - out["start_value"]) / out["start_value"]
    out["vs_pretrained"] = gain.where(out["baseline"] != START_MODEL)
    return out.drop(columns=["best_value", "start_value"])


# ----------------------------------------------------------------------------- summaries


def summarise(tidy: pd.DataFrame, per_run: pd.DataFrame, final_round: int, rounds: Sequence[int] = (),
              seed: int = 0) -> pd.DataFrame:
    """summary.csv: label, cell, metric, round, mean, t-interval (ci_low, ci_high),
    bootstrap interval (boot_low, boot_high), n (seeds with a value). Every evaluated round
    gets its t-interval; the bootstrap is drawn at the chosen ``rounds``, round 0 and the
    final round (NaN elsewhere: thousands of resamples per row add up). Per-run quantities
    are rows with ``metric`` = ``kind:column`` at the final round; ``rounds_to_target``
    averages the runs that reached the target, ``reached_target`` is the share that did."""
    chosen = {0, final_round, *rounds}
    rows = []
    q = per_run.rename(columns={"quantity": "metric"}).assign(round=final_round)
    keys = ["label", "cell", "metric", "round"]
    for frame in (tidy, q):
        for key, grp in frame.groupby(keys, sort=False):
            values = grp["value"].to_numpy()
            t = stats.t_interval(values)
            if t.n == 0:
                continue  # e.g. a quantity a baseline does not have
            boot = stats.bootstrap_interval(values, seed=seed) if key[3] in chosen else None
            rows.append({**dict(zip(keys, key)), "mean": t.mean, "ci_low": t.low, "ci_high": t.high,
                         "boot_low": boot.low if boot else math.nan, "boot_high": boot.high if boot else math.nan,
                         "n": t.n})
    return pd.DataFrame(rows, columns=[*keys, "mean", "ci_low", "ci_high", "boot_low", "boot_high", "n"])


#: the per-run quantities compared against the reference
COMPARED = ("final:val_min_fde", "final:val_min_ade", "final:val_mr", "final:val_nll", "final:val_brier_min_fde",
            "auc:val_min_fde", "auc:train_reg", "instability:train_reg", "rounds_to_target:val_min_fde",
            "recovery_rounds:val_min_fde")


def pair_values(per_run: pd.DataFrame, quantity: str, label: str, reference: str,
                cells: Sequence[str] | None = None) -> pd.DataFrame:
    """The (cell, seed) pairs where both labels have ``quantity``: columns cell, seed, x, ref."""
    q = per_run[per_run["quantity"] == quantity]
    if cells is not None:
        q = q[q["cell"].isin(list(cells))]
    a = q[q["label"] == label].set_index(["cell", "seed"])["value"]
    b = q[q["label"] == reference].set_index(["cell", "seed"])["value"]
    both = pd.concat([a.rename("x"), b.rename("ref")], axis=1, join="inner").dropna()
    return both.reset_index()


def differences(pairs: pd.DataFrame, relative: bool = False) -> np.ndarray:
    """The paired differences x - ref (relative: divided by |ref|)."""
    d = (pairs["x"] - pairs["ref"]).to_numpy(dtype=float)
    return d / pairs["ref"].abs().to_numpy(dtype=float) if relative else d


def compare(pairs: pd.DataFrame, seed: int = 0, relative: bool = False) -> dict[str, float]:
    """Mean paired difference (x - ref; relative: / ref), its bootstrap interval, Wilcoxon p."""
    d = differences(pairs, relative)
    b = stats.bootstrap_interval(d, seed=seed)
    return {"n": len(d), "mean_diff": b.mean, "ci_low": b.low, "ci_high": b.high, "p_wilcoxon": stats.wilcoxon_p(d),
            "p_min": stats.smallest_wilcoxon_p(len(d))}


def family_alpha(pvalues: Sequence[float], alpha: float = stats.ALPHA) -> float:
    """The per-test level of a Holm family for its minimum detectable effects: alpha / m,
    m = the tests Holm counts (finite p). Holm rejects the smallest p at this level and the
    others at up to alpha, so it is the conservative (Bonferroni) bound of every step."""
    m = int(np.isfinite(np.asarray(pvalues, dtype=float)).sum())
    return alpha / max(m, 1)


def paired_table(per_run: pd.DataFrame, labels: Sequence[str], reference: str, cells: Sequence[str], seed: int = 0) -> pd.DataFrame:
    """paired.csv: every label against the reference, per cell and quantity; Holm-adjusted
    across the labels x cells of one quantity (one family per quantity). ``mde`` is the
    minimum detectable effect at 80% power and the family's alpha / m
    (:func:`family_alpha`, :func:`~fltp.fl.experiments.study.stats.minimum_detectable_effect`);
    ``mde_relative`` = ``mde`` / |reference mean|, on the scale of the forest plot."""
    rows = []
    for quantity in COMPARED:
        family, diffs = [], []
        for cell in cells:
            for label in labels:
                if label == reference:
                    continue
                pairs = pair_values(per_run, quantity, label, reference, [cell])
                if pairs.empty:
                    continue
                family.append({"quantity": quantity, "cell": cell, "label": label, "reference": reference,
                               "reference_mean": float(pairs["ref"].mean()), "mean": float(pairs["x"].mean()),
                               **compare(pairs, seed)})
                diffs.append(differences(pairs))
        pvalues = [r["p_wilcoxon"] for r in family]
        alpha = family_alpha(pvalues)
        for row, p, d in zip(family, stats.holm(pvalues), diffs):
            row["p_holm"] = p
            row["mde"] = stats.minimum_detectable_effect(d, alpha)
            row["mde_relative"] = row["mde"] / abs(row["reference_mean"]) if row["reference_mean"] else math.nan
        rows += family
    cols = ["quantity", "cell", "label", "reference", "n", "mean", "reference_mean", "mean_diff", "ci_low", "ci_high",
            "p_wilcoxon", "p_holm", "p_min", "mde", "mde_relative"]
    return pd.DataFrame(rows, columns=cols)


# ----------------------------------------------------------------------------- participation


def participation(data: StudyData, client_info: Mapping[str, Mapping[str, Mapping[str, float]]]) -> pd.DataFrame:
    """Per federated run: Gini of train counts over the clients that could train, the share
    ever trained, and the rank correlation of train counts with K_c and with the client's
    data shift (``client_info[recording][client] = {"size", "shift"}``), where the
    strategy queried values, with being selected among the candidates, and the share of
    aggregated updates that were hostile (``[fl.byzantine]``)."""
    rows = []
    for run in data.study.runs:
        if run.run_id not in data.rounds or not run.entry.trains_federated:
            continue
        df = data.rounds[run.run_id]
        df = df[df["round"] > 0]
        counts: dict[str, int] = {}
        for ids in df.get("returned", pd.Series(dtype=object)):
            for cid in ids:
                counts[cid] = counts.get(cid, 0) + 1
        info = client_info.get(data_key(run), {})
        universe = sorted(set(info) | set(counts))
        pool = max(len(universe), int(df["num_available"].max()) if "num_available" in df else 0)
        train = [counts.get(c, 0) for c in universe] + [0] * (pool - len(universe))
        value_corr = _value_selection_correlation(df)
        returned = sum(counts.values())
        hostile = float(df["byzantine_returned"].fillna(0).sum()) if "byzantine_returned" in df else math.nan
        rows.append({
            "run_id": run.run_id, "cell": run.cell.name, "seed": run.seed, "label": run.entry.label,
            "clients": pool, "gini": stats.gini(train), "share_trained": len(counts) / pool if pool else math.nan,
            "corr_size": stats.spearman([counts.get(c, 0) for c in info], [info[c]["size"] for c in info]),
            "corr_shift": stats.spearman([counts.get(c, 0) for c in info], [info[c]["shift"] for c in info]),
            "corr_value": value_corr,
            "share_byzantine": hostile / returned if returned else math.nan,
        })
    return pd.DataFrame(rows, columns=["run_id", "cell", "seed", "label", "clients", "gini", "share_trained",
                                       "corr_size", "corr_shift", "corr_value", "share_byzantine"])


def _value_selection_correlation(df: pd.DataFrame) -> float:
    """Rank correlation, over all queried candidates, of the reported value with being trained."""
    if "candidate_values" not in df:
        return math.nan
    values, chosen = [], []
    for cands, vals, sel in zip(df["candidates"], df["candidate_values"], df["selected"]):
        for c, v in zip(cands, vals):
            if v is not None:
                values.append(float(v))
                chosen.append(1.0 if c in sel else 0.0)
    return stats.spearman(values, chosen)


def data_key(run: RunSpec) -> str:
    """What the runs of one (cell, seed) share: their recording, or the pair itself."""
    return run.recording or f"{run.cell.slug}/seed{run.seed}"


def client_info(study: Study) -> dict[str, dict[str, dict[str, float]]]:
    """For each recording (or run, for other sources) the training clients' K_c and data
    shift: |mean target speed at the current step - the mean over the training clients|."""
    from ..experiment import build_data
    from .spec import experiment_config

    out: dict[str, dict[str, dict[str, float]]] = {}
    for run in study.runs:
        key = data_key(run)
        if key in out or not run.entry.trains_federated or not study.finished(run):
            continue
        config = experiment_config(run.doc)
        if config.data.source in ONLINE_SOURCES:
            out[key] = _online_clients(study.run_dir(run))
            continue
        clients, _ = build_data(config.data)
        speeds = {c.client_id: _mean_speed(c.scenes()) for c in clients}  # type: ignore[union-attr]
        fleet_mean = float(np.nanmean(list(speeds.values()))) if speeds else math.nan
        out[key] = {c.client_id: {"size": float(c.num_scenes), "shift": abs(speeds[c.client_id] - fleet_mean)}
                    for c in clients}  # type: ignore[union-attr]
    return out


def _online_clients(run_dir: Path) -> dict[str, dict[str, float]]:
    log = run_dir / "clients.csv"
    if not log.is_file():
        return {}
    df = pd.read_csv(log)
    df = df[~df["validation"].astype(bool)]
    return {str(c): {"size": float(g["num_scenes"].max()), "shift": math.nan} for c, g in df.groupby("client")}


def _mean_speed(scenes: Sequence[Any]) -> float:
    """Mean speed (m/s) of the scenes' target agents over the last observed step."""
    speeds = []
    for s in scenes:
        a = s.agent_index
        if bool(s.padding_mask[a, 18]) or bool(s.padding_mask[a, 19]):
            continue
        speeds.append(float((s.positions[a, 19] - s.positions[a, 18]).norm()) / 0.1)
    return float(np.mean(speeds)) if speeds else math.nan
