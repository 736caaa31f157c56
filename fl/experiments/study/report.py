"""A study's outputs: runs.csv, quantities.csv, summary.csv, paired.csv, participation.csv,
plots, and study.md with a Claims section that tests the paper's qualitative claims on this
fleet and says holds / does not hold / inconclusive with the numbers behind each verdict.

A claim pools its pairs over the cells (n = cells x seeds) as relative differences
(x - ref) / ref, so cells of different difficulty weigh alike; a verdict needs the
bootstrap interval of the mean relative difference on one side of zero *and* a
Holm-adjusted Wilcoxon p below 0.05 (Holm over the claims tested). Beside each verdict, the
minimum detectable effect says how large a difference the pairs could have shown.

The figures are about the differences between trained models: fixed predictors (the
non-learned baselines and the pretrained start model) are reference lines on the curves and
stay out of the forest plot and the heatmap, whose axes come from the trained labels.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Mapping
from dataclasses import asdict, dataclass, is_dataclass
from pathlib import Path
from typing import Any

import matplotlib.ticker
import numpy as np
import pandas as pd
from fltp.model import atomic_path, atomic_write_text
from fltp.model.plots import figure
from matplotlib.figure import Figure

from . import analysis, stats
from .runner import MANIFEST_FILE, Study, read_json
from .spec import StrategyEntry, slug

ALPHA = stats.ALPHA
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
    untested: str = "the study has no label for one side"  # why, where label or reference is None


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
        *recovery_claims(study),
    ]


RECOVERY_MEANING = (f"rounds after a drift event until minFDE is back within {analysis.RECOVERY_TOLERANCE:.0%} "
                    "of its pre-event value (mean over the events; online cells)")


def recovery_claims(study: Study) -> list[Claim]:
    """"Each selector recovers from a drift event at least as fast as the reference": one
    claim per federated label, pooled over the online cells whose schedule has events; one
    untested claim where there are none."""
    spec = study.spec
    quantity = "recovery_rounds:val_min_fde"
    selectors = [e.label for e in spec.strategies if e.trains_federated and e.label != spec.reference]
    drifting = any(analysis.event_rounds(run.doc) for run in study.runs)
    if not drifting or not selectors:
        why = "no online cell with drift events during the rounds" if not drifting else \
            "the study has no federated label besides the reference"
        return [Claim("Each selector recovers from a drift event at least as fast as the reference", None, None,
                      quantity, RECOVERY_MEANING, why)]
    return [Claim(f"{label} recovers from a drift event at least as fast as {spec.reference} (fewer rounds back to "
                  "its pre-event minFDE)", label, spec.reference, quantity, RECOVERY_MEANING) for label in selectors]


def test_claims(study: Study, per_run: pd.DataFrame, seed: int = 0) -> pd.DataFrame:
    """One row per claim: pooled relative difference, interval, p-values, the minimum
    detectable relative effect (``mde``, at alpha / the claims tested: see
    :func:`~fltp.fl.experiments.study.analysis.family_alpha`) and the verdict."""
    rows, diffs = [], []
    for claim in claims(study):
        row: dict[str, Any] = {"claim": claim.text, "label": claim.label, "reference": claim.reference,
                               "quantity": claim.quantity, "meaning": claim.meaning}
        if claim.label is None or claim.reference is None:
            rows.append({**row, "n": 0, "verdict": "not tested", "note": claim.untested})
            diffs.append([])
            continue
        pairs = analysis.pair_values(per_run, claim.quantity, claim.label, claim.reference)
        result = analysis.compare(pairs, seed, relative=True) if len(pairs) else {"n": 0}
        lower = pairs.groupby("cell").apply(lambda g: float((g["x"] - g["ref"]).mean()) < 0, include_groups=False) \
            if len(pairs) else pd.Series(dtype=bool)
        rows.append({**row, **result, "cells_lower": int(lower.sum()), "cells": len(lower)})
        diffs.append(analysis.differences(pairs, relative=True) if len(pairs) else [])
    table = pd.DataFrame(rows)
    if "p_wilcoxon" not in table:
        table["p_wilcoxon"] = math.nan
    table["p_holm"] = stats.holm(table["p_wilcoxon"].tolist())
    alpha = analysis.family_alpha(table["p_wilcoxon"].tolist())
    table["mde"] = [stats.minimum_detectable_effect(d, alpha) for d in diffs]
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


def _save(fig: Figure, path: Path, layout: bool = True) -> Path:
    if layout:
        fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    return path


def _fixed_labels(study: Study) -> set[str]:
    """The labels of the study's fixed predictors: the non-learned baselines and the start model."""
    return {e.label for e in study.spec.strategies if e.baseline in analysis.FIXED}


