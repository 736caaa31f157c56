"""The one scene representation that every producer (Argoverse, SUMO) emits and HiVT consumes.

A :class:`Scene` holds one driving scene in the frame HiVT works in: centred on the ego
("AV") at the last observed step and rotated by its heading. :func:`collate` packs scenes
of different sizes into a :class:`SceneBatch` (agents, lanes and edges concatenated, indices
offset) and :meth:`SceneBatch.split` takes it apart again.

Conventions follow HiVT's ``ArgoverseV1Dataset``:

* ``positions`` are absolute coordinates in the AV frame; a step an agent was not seen at
  holds zeros, except that future coordinates are kept where ``padding_mask`` was set only
  because the agent cannot be predicted (unseen at the current step, or < 2 observed steps).
* ``padding_mask`` is True where a step is missing (or, for the future, not to be predicted).
* ``bos_mask[:, t]`` is True where an agent's track (re)starts at observed step ``t``.
* ``rotate_angles`` is each agent's heading at the current step in the AV frame.
* ``lane_actor_index`` row 0 indexes lane vectors, row 1 agents.

A scene's step counts are its own: ``bos_mask`` holds its H observed steps and
``positions`` its T = H + F steps (20 + 30 for Argoverse v1.1 and SUMO, 50 + 60 for
Argoverse 2), so every consumer reads them from the scene or batch
(:attr:`Scene.historical_steps`, :attr:`SceneBatch.future_steps`) rather than assuming
the v1.1 constants below, which remain the defaults of the producers that have no others.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace
from typing import Any, Final, Mapping, Sequence

import numpy as np
import torch
from torch import Tensor

HISTORY_STEPS: Final = 20
FUTURE_STEPS: Final = 30
TOTAL_STEPS: Final = HISTORY_STEPS + FUTURE_STEPS
STEP_SECONDS: Final = 0.1
LOCAL_RADIUS: Final = 50.0

TURN_NONE: Final = 0
TURN_LEFT: Final = 1
TURN_RIGHT: Final = 2


class SceneError(ValueError):
    """A scene field has the wrong shape, dtype or content; the message names both."""


# name -> (dtype, shape with symbolic sizes); "N" agents, "T" steps, "H" observed steps,
# "L" lane vectors, "E" lane-agent edges.
_TENSOR_FIELDS: Final[dict[str, tuple[torch.dtype, tuple[int | str, ...]]]] = {
    "positions": (torch.float32, ("N", "T", 2)),
    "padding_mask": (torch.bool, ("N", "T")),
    "bos_mask": (torch.bool, ("N", "H")),
    "rotate_angles": (torch.float32, ("N",)),
    "lane_positions": (torch.float32, ("L", 2)),
    "lane_vectors": (torch.float32, ("L", 2)),
    "is_intersections": (torch.bool, ("L",)),
    "turn_directions": (torch.int64, ("L",)),
    "traffic_controls": (torch.bool, ("L",)),
    "lane_actor_index": (torch.int64, (2, "E")),
    "origin": (torch.float32, (2,)),
}

_AGENT_FIELDS: Final = ("positions", "padding_mask", "bos_mask", "rotate_angles")
_LANE_FIELDS: Final = (
    "lane_positions",
    "lane_vectors",
    "is_intersections",
    "turn_directions",
    "traffic_controls",
)


def _as_tensor(scene_id: str, name: str, value: Any) -> Tensor:
    if isinstance(value, np.ndarray):
        value = torch.from_numpy(value)
    if not isinstance(value, Tensor):
        raise SceneError(
            f"scene {scene_id!r}: field {name!r} must be a torch tensor or numpy array, "
            f"got {type(value).__name__}"
        )
    return value


class _Sizes:
    """The sizes a scene and a batch read off their tensors: agents, lane vectors, and the
    observed (H, from ``bos_mask``) and future (T - H) steps."""

    positions: Tensor
    bos_mask: Tensor
    lane_positions: Tensor

    @property
    def num_agents(self) -> int:
        return int(self.positions.shape[0])

    @property
    def num_lanes(self) -> int:
        return int(self.lane_positions.shape[0])

    @property
    def historical_steps(self) -> int:
        return int(self.bos_mask.shape[1])

    @property
    def future_steps(self) -> int:
        return int(self.positions.shape[1]) - self.historical_steps


@dataclass(frozen=True, eq=False)
class Scene(_Sizes):
    """One driving scene in HiVT's AV-centred frame. Validated on construction."""

    scene_id: str
    source: str  # city code (PIT, MIA) or SUMO scenario label
    positions: Tensor  # [N, T, 2] float32 (T = 50 for v1.1, 110 for AV2)
    padding_mask: Tensor  # [N, T] bool, True = missing
    bos_mask: Tensor  # [N, H] bool (H = 20 for v1.1, 50 for AV2)
    rotate_angles: Tensor  # [N] float32, heading at step H - 1 in the AV frame
    agent_index: int  # the target agent ("AGENT")
    av_index: int  # the ego ("AV")
    lane_positions: Tensor  # [L, 2] float32, start of each centerline segment
    lane_vectors: Tensor  # [L, 2] float32, segment end minus start
    is_intersections: Tensor  # [L] bool
    turn_directions: Tensor  # [L] int64: TURN_NONE, TURN_LEFT, TURN_RIGHT
    traffic_controls: Tensor  # [L] bool
    lane_actor_index: Tensor  # [2, E] int64: (lane row, agent row)
    origin: Tensor  # [2] float32, AV position at step H - 1 in world coordinates
    theta: float  # AV heading at step H - 1 in the world frame (rad)
    timestamp: float = 0.0  # when the scene was recorded (s): SUMO time, or the log's first stamp
    meta: Mapping[str, str] = field(default_factory=dict)  # e.g. {"ego": "veh12"}

    def __post_init__(self) -> None:
        sid = str(self.scene_id)
        if not isinstance(self.scene_id, str) or not self.scene_id:
            raise SceneError(f"scene {sid!r}: field 'scene_id' must be a non-empty string")
        if not isinstance(self.source, str) or not self.source:
            raise SceneError(f"scene {sid!r}: field 'source' must be a non-empty string")
        sizes: dict[str, int] = {}
        for name, (dtype, shape) in _TENSOR_FIELDS.items():
            value = _as_tensor(sid, name, getattr(self, name))
            object.__setattr__(self, name, value)
            if value.dtype != dtype:
                raise SceneError(f"scene {sid!r}: field {name!r} must have dtype {dtype}, got {value.dtype}")
            if value.dim() != len(shape):
                raise SceneError(
                    f"scene {sid!r}: field {name!r} must have shape {_fmt(shape)}, got {tuple(value.shape)}"
                )
            for axis, want in enumerate(shape):
                got = value.shape[axis]
                if isinstance(want, str):
                    want = sizes.setdefault(want, got)
                if got != want:
                    raise SceneError(
                        f"scene {sid!r}: field {name!r} must have shape {_fmt(shape)} "
                        f"({', '.join(f'{k}={v}' for k, v in sizes.items())}), got {tuple(value.shape)}"
                    )
            if value.is_floating_point() and not bool(torch.isfinite(value).all()):
                raise SceneError(f"scene {sid!r}: field {name!r} holds NaN or infinite values")
        n, num_lanes = sizes["N"], sizes["L"]
        if not 2 <= sizes["H"] < sizes["T"]:
            raise SceneError(
                f"scene {sid!r}: field 'bos_mask' holds {sizes['H']} observed steps; it needs at least 2 and "
                f"fewer than the {sizes['T']} steps of 'positions'"
            )
        if n < 1:
            raise SceneError(f"scene {sid!r}: field 'positions' must hold at least one agent")
        for name in ("agent_index", "av_index"):
            value = getattr(self, name)
            if isinstance(value, Tensor):
                value = int(value)
                object.__setattr__(self, name, value)
            if not isinstance(value, (int, np.integer)) or not 0 <= value < n:
                raise SceneError(f"scene {sid!r}: field {name!r} = {value!r} is not an agent row in [0, {n})")
            object.__setattr__(self, name, int(value))
        if not np.isfinite(float(self.theta)):
            raise SceneError(f"scene {sid!r}: field 'theta' is not finite")
        object.__setattr__(self, "theta", float(self.theta))
        object.__setattr__(self, "timestamp", float(self.timestamp))
        if self.turn_directions.numel() and not bool(
            ((self.turn_directions >= TURN_NONE) & (self.turn_directions <= TURN_RIGHT)).all()
        ):
            raise SceneError(f"scene {sid!r}: field 'turn_directions' must hold 0 (none), 1 (left) or 2 (right)")
        edges = self.lane_actor_index
        if edges.numel():
            if int(edges[0].min()) < 0 or int(edges[0].max()) >= num_lanes:
                raise SceneError(f"scene {sid!r}: field 'lane_actor_index' row 0 indexes lanes outside [0, {num_lanes})")
            if int(edges[1].min()) < 0 or int(edges[1].max()) >= n:
                raise SceneError(f"scene {sid!r}: field 'lane_actor_index' row 1 indexes agents outside [0, {n})")
        object.__setattr__(self, "meta", {str(k): str(v) for k, v in dict(self.meta).items()})

    def with_(self, **changes: Any) -> Scene:
        """A copy with some fields replaced (validated again)."""
        return replace(self, **changes)


