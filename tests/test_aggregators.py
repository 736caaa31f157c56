"""Aggregation beside selection: the robust rules and the server optimisers against hand
computations and against Flower's own strategies fed the same updates; FedProx's proximal
term; the optimiser's state across a kill and resume; the refusals."""

from collections import OrderedDict

import numpy as np
import pytest
import torch
from fltp.fl import FederatedConfig, InMemoryClient, run_federated
from fltp.fl.engine.aggregation import WeightedMean, learned_names
from fltp.fl.engine.aggregators import Krum, Median, TrimmedMean, build_aggregator, check_round_size
from fltp.fl.engine.local_update import local_update, proximal_term
from fltp.fl.engine.runtimes.flower.wire import task_config, train_task_from
from fltp.fl.engine.server import initial_model
from fltp.fl.engine.server_optimizers import ServerOptimizer
from fltp.fl.engine.testing import tiny_model
from fltp.fl.engine.update_steps import RoundInfo


def _updates(n: int, seed: int = 0) -> list[tuple[OrderedDict, float]]:
    gen = torch.Generator().manual_seed(seed)
    return [(OrderedDict(a=torch.randn(3, 2, generator=gen), b=torch.randn(4, generator=gen),
                         steps=torch.tensor([i], dtype=torch.int64)), float(i + 2)) for i in range(n)]


def _combined(aggregator, updates):
    for weights, k in updates:
        aggregator.add(weights, k)
    return aggregator.result()


def test_median_and_trimmed_mean_by_hand():
    values = [1.0, 9.0, 3.0, 100.0, 2.0]
    updates = [(OrderedDict(x=torch.tensor([v, -v])), 1.0) for v in values]
    assert _combined(Median(), updates)["x"].tolist() == [3.0, -3.0]
    assert _combined(Median(), updates[:4])["x"].tolist() == [6.0, -6.0]  # even count: the middle two's mean
    # trim 0.2 of 5 cuts one value from each end: mean of 2, 3, 9
    assert _combined(TrimmedMean(0.2), updates)["x"].tolist() == pytest.approx([14 / 3, -14 / 3])
    assert _combined(TrimmedMean(0.0), updates)["x"].tolist() == pytest.approx([23.0, -23.0])


def test_integer_tensors_come_from_the_first_reply_or_krums_choice():
    updates = _updates(5)
    for aggregator in (Median(), TrimmedMean(0.2)):
        assert _combined(aggregator, updates)["steps"].tolist() == [0]
    chosen = _combined(Krum(f=1), updates)
    assert torch.equal(chosen["a"], updates[int(chosen["steps"])][0]["a"])


def test_krum_leaves_out_a_planted_outlier_that_pulls_the_mean():
    honest = [(OrderedDict(x=torch.full((4,), 1.0 + 0.01 * i)), 10.0) for i in range(5)]
    hostile = (OrderedDict(x=torch.full((4,), -50.0)), 10.0)
    updates = [*honest[:2], hostile, *honest[2:]]
    mean = _combined(WeightedMean(), updates)["x"]
    assert float(mean[0]) < -7  # the plain mean is dragged by the one hostile update
    chosen = _combined(Krum(f=1), updates)["x"]
    assert 1.0 <= float(chosen[0]) <= 1.05
    kept = _combined(Krum(f=1, m=3), updates)["x"]
    assert 1.0 <= float(kept[0]) <= 1.05


# --- against Flower's own strategies ---------------------------------------------------

flwr = pytest.importorskip("flwr")


class _Proxy:
    cid = "x"


def _flower_results(updates):
    from flwr.common import Code, FitRes, Status, ndarrays_to_parameters

    return [(_Proxy(), FitRes(Status(Code.OK, ""), ndarrays_to_parameters([t.numpy() for t in w.values()]), int(k), {}))
            for w, k in updates]


def _flower_weights(parameters, like):
    from flwr.common import parameters_to_ndarrays

    return OrderedDict((n, torch.from_numpy(np.asarray(a))) for n, a in zip(like, parameters_to_ndarrays(parameters)))


def _float_updates(n, seed):
    return [(OrderedDict((k, v) for k, v in w.items() if v.is_floating_point()), k) for w, k in _updates(n, seed)]


@pytest.mark.parametrize("name, params, flower", [
    ("median", {}, lambda s: s.FedMedian()),
    ("trimmed_mean", {"trim": 0.2}, lambda s: s.FedTrimmedAvg(beta=0.2)),
    ("krum", {"f": 1}, lambda s: s.Krum(num_malicious_clients=1, num_clients_to_keep=0)),
    ("multi_krum", {"f": 1, "m": 3}, lambda s: s.Krum(num_malicious_clients=1, num_clients_to_keep=3)),
])
def test_robust_rules_give_flowers_weights(name, params, flower):
    import flwr.server.strategy as strategies

    updates = _float_updates(7, seed=3)
    ours = _combined(build_aggregator(name, params), updates)
    theirs, _ = flower(strategies).aggregate_fit(1, _flower_results(updates), [])
    for n, t in _flower_weights(theirs, ours).items():
        torch.testing.assert_close(ours[n].double(), t.double(), rtol=1e-6, atol=1e-7)


