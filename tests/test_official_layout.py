"""The official HiVT's TemporalData fields in, the official y_hat/pi layout out."""

from __future__ import annotations

import pytest
import torch
from fltp.model import HISTORY_STEPS, SceneError, collate, synthetic_scenes
from fltp.model.hivt import HiVT, HiVTConfig
from fltp.model.official import scene_from_temporal_data, to_official_outputs


def _temporal_data(scene) -> dict:
    """The fields HiVT's preprocessing stores, with its types (uint8 flags, origin [1, 2]),
    and no lane_positions."""
    lane, agent = scene.lane_actor_index
    return {
        "positions": scene.positions.clone(), "padding_mask": scene.padding_mask.clone(),
        "bos_mask": scene.bos_mask.clone(), "rotate_angles": scene.rotate_angles.clone(),
        "lane_vectors": scene.lane_vectors.clone(),
        "is_intersections": scene.is_intersections.to(torch.uint8),
        "turn_directions": scene.turn_directions.to(torch.uint8),
        "traffic_controls": scene.traffic_controls.to(torch.uint8),
        "lane_actor_index": scene.lane_actor_index.clone(),
        "lane_actor_vectors": scene.lane_positions[lane] - scene.positions[agent, HISTORY_STEPS - 1],
        "agent_index": torch.tensor(scene.agent_index), "av_index": scene.av_index,
        "origin": scene.origin.reshape(1, 2), "theta": torch.tensor(scene.theta), "seq_id": 42, "city": "PIT",
    }


def test_official_fields_give_the_same_predictions():
    scenes = synthetic_scenes(3, seed=4)
    converted = [scene_from_temporal_data(_temporal_data(s)) for s in scenes]
    assert converted[0].scene_id == "42" and converted[0].source == "PIT"
    assert converted[0].turn_directions.dtype == torch.int64 and converted[0].origin.shape == (2,)
    torch.manual_seed(0)
    model = HiVT(HiVTConfig.preset("hivt64")).eval()
    with torch.no_grad():
        ref, got = model(collate(scenes)), model(collate(converted))
    assert torch.allclose(ref.loc, got.loc, atol=1e-5) and torch.allclose(ref.pi, got.pi, atol=1e-5)
    y_hat, pi = to_official_outputs(got)
    assert y_hat.shape == (6, got.loc.shape[1], 30, 4) and torch.equal(y_hat[..., 2:], got.scale) and pi is got.pi


def test_missing_or_inconsistent_fields_are_named():
    data = _temporal_data(synthetic_scenes(1, seed=1)[0])
    with pytest.raises(SceneError, match="field 'lane_actor_vectors' is missing"):
        scene_from_temporal_data({k: v for k, v in data.items() if k != "lane_actor_vectors"})
    bad = dict(data)
    lane = data["lane_actor_index"][0]
    first = int(lane[0])
    twice = (lane == first).nonzero().flatten()
    if len(twice) < 2:
        pytest.skip("the generated scene has no lane with two edges")
    bad["lane_actor_vectors"] = data["lane_actor_vectors"].clone()
    bad["lane_actor_vectors"][twice[1]] += 5.0
    with pytest.raises(SceneError, match="disagree about where a lane starts"):
        scene_from_temporal_data(bad)
