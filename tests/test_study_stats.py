"""The study's power and drift-recovery numbers: the minimum detectable effect against its
closed form and a simulation, recovery after a drift event on hand-made curves, the rounds
a schedule's events fall after, and the comparisons against the baselines."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from fltp.fl.experiments.study import analysis, stats
from scipy import stats as sps

# ----------------------------------------------------------------------------- power


def _pairs_with_sd(n: int, sd: float, seed: int = 0) -> np.ndarray:
    """n differences whose sample standard deviation is exactly ``sd``."""
    z = np.random.default_rng(seed).normal(size=n)
    return 0.3 + (z - z.mean()) / z.std(ddof=1) * sd


def test_mde_is_the_paired_t_closed_form():
    d = _pairs_with_sd(10, 2.0)
    alpha = 0.05 / 4  # a Holm family of four
    by_hand = (sps.t.ppf(1 - alpha / 2, 9) + sps.t.ppf(0.8, 9)) * 2.0 / math.sqrt(10)
    assert stats.minimum_detectable_effect(d, alpha) == pytest.approx(by_hand)
    assert stats.minimum_detectable_effect(d, 0.05, power=0.9) == pytest.approx(
        (sps.t.ppf(0.975, 9) + sps.t.ppf(0.9, 9)) * 2.0 / math.sqrt(10))
    # a smaller family or more power needs a larger, resp. smaller, effect
    assert stats.minimum_detectable_effect(d, 0.05) < stats.minimum_detectable_effect(d, alpha)


def test_mde_is_nan_without_a_spread():
    assert math.isnan(stats.minimum_detectable_effect([1.0], 0.05))
    assert math.isnan(stats.minimum_detectable_effect([], 0.05))
    assert math.isnan(stats.minimum_detectable_effect([0.2, 0.2, 0.2], 0.05))
    assert math.isfinite(stats.minimum_detectable_effect([0.2, float("nan"), 0.4], 0.05))


def test_a_true_effect_of_one_mde_is_found_four_times_in_five():
    n, sd, alpha = 10, 1.0, 0.05
    effect = stats.minimum_detectable_effect(_pairs_with_sd(n, sd), alpha)
    rng = np.random.default_rng(11)
    samples = rng.normal(effect, sd, size=(2000, n))
    rejected = sps.ttest_1samp(samples, 0.0, axis=1).pvalue < alpha
    assert rejected.mean() == pytest.approx(0.8, abs=0.03)


def test_the_family_alpha_counts_the_tests_holm_counts():
    assert analysis.family_alpha([0.01, float("nan"), 0.2, 0.5]) == pytest.approx(0.05 / 3)
    assert analysis.family_alpha([]) == pytest.approx(0.05)


# ----------------------------------------------------------------------------- recovery


def _curve(values: dict[int, float]) -> pd.Series:
    return pd.Series(values, dtype=float)


def test_recovery_counts_rounds_after_the_event():
    curve = _curve({0: 9.0, 2: 4.0, 4: 3.0, 6: 3.6, 8: 3.3, 10: 3.1})
    # pre-event value 3.0 (round 4); within 5% (<= 3.15) first at round 10
    assert analysis.recovery_rounds(curve, 5) == (5.0, False)
    assert analysis.recovery_rounds(curve, 5, tolerance=0.12) == (3.0, False)  # 3.3 <= 3.36 at round 8


def test_a_curve_that_never_recovers_is_censored_at_its_end():
    curve = _curve({0: 9.0, 1: 3.0, 2: 4.0, 3: 3.9, 4: 3.8})
    assert analysis.recovery_rounds(curve, 1) == (3.0, True)


def test_a_curve_within_tolerance_right_after_the_event_recovers_at_once():
    curve = _curve({0: 9.0, 1: 3.0, 2: 3.1, 3: 2.9})
    assert analysis.recovery_rounds(curve, 1) == (1.0, False)


def test_no_evaluation_after_the_event_says_nothing():
    rounds, censored = analysis.recovery_rounds(_curve({0: 9.0, 1: 3.0, 2: 3.1}), 2)
    assert math.isnan(rounds) and censored
    rounds, censored = analysis.recovery_rounds(_curve({}), 2)
    assert math.isnan(rounds) and censored


def _online_doc(**cosim) -> dict:
    return {"data": {"source": "sumo-online"}, "fl": {"rounds": 20},
            "cosim": {"scenario": "grid", "egos": 4, **cosim}}


def test_event_rounds_map_the_schedule_onto_an_online_runs_rounds():
    # grid changes at 100 (the warm-up), 200, 240, 400, 440 (slow lane ends), 600 (reroute ends)
    assert analysis.drift_times("grid") == (100.0, 200.0, 240.0, 400.0, 440.0, 600.0)
    # warmup 120, advance 30: round r has simulated 120 + 30 (r - 1) s
    assert analysis.event_rounds(_online_doc()) == [3, 5, 10, 11, 17]
    assert analysis.event_rounds(_online_doc(warmup=60.0, advance=60.0)) == [1, 3, 4, 6, 7, 10]
    doc = _online_doc()
    doc["fl"] = {"rounds": 10}
    assert analysis.event_rounds(doc) == [3, 5]  # an event after round 10 has no round to show it
    assert analysis.event_rounds(_online_doc(schedule_strength=0.0)) == []
    assert analysis.event_rounds(_online_doc(schedule=False)) == []
    recorded = {**_online_doc(), "data": {"source": "sumo"}}
    assert analysis.event_rounds(recorded) == []  # a recording has no rounds-to-time mapping


# ----------------------------------------------------------------------------- baselines


def test_learned_labels_are_measured_against_the_best_baseline_and_the_start_model():
    values = pd.DataFrame([
        {"cell": "a", "seed": 0, "label": "CV", "baseline": "constant_velocity", "val_min_fde": 4.0},
        {"cell": "a", "seed": 0, "label": "LF", "baseline": "lane_following", "val_min_fde": 2.0},
        {"cell": "a", "seed": 0, "label": "Pretrained", "baseline": "pretrained", "val_min_fde": 2.5},
        {"cell": "a", "seed": 0, "label": "FLTP", "baseline": "", "val_min_fde": 1.5},
        {"cell": "a", "seed": 1, "label": "FLTP", "baseline": "", "val_min_fde": 3.0},
        {"cell": "a", "seed": 1, "label": "CV", "baseline": "constant_velocity", "val_min_fde": 2.0},
    ])
    out = analysis.against_baselines(values).set_index(["label", "seed"])
    assert set(out.index.get_level_values("label")) == {"Pretrained", "FLTP"}
    assert out.loc[("FLTP", 0), "ratio_best_baseline"] == pytest.approx(0.75)
    assert out.loc[("FLTP", 0), "best_baseline"] == "LF"
    assert out.loc[("FLTP", 0), "vs_pretrained"] == pytest.approx(-0.4)
    assert out.loc[("Pretrained", 0), "ratio_best_baseline"] == pytest.approx(1.25)
    assert math.isnan(out.loc[("Pretrained", 0), "vs_pretrained"])  # the start model against itself
    assert out.loc[("FLTP", 1), "ratio_best_baseline"] == pytest.approx(1.5)
    assert math.isnan(out.loc[("FLTP", 1), "vs_pretrained"])  # no start model in that (cell, seed)


# ----------------------------------------------------------------------------- a hand-made online study

ONLINE = """
[cosim]
scenario = "grid"
egos = 4
[data]
source = "sumo"
[model]
preset = "hivt64"
embed_dim = 16
num_heads = 2
num_temporal_layers = 1
num_global_layers = 1
[fl]
rounds = 12
eval_every = 1
[study]
seeds = 8
reference = "FLTP"
strategies = ["fltp", "alfltp-au", "uniform", "local_only", "constant_velocity"]
[study.factors]
online = [true]
drift = ["none", "strong"]
"""

#: rounds a drift event costs each label before it is back (FLTP slowest)
SETBACK = {"FLTP": 2, "ALFLTP-AU": 1, "FedAvg-uniform": 1, "Local only": 2}


def _fabricate(study, events: dict[str, list[int]]) -> None:
    """Finished run directories with hand-made curves: minFDE falls from 8 m to about 2 m
    within a few rounds and, in a drifting cell, is 30% higher for the label's setback
    rounds after each event round."""
    import json

    from fltp.fl.experiments.run_dir import write_rounds

    for run in study.runs:
        rng = np.random.default_rng([run.seed, len(run.entry.label)])
        path = study.run_dir(run)
        path.mkdir(parents=True)
        if run.entry.baseline == "constant_velocity":
            rows = [{"round": 0, "val_min_fde": 3.0 + 0.1 * run.seed, "val_min_ade": 1.4, "val_mr": 0.3}]
        else:
            level = 1.0 + 0.02 * rng.normal() + (0.05 if run.entry.label == "Local only" else 0.0)
            rows = []
            for r in range(13):
                fde = level * (2.0 + 6.0 * math.exp(-r))
                if any(e < r <= e + SETBACK[run.entry.label] for e in events[run.cell.name]):
                    fde *= 1.3
                rows.append({"round": r, "val_min_fde": fde, "val_min_ade": fde / 2, "val_mr": 0.2, "val_nll": 1.0,
                             **({"train_reg": fde / 3, "num_available": 4, "returned": ["e0", "e1"]} if r else {})})
        write_rounds(path, rows)
        (path / "study_run.json").write_text(json.dumps({"status": "done", "seconds": 1.0}))


def test_an_online_study_reports_recovery_power_and_the_baselines(tmp_path):
    from fltp.fl.experiments.study import Study
    from fltp.fl.experiments.study.report import write_study_report
    from fltp.fl.experiments.study.spec import load_spec_text

    study = Study(load_spec_text(ONLINE, "spec.toml"), ONLINE, tmp_path / "study")
    events = {c.name: analysis.event_rounds(next(r.doc for r in study.runs if r.cell == c)) for c in study.spec.cells()}
    assert events == {"online=True,drift=none": [], "online=True,drift=strong": [3, 5, 10, 11]}
    _fabricate(study, events)
    report = write_study_report(study).read_text()

    per_run = pd.read_csv(study.out / "quantities.csv")
    recovery = per_run[per_run["quantity"] == "recovery_rounds:val_min_fde"]
    assert set(recovery["cell"]) == {"online=True,drift=strong"}  # no events, no recovery quantity
    assert "Constant velocity" not in set(recovery["label"])
    # FLTP is up in rounds 4-7 and 11-12: back 5 rounds after event 3 (event 5 keeps it up), 1
    # after event 5 (its pre-event value is already up), never after 10 (censored at 12), 1 after 11
    fltp = recovery[recovery["label"] == "FLTP"]["value"]
    assert fltp.to_numpy() == pytest.approx([(5 + 1 + 2 + 1) / 4] * 8)
    censored = per_run[(per_run["quantity"] == "recovery_censored:val_min_fde") & (per_run["label"] == "FLTP")]
    assert censored["value"].to_numpy() == pytest.approx([0.25] * 8)
    au = recovery[recovery["label"] == "ALFLTP-AU"]["value"]  # up in rounds 4, 6, 11, 12
    assert au.to_numpy() == pytest.approx([(2 + 2 + 2 + 1) / 4] * 8)
    ratio = per_run[(per_run["quantity"] == "ratio_best_baseline:val_min_fde") & (per_run["seed"] == 0)]
    assert set(ratio["label"]) == {"FLTP", "ALFLTP-AU", "FedAvg-uniform", "Local only"}

    paired = pd.read_csv(study.out / "paired.csv")
    assert {"mde", "mde_relative"} <= set(paired.columns)
    row = paired[(paired["quantity"] == "final:val_min_fde") & (paired["label"] == "ALFLTP-AU")].iloc[0]
    assert row["mde_relative"] == pytest.approx(row["mde"] / row["reference_mean"])

    claims = pd.read_csv(study.out / "claims.csv")
    faster = claims[(claims["label"] == "ALFLTP-AU") & (claims["quantity"] == "recovery_rounds:val_min_fde")].iloc[0]
    assert faster["n"] == 8 and faster["verdict"] == "holds"
    assert faster["mean_diff"] == pytest.approx(-0.5 / 2.25) and math.isnan(faster["mde"])  # one difference, no spread
    local = claims[claims["reference"] == "Local only"].iloc[0]
    assert local["quantity"] == "final:val_min_fde" and local["mde"] > 0
    assert "FedAvg-uniform recovers from a drift event at least as fast as FLTP" in report
    assert report.splitlines()[2] == "**Regime**: from scratch (randomly initialised)."
    assert "MDE ±" in report and "minFDE / best baseline" in report
    for name in ("forest.png", "heatmap.png", "curves_online=True-drift=strong.png"):
        assert (study.out / "plots" / name).stat().st_size > 2_000


def test_the_results_table_names_the_start_model_and_the_gain_over_it():
    from types import SimpleNamespace

    from fltp.fl.experiments.study.report import result_table
    from fltp.fl.experiments.study.spec import Cell, StrategyEntry

    entries = (StrategyEntry("FLTP", {"strategy": "fltp"}), StrategyEntry("Pretrained", baseline="pretrained"),
               StrategyEntry("Constant velocity", baseline="constant_velocity"))
    spec = SimpleNamespace(strategies=entries, labels=[e.label for e in entries], cells=lambda: [Cell(())])
    summary = pd.DataFrame([
        {"cell": "base", "label": "FLTP", "metric": "final:val_min_fde", "round": 5, "mean": 1.8, "ci_low": 1.7,
         "ci_high": 1.9, "n": 2},
        *({"cell": "base", "label": label, "metric": "val_min_fde", "round": 0, "mean": v, "ci_low": v, "ci_high": v,
           "n": 2} for label, v in (("Pretrained", 2.0), ("Constant velocity", 3.0))),
    ])
    values = pd.DataFrame([{"cell": "base", "seed": s, "label": e.label, "baseline": e.baseline, "val_min_fde": v}
                           for s in (0, 1) for e, v in zip(entries, (1.8, 2.0, 3.0))])
    text = result_table(summary, SimpleNamespace(spec=spec), 5, 5, analysis.against_baselines(values))
    lines = text.splitlines()
    assert lines[2].endswith("| minFDE / best baseline | vs pretrained |")
    assert lines[4].startswith("| FLTP | 2 |") and lines[4].endswith("| 0.60x | -10.0% |")
    assert lines[5].startswith("| Pretrained (no adaptation) | 2 |") and lines[5].endswith("| 0.67x | – |")
    assert lines[6].endswith("| – | – |")  # the non-learned baseline itself
