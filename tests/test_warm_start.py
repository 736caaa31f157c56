"""[fl] init: every run and baseline starts from the given weights; resume refuses a changed init."""

import pytest
import torch
from fltp.fl import (
    FederatedConfig,
    InMemoryClient,
    read_manifest,
    run_centralised,
    run_federated,
    run_local_only,
)
from fltp.fl.engine.checkpoint import RunDirError, checkpoint_path, load_checkpoint
from fltp.fl.engine.testing import TinyPredictor, tiny_model
from fltp.fl.engine.warm_start import load_init, weights_fingerprint

CFG = FederatedConfig(strategy="fltp", rounds=2, f1=0.5, epochs=1, batch_size=4, eval_every=1, progress=False, seed=3)


def _clients(fleet):
    return [InMemoryClient(f"c{i}", s) for i, s in enumerate(fleet[0])]


@pytest.fixture
def source(fleet, tmp_path):
    """A finished run whose final weights are the init of the others."""
    res = run_federated(CFG.with_(seed=99), _clients(fleet), fleet[1], tmp_path / "source", tiny_model)
    return tmp_path / "source", res.weights



def test_every_label_starts_from_the_same_weights(fleet, source, tmp_path):
    src, weights = source
    cfg = CFG.with_(init=str(src))
    fresh = tiny_model().state_dict()
    loaded, record = load_init(str(src), fresh)
    assert all(torch.equal(loaded[k], weights[k]) for k in weights)  # bit-identical to the source's final model
    assert record["fingerprint"] == weights_fingerprint(weights)
    runs = {
        "fltp": run_federated(cfg, _clients(fleet), fleet[1], tmp_path / "fltp", tiny_model),
        "alfltp": run_federated(cfg.with_(strategy="alfltp-au", f2=1.0), _clients(fleet), fleet[1], tmp_path / "al", tiny_model),
        "local": run_local_only(cfg, _clients(fleet)[0], fleet[1], tmp_path / "local", tiny_model),
        "central": run_centralised(cfg, _clients(fleet), fleet[1], tmp_path / "central", tiny_model),
    }
    scratch = run_federated(CFG, _clients(fleet), fleet[1], tmp_path / "scratch", tiny_model)
    round0 = {name: r.history[0]["val_min_fde"] for name, r in runs.items()}
    assert len(set(round0.values())) == 1  # the same w_0 scores the same on the same scenes
    assert scratch.history[0]["val_min_fde"] != round0["fltp"]
    for name, r in runs.items():
        m = read_manifest(r.run_dir)
        assert m["init"]["fingerprint"] == record["fingerprint"] and m["init"]["source"] == str(src.resolve()), name
    assert read_manifest(scratch.run_dir)["init"] is None


def test_a_model_file_and_a_checkpoint_file_load_as_the_run_does(fleet, source, tmp_path):
    src, weights = source
    ckpt = checkpoint_path(src)
    from_file, rec_file = load_init(str(ckpt), tiny_model().state_dict())
    from_dir, rec_dir = load_init(str(src), tiny_model().state_dict())
    assert rec_file["fingerprint"] == rec_dir["fingerprint"]
    assert all(torch.equal(from_file[k], from_dir[k]) for k in from_dir)


def test_init_that_does_not_fit_the_model_is_refused_with_the_file(source):
    src, _ = source
    with pytest.raises(RunDirError, match=r"init = .*source.*do not fit"):
        load_init(str(src), TinyPredictor(hidden=16).state_dict())
    with pytest.raises(FileNotFoundError, match="no such run directory or checkpoint"):
        load_init(str(src / "nope"), tiny_model().state_dict())


def test_resume_refuses_a_changed_init(fleet, source, tmp_path):
    src, weights = source
    cfg = CFG.with_(init=str(src), rounds=1)
    run_federated(cfg, _clients(fleet), fleet[1], tmp_path / "run", tiny_model)
    # the same path now holds other weights
    state = load_checkpoint(checkpoint_path(src))
    state["weights"] = {k: v + 1.0 if v.is_floating_point() else v for k, v in state["weights"].items()}
    from fltp.fl.engine.checkpoint import save_checkpoint

    save_checkpoint(checkpoint_path(src), state)
    with pytest.raises(RunDirError, match="cannot resume: the run started from"):
        run_federated(cfg.with_(rounds=2), _clients(fleet), fleet[1], tmp_path / "run", tiny_model, resume=True)
    # another path is a config change, refused as such
    with pytest.raises(ValueError, match="init"):
        run_federated(cfg.with_(init=str(tmp_path / "fltp"), rounds=2), _clients(fleet), fleet[1], tmp_path / "run",
                      tiny_model, resume=True)


def test_resume_with_the_same_init_continues(fleet, source, tmp_path):
    src, _ = source
    cfg = CFG.with_(init=str(src))
    whole = run_federated(cfg, _clients(fleet), fleet[1], tmp_path / "whole", tiny_model)
    run_federated(cfg.with_(rounds=1), _clients(fleet), fleet[1], tmp_path / "part", tiny_model)
    resumed = run_federated(cfg, _clients(fleet), fleet[1], tmp_path / "part", tiny_model, resume=True)
    assert all(torch.equal(whole.weights[k], resumed.weights[k]) for k in whole.weights)
