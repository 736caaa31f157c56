"""HiVT (Hierarchical Vector Transformer) as a plain ``nn.Module`` over a :class:`SceneBatch`.

``HiVT(config)(batch)`` returns a :class:`Prediction` equal (in eval mode, to float rounding)
to what the official model returns as ``y_hat[..., :2]``, ``y_hat[..., 2:]`` and ``pi``, and
its ``state_dict`` has the official keys and shapes, so official checkpoints load unchanged
(see :mod:`fltp.model.checkpoint`). The input batch is never modified.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import asdict, dataclass, fields
from typing import Any, ClassVar

import torch
from torch import nn

from .decoder import MLPDecoder
from .global_interactor import GlobalInteractor
from .local_encoder import LocalEncoder, LocalInputs, scene_pairs
from .outputs import Prediction
from .scene import FUTURE_STEPS, HISTORY_STEPS, LOCAL_RADIUS, SceneBatch, SceneError


@dataclass(frozen=True)
class HiVTConfig:
    """HiVT's hyper-parameters, named as in the official ``hparams.yaml``."""

    embed_dim: int = 64
    num_heads: int = 8
    num_temporal_layers: int = 4
    num_global_layers: int = 3
    local_radius: float = LOCAL_RADIUS
    dropout: float = 0.1
    num_modes: int = 6
    future_steps: int = FUTURE_STEPS
    historical_steps: int = HISTORY_STEPS
    rotate: bool = True
    min_scale: float = 1e-3
    node_dim: int = 2
    edge_dim: int = 2

    PRESETS: ClassVar[Mapping[str, Mapping[str, Any]]] = {
        "hivt64": {"embed_dim": 64},
        "hivt128": {"embed_dim": 128},
        # Argoverse 2: 5 s observed, 6 s predicted at 10 Hz; the layers are HiVT64's
        "hivt64-av2": {"embed_dim": 64, "historical_steps": 50, "future_steps": 60},
        "hivt128-av2": {"embed_dim": 128, "historical_steps": 50, "future_steps": 60},
    }

    def __post_init__(self) -> None:
        for name in ("embed_dim", "num_heads", "num_modes", "future_steps", "historical_steps"):
            if int(getattr(self, name)) < 1:
                raise ValueError(f"HiVTConfig: field {name!r} must be >= 1, got {getattr(self, name)!r}")
        if self.embed_dim % self.num_heads:
            raise ValueError(
                f"HiVTConfig: field 'embed_dim' ({self.embed_dim}) must be a multiple of 'num_heads' ({self.num_heads})"
            )
        if self.historical_steps < 2:
            raise ValueError(f"HiVTConfig: field 'historical_steps' must be >= 2, got {self.historical_steps}")
        if self.node_dim != 2 or self.edge_dim != 2:
            raise ValueError("HiVTConfig: fields 'node_dim' and 'edge_dim' must be 2 (planar vectors)")
        if not 0.0 <= self.dropout < 1.0:
            raise ValueError(f"HiVTConfig: field 'dropout' must be in [0, 1), got {self.dropout!r}")

    @classmethod
    def preset(cls, name: str, **overrides: Any) -> HiVTConfig:
        """``"hivt64"`` or ``"hivt128"`` (the paper's models, 20 + 30 steps) or their 50 + 60 step
        Argoverse 2 versions ``"hivt64-av2"``, ``"hivt128-av2"``, with optional field overrides."""
        try:
            base = dict(cls.PRESETS[name.lower()])
        except KeyError:
            raise ValueError(f"HiVTConfig.preset: unknown preset {name!r}; choose from {sorted(cls.PRESETS)}") from None
        base.update(overrides)
        return cls(**base)

    @classmethod
    def from_dict(cls, values: Mapping[str, Any], strict: bool = True) -> HiVTConfig:
        """From a mapping of field names; unknown keys raise unless ``strict=False``."""
        names = {f.name for f in fields(cls)}
        unknown = sorted(set(values) - names)
        if unknown and strict:
            raise ValueError(f"HiVTConfig: unknown field(s) {unknown}; known: {sorted(names)}")
        kinds = {f.name: f.type for f in fields(cls)}
        out: dict[str, Any] = {}
        for k, v in values.items():
            if k not in names:
                continue
            kind = kinds[k]
            if kind in ("int", int):
                v = int(v)
            elif kind in ("float", float):
                v = float(v)
            elif kind in ("bool", bool):
                if isinstance(v, str):
                    v = v.strip().lower() in ("1", "true", "yes")
                v = bool(v)
            out[k] = v
        return cls(**out)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


