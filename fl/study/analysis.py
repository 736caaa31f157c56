"""From a study's run directories to tidy tables: every value of every run, per-run
quantities (final value, area under the curve, rounds to a target, instability), intervals
over seeds, paired differences against the reference, participation and selection.

All tables are pandas frames and are written as CSV. The pairs of a comparison are the
(cell, seed)s in which both labels finished; a constant-velocity run (round 0 only) counts
at every round, as the fixed predictor it is.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ..local_update import AV2_K1_METRICS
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


def quantities(data: StudyData) -> pd.DataFrame:
    """Per run: final value of each metric, area under each curve, rounds to each target
    (default target for a displacement metric: its (cell, seed)'s constant-velocity value,
    so "rounds to beat constant velocity"), instability of L_reg and of minFDE."""
    spec = data.study.spec
    final = data.final_round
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
            if target is not None and meta["baseline"] != "constant_velocity":
                reached = rounds_to(df, metric, target)
                out[f"rounds_to_target:{metric}"] = reached  # NaN where never reached: see reached_target
                out[f"reached_target:{metric}"] = float(math.isfinite(reached))
        for metric in ("train_reg", "val_min_fde"):
            out[f"instability:{metric}"] = instability(df, metric)
        for col in ("download_bytes", "upload_bytes", "client_seconds", "seconds"):
            out[f"total:{col}"] = float(df[col].sum()) if col in df else math.nan
        rows += [{**base, "quantity": k, "value": v} for k, v in out.items()]
    return pd.DataFrame(rows)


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
            "auc:val_min_fde", "auc:train_reg", "instability:train_reg", "rounds_to_target:val_min_fde")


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


def compare(pairs: pd.DataFrame, seed: int = 0, relative: bool = False) -> dict[str, float]:
    """Mean paired difference (x - ref; relative: / ref), its bootstrap interval, Wilcoxon p."""
    d = (pairs["x"] - pairs["ref"]).to_numpy(dtype=float)
    if relative:
        d = d / pairs["ref"].abs().to_numpy(dtype=float)
    b = stats.bootstrap_interval(d, seed=seed)
    return {"n": len(d), "mean_diff": b.mean, "ci_low": b.low, "ci_high": b.high, "p_wilcoxon": stats.wilcoxon_p(d),
            "p_min": stats.smallest_wilcoxon_p(len(d))}


def paired_table(per_run: pd.DataFrame, labels: Sequence[str], reference: str, cells: Sequence[str], seed: int = 0) -> pd.DataFrame:
    """paired.csv: every label against the reference, per cell and quantity; Holm-adjusted
    across the labels x cells of one quantity (one family per quantity)."""
    rows = []
    for quantity in COMPARED:
        family = []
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
        for row, p in zip(family, stats.holm([r["p_wilcoxon"] for r in family])):
            row["p_holm"] = p
        rows += family
    cols = ["quantity", "cell", "label", "reference", "n", "mean", "reference_mean", "mean_diff", "ci_low", "ci_high",
            "p_wilcoxon", "p_holm", "p_min"]
    return pd.DataFrame(rows, columns=cols)


# ----------------------------------------------------------------------------- participation


def participation(data: StudyData, client_info: Mapping[str, Mapping[str, Mapping[str, float]]]) -> pd.DataFrame:
    """Per federated run: Gini of train counts over the clients that could train, the share
    ever trained, and the rank correlation of train counts with K_c and with the client's
    data shift (``client_info[recording][client] = {"size", "shift"}``), and, where the
    strategy queried values, with being selected among the candidates."""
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
        rows.append({
            "run_id": run.run_id, "cell": run.cell.name, "seed": run.seed, "label": run.entry.label,
            "clients": pool, "gini": stats.gini(train), "share_trained": len(counts) / pool if pool else math.nan,
            "corr_size": stats.spearman([counts.get(c, 0) for c in info], [info[c]["size"] for c in info]),
            "corr_shift": stats.spearman([counts.get(c, 0) for c in info], [info[c]["shift"] for c in info]),
            "corr_value": value_corr,
        })
    return pd.DataFrame(rows, columns=["run_id", "cell", "seed", "label", "clients", "gini", "share_trained",
                                       "corr_size", "corr_shift", "corr_value"])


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
        if config.data.source == "sumo-online":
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
