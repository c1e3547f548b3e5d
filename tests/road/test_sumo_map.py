"""Road geometry against libsumo's own answers and against the map's design."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from sumo_rl_drive.road import LaneChange, Marking, SumoRoadMap, circle_curvature
from sumo_rl_drive.sim import SumoSession, UnknownIdError


@pytest.fixture(scope="module")
def eight() -> SumoRoadMap:
    return SumoRoadMap.from_network("highway_eight")


@pytest.fixture(scope="module")
def rural() -> SumoRoadMap:
    return SumoRoadMap.from_network("rural_junctions")


def test_cached_per_file(eight: SumoRoadMap) -> None:
    assert SumoRoadMap.from_network("highway_eight") is eight


def test_circle_curvature_sign_and_value() -> None:
    r = 50.0
    pts = [(r * math.cos(a), r * math.sin(a)) for a in (-0.2, 0.0, 0.2)]  # counter-clockwise
    assert circle_curvature(*pts) == pytest.approx(1 / r)
    assert circle_curvature(*reversed(pts)) == pytest.approx(-1 / r)
    assert circle_curvature((0, 0), (1, 0), (2, 0)) == 0.0


CASES = [
    ("east_1_1", 60.0, 0.8),  # a 170 m right curve
    ("east_1_0", 100.0, -1.1),
    ("west_2_2", 50.0, 1.3),  # a 150 m left curve
    ("-west_2_0", 120.0, -0.4),
    ("bridge_0", 300.0, 0.5),  # on the ramp of the overpass
    ("underpass_2", 200.0, -1.7),  # straight
]


def test_offset_agrees_with_libsumo(eight: SumoRoadMap) -> None:
    with SumoSession("highway_eight") as s:
        e = s.engine
        e.add_vehicle("probe", ["east_1"], lane=1, pos=20.0)
        e.step()
        s.call("vehicle", "setSpeedMode", "probe", 0)
        for lane_id, pos, off in CASES:
            lane = eight.lanes[lane_id]
            x, y, _ = eight.point_at(lane_id, pos)
            yaw = eight.locate(x, y, yaw=None).lane_yaw
            px, py = x - off * math.sin(yaw), y + off * math.cos(yaw)
            angle = 90.0 - math.degrees(yaw)
            s.call("vehicle", "moveToXY", "probe", lane.road, lane.index, px, py, angle, 2)
            e.step()
            assert s.call("vehicle", "getLaneID", "probe") == lane_id
            sx, sy = s.call("vehicle", "getPosition", "probe")
            ours = eight.locate(sx, sy, yaw=yaw)
            assert ours is not None and ours.lane == lane_id
            sumo = s.call("vehicle", "getLateralLanePosition", "probe")
            assert ours.offset == pytest.approx(sumo, abs=0.01), lane_id
            assert ours.offset == pytest.approx(off, abs=0.01)
            assert ours.heading_error == pytest.approx(0.0, abs=1e-6)


def test_heading_error_sign(eight: SumoRoadMap) -> None:
    x, y, _ = eight.point_at("underpass_1", 100.0)
    lane_yaw = eight.locate(x, y).lane_yaw
    left = eight.locate(x, y, yaw=lane_yaw + 0.1)
    assert left is not None and left.heading_error == pytest.approx(0.1)


@pytest.mark.parametrize(
    "lane_id, radius, sign",
    [("east_1_1", 170.0, -1), ("east_2_1", 270.0, -1), ("west_2_1", 150.0, 1)],
)
def test_curvature_on_the_arcs(eight: SumoRoadMap, lane_id: str, radius: float, sign: int) -> None:
    lane = eight.lanes[lane_id]
    # lanes of the forward direction lie right of the road centre line: lane 1 is 6 m off
    centre_radius = radius + sign * 6.0
    k = eight.curvature(lane_id, lane.length / 2)
    assert k == pytest.approx(sign / centre_radius, rel=0.02)


def test_curvature_continues_onto_the_next_lane(eight: SumoRoadMap) -> None:
    # at the very end of the bridge (straight) the point 20 m ahead is on the east_1 arc
    lane = eight.lanes["bridge_1"]
    assert abs(eight.curvature("bridge_1", lane.length / 2)) < 1e-6
    assert eight.curvature("bridge_1", lane.length - 1.0) < -1e-4


def test_overpass_level_and_direction(eight: SumoRoadMap) -> None:
    # the centre of the crossing, where the bridge is 8 m above the underpass
    up = eight.locate(0.0, 0.0, yaw=math.radians(45.0), z=8.0)
    down = eight.locate(0.0, 0.0, yaw=math.radians(135.0), z=0.0)
    assert up is not None and up.lane.startswith("bridge_")
    assert down is not None and down.lane.startswith("underpass_")
    # the wrong level finds nothing of the other road; the other direction its own lanes
    assert eight.locate(0.0, 0.0, yaw=math.radians(45.0), z=0.0).lane.startswith("-underpass")
    back = eight.locate(0.0, 0.0, yaw=math.radians(225.0), z=8.0)
    assert back is not None and back.lane.startswith("-bridge_")


def test_on_road(eight: SumoRoadMap, rural: SumoRoadMap) -> None:
    x, y, _ = eight.point_at("east_1_1", 50.0)
    pts = np.array([[x, y], [x + 100.0, y + 100.0], [2000.0, 2000.0]])
    assert eight.on_road(pts).tolist() == [True, False, False]
    # a junction's interior counts as road
    poly = rural.junction_polygons[0]
    assert rural.on_road(poly.mean(axis=0, keepdims=True)).tolist() == [True]
    # just outside the outer edge of the rightmost lane is off the road
    lane = eight.lanes["underpass_0"]
    x, y, _ = eight.point_at("underpass_0", 100.0)
    yaw = eight.locate(x, y).lane_yaw
    inside = (x + 1.9 * math.sin(yaw), y - 1.9 * math.cos(yaw))
    outside = (x + 2.1 * math.sin(yaw), y - 2.1 * math.cos(yaw))
    assert lane.width == 4.0
    assert eight.on_road(np.array([inside, outside])).tolist() == [True, False]


def test_lane_changes(eight: SumoRoadMap) -> None:
    assert eight.lane_change("east_1_1", "east_1_2") is LaneChange.LEFT
    assert eight.lane_change("east_1_1", "east_1_0") is LaneChange.RIGHT
    assert eight.lane_change("east_1_1", "east_1_1") is LaneChange.NONE
    # driving on to the next road is no lane change; changing while doing so is
    assert eight.lane_change("east_1_1", "east_2_1") is LaneChange.NONE
    assert eight.lane_change("east_1_1", "east_2_2") is LaneChange.LEFT
    assert eight.lane_change(None, "east_2_2") is LaneChange.NONE


def test_markings(eight: SumoRoadMap, rural: SumoRoadMap) -> None:
    assert eight.marking_between("east_1_0", "east_1_1") is Marking.DASHED
    assert eight.marking_right("east_1_0") is Marking.SOLID  # road edge
    assert eight.marking_left("east_1_2") is Marking.SOLID  # towards the other direction
    assert eight.marking_between("east_1_2", "-east_1_2") is Marking.SOLID
    assert rural.marking_right("J00_J01_0") is Marking.NONE  # flagged without markings
    assert rural.marking_between("J12_J22_0", "J12_J22_1") is Marking.DASHED


def test_unknown_lane(eight: SumoRoadMap) -> None:
    with pytest.raises(UnknownIdError, match="unknown lane 'east_1_9'"):
        eight.lane("east_1_9")


def test_locate_off_the_map(eight: SumoRoadMap) -> None:
    assert eight.locate(5000.0, 5000.0) is None


def _random_poses(road: SumoRoadMap, n: int, seed: int) -> list[tuple[float, float, float, float]]:
    """Points scattered around lane centres (x, y [m], yaw [rad], z [m])."""
    rng = np.random.default_rng(seed)
    lanes = [la for la in road.lanes.values() if not la.internal]
    out = []
    for _ in range(n):
        lane = lanes[int(rng.integers(len(lanes)))]
        s = float(rng.uniform(0.0, lane.length))
        x, y, z = road.point_at(lane.id, s)
        x2, y2, _ = road.point_at(lane.id, s + 1.0)
        yaw = math.atan2(y2 - y, x2 - x) + float(rng.normal(0.0, 0.3))
        out.append((x + float(rng.normal(0.0, 2.5)), y + float(rng.normal(0.0, 2.5)), yaw, z))
    return out


@pytest.mark.parametrize("name", ["highway_eight", "rural_junctions"])
def test_locate_is_the_nearest_lane_in_direction_and_level(name: str) -> None:
    """locate's per-cell arrays against a brute-force projection onto every lane segment."""
    road = SumoRoadMap.from_network(name)
    checked = 0
    for x, y, yaw, z in _random_poses(road, 300, seed=1):
        pose = road.locate(x, y, yaw=yaw, z=z)
        best: tuple[float, str] | None = None
        for lane in road.lanes.values():
            p = lane.shape
            for a, b in itertools.pairwise(p):
                d = b[:2] - a[:2]
                seg = math.hypot(*d)
                if seg < 1e-9 or math.cos(math.atan2(d[1], d[0]) - yaw) <= 0.0:
                    continue
                t = min(max(((x - a[0]) * d[0] + (y - a[1]) * d[1]) / seg, 0.0), seg)
                if abs(a[2] + t / seg * (b[2] - a[2]) - z) >= 3.0:
                    continue
                dist = math.hypot(x - a[0] - t * d[0] / seg, y - a[1] - t * d[1] / seg)
                if dist <= 8.0 and (best is None or dist < best[0]):
                    best = (dist, lane.id)
        if best is None:
            continue  # nothing within the grid's reach: locate may return None
        assert pose is not None
        assert pose.distance == pytest.approx(best[0], abs=1e-9)
        checked += 1
    assert checked > 250


