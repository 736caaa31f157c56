import pytest
import torch
from fltp.fl.engine.config import FederatedConfig, resolve_device


def test_defaults_are_the_papers():
    c = FederatedConfig()
    assert (c.lr, c.weight_decay, c.batch_size, c.epochs, c.f1, c.rounds) == (5e-4, 1e-4, 32, 4, 0.1, 250)


def test_toml_table_maps_onto_the_config(tmp_path):
    path = tmp_path / "run.toml"
    path.write_text(
        '[fl]\nstrategy = "alfltp"\nrounds = 3\nf1 = 0.2\nf2 = 0.4\nbetas = [0.9, 0.99]\n'
        '[fl.strategy_params]\nmetric = "au"\nreading = "literal"\n'
    )
    c = FederatedConfig.from_toml(path)
    assert c.rounds == 3 and c.betas == (0.9, 0.99)
    s = c.build_strategy()
    assert (s.f1, s.f2, s.metric, s.reading) == (0.2, 0.4, "au", "literal")
    assert FederatedConfig.from_dict(c.to_dict()) == c


def test_unknown_keys_raise_with_the_nearest():
    with pytest.raises(ValueError, match="did you mean 'eval_every'"):
        FederatedConfig.from_dict({"eval_evry": 2})
    with pytest.raises(ValueError, match="did you mean 'metric'"):
        FederatedConfig.from_dict({"strategy": "alfltp", "strategy_params": {"metrc": "au"}})
    with pytest.raises(ValueError, match="did you mean 'batch_size'"):
        FederatedConfig().merged({"batchsize": 4})
    with pytest.raises(ValueError, match="unknown strategy"):
        FederatedConfig(strategy="fedprox")


def test_types_and_ranges_are_checked():
    with pytest.raises(ValueError, match="rounds"):
        FederatedConfig(rounds=0)
    with pytest.raises(ValueError, match="f1"):
        FederatedConfig(f1=1.5)
    with pytest.raises(ValueError, match="integer"):
        FederatedConfig(epochs=2.5)
    with pytest.raises(ValueError, match="progress"):
        FederatedConfig(progress="False")
    assert FederatedConfig(lr=1).lr == 1.0


def test_merged_overrides():
    c = FederatedConfig().merged({"rounds": 7, "strategy": "uniform"})
    assert c.rounds == 7 and c.build_strategy().name == "uniform"


def test_cuda_device_is_clear_about_its_absence():
    if torch.cuda.is_available():
        assert resolve_device("cuda").type == "cuda"
    else:
        with pytest.raises(RuntimeError, match="CUDA is not available"):
            resolve_device("cuda")
    assert resolve_device("cpu").type == "cpu"
    with pytest.raises(ValueError):
        resolve_device("tpu")


def test_secagg_settings_and_what_a_sum_only_round_refuses():
    from fltp.fl.engine.secagg import SecAggConfig, max_weight, quantisation_bound
    from fltp.fl.experiments.experiment import config_from_dict

    on = {"enabled": True}
    cfg = FederatedConfig(secagg={**on, "num_shares": 3, "reconstruction_threshold": 2})
    assert cfg.secagg == SecAggConfig(True, 3, 2) and FederatedConfig.from_dict(cfg.to_dict()) == cfg
    assert not FederatedConfig().secagg.enabled
    bad = [
        ({"secagg": {**on, "num_share": 3}}, r"unknown key 'num_share' in \[fl.secagg\]; did you mean 'num_shares'"),
        ({"secagg": {**on}, "compression": "int8"}, r"\[fl.secagg\] enabled needs \[fl\] compression = \"none\""),
        ({"secagg": {**on}, "privacy": {"clip": 0.1}}, r"\[fl.secagg\] enabled cannot run with \[fl.privacy\] clip"),
        ({"secagg": {"num_shares": 2}}, r"\[fl.secagg\] num_shares must be an integer > 2"),
        ({"secagg": {"num_shares": 1.5}}, r"\[fl.secagg\] num_shares must be"),
        ({"secagg": {"reconstruction_threshold": 0.0}}, r"\[fl.secagg\] reconstruction_threshold must be"),
        ({"secagg": {"num_shares": 3, "reconstruction_threshold": 3}}, r"reconstruction_threshold \(3\) must be below"),
        ({"secagg": {"clipping_range": 0}}, r"\[fl.secagg\] clipping_range must be a number > 0"),
        ({"secagg": {"quantization_range": 1000}}, r"\[fl.secagg\] quantization_range must be a power of two"),
        ({"secagg": {"quantization_range": 2**31}}, r"\[fl.secagg\] quantization_range must be a power of two"),
        ({"secagg": {"enabled": "yes"}}, r"\[fl.secagg\] enabled must be true or false"),
        ({"secagg": "on"}, r"\[fl\] secagg must be a table"),
    ]
    for fields, message in bad:
        with pytest.raises(ValueError, match=message):
            FederatedConfig(**fields)
    with pytest.raises(ValueError, match=r"\[fl.secagg\] enabled needs runtime = \"flower-simulation\""):
        config_from_dict({"fl": {"secagg": on}})
    assert config_from_dict({"runtime": "flower-simulation", "fl": {"secagg": on}}).fl.secagg.enabled
    with pytest.raises(ValueError, match=r"quantization_range = 4194304 is too large for 1024 clients.*at most 2097152"):
        SecAggConfig(True).check_clients(1024)
    SecAggConfig(True).check_clients(1023)
    assert [max_weight([k]) for k in (1, 2, 3, 4, 5, 1000)] == [1, 2, 4, 4, 8, 1024]
    assert quantisation_bound([3, 5], 8, 8.0, 2**22) == 2 * 16 / 2**22 / (8 / 8)
