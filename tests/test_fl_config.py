import pytest
import torch
from fltp.fl.config import FederatedConfig, resolve_device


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
