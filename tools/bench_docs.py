#!/usr/bin/env python3
"""Write docs/benchmarks.md from the benchmark JSON files in docs/bench/.

One section per benchmark: what it measures, the command, the target, and a table of the
latest figures per CPU kind (each JSON names its CPU under ``cpu``; a benchmark's variants,
such as fp32 and bf16, are rows of their own). The latest file of a (CPU kind, variant) is
the one measured last (``measured``, which ``tools/results.py`` writes into every file).
Earlier figures, with the circumstances of each run, stay in docs/bench/history.md.

    python tools/bench_docs.py            # rewrite docs/benchmarks.md
    python tools/bench_docs.py --check    # exit 1 if it is not what the JSON files give
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
BENCH = ROOT / "docs" / "bench"
PAGE = ROOT / "docs" / "benchmarks.md"
BF16_FLAGS = ("avx512_bf16", "amx_bf16")


@dataclass(frozen=True)
class Benchmark:
    title: str
    files: str  # glob under docs/bench
    what: str
    command: str
    target: str
    #: (column heading, JSON key) of the figures shown
    columns: tuple[tuple[str, str], ...]
    #: JSON keys that tell a benchmark's variants apart (a row each per CPU kind)
    variant: tuple[str, ...] = ()


BENCHMARKS = (
    Benchmark(
        "HiVT training and inference", "model_*.json",
        "HiVT-64 (batch 32, generated scenes with 5-40 agents and 150-600 lane vectors) and the recipe's small "
        "model (--recipe-model --embed-dim 32, batch 16, one thread): training and inference throughput, peak "
        "memory and the share of the GEMM peak a training step reaches; the official HiVT side by side in the "
        "same run where given.",
        "python tools/bench_model.py --json OUT.json --official-repo HIVT_CHECKOUT --official-python OFFICIAL/bin/python "
        "--repeat 2 [--precision bf16]",
        "training >= 2.5x the official, inference >= 3x, peak RSS <= 1 GB; a step at >= 65% of the GEMM peak",
        (("precision", "precision"), ("width", "embed_dim"), ("recipe model", "recipe_model"), ("threads", "threads"),
         ("train scenes/s", "train_scenes_per_s"),
         ("x official", "train_speedup"), ("infer scenes/s", "infer_scenes_per_s"), ("x official", "infer_speedup"),
         ("peak RSS MB", "peak_rss_mb"), ("GFLOP/step", "gflop_per_step"), ("share of GEMM peak", "gemm_peak_share")),
        ("precision", "embed_dim", "threads", "recipe_model"),
    ),
    Benchmark(
        "Mixed precision", "precision*.json",
        "HiVT-64, 300 AdamW steps from one seed in fp32 and bf16, steps in turn: the loss gap, the validation "
        "minFDE ratio and the speed ratio.",
        "python tools/bench_precision.py --json OUT.json",
        "relative loss gap <= 0.02, minFDE within 3%",
        (("loss gap", "relative_loss_gap"), ("minFDE bf16 / fp32", "min_fde_ratio"), ("speed bf16 / fp32", "speedup")),
    ),
    Benchmark(
        "Federated server overhead", "fl*.json",
        "HiVT-64, 100 clients, 5 a round, the sequential runtime: the round's wall time over the clients' own "
        "training time, and peak memory; with --aggregations, the same for each aggregation and server optimiser.",
        "python tools/bench_fl.py --json OUT.json [--aggregations median,trimmed_mean,krum,multi_krum,adam,yogi]",
        "round overhead <= 1.05, peak RSS <= 2 GB; robust means <= 1.10, server optimisers <= 1.05",
        (("round / client time", "round_overhead_ratio"), ("median", "round_overhead_ratio_median"),
         ("trimmed mean", "round_overhead_ratio_trimmed_mean"), ("krum", "round_overhead_ratio_krum"),
         ("multi-krum", "round_overhead_ratio_multi_krum"), ("FedAvgM", "round_overhead_ratio_sgd_momentum"),
         ("FedAdam", "round_overhead_ratio_adam"), ("FedYogi", "round_overhead_ratio_yogi"),
         ("peak RSS MB", "peak_rss_mb"), ("clients", "clients")),
    ),
    Benchmark(
        "SUMO recording", "cosim*.json",
        "A generated 10x10 signalised grid (about 2,000 vehicles), 50 egos sensing 50 m: recording over bare "
        "libsumo stepping, side by side, and scene extraction.",
        "python tools/bench_cosim.py --json OUT.json",
        "recording overhead <= 1.25, extraction >= 200 scenes/s per core",
        (("bare step ms", "bare_step_ms"), ("recording / bare", "recording_overhead_ratio"),
         ("extraction scenes/s", "scene_extraction_per_s")),
    ),
    Benchmark(
        "Argoverse v1.1 preprocessing", "argoverse.json",
        "1,000 generated sequences in the v1.1 layout with 8,400-lane maps, preprocessed as HiVT does.",
        "python tools/bench_argoverse.py --json OUT.json",
        "scenes/s per core >= 100 (HiVT's own: about 20)",
        (("scenes/s per core", "scenes_per_s_per_core"), ("workers", "workers"), ("scenes/s", "scenes_per_s")),
    ),
    Benchmark(
        "Argoverse 2 preprocessing", "av2.json",
        "300 generated scenarios in the released AV2 layout (50 tracks over 110 steps, 150 lane segments).",
        "python tools/bench_av2.py --json OUT.json --repeat 5",
        "scenes/s per core >= 100",
        (("scenes/s per core", "scenes_per_s_per_core"), ("scenes per CPU s", "scenes_per_cpu_s")),
    ),
    Benchmark(
        "Flower", "flower.json",
        "4 clients, 4 ALFLTP-NLL rounds of a small HiVT in process and on Flower's simulation (same selections and "
        "weights), and a loopback deployment of 2 SuperNodes.",
        "python tools/bench_flower.py --json OUT.json",
        "the same selections and weights; per-round overhead reported",
        (("in-process s", "inprocess_s"), ("simulation s", "flower_sim_s"), ("overhead s/round", "per_round_overhead_s"),
         ("deployment overhead s/round", "deployment_round_overhead_s"), ("max weight diff", "max_abs_weight_diff")),
    ),
    Benchmark(
        "Privacy and compression", "privacy.json",
        "60 generated clients, 18 a round, 20 rounds, clip 0.5, z 1.0, delta 1e-5: the accountant against "
        "dp-accounting composed independently, and the upload bytes of each compression.",
        "python tools/bench_privacy.py --json OUT.json",
        "epsilon equal to the independent composition; fp16 bytes <= 0.51, top-k <= 0.05",
        (("epsilon", "epsilon_final"), ("independent", "epsilon_independent"), ("fp16 bytes", "bytes_ratio_fp16"),
         ("int8 bytes", "bytes_ratio_int8"), ("top-k bytes", "bytes_ratio_topk")),
    ),
    Benchmark(
        "Learning", "learning*.json",
        "A fixed SUMO recording of the grid (20 egos, 600 s): what the recipe's models reach against constant "
        "velocity, medians over the seeds (a single seed moves these figures by up to a third); with --init, FLTP "
        "adapting a model pretrained on another fleet for 20 rounds.",
        "python tools/bench_learning.py --json OUT.json --seeds 0,1,2 [--init]",
        "centralised <= 0.6x constant velocity, FLTP <= 0.75x",
        (("seeds", "seeds"), ("CV minFDE", "cv_min_fde"), ("centralised x CV", "centralised_over_cv_min_fde"),
         ("FLTP x CV", "fltp_over_cv_min_fde"), ("local-only x CV", "local_only_over_cv_min_fde"),
         ("pretrained x CV", "pretrained_over_cv_min_fde"), ("FLTP from pretrained x CV", "fltp_init_over_cv_min_fde")),
        ("init", "seeds"),
    ),
    Benchmark(
        "Study runner", "study.json",
        "examples/study_quick.toml with 1 and 2 workers, one torch thread a run.",
        "python tools/bench_study.py --json OUT.json",
        "parallel efficiency >= 0.85, overhead <= 1.05",
        (("parallel efficiency", "parallel_efficiency"), ("overhead", "overhead_ratio"),
         ("minutes, 2 workers", "quick_study_minutes_workers_2")),
    ),
    Benchmark(
        "Soak", "soak.json",
        "An online run killed with SIGKILL at random points and resumed, with client faults: it must end with the "
        "uninterrupted run's weights and rows.",
        "python tools/soak.py --json OUT.json",
        "weights and rows equal to the uninterrupted run",
        (("rounds", "rounds_completed"), ("kills", "kills"), ("weights equal", "final_weights_equal_uninterrupted"),
         ("rows equal", "rows_equal_uninterrupted")),
    ),
)

HEADER = """# Benchmarks

