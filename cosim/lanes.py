"""The lane map of a SUMO network, in the form Argoverse's map API gives HiVT.

Every lane that passenger cars may use, internal junction lanes included, becomes one or
more *lane pieces*: its centerline cut into equal pieces of at most ``max_piece_length``
metres (Argoverse's lane segments are short, so the lane query stays local), each resampled
to evenly spaced points at most ``spacing`` metres apart (and at least ``min_points``, so
junction curves keep their shape). Per piece:

* ``is_intersection``: the lane is an internal (junction) lane;
* ``turn_direction``: from the SUMO connection the lane belongs to (``dir`` ``l``/``L``/``t``
  left, ``r``/``R`` right, else none); for internal lanes only, as Argoverse marks turns on
  the lane segments inside intersections;
* ``traffic_control``: the lane is on a traffic-light-controlled connection (its internal
  lanes) or leads to one (the approaching lane).

:meth:`LaneMap.select` is Argoverse's ``get_lane_ids_in_xy_bbox`` vectorised: pieces whose
bounding box, widened by half a lane width, overlaps the square of half-size ``half_size``
around any of the query points. :meth:`LaneMap.lanes` joins selected pieces that follow each
other on one SUMO lane into one :class:`~fltp.model.Lane` (the same vectors, fewer objects).
The map is plain numpy, so it pickles to extraction workers.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Final

import numpy as np

from ..model.preprocess import Lane
from ..model.scene import LOCAL_RADIUS, TURN_LEFT, TURN_NONE, TURN_RIGHT
from .schema import CosimError

#: Argoverse widens each lane's bounding box by half its 3.8 m lane width
HALF_LANE_WIDTH: Final = 1.9
_LEFT: Final = frozenset("lLt")
_RIGHT: Final = frozenset("rR")


def turn_from_dir(direction: str) -> int:
    """SUMO connection ``dir`` -> TURN_LEFT / TURN_RIGHT / TURN_NONE."""
    if direction in _LEFT:
        return TURN_LEFT
    if direction in _RIGHT:
        return TURN_RIGHT
    return TURN_NONE


@dataclass(frozen=True, eq=False)
class LaneMap:
    """Lane pieces of one network (world frame)."""

    points: np.ndarray  # [Q, 2] float64, every lane's resampled centerline, lane after lane
    piece_start: np.ndarray  # [M] int64 first point of each piece (pieces of a lane share ends)
    piece_end: np.ndarray  # [M] int64 last point of each piece (inclusive)
    bbox: np.ndarray  # [M, 4] float64: min x, min y, max x, max y, widened by half a lane width
    is_intersection: np.ndarray  # [M] bool
    turn_direction: np.ndarray  # [M] int64
    traffic_control: np.ndarray  # [M] bool
    lane_index: np.ndarray  # [M] int64, row in lane_ids
    lane_ids: tuple[str, ...]  # SUMO lane ids

    @property
    def num_pieces(self) -> int:
        return int(self.piece_start.shape[0])

    def piece_points(self, m: int) -> np.ndarray:
        """[P, 2] centerline of piece ``m``."""
        return self.points[self.piece_start[m] : self.piece_end[m] + 1]

    @classmethod
    def from_net(
        cls,
        net_file: str | Path,
        max_piece_length: float = 20.0,
        spacing: float = 5.0,
        min_points: int = 3,
        vclass: str = "passenger",
    ) -> LaneMap:
        """Read a ``.net.xml`` with sumolib and cut its lanes into pieces."""
        if max_piece_length <= 0:
            raise CosimError(f"option 'max_piece_length' = {max_piece_length!r}: must be > 0 m")
        if spacing <= 0:
            raise CosimError(f"option 'spacing' = {spacing!r}: must be > 0 m")
        if min_points < 2:
            raise CosimError(f"option 'min_points' = {min_points!r}: a centerline needs at least 2 points")
        net = read_net(net_file)
        # lane id -> (turn, controlled) for internal lanes, from the connections through them
        via_info: dict[str, tuple[int, bool]] = {}
        approach_tl: set[str] = set()
        for edge in net.getEdges(withInternal=False):
            for lane in edge.getLanes():
                for conn in lane.getOutgoing():
                    controlled = bool(conn.getTLSID())
                    if controlled:
                        approach_tl.add(lane.getID())
                    via = conn.getViaLaneID()
                    info = (turn_from_dir(conn.getDirection()), controlled)
                    seen = 0
                    while via and via not in via_info and seen < 8:  # follow internal chains
                        via_info[via] = info
                        seen += 1
                        try:
                            nxt = [c.getViaLaneID() for c in net.getLane(via).getOutgoing()]
                        except KeyError:
                            break
                        via = next((v for v in nxt if v), "")
        chunks, starts, ends, flags, owners, ids = [], [], [], [], [], []
        total = 0
        for edge in net.getEdges(withInternal=True):
            func = edge.getFunction()
            if func not in ("", "normal", "internal"):
                continue  # walking areas, crossings, connectors
            internal = func == "internal"
            for lane in edge.getLanes():
                if not lane.allows(vclass):
                    continue
                shape = np.asarray(lane.getShape(), dtype=np.float64)[:, :2]
                if shape.shape[0] < 2 or float(np.linalg.norm(np.diff(shape, axis=0), axis=1).sum()) < 1e-6:
                    continue
                lid = lane.getID()
                if internal:
                    turn, controlled = via_info.get(lid, (TURN_NONE, False))
                else:
                    turn, controlled = TURN_NONE, lid in approach_tl
                row = len(ids)
                ids.append(lid)
                line, bounds = _resample(shape, max_piece_length, spacing, min_points)
                chunks.append(line)
                for a, b in zip(bounds[:-1], bounds[1:]):
                    starts.append(total + a)
                    ends.append(total + b)
                    flags.append((internal, turn, controlled))
                    owners.append(row)
                total += line.shape[0]
        if not chunks:
            raise CosimError(f"{net_file}: the network has no lanes that {vclass!r} vehicles may use")
        pts = np.concatenate(chunks)
        start, end = np.array(starts, dtype=np.int64), np.array(ends, dtype=np.int64)
        # per-piece bounds over points start..end: reduceat over [start, end + 1)
        idx = np.stack([start, end + 1], axis=1).reshape(-1)
        padded = np.concatenate([pts, pts[-1:]])  # reduceat needs every index < len
        lo = np.minimum.reduceat(padded, idx, axis=0)[::2]
        hi = np.maximum.reduceat(padded, idx, axis=0)[::2]
        bbox = np.concatenate([lo - HALF_LANE_WIDTH, hi + HALF_LANE_WIDTH], axis=1)
        f = np.array(flags, dtype=np.int64)
        return cls(
            points=pts,
            piece_start=start,
            piece_end=end,
            bbox=bbox,
            is_intersection=f[:, 0].astype(bool),
            turn_direction=f[:, 1],
            traffic_control=f[:, 2].astype(bool),
            lane_index=np.array(owners, dtype=np.int64),
            lane_ids=tuple(ids),
        )

    def select(self, xy: np.ndarray, half_size: float = LOCAL_RADIUS) -> np.ndarray:
        """Indices (sorted) of pieces whose widened bounding box overlaps the square of
        half-size ``half_size`` around any point of ``xy`` [Q, 2]."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        if xy.shape[0] == 0:
            return np.zeros(0, dtype=np.int64)
        lo = xy.min(axis=0) - half_size
        hi = xy.max(axis=0) + half_size
        b = self.bbox
        # prefilter against the union box, then test each point's square
        cand = np.nonzero((b[:, 0] <= hi[0]) & (b[:, 2] >= lo[0]) & (b[:, 1] <= hi[1]) & (b[:, 3] >= lo[1]))[0]
        if cand.size == 0:
            return cand.astype(np.int64)
        bc = b[cand]  # [C, 4]
        qx, qy = xy[:, 0:1], xy[:, 1:2]  # [Q, 1]
        hit = (
            (bc[None, :, 0] <= qx + half_size)
            & (bc[None, :, 2] >= qx - half_size)
            & (bc[None, :, 1] <= qy + half_size)
            & (bc[None, :, 3] >= qy - half_size)
        ).any(axis=0)
        return cand[hit].astype(np.int64)

    def lanes(self, indices: Sequence[int] | np.ndarray) -> list[Lane]:
        """The selected pieces as :class:`fltp.model.Lane` objects; runs of consecutive pieces
        of one SUMO lane become one lane (their vectors are the pieces' vectors)."""
        idx = np.unique(np.asarray(indices, dtype=np.int64))
        if idx.size == 0:
            return []
        owner = self.lane_index[idx]
        # a run breaks where the next selected piece is not the next piece of the same lane
        brk = np.ones(idx.size, dtype=bool)
        brk[1:] = (np.diff(idx) != 1) | (np.diff(owner) != 0)
        first = np.flatnonzero(brk)
        last = np.concatenate([first[1:], [idx.size]]) - 1
        pts, ps, pe = self.points, self.piece_start, self.piece_end
        inter, turn, tl = self.is_intersection, self.turn_direction, self.traffic_control
        return [
            Lane(
                centerline=pts[ps[idx[a]] : pe[idx[b]] + 1],
                is_intersection=bool(inter[idx[a]]),
                turn_direction=int(turn[idx[a]]),
                traffic_control=bool(tl[idx[a]]),
            )
            for a, b in zip(first, last)
        ]

    def pieces_of(self, lane_id: str) -> np.ndarray:
        """Piece indices of one SUMO lane."""
        try:
            row = self.lane_ids.index(lane_id)
        except ValueError:
            raise CosimError(f"lane {lane_id!r} is not in the lane map (or passenger cars may not use it)") from None
        return np.nonzero(self.lane_index == row)[0]