def _fmt(shape: tuple[int | str, ...]) -> str:
    return "[" + ", ".join(str(s) for s in shape) + "]"


@dataclass(frozen=True, eq=False)
class SceneBatch(_Sizes):
    """Many scenes packed into one: agents, lanes and edges concatenated, indices offset.

    ``agent_ptr[s]:agent_ptr[s + 1]`` are scene ``s``'s agent rows (likewise ``lane_ptr``);
    ``agent_index``/``av_index`` and ``lane_actor_index`` are global rows.
    """

    positions: Tensor  # [N, T, 2]
    padding_mask: Tensor  # [N, T]
    bos_mask: Tensor  # [N, H]
    rotate_angles: Tensor  # [N]
    lane_positions: Tensor  # [L, 2]
    lane_vectors: Tensor  # [L, 2]
    is_intersections: Tensor  # [L]
    turn_directions: Tensor  # [L]
    traffic_controls: Tensor  # [L]
    lane_actor_index: Tensor  # [2, E] global rows
    agent_index: Tensor  # [S] global agent rows of the targets
    av_index: Tensor  # [S] global agent rows of the egos
    agent_batch: Tensor  # [N] scene of each agent
    lane_batch: Tensor  # [L] scene of each lane vector
    agent_ptr: Tensor  # [S + 1]
    lane_ptr: Tensor  # [S + 1]
    origin: Tensor  # [S, 2]
    theta: Tensor  # [S]
    timestamp: Tensor  # [S] float64
    scene_ids: tuple[str, ...]
    sources: tuple[str, ...]
    metas: tuple[Mapping[str, str], ...]

    @property
    def num_scenes(self) -> int:
        return len(self.scene_ids)

    @property
    def device(self) -> torch.device:
        return self.positions.device

    def to(self, device: torch.device | str) -> SceneBatch:
        """The same batch with every tensor on ``device``."""
        moved = {
            f.name: getattr(self, f.name).to(device) if isinstance(getattr(self, f.name), Tensor) else getattr(self, f.name)
            for f in fields(self)
        }
        return SceneBatch(**moved)

    def history_displacements(self) -> Tensor:
        """[N, H, 2] step-to-step motion over the observed steps, zero where either end is missing
        and at step 0 (HiVT's ``x`` input)."""
        h = self.historical_steps
        pos, pad = self.positions[:, :h], self.padding_mask[:, :h]
        disp = torch.zeros_like(pos)
        missing = (pad[:, :-1] | pad[:, 1:]).unsqueeze(-1)
        disp[:, 1:] = torch.where(missing, torch.zeros_like(pos[:, 1:]), pos[:, 1:] - pos[:, :-1])
        return disp

    def future_targets(self) -> Tensor:
        """[N, F, 2] future positions relative to the current one in the AV frame, zero where
        the step is padded or the current step is missing (HiVT's ``y`` before rotation)."""
        h = self.historical_steps
        current = self.positions[:, h - 1 : h]
        fut = self.positions[:, h:]
        missing = (self.padding_mask[:, h - 1 : h] | self.padding_mask[:, h:])
        return torch.where(missing.unsqueeze(-1), torch.zeros_like(fut), fut - current)

    def agent_rotations(self) -> Tensor:
        """[N, 2, 2] HiVT's per-agent ``rotate_mat``: ``v @ R`` turns an AV-frame vector into the
        agent's own frame (its heading along +x)."""
        cos, sin = torch.cos(self.rotate_angles), torch.sin(self.rotate_angles)
        return torch.stack([torch.stack([cos, -sin], -1), torch.stack([sin, cos], -1)], -2)

    def local_future_targets(self) -> Tensor:
        """[N, F, 2] :meth:`future_targets` in each agent's own frame: what HiVT regresses."""
        return torch.bmm(self.future_targets(), self.agent_rotations())

    def split(self) -> list[Scene]:
        """The scenes this batch was made of (on the CPU)."""
        b = self.to("cpu")
        scenes = []
        edges = b.lane_actor_index
        # collate lays each scene's edges out contiguously, in scene order
        edge_ptr = torch.zeros(b.num_scenes + 1, dtype=torch.int64)
        edge_ptr[1:] = torch.cumsum(torch.bincount(b.agent_batch[edges[1]], minlength=b.num_scenes), 0)
        for s in range(b.num_scenes):
            a0, a1 = int(b.agent_ptr[s]), int(b.agent_ptr[s + 1])
            l0, l1 = int(b.lane_ptr[s]), int(b.lane_ptr[s + 1])
            local_edges = edges[:, int(edge_ptr[s]) : int(edge_ptr[s + 1])] - torch.tensor([[l0], [a0]])
            scenes.append(
                Scene(
                    scene_id=b.scene_ids[s],
                    source=b.sources[s],
                    **{name: getattr(b, name)[a0:a1].clone() for name in _AGENT_FIELDS},
                    **{name: getattr(b, name)[l0:l1].clone() for name in _LANE_FIELDS},
                    agent_index=int(b.agent_index[s]) - a0,
                    av_index=int(b.av_index[s]) - a0,
                    lane_actor_index=local_edges.contiguous(),
                    origin=b.origin[s].clone(),
                    theta=float(b.theta[s]),
                    timestamp=float(b.timestamp[s]),
                    meta=dict(b.metas[s]),
                )
            )
        return scenes


