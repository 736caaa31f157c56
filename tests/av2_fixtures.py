"""Small Argoverse 2 motion-forecasting scenarios, generated in the exact released layout.

``ROOT/{train,val,test}/<id>/scenario_<id>.parquet`` holds one row per (track, timestep)
with AV2's sixteen columns and types, and ``log_map_archive_<id>.json`` the scenario's
lane segments (boundaries as lists of {x, y, z}, and the file's own centerline, which fltp
does not read), pedestrian crossings and drivable areas.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

STEPS = 110
HISTORY = 50
CITIES = ("austin", "dearborn", "miami", "palo-alto", "pittsburgh", "washington-dc")


@dataclass
class FixtureTrack:
    track_id: str
    xy: np.ndarray  # [T, 2] world positions at timesteps ``steps``
    steps: np.ndarray  # [T] int
    heading: np.ndarray | None = None  # [T]; default: the direction of motion
    object_type: str = "vehicle"
    category: int = 1  # 0 fragment, 1 unscored, 2 scored, 3 focal


@dataclass
class FixtureSegment:
    lane_id: int
    left: np.ndarray  # [P, 2] or [P, 3]
    right: np.ndarray  # [Q, 2] or [Q, 3]
    lane_type: str = "VEHICLE"
    is_intersection: bool = False
    successors: Sequence[int] = field(default_factory=tuple)
    predecessors: Sequence[int] = field(default_factory=tuple)
    left_neighbor_id: int | None = None
    right_neighbor_id: int | None = None


def _points(line: np.ndarray, height: float = 12.5) -> list[dict[str, float]]:
    line = np.asarray(line, dtype=np.float64)
    z = line[:, 2] if line.shape[1] > 2 else np.full(len(line), height)
    return [{"x": float(x), "y": float(y), "z": float(h)} for (x, y), h in zip(line[:, :2], z)]


def _straight_centerline(left: np.ndarray, right: np.ndarray) -> np.ndarray:
    """The released files' ``centerline`` field, which fltp ignores, at a realistic size: the
    line between the boundaries' end midpoints, with as many points as the longer boundary."""
    start = (np.asarray(left)[0, :2] + np.asarray(right)[0, :2]) / 2
    end = (np.asarray(left)[-1, :2] + np.asarray(right)[-1, :2]) / 2
    return np.round(np.linspace(start, end, max(len(left), len(right), 2)), 2)


def _drivable_areas(count: int = 4, points: int = 100) -> list[np.ndarray]:
    """Drivable-area polygons (not read by fltp) of a released map's size: ``count`` rings."""
    angle = np.linspace(0.0, 2 * np.pi, points, endpoint=False)
    return [np.round(np.stack([80.0 * k + 60.0 * np.cos(angle), 40.0 * np.sin(angle)], 1), 2) for k in range(count)]


def write_scenario(
    root: str | Path,
    split: str,
    scenario_id: str,
    tracks: Sequence[FixtureTrack],
    segments: Sequence[FixtureSegment],
    city: str = "pittsburgh",
    focal_track_id: str | None = None,
    num_timestamps: int | None = None,
    crossings: Sequence[tuple[np.ndarray, np.ndarray]] = (),
    drop_columns: Sequence[str] = (),
) -> Path:
    """Write one scenario folder; returns it. The focal track defaults to the category-3 one."""
    folder = Path(root) / split / scenario_id
    folder.mkdir(parents=True, exist_ok=True)
    focal = focal_track_id or next((t.track_id for t in tracks if t.category == 3), "none")
    total = num_timestamps or (HISTORY if split == "test" else STEPS)
    cols: dict[str, list] = {k: [] for k in ("observed", "track_id", "object_type", "object_category", "timestep",
                                             "position_x", "position_y", "heading", "velocity_x", "velocity_y")}
    for t in tracks:
        xy = np.asarray(t.xy, dtype=np.float64)
        vel = np.gradient(xy, axis=0) / 0.1 if len(xy) > 1 else np.zeros_like(xy)
        heading = t.heading if t.heading is not None else np.arctan2(vel[:, 1], vel[:, 0])
        for k, step in enumerate(np.asarray(t.steps).tolist()):
            cols["observed"].append(step < HISTORY)
            cols["track_id"].append(t.track_id)
            cols["object_type"].append(t.object_type)
            cols["object_category"].append(int(t.category))
            cols["timestep"].append(int(step))
            cols["position_x"].append(float(xy[k, 0]))
            cols["position_y"].append(float(xy[k, 1]))
            cols["heading"].append(float(heading[k]))
            cols["velocity_x"].append(float(vel[k, 0]))
            cols["velocity_y"].append(float(vel[k, 1]))
    rows = len(cols["track_id"])
    start = 315_967_000_000_000_000 + 1_000_000 * sum(map(ord, scenario_id))
    table = pa.table({
        "observed": pa.array(cols["observed"], pa.bool_()),
        "track_id": pa.array(cols["track_id"], pa.string()),
        "object_type": pa.array(cols["object_type"], pa.string()),
        "object_category": pa.array(cols["object_category"], pa.int64()),
        "timestep": pa.array(cols["timestep"], pa.int64()),
        "position_x": pa.array(cols["position_x"], pa.float64()),
        "position_y": pa.array(cols["position_y"], pa.float64()),
        "heading": pa.array(cols["heading"], pa.float64()),
        "velocity_x": pa.array(cols["velocity_x"], pa.float64()),
        "velocity_y": pa.array(cols["velocity_y"], pa.float64()),
        "scenario_id": pa.array([scenario_id] * rows, pa.string()),
        "start_timestamp": pa.array([start] * rows, pa.int64()),
        "end_timestamp": pa.array([start + (total - 1) * 100_000_000] * rows, pa.int64()),
        "num_timestamps": pa.array([total] * rows, pa.int64()),
        "focal_track_id": pa.array([focal] * rows, pa.string()),
        "city": pa.array([city] * rows, pa.string()),
    })
    table = table.drop_columns(list(drop_columns))
    pq.write_table(table, folder / f"scenario_{scenario_id}.parquet")
    doc = {
        "pedestrian_crossings": {
            str(9000 + k): {"id": 9000 + k, "edge1": _points(e1), "edge2": _points(e2)} for k, (e1, e2) in enumerate(crossings)
        },
        "lane_segments": {
            str(s.lane_id): {
                "id": s.lane_id, "is_intersection": bool(s.is_intersection), "lane_type": s.lane_type,
                "centerline": _points(_straight_centerline(s.left, s.right), height=0.0),
                "left_lane_boundary": _points(s.left), "left_lane_mark_type": "SOLID_WHITE",
                "right_lane_boundary": _points(s.right), "right_lane_mark_type": "DASHED_WHITE",
                "successors": list(s.successors), "predecessors": list(s.predecessors),
                "left_neighbor_id": s.left_neighbor_id, "right_neighbor_id": s.right_neighbor_id,
            }
            for s in segments
        },
        "drivable_areas": {str(k): {"id": k, "area_boundary": _points(area)} for k, area in enumerate(_drivable_areas(), 1)},
    }
    (folder / f"log_map_archive_{scenario_id}.json").write_text(json.dumps(doc))
    return folder


