"""Evaluate a trained model (a run's final global model, or a model checkpoint) on scenes."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Sequence

from fltp.model import Scene, collate, load_scenes, slug, synthetic_scenes
from fltp.model.hivt import HiVT

from ..engine.aggregation import check_update
from ..engine.checkpoint import RunDirError, checkpoint_path, load_checkpoint
from ..engine.local_update import evaluate


def load_scenes_from(spec: str) -> list[Scene]:
    """Scenes from ``synthetic:N``, a shard file, a folder of shards, or a SUMO recording."""
    if spec.startswith("synthetic:"):
        return synthetic_scenes(int(spec.split(":", 1)[1]), seed=99)
    path = Path(spec)
    if path.is_file():
        return load_scenes(path)
    if not path.is_dir():
        raise FileNotFoundError(f"--data {spec}: no such file or folder (a recording, shard(s), or synthetic:N)")
    if (path / "fleet.json").exists() or any(path.glob("*/dataset.json")):
        from fltp.cosim.dataset import open_recording

        return [s for ds in open_recording(path).values() for s in ds.scenes()]
    shards = sorted(path.rglob("*.npz"))
    if not shards:
        raise FileNotFoundError(f"--data {spec}: the folder holds no scene shards (*.npz)")
    return [s for shard in shards for s in load_scenes(shard)]


def load_model(target: str | os.PathLike[str]) -> HiVT:
    """The final global model of a run directory, or a model saved with ``fltp.model.checkpoint``."""
    path = Path(target)
    if path.is_dir():
        from .experiment import load_config

        config = load_config(path / "config.toml")
        model = HiVT(config.hivt_config())
        ckpt = checkpoint_path(path)
        state = load_checkpoint(ckpt)
        reason = check_update(model.state_dict(), state["weights"])
        if reason is not None:
            raise RunDirError(f"{ckpt}: the weights do not fit the model of {path / 'config.toml'} ({reason}); "
                              "restore the run's files or retrain")
        model.load_state_dict(state["weights"])
        return model
    if not path.is_file():
        raise FileNotFoundError(f"{path}: neither a run directory nor a model checkpoint")
    from fltp.model.checkpoint import load_model as load_saved

    return load_saved(path)


def evaluate_target(
    target: str, data: str, device: str = "cpu", batch_size: int = 32, plots: int = 0, plot_dir: str | None = None,
    precision: str = "fp32",
) -> dict[str, float]:
    """Target-agent metrics of ``target``'s model on ``data``; optionally draw ``plots`` scenes."""
    model = load_model(target)
    scenes: Sequence[Scene] = load_scenes_from(data)
    if not scenes:
        raise ValueError(f"--data {data}: no scenes")
    metrics = evaluate(model, None, scenes, batch_size=batch_size, device=device, precision=precision)
    metrics["scenes"] = len(scenes)
    if plots:
        import torch
        from fltp.model.plots import plot_scene

        out = Path(plot_dir or (Path(target) if Path(target).is_dir() else Path(target).parent)) / "plots"
        out.mkdir(parents=True, exist_ok=True)
        batch = collate(list(scenes[:plots])).to(device)
        with torch.no_grad():
            pred = model.to(device).eval()(batch)
        for i in range(batch.num_scenes):
            plot_scene(batch, i, pred, out / f"scene_{i}_{slug(batch.scene_ids[i])}.png")
    return metrics
