"""The Argoverse 2 scenario map (``log_map_archive_<scenario_id>.json``), decoded by msgspec into
typed records: the fields a scene needs are checked as they are read, and the rest of the
file (``drivable_areas``, the file's own ``centerline`` and lane marks) is skipped unbuilt.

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
by their zero length). All boundaries of a map are laid end to end in one array and resampled
in one vectorised pass; only pivots take a Python step each.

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

from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass
from functools import cached_property
from itertools import chain
from operator import attrgetter
from pathlib import Path
from typing import Annotated, Any, Final

import msgspec
import numpy as np
from fltp.model import TURN_LEFT, TURN_NONE, TURN_RIGHT, FltpError, Lanes
from scipy.spatial import cKDTree

LANE_TYPES: Final = ("VEHICLE", "BIKE", "BUS")
CENTERLINE_POINTS: Final = 10  # the av2 API's NUM_CENTERLINE_INTERP_PTS
TURN_THRESHOLD_DEG: Final = 45.0
_XYZ: Final = attrgetter("x", "y", "z")
_BROADCAST_PAIRS: Final = 1 << 17  # centerline points x actors up to which the lane query compares every pair


_Id = Annotated[int, msgspec.Meta(ge=-(2**63), le=2**63 - 1)]  # an int64 lane id


class _Point(msgspec.Struct, gc=False):  # gc=False: holds floats only, and a map has thousands
    x: float
    y: float
    z: float


class _LaneSegment(msgspec.Struct):
    id: _Id
    is_intersection: bool
    lane_type: str
    left_lane_boundary: list[_Point]
    right_lane_boundary: list[_Point]
    successors: list[_Id]
    predecessors: list[_Id]
    left_neighbor_id: _Id | None
    right_neighbor_id: _Id | None


class _Crossing(msgspec.Struct):
    edge1: list[_Point]
    edge2: list[_Point]


class _MapFile(msgspec.Struct):
    lane_segments: dict[str, _LaneSegment]
    pedestrian_crossings: dict[str, _Crossing] = {}


_DECODER: Final = msgspec.json.Decoder(_MapFile)


class Av2MapError(FltpError, ValueError):
    """A scenario map is missing a field or holds a bad value; the message names the file and the fix."""


@dataclass(frozen=True, eq=False)
class LogMap:
    """One scenario's lane segments (in file order) and pedestrian crossings.

    Polylines are kept laid end to end (``*_points`` beside ``*_counts``); the per-lane views
    (``centerlines``, ``left_boundaries``, ...) and the successor/predecessor tuples are made
    on first use, since a scene needs none of them."""

    path: Path
    lane_ids: np.ndarray  # [K] int64
    lane_types: tuple[str, ...]  # [K]
    is_intersection: np.ndarray  # [K] bool
    left_points: np.ndarray  # [sum P, 3] all left boundaries end to end
    left_counts: np.ndarray  # [K] int64
    right_points: np.ndarray  # [sum Q, 3]
    right_counts: np.ndarray  # [K] int64
    centerline_points: np.ndarray  # [S, 2] all centerlines end to end
    centerline_counts: np.ndarray  # [K] int64 points of each (10; pivots: max(P, Q))
    turn_directions: np.ndarray  # [K] int64
    successor_ids: np.ndarray  # [sum] int64, each lane's successors end to end
    successor_counts: np.ndarray  # [K] int64
    predecessor_ids: np.ndarray  # [sum] int64
    predecessor_counts: np.ndarray  # [K] int64
    left_neighbors: np.ndarray  # [K] int64, -1 where none
    right_neighbors: np.ndarray  # [K] int64, -1 where none
    crossings: tuple[tuple[np.ndarray, np.ndarray], ...]  # (edge1 [P, 3], edge2 [Q, 3]) each

    @cached_property
    def centerline_starts(self) -> np.ndarray:
        """[K] each centerline's first row in ``centerline_points``."""
        return _starts(self.centerline_counts)

    @cached_property
    def centerlines(self) -> tuple[np.ndarray, ...]:
        """[K] views of ``centerline_points``, [10, 2] each (pivots: [max(P, Q), 2])."""
        return tuple(_split(self.centerline_points, self.centerline_counts))

    @cached_property
    def left_boundaries(self) -> tuple[np.ndarray, ...]:
        """[K] of [P, 3], as in the file."""
        return tuple(_split(self.left_points, self.left_counts))

    @cached_property
    def right_boundaries(self) -> tuple[np.ndarray, ...]:
        """[K] of [Q, 3], as in the file."""
        return tuple(_split(self.right_points, self.right_counts))

    @cached_property
    def successors(self) -> tuple[tuple[int, ...], ...]:
        return tuple(map(tuple, _split(self.successor_ids.tolist(), self.successor_counts)))

    @cached_property
    def predecessors(self) -> tuple[tuple[int, ...], ...]:
        return tuple(map(tuple, _split(self.predecessor_ids.tolist(), self.predecessor_counts)))

    @property
    def num_lanes(self) -> int:
        return int(self.lane_ids.shape[0])

    def lane_rows_near(self, points: np.ndarray, half_size: float, lane_types: Collection[str] = LANE_TYPES) -> np.ndarray:
        """Rows of the lanes of ``lane_types`` with a centerline point in the square of half
        size ``half_size`` around any of ``points`` [P, 2], in file order."""
        points = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        if not points.size or not self.num_lanes:
            return np.zeros(0, dtype=np.int64)
        line = self.centerline_points
        if line.shape[0] * points.shape[0] <= _BROADCAST_PAIRS:  # a scenario's map: all pairs at once is faster
            near = ((np.abs(line[:, 0, None] - points[None, :, 0]) <= half_size)
                    & (np.abs(line[:, 1, None] - points[None, :, 1]) <= half_size)).any(axis=1)
        else:
            dist, _ = cKDTree(points).query(line, p=np.inf, distance_upper_bound=half_size * (1 + 1e-12))
            near = dist <= half_size
        hit = np.logical_or.reduceat(near, self.centerline_starts)
        if set(lane_types) != set(LANE_TYPES):
            hit &= np.isin(np.asarray(self.lane_types), list(lane_types))
        return np.flatnonzero(hit)

    def lanes_at(self, rows: Sequence[int] | np.ndarray) -> Lanes:
        """HiVT's lanes for these rows, laid end to end (see the module for the attributes)."""
        rows = np.asarray(rows, dtype=np.int64)
        counts = self.centerline_counts[rows]
        shift = np.repeat(self.centerline_starts[rows] - _starts(counts), counts)
        return Lanes(self.centerline_points[np.arange(int(counts.sum())) + shift], counts,
                     self.is_intersection[rows], self.turn_directions[rows], np.zeros(rows.size, dtype=bool))