def straight_segment(lane_id: int, x0: float, y0: float, length: float, width: float = 3.6,
                     points: int = 5, **kw) -> FixtureSegment:
    """A lane along +x from (x0, y0): left boundary at y0 + width / 2, right at y0 - width / 2."""
    xs = np.linspace(x0, x0 + length, points)
    return FixtureSegment(lane_id, np.stack([xs, np.full(points, y0 + width / 2)], 1),
                          np.stack([xs, np.full(points, y0 - width / 2)], 1), **kw)


def random_scenario(
    rng: np.random.Generator, root: Path, split: str, scenario_id: str, city: str,
    num_tracks: int = 50, num_segments: int = 150,
) -> Path:
    """A realistic-size scenario: a grid of lane segments (some curved, some in intersections)
    and tracks driving along the x axis with noise, partly seen; the AV and the focal track
    are seen throughout."""
    segments = []
    per_row = max(1, int(np.sqrt(num_segments)))
    for k in range(num_segments):
        row, col = divmod(k, per_row)
        x0, y0 = -150.0 + 300.0 * col / per_row, -60.0 + 8.0 * row
        seg = straight_segment(1000 + k, x0, y0, 300.0 / per_row, points=int(rng.integers(3, 12)),
                               is_intersection=bool(rng.random() < 0.15), successors=(1001 + k,),
                               predecessors=(999 + k,), lane_type=("VEHICLE", "VEHICLE", "BUS", "BIKE")[k % 4])
        if rng.random() < 0.2:  # a left turn: bend the end of both boundaries upwards
            bend = np.linspace(0.0, 1.0, len(seg.left)) ** 2 * 20.0
            seg.left[:, 1] += bend
            seg.right[:, 1] += bend
        seg.left, seg.right = np.round(seg.left, 2), np.round(seg.right, 2)  # released maps are in cm
        segments.append(seg)
    steps_all = np.arange(STEPS if split != "test" else HISTORY)
    tracks = []
    for i in range(num_tracks):
        speed = rng.uniform(0.0, 15.0)
        start = rng.uniform([-60.0, -40.0], [60.0, 40.0])
        if i < 2:
            steps = steps_all
        else:
            first = int(rng.integers(0, HISTORY - 1))
            last = int(rng.integers(first + 1, len(steps_all) + 1))
            steps = steps_all[first:last]
        xy = start + np.stack([speed * 0.1 * steps, 0.3 * np.sin(0.05 * steps + i)], 1) + rng.normal(0, 0.02, (len(steps), 2))
        track_id = "AV" if i == 0 else str(10_000 + i)
        category = 3 if i == 1 else (2 if i % 5 == 0 else 1)
        tracks.append(FixtureTrack(track_id, xy, steps, category=category,
                                   object_type="vehicle" if i % 7 else "pedestrian"))
    crossings = [(np.array([[0.0, -5.0], [0.0, 5.0]]), np.array([[3.0, -5.0], [3.0, 5.0]]))]
    return write_scenario(root, split, scenario_id, tracks, segments, city=city, crossings=crossings)


def make_dataset(root: str | Path, scenes_per_city: Sequence[tuple[str, int]], split: str = "train", seed: int = 0,
                 num_tracks: int = 50, num_segments: int = 150) -> Path:
    """Random scenarios for ``(city, count)`` pairs under ``root/split``; returns ``root``."""
    rng = np.random.default_rng(seed)
    root = Path(root)
    k = 0
    for city, count in scenes_per_city:
        for _ in range(count):
            random_scenario(rng, root, split, f"{seed:02d}{k:06d}-{city}", city, num_tracks, num_segments)
            k += 1
    return root
