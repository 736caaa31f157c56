"""Importing official HiVT checkpoints, and fltp's own model files."""

from __future__ import annotations

import argparse
import sys
import types
from pathlib import Path

import pytest
import torch
from fltp.model import collate, synthetic_scene
from fltp.model.checkpoint import CheckpointError, _read, import_hivt_checkpoint, load, save
from fltp.model.cli import register
from fltp.model.hivt import HiVT, HiVTConfig

SMALL = {"embed_dim": 16, "num_heads": 4, "num_temporal_layers": 1, "num_global_layers": 1}
# what the official train.py saves besides the model's own settings
TRAINING_HPARAMS = {
    "node_dim": 2, "edge_dim": 2, "parallel": False, "lr": 5e-4, "weight_decay": 1e-4, "T_max": 64,
    "root": "/data", "train_batch_size": 32, "val_batch_size": 32, "shuffle": True, "num_workers": 8,
    "pin_memory": True, "persistent_workers": True, "gpus": 1, "max_epochs": 64, "monitor": "val_minFDE",
    "save_top_k": 5, "historical_steps": 20, "future_steps": 30, "num_modes": 6, "rotate": True,
    "dropout": 0.1, "local_radius": 50,
}


@pytest.fixture
def lightning_ckpt(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> tuple[Path, HiVT]:
    """A checkpoint laid out as PyTorch Lightning writes one, its hyper-parameters in
    Lightning's ``AttributeDict``; that class is gone again when the file is read."""
    names = ["pytorch_lightning", "pytorch_lightning.utilities", "pytorch_lightning.utilities.parsing"]
    modules = {name: types.ModuleType(name) for name in names}

    class AttributeDict(dict):
        pass

    AttributeDict.__module__ = names[-1]
    AttributeDict.__qualname__ = "AttributeDict"
    modules[names[-1]].AttributeDict = AttributeDict  # type: ignore[attr-defined]
    for name, module in modules.items():
        monkeypatch.setitem(sys.modules, name, module)
    torch.manual_seed(0)
    model = HiVT(HiVTConfig(**SMALL))
    ckpt = {
        "epoch": 63,
        "global_step": 411903,
        "pytorch-lightning_version": "1.5.2",
        "state_dict": model.state_dict(),
        "callbacks": {"ModelCheckpoint": {"best_model_score": torch.tensor(0.97)}},
        "optimizer_states": [{"state": {}, "param_groups": [{"lr": 5e-4}]}],
        "lr_schedulers": [{"T_max": 64}],
        "hparams_name": "kwargs",
        "hyper_parameters": AttributeDict({**TRAINING_HPARAMS, **SMALL}),
    }
    path = tmp_path / "epoch=63-step=411903.ckpt"
    torch.save(ckpt, path)
    for name in names:
        monkeypatch.delitem(sys.modules, name)
    return path, model


def test_import_round_trip(lightning_ckpt: tuple[Path, HiVT], tmp_path: Path) -> None:
    path, original = lightning_ckpt
    model, config = import_hivt_checkpoint(path)
    assert config == HiVTConfig(**SMALL)
    assert not model.training
    batch = collate([synthetic_scene(3, agents=(3, 6), lane_vectors=(40, 80))])
    with torch.no_grad():
        want, got = original.eval()(batch), model(batch)
    assert torch.equal(want.loc, got.loc) and torch.equal(want.pi, got.pi)

    save(model, tmp_path / "m" / "hivt.pt")
    again = load(tmp_path / "m" / "hivt.pt")
    assert again.config == config
    for k, v in model.state_dict().items():
        assert torch.equal(v, again.state_dict()[k]), k


def _rewrite(path: Path, edit) -> Path:  # type: ignore[no-untyped-def]
    ckpt = _read(path, "cpu")
    edit(ckpt)
    out = path.with_name("edited.ckpt")
    torch.save(ckpt, out)
    return out


def test_missing_key_is_named(lightning_ckpt: tuple[Path, HiVT]) -> None:
    path, _ = lightning_ckpt
    bad = _rewrite(path, lambda c: c["state_dict"].pop("decoder.pi.0.weight"))
    with pytest.raises(CheckpointError, match=r"missing key\(s\): decoder\.pi\.0\.weight"):
        import_hivt_checkpoint(bad)


def test_unexpected_key_is_named(lightning_ckpt: tuple[Path, HiVT]) -> None:
    path, _ = lightning_ckpt
    bad = _rewrite(path, lambda c: c["state_dict"].__setitem__("decoder.extra.weight", torch.zeros(2)))
    with pytest.raises(CheckpointError, match=r"unexpected key\(s\): decoder\.extra\.weight"):
        import_hivt_checkpoint(bad)


def test_misshaped_key_is_named(lightning_ckpt: tuple[Path, HiVT]) -> None:
    path, _ = lightning_ckpt
    key = "local_encoder.aa_encoder.lin_q.weight"
    bad = _rewrite(path, lambda c: c["state_dict"].__setitem__(key, torch.zeros(16, 8)))
    with pytest.raises(CheckpointError, match=r"mis-shaped key\(s\): local_encoder\.aa_encoder\.lin_q\.weight \(checkpoint \(16, 8\), model \(16, 16\)\)"):
        import_hivt_checkpoint(bad)


def test_wrong_embed_dim_reports_shapes(lightning_ckpt: tuple[Path, HiVT]) -> None:
    path, _ = lightning_ckpt
    bad = _rewrite(path, lambda c: c["hyper_parameters"].__setitem__("embed_dim", 32))
    with pytest.raises(CheckpointError, match="mis-shaped key"):
        import_hivt_checkpoint(bad)


def test_not_a_checkpoint(tmp_path: Path) -> None:
    junk = tmp_path / "junk.ckpt"
    junk.write_bytes(b"not a checkpoint")
    with pytest.raises(CheckpointError, match="junk.ckpt"):
        import_hivt_checkpoint(junk)
    with pytest.raises(FileNotFoundError):
        import_hivt_checkpoint(tmp_path / "absent.ckpt")
    torch.save({"state_dict": {}}, tmp_path / "nohp.ckpt")
    with pytest.raises(CheckpointError, match="hyper_parameters"):
        import_hivt_checkpoint(tmp_path / "nohp.ckpt")


def test_load_rejects_official_format(lightning_ckpt: tuple[Path, HiVT]) -> None:
    path, _ = lightning_ckpt
    with pytest.raises(CheckpointError, match="import_hivt_checkpoint"):
        load(path)


def test_cli_import(lightning_ckpt: tuple[Path, HiVT], tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path, original = lightning_ckpt
    parser = argparse.ArgumentParser(prog="fltp")
    register(parser.add_subparsers(dest="command"))
    out = tmp_path / "converted.pt"
    args = parser.parse_args(["model", "import-hivt", str(path), str(out)])
    assert args.func(args) == 0
    assert "embed_dim=16" in capsys.readouterr().out
    model = load(out)
    assert torch.equal(model.state_dict()["decoder.pi.0.weight"], original.state_dict()["decoder.pi.0.weight"])


@pytest.mark.parametrize("device", ["cpu"] + (["cuda"] if torch.cuda.is_available() else []))
def test_load_on_device(lightning_ckpt: tuple[Path, HiVT], device: str) -> None:
    path, _ = lightning_ckpt
    model, _ = import_hivt_checkpoint(path, map_location=device)
    assert next(model.parameters()).device.type == device