def plot_curves(tidy: pd.DataFrame, cell: str, path: Path, fixed: Collection[str] = ()) -> Path | None:
    """The cell's round-wise curves of the trained labels: mean over seeds with a light 95%
    t-interval band; ``fixed`` labels (fixed predictors, round 0 only) as dashed reference
    lines; one legend entry per label, below the panels."""
    sub = tidy[tidy["cell"] == cell]
    if sub.empty:
        return None
    labels = list(dict.fromkeys(sub["label"]))
    colors = {label: f"C{i % 10}" for i, label in enumerate(labels)}
    fig, axes = figure(1, len(PANELS), figsize=(4.2 * len(PANELS), 3.6))
    for ax, (metric, title) in zip(axes, PANELS):
        for label, grp in sub[sub["metric"] == metric].groupby("label", sort=False):
            if label in fixed:
                ax.axhline(float(grp["value"].mean()), color=colors[label], linestyle="--", linewidth=1.1, label=label)
                continue
            rows = [(r, stats.t_interval(v.to_numpy())) for r, v in grp[grp["round"] > 0].groupby("round")["value"]]
            x = [r for r, _ in rows]
            ax.plot(x, [i.mean for _, i in rows], color=colors[label], linewidth=1.4, label=label,
                    marker="." if len(x) < 30 else None, markersize=4)
            lo = [i.low if math.isfinite(i.low) else i.mean for _, i in rows]
            hi = [i.high if math.isfinite(i.high) else i.mean for _, i in rows]
            ax.fill_between(x, lo, hi, color=colors[label], alpha=0.07, linewidth=0)
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("round")
        ax.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
        ax.grid(alpha=0.3)
    handles = {h.get_label(): h for ax in axes for h in ax.get_legend_handles_labels()[0]}
    shown = [k for k in labels if k in handles]
    rows = math.ceil(len(shown) / 5) if shown else 0
    fig.legend([handles[k] for k in shown], shown, loc="lower center", ncol=min(len(shown), 5) or 1, fontsize=8,
               frameon=False)
    fig.suptitle(f"{cell}: mean over seeds, 95% t-interval; dashed: fixed predictors", fontsize=10)
    fig.tight_layout(rect=(0, 0.05 + 0.06 * rows, 1, 1))
    return _save(fig, path, layout=False)


