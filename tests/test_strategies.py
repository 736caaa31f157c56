import numpy as np
import pytest
from fltp.fl.engine.clients import ClientInfo
from fltp.fl.engine.rng import round_rng
from fltp.fl.engine.sampling import inclusion_probabilities
from fltp.fl.engine.strategies import (
    ALFLTP,
    FLTP,
    Fixed,
    LossSoftmax,
    PowerOfChoice,
    Uniform,
    build_strategy,
    rank_by_value,
    strategy_names,
)


def _clients(sizes):
    return [ClientInfo(f"c{i}", k) for i, k in enumerate(sizes)]


def test_fltp_follows_the_worked_example():
    clients = _clients([1, 2, 7])
    s = FLTP(f1=2 / 3)
    n = 20_000
    hits = np.zeros(3)
    for r in range(n):
        chosen = s.select_train(r, clients, round_rng(0, r, "train"))
        assert len(chosen) == 2 and len(set(chosen)) == 2
        for c in chosen:
            hits[int(c[1:])] += 1
    exact = inclusion_probabilities([1, 2, 7], 2)
    assert np.allclose(hits / n, exact, atol=0.015)
    assert exact[0] == pytest.approx(0.1 + 0.2 * 0.1 / 0.8 + 0.7 * 0.1 / 0.3)


def test_selection_is_a_pure_function_of_seed_and_round():
    clients = _clients(range(1, 31))
    s = FLTP(f1=0.2)
    a = [s.select_train(r, clients, round_rng(5, r, "train")) for r in range(1, 6)]
    b = [s.select_train(r, clients, round_rng(5, r, "train")) for r in range(1, 6)]
    resumed = [s.select_train(r, clients, round_rng(5, r, "train")) for r in range(3, 6)]
    assert a == b and a[2:] == resumed
    assert a != [s.select_train(r, clients, round_rng(6, r, "train")) for r in range(1, 6)]


def test_uniform_selects_floor_f1_c_distinct():
    clients = _clients([1] * 20)
    chosen = Uniform(f1=0.25).select_train(1, clients, np.random.default_rng(0))
    assert len(chosen) == 5 and len(set(chosen)) == 5


# ALFLTP on hand-set values: 10 clients, 4 candidates, 2 trained
CLIENTS = _clients([5] * 10)
VALUES = {"c3": 0.9, "c7": 2.5, "c1": 1.4, "c8": 1.1}  # candidates in draw order


def test_alfltp_round_one_is_fltp_without_query():
    s = ALFLTP(f1=0.2, f2=0.4, metric="nll")
    assert s.select_candidates(1, CLIENTS, round_rng(0, 1, "candidates")) == []
    assert s.select_train(1, CLIENTS, round_rng(0, 1, "train"), {}) == FLTP(0.2).select_train(
        1, CLIENTS, round_rng(0, 1, "train")
    )


def test_alfltp_candidates_are_floor_f2_c_size_proportional():
    s = ALFLTP(f1=0.2, f2=0.4)
    cand = s.select_candidates(2, CLIENTS, round_rng(0, 2, "candidates"))
    assert len(cand) == 4 and len(set(cand)) == 4
    assert cand == FLTP(0.4).select_train(2, CLIENTS, round_rng(0, 2, "candidates"))


def test_alfltp_nll_picks_highest():
    s = ALFLTP(f1=0.2, f2=0.4, metric="nll")
    assert s.select_train(2, CLIENTS, np.random.default_rng(0), VALUES) == ["c7", "c1"]


def test_alfltp_au_picks_closest_to_candidate_median():
    s = ALFLTP(f1=0.2, f2=0.4, metric="au")
    # median of (0.9, 2.5, 1.4, 1.1) is 1.25: distances 0.35, 1.25, 0.15, 0.15 -> c1, c8 (tie in draw order)
    assert s.select_train(2, CLIENTS, np.random.default_rng(0), VALUES) == ["c1", "c8"]