Generated by `tools/bench_docs.py` from the JSON files in [bench/](bench/): the latest figures
of each benchmark per CPU kind. Machines of one kind differ by about 1.5x in absolute speed,
so only figures measured side by side in one run compare (the ratios). Earlier figures, with
the circumstances of each run, are in [bench/history.md](bench/history.md).
"""


def measured_at(doc: dict[str, Any]) -> str:
    """When the figures were measured (ISO 8601; files of every benchmark carry it)."""
    return str(doc.get("measured", ""))


def cpu_kind(doc: dict[str, Any]) -> str:
    """The CPU model and, where the file says, its bf16 units (an AVX2-only CPU emulates bf16)."""
    flags = doc.get("cpu_bf16_flags")
    if flags is None and isinstance(doc.get("cpu_flags"), list):
        flags = [f for f in doc["cpu_flags"] if f in BF16_FLAGS]
    if flags is None:
        return str(doc.get("cpu", "not recorded"))
    return f"{doc.get('cpu', 'not recorded')} ({', '.join(flags) if flags else 'no bf16 units'})"


def _cell(value: Any) -> str:
    if value is None:
        return "–"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return f"{value:.3g}" if abs(value) < 100 else f"{value:,.0f}"
    if isinstance(value, list):
        return ", ".join(_cell(v) for v in value)
    if isinstance(value, dict):
        return "yes"
    return str(value)


def section(bench: Benchmark) -> str:
    latest: dict[tuple[Any, ...], tuple[str, Path, dict[str, Any]]] = {}
    for path in sorted(BENCH.glob(bench.files)):
        doc = json.loads(path.read_text())
        key = (cpu_kind(doc), *(json.dumps(doc.get(k), sort_keys=True) for k in bench.variant))
        when = measured_at(doc)
        if key not in latest or when > latest[key][0]:
            latest[key] = (when, path, doc)
    lines = [f"## {bench.title}\n", bench.what + "\n", f"```bash\n{bench.command}\n```\n", f"Target: {bench.target}.\n"]
    heads = ["CPU", *(h for h, _ in bench.columns), "file"]
    lines.append("| " + " | ".join(heads) + " |")
    lines.append("|" + "---|" * len(heads))
    for key in sorted(latest, key=str):
        _, path, doc = latest[key]
        cells = [cpu_kind(doc), *(_cell(doc.get(k)) for _, k in bench.columns),
                 f"[{path.name}](bench/{path.name})"]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def page() -> str:
    return HEADER + "\n" + "\n".join(section(b) for b in BENCHMARKS)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if docs/benchmarks.md is out of date")
    args = parser.parse_args(argv)
    text = page()
    if args.check:
        if PAGE.read_text() != text:
            print(f"{PAGE.relative_to(ROOT)} is out of date: run python tools/bench_docs.py", file=sys.stderr)
            return 1
        return 0
    from fltp.model import atomic_write_text

    atomic_write_text(PAGE, text)
    print(f"wrote {PAGE.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