def plot_forest(paired: pd.DataFrame, quantity: str, path: Path, fixed: Collection[str] = ()) -> Path | None:
    """Paired differences of the trained labels against the reference, per (label, cell), in
    % of the reference's mean in that cell, with the 95% bootstrap interval and, shaded, the
    minimum detectable effect (a difference inside it could not have been told from 0).
    ``fixed`` labels (fixed predictors) are left out: their distance would set the axis."""
    sub = paired[(paired["quantity"] == quantity) & paired["n"].gt(0) & ~paired["label"].isin(list(fixed))]
    sub = sub[sub["reference_mean"].abs() > 0]
    if sub.empty:
        return None
    scale = 100 / sub["reference_mean"].abs()
    mean, low, high = sub["mean_diff"] * scale, sub["ci_low"] * scale, sub["ci_high"] * scale
    mde = 100 * sub["mde_relative"] if "mde_relative" in sub else pd.Series(math.nan, index=sub.index)
    fig, ax = figure(figsize=(7.5, 0.32 * len(sub) + 1.8))
    y = np.arange(len(sub))[::-1]
    if mde.notna().any():
        ax.barh(y, 2 * mde.fillna(0), left=-mde.fillna(0), height=0.6, color="0.88", label="±MDE (80% power, Holm α)")
    bounded = low.notna() & high.notna()
    ax.errorbar(mean, y, xerr=[(mean - low).where(bounded, 0), (high - mean).where(bounded, 0)], fmt="o", color="C0",
                ecolor="C0", capsize=3, markersize=4, label="mean, 95% bootstrap CI")
    ax.axvline(0.0, color="k", linewidth=0.8)
    cells = sub["cell"].to_numpy()
    for i in range(1, len(sub)):
        if cells[i] != cells[i - 1]:
            ax.axhline(y[i] + 0.5, color="0.6", linewidth=0.6)
    # the axis fits the estimates (an MDE wider than that is cut at the edge); each MDE is written out
    left = float(np.nanmin([0.0, *low.where(bounded, mean)]))
    right = float(np.nanmax([0.0, *high.where(bounded, mean)]))
    pad = 0.12 * (right - left) or 1.0
    ax.set_xlim(left - pad, right + pad)
    for yi, m in zip(y, mde):
        if math.isfinite(m):
            ax.annotate(f"MDE ±{m:.{0 if m >= 10 else 1}f}%", xy=(1.0, yi), xycoords=("axes fraction", "data"),
                        xytext=(3, 0), textcoords="offset points", va="center", fontsize=6.5, color="0.4")
    ax.set_yticks(y, [f"{r.label} | {r.cell}" for r in sub.itertuples()], fontsize=7)
    ax.set_xlabel(f"{quantity}: (label - {sub['reference'].iloc[0]}) / {sub['reference'].iloc[0]} mean (lower: better)")
    ax.xaxis.set_major_formatter(matplotlib.ticker.PercentFormatter(decimals=0))
    ax.grid(alpha=0.3, axis="x")
    ax.legend(fontsize=7, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=2, frameon=False)
    return _save(fig, path)


def plot_heatmap(paired: pd.DataFrame, quantity: str, path: Path, fixed: Collection[str] = ()) -> Path | None:
    """The relative effect of each trained label against the reference over the factor grid
    (labels x cells), coloured on a scale symmetric around 0 from the trained labels' range;
    ``fixed`` labels are left out."""
    sub = paired[(paired["quantity"] == quantity) & ~paired["label"].isin(list(fixed))]
    if sub.empty or sub["cell"].nunique() < 2:
        return None
    table = sub.assign(rel=100 * sub["mean_diff"] / sub["reference_mean"].abs()).pivot(
        index="label", columns="cell", values="rel")
    table = table.reindex(index=list(dict.fromkeys(sub["label"])), columns=list(dict.fromkeys(sub["cell"])))
    values = table.to_numpy(dtype=float)
    fig, ax = figure(figsize=(1.4 * table.shape[1] + 3, 0.5 * table.shape[0] + 1.8))
    limit = float(np.nanmax(np.abs(values))) if np.isfinite(values).any() else 0.0
    limit = limit or 1.0
    im = ax.imshow(values, cmap="RdBu_r", vmin=-limit, vmax=limit, aspect="auto")
    ax.set_xticks(range(table.shape[1]), table.columns, rotation=30, ha="right", fontsize=7)
    ax.set_yticks(range(table.shape[0]), table.index, fontsize=8)
    for (i, j), v in np.ndenumerate(values):
        if math.isfinite(v):
            ax.text(j, i, f"{v:+.1f}%", ha="center", va="center", fontsize=7,
                    color="white" if abs(v) > 0.6 * limit else "black")
    fig.colorbar(im, ax=ax, label=f"% change of {quantity}\nvs {sub['reference'].iloc[0]} (red: worse)")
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


def display_label(entry: StrategyEntry) -> str:
    """A label as the tables show it: the start model scored as it is says so."""
    if entry.baseline == analysis.START_MODEL and "no adaptation" not in entry.label.lower():
        return f"{entry.label} (no adaptation)"
    return entry.label


