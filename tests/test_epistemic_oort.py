"""The epistemic (MC-dropout) and Oort selectors: their values, their choices, their state,
and a short federated run of each on a small real HiVT."""

import logging
import math
from functools import partial

import numpy as np
import pytest
import torch
from fltp.fl import FederatedConfig, InMemoryClient, read_rounds, run_federated
from fltp.fl.engine.clients import ClientInfo
from fltp.fl.engine.local_update import (
    LocalUpdateConfig,
    TrainStats,
    client_values,
    cpu_state,
    expected_endpoints,
    local_update,
    mc_dropout_mode,
    seeded_torch,
)
from fltp.fl.engine.messages import QueryTask, handle_query
from fltp.fl.engine.rng import round_rng
from fltp.fl.engine.strategies import FLTP, Epistemic, Oort, build_strategy, size_proportional
from fltp.model import HiVT, HiVTConfig, collate, synthetic_scenes
from fltp.model.metrics import target_values
from torch import nn

SMALL = {"embed_dim": 16, "num_heads": 2, "num_temporal_layers": 1, "num_global_layers": 1}


def _hivt(dropout: float) -> HiVT:
    torch.manual_seed(0)
    return HiVT(HiVTConfig(**SMALL, dropout=dropout))


def _clients(sizes):
    return [ClientInfo(f"c{i}", k) for i, k in enumerate(sizes)]


# --- the epistemic value -------------------------------------------------------------------


def test_epistemic_value_is_zero_without_dropout_and_positive_with(scenes):
    off, on = _hivt(0.0), _hivt(0.1)
    assert client_values(off, cpu_state(off), scenes, 4, mc_passes=4, mc_seed=1).epistemic == 0.0
    v = client_values(on, cpu_state(on), scenes, 4, mc_passes=4, mc_seed=1)
    assert v.epistemic > 0.0
    plain = client_values(on, cpu_state(on), scenes, 4)
    assert math.isnan(plain.epistemic)
    # the passes change nothing else, and leave the model in eval mode
    assert (v.nll, v.au, v.loss) == (plain.nll, plain.au, plain.loss) and not on.training


def test_epistemic_value_is_reproducible_and_leaves_torch_rng_alone(scenes):
    model = _hivt(0.1)
    w = cpu_state(model)
    torch.manual_seed(123)
    before = torch.get_rng_state()
    a = client_values(model, w, scenes, 3, mc_passes=3, mc_seed=9)
    assert torch.equal(torch.get_rng_state(), before)
    b = client_values(model, w, scenes, 3, mc_passes=3, mc_seed=9)
    c = client_values(model, w, scenes, 3, mc_passes=3, mc_seed=10)
    assert a.epistemic == b.epistemic and c.epistemic != a.epistemic
    task = QueryTask(2, "c0", len(scenes), 3, mc_passes=3, seed=9)
    assert handle_query(model, w, InMemoryClient("c0", scenes), task).values.epistemic == a.epistemic


def test_epistemic_value_is_the_mean_endpoint_variance(scenes):
    model = _hivt(0.2)
    w = cpu_state(model)
    value = client_values(model, w, scenes, len(scenes), mc_passes=4, mc_seed=5).epistemic
    batch = collate(scenes)
    with torch.no_grad(), seeded_torch(torch.device("cpu"), 5):
        model.eval()
        valid = target_values(model(batch), batch).valid
        mc_dropout_mode(model)
        ends = torch.stack([expected_endpoints(model(batch), batch) for _ in range(4)]).double()  # [K, S, 2]
    per_target = ends.var(dim=0, unbiased=True).sum(dim=-1)  # trace of the 2x2 covariance
    assert valid.any() and value == pytest.approx(float(per_target[valid].mean()), rel=1e-6)


def test_expected_endpoint_weights_the_modes():
    from fltp.model.outputs import Prediction

    batch = collate(synthetic_scenes(2, seed=4))
    n = batch.positions.shape[0]
    loc = torch.zeros(2, n, 30, 2)
    loc[0, :, -1] = torch.tensor([10.0, 0.0])
    loc[1, :, -1] = torch.tensor([0.0, 4.0])
    pi = torch.log(torch.tensor([[0.25, 0.75]])).expand(n, 2)
    ends = expected_endpoints(Prediction(loc, torch.ones_like(loc), pi), batch)
    assert torch.allclose(ends, torch.tensor([[2.5, 3.0]] * 2))