def test_cross_section(eight: SumoRoadMap, rural: SumoRoadMap) -> None:
    # three 4 m lanes: from the middle one 6 m either way, from the right one 2 m and 10 m
    assert eight.cross_section("east_1_1") == (-6.0, 6.0)
    assert eight.cross_section("east_1_0") == (-2.0, 10.0)
    internal = next(la.id for la in rural.lanes.values() if la.internal)
    assert rural.cross_section(internal) is None


@pytest.mark.parametrize("name", ["highway_eight", "rural_junctions"])
def test_box_on_road_shortcut_agrees_with_the_corner_check(name: str) -> None:
    """With a lane pose box_on_road may skip the map query; it must never accept a body
    whose corners the drivable-area check puts off the road, and it agrees in all cases."""
    road = SumoRoadMap.from_network(name)
    length, width = 4.72, 1.85
    results = []
    for x, y, yaw, z in _random_poses(road, 400, seed=2):
        pose = road.locate(x, y, yaw=yaw, z=z)
        if pose is None:
            continue
        fast = road.box_on_road(x, y, yaw, length, width, pose, z)
        slow = road.box_on_road(x, y, yaw, length, width, None, z)
        results.append((fast, slow))
    assert all(slow for fast, slow in results if fast)
    assert [f for f, _ in results] == [s for _, s in results]
    assert 0 < sum(s for _, s in results) < len(results)  # both outcomes occur