def collate(scenes: Sequence[Scene]) -> SceneBatch:
    """Pack scenes of any sizes, but one step layout, into one :class:`SceneBatch`."""
    if not scenes:
        raise SceneError("collate: no scenes to batch")
    steps = (scenes[0].historical_steps, scenes[0].future_steps)
    for s in scenes:
        if (s.historical_steps, s.future_steps) != steps:
            raise SceneError(
                f"collate: scene {s.scene_id!r} has {s.historical_steps} observed + {s.future_steps} future steps, "
                f"scene {scenes[0].scene_id!r} {steps[0]} + {steps[1]}; batch scenes of one source"
            )
    n = torch.tensor([s.num_agents for s in scenes])
    num_lanes = torch.tensor([s.num_lanes for s in scenes])
    agent_ptr = torch.zeros(len(scenes) + 1, dtype=torch.int64)
    agent_ptr[1:] = torch.cumsum(n, 0)
    lane_ptr = torch.zeros(len(scenes) + 1, dtype=torch.int64)
    lane_ptr[1:] = torch.cumsum(num_lanes, 0)
    offsets = torch.stack([lane_ptr[:-1], agent_ptr[:-1]], dim=1)  # [S, 2]
    edges = torch.cat(
        [s.lane_actor_index + offsets[i].unsqueeze(1) for i, s in enumerate(scenes)], dim=1
    )
    return SceneBatch(
        **{name: torch.cat([getattr(s, name) for s in scenes]) for name in _AGENT_FIELDS + _LANE_FIELDS},
        lane_actor_index=edges,
        agent_index=torch.tensor([s.agent_index for s in scenes]) + agent_ptr[:-1],
        av_index=torch.tensor([s.av_index for s in scenes]) + agent_ptr[:-1],
        agent_batch=torch.repeat_interleave(torch.arange(len(scenes)), n),
        lane_batch=torch.repeat_interleave(torch.arange(len(scenes)), num_lanes),
        agent_ptr=agent_ptr,
        lane_ptr=lane_ptr,
        origin=torch.stack([s.origin for s in scenes]),
        theta=torch.tensor([s.theta for s in scenes], dtype=torch.float32),
        timestamp=torch.tensor([s.timestamp for s in scenes], dtype=torch.float64),
        scene_ids=tuple(s.scene_id for s in scenes),
        sources=tuple(s.source for s in scenes),
        metas=tuple(dict(s.meta) for s in scenes),
    )