def test_mc_dropout_mode_keeps_running_statistics_in_eval():
    model = nn.Sequential(nn.Linear(3, 3), nn.BatchNorm1d(3), nn.Dropout(0.5))
    mc_dropout_mode(model)
    assert model.training and model[2].training and not model[1].training


def test_client_values_rejects_a_single_pass(scenes):
    with pytest.raises(ValueError, match="mc_passes"):
        client_values(_hivt(0.1), None, scenes, mc_passes=1)


def test_local_update_reports_the_mean_squared_batch_loss(scenes):
    model = _hivt(0.1)
    one_step = local_update(model, cpu_state(model), scenes, LocalUpdateConfig(epochs=1, batch_size=len(scenes)), 0)
    assert one_step.stats.loss_sq == pytest.approx(one_step.stats.loss**2, rel=1e-9)
    many = local_update(model, cpu_state(model), scenes, LocalUpdateConfig(epochs=2, batch_size=3), 0).stats
    assert many.steps == 6 and many.loss_sq > many.loss**2  # Jensen: batches differ


# --- the epistemic strategy ----------------------------------------------------------------

CLIENTS = _clients([2, 9, 4, 7, 5, 3, 8, 6, 1, 10])


def test_epistemic_queries_from_round_two_with_its_passes():
    s = Epistemic(f1=0.2, f2=0.4, mc_passes=7)
    assert s.select_candidates(1, CLIENTS, round_rng(0, 1, "candidates")) == []
    cand = s.select_candidates(2, CLIENTS, round_rng(0, 2, "candidates"))
    assert cand == size_proportional(CLIENTS, 4, round_rng(0, 2, "candidates"))
    assert s.query_options() == {"mc_passes": 7} and s.value_kind == "epistemic"
    assert s.select_train(1, CLIENTS, round_rng(0, 1, "train"), {}) == FLTP(0.2).select_train(
        1, CLIENTS, round_rng(0, 1, "train")
    )


def test_epistemic_trains_the_highest_variances():
    s = Epistemic(f1=0.2, f2=0.4)
    values = {"c3": 0.02, "c7": 0.5, "c1": 0.0, "c8": 0.3}
    assert s.select_train(2, CLIENTS, np.random.default_rng(0), values) == ["c7", "c8"]
    assert s.select_train(2, CLIENTS, np.random.default_rng(0), {"c4": 1.0}) == ["c4"]


def test_epistemic_without_spread_warns_once_and_samples_by_size(caplog):
    s = Epistemic(f1=0.2, f2=0.4)
    zeros = {"c3": 0.0, "c7": 0.0, "c1": 0.0, "c8": 0.0}
    with caplog.at_level(logging.WARNING, logger="fltp.fl.engine.strategies.epistemic"):
        for r in (2, 3):
            got = s.select_train(r, CLIENTS, round_rng(0, r, "train"), zeros)
            assert got == size_proportional(CLIENTS, 2, round_rng(0, r, "train"))
    assert sum("dropout" in rec.getMessage() for rec in caplog.records) == 1


def test_epistemic_validates_and_builds_by_name():
    with pytest.raises(ValueError, match="mc_passes"):
        Epistemic(mc_passes=1)
    with pytest.raises(ValueError, match="at least f1"):
        Epistemic(f1=0.3, f2=0.2)
    s = build_strategy("epistemic", {"f1": 0.1, "mc_passes": 3})
    assert isinstance(s, Epistemic) and s.params() == {"f1": 0.1, "f2": 0.15, "mc_passes": 3}


# --- Oort ----------------------------------------------------------------------------------


def _stats(loss: float, loss_sq: float = math.nan) -> TrainStats:
    return TrainStats(reg=loss, cls=0.0, steps=4, seconds=1.0, loss_sq=loss_sq)


def test_oort_utility_is_scenes_times_root_mean_square_loss():
    s = Oort(f1=0.2, exploration=0.0, staleness_weight=0.0, cutoff=1.0)
    stats = {"c0": _stats(1.0, 4.0), "c1": _stats(1.0, 1.0), "c2": _stats(2.0), "c3": _stats(1.0, 9.0)}
    s.observe_train(1, stats, {"c0": 10, "c1": 30, "c2": 5, "c3": 3})
    assert s.utilities == pytest.approx({"c0": 20.0, "c1": 30.0, "c2": 10.0, "c3": 9.0})  # c2: no loss_sq
    assert s.select_train(2, _clients([1] * 10), np.random.default_rng(0)) == ["c1", "c0"]


