"""TopDownRenderer: pixels where the geometry says, levels at the overpass, shapes and dtypes.

Pixel positions are computed from the view configuration (``ViewConfig.pixel_of``), not from
the renderer: a point ``forward`` m ahead and ``left`` m to the left of the ego centre is at
column ``41.5 - 2.1 * left`` and row ``62.5 - 2.1 * forward`` in the default 84 x 84 view.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import cv2
import numpy as np
import pytest
from numpy.typing import NDArray

from sumo_rl_drive.render import (
    DEFAULT_VIEW,
    GRAY,
    NAVIGATION_VIEW,
    RGB,
    TopDownRenderer,
    VehicleKind,
    Vehicles,
    world_to_pixel_matrix,
)
from sumo_rl_drive.road import SumoRoadMap

MARKING_MIN = (GRAY.road + GRAY.marking) / 2  # at least halfway from road grey to white
VIEW = DEFAULT_VIEW
PPM = VIEW.pixels_per_metre
EGO_ROWS = slice(55, 71)  # rows the ego box (4.72 m long at 62.5 +- 4.96 px) may touch


def col_of(left: float) -> float:
    return VIEW.pixel_of(0.0, left)[0]


def row_of(forward: float) -> float:
    return VIEW.pixel_of(forward, 0.0)[1]


def not_ego_rows(img: NDArray[np.uint8]) -> NDArray[np.uint8]:
    keep = np.ones(img.shape[0], dtype=bool)
    keep[EGO_ROWS] = False
    return img[keep]


def band(img: NDArray[np.uint8], col: float) -> NDArray[np.uint8]:
    """Per-row maximum over the three columns around sub-pixel column ``col``."""
    c = round(col)
    return img[:, c - 1 : c + 2].max(axis=1)


def lane_point(road_map: SumoRoadMap, lane_id: str, s: float) -> tuple[float, float, float, float]:
    """(x, y, yaw, z) at ``s`` [m] along a lane's centre line."""
    x, y, z = road_map.point_at(lane_id, s)
    x1, y1, _ = road_map.point_at(lane_id, s + 0.5)
    x0, y0, _ = road_map.point_at(lane_id, s - 0.5)
    return x, y, math.atan2(y1 - y0, x1 - x0), z


def crossing(road_map: SumoRoadMap, a: str, b: str) -> tuple[float, float]:
    """Where the centre lines of lanes ``a`` and ``b`` cross [m]."""
    pa, pb = road_map.lane(a).shape[:, :2], road_map.lane(b).shape[:, :2]
    for i in range(len(pa) - 1):
        for j in range(len(pb) - 1):
            r, t = pa[i + 1] - pa[i], pb[j + 1] - pb[j]
            den = r[0] * t[1] - r[1] * t[0]
            if abs(den) < 1e-12:
                continue
            d = pb[j] - pa[i]
            u = (d[0] * t[1] - d[1] * t[0]) / den
            w = (d[0] * r[1] - d[1] * r[0]) / den
            if 0 <= u <= 1 and 0 <= w <= 1:
                p = pa[i] + u * r
                return float(p[0]), float(p[1])
    raise AssertionError(f"{a} and {b} do not cross")


def arc_length_at(road_map: SumoRoadMap, lane_id: str, xy: tuple[float, float]) -> float:
    """Arc length [m] along a lane of its centre-line point nearest ``xy``."""
    shape = road_map.lane(lane_id).shape[:, :2]
    seg = np.diff(shape, axis=0)
    ln = np.linalg.norm(seg, axis=1)
    cum = np.concatenate([[0.0], np.cumsum(ln)])
    rel = np.asarray(xy) - shape[:-1]
    t = np.clip(np.sum(rel * seg, axis=1) / ln**2, 0.0, 1.0)
    k = int(np.argmin(np.linalg.norm(rel - t[:, None] * seg, axis=1)))
    return float(cum[k] + t[k] * ln[k])


