"""The official HiVT's data and output layouts, for users who bring its preprocessed scenes.

:func:`scene_from_temporal_data` turns one official ``TemporalData`` (or any object or
mapping with its fields) into a :class:`~fltp.model.Scene`: the uint8 lane flags become
bool/int64, ``origin`` [1, 2] becomes [2], and ``lane_positions`` — which the official
data does not store — is rebuilt from ``lane_actor_vectors`` (the lane's start minus the
actor's position at step 19), which is all HiVT ever uses of it. A lane no edge touches
has no recoverable start; it gets (0, 0) and, having no edges, never enters the model.
``x``, ``y`` and ``edge_index`` are derived again from the positions and masks, as HiVT
does. For a ``Batch``, convert ``batch.to_data_list()`` one by one.

:func:`to_official_outputs` gives a :class:`~fltp.model.Prediction` back as the official
``y_hat`` [F, N, 30, 4] (locations then scales) and ``pi`` [N, F].
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import torch
from torch import Tensor

from .outputs import Prediction
from .scene import HISTORY_STEPS, Scene, SceneError

#: the fields a TemporalData must have for a Scene
REQUIRED = ("positions", "padding_mask", "bos_mask", "rotate_angles", "lane_vectors", "is_intersections",
            "turn_directions", "traffic_controls", "lane_actor_index", "lane_actor_vectors", "agent_index", "av_index")
#: how far two edges' reconstructions of one lane's start may disagree (m): float rounding
LANE_START_TOLERANCE = 1e-3


def _get(data: Any, name: str, default: Any = None) -> Any:
    if isinstance(data, Mapping):
        return data.get(name, default)
    return getattr(data, name, default)  # a torch_geometric Data serves its fields as attributes


def _tensor(data: Any, name: str, where: str) -> Tensor:
    value = _get(data, name)
    if value is None:
        raise SceneError(f"{where}: field {name!r} is missing; a TemporalData from HiVT's preprocessing has it")
    return torch.as_tensor(value)


def _int(value: Any) -> int:
    return int(value.item() if isinstance(value, Tensor) else value)


def lane_starts(lane_actor_index: Tensor, lane_actor_vectors: Tensor, positions: Tensor, num_lanes: int,
                where: str = "scene") -> Tensor:
    """[L, 2] each lane's start from its lane-actor edges (zeros for lanes without edges)."""
    lane, actor = lane_actor_index[0].long(), lane_actor_index[1].long()
    starts = lane_actor_vectors.float() + positions[actor, HISTORY_STEPS - 1].float()
    out = torch.zeros(num_lanes, 2)
    out.index_copy_(0, lane.flip(0), starts.flip(0))  # any one edge per lane (the first, as it happens)
    if lane.numel() and float((out[lane] - starts).abs().max()) > LANE_START_TOLERANCE:
        raise SceneError(f"{where}: fields 'lane_actor_vectors' and 'positions' disagree about where a lane starts; "
                         "they must come from one preprocessing run")
    return out


def scene_from_temporal_data(data: Any, scene_id: str | None = None, source: str | None = None) -> Scene:
    """One official ``TemporalData`` as a Scene (``scene_id``/``source`` default to its
    ``seq_id`` and ``city``)."""
    sid = str(scene_id if scene_id is not None else _get(data, "seq_id", "official"))
    where = f"TemporalData {sid!r}"
    for name in REQUIRED:
        if _get(data, name) is None:
            raise SceneError(f"{where}: field {name!r} is missing; a TemporalData from HiVT's preprocessing has it")
    positions = _tensor(data, "positions", where).float()
    lane_vectors = _tensor(data, "lane_vectors", where).float()
    lai = _tensor(data, "lane_actor_index", where).long()
    origin = _get(data, "origin")
    theta = _get(data, "theta", 0.0)
    return Scene(
        scene_id=sid,
        source=str(source if source is not None else _get(data, "city", "official")),
        positions=positions,
        padding_mask=_tensor(data, "padding_mask", where).bool(),
        bos_mask=_tensor(data, "bos_mask", where).bool(),
        rotate_angles=_tensor(data, "rotate_angles", where).float(),
        agent_index=_int(_get(data, "agent_index")),
        av_index=_int(_get(data, "av_index")),
        lane_positions=lane_starts(lai, _tensor(data, "lane_actor_vectors", where), positions, lane_vectors.shape[0], where),
        lane_vectors=lane_vectors,
        is_intersections=_tensor(data, "is_intersections", where).bool(),
        turn_directions=_tensor(data, "turn_directions", where).long(),
        traffic_controls=_tensor(data, "traffic_controls", where).bool(),
        lane_actor_index=lai,
        origin=torch.zeros(2) if origin is None else torch.as_tensor(origin).float().reshape(2),
        theta=float(theta.item() if isinstance(theta, Tensor) else theta),
    )


def to_official_outputs(pred: Prediction) -> tuple[Tensor, Tensor]:
    """``(y_hat, pi)`` in the official layout: y_hat [F, N, 30, 4] = locations then scales."""
    return torch.cat((pred.loc, pred.scale), dim=-1), pred.pi
