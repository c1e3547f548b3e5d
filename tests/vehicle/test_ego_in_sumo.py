"""The ego's SUMO twin: traffic sees it, brakes for it and overtakes it."""

from __future__ import annotations

import math

import pytest

from sumo_rl_drive.road import SumoRoadMap
from sumo_rl_drive.sim import SumoSession
from sumo_rl_drive.vehicle.ego import EgoVehicle


@pytest.fixture
def straight() -> tuple[SumoSession, EgoVehicle]:
    road = SumoRoadMap.from_network("long_straights")
    with SumoSession("long_straights", seed=0) as s:
        ego = EgoVehicle("ego", road)
        ego.place("south_1", 300.0, speed=0.0)
        lane, pos = ego.front_position()
        s.engine.add_ego("ego", lane, pos)
        yield s, ego


def _step(s: SumoSession, ego: EgoVehicle, throttle: float = 0.0) -> None:
    ego.drive(throttle, 0.0)
    ego.locate()
    s.engine.step_egos([ego.sumo_move()])


def test_twin_follows_the_dynamics(straight: tuple[SumoSession, EgoVehicle]) -> None:
    s, ego = straight
    for _ in range(50):
        _step(s, ego, throttle=0.5)
    box = ego.footprint()
    fx = box.x + 0.5 * box.length * math.cos(box.yaw)
    fy = box.y + 0.5 * box.length * math.sin(box.yaw)
    sx, sy = s.call("vehicle", "getPosition", "ego")
    assert math.hypot(sx - fx, sy - fy) < 1e-6
    assert s.call("vehicle", "getLaneID", "ego") == "south_1"
    # SUMO sees the implied speed of the moves
    assert s.call("vehicle", "getSpeed", "ego") == pytest.approx(ego.dynamics.state.speed, rel=0.1)


def test_a_follower_brakes_for_the_ego(straight: tuple[SumoSession, EgoVehicle]) -> None:
    s, ego = straight
    e = s.engine
    e.add_vehicle("follower", ["south"], lane=1, pos=150.0, speed=20.0)
    s.call("vehicle", "setLaneChangeMode", "follower", 0)  # it may only brake
    _step(s, ego)
    speeds, gaps = [], []
    for _ in range(300):
        _step(s, ego)  # the ego stands still
        speeds.append(s.call("vehicle", "getSpeed", "follower"))
        leader = s.call("vehicle", "getLeader", "follower", 300.0)
        assert leader is not None and leader[0] == "ego"
        gaps.append(leader[1])
    assert speeds[0] > 15.0 and speeds[-1] < 0.1  # it stopped behind the ego
    assert min(gaps) > 0.0
    assert s.engine.counters.collisions == 0


def test_traffic_overtakes_a_slow_ego(straight: tuple[SumoSession, EgoVehicle]) -> None:
    s, ego = straight
    s.engine.add_vehicle("fast", ["south"], lane=1, pos=200.0, speed=25.0)
    _step(s, ego)
    for _ in range(200):
        _step(s, ego, throttle=0.05)
    fast_pos = s.call("vehicle", "getLanePosition", "fast")
    ego_pos = s.call("vehicle", "getLanePosition", "ego")
    assert fast_pos > ego_pos + 20.0  # it changed lanes and passed


def test_a_removed_twin_is_put_back(straight: tuple[SumoSession, EgoVehicle]) -> None:
    s, ego = straight
    _step(s, ego)
    s.call("vehicle", "remove", "ego")  # as SUMO does after a jam teleport
    _step(s, ego, throttle=0.2)
    assert "ego" in s.engine.vehicle_ids()
    assert s.engine.counters.extra["ego_revivals"] == 1
    sx, sy = s.call("vehicle", "getPosition", "ego")
    box = ego.footprint()
    assert abs(sx - (box.x + box.length / 2)) < 1e-6 and abs(sy - box.y) < 1e-6
