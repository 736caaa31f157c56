"""Reports over run directories: round-wise curves, selection heatmaps, tables, ``report.md``.

Runs are grouped by label (the experiment's name, else the strategy with its metric and
f2, e.g. ``ALFLTP-AU(f2=0.15)``); runs of one label with different seeds become a mean
curve with a min-max band. The table sets each label's validation metrics at chosen rounds
beside the paper's own numbers where the label is one of the paper's.

The constant-velocity baseline is on every displacement curve and in every table: a
``constant_velocity`` run is drawn as a horizontal line, and where no such run is given, the
``cv_*`` metrics every run records at round 0 (on its own validation set) make the line.
Its NLL is left blank: the baseline has no uncertainty to score (nor have lane following and
nearest neighbour; the pretrained start model, also a round-0 line, has one).
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np
import pandas as pd
from fltp.model import atomic_path, atomic_write_text
from fltp.model.plots import figure
from matplotlib.axes import Axes
from matplotlib.colors import ListedColormap

from ..engine.local_update import AV2_K1_METRICS
from .run_dir import MANIFEST_FILE, ROUNDS_FILE, read_rounds

EXPERIMENT_FILE = "experiment.json"
CURVES = (
    ("train_reg", "training $L_{reg}$"),
    ("val_min_ade", "minADE (m)"),
    ("val_min_fde", "minFDE (m)"),
    ("val_mr", "MR"),
    ("val_nll", "NLL"),
)
TABLE_METRICS = ("nll", "min_ade", "min_fde", "mr")
#: the Argoverse 2 metrics the table adds for runs that record them ([fl] eval_metrics = "av2")
AV2_TABLE_METRICS = (*AV2_K1_METRICS, "brier_min_fde")
CV_LABEL = "Constant velocity"
#: the metrics of the paper's round-wise figures
PAPER_PANEL = CURVES[:4]


def paper_results() -> pd.DataFrame:
    """The paper's table (Argoverse validation set, f1 = 0.1), kept as reference data."""
    with resources.files("fltp.fl.experiments").joinpath("reference/paper_results.csv").open() as f:
        return pd.read_csv(f)


@dataclass(frozen=True)
class Run:
    path: Path
    label: str
    seed: int
    rounds: pd.DataFrame
    #: "" for a finished run; else why it is not (see :func:`incomplete`)
    incomplete: str = ""


def run_label(manifest: dict, experiment: dict | None = None) -> str:
    """A run's display label, in the paper's naming where it applies, with its DP noise and
    upload compression where they are on (so such runs are not averaged in with plain ones)."""
    if experiment and experiment.get("label"):
        return str(experiment["label"])
    cfg = manifest.get("config", {})
    privacy = cfg.get("privacy") or {}
    extras = [f"DP z={float(privacy.get('noise_multiplier', 0)):g}"] if float(privacy.get("clip", 0)) > 0 else []
    if cfg.get("compression", "none") != "none":
        extras.append(str(cfg["compression"]) + (f" {float(cfg.get('topk_fraction', 0)):g}" if cfg["compression"] == "topk" else ""))
    return _paper_label(cfg) + (f" [{', '.join(extras)}]" if extras else "")


def _paper_label(cfg: Mapping[str, Any]) -> str:
    strategy = str(cfg.get("strategy", "?"))
    params = dict(cfg.get("strategy_params") or {})
    lower = strategy.lower()
    if lower.startswith("alfltp"):
        metric = str(params.get("metric") or (lower.split("-")[1] if "-" in lower else "nll")).upper()
        return f"ALFLTP-{metric}(f2={float(cfg.get('f2', 0)):.2f})"
    names = {"fltp": "FLTP", "uniform": "FedAvg-uniform", "power_of_choice": "Power-of-Choice",
             "loss_softmax": "Loss-softmax", "epistemic": "Epistemic", "oort": "Oort", "fixed": "Client 0 w/o FL",
             "constant_velocity": CV_LABEL, "lane_following": "Lane following",
             "nearest_neighbour": "Nearest neighbour", "pretrained": "Pretrained"}
    return names.get(lower, strategy)