def pixel_of_world(pose: Sequence[float], xy: Sequence[float]) -> tuple[int, int]:
    """(row, col) of the pixel containing world point ``xy`` for an ego at ``pose``."""
    m = world_to_pixel_matrix(pose[0], pose[1], pose[2], PPM, *VIEW.ego_pixel)
    u, v = m[:, :2] @ np.asarray(xy) + m[:, 2]
    return round(v), round(u)


# ------------------------------------------------------------------------- (d) shapes, dtypes
def test_observation_and_frame_shapes(highway_renderer: TopDownRenderer) -> None:
    pose = lane_point(highway_renderer.road_map, "east_2_1", 100.0)  # type: ignore[arg-type]
    obs = highway_renderer.observation(pose)
    assert obs.shape == (1, 84, 84)
    assert obs.dtype == np.uint8
    rgb = highway_renderer.frame(pose)
    assert rgb.shape == (480, 480, 3)
    assert rgb.dtype == np.uint8
    assert highway_renderer.frame(pose, size=(240, 320)).shape == (240, 320, 3)
    nav = TopDownRenderer(highway_renderer.road_map, view=NAVIGATION_VIEW)
    assert nav.observation(pose).shape == (1, 84, 84)
    # the same inputs give the same pixels (determinism of observations)
    assert np.array_equal(highway_renderer.observation(pose), obs)
    # (x, y, yaw) without z is the ground level
    assert np.array_equal(
        highway_renderer.observation(pose[:3]), highway_renderer.observation((*pose[:3], 0.0))
    )


# ------------------------------------------------------------------------- (a) markings
def test_markings_of_the_rightmost_lane(straights_renderer: TopDownRenderer) -> None:
    """Ego on lane 0 of ``south`` (3.5 m lanes along y = -12.25 + 3.5 i, eastwards)."""
    lane = straights_renderer.road_map.lane("south_0")
    half = lane.width / 2
    y = float(lane.shape[0, 1])
    img = straights_renderer.observation((1000.0, y, 0.0, 0.0))[0]
    right, left = band(img, col_of(-half)), band(img, col_of(half))
    # solid road edge on the right: every row
    assert (right >= MARKING_MIN).all()
    # dashed line to lane 1 on the left: 3 m dashes, 6 m gaps over the 40 m view
    dashed = left >= MARKING_MIN
    assert 0.2 < dashed.mean() < 0.6
    runs = np.count_nonzero(np.diff(dashed.astype(int)) == 1) + int(dashed[0])
    assert 3 <= runs <= 6
    # the lane interior (more than 1 m from both edges' line centres) is plain road
    inner = np.arange(math.ceil(col_of(half - 1.0)), math.floor(col_of(-half + 1.0)) + 1)
    assert len(inner) >= 3
    assert (not_ego_rows(img[:, inner]) == GRAY.road).all()
    # beyond the road edge: off-road
    assert (img[:, round(col_of(-half - 2.0))] == GRAY.off_road).all()


def test_markings_of_the_leftmost_lane(straights_renderer: TopDownRenderer) -> None:
    """Lane 3's left edge is the centre line shared with ``-south``: solid."""
    lane = straights_renderer.road_map.lane("south_3")
    half = lane.width / 2
    img = straights_renderer.observation((1000.0, float(lane.shape[0, 1]), 0.0, 0.0))[0]
    assert (band(img, col_of(half)) >= MARKING_MIN).all()
    right = band(img, col_of(-half)) >= MARKING_MIN
    assert 0.2 < right.mean() < 0.6
    # the opposite carriageway starts beyond the centre line: road, not off-road
    assert (img[:, round(col_of(half + 1.75))] >= GRAY.road).all()


def test_heading_turns_the_picture(straights_renderer: TopDownRenderer) -> None:
    """Driving west on ``-south``: its rightmost lane's solid edge is again on the right."""
    lane = straights_renderer.road_map.lane("-south_0")
    assert lane.shape[-1, 0] < lane.shape[0, 0]  # runs west
    half = lane.width / 2
    img = straights_renderer.observation((1000.0, float(lane.shape[0, 1]), math.pi, 0.0))[0]
    assert (band(img, col_of(-half)) >= MARKING_MIN).all()
    assert 0.2 < (band(img, col_of(half)) >= MARKING_MIN).mean() < 0.6