def _fail(path: Path, what: str) -> Av2MapError:
    return Av2MapError(f"{path}: {what}; re-extract the scenario folder from the AV2 archive or remove it")


def _polylines(path: Path, where: Callable[[int], str], values: Sequence[list[_Point]]) -> tuple[np.ndarray, np.ndarray]:
    """The point lists end to end [sum, 3] and their lengths [B], in one pass; ``where(k)``
    names the k-th in an error."""
    counts = np.fromiter(map(len, values), np.int64, len(values))
    flat = np.fromiter(chain.from_iterable(map(_XYZ, chain.from_iterable(values))), np.float64,
                       3 * int(counts.sum())).reshape(-1, 3)
    finite = np.isfinite(flat).all(axis=1)
    if counts.min() < 1 or not finite.all():
        empty = np.flatnonzero(counts < 1)
        k = int(empty[0]) if empty.size else int(np.repeat(np.arange(len(values)), counts)[~finite][0])
        raise _fail(path, f"{where(k)} is empty or holds NaN or infinite coordinates")
    return flat, counts


def _starts(counts: np.ndarray) -> np.ndarray:
    """The first row of each of the consecutive pieces of ``counts`` rows."""
    starts = np.zeros(len(counts), dtype=np.int64)
    np.cumsum(counts[:-1], out=starts[1:])
    return starts


