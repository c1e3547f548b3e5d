"""Staged collisions and near misses with real SUMO vehicles and obstacles."""

from __future__ import annotations

import math

import pytest

from sumo_rl_drive.road import SumoRoadMap
from sumo_rl_drive.sim import SumoSession
from sumo_rl_drive.vehicle.collision import CollisionKind, check_collision, neighbour_boxes
from sumo_rl_drive.vehicle.ego import EgoVehicle
from sumo_rl_drive.vehicle.geometry import Box2D, box_distance

LANE_WIDTH = 3.5  # long_straights


@pytest.fixture
def scene() -> tuple[SumoSession, EgoVehicle, SumoRoadMap]:
    road = SumoRoadMap.from_network("long_straights")
    with SumoSession("long_straights", seed=0) as s:
        ego = EgoVehicle("ego", road)
        ego.place("south_1", 500.0)
        lane, pos = ego.front_position()
        s.engine.add_ego("ego", lane, pos)
        yield s, ego, road


def _put(s: SumoSession, vid: str, x_rear: float, y: float) -> None:
    """Place a stopped vehicle on the south straight (eastbound) with its rear bumper at
    ``x_rear`` [m] and its centre line at ``y`` [m]."""
    if vid not in s.engine.vehicle_ids():
        s.engine.add_vehicle(vid, ["south"], lane=1, pos=10.0)
        s.call("vehicle", "setSpeedMode", vid, 0)
        s.call("vehicle", "setLaneChangeMode", vid, 0)
    s.call("vehicle", "setSpeed", vid, 0.0)
    length = s.call("vehicle", "getLength", vid)
    s.call("vehicle", "moveToXY", vid, "south", -1, x_rear + length, y, 90.0, 2)


def _check(s: SumoSession, ego: EgoVehicle, road: SumoRoadMap) -> tuple[object, Box2D]:
    step = s.engine.step_egos([ego.sumo_move()])
    report = step.egos["ego"]
    return check_collision(ego.footprint(), report.neighbours, road, ego.z), ego.footprint()


def _centre_y(lane: int) -> float:
    """Centre of lane ``lane`` (0 = rightmost) of the south straight's 4 eastbound lanes."""
    return -4 * LANE_WIDTH + LANE_WIDTH / 2 + LANE_WIDTH * lane


def _nearest_box(s: SumoSession, ego: EgoVehicle) -> Box2D:
    n = s.engine.nearby("ego", 30.0)
    centres, yaws = neighbour_boxes(n)
    i = 0
    return Box2D(centres[i, 0], centres[i, 1], yaws[i], n.length[i], n.width[i])


@pytest.mark.parametrize("gap, hit", [(-0.2, True), (0.3, False)])
def test_rear_end(
    scene: tuple[SumoSession, EgoVehicle, SumoRoadMap], gap: float, hit: bool
) -> None:
    s, ego, road = scene
    box = ego.footprint()
    front = box.x + box.length / 2
    _put(s, "lead", front + gap, _centre_y(1))
    result, box = _check(s, ego, road)
    assert result.happened is hit
    if hit:
        assert result.kind is CollisionKind.VEHICLE and result.other == "lead"
    else:
        assert box_distance(box, _nearest_box(s, ego)) == pytest.approx(0.3, abs=0.02)


@pytest.mark.parametrize("clearance, hit", [(-0.1, True), (0.3, False)])
def test_side_swipe_from_the_next_lane(
    scene: tuple[SumoSession, EgoVehicle, SumoRoadMap], clearance: float, hit: bool
) -> None:
    s, ego, road = scene
    box = ego.footprint()
    # a car in lane 2 (left of the ego), pushed right so its side is `clearance` from the ego
    width = 1.8  # SUMO's default car
    y = box.y + box.width / 2 + clearance + width / 2
    _put(s, "beside", box.x - 2.3, y)
    result, box = _check(s, ego, road)
    assert result.happened is hit
    if not hit:
        assert box_distance(box, _nearest_box(s, ego)) == pytest.approx(0.3, abs=0.02)


def test_obstacle(scene: tuple[SumoSession, EgoVehicle, SumoRoadMap]) -> None:
    s, ego, road = scene
    e = s.engine
    e.start_controllers()
    obs = e.obstacles["ego"].place(distance=30.0)
    assert obs is not None
    result, _ = _check(s, ego, road)
    assert not result.happened
    # drive into it
    for _ in range(200):
        ego.drive(0.4, 0.0)
        ego.locate()
        result, _ = _check(s, ego, road)
        if result.happened:
            break
    assert result.kind is CollisionKind.OBSTACLE and result.other == obs.id


def test_leaving_the_road(scene: tuple[SumoSession, EgoVehicle, SumoRoadMap]) -> None:
    s, ego, road = scene
    # steer right off the rightmost lanes at low speed
    hit = None
    for _ in range(400):
        ego.drive(0.2, 0.6)
        ego.locate()
        result, box = _check(s, ego, road)
        if result.happened:
            hit = result
            break
    assert hit is not None and hit.kind is CollisionKind.OFF_ROAD
    # a corner is off the road's right edge (y = -14 m for 4 lanes of 3.5 m)
    assert min(c[1] for c in box.corners()) < -4 * LANE_WIDTH
    assert math.isfinite(box.x)