def test_oort_gives_the_exploration_share_to_new_clients():
    clients = _clients([3] * 10)
    s = Oort(f1=0.5, exploration=0.4, cutoff=1.0)
    s.observe_train(1, {f"c{i}": _stats(float(i)) for i in range(5)}, {f"c{i}": 1 for i in range(5)})
    chosen = s.select_train(2, clients, np.random.default_rng(1))
    assert chosen[:3] == ["c4", "c3", "c2"]  # floor(0.6 * 5) exploited, best first
    assert len(chosen) == 5 and set(chosen[3:]) <= {"c5", "c6", "c7", "c8", "c9"}
    # a group too small for its slots gives them to the other
    assert s.select_train(2, clients[:6], np.random.default_rng(1)) == ["c4", "c3", "c5"]
    few_known = Oort(f1=0.5, exploration=0.0)
    few_known.observe_train(1, {"c0": _stats(1.0)}, {"c0": 1})
    chosen = few_known.select_train(2, clients[:1] + clients[5:], np.random.default_rng(1))
    assert chosen[0] == "c0" and len(set(chosen)) == 3 and set(chosen[1:]) <= {"c5", "c6", "c7", "c8", "c9"}
    everyone = Oort(f1=0.5, exploration=1.0)
    everyone.observe_train(1, {"c0": _stats(1.0)}, {"c0": 1})
    assert "c0" not in everyone.select_train(2, clients, np.random.default_rng(1))


def test_oort_round_one_explores_size_proportionally():
    s = Oort(f1=0.3)
    assert s.select_train(1, CLIENTS, round_rng(0, 1, "train")) == size_proportional(CLIENTS, 3, round_rng(0, 1, "train"))


def test_oort_exploration_decays_to_its_floor():
    s = Oort(exploration=0.8, exploration_decay=0.5, exploration_min=0.15)
    assert [s.exploration_share(r) for r in (1, 2, 3, 4)] == pytest.approx([0.8, 0.4, 0.2, 0.15])


def test_oort_staleness_bonus_raises_a_client_not_seen_for_long():
    clients = _clients([1, 1])
    s = Oort(f1=0.5, exploration=0.0, staleness_weight=1.0, cutoff=1.0)
    s.observe_train(1, {"c0": _stats(1.0)}, {"c0": 10})
    s.observe_train(20, {"c1": _stats(1.05)}, {"c1": 10})  # higher utility, trained recently
    assert s.select_train(21, clients, np.random.default_rng(0)) == ["c0"]
    bonus = s.scores(21, clients)
    assert bonus["c0"] == pytest.approx(10.0 + math.sqrt(math.log(21)))
    no_bonus = Oort(f1=0.5, exploration=0.0, staleness_weight=0.0, cutoff=1.0)
    no_bonus.load_state_dict(s.state_dict())
    assert no_bonus.select_train(21, clients, np.random.default_rng(0)) == ["c1"]


def test_oort_cutoff_samples_only_near_the_top():
    clients = _clients([1] * 5)
    s = Oort(f1=0.4, exploration=0.0, staleness_weight=0.0, cutoff=0.9)
    losses = {"c0": 10.0, "c1": 9.6, "c2": 9.2, "c3": 5.0, "c4": 1.0}
    s.observe_train(1, {c: _stats(v) for c, v in losses.items()}, dict.fromkeys(losses, 1))
    seen = set()
    for r in range(200):
        chosen = s.select_train(2, clients, round_rng(0, r, "train"))
        assert len(chosen) == 2 and len(set(chosen)) == 2
        seen.update(chosen)
    assert seen == {"c0", "c1", "c2"}  # >= 0.9 * 9.6; c3 and c4 never
    a = s.select_train(2, clients, round_rng(3, 2, "train"))
    assert a == s.select_train(2, clients, round_rng(3, 2, "train"))


def test_oort_ignores_clients_that_left_and_keeps_what_it_knows():
    s = Oort(f1=0.5, exploration=0.0, cutoff=1.0)
    s.observe_train(1, {"c0": _stats(9.0), "c1": _stats(1.0)}, {"c0": 1, "c1": 1})
    chosen = s.select_train(2, _clients([1] * 5)[1:], np.random.default_rng(0))  # c0 has left
    assert chosen[0] == "c1" and len(chosen) == 2 and chosen[1] in {"c2", "c3", "c4"}
    assert s.select_train(3, _clients([1, 1]), np.random.default_rng(0)) == ["c0"]  # back, and still the best
    s.observe_train(2, {"c5": _stats(math.nan)}, {"c5": 4})  # nothing usable: stays unexplored
    assert "c5" not in s.utilities