def test_alfltp_literal_reading():
    # every client holds a value, 0 if not a candidate
    au = ALFLTP(f1=0.2, f2=0.4, metric="au", reading="literal")
    # 10 values, six zeros: the median is 0 and the closest are unevaluated clients
    assert au.select_train(2, CLIENTS, np.random.default_rng(0), VALUES) == ["c0", "c2"]
    nll = ALFLTP(f1=0.2, f2=0.4, metric="nll", reading="literal")
    assert nll.select_train(2, CLIENTS, np.random.default_rng(0), VALUES) == ["c7", "c1"]
    negative = {"c3": -0.5, "c7": -0.2, "c1": 0.3, "c8": -1.0}
    assert nll.select_train(2, CLIENTS, np.random.default_rng(0), negative) == ["c1", "c0"]
    candidates = ALFLTP(f1=0.2, f2=0.4, metric="nll")
    assert candidates.select_train(2, CLIENTS, np.random.default_rng(0), negative) == ["c1", "c7"]


def test_alfltp_with_fewer_reports_than_needed_trains_those_that_reported():
    s = ALFLTP(f1=0.3, f2=0.4, metric="nll")
    assert s.select_train(2, CLIENTS, np.random.default_rng(0), {"c4": 1.0, "c5": 2.0}) == ["c5", "c4"]


def test_alfltp_falls_back_to_fltp_when_nobody_reports():
    s = ALFLTP(f1=0.2, f2=0.4)
    assert len(s.select_train(3, CLIENTS, np.random.default_rng(0), {})) == 2


def test_alfltp_validates():
    with pytest.raises(ValueError, match="metric"):
        ALFLTP(metric="loss")
    with pytest.raises(ValueError, match="reading"):
        ALFLTP(reading="both")
    with pytest.raises(ValueError, match="at least f1"):
        ALFLTP(f1=0.3, f2=0.2)


def test_rank_by_value_even_median():
    assert rank_by_value(["a", "b", "c", "d"], [1.0, 2.0, 3.0, 10.0], 2, "au") == ["b", "c"]


def test_power_of_choice():
    s = PowerOfChoice(f1=0.2, d=5)
    cand = s.select_candidates(1, CLIENTS, np.random.default_rng(0))
    assert len(cand) == 5
    losses = {c: float(i) for i, c in enumerate(cand)}
    assert s.select_train(1, CLIENTS, np.random.default_rng(0), losses) == [cand[4], cand[3]]
    assert s.value_kind == "loss"


def test_loss_softmax_prefers_high_loss_and_keeps_state():
    clients = _clients([1] * 4)
    s = LossSoftmax(f1=0.25, temperature=0.5, uniform_share=0.2)
    p0 = s.probabilities(clients)
    assert np.allclose(p0, 0.25)
    s.observe(1, {"c0": 5.0, "c1": 1.0, "c2": 1.0, "c3": 1.0})
    p = s.probabilities(clients)
    assert p.sum() == pytest.approx(1.0) and p[0] > 0.8 and min(p) >= 0.05
    restored = LossSoftmax(f1=0.25, temperature=0.5, uniform_share=0.2)
    restored.load_state_dict(s.state_dict())
    assert np.allclose(restored.probabilities(clients), p)
    hits = sum(s.select_train(r, clients, round_rng(0, r, "train"))[0] == "c0" for r in range(500))
    assert hits > 350


def test_fixed_selects_its_clients_when_available():
    s = Fixed(["c2", "c9"])
    assert s.select_train(1, CLIENTS, np.random.default_rng(0)) == ["c2", "c9"]
    assert s.select_train(1, CLIENTS[:5], np.random.default_rng(0)) == ["c2"]


def test_registry_builds_by_name_and_suggests():
    assert {"fltp", "alfltp", "alfltp-nll", "alfltp-au", "uniform", "power_of_choice", "loss_softmax", "fixed"} <= set(
        strategy_names()
    )
    s = build_strategy("alfltp-au", {"f1": 0.1, "f2": 0.3})
    assert isinstance(s, ALFLTP) and s.metric == "au"
    with pytest.raises(ValueError, match="did you mean 'alfltp'"):
        build_strategy("alfltpp")
    with pytest.raises(ValueError, match="did you mean 'reading'"):
        build_strategy("alfltp", {"readin": "literal"})


def test_stateless_strategies_reject_state():
    assert FLTP().state_dict() == {}
    FLTP().load_state_dict({})
    with pytest.raises(ValueError):
        FLTP().load_state_dict({"x": 1})
