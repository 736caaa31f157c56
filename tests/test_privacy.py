"""Client-level DP-FedAvg: clipping, noise, the accountant, what selection may claim, resume."""

import itertools
import math
from collections import OrderedDict

import dp_accounting
import numpy as np
import pandas as pd
import pytest
import torch
from dp_accounting.rdp import RdpAccountant
from fltp.fl import FederatedConfig, InMemoryClient, read_manifest, read_rounds, run_federated
from fltp.fl.engine.aggregation import learned_names
from fltp.fl.engine.clients import ClientInfo
from fltp.fl.engine.local_update import local_update
from fltp.fl.engine.privacy import (
    RDP_ORDERS,
    DPFedAvg,
    PrivacyConfig,
    amplification,
    clip_update,
    epsilon,
    update_norm,
)
from fltp.fl.engine.rng import derive_seed
from fltp.fl.engine.sampling import inclusion_bound, inclusion_probabilities
from fltp.fl.engine.server import initial_model
from fltp.fl.engine.strategies import Strategy, build_strategy, rank_by_value
from fltp.fl.engine.testing import tiny_model
from fltp.fl.experiments.experiment import config_from_dict

DP = {"clip": 0.05, "noise_multiplier": 1.0, "delta": 1e-5}


def _clients(fleet):
    return [InMemoryClient(f"c{i}", s) for i, s in enumerate(fleet[0])]


CFG = FederatedConfig(strategy="fltp", rounds=3, f1=0.5, f2=0.67, epochs=1, batch_size=4, eval_every=3,
                      progress=False, seed=5)


def test_clipping_bounds_every_trained_update(fleet):
    w0 = initial_model(tiny_model, 0).state_dict()
    names = learned_names(w0)
    for i, scenes in enumerate(fleet[0][:3]):
        trained = local_update(tiny_model(), w0, scenes, CFG.local_update(), seed=i).weights
        raw = update_norm(w0, trained, names)
        for clip in (raw / 3, raw * 2):
            clipped = clip_update(w0, trained, clip, names, raw)
            assert update_norm(w0, clipped, names) <= min(raw, clip) * (1 + 1e-5)
            assert update_norm(w0, clipped, names) == pytest.approx(min(raw, clip), rel=1e-4)


def test_noiseless_dp_round_moves_the_model_at_most_clip(fleet, tmp_path):
    cfg = CFG.with_(rounds=1, privacy={"clip": 0.01})
    res = run_federated(cfg, _clients(fleet), fleet[1], tmp_path / "r", tiny_model)
    w0 = initial_model(tiny_model, cfg.seed).state_dict()
    assert update_norm(w0, res.weights, learned_names(w0)) <= 0.01 * (1 + 1e-4)
    row = read_rounds(tmp_path / "r").iloc[1]
    assert row["dp_clipped"] == len(row["returned"]) == 3  # training moves far more than 0.01
    assert row["dp_noise_std"] == 0 and math.isinf(row["epsilon"])  # clipping alone states nothing


def test_noise_scale_matches_its_formula():
    mean = OrderedDict(w=torch.zeros(200_000), b=torch.zeros(1000))
    dp = DPFedAvg(PrivacyConfig(clip=2.0, noise_multiplier=1.5), seed=1)
    shares = [0.5, 0.3, 0.2]
    noised, info = dp.finish(4, mean, ["w", "b"], shares, [1.0, 3.0, 0.5], q=0.2)
    expected = 1.5 * 2.0 * 0.5  # z * clip * max share
    assert info["dp_noise_std"] == pytest.approx(expected)
    x = torch.cat([noised["w"], noised["b"]]).double()
    assert float(x.std()) == pytest.approx(expected, rel=0.01)
    assert abs(float(x.mean())) < 4 * expected / math.sqrt(x.numel())
    assert info["dp_clipped"] == 1  # the norm 3.0 was above the clip
    # equal shares give the textbook z * clip / m
    _, info = DPFedAvg(PrivacyConfig(clip=2.0, noise_multiplier=1.5), seed=1).finish(
        4, mean, ["w"], [0.25] * 4, [1.0] * 4, q=1.0)
    assert info["dp_noise_std"] == pytest.approx(1.5 * 2.0 / 4)
    # the draws are a function of (seed, round)
    again, _ = DPFedAvg(PrivacyConfig(clip=2.0, noise_multiplier=1.5), seed=1).finish(4, mean, ["w", "b"], shares, [1.0] * 3, 0.2)
    other, _ = DPFedAvg(PrivacyConfig(clip=2.0, noise_multiplier=1.5), seed=1).finish(5, mean, ["w", "b"], shares, [1.0] * 3, 0.2)
    assert torch.equal(again["w"], noised["w"]) and not torch.equal(other["w"], noised["w"])


