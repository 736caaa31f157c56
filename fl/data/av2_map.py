"""The Argoverse 2 scenario map (``log_map_archive_<scenario_id>.json``), read with ``json`` alone.

An AV2 map is local to one scenario. Its ``lane_segments`` table maps each id to a segment
with ``left_lane_boundary``/``right_lane_boundary`` (lists of ``{"x", "y", "z"}``),
``lane_type`` (VEHICLE, BIKE, BUS), ``is_intersection``, ``successors``/``predecessors``
and ``left_neighbor_id``/``right_neighbor_id`` (null where none); ``pedestrian_crossings``
holds ``edge1``/``edge2`` polylines; ``drivable_areas`` is not used.

Centerlines are made as the av2 API makes them: each boundary is resampled at
``CENTERLINE_POINTS`` (10) points evenly spaced along its 3-D arc length, and the
centerline is the midpoints of the pairs (heights dropped afterwards); a boundary of one
point is a pivot, whose centerline is the midpoints between it and every point of the other
boundary. Consecutive repeated boundary points are dropped first (the av2 API would divide
by their zero length). All boundaries of a map are resampled in one vectorised pass.

HiVT's three lane attributes (:class:`fltp.model.Lane`) are filled as follows:

* ``is_intersection``: AV2's flag.
* ``turn_direction``: from the centerline's geometry, since AV2 has no such field: the
  heading change from its first to its last segment, wrapped to (-180, 180] degrees, is a
  LEFT turn above ``+TURN_THRESHOLD_DEG`` (45), a RIGHT turn below ``-TURN_THRESHOLD_DEG``,
  and NONE otherwise. 45 degrees separates the 90-degree turns through an intersection
  from the gentle bends of a road split into segments.
* ``traffic_control``: AV2 has no traffic-control attribute, so it is False everywhere
  (the embedding of that category stays at its "no control" row).

The lane type has no slot in HiVT; it chooses which lanes become lane vectors
(:meth:`LogMap.lane_rows_near`, all three types by default).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Collection, Mapping, Sequence
from dataclasses import dataclass
from itertools import chain
from operator import itemgetter
from pathlib import Path
from typing import Any, Final

import numpy as np
from fltp.model import TURN_LEFT, TURN_NONE, TURN_RIGHT, FltpError, Lane
from scipy.spatial import cKDTree

LANE_TYPES: Final = ("VEHICLE", "BIKE", "BUS")
CENTERLINE_POINTS: Final = 10  # the av2 API's NUM_CENTERLINE_INTERP_PTS
TURN_THRESHOLD_DEG: Final = 45.0
_XYZ: Final = itemgetter("x", "y", "z")
_LANE_KEYS: Final = ("id", "is_intersection", "lane_type", "left_lane_boundary", "right_lane_boundary",
                     "successors", "predecessors", "left_neighbor_id", "right_neighbor_id")


class Av2MapError(FltpError, ValueError):
    """A scenario map is missing a field or holds a bad value; the message names the file and the fix."""


@dataclass(frozen=True, eq=False)
class LogMap:
    """One scenario's lane segments (in file order) and pedestrian crossings."""

    path: Path
    lane_ids: np.ndarray  # [K] int64
    lane_types: tuple[str, ...]  # [K]
    is_intersection: np.ndarray  # [K] bool
    left_boundaries: tuple[np.ndarray, ...]  # [K] of [P, 3]
    right_boundaries: tuple[np.ndarray, ...]  # [K] of [Q, 3]
    centerlines: tuple[np.ndarray, ...]  # [K] of [10, 2] (pivots: [max(P, Q), 2])
    turn_directions: np.ndarray  # [K] int64
    successors: tuple[tuple[int, ...], ...]
    predecessors: tuple[tuple[int, ...], ...]
    left_neighbors: np.ndarray  # [K] int64, -1 where none
    right_neighbors: np.ndarray  # [K] int64, -1 where none
    crossings: tuple[tuple[np.ndarray, np.ndarray], ...]  # (edge1 [P, 3], edge2 [Q, 3]) each

    @property
    def num_lanes(self) -> int:
        return int(self.lane_ids.shape[0])

    def lane_rows_near(self, points: np.ndarray, half_size: float, lane_types: Collection[str] = LANE_TYPES) -> np.ndarray:
        """Rows of the lanes of ``lane_types`` with a centerline point in the square of half
        size ``half_size`` around any of ``points`` [P, 2], in file order."""
        points = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        if not points.size or not self.num_lanes:
            return np.zeros(0, dtype=np.int64)
        line_pts = np.concatenate(self.centerlines)  # [sum, 2]
        owner = np.repeat(np.arange(self.num_lanes), [len(c) for c in self.centerlines])
        dist, _ = cKDTree(points).query(line_pts, p=np.inf, distance_upper_bound=half_size * (1 + 1e-12))
        near = dist <= half_size
        hit = np.zeros(self.num_lanes, dtype=bool)
        hit[owner[near]] = True
        if set(lane_types) != set(LANE_TYPES):
            hit &= np.isin(np.asarray(self.lane_types), list(lane_types))
        return np.flatnonzero(hit)

    def lanes_at(self, rows: Sequence[int]) -> list[Lane]:
        """HiVT's lanes for these rows (see the module for the attributes)."""
        return [
            Lane(self.centerlines[r], bool(self.is_intersection[r]), int(self.turn_directions[r]), False)
            for r in rows
        ]