@pytest.mark.parametrize("name, params, flower", [
    ("sgd_momentum", {"lr": 0.7, "momentum": 0.5},
     lambda s, w0: s.FedAvgM(initial_parameters=w0, server_learning_rate=0.7, server_momentum=0.5)),
    ("adam", {"lr": 0.05, "beta1": 0.9, "beta2": 0.99, "tau": 1e-3},
     lambda s, w0: s.FedAdam(initial_parameters=w0, eta=0.05, beta_1=0.9, beta_2=0.99, tau=1e-3)),
    ("yogi", {"lr": 0.02, "beta1": 0.9, "beta2": 0.99, "tau": 1e-3},
     lambda s, w0: s.FedYogi(initial_parameters=w0, eta=0.02, beta_1=0.9, beta_2=0.99, tau=1e-3)),
    ("adagrad", {"lr": 0.1, "beta1": 0.0, "tau": 1e-3},
     lambda s, w0: s.FedAdagrad(initial_parameters=w0, eta=0.1, tau=1e-3)),
])
def test_server_optimizers_give_flowers_weights_round_after_round(name, params, flower):
    import flwr.server.strategy as strategies
    from flwr.common import ndarrays_to_parameters

    gen = torch.Generator().manual_seed(1)
    weights = OrderedDict(a=torch.randn(3, 2, generator=gen), b=torch.randn(4, generator=gen))
    theirs_strategy = flower(strategies, ndarrays_to_parameters([t.numpy() for t in weights.values()]))
    ours = ServerOptimizer(name, params)
    for round_num in (1, 2, 3):
        updates = [(OrderedDict((n, t + 0.1 * torch.randn(t.shape, generator=gen)) for n, t in weights.items()), k)
                   for _, k in _float_updates(4, seed=round_num)]
        mean = _combined(WeightedMean(), updates)
        ours.begin(RoundInfo(round_num, learned_names(weights)))
        weights, _ = ours.aggregate(weights, mean, [])
        theirs, _ = theirs_strategy.aggregate_fit(round_num, _flower_results(updates), [])
        for n, t in _flower_weights(theirs, weights).items():
            torch.testing.assert_close(weights[n].double(), t.double(), rtol=1e-6, atol=1e-7)


# --- FedProx ----------------------------------------------------------------------------


def test_the_proximal_term_is_mu_half_the_squared_distance():
    w = torch.tensor([1.0, 2.0], requires_grad=True)
    w0 = torch.tensor([0.0, 4.0])
    value = proximal_term([(w, w0)], mu=0.3)
    assert float(value.detach()) == pytest.approx(0.15 * (1 + 4))
    value.backward()
    assert w.grad.tolist() == pytest.approx([0.3 * 1.0, 0.3 * -2.0])  # mu (w - w0)


def test_a_strong_proximal_term_keeps_the_local_model_near_the_global_one(fleet):
    w0 = initial_model(tiny_model, 0).state_dict()
    names = learned_names(w0)
    cfg = FederatedConfig(epochs=2, batch_size=4, lr=1e-2)

    def moved(mu):
        trained = local_update(tiny_model(), w0, fleet[0][0], cfg.with_(proximal_mu=mu).local_update(), seed=0).weights
        return sum(float((trained[n] - w0[n]).pow(2).sum()) for n in names) ** 0.5

    assert moved(100.0) < 0.5 * moved(0.0)


def test_the_proximal_mu_travels_over_the_flower_wire():
    from fltp.fl.engine.messages import TrainTask

    task = TrainTask(3, "c1", 8, 11, FederatedConfig(proximal_mu=0.01).local_update(3), None)
    assert train_task_from(task_config(task)).update.proximal_mu == 0.01


# --- in a run ---------------------------------------------------------------------------


def _clients(fleet):
    return [InMemoryClient(f"c{i}", s) for i, s in enumerate(fleet[0])]


RUN = FederatedConfig(strategy="fltp", rounds=4, f1=0.5, epochs=1, batch_size=4, eval_every=0, progress=False, seed=2)


@pytest.mark.parametrize("fl", [{"server_optimizer": "adam", "server_optimizer_params": {"lr": 0.01}},
                                {"aggregation": "trimmed_mean", "server_optimizer": "sgd_momentum"},
                                {"aggregation": "median", "proximal_mu": 0.1}])