def test_adaptive_clip_moves_toward_the_quantile_and_keeps_the_total_multiplier():
    cfg = PrivacyConfig(clip=1.0, noise_multiplier=1.0, adaptive_clip=True, clip_count_stddev=2.0)
    dp = DPFedAvg(cfg, seed=0)
    z_update = dp.update_multiplier(10)
    assert (z_update ** -2 + (2 * 2.0) ** -2) ** -0.5 == pytest.approx(1.0)  # Andrew et al., Theorem 1
    mean = OrderedDict(w=torch.zeros(10))
    for r in range(1, 30):  # every update is far above the clip: the clip grows
        dp.finish(r, mean, ["w"], [0.1] * 10, [100.0] * 10, q=1.0)
    assert dp.clip > 5.0


def test_epsilon_matches_the_accountant_for_a_hand_set_schedule():
    schedule = [(0.1, 1.0)] * 5 + [(0.3, 1.2)] * 2 + [(1.0, 2.0)] * 3 + [(0.1, 1.0)]
    direct = RdpAccountant(orders=list(RDP_ORDERS))
    for (q, z), run in itertools.groupby(schedule):  # runs composed as one event, unlike fltp's round by round
        event = dp_accounting.GaussianDpEvent(z)
        direct.compose(event if q == 1.0 else dp_accounting.PoissonSampledDpEvent(q, event), len(list(run)))
    expected = direct.get_epsilon(1e-5)
    assert epsilon(schedule, 1e-5) == pytest.approx(expected, rel=1e-9)
    assert 0 < epsilon(schedule[:5], 1e-5) < expected
    assert epsilon([], 1e-5) == 0.0 and math.isinf(epsilon([(0.1, 0.0)], 1e-5))


def test_run_records_epsilon_per_round_as_the_accountant_gives_it(fleet, tmp_path):
    cfg = CFG.with_(privacy=DP)
    run_federated(cfg, _clients(fleet), fleet[1], tmp_path / "r", tiny_model)
    rounds = read_rounds(tmp_path / "r").iloc[1:]
    eps = list(rounds["epsilon"])
    assert all(0 < a < b for a, b in itertools.pairwise(eps))
    for r in range(len(eps)):
        events = [(q, 1.0) for q in rounds["dp_q"].iloc[: r + 1]]
        assert eps[r] == pytest.approx(epsilon(events, 1e-5), rel=1e-9)


def test_fltp_claims_its_inclusion_bound_and_no_more(fleet, tmp_path):
    sizes = [3 + i for i in range(6)]
    exact = inclusion_probabilities(sizes, 3)
    bound = inclusion_bound(sizes, 3)
    assert exact.max() <= bound < 1.0
    rng = np.random.default_rng(0)
    for _ in range(20):
        w = rng.integers(1, 100, size=int(rng.integers(2, 12)))
        k = int(rng.integers(1, len(w) + 1))
        assert inclusion_probabilities(w, k).max() <= inclusion_bound(w, k) + 1e-12
    run_federated(CFG.with_(privacy=DP), _clients(fleet), fleet[1], tmp_path / "r", tiny_model)
    assert (read_rounds(tmp_path / "r")["dp_q"].iloc[1:] == bound).all()
    assert read_manifest(tmp_path / "r")["privacy"]["amplification"].startswith("poisson")


@pytest.mark.parametrize("strategy", ["alfltp-nll", "alfltp-au", "power_of_choice", "loss_softmax", "epistemic", "oort"])
def test_data_dependent_selection_claims_no_amplification(strategy):
    infos = [ClientInfo(f"c{i}", 3 + i) for i in range(6)]
    q, rule = amplification(PrivacyConfig(**DP), build_strategy(strategy, {}), infos)
    assert q == 1.0 and rule.startswith("none") and "not privatised" in rule