def _fail(path: Path, what: str) -> Av2MapError:
    return Av2MapError(f"{path}: {what}; re-extract the scenario folder from the AV2 archive or remove it")


def _polylines(path: Path, where: Callable[[int], str], values: Sequence[Any]) -> list[np.ndarray]:
    """The ``{x, y, z}`` point lists as [P, 3] arrays, parsed in one pass; ``where(k)`` names
    the k-th in an error."""
    try:
        counts = [len(v) for v in values]
        flat = np.fromiter(chain.from_iterable(map(_XYZ, chain.from_iterable(values))), np.float64,
                           3 * sum(counts)).reshape(-1, 3)
    except (TypeError, KeyError, ValueError) as exc:
        bad = next((k for k, v in enumerate(values) if not _is_points(v)), 0)
        raise _fail(path, f"{where(bad)} must be a list of {{x, y, z}} points ({type(exc).__name__}: {exc})") from None
    finite = np.isfinite(flat).all(axis=1)
    if min(counts) < 1 or not finite.all():
        empty = [k for k, c in enumerate(counts) if c < 1]
        k = empty[0] if empty else int(np.repeat(np.arange(len(values)), counts)[~finite][0])
        raise _fail(path, f"{where(k)} is empty or holds NaN or infinite coordinates")
    return _split(flat, counts)


def _is_points(value: Any) -> bool:
    try:
        return all(all(isinstance(q[k], (int, float)) for k in "xyz") for q in value)
    except (TypeError, KeyError):
        return False


def _dedup(lines: Sequence[np.ndarray]) -> list[np.ndarray]:
    """Each polyline without its consecutive repeated points (all in one pass)."""
    counts = np.array([len(line) for line in lines])
    points = np.concatenate(lines)
    keep = np.ones(len(points), dtype=bool)
    keep[1:] = np.any(points[1:] != points[:-1], axis=1)
    keep[np.concatenate([[0], np.cumsum(counts)[:-1]])] = True  # every polyline keeps its first point
    owner = np.repeat(np.arange(len(lines)), counts)[keep]
    return _split(points[keep], np.bincount(owner, minlength=len(lines)))


def _split(flat: np.ndarray, counts: Sequence[int] | np.ndarray) -> list[np.ndarray]:
    """``flat`` cut into consecutive pieces of ``counts`` rows (views; faster than ``np.split``)."""
    ends = np.cumsum(counts).tolist()
    return [flat[a:b] for a, b in zip([0, *ends[:-1]], ends)]


def resample_polylines(lines: Sequence[np.ndarray], num: int) -> np.ndarray:
    """[B, num, D] each polyline (>= 2 distinct consecutive points) resampled at ``num``
    points evenly spaced along its arc length, ends included, all in one pass."""
    counts = np.array([len(line) for line in lines])
    points = np.concatenate(lines)  # [sum, D]
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    chord = np.linalg.norm(np.diff(points, axis=0), axis=1)  # [sum - 1], across boundaries too
    chord[starts[1:] - 1] = 0.0  # the gaps between polylines
    cum = np.concatenate([[0.0], np.cumsum(chord)])  # arc length from the first point of all
    total = cum[starts + counts - 1] - cum[starts]  # [B]
    t = np.linspace(0.0, 1.0, num)
    target = cum[starts][:, None] + t[None, :] * total[:, None]  # [B, num] absolute arc length
    # the segment [k, k + 1] of each polyline holding the target, clamped to the polyline's own
    seg = np.searchsorted(cum, target, side="right") - 1
    seg = np.clip(seg, starts[:, None], (starts + counts - 2)[:, None])
    frac = (target - cum[seg]) / np.where(chord[seg] > 0, chord[seg], 1.0)
    return points[seg] + (points[seg + 1] - points[seg]) * frac[..., None]


def centerlines_from_boundaries(left: Sequence[np.ndarray], right: Sequence[np.ndarray], num: int = CENTERLINE_POINTS) -> list[np.ndarray]:
    """Each lane's centerline [num, 2] (pivots: [max(P, Q), 2]) from its two boundaries."""
    left, right = _dedup(left), _dedup(right)
    out: list[np.ndarray | None] = [None] * len(left)
    regular = [k for k in range(len(left)) if len(left[k]) > 1 and len(right[k]) > 1]
    if regular:
        both = resample_polylines([left[k] for k in regular] + [right[k] for k in regular], num)
        mid = (both[: len(regular)] + both[len(regular) :]) / 2.0
        for i, k in enumerate(regular):
            out[k] = mid[i, :, :2]
    for k in range(len(left)):
        if out[k] is None:  # a pivot: one boundary is a single point
            single, arc = (left[k], right[k]) if len(left[k]) == 1 else (right[k], left[k])
            out[k] = ((single + arc) / 2.0)[:, :2]
    return out  # type: ignore[return-value]


