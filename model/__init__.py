"""HiVT, its losses and metrics, and the scene representation every data source emits."""

from .checkpoint import CheckpointError, import_hivt_checkpoint, load_model, save_model
from .constant_velocity import ConstantVelocity, constant_velocity_prediction
from .errors import FltpError, MissingExtraError, did_you_mean, require_extra
from .hivt import HiVT, HiVTConfig
from .lane_following import LaneFollowing, lane_following_prediction
from .losses import LossTerms, hivt_loss
from .metrics import ForecastMetrics, TargetMetrics, TargetValues, target_values
from .nearest_neighbour import NearestNeighbour
from .outputs import Prediction
from .preprocess import Lane, Lanes, scene_from_world
from .scene import (
    FUTURE_STEPS,
    HISTORY_STEPS,
    LOCAL_RADIUS,
    TOTAL_STEPS,
    TURN_LEFT,
    TURN_NONE,
    TURN_RIGHT,
    Scene,
    SceneBatch,
    SceneError,
    collate,
)
from .scene_io import (
    atomic_path,
    atomic_torch_save,
    atomic_write_bytes,
    atomic_write_text,
    load_batch,
    load_scenes,
    save_scenes,
    slug,
)
from .synthetic import synthetic_scene, synthetic_scenes

__all__ = [
    "FUTURE_STEPS", "HISTORY_STEPS", "LOCAL_RADIUS", "TOTAL_STEPS", "TURN_LEFT", "TURN_NONE", "TURN_RIGHT",
    "CheckpointError", "ConstantVelocity", "FltpError", "MissingExtraError", "HiVT", "HiVTConfig", "Lane", "LaneFollowing", "Lanes", "LossTerms", "NearestNeighbour", "Prediction", "Scene", "SceneBatch", "SceneError", "atomic_path", "atomic_torch_save", "atomic_write_bytes", "atomic_write_text", "collate",
    "did_you_mean", "load_batch", "load_scenes", "save_scenes", "require_extra", "slug", "scene_from_world", "synthetic_scene", "synthetic_scenes",
    "ForecastMetrics", "TargetMetrics", "TargetValues", "hivt_loss", "import_hivt_checkpoint", "load_model", "save_model",
    "constant_velocity_prediction", "lane_following_prediction", "target_values",
]
