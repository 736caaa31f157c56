"""The Argoverse v1.1 HD vector map, read without argoverse-api, and the lane query HiVT uses.

Per city the map folder holds ``pruned_argoverse_{CITY}_{ID}_vector_map.xml`` (nodes, then one
``way`` per lane segment with its tags and centerline node refs) and the lane box table
``{CITY}_{ID}_halluc_bbox_table.npy`` (float64 rows xmin, ymin, xmax, ymax) with
``{CITY}_{ID}_tableidx_to_laneid_map.json`` (table row, as a string, to lane id).

:meth:`CityMap.lane_rows_near` selects what ``ArgoverseMap.get_lane_ids_in_xy_bbox(x, y,
city, 50)`` selects for HiVT: every lane whose table box overlaps the square of half size 50
around the point on both axes, touching included. Only lanes in the table can be selected,
as with the official API.

When both table files are absent the boxes are built from the centerlines instead: each
centerline point is moved half a lane width (1.9 m) to either side along the normal of the
local direction (a central difference of the neighbouring points), and the box bounds both
sides. These boxes reach 1.9 m across a lane but not past its ends, like the official table;
they can differ from it in the last centimetres, so the selection near a box's edge may too.
"""

from __future__ import annotations

import json
import logging
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Final

import numpy as np
import shapely
from fltp.model import TURN_LEFT, TURN_NONE, TURN_RIGHT, FltpError, Lane

log = logging.getLogger(__name__)

CITY_IDS: Final[Mapping[str, int]] = {"PIT": 10314, "MIA": 10316}
HALF_LANE_WIDTH: Final = 1.9  # m: the official lane polygons assume 3.8 m lanes
QUERY_HALF_SIZE: Final = 50.0  # m: HiVT's query box is [x - 50, x + 50] x [y - 50, y + 50]
TURN_CODES: Final[Mapping[str, int]] = {"NONE": TURN_NONE, "LEFT": TURN_LEFT, "RIGHT": TURN_RIGHT}
_REQUIRED_TAGS: Final = ("has_traffic_control", "turn_direction", "is_intersection")


class MapError(FltpError, ValueError):
    """A map file is missing a field or holds a bad value; the message names the file and the fix."""


def map_paths(map_dir: str | Path, city: str) -> tuple[Path, Path, Path]:
    """The vector map XML, the box table and the table's row-to-lane-id JSON of one city."""
    if city not in CITY_IDS:
        raise MapError(f"unknown city {city!r}: Argoverse v1.1 has {sorted(CITY_IDS)}")
    map_dir, cid = Path(map_dir), CITY_IDS[city]
    return (
        map_dir / f"pruned_argoverse_{city}_{cid}_vector_map.xml",
        map_dir / f"{city}_{cid}_halluc_bbox_table.npy",
        map_dir / f"{city}_{cid}_tableidx_to_laneid_map.json",
    )


@dataclass(eq=False)
class CityMap:
    """One city's lanes in table-row order, their boxes and a spatial index over the boxes."""

    city: str
    lane_ids: np.ndarray  # [K] int64
    boxes: np.ndarray  # [K, 4] float64: xmin, ymin, xmax, ymax
    lanes: list[Lane]  # [K] centerlines (world frame, float64) and flags
    box_source: str = "table"  # "table" or "centerlines"
    _tree: shapely.STRtree | None = field(default=None, repr=False)
    _row_of: dict[int, int] | None = field(default=None, repr=False)

    @property
    def num_lanes(self) -> int:
        return int(self.lane_ids.shape[0])

    def _index(self) -> shapely.STRtree:
        if self._tree is None:
            self._tree = shapely.STRtree(shapely.box(*self.boxes.T))
        return self._tree

    def rows_in_boxes(self, query: np.ndarray) -> np.ndarray:
        """Sorted table rows whose box overlaps (or touches) any of the ``query`` boxes [Q, 4]."""
        query = np.asarray(query, dtype=np.float64).reshape(-1, 4)
        if not query.shape[0] or not self.num_lanes:
            return np.zeros(0, dtype=np.int64)
        # an envelope query is an exact, touch-inclusive box overlap test in float64
        hits = self._index().query(shapely.box(*query.T))[1]
        return np.unique(hits).astype(np.int64)

    def lane_rows_near(self, points: np.ndarray, half_size: float = QUERY_HALF_SIZE) -> np.ndarray:
        """Sorted table rows of the lanes in the union of the squares around ``points`` [P, 2].

        The square's bounds are computed in the points' dtype: pass float32 points for HiVT's
        numbers (it queries with float32 positions, so ``x - 50`` is rounded to float32).
        """
        points = np.asarray(points).reshape(-1, 2)
        r = np.asarray(half_size, dtype=points.dtype)
        return self.rows_in_boxes(np.concatenate([points - r, points + r], axis=1))

    def lane_ids_in_xy_bbox(self, x: float, y: float, half_size: float = QUERY_HALF_SIZE) -> list[int]:
        """``ArgoverseMap.get_lane_ids_in_xy_bbox``: lane ids in table-row order."""
        rows = self.lane_rows_near(np.array([[x, y]]), half_size)
        return [int(i) for i in self.lane_ids[rows]]

    def lanes_at(self, rows: Iterable[int]) -> list[Lane]:
        return [self.lanes[int(r)] for r in rows]

    def lane(self, lane_id: int) -> Lane:
        """The lane with this id (ids are unique within a city only)."""
        if self._row_of is None:
            self._row_of = {int(i): r for r, i in enumerate(self.lane_ids)}
        try:
            return self.lanes[self._row_of[int(lane_id)]]
        except KeyError:
            raise KeyError(f"{self.city}: no lane {lane_id} in the lane table") from None


