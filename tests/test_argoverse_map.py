"""The v1.1 vector map reader and the lane query, checked by hand on tiny maps."""

from __future__ import annotations

import numpy as np
import pytest
from argoverse_fixtures import FixtureLane, grid_lanes, write_map
from fltp.fl.experiments.data import MapError, hallucinated_boxes, load_city_map
from fltp.model import TURN_LEFT, TURN_NONE, TURN_RIGHT


def _line(x0, y0, x1, y1, n=3):
    return np.stack([np.linspace(x0, x1, n), np.linspace(y0, y1, n)], 1)


# query point (100, 100): the query box is [50, 150] x [50, 150]
TINY = [
    FixtureLane(1, _line(20, 65, 40, 65), box=(10.0, 60.0, 50.0, 70.0)),  # touches x = 50
    FixtureLane(2, _line(20, 65, 40, 65), box=(10.0, 60.0, 49.999, 70.0)),  # just short of it
    FixtureLane(3, _line(90, 90, 110, 90), box=(90.0, 88.0, 110.0, 92.0), turn_direction="LEFT"),  # inside
    FixtureLane(4, _line(0, 100, 200, 100), box=(0.0, 98.0, 200.0, 102.0), is_intersection=True),  # spans x
    FixtureLane(5, _line(120, 160, 130, 160), box=(120.0, 150.0, 130.0, 170.0), traffic_control=True),  # touches y = 150
    FixtureLane(6, _line(300, 300, 310, 300), box=(300.0, 298.0, 310.0, 302.0)),  # far
    FixtureLane(7, _line(40, 40, 160, 160), box=(40.0, 40.0, 160.0, 160.0), turn_direction="RIGHT"),  # engulfs
    FixtureLane(8, _line(151, 60, 170, 60), box=(150.001, 58.0, 170.0, 62.0)),  # just past x = 150
]


@pytest.fixture
def tiny_map(tmp_path):
    write_map(tmp_path, "PIT", TINY, seed=3)
    return load_city_map(tmp_path, "PIT")


def test_lane_query_touching_boxes_and_table_order(tiny_map):
    got = tiny_map.lane_ids_in_xy_bbox(100.0, 100.0, 50.0)
    assert sorted(got) == [1, 3, 4, 5, 7]
    rows = {int(i): r for r, i in enumerate(tiny_map.lane_ids)}
    assert got == sorted(got, key=rows.get)  # table-row order, as the official API returns
    assert tiny_map.box_source == "table"


def _official_overlap(boxes, q):
    """The official API's overlap test, written out: either end inside, or the query inside."""
    x1, y1, x2, y2 = boxes.T
    xin = ((q[0] <= x2) & (x2 <= q[2])) | ((q[0] <= x1) & (x1 <= q[2])) | ((x1 <= q[0]) & (q[2] <= x2))
    yin = ((q[1] <= y2) & (y2 <= q[3])) | ((q[1] <= y1) & (y1 <= q[3])) | ((y1 <= q[1]) & (q[3] <= y2))
    return np.flatnonzero(xin & yin)


def test_lane_query_matches_the_official_overlap_rule_on_random_boxes(tmp_path):
    rng = np.random.default_rng(0)
    lo = rng.integers(0, 400, size=(500, 2)).astype(float)
    hi = lo + rng.integers(0, 60, size=(500, 2))
    lanes = [FixtureLane(10 + k, _line(*lo[k], *hi[k]), box=(*lo[k], *hi[k])) for k in range(500)]
    write_map(tmp_path, "MIA", lanes, seed=1)
    city = load_city_map(tmp_path, "MIA")
    for q in rng.integers(0, 400, size=(200, 2)).astype(np.float32):  # integer points: many touches
        box = np.concatenate([q - np.float32(50), q + np.float32(50)]).astype(np.float64)
        assert city.lane_rows_near(q[None]).tolist() == _official_overlap(city.boxes, box).tolist()
    pts = rng.uniform(0, 400, size=(7, 2)).astype(np.float32)
    union = sorted({int(r) for p in pts for r in city.lane_rows_near(p[None])})
    assert city.lane_rows_near(pts).tolist() == union