def test_oort_state_round_trips_through_a_weights_only_checkpoint(tmp_path):
    s = Oort(f1=1.0, exploration=0.3)
    s.observe_train(3, {"a": _stats(2.0, 5.0), "b": _stats(1.0)}, {"a": 7, "b": 2})
    torch.save({"strategy": s.state_dict()}, tmp_path / "s.pt")
    back = Oort(f1=1.0, exploration=0.3)
    back.load_state_dict(torch.load(tmp_path / "s.pt", weights_only=True)["strategy"])
    assert back.utilities == s.utilities and back.last_round == {"a": 3, "b": 3}
    clients = [ClientInfo(cid, 1) for cid in ("a", "b", "c")]
    chosen = back.select_train(4, clients, round_rng(0, 4, "train"))
    assert chosen == s.select_train(4, clients, round_rng(0, 4, "train")) and chosen[2] == "c"
    with pytest.raises(ValueError, match="same clients"):
        back.load_state_dict({"utilities": {"a": 1.0}, "last_round": {}})


def test_oort_validates_and_builds_by_name():
    for bad in ({"exploration": 1.5}, {"exploration_decay": 0.0}, {"exploration_min": 0.5}, {"cutoff": 0.0},
                {"staleness_weight": -1.0}):
        with pytest.raises(ValueError):
            Oort(**bad)
    assert isinstance(build_strategy("oort", {"f1": 0.2, "cutoff": 1.0}), Oort)


def test_observe_train_hands_losses_to_observe_by_default():
    s = build_strategy("loss_softmax", {"f1": 0.5})
    s.observe_train(1, {"c0": _stats(3.0), "c1": _stats(1.0)}, {"c0": 1, "c1": 1})
    assert s.state_dict() == {"losses": {"c0": 3.0, "c1": 1.0}}


# --- short runs on a small HiVT --------------------------------------------------------------


@pytest.fixture(scope="module")
def fleet():
    clients = [synthetic_scenes(3 + i, seed=200 + i, agents=(3, 6), lane_vectors=(10, 30)) for i in range(6)]
    return [InMemoryClient(f"c{i}", s) for i, s in enumerate(clients)], synthetic_scenes(3, seed=998)


RUN = FederatedConfig(rounds=2, f1=0.34, f2=0.67, epochs=1, batch_size=4, eval_every=2, progress=False, seed=5)


def test_epistemic_run_trains_the_most_uncertain_candidates(fleet, tmp_path):
    cfg = RUN.with_(strategy="epistemic", strategy_params={"mc_passes": 3})
    run_federated(cfg, fleet[0], fleet[1], tmp_path / "run", partial(HiVT, HiVTConfig(**SMALL, dropout=0.1)))
    r2 = read_rounds(tmp_path / "run").iloc[2]
    values = dict(zip(r2["candidates"], r2["candidate_values"]))
    assert len(values) == 4 and min(values.values()) > 0.0 and not r2["failures"]
    assert r2["selected"] == sorted(values, key=values.get, reverse=True)[:2]


def test_oort_run_exploits_the_first_round_and_checkpoints_its_state(fleet, tmp_path):
    strategy = Oort(f1=0.34, exploration=0.5, cutoff=1.0)
    after_round_1 = {}

    def record(rec):
        if rec.round == 1:
            after_round_1.update(strategy.state_dict())

    cfg = RUN.with_(strategy="oort")
    run_federated(cfg, fleet[0], fleet[1], tmp_path / "run", partial(HiVT, HiVTConfig(**SMALL)), strategy=strategy,
                  callbacks=[record])
    rounds = read_rounds(tmp_path / "run")
    first, second = list(rounds.iloc[1]["selected"]), list(rounds.iloc[2]["selected"])
    utilities = after_round_1["utilities"]
    assert set(utilities) == set(first) and all(u > 0 for u in utilities.values())
    assert second[0] == max(first, key=utilities.get) and second[1] not in first
    state = torch.load(tmp_path / "run" / "checkpoints" / "last.pt", weights_only=True)["strategy"]
    assert state["last_round"] == {first[0]: 1, first[1]: 1, **dict.fromkeys(second, 2)}
    assert all(type(u) is float for u in state["utilities"].values())
