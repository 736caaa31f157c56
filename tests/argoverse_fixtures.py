"""Small Argoverse v1.1 datasets, generated in the exact on-disk layout, for tests and benchmarks.

``ROOT/{train,val,test_obs}/data/*.csv`` hold forecasting sequences (columns TIMESTAMP,
TRACK_ID, OBJECT_TYPE, X, Y, CITY_NAME; rows sorted by timestamp, shuffled within one) and
``ROOT/map_files/`` the per-city vector map XML (all nodes, then one way per lane with its
tags and node refs), the lane box table ``.npy`` (rows in an order of their own) and its
row-to-lane-id JSON. Both cities reuse the same lane ids, as lane ids are unique per city only.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

CITY_IDS = {"PIT": 10314, "MIA": 10316}
AV_ID = "00000000-0000-0000-0000-000000000000"
COLUMNS = ("TIMESTAMP", "TRACK_ID", "OBJECT_TYPE", "X", "Y", "CITY_NAME")
SPLIT_DIRS = {"train": "train", "val": "val", "test": "test_obs"}


@dataclass
class FixtureLane:
    lane_id: int
    centerline: np.ndarray  # [P, 2] world
    is_intersection: bool = False
    turn_direction: str = "NONE"
    traffic_control: bool = False
    box: tuple[float, float, float, float] | None = None  # table box; default: centerline +- 1.9 m
    predecessors: Sequence[int] = field(default_factory=tuple)
    successors: Sequence[int] = field(default_factory=tuple)


def _box_of(line: np.ndarray, half_width: float = 1.9) -> tuple[float, float, float, float]:
    """The lane's hallucinated-polygon box, as the official table has it (normals from the
    neighbouring points, half a lane width to either side)."""
    tangent = np.gradient(line, axis=0)
    normal = np.stack([-tangent[:, 1], tangent[:, 0]], 1) / np.linalg.norm(tangent, axis=1, keepdims=True)
    sides = np.concatenate([line + half_width * normal, line - half_width * normal])
    lo, hi = sides.min(0), sides.max(0)
    return float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])


def write_map(
    map_dir: str | Path,
    city: str,
    lanes: Sequence[FixtureLane],
    table: bool = True,
    heights: bool = False,
    seed: int = 0,
) -> None:
    """One city's vector map XML and (with ``table``) its box table and lane-id JSON."""
    map_dir = Path(map_dir)
    map_dir.mkdir(parents=True, exist_ok=True)
    cid = CITY_IDS[city]
    nodes, ways, next_node = [], [], 0
    for lane in lanes:
        refs = []
        for x, y in np.asarray(lane.centerline, dtype=np.float64).tolist():
            h = f' height="{-20.0 + 0.01 * next_node:.6f}"' if heights else ""
            nodes.append(f'\t<node id="{next_node}" x="{x!r}" y="{y!r}"{h} />')
            refs.append(next_node)
            next_node += 1
        lines = [f'\t<way lane_id="{lane.lane_id}">']
        for k, v in (
            ("has_traffic_control", str(bool(lane.traffic_control))),
            ("turn_direction", lane.turn_direction),
            ("is_intersection", str(bool(lane.is_intersection))),
            ("l_neighbor_id", "None"),
            ("r_neighbor_id", "None"),
        ):
            lines.append(f"\t\t<tag k={quoteattr(k)} v={quoteattr(v)} />")
        lines += [f'\t\t<nd ref="{r}" />' for r in refs]
        lines += [f'\t\t<tag k="predecessor" v="{p}" />' for p in lane.predecessors]
        lines += [f'\t\t<tag k="successor" v="{s}" />' for s in lane.successors]
        lines.append("\t</way>")
        ways.append("\n".join(lines))
    xml = '<?xml version="1.0" ?>\n<ArgoverseVectorMap>\n' + "\n".join(nodes + ways) + "\n</ArgoverseVectorMap>\n"
    (map_dir / f"pruned_argoverse_{city}_{cid}_vector_map.xml").write_text(xml)
    if not table:
        return
    order = np.random.default_rng(seed).permutation(len(lanes))  # the table's own row order
    boxes = np.array([lanes[i].box or _box_of(np.asarray(lanes[i].centerline, float)) for i in order], dtype=np.float64)
    np.save(map_dir / f"{city}_{cid}_halluc_bbox_table.npy", boxes.reshape(-1, 4))
    (map_dir / f"{city}_{cid}_tableidx_to_laneid_map.json").write_text(
        json.dumps({str(r): int(lanes[i].lane_id) for r, i in enumerate(order)})
    )