class HiVT(nn.Module):
    """HiVT: local encoder, global interactor, MLP decoder.

    ``forward(batch)`` -> :class:`Prediction` with loc/scale [F, N, future_steps, 2] in each
    agent's own frame and pi [N, F] logits. The batch's step counts must be the config's.
    """

    #: the layer that outputs the predicted locations (metres); optimisers may give it its own rate
    REGRESSION_OUTPUT: ClassVar[str] = "decoder.loc.3"

    def __init__(self, config: HiVTConfig | None = None) -> None:
        super().__init__()
        self.config = config = config or HiVTConfig()
        self.local_encoder = LocalEncoder(
            historical_steps=config.historical_steps,
            node_dim=config.node_dim,
            edge_dim=config.edge_dim,
            embed_dim=config.embed_dim,
            num_heads=config.num_heads,
            dropout=config.dropout,
            num_temporal_layers=config.num_temporal_layers,
            local_radius=config.local_radius,
        )
        self.global_interactor = GlobalInteractor(
            historical_steps=config.historical_steps,
            embed_dim=config.embed_dim,
            edge_dim=config.edge_dim,
            num_modes=config.num_modes,
            num_heads=config.num_heads,
            num_layers=config.num_global_layers,
            dropout=config.dropout,
            rotate=config.rotate,
        )
        self.decoder = MLPDecoder(
            local_channels=config.embed_dim,
            global_channels=config.embed_dim,
            future_steps=config.future_steps,
            num_modes=config.num_modes,
            min_scale=config.min_scale,
        )

    @property
    def num_parameters(self) -> int:
        return sum(p.numel() for p in self.parameters())

    def forward(self, batch: SceneBatch) -> Prediction:
        cfg = self.config
        t = cfg.historical_steps
        if (batch.historical_steps, batch.future_steps) != (t, cfg.future_steps):
            raise SceneError(
                f"HiVT: the batch holds {batch.historical_steps} observed + {batch.future_steps} future steps, the model "
                f"{t} + {cfg.future_steps}; set [model] historical_steps/future_steps (or preset \"hivt64-av2\" for AV2)"
            )
        if cfg.rotate:
            cos, sin = torch.cos(batch.rotate_angles), torch.sin(batch.rotate_angles)
        else:
            cos = sin = None
        pair_src, pair_dst = scene_pairs(batch.agent_ptr.to(batch.device))
        lane, agent = batch.lane_actor_index[0], batch.lane_actor_index[1]
        inputs = LocalInputs(
            x=batch.history_displacements(),
            positions=batch.positions[:, :t],
            padding_mask=batch.padding_mask[:, :t],
            bos_mask=batch.bos_mask,
            cos=cos,
            sin=sin,
            pair_src=pair_src,
            pair_dst=pair_dst,
            lane_vectors=batch.lane_vectors,
            lane_categorical_index=torch.stack(
                (batch.is_intersections.long(), batch.turn_directions.long(), batch.traffic_controls.long())
            ),
            lane_edge_lane=lane,
            lane_edge_agent=agent,
            lane_edge_vectors=batch.lane_positions[lane] - batch.positions[agent, t - 1],
        )
        local_embed = self.local_encoder(inputs)  # [N, D]
        global_embed = self.global_interactor(
            local_embed,
            positions=batch.positions[:, t - 1],
            padding_mask=batch.padding_mask[:, t - 1],
            rotate_angles=batch.rotate_angles,
            cos=cos,
            sin=sin,
            pair_src=pair_src,
            pair_dst=pair_dst,
        )  # [F, N, D]
        loc, scale, pi = self.decoder(local_embed, global_embed)  # [F, N, Tf, 2] x2, [N, F]
        # fp32 out of any autocast region: losses, metrics and the AU are computed in fp32
        return Prediction(loc=loc.float(), scale=scale.float(), pi=pi.float())
