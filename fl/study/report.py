"""A study's outputs: runs.csv, quantities.csv, summary.csv, paired.csv, participation.csv,
plots, and study.md with a Claims section that tests the paper's qualitative claims on this
fleet and says holds / does not hold / inconclusive with the numbers behind each verdict.

A claim pools its pairs over the cells (n = cells x seeds) as relative differences
(x - ref) / ref, so cells of different difficulty weigh alike; a verdict needs the
bootstrap interval of the mean relative difference on one side of zero *and* a
Holm-adjusted Wilcoxon p below 0.05 (Holm over the claims tested).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from fltp.model import atomic_path, atomic_write_text

from . import analysis, stats
from .runner import MANIFEST_FILE, Study, read_json
from .spec import StrategyEntry, slug

ALPHA = 0.05
PANELS = (("val_min_fde", "minFDE (m)"), ("val_min_ade", "minADE (m)"), ("train_reg", "training $L_{reg}$"), ("val_nll", "NLL"))
TABLE = (("val_min_ade", "minADE"), ("val_min_fde", "minFDE"), ("val_mr", "MR"), ("val_nll", "NLL"))
#: the columns added where the runs record Argoverse 2's K = 1 metrics (AV2 data)
AV2_TABLE = (("val_k1_min_ade", "minADE K=1"), ("val_k1_min_fde", "minFDE K=1"), ("val_k1_mr", "MR K=1"),
             ("val_brier_min_fde", "brier-minFDE"))


def _csv(df: pd.DataFrame, path: Path) -> None:
    with atomic_path(path) as tmp:
        df.to_csv(tmp, index=False)


# ----------------------------------------------------------------------------- claims


@dataclass(frozen=True)
class Claim:
    text: str
    label: str | None  # x
    reference: str | None  # ref; the claim is "x lower than ref"
    quantity: str
    meaning: str  # what the quantity measures


def _f2(entry: StrategyEntry, base_fl: Mapping[str, Any]) -> float:
    return float(entry.fl.get("f2", base_fl.get("f2", 0.15)))


def _metric(entry: StrategyEntry) -> str | None:
    name = str(entry.fl.get("strategy", ""))
    if name in ("alfltp-au", "alfltp-nll"):
        return name.split("-")[1]
    if name == "alfltp":
        return str(dict(entry.fl.get("strategy_params", {})).get("metric", "nll"))
    return None


def _rates(wide: StrategyEntry | None, main: StrategyEntry | None, base_fl: Mapping[str, Any]) -> str:
    if wide is None or main is None:
        return "f2 = 0.30 vs 0.15"
    return f"f2 = {_f2(wide, base_fl):.2f} vs {_f2(main, base_fl):.2f}"


def claims(study: Study) -> list[Claim]:
    """The paper's qualitative claims mapped onto this study's labels (None: no such label)."""
    spec = study.spec
    base_fl = spec.base.get("fl", {})
    fltp = next((e.label for e in spec.strategies if e.fl.get("strategy", base_fl.get("strategy", "fltp")) == "fltp"
                 and not e.baseline), None)
    local = next((e.label for e in spec.strategies if e.baseline == "local_only"), None)
    au = sorted((e for e in spec.strategies if _metric(e) == "au"), key=lambda e: abs(_f2(e, base_fl) - 0.15))
    nll = sorted((e for e in spec.strategies if _metric(e) == "nll"), key=lambda e: abs(_f2(e, base_fl) - 0.15))
    au_main = au[0] if au else None
    au_wide = next((e for e in au[1:] if _f2(e, base_fl) > _f2(au[0], base_fl)), None) if au else None
    nll_main = next((e.label for e in nll if au_main is None or _f2(e, base_fl) == _f2(au_main, base_fl)),
                    nll[0].label if nll else None)
    return [
        Claim("FL beats local-only training (lower final minFDE)", fltp, local, "final:val_min_fde",
              "final validation minFDE"),
        Claim("ALFLTP-AU reaches a lower L_reg sooner than FLTP (lower area under the training L_reg curve)",
              au_main.label if au_main else None, fltp, "auc:train_reg", "mean training L_reg over the rounds"),
        Claim("AU selection is more stable than NLL selection (smaller round-to-round changes of L_reg)",
              au_main.label if au_main else None, nll_main, "instability:train_reg",
              "mean |round-to-round change| of training L_reg / its mean"),
        Claim(f"ALFLTP-AU with the larger candidate rate beats the smaller ({_rates(au_wide, au_main, base_fl)}; lower "
              "final minFDE; the paper's table favours f2 = 0.30 over 0.15)",
              au_wide.label if au_wide else None, au_main.label if au_main else None, "final:val_min_fde",
              "final validation minFDE"),
    ]


def test_claims(study: Study, per_run: pd.DataFrame, seed: int = 0) -> pd.DataFrame:
    """One row per claim: pooled relative difference, interval, p-values and the verdict."""
    rows = []
    for claim in claims(study):
        row: dict[str, Any] = {"claim": claim.text, "label": claim.label, "reference": claim.reference,
                               "quantity": claim.quantity, "meaning": claim.meaning}
        if claim.label is None or claim.reference is None:
            rows.append({**row, "n": 0, "verdict": "not tested", "note": "the study has no label for one side"})
            continue
        pairs = analysis.pair_values(per_run, claim.quantity, claim.label, claim.reference)
        result = analysis.compare(pairs, seed, relative=True) if len(pairs) else {"n": 0}
        lower = pairs.groupby("cell").apply(lambda g: float((g["x"] - g["ref"]).mean()) < 0, include_groups=False) \
            if len(pairs) else pd.Series(dtype=bool)
        rows.append({**row, **result, "cells_lower": int(lower.sum()), "cells": len(lower)})
    table = pd.DataFrame(rows)
    if "p_wilcoxon" not in table:
        table["p_wilcoxon"] = math.nan
    table["p_holm"] = stats.holm(table["p_wilcoxon"].tolist())
    table["verdict"], table["note"] = zip(*(_verdict(r) for _, r in table.iterrows()))
    return table


def _verdict(row: pd.Series) -> tuple[str, str]:
    if row.get("verdict") == "not tested":
        return "not tested", str(row.get("note", ""))
    n = int(row.get("n", 0) or 0)
    if n < 2:
        return "not tested", "fewer than 2 finished pairs"
    low, high, p = row["ci_low"], row["ci_high"], row["p_holm"]
    significant = math.isfinite(p) and p < ALPHA
    if significant and high < 0:
        return "holds", ""
    if significant and low > 0:
        return "does not hold", "the opposite is significant"
    floor = stats.smallest_wilcoxon_p(n)
    if floor >= ALPHA:
        return "inconclusive", f"with {n} pairs the signed-rank test cannot go below p = {floor:.3g}; add seeds or cells"
    side = "below" if high < 0 else "above" if low > 0 else "around"
    return "inconclusive", f"the interval lies {side} zero but p (Holm) = {p:.3g} >= {ALPHA}"


# ----------------------------------------------------------------------------- plots


def _save(fig: plt.Figure, path: Path) -> Path:
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)
    return path


def plot_curves(tidy: pd.DataFrame, cell: str, path: Path) -> Path | None:
    """The cell's round-wise curves: mean over seeds with a 95% t-interval band; untrained
    baselines (round 0 only) as dashed horizontal lines."""
    sub = tidy[tidy["cell"] == cell]
    if sub.empty:
        return None
    fig, axes = plt.subplots(1, len(PANELS), figsize=(4.2 * len(PANELS), 3.4))
    for ax, (metric, title) in zip(axes, PANELS):
        m = sub[sub["metric"] == metric]
        for i, (label, grp) in enumerate(m.groupby("label", sort=False)):
            color = f"C{i % 10}"
            per_round = grp.groupby("round")["value"]
            if grp["round"].max() == 0:
                ax.axhline(float(per_round.mean().iloc[0]), color=color, linestyle="--", label=label)
                continue
            grp = grp[grp["round"] > 0]
            rows = [(r, stats.t_interval(v.to_numpy())) for r, v in grp.groupby("round")["value"]]
            x = [r for r, _ in rows]
            ax.plot(x, [i.mean for _, i in rows], color=color, label=label, marker="." if len(x) < 30 else None)
            lo = [i.low if math.isfinite(i.low) else i.mean for _, i in rows]
            hi = [i.high if math.isfinite(i.high) else i.mean for _, i in rows]
            ax.fill_between(x, lo, hi, color=color, alpha=0.18, linewidth=0)
        ax.set_title(title)
        ax.set_xlabel("round")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle(f"{cell}: mean over seeds, 95% t-interval", fontsize=10)
    return _save(fig, path)


def plot_forest(paired: pd.DataFrame, quantity: str, path: Path) -> Path | None:
    """Paired differences against the reference, one line per (label, cell), with the
    bootstrap interval."""
    sub = paired[(paired["quantity"] == quantity) & paired["n"].gt(0)]
    if sub.empty:
        return None
    fig, ax = plt.subplots(figsize=(7, 0.35 * len(sub) + 1.4))
    y = np.arange(len(sub))[::-1]
    ax.errorbar(sub["mean_diff"], y, xerr=[sub["mean_diff"] - sub["ci_low"], sub["ci_high"] - sub["mean_diff"]],
                fmt="o", color="C0", ecolor="C0", capsize=3)
    ax.axvline(0.0, color="k", linewidth=0.8)
    ax.set_yticks(y, [f"{r.label} | {r.cell}" for r in sub.itertuples()], fontsize=7)
    ax.set_xlabel(f"{quantity}: label - {sub['reference'].iloc[0]} (95% bootstrap CI)")
    ax.grid(alpha=0.3, axis="x")
    return _save(fig, path)


def plot_heatmap(paired: pd.DataFrame, quantity: str, path: Path) -> Path | None:
    """The relative effect against the reference over the factor grid: labels x cells."""
    sub = paired[paired["quantity"] == quantity]
    if sub.empty or sub["cell"].nunique() < 2:
        return None
    table = sub.assign(rel=100 * sub["mean_diff"] / sub["reference_mean"]).pivot(index="label", columns="cell", values="rel")
    fig, ax = plt.subplots(figsize=(1.4 * table.shape[1] + 3, 0.5 * table.shape[0] + 1.8))
    limit = float(np.nanmax(np.abs(table.to_numpy()))) or 1.0
    im = ax.imshow(table.to_numpy(), cmap="RdBu_r", vmin=-limit, vmax=limit, aspect="auto")
    ax.set_xticks(range(table.shape[1]), table.columns, rotation=30, ha="right", fontsize=7)
    ax.set_yticks(range(table.shape[0]), table.index, fontsize=8)
    for (i, j), v in np.ndenumerate(table.to_numpy()):
        if math.isfinite(v):
            ax.text(j, i, f"{v:+.1f}%", ha="center", va="center", fontsize=7)
    fig.colorbar(im, ax=ax, label=f"% change of {quantity} vs {sub['reference'].iloc[0]} (red: worse)")
    return _save(fig, path)


# ----------------------------------------------------------------------------- study.md


def _fmt(x: float, digits: int = 3) -> str:
    return "–" if x is None or not math.isfinite(float(x)) else f"{x:.{digits}f}"


def _interval(row: pd.Series | None) -> str:
    if row is None:
        return "–"
    ci = f" [{_fmt(row['ci_low'])}, {_fmt(row['ci_high'])}]" if math.isfinite(row["ci_low"]) else ""
    return f"{_fmt(row['mean'])}{ci}"


def _markdown(df: pd.DataFrame) -> str:
    head = "| " + " | ".join(map(str, df.columns)) + " |"
    rule = "|" + "---|" * len(df.columns)
    body = ["| " + " | ".join(map(str, r)) + " |" for r in df.itertuples(index=False)]
    return "\n".join([head, rule, *body])


def result_table(summary: pd.DataFrame, study: Study, round_num: int, final_round: int) -> str:
    """Per cell and label: the metrics at ``round_num`` as mean [95% t-interval] over seeds,
    and minFDE relative to constant velocity (an untrained baseline counts at every round)."""
    lines = []
    at = summary[summary["round"] == round_num].set_index(["cell", "label", "metric"])
    fixed = summary[summary["round"] == 0].set_index(["cell", "label", "metric"])
    untrained = {e.label for e in study.spec.strategies if e.baseline == "constant_velocity"}
    cv_label = next(iter(untrained), None)
    table = TABLE + (AV2_TABLE if summary["metric"].isin(analysis.AV2_ROUND_METRICS).any() else ())
    for cell in [c.name for c in study.spec.cells()]:
        rows = []
        for label in study.spec.labels:
            def get(metric: str, cell: str = cell, label: str = label) -> pd.Series | None:
                if label in untrained:
                    key = (cell, label, metric)
                    return fixed.loc[key] if key in fixed.index else None
                key = (cell, label, f"final:{metric}" if round_num == final_round else metric)
                return at.loc[key] if key in at.index else None

            fde = get("val_min_fde")
            cv = get("val_min_fde", cell, cv_label) if cv_label is not None else None
            ratio = f"{fde['mean'] / cv['mean']:.2f}x" if fde is not None and cv is not None and cv["mean"] else "–"
            n = int(fde["n"]) if fde is not None else 0
            rows.append([label, n, *(_interval(get(q)) for q, _ in table), ratio])
        df = pd.DataFrame(rows, columns=["label", "seeds", *(name for _, name in table), "minFDE / CV"])
        lines += [f"**{cell}** (round {round_num}; mean [95% t-interval] over seeds)\n", _markdown(df), ""]
    return "\n".join(lines)


def _learned(summary: pd.DataFrame, study: Study, final_round: int) -> list[str]:
    """A caveat where trained models do not beat constant velocity (claims about selection
    then compare models that have not learned what a one-line extrapolation knows)."""
    cv_label = next((e.label for e in study.spec.strategies if e.baseline == "constant_velocity"), None)
    fde = summary[(summary["metric"] == "final:val_min_fde") & (summary["round"] == final_round)]
    if cv_label is None or fde.empty:
        return []
    cv = fde[fde["label"] == cv_label].set_index("cell")["mean"]
    trained = [e.label for e in study.spec.strategies if e.baseline != "constant_velocity"]
    rows = fde[fde["label"].isin(trained)]
    beat = [(r.label, r.cell) for r in rows.itertuples() if r.cell in cv.index and r.mean < cv[r.cell]]
    if beat:
        return []
    return [("**Caveat**: no trained label beats constant velocity on final minFDE in any cell, so these claims compare "
            "models that have not yet learned what a constant-velocity extrapolation knows. Train longer (more rounds or "
            "epochs) before reading them as statements about client selection.\n")]


def _claims_section(table: pd.DataFrame) -> list[str]:
    out = ["## Claims\n",
           ("Each of the paper's qualitative claims, tested on this study's fleets. Pairs are (cell, seed)s in which "
           "both labels finished, pooled over the cells as relative differences (label - reference) / reference; "
           "the interval is a 95% percentile bootstrap of their mean; p is the two-sided Wilcoxon signed-rank test, "
           "Holm-adjusted over the claims. *holds* needs the interval below zero and p (Holm) < 0.05; *does not hold* "
           "means the opposite is significant; anything else is *inconclusive*.\n")]
    for r in table.itertuples():
        if r.verdict == "not tested":
            out.append(f"- **{r.claim}**: not tested ({r.note}).")
            continue
        out.append(
            f"- **{r.claim}**: **{r.verdict}**. {r.label} vs {r.reference}, {r.meaning}: mean relative difference "
            f"{100 * r.mean_diff:+.1f}% [{100 * r.ci_low:+.1f}%, {100 * r.ci_high:+.1f}%], n = {r.n} pairs, "
            f"lower in {int(r.cells_lower)} of {int(r.cells)} cells, p = {_fmt(r.p_wilcoxon, 3)}, "
            f"p (Holm) = {_fmt(r.p_holm, 3)}"
            + (f"; {r.note}." if r.note else ".")
        )
    return out


def write_study_report(study: Study) -> Path:
    """Every table and plot of the finished runs, and study.md; returns its path."""
    out = study.out
    plots = out / "plots"
    plots.mkdir(parents=True, exist_ok=True)
    data = analysis.load(study)
    final_round = data.final_round
    tidy = analysis.tidy_rounds(data)
    per_run = analysis.quantities(data) if len(data.meta) else pd.DataFrame(columns=["quantity", "value"])
    summary = analysis.summarise(tidy, per_run, final_round, study.spec.rounds)
    cells = [c.name for c in study.spec.cells()]
    paired = analysis.paired_table(per_run, study.spec.labels, study.spec.reference, cells)
    part = analysis.participation(data, analysis.client_info(study))
    claim_table = test_claims(study, per_run)
    for name, df in (("runs.csv", tidy), ("quantities.csv", per_run), ("summary.csv", summary), ("paired.csv", paired),
                     ("participation.csv", part), ("claims.csv", claim_table)):
        _csv(df, out / name)

    manifest = read_json(out / MANIFEST_FILE) or study.write_manifest(0.0, {})
    done = sum(1 for r in manifest["runs"] if r["status"] == "done")
    lines = [f"# Study: {out.name}\n",
             (f"{done} of {len(manifest['runs'])} runs finished; {len(cells)} cell(s) x {len(study.spec.seeds)} seed(s) x "
             f"{len(study.spec.labels)} label(s). Reference: **{study.spec.reference}**. "
             f"CPU: {manifest.get('cpu', '?')} ({manifest.get('cpu_count', '?')} cores); wall time "
             f"{manifest.get('wall_seconds', 0) / 60:.1f} min.\n")]
    pairing = manifest.get("pairing", {})
    lines.append(f"**Pairing**: {'every' if pairing.get('paired') else 'NOT every'} (cell, seed) gave all its strategies the "
                 "same recording and the same validation scenes (fingerprints in study.json); different seeds recorded "
                 f"{'different' if pairing.get('seeds_distinct') else 'SOME IDENTICAL'} fleets.\n")
    shown = [r for r in study.spec.rounds if 0 < r < final_round] + [final_round]
    lines += ["## Results\n", *(result_table(summary, study, r, final_round) for r in shown)]
    for cell in cells:
        path = plot_curves(tidy, cell, plots / f"curves_{slug(cell)}.png")
        if path:
            lines.append(f"![{cell}](plots/{path.name})\n")
    headline = f"final:{study.spec.metric}"
    lines += ["## Paired differences against the reference\n",
              (f"`{headline}` per cell: label - {study.spec.reference} over the seeds where both finished; 95% bootstrap "
               "interval; Wilcoxon p, Holm-adjusted across the labels x cells of each quantity. With n pairs the smallest "
               "possible two-sided p is 2/2^n (0.25 for 3, 0.0625 for 5). Every quantity: paired.csv.\n")]
    main = paired[paired["quantity"] == headline]
    if len(main):
        show = main[["cell", "label", "n", "mean", "reference_mean", "mean_diff", "ci_low", "ci_high", "p_wilcoxon", "p_holm"]]
        lines.append(_markdown(show.round(4)))
        lines.append("")
    for fn, name in ((plot_forest, "forest.png"), (plot_heatmap, "heatmap.png")):
        path = fn(paired, headline, plots / name)
        if path:
            lines.append(f"![{name[:-4]}](plots/{name})\n")
    lines += _claims_section(claim_table)
    lines += _learned(summary, study, final_round)
    lines += ["", "## Participation and selection\n",
              ("Per label, mean over runs: Gini of train counts (0 = equal turns), share of clients ever trained, rank "
              "correlation of train counts with K_c and with the client's data shift (|its mean target speed - the "
              "fleet's|), and of being trained with the reported value among candidates (strategies that query). "
              "Communication and client compute are totals per run.\n")]
    if len(part):
        agg = part.groupby("label", sort=False)[["gini", "share_trained", "corr_size", "corr_shift", "corr_value"]].mean()
        cost = per_run[per_run["quantity"].isin(["total:download_bytes", "total:upload_bytes", "total:client_seconds"])]
        cost = cost.pivot_table(index="label", columns="quantity", values="value", aggfunc="mean")
        agg = agg.join(cost / [1e6 if "bytes" in c else 1.0 for c in cost.columns], how="left")
        agg = agg.rename(columns={"total:download_bytes": "MB sent", "total:upload_bytes": "MB received",
                                  "total:client_seconds": "client s"})
        lines.append(_markdown(agg.round(3).reset_index()))
    failed = [r for r in manifest["runs"] if r["status"] == "failed"]
    if failed:
        lines += ["", "## Failed runs\n", *(f"- {r['run_id']}: {r.get('error', '')}" for r in failed),
                  "\nRun the same command again to retry them (finished runs are kept)."]
    path = out / "study.md"
    atomic_write_text(path, "\n".join(lines) + "\n")
    return path