# ------------------------------------------------------------------------- (b) vehicles
def test_vehicle_ahead_in_the_right_rows_and_columns(straights_renderer: TopDownRenderer) -> None:
    y = float(straights_renderer.road_map.lane("south_1").shape[0, 1])
    length, width = 4.5, 1.8
    cars = Vehicles.of(
        x=[1020.0, 1010.0, 1015.0],
        y=[y, y + 3.5, y - 3.5],
        yaw=0.0,
        length=[length, length, 1.0],
        width=[width, width, 1.0],
        kind=[VehicleKind.VEHICLE, VehicleKind.VEHICLE, VehicleKind.OBSTACLE],
    )
    img = straights_renderer.observation((1000.0, y, 0.0, 0.0), cars)[0]
    is_car = img == GRAY.vehicle
    # the car 20 m ahead in the ego lane
    top, bottom = row_of(20.0 + length / 2), row_of(20.0 - length / 2)
    left, right = col_of(width / 2), col_of(-width / 2)
    rows = np.flatnonzero(is_car[:, 41] & is_car[:, 42])
    rows = rows[rows < 40]
    assert abs(rows.min() - top) <= 1.0
    assert abs(rows.max() - bottom) <= 1.0
    cols = np.flatnonzero(is_car[round(row_of(20.0))])
    cols = cols[cols > 36]
    assert abs(cols.min() - left) <= 1.0
    assert abs(cols.max() - right) <= 1.0
    assert is_car[
        math.ceil(top) + 1 : math.floor(bottom), math.ceil(left) + 1 : math.floor(right)
    ].all()
    # the car 10 m ahead in the lane to the left, the obstacle 15 m ahead in the lane to the right
    assert img[round(row_of(10.0)), round(col_of(3.5))] == GRAY.vehicle
    assert img[round(row_of(15.0)), round(col_of(-3.5))] == GRAY.obstacle
    # the ego
    assert img[62, 41] == GRAY.ego


def test_vehicle_ahead_when_the_ego_is_turned(highway_renderer: TopDownRenderer) -> None:
    pose = lane_point(highway_renderer.road_map, "east_2_1", 150.0)  # type: ignore[arg-type]
    x, y, yaw, z = pose
    ahead = Vehicles.of(x + 20 * math.cos(yaw), y + 20 * math.sin(yaw), yaw, z=z)
    img = highway_renderer.observation(pose, ahead)[0]
    r = round(row_of(20.0))
    assert (img[r - 3 : r + 4, 41:43] == GRAY.vehicle).all()
    assert (img[r - 3 : r + 4, 36] != GRAY.vehicle).all()
    # the same box given as an (N, 5) array
    raw = np.array([[x + 20 * math.cos(yaw), y + 20 * math.sin(yaw), yaw, 4.5, 1.8]])
    assert np.array_equal(
        highway_renderer.observation(pose, raw), highway_renderer.observation(pose, ahead)
    )


def test_observation_is_the_static_crop_plus_boxes(highway_renderer: TopDownRenderer) -> None:
    """Without vehicles the observation is one warpAffine of the cached layer, plus the ego."""
    pose = lane_point(highway_renderer.road_map, "west_2_0", 80.0)  # type: ignore[arg-type]
    obs = highway_renderer.observation(pose)[0]
    layer = highway_renderer.layer(highway_renderer.level_of(pose[3]))
    crop = cv2.warpAffine(layer.image, highway_renderer.crop_matrix(pose), (84, 84))
    differ = obs != crop
    assert (obs[differ] == GRAY.ego).all()
    rows, cols = np.nonzero(differ)
    assert rows.min() >= 57 and rows.max() <= 68 and cols.min() >= 39 and cols.max() <= 44