def test_a_killed_run_resumes_to_the_uninterrupted_weights(fleet, tmp_path, fl):
    cfg = RUN.with_(**fl)
    full = run_federated(cfg, _clients(fleet), None, tmp_path / "full", tiny_model)
    run_federated(cfg.with_(rounds=2), _clients(fleet), None, tmp_path / "cut", tiny_model)
    resumed = run_federated(cfg, _clients(fleet), None, tmp_path / "cut", tiny_model, resume=True)
    plain = run_federated(RUN, _clients(fleet), None, tmp_path / "plain", tiny_model)
    for name, t in full.weights.items():
        assert torch.equal(t, resumed.weights[name]), name
    assert any(not torch.equal(t, plain.weights[n]) for n, t in full.weights.items())


@pytest.mark.parametrize("fl, key", [
    ({"aggregation": "trimmed_mean", "aggregation_params": {"trim": 0.5}}, "trim"),
    ({"aggregation": "krum", "aggregation_params": {"k": 1}}, "'k'"),
    ({"aggregation": "medain"}, "did you mean 'median'"),
    ({"server_optimizer": "adam", "server_optimizer_params": {"beta1": 1.0}}, "beta1"),
    ({"server_optimizer": "adamw"}, "did you mean 'adam'"),
    ({"aggregation": "median", "privacy": {"clip": 0.1}}, "[fl.privacy]"),
    ({"aggregation": "median", "secagg": {"enabled": True}}, "[fl.secagg]"),
    ({"proximal_mu": -1.0}, "proximal_mu"),
    ({"byzantine": {"share": 1.0}}, "[fl.byzantine] share"),
    ({"byzantine": {"attack": "flip"}}, "did you mean 'sign_flip'"),
    ({"byzantine": {"share": 0.2}, "secagg": {"enabled": True}}, "[fl.byzantine]"),
])
def test_bad_aggregation_settings_are_refused_in_one_line(fl, key):
    with pytest.raises(ValueError, match=None) as info:
        FederatedConfig(**fl)
    assert key in str(info.value) and "\n" not in str(info.value)


def test_krum_refuses_a_round_too_small_for_its_f(fleet, tmp_path):
    assert "f = 2" in check_round_size("krum", {"f": 2}, 6)
    assert check_round_size("krum", {"f": 1}, 5) is None
    cfg = RUN.with_(aggregation="krum", aggregation_params={"f": 3})
    with pytest.raises(ValueError, match=r"\[fl.aggregation_params\] f = 3 is too large"):
        run_federated(cfg, _clients(fleet), None, tmp_path / "r", tiny_model)


# --- hostile clients ----------------------------------------------------------------------


def test_hostile_clients_are_drawn_once_from_the_seed():
    from fltp.fl.engine.faults import ByzantineConfig

    config = ByzantineConfig(share=0.3)
    ids = [f"c{i}" for i in range(200)]
    hostile = {c for c in ids if config.is_hostile(7, c)}
    assert hostile == {c for c in ids if config.is_hostile(7, c)}
    assert 40 <= len(hostile) <= 80 and hostile != {c for c in ids if config.is_hostile(8, c)}
    assert not any(ByzantineConfig().is_hostile(7, c) for c in ids)


@pytest.mark.parametrize("attack", ["sign_flip", "scale", "random"])
def test_an_attack_replaces_the_honest_update(attack):
    from fltp.fl.engine.faults import ByzantineConfig

    reference = OrderedDict(a=torch.zeros(5), steps=torch.tensor([3]))
    honest = OrderedDict(a=torch.tensor([1.0, 0.0, 0.0, 0.0, 0.0]), steps=torch.tensor([3]))
    sent = ByzantineConfig(share=0.5, attack=attack, scale=4.0).attack_weights(reference, honest, ["a"], 0, 1, "c1")
    assert float(sent["a"].norm()) == pytest.approx(4.0)
    assert torch.equal(sent["steps"], honest["steps"])
    if attack != "random":
        assert float(sent["a"][0]) == (-4.0 if attack == "sign_flip" else 4.0)


def test_hostile_clients_pull_the_mean_and_krum_leaves_them_out(fleet, tmp_path):
    clients = [InMemoryClient(f"c{i}", fleet[0][i % 6]) for i in range(12)]
    base = RUN.with_(rounds=2, f1=0.75)
    hostile = {"share": 0.2, "attack": "sign_flip", "scale": 20.0}
    clean = run_federated(base, clients, None, tmp_path / "clean", tiny_model)
    attacked = run_federated(base.with_(byzantine=hostile), clients, None, tmp_path / "mean", tiny_model)
    krum = run_federated(base.with_(byzantine=hostile, aggregation="multi_krum", aggregation_params={"f": 3, "m": 4}),
                         clients, None, tmp_path / "krum", tiny_model)
    names = learned_names(clean.weights)

    def distance(a, b):
        return sum(float((a[n] - b[n]).pow(2).sum()) for n in names) ** 0.5

    assert sum(r["byzantine_returned"] for r in attacked.history if r["round"] > 0) > 0
    assert distance(krum.weights, clean.weights) < 0.5 * distance(attacked.weights, clean.weights)
    assert sum(r["byzantine_returned"] for r in krum.history if r["round"] > 0) > 0  # trained, then left out by Krum
