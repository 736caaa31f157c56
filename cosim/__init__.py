"""SUMO co-simulation: ego fleets that record nearby tracks into per-vehicle datasets."""

from .dataset import LocalDataset, open_recording
from .extract import SceneExtractor, Window, choose_target, window_to_scene, windows_to_scenes
from .fleet import Fleet
from .lanes import LaneMap
from .schema import CosimError, EgoStatus, FleetConfig, FleetUpdate, ObjectType, TargetConfig

__all__ = [
    "CosimError", "EgoStatus", "Fleet", "FleetConfig", "FleetUpdate", "LaneMap", "LocalDataset", "ObjectType",
    "SceneExtractor", "TargetConfig", "Window", "choose_target", "open_recording", "window_to_scene",
    "windows_to_scenes",
]
