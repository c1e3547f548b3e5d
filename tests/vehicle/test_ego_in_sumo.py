"""The ego's SUMO twin: traffic sees it, brakes for it and overtakes it."""

from __future__ import annotations

import math

import gymnasium as gym
import pytest

import sumo_rl_drive  # noqa: F401  (registers the envs)
from sumo_rl_drive.road import SumoRoadMap
from sumo_rl_drive.sim import FrontVehicleConfig, SumoSession, SumoSessionError, TrafficConfig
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


def test_a_virtual_ego_adds_nothing_to_sumo_and_reports_nothing() -> None:
    road = SumoRoadMap.from_network("long_straights")
    with SumoSession("long_straights", seed=0) as s:
        ego = EgoVehicle("ego", road)
        ego.place("south_1", 300.0, speed=10.0)
        lane, pos = ego.front_position()
        s.engine.add_ego("ego", lane, pos, twin=False)
        t0 = s.engine.sim_time()
        for _ in range(20):
            ego.drive(0.3, 0.0)
            ego.locate()
            step = s.engine.step_egos([ego.sumo_move()])
        report = step.egos["ego"]
        assert s.engine.vehicle_ids() == []
        assert s.engine.sim_time() == pytest.approx(t0 + 2.0)  # SUMO still advances
        assert (len(report.neighbours), report.leader, report.sumo_collisions) == (0, None, ())
        s.engine.set_ego_route("ego", ["south"])  # accepted (edges checked), nothing to route


def test_nothing_may_need_to_see_a_virtual_ego() -> None:
    with SumoSession("long_straights", seed=0) as s:
        e = s.engine
        e.configure_traffic(TrafficConfig(density=1.0))
        with pytest.raises(SumoSessionError, match="cannot be virtual"):
            e.add_ego("ego", "south_1", 100.0, twin=False)
        e.configure_traffic(TrafficConfig(density=0.0))
        s.reset(1)
        e.add_ego("ego", "south_1", 100.0, twin=False)
        with pytest.raises(SumoSessionError, match="no SUMO twin"):
            e.add_vehicle("other", ["south"], 0, 10.0)
        with pytest.raises(SumoSessionError, match="no SUMO twin"):
            e.configure_traffic(TrafficConfig(density=1.0))
        assert e._traffic_config.empty  # the refused configuration was not kept
        with pytest.raises(SumoSessionError, match="no SUMO twin"):
            e.configure_front_vehicle("ego", FrontVehicleConfig(start_probability=1.0))
        with pytest.raises(SumoSessionError, match="no SUMO twin"):
            e.add_ego("ego2", "south_0", 100.0)
        s.reset(2)  # a new episode starts without it
        e.add_vehicle("other", ["south"], 0, 10.0)


@pytest.mark.parametrize(
    ("task", "twin"),
    [("LaneKeeping-v0", False), ("Navigation-v0", False), ("AdaptiveCruiseControl-v0", True)],
)
def test_envs_give_the_ego_a_twin_only_when_something_can_see_it(task: str, twin: bool) -> None:
    env = gym.make(f"sumo_rl_drive/{task}")
    try:
        env.reset(seed=0)
        env.step(env.action_space.sample())
        unwrapped = env.unwrapped
        assert unwrapped.config.solo is not twin  # type: ignore[attr-defined]
        ids = unwrapped.session.engine.vehicle_ids()  # type: ignore[attr-defined]
        assert ("ego" in ids) is twin
    finally:
        env.close()