def test_alfltp_run_accounts_every_round_in_full(fleet, tmp_path):
    cfg = CFG.with_(strategy="alfltp-nll", privacy=DP)
    run_federated(cfg, _clients(fleet), fleet[1], tmp_path / "a", tiny_model)
    rounds = read_rounds(tmp_path / "a").iloc[1:]
    assert (rounds["dp_q"] == 1.0).all()
    assert rounds["epsilon"].iloc[-1] == pytest.approx(epsilon([(1.0, 1.0)] * 3, 1e-5))
    assert read_manifest(tmp_path / "a")["privacy"]["amplification"].startswith("none: alfltp")
    # configured off, FLTP claims none either
    q, rule = amplification(PrivacyConfig(**DP, amplification="none"), build_strategy("fltp", {}),
                            [ClientInfo("a", 3), ClientInfo("b", 4)])
    assert q == 1.0 and "amplification = \"none\"" in rule


def test_dp_run_resumes_to_the_uninterrupted_one(fleet, tmp_path):
    cfg = CFG.with_(rounds=4, privacy={**DP, "adaptive_clip": True}, compression="topk", topk_fraction=0.2)
    full = run_federated(cfg, _clients(fleet), fleet[1], tmp_path / "full", tiny_model)
    run_federated(cfg.with_(rounds=2), _clients(fleet), fleet[1], tmp_path / "cut", tiny_model)
    resumed = run_federated(cfg, _clients(fleet), fleet[1], tmp_path / "cut", tiny_model, resume=True)
    assert all(torch.equal(full.weights[k], resumed.weights[k]) for k in full.weights)
    cols = ["selected", "epsilon", "dp_clip", "dp_noise_std", "upload_bytes"]
    assert read_rounds(tmp_path / "full")[cols].equals(read_rounds(tmp_path / "cut")[cols])
    assert read_rounds(tmp_path / "full")["dp_clip"].iloc[1:].nunique() > 1  # the clip did adapt


@pytest.mark.parametrize("table, key, fix", [
    ({"privacy": {**DP, "value_noise": -1.0}}, "[fl.privacy] value_noise", "or 0 to leave them"),
    ({"privacy": {**DP, "value_noise": math.inf}}, "[fl.privacy] value_noise", "finite number"),
    ({"privacy": {"value_noise": 1.0, "value_range": [0, 1]}}, "[fl.privacy] value_noise", "set clip > 0"),
    ({"privacy": {**DP, "value_noise": 1.0}}, "[fl.privacy] value_range", "value_range = [0.0, 10.0]"),
    ({"privacy": {**DP, "value_noise": 1.0, "value_range": [2.0, 1.0]}}, "[fl.privacy] value_range", "lo < hi"),
    ({"privacy": {**DP, "value_noise": 1.0, "value_range": [0.0, math.nan]}}, "[fl.privacy] value_range", "finite"),
    ({"privacy": {**DP, "value_noise": 1.0, "value_range": [1.0]}}, "[fl.privacy] value_range", "[lo, hi]"),
    ({"privacy": {**DP, "value_range": "0,1"}}, "[fl.privacy] value_range", "[lo, hi]"),
    ({"privacy": {"clip": -1.0}}, "[fl.privacy] clip", "set the L2 bound"),
    ({"privacy": {"clip": 1.0, "delta": 1.0}}, "[fl.privacy] delta", "1e-5"),
    ({"privacy": {"noise_multiplier": 1.0}}, "[fl.privacy] noise_multiplier", "set clip > 0"),
    ({"privacy": {"clip": 1.0, "amplification": "yes"}}, "[fl.privacy] amplification", "auto, none"),
    ({"privacy": {"clipp": 1.0}}, "[fl.privacy]", "did you mean 'clip'"),
    ({"compression": "gzip"}, "[fl] compression", "none, fp16, int8, topk"),
    ({"compression": "topk", "topk_fraction": 0.0}, "[fl] topk_fraction", "0.01"),
])
def test_bad_privacy_settings_get_one_line_errors(table, key, fix):
    with pytest.raises(ValueError) as err:
        config_from_dict({"fl": table})
    message = str(err.value)
    assert key in message and fix in message and "\n" not in message


def test_flower_run_config_sets_the_privacy_table():
    pytest.importorskip("flwr")
    from fltp.fl.experiments.flower_app.server_app import settings_from_run_config

    config = settings_from_run_config({"run-dir": "r", "fl.privacy.clip": 0.5, "fl.privacy.noise-multiplier": 1.0,
                                       "fl.compression": "fp16"})["config"]
    assert config.privacy == PrivacyConfig(clip=0.5, noise_multiplier=1.0) and config.compression == "fp16"
    config = settings_from_run_config({"run-dir": "r", "fl.privacy.clip": 0.5, "fl.privacy.value-noise": 2.0,
                                       "fl.privacy.value-range": "-1, 4"})["config"]
    assert config.privacy == PrivacyConfig(clip=0.5, value_noise=2.0, value_range=(-1.0, 4.0))
    with pytest.raises(ValueError, match=r"\[fl.privacy\] value_range must be two finite numbers"):
        settings_from_run_config({"run-dir": "r", "fl.privacy.clip": 0.5, "fl.privacy.value-noise": 2.0,
                                  "fl.privacy.value-range": "0,x"})
    with pytest.raises(ValueError, match=r"\[fl.privacy\] delta"):
        settings_from_run_config({"run-dir": "r", "fl.privacy.clip": 0.5, "fl.privacy.delta": 2.0})