def turn_directions(centerlines: Sequence[np.ndarray], threshold_deg: float = TURN_THRESHOLD_DEG) -> np.ndarray:
    """[K] TURN_LEFT / TURN_RIGHT / TURN_NONE from each centerline's heading change (see the module)."""
    first = np.array([c[1] - c[0] for c in centerlines]).reshape(-1, 2)
    last = np.array([c[-1] - c[-2] for c in centerlines]).reshape(-1, 2)
    change = np.arctan2(first[:, 0] * last[:, 1] - first[:, 1] * last[:, 0], (first * last).sum(axis=1))
    limit = np.deg2rad(threshold_deg)
    return np.where(change > limit, TURN_LEFT, np.where(change < -limit, TURN_RIGHT, TURN_NONE)).astype(np.int64)


def _neighbor(path: Path, lane: str, key: str, value: Any) -> int:
    if value is None:
        return -1
    try:
        return int(value)
    except (TypeError, ValueError):
        raise _fail(path, f"lane segment {lane}: field {key!r} is {value!r}, expected a lane id or null") from None


def read_log_map(path: str | Path) -> LogMap:
    """Parse one scenario map (see the module); raises :class:`Av2MapError` or ``FileNotFoundError``."""
    path = Path(path)
    try:
        doc = json.loads(path.read_bytes())
    except FileNotFoundError:
        raise FileNotFoundError(
            f"{path}: scenario map not found; every AV2 scenario folder holds its log_map_archive_<id>.json: "
            "re-extract the folder or remove it"
        ) from None
    except (OSError, ValueError) as exc:
        raise _fail(path, f"not a readable map JSON ({type(exc).__name__}: {exc})") from exc
    if not isinstance(doc, Mapping) or not isinstance(doc.get("lane_segments"), Mapping):
        raise _fail(path, "field 'lane_segments' is missing or not an object")
    segments: list[Mapping[str, Any]] = list(doc["lane_segments"].values())
    for seg in segments:
        is_table = type(seg) is dict
        sid = seg.get("id", "?") if is_table else "?"
        missing = [k for k in _LANE_KEYS if not is_table or k not in seg]
        if missing:
            raise _fail(path, f"lane segment {sid}: field(s) {', '.join(missing)} missing")
        if seg["lane_type"] not in LANE_TYPES:
            raise _fail(path, f"lane segment {sid}: field 'lane_type' is {seg['lane_type']!r}, expected one of {', '.join(LANE_TYPES)}")
    sides = [f"{side}_lane_boundary" for side in ("left", "right")]
    lines = _polylines(
        path, lambda k: f"lane segment {segments[k // 2]['id']}: field {sides[k % 2]!r}",
        [s[side] for s in segments for side in sides],
    ) if segments else []
    lefts, rights = lines[0::2], lines[1::2]
    centerlines = centerlines_from_boundaries(lefts, rights) if segments else []
    walks = list((doc.get("pedestrian_crossings") or {}).values())
    edges = _polylines(
        path, lambda k: f"pedestrian crossing {walks[k // 2].get('id', '?')}: field {('edge1', 'edge2')[k % 2]!r}",
        [c.get(e) for c in walks for e in ("edge1", "edge2")],
    ) if walks else []
    crossings = tuple(zip(edges[0::2], edges[1::2]))
    try:
        lane_ids = np.array([int(s["id"]) for s in segments], dtype=np.int64)
        links = [(tuple(int(i) for i in s["successors"]), tuple(int(i) for i in s["predecessors"])) for s in segments]
    except (TypeError, ValueError) as exc:
        raise _fail(path, f"a lane segment's 'id', 'successors' or 'predecessors' is not a lane id ({exc})") from None
    return LogMap(
        path=path,
        lane_ids=lane_ids,
        lane_types=tuple(str(s["lane_type"]) for s in segments),
        is_intersection=np.array([bool(s["is_intersection"]) for s in segments], dtype=bool),
        left_boundaries=tuple(lefts),
        right_boundaries=tuple(rights),
        centerlines=tuple(centerlines),
        turn_directions=turn_directions(centerlines) if segments else np.zeros(0, dtype=np.int64),
        successors=tuple(s for s, _ in links),
        predecessors=tuple(p for _, p in links),
        left_neighbors=np.array([_neighbor(path, s["id"], "left_neighbor_id", s["left_neighbor_id"]) for s in segments], dtype=np.int64),
        right_neighbors=np.array([_neighbor(path, s["id"], "right_neighbor_id", s["right_neighbor_id"]) for s in segments], dtype=np.int64),
        crossings=crossings,
    )
