#!/usr/bin/env python3
"""Build the golden fixtures that pin fltp's HiVT to the official implementation.

Runs the official HiVT modules (ZikangZhou/HiVT: ``models/`` and ``utils.py``, with
torch_geometric) on generated scenes with seeded random weights, in eval mode, and saves the
weights, the scenes and the official outputs. ``tests/test_hivt.py`` loads fltp's model with
those weights and checks it reproduces the outputs; that test needs neither the official code
nor torch_geometric.

Run it in an environment that has torch and torch_geometric; fltp itself need not be
installed there (the checkout this script lives in is used)::

    python tools/make_hivt_golden.py --official-repo HIVT_CHECKOUT --out tests/data

Weights are drawn per parameter from a seeded normal (not HiVT's initialisation, whose zero
biases and unit norms would leave those paths untested) and rounded to float16, so the fixture
stays small while both models use exactly the same float32 values.
"""

from __future__ import annotations

import argparse
import importlib.util
import math
import sys
import types
import zlib
from pathlib import Path
from typing import Any

import torch

REPO = Path(__file__).resolve().parents[1]
FORMAT = "fltp-hivt-golden/1"


def _import_fltp_model() -> types.ModuleType:
    """``fltp.model``, from the installed package or else from this checkout."""
    try:
        from fltp import model

        return model
    except ImportError:
        pass
    pkg = types.ModuleType("fltp")
    pkg.__path__ = []  # a namespace holding only the model package
    sys.modules["fltp"] = pkg
    spec = importlib.util.spec_from_file_location(
        "fltp.model", REPO / "model" / "__init__.py", submodule_search_locations=[str(REPO / "model")]
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["fltp.model"] = module
    spec.loader.exec_module(module)
    return module


fm = _import_fltp_model()
from fltp.model.hivt import HiVT, HiVTConfig
from fltp.model.scene import HISTORY_STEPS, Scene, collate

# name -> (config overrides, scene seeds and generator options)
CASES: dict[str, dict[str, Any]] = {
    "small": {
        "config": {"embed_dim": 32, "num_heads": 8, "num_temporal_layers": 2, "num_global_layers": 2},
        "grads": True,
        "scenes": [(11, {}), (12, {"agents": (2, 2), "lane_vectors": (20, 40)}), (103, {"agents": (5, 20)})],
    },
    "norotate": {
        "config": {"embed_dim": 16, "num_heads": 4, "num_temporal_layers": 2, "num_global_layers": 1,
                   "num_modes": 3, "rotate": False},
        "scenes": [(115, {"agents": (3, 12), "lane_vectors": (80, 200)})],
    },
    "hivt64": {
        "config": {"embed_dim": 64},
        "scenes": [(31, {"agents": (5, 15), "lane_vectors": (100, 300)}), (132, {"agents": (5, 15)})],
    },
}


def load_official(repo: Path) -> dict[str, Any]:
    """The official modules, imported from a HiVT checkout (``models/``, ``utils.py``)."""
    sys.path.insert(0, str(repo))
    import models  # type: ignore[import-not-found]
    import utils  # type: ignore[import-not-found]
    from models import local_encoder  # type: ignore[import-not-found]

    # Newer torch passes ``is_causal`` to each layer of ``nn.TransformerEncoder``; the official
    # layer predates it. The mask itself is still passed, so ignoring the hint changes nothing.
    layer_cls = local_encoder.TemporalEncoderLayer
    original = layer_cls.forward
    if not getattr(original, "_fltp_accepts_is_causal", False):
        def forward(self, src, src_mask=None, src_key_padding_mask=None, is_causal=None):  # type: ignore[no-untyped-def]
            return original(self, src, src_mask, src_key_padding_mask)

        forward._fltp_accepts_is_causal = True  # type: ignore[attr-defined]
        layer_cls.forward = forward
    # Newer torch_geometric passes the store to ``Data.__inc__``; the official override takes
    # (key, value) only. Same offsets, new signature.
    data_cls = utils.TemporalData
    inc = data_cls.__inc__
    if not getattr(inc, "_fltp_accepts_store", False):
        def __inc__(self, key, value, *args, **kwargs):  # type: ignore[no-untyped-def]
            if key == "lane_actor_index":
                return inc(self, key, value)
            return super(data_cls, self).__inc__(key, value, *args, **kwargs)

        __inc__._fltp_accepts_store = True  # type: ignore[attr-defined]
        data_cls.__inc__ = __inc__
    return {"models": models, "utils": utils}


class OfficialHiVT(torch.nn.Module):
    """The official HiVT's three blocks and its ``forward``, without the Lightning wrapper."""

    def __init__(self, official: dict[str, Any], cfg: HiVTConfig) -> None:
        super().__init__()
        m = official["models"]
        self.rotate = cfg.rotate
        self.local_encoder = m.LocalEncoder(
            historical_steps=cfg.historical_steps, node_dim=cfg.node_dim, edge_dim=cfg.edge_dim,
            embed_dim=cfg.embed_dim, num_heads=cfg.num_heads, dropout=cfg.dropout,
            num_temporal_layers=cfg.num_temporal_layers, local_radius=cfg.local_radius, parallel=False,
        )
        self.global_interactor = m.GlobalInteractor(
            historical_steps=cfg.historical_steps, embed_dim=cfg.embed_dim, edge_dim=cfg.edge_dim,
            num_modes=cfg.num_modes, num_heads=cfg.num_heads, num_layers=cfg.num_global_layers,
            dropout=cfg.dropout, rotate=cfg.rotate,
        )
        self.decoder = m.MLPDecoder(
            local_channels=cfg.embed_dim, global_channels=cfg.embed_dim, future_steps=cfg.future_steps,
            num_modes=cfg.num_modes, uncertain=True, min_scale=cfg.min_scale,
        )

    def forward(self, data: Any) -> tuple[torch.Tensor, torch.Tensor]:
        if self.rotate:
            sin_vals, cos_vals = torch.sin(data["rotate_angles"]), torch.cos(data["rotate_angles"])
            rotate_mat = torch.empty(data.num_nodes, 2, 2)
            rotate_mat[:, 0, 0] = cos_vals
            rotate_mat[:, 0, 1] = -sin_vals
            rotate_mat[:, 1, 0] = sin_vals
            rotate_mat[:, 1, 1] = cos_vals
            data["rotate_mat"] = rotate_mat
        else:
            data = _WithoutRotation(data)
        local_embed = self.local_encoder(data=data)
        global_embed = self.global_interactor(data=data, local_embed=local_embed)
        return self.decoder(local_embed=local_embed, global_embed=global_embed)


class _WithoutRotation:
    """A data view whose ``rotate_mat`` is None: assigning None to a field of newer
    torch_geometric data deletes the field, which the official blocks then fail to read."""

    def __init__(self, data: Any) -> None:
        object.__setattr__(self, "_data", data)

    def __getitem__(self, key: str) -> Any:
        return None if key == "rotate_mat" else self._data[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self._data[key] = value

    def __getattr__(self, name: str) -> Any:
        return getattr(self._data, name)


def to_temporal_data(official: dict[str, Any], scene: Scene) -> Any:
    """A scene as the official dataset's ``TemporalData``, from the scene's fields."""
    n = scene.num_agents
    batch = collate([scene])
    rows = torch.arange(n)
    src = rows.repeat_interleave(n)
    dst = rows.repeat(n)
    keep = src != dst  # itertools.permutations order
    edge_index = torch.stack((src[keep], dst[keep]))
    lane, agent = scene.lane_actor_index
    return official["utils"].TemporalData(
        x=batch.history_displacements(),
        positions=scene.positions,
        edge_index=edge_index,
        y=None,
        num_nodes=n,
        padding_mask=scene.padding_mask,
        bos_mask=scene.bos_mask,
        rotate_angles=scene.rotate_angles,
        lane_vectors=scene.lane_vectors,
        is_intersections=scene.is_intersections.to(torch.uint8),
        turn_directions=scene.turn_directions.to(torch.uint8),
        traffic_controls=scene.traffic_controls.to(torch.uint8),
        lane_actor_index=scene.lane_actor_index,
        lane_actor_vectors=scene.lane_positions[lane] - scene.positions[agent, HISTORY_STEPS - 1],
        seq_id=0,
    )


def seeded_weights(shapes: dict[str, torch.Tensor], seed: int) -> dict[str, torch.Tensor]:
    """Per-parameter seeded normals, rounded to float16 and back: weights scaled by fan-in,
    biases around 0, norm scales around 1, learnt tokens around 0. Buffers are kept."""
    out = {}
    for key, ref in shapes.items():
        if key.endswith("attn_mask"):
            out[key] = ref.clone()
            continue
        gen = torch.Generator().manual_seed(seed * 1_000_003 + zlib.crc32(key.encode()))
        noise = torch.randn(ref.shape, generator=gen)
        if ref.dim() == 2:
            value = noise / math.sqrt(ref.shape[1])
        elif ref.dim() == 1 and key.endswith(".bias"):
            value = 0.1 * noise
        elif ref.dim() == 1:
            value = 1.0 + 0.2 * noise
        else:
            value = 0.5 * noise
        out[key] = value.to(torch.float16).to(torch.float32)
    return out


def scene_record(scene: Scene) -> dict[str, Any]:
    return {name: getattr(scene, name) for name in Scene.__dataclass_fields__}


def build_case(official: dict[str, Any], name: str, case: dict[str, Any], seed: int) -> dict[str, Any]:
    from torch_geometric.data import Batch  # type: ignore[import-not-found]

    cfg = HiVTConfig(**case["config"])
    scenes = [fm.synthetic_scene(s, **opts) for s, opts in case["scenes"]]
    ours = HiVT(cfg)
    weights = seeded_weights(ours.state_dict(), seed)
    ref = OfficialHiVT(official, cfg)
    ref.load_state_dict(weights, strict=True)
    ref.eval()
    data = Batch.from_data_list([to_temporal_data(official, s) for s in scenes])
    with torch.no_grad():
        y_hat, pi = ref(data)
    extra: dict[str, Any] = {}
    if case.get("grads"):
        # gradients of a fixed random linear function of the outputs, still in eval mode
        gen = torch.Generator().manual_seed(seed)
        coef = {k: torch.randn(v.shape, generator=gen) for k, v in
                (("loc", y_hat[..., :2]), ("scale", y_hat[..., 2:]), ("pi", pi))}
        data = Batch.from_data_list([to_temporal_data(official, s) for s in scenes])
        out, logits = ref(data)
        objective = ((out[..., :2] * coef["loc"]).sum() + (out[..., 2:] * coef["scale"]).sum()
                     + (logits * coef["pi"]).sum())
        objective.backward()
        extra = {"coef": coef, "grads": {k: p.grad.to(torch.float16) for k, p in ref.named_parameters()}}
    return {
        "format": FORMAT,
        "case": name,
        "config": cfg.to_dict(),
        "state_dict": {k: v.to(torch.float16) if k != "local_encoder.temporal_encoder.attn_mask" else v
                       for k, v in weights.items()},
        "scenes": [scene_record(s) for s in scenes],
        "loc": y_hat[..., :2].contiguous(),
        "scale": y_hat[..., 2:].contiguous(),
        "pi": pi.contiguous(),
        **extra,
        "versions": {"torch": torch.__version__, "torch_geometric": __import__("torch_geometric").__version__},
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--official-repo", type=Path, required=True, help="checkout of ZikangZhou/HiVT")
    parser.add_argument("--out", type=Path, default=REPO / "tests" / "data", help="folder for hivt_golden_*.pt")
    parser.add_argument("--cases", nargs="*", default=list(CASES), choices=list(CASES))
    parser.add_argument("--seed", type=int, default=7)
    args = parser.parse_args(argv)
    if not (args.official_repo / "models" / "local_encoder.py").is_file():
        parser.error(f"--official-repo {args.official_repo}: no models/local_encoder.py there")
    torch.set_num_threads(2)
    official = load_official(args.official_repo.resolve())
    args.out.mkdir(parents=True, exist_ok=True)
    for name in args.cases:
        record = build_case(official, name, CASES[name], args.seed)
        path = args.out / f"hivt_golden_{name}.pt"
        torch.save(record, path)
        agents = sum(int(s["positions"].shape[0]) for s in record["scenes"])
        print(f"{path}: {len(record['scenes'])} scenes, {agents} agents, {path.stat().st_size / 1e6:.2f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