def test_a_study_puts_the_noise_multiplier_on_a_factor_axis():
    from fltp.fl.experiments.study import parse_spec
    from fltp.fl.experiments.study.spec import cell_document

    base = {"data": {"source": "synthetic", "clients": 4}, "model": {"preset": "hivt64", "embed_dim": 16},
            "fl": {"rounds": 2, "privacy": {"clip": 0.5, "delta": 1e-6}}}
    spec = parse_spec({**base, "study": {"strategies": ["fltp", "alfltp-au"], "seeds": 1,
                                         "factors": {"noise_multiplier": [0.5, 2.0], "fl": {"compression": ["none", "fp16"]}}}})
    docs = [cell_document(spec.base, cell, 0) for cell in spec.cells()]
    assert len(docs) == 4
    assert sorted({d["fl"]["privacy"]["noise_multiplier"] for d in docs}) == [0.5, 2.0]
    assert all(d["fl"]["privacy"]["clip"] == 0.5 and d["fl"]["privacy"]["delta"] == 1e-6 for d in docs)
    assert "noise_multiplier" not in spec.base["fl"]["privacy"]  # the cells did not write into the base
    assert {d["fl"]["compression"] for d in docs} == {"none", "fp16"}


def test_report_sets_epsilon_and_upload_beside_the_metrics(fleet, tmp_path):
    from fltp.fl.experiments.run_report import write_report

    plain = CFG.with_(rounds=2, eval_every=1)
    run_federated(plain, _clients(fleet), fleet[1], tmp_path / "plain", tiny_model)
    run_federated(plain.with_(privacy=DP, compression="fp16"), _clients(fleet), fleet[1], tmp_path / "dp", tiny_model)
    table = read_rounds(tmp_path / "dp")
    write_report([tmp_path / "plain", tmp_path / "dp"], tmp_path / "report")
    summary = pd.read_csv(tmp_path / "report" / "summary.csv").set_index("model")
    assert summary.loc["FLTP [DP z=1, fp16]", "epsilon"] == pytest.approx(table["epsilon"].iloc[-1])
    assert math.isnan(summary.loc["FLTP", "epsilon"])
    upload = summary.loc["FLTP [DP z=1, fp16]", "upload_MB"] / summary.loc["FLTP", "upload_MB"]
    assert upload == pytest.approx(0.5, rel=0.01)
    assert "epsilon" in (tmp_path / "report" / "report.md").read_text()


def test_a_run_made_before_privacy_and_compression_existed_still_resumes():
    from fltp.fl.experiments.training import _config_differences

    old = {k: v for k, v in CFG.to_dict().items() if k not in ("privacy", "compression", "topk_fraction")}
    assert _config_differences(old, CFG.to_dict()) == []
    before_values = {**CFG.to_dict(), "privacy": {"clip": 0.0, "noise_multiplier": 0.0, "delta": 1e-5,
                                                  "adaptive_clip": False, "target_quantile": 0.5, "clip_lr": 0.2,
                                                  "clip_count_stddev": 0.0, "amplification": "auto"}}
    assert _config_differences(before_values, CFG.to_dict()) == []
    assert _config_differences(before_values, CFG.with_(privacy={**DP, **VALUES}).to_dict()) == ["privacy"]
    assert _config_differences(old, CFG.with_(compression="fp16").to_dict()) == ["compression"]


# --- privatised selection values ---

VALUES = {"value_noise": 2.0, "value_range": [0.0, 4.0]}
Z_EFF = (2.0 ** -2 + 1.0 ** -2) ** -0.5  # the candidate's value (z_v = 2) composed with its update (z = 1)