def _dedup(points: np.ndarray, counts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Polylines end to end without their consecutive repeated points, and their new lengths."""
    keep = np.ones(len(points), dtype=bool)
    keep[1:] = np.any(points[1:] != points[:-1], axis=1)
    starts = _starts(counts)
    keep[starts] = True  # every polyline keeps its first point
    return points[keep], np.add.reduceat(keep, starts, dtype=np.int64)


def _split(flat: Any, counts: Sequence[int] | np.ndarray) -> list[Any]:
    """``flat`` (an array or a list) cut into consecutive pieces of ``counts`` rows (views of
    an array; faster than ``np.split``)."""
    ends = np.cumsum(counts).tolist()
    return [flat[a:b] for a, b in zip([0, *ends[:-1]], ends)]


def resample_polylines(points: np.ndarray, counts: np.ndarray, num: int) -> np.ndarray:
    """[B, num, D] the polylines laid end to end in ``points`` [sum, D] (``counts`` [B] points
    each, >= 2 distinct consecutive ones) resampled at ``num`` points evenly spaced along
    their arc length, ends included, all in one pass."""
    starts = _starts(counts)
    step = np.diff(points, axis=0)
    chord = np.sqrt(np.einsum("ij,ij->i", step, step))  # [sum - 1], across polylines too
    chord[starts[1:] - 1] = 0.0  # the gaps between polylines
    cum = np.concatenate([[0.0], np.cumsum(chord)])  # arc length from the first point of all
    total = cum[starts + counts - 1] - cum[starts]  # [B]
    t = np.linspace(0.0, 1.0, num)
    target = cum[starts][:, None] + t[None, :] * total[:, None]  # [B, num] absolute arc length
    # the segment [k, k + 1] of each polyline holding the target, clamped to the polyline's own
    seg = np.searchsorted(cum, target, side="right") - 1
    seg = np.clip(seg, starts[:, None], (starts + counts - 2)[:, None])
    frac = (target - cum[seg]) / np.where(chord[seg] > 0, chord[seg], 1.0)
    at = np.take(points, seg, axis=0)  # [B, num, D]; take is ~3x faster than fancy indexing here
    return at + (np.take(points, seg + 1, axis=0) - at) * frac[..., None]


def _centerline_points(left: np.ndarray, left_counts: np.ndarray, right: np.ndarray, right_counts: np.ndarray,
                       num: int = CENTERLINE_POINTS) -> tuple[np.ndarray, np.ndarray]:
    """All lanes' centerlines end to end [S, 2] and their lengths [K] (``num``; pivots:
    max(P, Q)) from the boundaries laid end to end, without a Python loop over regular lanes."""
    left, left_counts = _dedup(left, left_counts)
    right, right_counts = _dedup(right, right_counts)
    regular = (left_counts > 1) & (right_counts > 1)
    counts = np.where(regular, num, np.maximum(left_counts, right_counts))
    starts = _starts(counts)
    out = np.empty((int(counts.sum()), 2))
    rows = np.flatnonzero(regular)
    pivots = np.flatnonzero(~regular).tolist()
    if rows.size:  # the lefts, then the rights, resampled in one pass
        if pivots:
            pick_left, pick_right = np.repeat(regular, left_counts), np.repeat(regular, right_counts)
            ends = np.concatenate([left[pick_left], right[pick_right]])
        else:
            ends = np.concatenate([left, right])
        both = resample_polylines(ends, np.concatenate([left_counts[rows], right_counts[rows]]), num)
        mid = (both[: rows.size, :, :2] + both[rows.size :, :, :2]) / 2.0
        out[(starts[rows][:, None] + np.arange(num)).ravel()] = mid.reshape(-1, 2)
    left_starts, right_starts = (_starts(left_counts), _starts(right_counts)) if pivots else (left_counts, right_counts)
    for k in pivots:  # a pivot: one boundary is a single point
        a = left[left_starts[k] : left_starts[k] + left_counts[k]]
        b = right[right_starts[k] : right_starts[k] + right_counts[k]]
        single, arc = (a, b) if len(a) == 1 else (b, a)
        out[starts[k] : starts[k] + counts[k]] = ((single + arc) / 2.0)[:, :2]
    return out, counts


def centerlines_from_boundaries(left: Sequence[np.ndarray], right: Sequence[np.ndarray], num: int = CENTERLINE_POINTS) -> list[np.ndarray]:
    """Each lane's centerline [num, 2] (pivots: [max(P, Q), 2]) from its two boundaries."""
    points, counts = _centerline_points(np.concatenate(left), np.array([len(b) for b in left]),
                                        np.concatenate(right), np.array([len(b) for b in right]), num)
    return _split(points, counts)


def _turns(points: np.ndarray, counts: np.ndarray, threshold_deg: float) -> np.ndarray:
    """[K] turn directions of the centerlines laid end to end; one of a single point goes straight."""
    starts = _starts(counts)
    ends = starts + counts - 1
    long = counts > 1
    first = np.where(long[:, None], points[np.minimum(starts + 1, ends)] - points[starts], 0.0)
    last = np.where(long[:, None], points[ends] - points[np.maximum(ends - 1, starts)], 0.0)
    change = np.arctan2(first[:, 0] * last[:, 1] - first[:, 1] * last[:, 0], (first * last).sum(axis=1))
    limit = np.deg2rad(threshold_deg)
    return np.where(change > limit, TURN_LEFT, np.where(change < -limit, TURN_RIGHT, TURN_NONE)).astype(np.int64)


def turn_directions(centerlines: Sequence[np.ndarray], threshold_deg: float = TURN_THRESHOLD_DEG) -> np.ndarray:
    """[K] TURN_LEFT / TURN_RIGHT / TURN_NONE from each centerline's heading change (see the module)."""
    if not centerlines:
        return np.zeros(0, dtype=np.int64)
    return _turns(np.concatenate(centerlines), np.array([len(c) for c in centerlines]), threshold_deg)


