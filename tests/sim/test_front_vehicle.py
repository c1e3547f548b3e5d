"""The adaptive tasks' front vehicle: appears ahead in the ego's lane, changes speed, leaves."""

from __future__ import annotations

import pytest

from sumo_rl_drive.sim import FrontVehicleConfig, SumoSession
from sumo_rl_drive.sim.topology import road_ahead


def _ego(s: SumoSession, speed: float = 15.0) -> None:
    e = s.engine
    edges = road_ahead(e.get_topology(), "east_1_1", 8000.0)  # more than a lap
    e.add_vehicle("ego", edges, lane=1, speed=speed, ego=True)
    e.step()
    s.call("vehicle", "setLaneChangeMode", "ego", 0)


def test_front_vehicle_appears_changes_speed_and_leaves() -> None:
    cfg = FrontVehicleConfig(
        start_probability=1.0,
        distance_range=(30.0, 40.0),
        speed_range=(20.0, 80.0),
        speed_change_interval=(1.0, 2.0),
        lifetime_range=(12.0, 12.0),
    )
    with SumoSession("highway_eight", seed=5) as s:
        e = s.engine
        _ego(s)
        e.configure_front_vehicle("ego", cfg)
        e.start_controllers()
        front = e.front["ego"]
        assert front.present and front.appearances == 1
        e.step()
        # in the ego's lane, at the drawn distance ahead
        assert s.call("vehicle", "getLaneIndex", front.vid) == s.call(
            "vehicle", "getLaneIndex", "ego"
        )
        d = front.distance()
        assert d is not None and 25.0 < d < 45.0
        speeds = set()
        for _ in range(110):
            e.step()
            speeds.add(round(front.target_speed, 3))
        assert front.speed_changes >= 4 and len(speeds) >= 4
        assert all(20 / 3.6 - 1e-9 <= v <= 80 / 3.6 + 1e-9 for v in speeds)
        for _ in range(20):
            e.step()
        assert not front.present
        assert front.vid not in e.vehicle_ids()


def test_front_vehicle_reappears_at_a_rate() -> None:
    cfg = FrontVehicleConfig(
        start_probability=0.0, appear_rate=0.5, lifetime_range=(2.0, 3.0), speed_range=(40, 60)
    )
    with SumoSession("highway_eight", seed=9) as s:
        e = s.engine
        _ego(s, speed=12.0)
        e.configure_front_vehicle("ego", cfg)
        e.start_controllers()
        front = e.front["ego"]
        assert not front.present
        present_steps = 0
        for _ in range(600):
            e.step()
            present_steps += front.present
        assert front.appearances >= 3
        assert 0 < present_steps < 600


@pytest.mark.parametrize("probability, expected", [(0.0, False), (1.0, True)])
def test_start_probability(probability: float, expected: bool) -> None:
    with SumoSession("highway_eight", seed=1) as s:
        _ego(s)
        s.engine.configure_front_vehicle("ego", FrontVehicleConfig(start_probability=probability))
        s.engine.start_controllers()
        assert s.engine.front["ego"].present is expected