def test_values_are_clipped_and_noised_with_their_std():
    dp = DPFedAvg(PrivacyConfig(**DP, value_noise=0.5, value_range=(1.0, 3.0)), seed=3)
    assert dp.value_std == pytest.approx(0.5 * (3.0 - 1.0))
    n = 30_000
    ids = [f"c{i}" for i in range(3 * n)]
    raw = dict(zip(ids, [-7.0] * n + [2.5] * n + [40.0] * n))  # below, inside and above the range
    noised = dp.privatise_values(2, ids, raw)
    for group, expected in zip(range(3), (1.0, 2.5, 3.0)):
        x = np.array([noised[c] for c in ids[group * n:(group + 1) * n]])
        assert abs(x.mean() - expected) < 4 * 1.0 / math.sqrt(n)
        assert x.std() == pytest.approx(1.0, rel=0.03)
    # a candidate's draw is its own: one that did not answer moves no other's noise
    fewer = dp.privatise_values(2, ids, {c: v for c, v in raw.items() if c != "c0"})
    assert "c0" not in fewer and all(fewer[c] == noised[c] for c in ids[1:100])
    assert dp.privatise_values(2, ids, raw) == noised  # drawn from (seed, round)
    assert dp.privatise_values(3, ids[:5], raw) != dp.privatise_values(2, ids[:5], raw)


def test_amplification_with_privatised_values():
    infos = [ClientInfo(f"c{i}", 3 + i) for i in range(20)]
    sizes = [i.num_scenes for i in infos]
    cfg = PrivacyConfig(**DP, **VALUES)
    params = {"f1": 0.1, "f2": 0.2}  # 2 of 20 train, 4 are candidates
    q_train, q_cand = inclusion_bound(sizes, 2), inclusion_bound(sizes, 4)
    for name in ("alfltp-nll", "alfltp-au", "power_of_choice"):
        strategy = build_strategy(name, params)
        q, rule = amplification(cfg, strategy, infos, values_noised=True)
        assert q == q_cand < 1.0 and rule.startswith("poisson") and "values privatised" in rule
        assert amplification(cfg, strategy, infos, values_noised=False) == (q_train, rule)  # round 1: FLTP's draw
        q, rule = amplification(PrivacyConfig(**DP, **VALUES, amplification="none"), strategy, infos, True)
        assert q == 1.0 and "values privatised" in rule and f"{Z_EFF:g}" in rule
    # epistemic's no-spread fallback trains by size from everyone: the union of both draws
    assert amplification(cfg, build_strategy("epistemic", params), infos, True)[0] == q_cand + q_train
    literal = build_strategy("alfltp-au", {**params, "reading": "literal"})  # clients not queried train too
    assert amplification(cfg, literal, infos, True)[0] == 1.0
    for name in ("loss_softmax", "oort"):  # they rank by training losses, which value_noise does not touch
        q, rule = amplification(cfg, build_strategy(name, {}), infos, False)
        assert q == 1.0 and "not privatised" in rule
    q, rule = amplification(cfg, build_strategy("fltp", {"f1": 0.1}), infos, False)
    assert q == q_train and "values privatised" not in rule


class _ValuesFromAnywhere(Strategy):
    """Reads values but states no candidate bound (as if it picked its candidates by their data)."""

    name = "values_from_anywhere"
    value_kind = "nll"

    def select_candidates(self, round_num, clients, rng):
        return [c.client_id for c in clients[:3]]

    def select_train(self, round_num, clients, rng, values=None):
        return sorted(values or [c.client_id for c in clients[:1]])[:1]


def test_privatised_values_are_refused_without_a_candidate_bound(fleet, tmp_path):
    cfg = CFG.with_(rounds=1, eval_every=0, privacy={**DP, **VALUES})
    with pytest.raises(ValueError) as err:
        run_federated(cfg, _clients(fleet), None, tmp_path / "r", tiny_model, strategy=_ValuesFromAnywhere())
    assert "[fl.privacy] value_noise" in str(err.value) and "candidate_inclusion_bound" in str(err.value)
    assert "\n" not in str(err.value)


def _rounds(run_dir):
    table = read_rounds(run_dir)
    return table[table["round"] > 0].reset_index(drop=True)