def test_query_bounds_are_float32_like_hivt(tiny_map):
    x = 100.000000001  # float32(x) == 100.0, so x - 50 rounds onto lane 1's edge at 50
    assert np.float32(x) == np.float32(100.0)
    row1 = int(np.flatnonzero(tiny_map.lane_ids == 1)[0])
    assert row1 in tiny_map.lane_rows_near(np.array([[x, 100.0]], dtype=np.float32))
    assert row1 not in tiny_map.lane_rows_near(np.array([[x, 100.0]], dtype=np.float64))


def test_lane_features_and_heights(tmp_path):
    write_map(tmp_path, "PIT", TINY, heights=True)
    city = load_city_map(tmp_path, "PIT")
    assert city.lane(3).turn_direction == TURN_LEFT and city.lane(7).turn_direction == TURN_RIGHT
    assert city.lane(1).turn_direction == TURN_NONE
    assert city.lane(4).is_intersection and not city.lane(1).is_intersection
    assert city.lane(5).traffic_control and not city.lane(3).traffic_control
    assert city.lane(4).centerline.shape == (3, 2)  # heights dropped
    np.testing.assert_array_equal(city.lane(4).centerline, [[0, 100], [100, 100], [200, 100]])


def test_lane_ids_are_per_city(tmp_path):
    write_map(tmp_path, "PIT", [FixtureLane(7, _line(0, 0, 10, 0))])
    write_map(tmp_path, "MIA", [FixtureLane(7, _line(500, 500, 500, 520))])
    pit, mia = load_city_map(tmp_path, "PIT"), load_city_map(tmp_path, "MIA")
    assert pit.lane_ids_in_xy_bbox(5.0, 0.0) == [7] and mia.lane_ids_in_xy_bbox(5.0, 0.0) == []
    assert mia.lane_ids_in_xy_bbox(500.0, 510.0) == [7]
    assert pit.lane(7).centerline[0, 0] == 0.0 and mia.lane(7).centerline[0, 0] == 500.0


def test_boxes_from_centerlines_when_the_table_is_absent(tmp_path):
    np.testing.assert_allclose(hallucinated_boxes([_line(0, 0, 10, 0)]), [[0, -1.9, 10, 1.9]])
    np.testing.assert_allclose(hallucinated_boxes([_line(5, 0, 5, -8)]), [[3.1, -8, 6.9, 0]])
    lanes = grid_lanes(extent=100.0, seed=2)
    write_map(tmp_path / "with", "PIT", lanes, table=True)
    write_map(tmp_path / "without", "PIT", lanes, table=False)
    a, b = load_city_map(tmp_path / "with", "PIT"), load_city_map(tmp_path / "without", "PIT")
    assert b.box_source == "centerlines" and b.num_lanes == a.num_lanes
    order = np.argsort(a.lane_ids)
    np.testing.assert_array_equal(a.lane_ids[order], b.lane_ids)
    np.testing.assert_allclose(a.boxes[order], b.boxes, atol=1e-9)
    assert sorted(a.lane_ids_in_xy_bbox(30.0, 40.0)) == sorted(b.lane_ids_in_xy_bbox(30.0, 40.0))


def test_map_errors_name_the_file_and_the_fix(tmp_path):
    with pytest.raises(FileNotFoundError, match="vector_map.xml"):
        load_city_map(tmp_path, "PIT")
    with pytest.raises(MapError, match="unknown city 'NYC'"):
        load_city_map(tmp_path, "NYC")
    write_map(tmp_path, "PIT", TINY)
    (tmp_path / "PIT_10314_tableidx_to_laneid_map.json").unlink()
    with pytest.raises(MapError, match="tableidx_to_laneid_map.json: missing while .*delete both"):
        load_city_map(tmp_path, "PIT")
    bad = [FixtureLane(1, _line(0, 0, 1, 1), turn_direction="UTURN")]
    write_map(tmp_path, "MIA", bad)
    with pytest.raises(MapError, match="MIA_10316_vector_map.xml: lane 1: tag 'turn_direction' is 'UTURN'"):
        load_city_map(tmp_path, "MIA")
    write_map(tmp_path, "MIA", [FixtureLane(1, _line(0, 0, 1, 1))])
    (tmp_path / "MIA_10316_tableidx_to_laneid_map.json").write_text('{"0": 99}')
    with pytest.raises(MapError, match="lane id.*99.*not lanes of the MIA vector map"):
        load_city_map(tmp_path, "MIA")