def grid_lanes(extent: float = 300.0, spacing: float = 50.0, seg_len: float = 20.0, points: int = 10, seed: int = 0,
               first_id: int = 9_600_000) -> list[FixtureLane]:
    """Lane segments of a road grid: per road two opposite lanes 3.8 m apart, cut every ``seg_len``."""
    rng = np.random.default_rng(seed)
    lanes, lane_id = [], first_id
    roads = np.arange(0.0, extent + 1e-9, spacing)
    starts = np.arange(0.0, extent - 1e-9, seg_len)
    t = np.linspace(0.0, 1.0, points)
    for axis in (0, 1):
        for c in roads:
            for side in (-1.9, 1.9):
                for s in starts:
                    a = s + t * seg_len if side > 0 else s + seg_len - t * seg_len
                    wobble = rng.normal(0.0, 0.05, points)
                    line = np.stack([a, c + side + wobble], 1) if axis == 0 else np.stack([c + side + wobble, a], 1)
                    near_crossing = np.min(np.abs(roads - (s + seg_len / 2))) < seg_len / 2
                    lanes.append(FixtureLane(
                        lane_id, line,
                        is_intersection=bool(near_crossing and rng.random() < 0.5),
                        turn_direction=str(rng.choice(["NONE", "NONE", "NONE", "LEFT", "RIGHT"])),
                        traffic_control=bool(rng.random() < 0.2),
                    ))
                    lane_id += 1
    return lanes


def write_csv(path: str | Path, rows: Iterable[Sequence], columns: Sequence[str] = COLUMNS) -> Path:
    """A forecasting CSV: one header line, then the rows (floats written exactly)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    out = [",".join(columns)]
    for row in rows:
        out.append(",".join(repr(float(v)) if isinstance(v, (float, np.floating)) else str(v) for v in row))
    path.write_text("\n".join(out) + "\n")
    return path


def scene_rows(rng: np.random.Generator, city: str, steps: int = 50, tracks: tuple[int, int] = (5, 30),
               extent: float = 300.0, spacing: float = 50.0, spread: float = 45.0) -> list[tuple]:
    """Rows of one sequence: the AV and the AGENT seen throughout, other tracks appearing late,
    leaving early or only in the future; rows sorted by timestamp, shuffled within one."""
    t0 = float(rng.uniform(3.15e8, 3.16e8))
    roads = np.arange(spacing, extent - spacing + 1e-9, spacing)
    cx, cy = float(rng.choice(roads)), float(rng.uniform(spacing, extent - spacing))
    n = int(rng.integers(tracks[0], tracks[1] + 1))
    per_step: list[list[tuple]] = [[] for _ in range(steps)]
    for k in range(n):
        kind = "AV" if k == 0 else "AGENT" if k == 1 else "OTHERS"
        tid = AV_ID if k == 0 else f"00000000-0000-0000-0000-{int(rng.integers(1, 10**12)):012d}"
        if k < 2:
            first, last = 0, steps - 1
        else:
            first = int(rng.integers(0, min(30, steps))) if rng.random() < 0.3 else 0
            last = int(rng.integers(first, steps)) if rng.random() < 0.3 else steps - 1
        start = np.array([cx + 1.9 * rng.choice([-1, 1]), cy]) if k == 0 else np.array([cx, cy]) + rng.uniform(-spread, spread, 2)
        heading = float(rng.uniform(-np.pi, np.pi)) if k else np.pi / 2 + rng.normal(0, 0.05)
        speed = float(rng.uniform(0.0, 15.0))
        for step in range(first, last + 1):
            if k >= 2 and rng.random() < 0.03:
                continue  # a dropped detection
            p = start + speed * 0.1 * step * np.array([np.cos(heading), np.sin(heading)]) + rng.normal(0, 0.02, 2)
            per_step[step].append((kind, tid, float(np.round(p[0], 6)), float(np.round(p[1], 6))))
    rows = []
    for step, entries in enumerate(per_step):
        ts = float(np.round(t0 + 0.1 * step + rng.normal(0, 0.001), 7))
        for i in rng.permutation(len(entries)):
            kind, tid, x, y = entries[i]
            rows.append((ts, tid, kind, x, y, city))
    return rows


def make_dataset(
    root: str | Path,
    splits: dict[str, int] | None = None,
    cities: Sequence[str] = ("PIT", "MIA"),
    seed: int = 0,
    tracks: tuple[int, int] = (5, 30),
    extent: float = 300.0,
    table: bool = True,
) -> Path:
    """A dataset root with ``splits`` (split -> number of sequences, cities alternating) and maps."""
    root = Path(root)
    splits = {"train": 12, "val": 4, "test": 4} if splits is None else splits
    for i, city in enumerate(cities):
        write_map(root / "map_files", city, grid_lanes(extent=extent, seed=seed + i), table=table, seed=seed + i)
    rng = np.random.default_rng(seed)
    seq = 1
    for split, count in splits.items():
        for k in range(count):
            city = cities[k % len(cities)]
            steps = 20 if split == "test" else 50
            write_csv(root / SPLIT_DIRS[split] / "data" / f"{seq}.csv", scene_rows(rng, city, steps, tracks, extent))
            seq += 1
    return root
