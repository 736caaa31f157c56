#!/usr/bin/env python
"""Benchmark: what client-level DP and compressed uploads cost a small synthetic FLTP run.

    python tools/bench_privacy.py --json OUT.json [--rounds 20] [--clients 60]

Runs of one config (generated clients, a small HiVT, the same seed): plain, DP-FedAvg
(``noise_multiplier`` 1.0), fp16, int8 and top-k (1%) uploads, and ALFLTP-NLL under the same
DP with its selection values as reported and privatised (``value_range`` [0, 10], fixed
beforehand; one run per ``--value-noise``). JSON keys:

* ``epsilon_final``: ε after the last round (rounds.csv), at ``delta``;
* ``epsilon_independent``: the same ε computed here from the data alone: q from the
  clients' sizes (:func:`~fltp.fl.engine.sampling.inclusion_bound`), one Poisson-subsampled
  Gaussian event a round composed with dp-accounting's RDP accountant;
  ``epsilon_rel_diff`` is their relative difference; ``epsilon_no_amplification`` is what
  q = 1 (ALFLTP's rule) would state;
* ``minfde_plain``, ``minfde_dp``, ``minfde_ratio_dp_vs_plain`` (and per code,
  ``minfde_ratio_<code>_vs_plain``): validation minFDE after the last round;
* ``bytes_ratio_<code>``: the run's uploaded bytes over the plain run's;
* ``alfltp_epsilon_values_reported``: ε with q = 1 every round, which bounds what the updates
  reveal given who was selected, not the selection; ``alfltp_minfde_values_reported``;
* ``alfltp_values_private``: per ``value_noise`` z_v, ``epsilon`` (round 1 as FLTP, then
  (q_cand, z_eff) a round: the selection included) beside ``epsilon_independent``, computed
  here from the sizes alone, ``z_eff`` and ``min_fde``; ``alfltp_q_candidates``.

Needs the ``privacy`` extra.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

from results import publish

CODES = {"fp16": {"compression": "fp16"}, "int8": {"compression": "int8"},
         "topk": {"compression": "topk", "topk_fraction": 0.01}}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--json", required=True, help="write the results here")
    parser.add_argument("--rounds", type=int, default=20)
    parser.add_argument("--clients", type=int, default=60)
    parser.add_argument("--clip", type=float, default=0.5)
    parser.add_argument("--delta", type=float, default=1e-5)
    parser.add_argument("--value-noise", type=float, nargs="+", default=[1.0, 3.0],
                        help="z_v of the privatised ALFLTP runs, one run each")
    args = parser.parse_args(argv)

    import dp_accounting
    import torch
    from dp_accounting.rdp import RdpAccountant
    from fltp.fl import read_rounds
    from fltp.fl.engine.privacy import RDP_ORDERS, combined_multiplier, epsilon
    from fltp.fl.engine.sampling import inclusion_bound, num_to_select
    from fltp.fl.experiments.experiment import config_from_dict, run_experiment, synthetic_data
    from fltp.fl.experiments.run_dir import package_versions

    torch.set_num_threads(1)
    fl = {"strategy": "fltp", "rounds": args.rounds, "f1": 0.3, "epochs": 1, "batch_size": 8,
          "eval_every": args.rounds, "progress": False, "seed": 0}
    doc = {
        "data": {"source": "synthetic", "clients": args.clients, "scenes_min": 4, "scenes_max": 8,
                 "validation_scenes": 32},
        "model": {"preset": "hivt64", "embed_dim": 16, "num_heads": 2, "num_temporal_layers": 1,
                  "num_global_layers": 1, "num_modes": 2},
    }
    privacy = {"clip": args.clip, "noise_multiplier": 1.0, "delta": args.delta}
    alfltp = {"strategy": "alfltp-nll", "f2": 0.45}
    private = {f"alfltp_private_{z:g}": {**alfltp, "privacy": {**privacy, "value_noise": z, "value_range": [0.0, 10.0]}}
               for z in args.value_noise}
    variants = {"plain": {}, "dp": {"privacy": privacy}, **CODES,
                "alfltp_reported": {**alfltp, "privacy": privacy}, **private}
    results, seconds = {}, {}
    with tempfile.TemporaryDirectory(prefix="bench-privacy-") as tmp:
        for name, extra in variants.items():
            config = config_from_dict({**doc, "fl": {**fl, **extra}})
            t0 = time.perf_counter()
            run_experiment(config, Path(tmp) / name)
            seconds[name] = round(time.perf_counter() - t0, 2)
            results[name] = read_rounds(Path(tmp) / name)
        sizes = [c.num_scenes for c in synthetic_data(config.data)[0]]

    def final(name: str, column: str) -> float:
        rows = results[name][results[name]["round"] > 0]
        return float(rows[column].dropna().iloc[-1])

    def uploaded(name: str) -> float:
        return float(results[name]["upload_bytes"].fillna(0).sum())

    q = inclusion_bound(sizes, num_to_select(0.3, len(sizes)))
    accountant = RdpAccountant(orders=list(RDP_ORDERS))
    accountant.compose(dp_accounting.PoissonSampledDpEvent(q, dp_accounting.GaussianDpEvent(1.0)), args.rounds)
    independent = accountant.get_epsilon(args.delta)
    full = RdpAccountant(orders=list(RDP_ORDERS))
    full.compose(dp_accounting.GaussianDpEvent(1.0), args.rounds)
    eps = final("dp", "epsilon")
    q_cand = inclusion_bound(sizes, num_to_select(alfltp["f2"], len(sizes)))

    def private_run(z_v: float) -> dict[str, float]:
        name, z_eff = f"alfltp_private_{z_v:g}", combined_multiplier(z_v, 1.0)
        return {"value_noise": z_v, "z_eff": z_eff, "epsilon": final(name, "epsilon"),
                "epsilon_independent": epsilon([(q, 1.0)] + [(q_cand, z_eff)] * (args.rounds - 1), args.delta),
                "min_fde": final(name, "val_min_fde")}
    out = {
        "epsilon_final": eps,
        "epsilon_independent": independent,
        "epsilon_rel_diff": abs(eps - independent) / independent,
        "epsilon_no_amplification": full.get_epsilon(args.delta),
        "q": q,
        "delta": args.delta,
        "clip": args.clip,
        "noise_multiplier": 1.0,
        "minfde_plain": final("plain", "val_min_fde"),
        "minfde_dp": final("dp", "val_min_fde"),
        "minfde_ratio_dp_vs_plain": final("dp", "val_min_fde") / final("plain", "val_min_fde"),
        **{f"bytes_ratio_{c}": uploaded(c) / uploaded("plain") for c in CODES},
        **{f"minfde_ratio_{c}_vs_plain": final(c, "val_min_fde") / final("plain", "val_min_fde") for c in CODES},
        "alfltp_epsilon_values_reported": final("alfltp_reported", "epsilon"),
        "alfltp_minfde_values_reported": final("alfltp_reported", "val_min_fde"),
        "alfltp_q_candidates": q_cand,
        "alfltp_values_private": [private_run(z) for z in args.value_noise],
        "seconds": seconds,
        "rounds": args.rounds,
        "clients": args.clients,
        "clients_per_round": num_to_select(0.3, len(sizes)),
        "cpus": os.cpu_count(),
        **package_versions(),  # python, platform, cpu, torch and the other packages, git revision
    }
    publish(out, args.json)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