def result_table(summary: pd.DataFrame, study: Study, round_num: int, final_round: int,
                 against: pd.DataFrame | None = None) -> str:
    """Per cell and label: the metrics at ``round_num`` as mean [95% t-interval] over seeds
    (a fixed predictor counts at every round) and, from ``against`` (the runs' values at that
    round through :func:`~fltp.fl.experiments.study.analysis.against_baselines`), the mean over seeds of
    each learned label's minFDE / the best non-learned baseline of its (cell, seed) and, with
    a pretrained start model in the study, its gain over that model."""
    lines = []
    at = summary[summary["round"] == round_num].set_index(["cell", "label", "metric"])
    fixed = summary[summary["round"] == 0].set_index(["cell", "label", "metric"])
    untrained = _fixed_labels(study)
    start = any(e.baseline == analysis.START_MODEL for e in study.spec.strategies)
    columns = ["ratio_best_baseline", "vs_pretrained"]
    means = (against.groupby(["cell", "label"])[columns].mean() if against is not None and len(against)
             else pd.DataFrame(columns=columns))
    table = TABLE + (AV2_TABLE if summary["metric"].isin(analysis.AV2_ROUND_METRICS).any() else ())
    for cell in [c.name for c in study.spec.cells()]:
        rows = []
        for entry in study.spec.strategies:
            label = entry.label

            def get(metric: str, cell: str = cell, label: str = label) -> pd.Series | None:
                if label in untrained:
                    key = (cell, label, metric)
                    return fixed.loc[key] if key in fixed.index else None
                key = (cell, label, f"final:{metric}" if round_num == final_round else metric)
                return at.loc[key] if key in at.index else None

            fde = get("val_min_fde")
            rel = means.loc[(cell, label)] if (cell, label) in means.index else pd.Series(math.nan, index=columns)
            ratio = f"{rel['ratio_best_baseline']:.2f}x" if math.isfinite(rel["ratio_best_baseline"]) else "–"
            gain = f"{rel['vs_pretrained']:+.1%}" if math.isfinite(rel["vs_pretrained"]) else "–"
            n = int(fde["n"]) if fde is not None else 0
            rows.append([display_label(entry), n, *(_interval(get(q)) for q, _ in table), ratio,
                         *([gain] if start else [])])
        df = pd.DataFrame(rows, columns=["label", "seeds", *(name for _, name in table), "minFDE / best baseline",
                                         *(["vs pretrained"] if start else [])])
        lines += [f"**{cell}** (round {round_num}; mean [95% t-interval] over seeds)\n", _markdown(df), ""]
    return "\n".join(lines)


def _baseline_note(study: Study) -> str:
    """What the ratio and gain columns of the results tables compare with."""
    names = [e.label for e in study.spec.strategies if e.baseline in analysis.NON_LEARNED]
    start = [display_label(e) for e in study.spec.strategies if e.baseline == analysis.START_MODEL]
    text = (f"*minFDE / best baseline*: a learned label's minFDE over the lowest of {', '.join(names)} in its "
            "(cell, seed), mean over seeds (below 1x: it beats every non-learned baseline)." if names else
            "*minFDE / best baseline*: – (the study has no non-learned baseline).")
    if start:
        text += (f" *vs pretrained*: (minFDE - {start[0]}'s) / {start[0]}'s in its (cell, seed), mean over seeds "
                 "(below 0: adapting helped).")
    return text + "\n"


def _learned(against: pd.DataFrame) -> list[str]:
    """A caveat where no learned model beats the best non-learned baseline (claims about
    selection then compare models that have not learned what a fixed rule knows)."""
    if against.empty or not against["ratio_best_baseline"].notna().any():
        return []
    ratio = against.groupby(["cell", "label"])["ratio_best_baseline"].mean()
    if (ratio < 1).any():
        return []
    best = ", ".join(sorted(set(against["best_baseline"].dropna())))
    return ["", (f"**Caveat**: no trained label beats the best non-learned baseline ({best}) on final minFDE in any "
             "cell, so these claims compare models that have not yet learned what a fixed rule knows. Train longer (more "
             "rounds or epochs) or start from a pretrained model before reading them as statements about client "
             "selection.\n")]


