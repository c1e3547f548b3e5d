"""Static obstacles ahead of the ego in its lane, removed once passed."""

from __future__ import annotations

from sumo_rl_drive.sim import ObstacleConfig, SumoSession


def test_obstacle_placed_in_the_ego_lane_and_removed_when_passed() -> None:
    with SumoSession("long_straights", seed=2) as s:
        e = s.engine
        e.add_vehicle("ego", ["south"], lane=1, pos=50.0, speed=15.0, ego=True)
        e.step()
        s.call("vehicle", "setLaneChangeMode", "ego", 0)
        e.configure_obstacles("ego", ObstacleConfig(remove_behind=5.0))
        e.start_controllers()
        obs = e.obstacles["ego"].place(distance=80.0)
        assert obs is not None
        e.step()
        assert s.call("vehicle", "getLaneID", obs.id) == s.call("vehicle", "getLaneID", "ego")
        ego_pos = s.call("vehicle", "getLanePosition", "ego")
        assert 75.0 < s.call("vehicle", "getLanePosition", obs.id) - ego_pos < 90.0
        # it stays put
        for _ in range(20):
            e.step()
        assert s.call("vehicle", "getSpeed", obs.id) == 0.0
        # let the ego pass it in the next lane
        s.call("vehicle", "changeLane", "ego", 2, 100.0)
        for _ in range(200):
            e.step()
            if obs.id not in e.vehicle_ids():
                break
        assert obs.id not in e.vehicle_ids()
        assert s.call("vehicle", "getLanePosition", "ego") > obs.pos + 5.0
        assert e.obstacles["ego"].removed == 1


def test_obstacles_appear_at_a_rate() -> None:
    with SumoSession("long_straights", seed=4) as s:
        e = s.engine
        e.add_vehicle("ego", ["south"], lane=1, pos=20.0, speed=10.0, ego=True)
        e.step()
        e.configure_obstacles("ego", ObstacleConfig(rate=0.5, max_active=2))
        e.start_controllers()
        for _ in range(200):
            e.step()
        assert e.obstacles["ego"].placed >= 2
        assert len(e.obstacles["ego"].active) <= 2
