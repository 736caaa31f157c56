"""Pictures of a recorded fleet: where each ego's scenes were recorded, and how each local
dataset grew over simulated time."""

from __future__ import annotations

import json
import os
from pathlib import Path

import matplotlib
import numpy as np
from fltp.model.plots import figure

from .dataset import open_recording


def _scene_points(recording: str | os.PathLike[str]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Ego -> (scene origins [K, 2] in world coordinates, recording times [K])."""
    out = {}
    for ego, ds in open_recording(recording).items():
        scenes = ds.scenes()
        if scenes:
            out[ego] = (np.stack([s.origin.numpy() for s in scenes]), np.array([s.timestamp for s in scenes]))
    return out


def _network(recording: Path):
    """The scenario's lane pieces, when the recording names a scenario that can be found."""
    try:
        info = json.loads((recording / "fleet.json").read_text())
        from ..scenarios.registry import load_scenario
        from .fleet import lane_map_for

        return lane_map_for(load_scenario(info["scenario"]))
    except Exception:  # the map is decoration: draw without it
        return None


def plot_fleet_map(recording: str | os.PathLike[str], path: str | os.PathLike[str]) -> Path:
    """Scene origins coloured by ego over the road network."""
    recording, path = Path(recording), Path(path)
    points = _scene_points(recording)
    fig, ax = figure(figsize=(7, 7))
    lane_map = _network(recording)
    if lane_map is not None and lane_map.num_pieces:
        for lane in lane_map.lanes(np.arange(lane_map.num_pieces)):
            ax.plot(lane.centerline[:, 0], lane.centerline[:, 1], color="#c8c8c8", lw=0.6, zorder=1)
    cmap = matplotlib.colormaps["tab20"]
    for i, (ego, (xy, _)) in enumerate(sorted(points.items())):
        ax.scatter(xy[:, 0], xy[:, 1], s=6, color=cmap(i % 20), label=ego if i < 20 else None, zorder=2)
    ax.set_aspect("equal")
    ax.set_title(f"where each ego recorded its scenes ({len(points)} egos)")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    if points:
        ax.legend(fontsize=6, markerscale=2, loc="upper right", ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    return path


def plot_growth(recording: str | os.PathLike[str], path: str | os.PathLike[str]) -> Path:
    """Each local dataset's size K_c against simulated time."""
    path = Path(path)
    points = _scene_points(recording)
    fig, ax = figure(figsize=(7, 4))
    for ego, (_, times) in sorted(points.items()):
        t = np.sort(times)
        ax.step(t, np.arange(1, len(t) + 1), where="post", lw=1, label=ego)
    ax.set_xlabel("simulated time (s)")
    ax.set_ylabel("scenes in the local dataset ($K_c$)")
    ax.set_title("local dataset growth per ego")
    if len(points) <= 20:
        ax.legend(fontsize=6, ncol=2)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    return path