# ------------------------------------------------------------------------- (c) the overpass
@pytest.fixture(scope="module")
def overpass(highway: SumoRoadMap) -> dict[str, object]:
    """The point where ``underpass_0`` and ``bridge_0`` cross, and poses 8 m before it."""
    p = crossing(highway, "underpass_0", "bridge_0")
    s_u = arc_length_at(highway, "underpass_0", p)
    s_b = arc_length_at(highway, "bridge_0", p)
    return {
        "p": p,
        "s_under": s_u,
        "s_bridge": s_b,
        "under": lane_point(highway, "underpass_0", s_u - 8.0),
        "bridge": lane_point(highway, "bridge_0", s_b - 8.0),
    }


@pytest.mark.parametrize("road", ["under", "bridge"])
def test_own_level_on_top_at_the_overpass(
    highway_renderer: TopDownRenderer, overpass: dict[str, object], road: str
) -> None:
    pose = overpass[road]
    assert isinstance(pose, tuple)
    assert (pose[3] >= 1.0) == (road == "bridge")
    half = 2.0  # highway lanes are 4 m wide
    img = highway_renderer.observation(pose)[0]
    inner = np.arange(math.ceil(col_of(half - 1.0)), math.floor(col_of(-half + 1.0)) + 1)
    # straight ahead along the ego lane: only road, across the whole crossing (no edge lines,
    # rails or markings of the other level cut across)
    assert (not_ego_rows(img[:, inner]) == GRAY.road).all()
    # the ego road's own solid right edge runs on through the crossing
    assert (band(img, col_of(-half)) >= MARKING_MIN).all()
    # the same place seen from the other level: the other road's markings cut across
    other_z = 0.0 if road == "bridge" else 8.0
    seen_from_other = highway_renderer.observation((*pose[:3], other_z))[0]
    assert (not_ego_rows(seen_from_other[:, inner]) >= MARKING_MIN).any()


def _off_own_level(road_map: SumoRoadMap, lane: str, s0: float, z_own: float) -> tuple[float, ...]:
    """A point of ``lane`` 14 m from ``s0`` that lies off the road surface of level ``z_own``."""
    for ds in (14.0, -14.0):
        q = lane_point(road_map, lane, s0 + ds)
        if not road_map.on_road(np.array([q[:2]]), z=z_own)[0]:
            return q
    raise AssertionError("no point beside the other road")


@pytest.mark.parametrize("road", ["under", "bridge"])
def test_other_level_vehicles_go_under_the_ego_level(
    highway_renderer: TopDownRenderer, highway: SumoRoadMap, overpass: dict[str, object], road: str
) -> None:
    pose = overpass[road]
    assert isinstance(pose, tuple)
    p = overpass["p"]
    assert isinstance(p, tuple)
    if road == "under":  # traffic on the bridge overhead
        other_lane, s_other, z_other, z_own = "bridge_0", overpass["s_bridge"], 8.0, 0.0
    else:  # traffic on the underpass below
        other_lane, s_other, z_other, z_own = "underpass_0", overpass["s_under"], 0.0, 8.0
    assert isinstance(s_other, float)
    overhead = lane_point(highway, other_lane, s_other)  # right above / below the ego lane
    beside = _off_own_level(highway, other_lane, s_other, z_own)
    boxes = [overhead, beside]
    cars = Vehicles.of(
        [q[0] for q in boxes], [q[1] for q in boxes], [q[2] for q in boxes], z=[z_other, z_other]
    )
    img = highway_renderer.observation(pose, cars)[0]
    r, c = pixel_of_world(pose, overhead[:2])
    assert img[r, c] == GRAY.road  # hidden under the ego's road
    r2, c2 = pixel_of_world(pose, beside[:2])
    assert img[r2, c2] == GRAY.vehicle  # beside the ego's road: visible
    # without z every box counts as on the ego's level and is drawn on top
    flat = highway_renderer.observation(pose, cars.data[:, :5])[0]
    assert flat[r, c] == GRAY.vehicle