def load_run(path: str | os.PathLike[str]) -> Run:
    path = Path(path)
    if not (path / ROUNDS_FILE).exists():
        raise FileNotFoundError(f"{path}: no {ROUNDS_FILE}; is this a run directory (fltp train --out ...)?")
    manifest = json.loads((path / MANIFEST_FILE).read_text()) if (path / MANIFEST_FILE).exists() else {}
    experiment = json.loads((path / EXPERIMENT_FILE).read_text()) if (path / EXPERIMENT_FILE).exists() else None
    seed = int(manifest.get("config", {}).get("seed", 0))
    rounds = read_rounds(path)
    return Run(path=path, label=run_label(manifest, experiment), seed=seed, rounds=rounds,
               incomplete=incomplete(path, manifest, int(rounds["round"].max()) if len(rounds) else 0))


def incomplete(path: Path, manifest: Mapping[str, Any], last_round: int) -> str:
    """Why the run at ``path`` is not finished ("" if it is): still running (its lock is
    held), or stopped (its process died: a killed ServerApp's ``flwr run`` exits 0)."""
    from fltp.model.locks import FolderLocked, is_locked_here, lock_holder, probe_lock

    if manifest.get("status") != "running":
        return ""  # finished, or made before runs kept a status
    planned = manifest.get("config", {}).get("rounds")
    of = f" of {planned}" if planned else ""
    try:
        probe_lock(path)  # raises while another process writes the run
        running = is_locked_here(path)
    except FolderLocked:
        running = True
    if running:
        return f"still running (round {last_round}{of}; fltp process {lock_holder(path)})"
    return f"incomplete: stopped after round {last_round}{of}; `fltp train --resume {path}` continues it"


def _curve(runs: Sequence[Run], column: str) -> pd.DataFrame:
    """Per round: mean, min and max over the runs' values of ``column``."""
    frames = [r.rounds[["round", column]].dropna().set_index("round")[column].rename(i) for i, r in enumerate(runs) if column in r.rounds]
    if not frames:
        return pd.DataFrame(columns=["mean", "min", "max"])
    table = pd.concat(frames, axis=1)
    return pd.DataFrame({"mean": table.mean(axis=1), "min": table.min(axis=1), "max": table.max(axis=1)})


def _untrained(runs: Sequence[Run]) -> bool:
    """Runs that only scored a fixed predictor (round 0 alone): drawn as horizontal lines."""
    return all(int(r.rounds["round"].max()) == 0 for r in runs)


def cv_reference(runs: Sequence[Run]) -> dict[str, float]:
    """The constant-velocity metrics the runs recorded at round 0 (mean over the runs)."""
    values: dict[str, list[float]] = {}
    for run in runs:
        first = run.rounds[run.rounds["round"] == 0]
        for col in (c for c in first.columns if c.startswith("cv_")):
            if first[col].notna().any():
                values.setdefault(col[3:], []).append(float(first[col].dropna().iloc[0]))
    return {k: float(np.mean(v)) for k, v in values.items()}


def _draw(ax: Axes, groups: dict[str, list[Run]], column: str, title: str) -> bool:
    """One metric's curves (a line per label, a min-max band over seeds, horizontal lines for
    untrained baselines and the constant-velocity reference); False if none."""
    drawn = False
    lines: dict[str, float] = {}
    for label, runs in groups.items():
        curve = _curve(runs, column)
        if curve.empty:
            continue
        if _untrained(runs):
            lines[label] = float(curve["mean"].iloc[0])
            continue
        ax.plot(curve.index, curve["mean"], label=label, marker="o" if len(curve) < 30 else None, ms=3)
        if len(runs) > 1:
            ax.fill_between(curve.index, curve["min"], curve["max"], alpha=0.2)
        drawn = True
    metric = column[4:] if column.startswith("val_") else ""
    reference = cv_reference([r for runs in groups.values() for r in runs])
    if CV_LABEL not in lines and metric in reference:
        lines[CV_LABEL] = reference[metric]
    for i, (label, value) in enumerate(lines.items()):
        ax.axhline(value, color="black" if label == CV_LABEL else f"C{7 + i}", ls="--", lw=1.2, label=label)
        drawn = True
    ax.set_xlabel("round")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    return drawn