def _regime(study: Study) -> str:
    """The first thing to know about a study's numbers: from scratch, or from a pretrained
    model (a spec without the ``pretrain`` attribute is from scratch)."""
    pretrain = getattr(study.spec, "pretrain", None)
    if pretrain is None:
        return "**Regime**: from scratch (randomly initialised).\n"
    keys = asdict(pretrain) if is_dataclass(pretrain) and not isinstance(pretrain, type) else pretrain
    if isinstance(keys, Mapping):
        shown = [f"{k} = {dict(v) if isinstance(v, Mapping) else v!r}" for k, v in keys.items()
                 if v not in (None, "") and not (isinstance(v, Mapping) and not v)]
        detail = f" ({'; '.join(shown)})" if shown else ""
    else:
        detail = f" ({keys})"
    return ("**Regime**: every label starts from a model pretrained centrally on a separate fleet (see "
            f"[study.pretrain]){detail}.\n")


def _claims_section(table: pd.DataFrame) -> list[str]:
    out = ["## Claims\n",
           ("Each of the paper's qualitative claims, tested on this study's fleets. Pairs are (cell, seed)s in which "
           "both labels finished, pooled over the cells as relative differences (label - reference) / reference; "
           "the interval is a 95% percentile bootstrap of their mean; p is the two-sided Wilcoxon signed-rank test, "
           "Holm-adjusted over the claims. *holds* needs the interval below zero and p (Holm) < 0.05; *does not hold* "
           "means the opposite is significant; anything else is *inconclusive*. *MDE* is the minimum detectable "
           "effect: the smallest true mean relative difference a two-sided paired t-test at 0.05 / (claims tested) "
           "finds with 80% power, (t(1 - alpha/2, n-1) + t(0.8, n-1)) s / sqrt(n) from the pairs' spread s; an "
           "inconclusive claim could hide an effect up to about that size. A recovery claim (\"at least as fast\") "
           "holds only when its label recovers in significantly fewer rounds, so equal recovery reads inconclusive; "
           "a run that never recovers counts its rounds to the end, and as an online run validates on its held-out "
           "egos' warm-up scenes, recovering means getting back to its error on the pre-drift fleet.\n")]
    for r in table.itertuples():
        if r.verdict == "not tested":
            out.append(f"- **{r.claim}**: not tested ({r.note}).")
            continue
        mde = f" (MDE ±{100 * r.mde:.1f}%)" if math.isfinite(r.mde) else " (MDE –)"
        out.append(
            f"- **{r.claim}**: **{r.verdict}**. {r.label} vs {r.reference}, {r.meaning}: mean relative difference "
            f"{100 * r.mean_diff:+.1f}% [{100 * r.ci_low:+.1f}%, {100 * r.ci_high:+.1f}%]{mde}, n = {r.n} pairs, "
            f"lower in {int(r.cells_lower)} of {int(r.cells)} cells, p = {_fmt(r.p_wilcoxon, 3)}, "
            f"p (Holm) = {_fmt(r.p_holm, 3)}"
            + (f"; {r.note}." if r.note else ".")
        )
    return out