# ------------------------------------------------------------------------- (e) unmarked roads
def test_unmarked_road_has_no_markings(rural: SumoRoadMap) -> None:
    lane = rural.lane("J00_J01_0")
    assert not lane.markings
    r = TopDownRenderer(rural)
    x = float(lane.shape[0, 0])
    img = r.observation((x, 60.0, math.pi / 2, 0.0))[0]
    outside_ego = not_ego_rows(img)
    assert not (outside_ego >= MARKING_MIN).any()
    # the road itself is there: both lanes of the two-way road, 3 m each
    assert (outside_ego[:, round(col_of(0.0))] == GRAY.road).all()
    assert (outside_ego[:, round(col_of(3.0))] == GRAY.road).all()
    # a marked road of the same map, for contrast
    marked = rural.lane("J01_J11_0")
    assert marked.markings
    pose = lane_point(rural, "J01_J11_0", 60.0)
    assert (not_ego_rows(r.observation(pose)[0]) >= MARKING_MIN).any()


# ------------------------------------------------------------------------- RGB frames
def test_frame_colours(straights_renderer: TopDownRenderer) -> None:
    y = float(straights_renderer.road_map.lane("south_1").shape[0, 1])
    cars = Vehicles.of(
        [1020.0, 1015.0], [y, y - 3.5], 0.0, length=[4.5, 1.0], width=[1.8, 1.0], kind=[0, 1]
    )
    route = np.array([[1000.0, y], [1013.0, y]])
    target = (1000.0 + 25.0, y)
    rgb = straights_renderer.frame((1000.0, y, 0.0, 0.0), cars, route=route, target=target)
    ppm, cx, cy = VIEW.fit(480, 480)

    def at(forward: float, left: float) -> tuple[int, ...]:
        return tuple(int(v) for v in rgb[round(cy - forward * ppm), round(cx - left * ppm)])

    assert at(0.0, 0.0) == RGB.ego
    assert at(20.0, 0.0) == RGB.vehicle
    assert at(15.0, -3.5) == RGB.obstacle
    assert at(8.0, 0.0) == RGB.route
    assert at(25.0 + 1.5, 0.0) == RGB.target  # on the ring, 1.5 m from the target
    assert at(3.0, -5.0) == RGB.road  # lane 0, clear of the route
    assert at(10.0, -10.0) == RGB.off_road  # beyond the road edge (y < -14)


@pytest.mark.parametrize(("road", "surface"), [("under", RGB.road), ("bridge", RGB.raised_road)])
def test_frame_shows_the_own_level_on_top(
    highway_renderer: TopDownRenderer,
    overpass: dict[str, object],
    road: str,
    surface: tuple[int, ...],
) -> None:
    pose = overpass[road]
    assert isinstance(pose, tuple)
    rgb = highway_renderer.frame(pose)
    ppm, cx, cy = VIEW.fit(480, 480)
    ahead = rgb[round(cy - 8.0 * ppm) - 20 : round(cy - 8.0 * ppm) + 20, round(cx)]
    assert (ahead == np.array(surface, dtype=np.uint8)).all(axis=1).all()


def test_box_corner_pixels_compiled_python_and_geometry_agree() -> None:
    """The corner pixels of vehicle boxes: the numba-compiled loop and the same loop in Python
    give identical numbers, and both are Box2D's corners through the affine map."""
    from sumo_rl_drive.render import renderer as r
    from sumo_rl_drive.vehicle.geometry import Box2D

    rng = np.random.default_rng(8)
    data = np.column_stack(
        [
            rng.uniform(-500.0, 500.0, 200),
            rng.uniform(-500.0, 500.0, 200),
            rng.uniform(-math.pi, math.pi, 200),
            rng.uniform(1.0, 12.0, 200),
            rng.uniform(0.5, 3.0, 200),
        ]
    )
    a = (2.1, -0.4, 42.0, 0.4, 2.1, -7.5)
    compiled = r._corners_px(data, *a, 16.0)
    python = r._box_corners(data, *a, 16.0)
    assert np.array_equal(compiled, python)
    for row, got in zip(data, python, strict=True):
        corners = Box2D(*row).corners()  # front-right, front-left, rear-left, rear-right
        want = (
            np.column_stack([corners @ [a[0], a[1]] + a[2], corners @ [a[3], a[4]] + a[5]]) * 16.0
        )
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-8)