def plot_panel(groups: dict[str, list[Run]], curves: Sequence[tuple[str, str]], path: Path, title: str | None = None) -> Path:
    """Several metrics side by side, one panel each, in one PNG."""
    fig, axes = figure(1, len(curves), figsize=(4.2 * len(curves), 3.4), squeeze=False)
    for ax, (column, name) in zip(axes[0], curves):
        _draw(ax, groups, column, name)
    legend: dict[str, Any] = {}
    for ax in axes[0]:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            legend.setdefault(label, handle)
    if legend:
        axes[0][-1].legend(legend.values(), legend.keys(), fontsize=7)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return path


def plot_curves(groups: dict[str, list[Run]], out: Path) -> list[Path]:
    """One PNG per metric, a line per label with a band over seeds; and a combined figure."""
    paths = [plot_panel(groups, CURVES, out / "curves.png")]
    for column, name in CURVES:
        fig, ax = figure(figsize=(5, 3.6))
        if _draw(ax, groups, column, name):
            ax.legend(fontsize=7)
            fig.tight_layout()
            fig.savefig(out / f"{column}.png", dpi=110)
            paths.append(out / f"{column}.png")
    return paths


def plot_selection(run: Run, path: Path) -> Path | None:
    """Client x round heatmap: 1 = candidate only, 2 = selected (trained)."""
    df = run.rounds[run.rounds["round"] > 0]
    if df.empty:
        return None
    ids = sorted({c for col in ("candidates", "selected") for cell in df[col] for c in cell}, key=_natural)
    if not ids:
        return None
    index = {c: i for i, c in enumerate(ids)}
    grid = np.zeros((len(ids), len(df)))
    for j, (_, row) in enumerate(df.iterrows()):
        for c in row["candidates"]:
            grid[index[c], j] = max(grid[index[c], j], 1)
        for c in row["selected"]:
            grid[index[c], j] = 2
    fig, ax = figure(figsize=(min(12, 2 + 0.25 * len(df)), min(10, 1.5 + 0.18 * len(ids))))
    cmap = ListedColormap(["#f4f4f4", "#9ecae1", "#08519c"])
    ax.imshow(grid, aspect="auto", cmap=cmap, vmin=0, vmax=2, interpolation="nearest")
    ax.set_xlabel("round")
    ax.set_ylabel("client")
    ax.set_xticks(range(len(df)), [str(r) for r in df["round"]], fontsize=6)
    ax.set_yticks(range(len(ids)), ids, fontsize=6)
    ax.set_title(f"{run.label}: candidates (light) and selected (dark)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    return path


def _natural(key: str) -> tuple:
    digits = "".join(ch for ch in key if ch.isdigit())
    return (key.rstrip("0123456789"), int(digits) if digits else -1, key)


def summary_table(groups: dict[str, list[Run]], rounds: Sequence[int] | None = None) -> pd.DataFrame:
    """Validation metrics per label at the given rounds (those it has; else its last evaluated
    round), mean over seeds, beside the paper's numbers where they exist."""
    paper = paper_results()
    shown = TABLE_METRICS + (AV2_TABLE_METRICS if records_av2([r for runs in groups.values() for r in runs]) else ())
    rows = []
    for label, runs in groups.items():
        evaluated = sorted(set.intersection(*[set(r.rounds.dropna(subset=["val_min_fde"])["round"]) for r in runs]))
        if not evaluated:  # a run without validation (a pretraining run): nothing to tabulate
            continue
        wanted = [r for r in (rounds or []) if r in evaluated] or [evaluated[-1]]
        for rnd in wanted:
            row = {"model": label, "round": int(rnd), "seeds": len(runs)}
            for m in shown:
                vals = [float(r.rounds.loc[r.rounds["round"] == rnd, f"val_{m}"].iloc[0]) if f"val_{m}" in r.rounds
                        else math.nan for r in runs]
                row[m] = float(np.mean(vals))
            ref = paper[(paper["model"] == label) & ((paper["round"] == rnd) | paper["round"].isna())]
            for m in TABLE_METRICS:
                row[f"paper_{m}"] = float(ref[m].iloc[0]) if len(ref) else math.nan
            row.update(_cost(runs, rnd))
            rows.append(row)
    reference = cv_reference([r for runs in groups.values() for r in runs])
    if CV_LABEL not in groups and reference:
        rows.append({"model": f"{CV_LABEL} (round-0 reference)", "round": 0, "seeds": len(groups),
                     **{m: reference.get(m, math.nan) if m != "nll" else math.nan for m in shown},
                     **{f"paper_{m}": math.nan for m in TABLE_METRICS}})
    return pd.DataFrame(rows)


def records_av2(runs: Sequence[Run]) -> bool:
    """Whether any of the runs recorded Argoverse 2's K = 1 metrics."""
    return any(f"val_{AV2_K1_METRICS[0]}" in r.rounds for r in runs)


def _cost(runs: Sequence[Run], rnd: int) -> dict[str, float]:
    """What the metrics cost by round ``rnd``, mean over seeds: the privacy spent (ε at the
    run's delta) and the megabytes uploaded, where the runs record them."""
    out: dict[str, float] = {}
    for column, name, total in (("epsilon", "epsilon", False), ("upload_bytes", "upload_MB", True)):
        if not all(column in r.rounds for r in runs):
            continue
        vals = []
        for r in runs:
            upto = r.rounds[(r.rounds["round"] > 0) & (r.rounds["round"] <= rnd)][column].astype(float)
            vals.append(upto.sum() / 1e6 if total else (upto.iloc[-1] if len(upto) else math.nan))
        out[name] = float(np.mean(vals))
    return out


def _markdown(df: pd.DataFrame) -> str:
    if df.empty:
        return "_no evaluated rounds_\n"
    cols = list(df.columns)
    fmt = lambda v: "" if isinstance(v, float) and math.isnan(v) else (f"{v:.3f}" if isinstance(v, float) else str(v))  # noqa: E731
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    lines += ["| " + " | ".join(fmt(v) for v in row) + " |" for row in df.itertuples(index=False)]
    return "\n".join(lines) + "\n"


def _against_cv(table: pd.DataFrame) -> list[str]:
    """One line per trained label: its minFDE and minADE as a share of the constant-velocity
    baseline's, at the table's last round for that label."""
    if table.empty:
        return []
    cv = table[table["model"].str.startswith(CV_LABEL)]
    if cv.empty:
        return []
    base = cv.iloc[0]
    lines = ["### Against constant velocity\n",
             f"Constant velocity: minADE {base['min_ade']:.3f} m, minFDE {base['min_fde']:.3f} m, MR {base['mr']:.3f}. "
             "A ratio below 1 means the model predicts better than extrapolating the target's last 0.5 s.\n"]
    for label, rows in table[~table["model"].str.startswith(CV_LABEL)].groupby("model", sort=False):
        last = rows.iloc[-1]
        verdict = "beats" if last["min_fde"] < base["min_fde"] else "does not beat"
        lines.append(f"- **{label}** (round {int(last['round'])}): minFDE {last['min_fde'] / base['min_fde']:.2f}x, "
                     f"minADE {last['min_ade'] / base['min_ade']:.2f}x constant velocity: {verdict} it on minFDE")
    return [*lines, ""]


#: what :func:`write_report` puts into its folder, and a line of report.md that says it did
REPORT_ENTRIES = frozenset({"report.md", "summary.csv", "plots"})
_REPORT_SIGNATURE = "## Validation metrics (target agent)"


def check_report_dir(out: str | os.PathLike[str]) -> None:
    """``fltp report --out``: a new or empty folder, a run directory, or an earlier report
    (only what :func:`write_report` writes, its report.md among them); anything else is a
    user's folder and is refused before a write."""
    from fltp.model.locks import LOCK_FILE

    from .run_dir import is_run_dir

    out = Path(out)
    if not out.exists() or (out.is_dir() and is_run_dir(out)):
        return
    if out.is_dir():
        entries = {p.name for p in out.iterdir()} - {LOCK_FILE}
        report = out / "report.md"
        if not entries or (entries <= REPORT_ENTRIES and report.is_file()
                           and _REPORT_SIGNATURE in report.read_text(errors="replace")):
            return
        held = f"it holds {', '.join(sorted(entries)[:5])}"
    else:
        held = "it is a file"
    raise ValueError(f"--out {out}: neither empty nor an fltp report ({held}); choose a new or empty folder, "
                     "or an earlier report's, for the report")


def write_report(
    run_dirs: Sequence[str | os.PathLike[str]],
    out: str | os.PathLike[str],
    rounds: Sequence[int] | None = None,
    title: str = "fltp report",
    extra_sections: Sequence[str] = (),
    figures: Mapping[str, Sequence[str]] | None = None,
) -> Path:
    """Plots under ``out/plots``, ``out/summary.csv`` and ``out/report.md``; returns the report path.

    ``figures`` maps a figure title to the labels it compares (as the paper's figures set
    FLTP beside the ALFLTP variants); each becomes a panel of training L_reg, minADE, minFDE
    and MR."""
    out = Path(out)
    runs = [load_run(p) for p in run_dirs]  # every run read before the first write
    plots = out / "plots"
    plots.mkdir(parents=True, exist_ok=True)
    groups: dict[str, list[Run]] = {}
    for run in runs:
        groups.setdefault(run.label, []).append(run)
    curve_paths = plot_curves(groups, plots)
    for i, (name, labels) in enumerate((figures or {}).items()):
        chosen = {label: groups[label] for label in labels if label in groups}
        if len(chosen) > 1:
            curve_paths.append(plot_panel(chosen, PAPER_PANEL, plots / f"figure_{i + 1}.png", title=name))
    selection_paths = [p for run in runs if (p := plot_selection(run, plots / f"selection_{run.path.name}.png"))]
    table = summary_table(groups, rounds)
    with atomic_path(out / "summary.csv") as tmp:
        table.to_csv(tmp, index=False)
    rel = lambda p: os.path.relpath(p, out)  # noqa: E731
    md = [f"# {title}\n", "## What ran\n"]
    for label, group in groups.items():
        last = max(int(r.rounds["round"].max()) for r in group)
        md.append(f"- **{label}**: {len(group)} run(s), seeds {sorted(r.seed for r in group)}, {last} rounds "
                  f"({', '.join(f'`{r.path.name}`' for r in group)})")
        md += [f"  - **`{r.path.name}` is {r.incomplete}**" for r in group if r.incomplete]
    md += ["", f"{_REPORT_SIGNATURE}\n", _markdown(table)]
    md += _against_cv(table)
    if records_av2(runs):
        md.append("`k1_*`: Argoverse 2's metrics at K = 1 (the most likely mode); `min_ade`, `min_fde`, `mr` and "
                  "`brier_min_fde` are its metrics at K = 6 (all modes), of the focal track. Constant velocity has "
                  "no most likely mode, so it has no K = 1 values.\n")
    md.append("`paper_*` columns: the paper's Argoverse v1.1 validation numbers for the same model and round, "
              "where the label is one of the paper's. `epsilon`: the client-level DP cost spent by that round "
              "(at the run's `[fl.privacy] delta`; see the manifest's `privacy` entry for the amplification rule); "
              "`upload_MB`: the clients' uploads up to that round.\n")
    md += ["## Round-wise curves\n", *[f"![{p.stem}]({rel(p)})\n" for p in curve_paths]]
    if selection_paths:
        md += ["## Client selection\n", *[f"![{p.stem}]({rel(p)})\n" for p in selection_paths]]
    md += list(extra_sections)
    report = out / "report.md"
    atomic_write_text(report, "\n".join(md))
    return report