def read_net(net_file: str | Path):  # -> sumolib.net.Net
    """sumolib's network reader with a clear error naming the file."""
    import sumolib

    path = Path(net_file)
    if not path.is_file():
        raise CosimError(f"{path}: no such SUMO network file")
    try:
        return sumolib.net.readNet(str(path), withInternal=True)
    except Exception as exc:  # sumolib raises SAX and assorted errors
        raise CosimError(f"{path}: not a readable SUMO network ({type(exc).__name__}: {exc})") from exc


def _resample(shape: np.ndarray, max_len: float, spacing: float, min_points: int) -> tuple[np.ndarray, list[int]]:
    """A polyline resampled for pieces of at most ``max_len`` with points at most ``spacing``
    apart; returns the points and the piece boundaries (point indices, shared by neighbours)."""
    seg = np.linalg.norm(np.diff(shape, axis=0), axis=1)
    keep = np.concatenate([[True], seg > 1e-9])
    shape = shape[keep]
    seg = seg[seg > 1e-9]
    s = np.concatenate([[0.0], np.cumsum(seg)])
    total = float(s[-1])
    count = max(1, int(np.ceil(total / max_len - 1e-9)))
    per = max(min_points - 1, int(np.ceil(total / count / spacing - 1e-9)))  # vectors per piece
    t = np.linspace(0.0, total, count * per + 1)
    line = np.stack([np.interp(t, s, shape[:, 0]), np.interp(t, s, shape[:, 1])], axis=1)
    return line, [i * per for i in range(count + 1)]