def _parse_bool(value: str | None, path: Path, lane_id: int, key: str) -> bool:
    if value == "True":
        return True
    if value == "False":
        return False
    raise MapError(f"{path}: lane {lane_id}: tag {key!r} is {value!r}, expected 'True' or 'False'; re-extract the map file")


def read_vector_map(path: str | Path) -> tuple[dict[int, Lane], set[int]]:
    """Lane id -> :class:`Lane` from one city's vector map XML (heights dropped), and the ids
    of the lanes left out because their centerline has fewer than two nodes (HiVT takes no
    lane vector from them either).
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: vector map not found; put the v1.1 map_files folder under the dataset root or pass its folder")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise MapError(f"{path}: not a readable vector map XML ({exc}); re-extract the map file") from exc
    node_index: dict[int, int] = {}
    xs: list[float] = []
    ys: list[float] = []
    ways: list[ET.Element] = []
    for child in root:
        if child.tag == "node":
            try:
                nid = int(child.attrib["id"])
                xs.append(float(child.attrib["x"]))
                ys.append(float(child.attrib["y"]))
            except (KeyError, ValueError) as exc:
                raise MapError(f"{path}: node {child.attrib}: needs integer 'id' and numeric 'x', 'y' ({exc})") from exc
            node_index[nid] = len(xs) - 1
        elif child.tag == "way":
            ways.append(child)
        else:
            raise MapError(f"{path}: unexpected element <{child.tag}>; a vector map holds only node and way elements")
    coords = np.stack([np.asarray(xs, dtype=np.float64), np.asarray(ys, dtype=np.float64)], axis=1) if xs else np.zeros((0, 2))
    if not np.isfinite(coords).all():
        raise MapError(f"{path}: a node's 'x' or 'y' is NaN or infinite; re-extract the map file")

    lanes: dict[int, Lane] = {}
    short: set[int] = set()
    for way in ways:
        try:
            lane_id = int(way.attrib["lane_id"])
        except (KeyError, ValueError) as exc:
            raise MapError(f"{path}: a way lacks an integer 'lane_id' attribute ({exc})") from exc
        if lane_id in lanes or lane_id in short:
            raise MapError(f"{path}: lane {lane_id} is defined twice; re-extract the map file")
        tags: dict[str, str] = {}
        refs: list[int] = []
        for element in way:
            if element.tag == "tag":
                tags.setdefault(element.attrib.get("k", ""), element.attrib.get("v", ""))
            elif element.tag == "nd":
                try:
                    refs.append(node_index[int(element.attrib["ref"])])
                except (KeyError, ValueError):
                    raise MapError(
                        f"{path}: lane {lane_id}: node ref {element.attrib.get('ref')!r} is not a node of the file"
                    ) from None
        for key in _REQUIRED_TAGS:
            if key not in tags:
                raise MapError(f"{path}: lane {lane_id}: tag {key!r} is missing; re-extract the map file")
        turn = tags["turn_direction"]
        if turn not in TURN_CODES:
            raise MapError(f"{path}: lane {lane_id}: tag 'turn_direction' is {turn!r}, expected NONE, LEFT or RIGHT")
        line = coords[refs]
        if line.shape[0] < 2:
            short.add(lane_id)
            continue
        lanes[lane_id] = Lane(
            centerline=line,
            is_intersection=_parse_bool(tags["is_intersection"], path, lane_id, "is_intersection"),
            turn_direction=TURN_CODES[turn],
            traffic_control=_parse_bool(tags["has_traffic_control"], path, lane_id, "has_traffic_control"),
        )
    if short:
        log.warning("%s: %d lane(s) with fewer than 2 centerline nodes left out (no lane vectors)", path, len(short))
    return lanes, short


def hallucinated_boxes(centerlines: Sequence[np.ndarray], half_width: float = HALF_LANE_WIDTH) -> np.ndarray:
    """[K, 4] boxes of each centerline widened by ``half_width`` to either side (see the module)."""
    boxes = np.empty((len(centerlines), 4))
    for k, line in enumerate(centerlines):
        line = np.asarray(line, dtype=np.float64)[:, :2]
        keep = np.ones(len(line), dtype=bool)
        keep[1:] = np.any(line[1:] != line[:-1], axis=1)  # repeated points have no direction
        line = line[keep]
        if len(line) < 2:
            boxes[k] = [line[0, 0], line[0, 1], line[0, 0], line[0, 1]]
            continue
        tangent = np.gradient(line, axis=0)
        norm = np.linalg.norm(tangent, axis=1, keepdims=True)
        normal = np.stack([-tangent[:, 1], tangent[:, 0]], axis=1) / np.where(norm > 0, norm, 1.0)
        sides = np.concatenate([line + half_width * normal, line - half_width * normal])
        boxes[k] = [*sides.min(axis=0), *sides.max(axis=0)]
    return boxes


def _read_table(
    city: str, npy: Path, js: Path, lanes: Mapping[int, Lane], short: set[int]
) -> tuple[np.ndarray, np.ndarray]:
    try:
        boxes = np.load(npy, allow_pickle=False)
    except (OSError, ValueError) as exc:
        raise MapError(f"{npy}: not a readable .npy box table ({exc}); re-extract it or delete both table files") from exc
    if boxes.ndim != 2 or boxes.shape[1] != 4 or not np.issubdtype(boxes.dtype, np.number):
        raise MapError(f"{npy}: the box table must be a numeric [K, 4] array, got {boxes.dtype} {boxes.shape}")
    boxes = boxes.astype(np.float64)
    if not np.isfinite(boxes).all() or (boxes[:, 0] > boxes[:, 2]).any() or (boxes[:, 1] > boxes[:, 3]).any():
        raise MapError(f"{npy}: box rows must be finite (xmin, ymin, xmax, ymax) with min <= max; re-extract it")
    try:
        table = json.loads(js.read_text())
        row_ids = {int(k): int(v) for k, v in table.items()}
    except (OSError, ValueError, AttributeError) as exc:
        raise MapError(f"{js}: not a JSON object of table row -> lane id ({exc}); re-extract it") from exc
    if sorted(row_ids) != list(range(len(boxes))):
        raise MapError(f"{js}: its rows do not match the {len(boxes)} rows of {npy.name}; re-extract both table files")
    lane_ids = np.array([row_ids[r] for r in range(len(boxes))], dtype=np.int64)
    unknown = [int(i) for i in lane_ids if int(i) not in lanes and int(i) not in short]
    if unknown:
        raise MapError(
            f"{js}: {len(unknown)} lane id(s) of the table (e.g. {unknown[0]}) are not lanes of the {city} vector map; "
            "use the table files that came with this map"
        )
    keep = np.array([int(i) in lanes for i in lane_ids], dtype=bool)  # short lanes add no vectors
    return lane_ids[keep], boxes[keep]


def load_city_map(map_dir: str | Path, city: str) -> CityMap:
    """Read one city's vector map and its lane box table (or build the boxes, see the module)."""
    xml, npy, js = map_paths(map_dir, city)
    lanes, short = read_vector_map(xml)
    if npy.exists() != js.exists():
        have, miss = (npy, js) if npy.exists() else (js, npy)
        raise MapError(f"{miss}: missing while {have.name} is present; restore it, or delete both to build the boxes from the centerlines")
    if npy.exists():
        lane_ids, boxes = _read_table(city, npy, js, lanes, short)
        source = "table"
    else:
        log.info("%s: no lane box table; building boxes from the centerlines (+-%.1f m)", city, HALF_LANE_WIDTH)
        lane_ids = np.array(sorted(lanes), dtype=np.int64)
        boxes = hallucinated_boxes([lanes[int(i)].centerline for i in lane_ids])
        source = "centerlines"
    return CityMap(city, lane_ids, boxes, [lanes[int(i)] for i in lane_ids], source)


def load_maps(map_dir: str | Path, cities: Iterable[str] = tuple(CITY_IDS)) -> dict[str, CityMap]:
    """The maps of ``cities`` (both v1.1 cities by default)."""
    return {city: load_city_map(map_dir, city) for city in cities}