@pytest.fixture(scope="module")
def value_runs(fleet, tmp_path_factory):
    """ALFLTP-NLL under DP on 12 clients (2 train, 4 are valued): values as reported (2
    rounds), privatised (3 rounds), and privatised cut after 2 rounds and resumed. The range
    is set from the reported values so that one is clipped at each end."""
    root = tmp_path_factory.mktemp("values")
    clients = [InMemoryClient(f"c{i}", fleet[0][i % 6]) for i in range(12)]
    base = CFG.with_(strategy="alfltp-nll", f1=0.17, f2=0.34, eval_every=0)
    run_federated(base.with_(rounds=2, privacy=DP), clients, None, root / "plain", tiny_model)
    reported = sorted(_rounds(root / "plain").iloc[1]["candidate_values"])
    value_range = [reported[1] - 1e-6, reported[-2] + 1e-6]
    cfg = base.with_(privacy={**DP, "value_noise": 0.5, "value_range": value_range})
    full = run_federated(cfg, clients, None, root / "noised", tiny_model)
    run_federated(cfg.with_(rounds=2), clients, None, root / "cut", tiny_model)
    resumed = run_federated(cfg, clients, None, root / "cut", tiny_model, resume=True)
    return root, cfg, [c.num_scenes for c in clients], full, resumed


def test_alfltp_selects_from_the_clipped_and_noised_values(value_runs):
    root, cfg, _, _, _ = value_runs
    plain, noised = _rounds(root / "plain"), _rounds(root / "noised")
    assert noised.iloc[0]["selected"] == plain.iloc[0]["selected"]  # round 1: FLTP, the same draw
    raw, got = plain.iloc[1], noised.iloc[1]
    assert got["candidates"] == raw["candidates"] and len(got["candidates"]) == 4  # drawn by size alone
    lo, hi = cfg.privacy.value_range
    std = 0.5 * (hi - lo)
    gen = torch.Generator().manual_seed(derive_seed(cfg.seed, 2, "dp-values"))
    draws = torch.randn(4, generator=gen, dtype=torch.float64).numpy() * std
    clipped = np.clip(raw["candidate_values"], lo, hi)
    assert (np.asarray(raw["candidate_values"]) != clipped).sum() == 2  # one clipped at each end
    assert got["candidate_values"] == pytest.approx(list(clipped + draws), abs=1e-9)
    assert got["selected"] == rank_by_value(got["candidates"], got["candidate_values"], 2, "nll")
    assert list(noised["dp_value_std"]) == [0.0, pytest.approx(std), pytest.approx(std)]
    assert read_manifest(root / "noised")["privacy"]["values"]["std"] == pytest.approx(std)


def test_privatised_alfltp_epsilon_is_the_hand_computed_schedule(value_runs):
    root, _, sizes, _, _ = value_runs
    rounds = _rounds(root / "noised")
    q_fltp = inclusion_bound(sizes, 2)  # round 1 trains 2 by size
    q_cand = inclusion_bound(sizes, 4)  # then 4 candidates are drawn by size
    z_eff = (0.5 ** -2 + 1.0 ** -2) ** -0.5
    schedule = [(q_fltp, 1.0), (q_cand, z_eff), (q_cand, z_eff)]
    assert list(rounds["dp_q"]) == [q for q, _ in schedule] and q_fltp < q_cand < 1.0
    assert list(rounds["dp_z"]) == pytest.approx([z for _, z in schedule], rel=1e-12)
    assert rounds["epsilon"].iloc[-1] == pytest.approx(epsilon(schedule, 1e-5), rel=1e-9)
    assert rounds["epsilon"].iloc[-1] < epsilon([(1.0, z) for _, z in schedule], 1e-5)  # amplification pays
    rule = read_manifest(root / "noised")["privacy"]["amplification"]
    assert rule.startswith("poisson") and "alfltp" in rule and "values privatised" in rule


def test_values_not_privatised_keep_the_old_rule(value_runs):
    root, _, _, _, _ = value_runs
    rounds = _rounds(root / "plain")
    assert (rounds["dp_q"] == 1.0).all() and (rounds["dp_z"] == 1.0).all() and "dp_value_std" not in rounds
    assert rounds["epsilon"].iloc[-1] == pytest.approx(epsilon([(1.0, 1.0)] * 2, 1e-5), rel=1e-9)
    rule = read_manifest(root / "plain")["privacy"]["amplification"]
    assert rule.startswith("none: alfltp") and "not privatised" in rule
    assert "values" not in read_manifest(root / "plain")["privacy"]


def test_privatised_run_reruns_and_resumes_to_the_same_selection(value_runs):
    root, _, _, full, resumed = value_runs
    assert resumed.resumed_from == 2
    cols = ["candidates", "candidate_values", "selected", "epsilon", "dp_q", "dp_z", "dp_value_std", "dp_noise_std"]
    assert _rounds(root / "noised")[cols].equals(_rounds(root / "cut")[cols])
    assert all(torch.equal(full.weights[k], resumed.weights[k]) for k in full.weights)