def test_sampled_curvature_is_numpys_interpolation_of_the_profile(eight: SumoRoadMap) -> None:
    rng = np.random.default_rng(3)
    for lane in list(eight.lanes.values())[::5]:
        grid, values = eight._curvature_profile(lane.id, 20.0)
        for s in [-1.0, 0.0, lane.length, lane.length + 1.0, *rng.uniform(0.0, lane.length, 10)]:
            assert eight.curvature(lane.id, float(s)) == float(np.interp(s, grid, values))


@pytest.mark.parametrize("name", ["highway_eight", "rural_junctions"])
def test_compiled_locate_agrees_with_numpy(name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    """With numba, locate runs a compiled loop; its poses must equal the numpy path's."""
    from sumo_rl_drive.road import sumo_map

    if not sumo_map._nearest_kernel():
        pytest.skip("numba is not installed or SUMO_RL_DRIVE_JIT=0: only numpy runs")
    road = SumoRoadMap.from_network(name)
    rng = np.random.default_rng(4)
    lanes = list(road.lanes)
    queries = [
        (x, y, yaw, z, lanes[int(rng.integers(len(lanes)))] if i % 2 else None)
        for i, (x, y, yaw, z) in enumerate(_random_poses(road, 600, seed=5))
    ]
    compiled = [road.locate(x, y, yaw=yaw, z=z, prefer=p) for x, y, yaw, z, p in queries]
    compiled += [road.locate(x, y) for x, y, _, _, _ in queries[:100]]
    monkeypatch.setattr(sumo_map, "_NEAREST", False)
    plain = [road.locate(x, y, yaw=yaw, z=z, prefer=p) for x, y, yaw, z, p in queries]
    plain += [road.locate(x, y) for x, y, _, _, _ in queries[:100]]
    assert compiled == plain
    assert sum(p is None for p in plain) < len(plain) // 4


@pytest.mark.parametrize("name", ["highway_eight", "rural_junctions"])
def test_compiled_on_road_agrees_with_numpy(name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    from sumo_rl_drive.road import sumo_map

    if not sumo_map._within_kernel():
        pytest.skip("numba is not installed or SUMO_RL_DRIVE_JIT=0: only numpy runs")
    road = SumoRoadMap.from_network(name)
    poses = _random_poses(road, 2000, seed=6)
    xy = np.array([(x, y) for x, y, _, _ in poses])
    zs = [z for _, _, _, z in poses]
    compiled = [road.on_road(xy, z).tolist() for z in (None, 0.0, max(zs))]
    monkeypatch.setattr(sumo_map, "_WITHIN", False)
    plain = [road.on_road(xy, z).tolist() for z in (None, 0.0, max(zs))]
    assert compiled == plain
    assert 0 < sum(plain[0]) < len(xy)