def _paired_markdown(rows: pd.DataFrame, names: Mapping[str, str]) -> str:
    """The headline rows of paired.csv as a table: the difference and its interval, in the
    quantity's unit and relative to the reference, with the MDE beside them."""
    def pct(x: float) -> str:
        return "–" if not math.isfinite(x) else f"{100 * x:+.1f}%"

    out = []
    for r in rows.itertuples():
        ref = abs(r.reference_mean) or math.nan
        ci = f" [{_fmt(r.ci_low)}, {_fmt(r.ci_high)}]" if math.isfinite(r.ci_low) else ""
        rel = f" [{pct(r.ci_low / ref)}, {pct(r.ci_high / ref)}]" if math.isfinite(r.ci_low) else ""
        mde = f"±{100 * r.mde_relative:.1f}% (±{_fmt(r.mde)})" if math.isfinite(r.mde) else "–"
        out.append([r.cell, names.get(r.label, r.label), r.n, _fmt(r.mean), _fmt(r.reference_mean),
                    f"{_fmt(r.mean_diff)}{ci}", f"{pct(r.mean_diff / ref)}{rel}", mde, _fmt(r.p_wilcoxon),
                    _fmt(r.p_holm)])
    return _markdown(pd.DataFrame(out, columns=["cell", "label", "n", "mean", "reference", "difference [95% CI]",
                                                "relative", "MDE", "p", "p (Holm)"]))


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
    fixed = _fixed_labels(study)

    manifest = read_json(out / MANIFEST_FILE) or study.write_manifest(0.0, {})
    done = sum(1 for r in manifest["runs"] if r["status"] == "done")
    lines = [f"# Study: {out.name}\n", _regime(study),
             (f"{done} of {len(manifest['runs'])} runs finished; {len(cells)} cell(s) x {len(study.spec.seeds)} seed(s) x "
             f"{len(study.spec.labels)} label(s). Reference: **{study.spec.reference}**. "
             f"CPU: {manifest.get('cpu', '?')} ({manifest.get('cpu_count', '?')} cores); wall time "
             f"{manifest.get('wall_seconds', 0) / 60:.1f} min.\n")]
    pairing = manifest.get("pairing", {})
    lines.append(f"**Pairing**: {'every' if pairing.get('paired') else 'NOT every'} (cell, seed) gave all its strategies the "
                 "same recording and the same validation scenes (fingerprints in study.json); different seeds recorded "
                 f"{'different' if pairing.get('seeds_distinct') else 'SOME IDENTICAL'} fleets.\n")
    shown = [r for r in study.spec.rounds if 0 < r < final_round] + [final_round]
    against = {r: analysis.against_baselines(analysis.values_at_round(data, "val_min_fde", r)) for r in shown}
    lines += ["## Results\n", _baseline_note(study),
              *(result_table(summary, study, r, final_round, against[r]) for r in shown)]
    for cell in cells:
        path = plot_curves(tidy, cell, plots / f"curves_{slug(cell)}.png", fixed)
        if path:
            lines.append(f"![{cell}](plots/{path.name})\n")
    headline = f"final:{study.spec.metric}"
    lines += ["## Paired differences against the reference\n",
              (f"`{headline}` per cell: label - {study.spec.reference} over the seeds where both finished; 95% bootstrap "
               "interval, also in % of the reference's mean; Wilcoxon p, Holm-adjusted across the labels x cells of each "
               "quantity. With n pairs the smallest possible two-sided p is 2/2^n (0.25 for 3, 0.0625 for 5). *MDE*: the "
               "smallest true difference a two-sided paired t-test at 0.05 / (the quantity's comparisons) finds with 80% "
               "power from the pairs' spread, in % of the reference's mean (and in the quantity's unit). The forest plot "
               "and the heatmap leave the fixed predictors out. Every quantity: paired.csv.\n")]
    main = paired[paired["quantity"] == headline]
    if len(main):
        lines += [_paired_markdown(main, {e.label: display_label(e) for e in study.spec.strategies}), ""]
    for fn, name in ((plot_forest, "forest.png"), (plot_heatmap, "heatmap.png")):
        path = fn(paired, headline, plots / name, fixed)
        if path:
            lines.append(f"![{name[:-4]}](plots/{name})\n")
    lines += _claims_section(claim_table)
    lines += _learned(against[final_round])
    lines += ["", "## Participation and selection\n",
              ("Per label, mean over runs: Gini of train counts (0 = equal turns), share of clients ever trained, rank "
              "correlation of train counts with K_c and with the client's data shift (|its mean target speed - the "
              "fleet's|), and of being trained with the reported value among candidates (strategies that query); "
              "with hostile clients ([fl.byzantine]), the share of aggregated updates that were attacks. "
              "Communication and client compute are totals per run.\n")]
    if len(part):
        columns = ["gini", "share_trained", "corr_size", "corr_shift", "corr_value"]
        columns += ["share_byzantine"] if part["share_byzantine"].notna().any() else []
        agg = part.groupby("label", sort=False)[columns].mean()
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