def _decode(path: Path) -> _MapFile:
    """The map's typed records; raises :class:`Av2MapError` naming the field that is missing
    or of the wrong type (and its lane segment), or ``FileNotFoundError``."""
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise FileNotFoundError(
            f"{path}: scenario map not found; every AV2 scenario folder holds its log_map_archive_<id>.json: "
            "re-extract the folder or remove it"
        ) from None
    try:
        return _DECODER.decode(data)
    except msgspec.ValidationError as exc:
        raise _fail(path, _invalid(data, exc)) from None
    except (msgspec.DecodeError, OSError) as exc:
        raise _fail(path, f"not a readable map JSON ({type(exc).__name__}: {exc})") from None


def _invalid(data: bytes, exc: msgspec.ValidationError) -> str:
    """What is wrong, with the lane segment or crossing named (the typed decoder's path
    says only ``[...]`` for a table's key): the file is read again untyped to find it."""
    doc = msgspec.json.decode(data)
    for table, kind, record in (("lane_segments", "lane segment", _LaneSegment),
                                ("pedestrian_crossings", "pedestrian crossing", _Crossing)):
        entries = doc.get(table) if isinstance(doc, dict) else None
        for key, entry in (entries.items() if isinstance(entries, dict) else ()):
            try:
                msgspec.convert(entry, record)
            except msgspec.ValidationError as one:
                return f"{kind} {key}: {one}"
    return f"{exc} (the map needs a 'lane_segments' object)"


def read_log_map(path: str | Path) -> LogMap:
    """Parse one scenario map (see the module); raises :class:`Av2MapError` or ``FileNotFoundError``."""
    path = Path(path)
    doc = _decode(path)
    segments = list(doc.lane_segments.values())
    ids = [seg.id for seg in segments]
    lane_types = tuple(seg.lane_type for seg in segments)
    for lane, lane_type in zip(ids, lane_types):
        if lane_type not in LANE_TYPES:
            raise _fail(path, f"lane segment {lane}: field 'lane_type' is {lane_type!r}, expected one of {', '.join(LANE_TYPES)}")
    if segments:
        left, left_counts = _polylines(path, lambda k: f"lane segment {ids[k]}: field 'left_lane_boundary'",
                                       [seg.left_lane_boundary for seg in segments])
        right, right_counts = _polylines(path, lambda k: f"lane segment {ids[k]}: field 'right_lane_boundary'",
                                         [seg.right_lane_boundary for seg in segments])
    else:
        left = right = np.zeros((0, 3))
        left_counts = right_counts = np.zeros(0, dtype=np.int64)
    line_points, line_counts = (_centerline_points(left, left_counts, right, right_counts) if segments
                                else (np.zeros((0, 2)), np.zeros(0, dtype=np.int64)))
    walks = list(doc.pedestrian_crossings.items())
    edges, edge_counts = _polylines(
        path, lambda k: f"pedestrian crossing {walks[k // 2][0]}: field {('edge1', 'edge2')[k % 2]!r}",
        [edge for _, c in walks for edge in (c.edge1, c.edge2)],
    ) if walks else (np.zeros((0, 3)), np.zeros(0, dtype=np.int64))
    edge_lines = _split(edges, edge_counts)
    successors, successor_counts = _id_lists([seg.successors for seg in segments])
    predecessors, predecessor_counts = _id_lists([seg.predecessors for seg in segments])
    return LogMap(
        path=path,
        lane_ids=np.array(ids, dtype=np.int64),
        lane_types=lane_types,
        is_intersection=np.array([seg.is_intersection for seg in segments], dtype=bool),
        left_points=left,
        left_counts=left_counts,
        right_points=right,
        right_counts=right_counts,
        centerline_points=line_points,
        centerline_counts=line_counts,
        turn_directions=_turns(line_points, line_counts, TURN_THRESHOLD_DEG),
        successor_ids=successors,
        successor_counts=successor_counts,
        predecessor_ids=predecessors,
        predecessor_counts=predecessor_counts,
        left_neighbors=_neighbors([seg.left_neighbor_id for seg in segments]),
        right_neighbors=_neighbors([seg.right_neighbor_id for seg in segments]),
        crossings=tuple(zip(edge_lines[0::2], edge_lines[1::2])),
    )


def _id_lists(values: Sequence[list[int]]) -> tuple[np.ndarray, np.ndarray]:
    """Lists of lane ids laid end to end [sum] and their lengths [K]."""
    counts = np.fromiter(map(len, values), np.int64, len(values))
    return np.fromiter(chain.from_iterable(values), np.int64, int(counts.sum())), counts


def _neighbors(values: Sequence[int | None]) -> np.ndarray:
    """[K] int64 lane ids of a neighbour field, -1 where null."""
    return np.array([-1 if v is None else v for v in values], dtype=np.int64)
