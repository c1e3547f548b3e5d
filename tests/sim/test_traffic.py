"""Background traffic on the bundled maps: 10,000 steps at the default density."""

from __future__ import annotations

import pytest

from sumo_rl_drive.sim import BUNDLED_MAPS, SumoSession, TrafficConfig


@pytest.mark.parametrize("name", BUNDLED_MAPS)
def test_ten_thousand_steps_at_default_density(name: str) -> None:
    config = TrafficConfig()  # the default density
    with SumoSession(name, seed=7) as s:
        e = s.engine
        e.configure_traffic(config)
        s.reset(7)
        target = e.traffic.target()
        assert target == round(config.density * e.get_topology().total_lane_length() / 1000)
        assert target >= 10
        assert e.traffic.count() == target
        counts = []
        for i in range(10_000):
            e.step()
            if i % 500 == 0:
                counts.append(len(e.vehicle_ids()))
        c = e.counters
        print(f"{name}: {target} vehicles, teleports {c.teleports}, stats {e.traffic.stats}")
        assert c.steps == 10_000
        # the number of vehicles stays at the target (replacements keep it topped up)
        assert min(counts[1:]) >= 0.9 * target
        if name == "highway_eight":
            assert c.teleports == 0
        else:
            assert c.teleports <= 0.05 * e.traffic.stats.spawned
        assert e.traffic.stats.failed_spawns == 0


def test_vehicles_keep_a_distance_from_egos_at_insertion() -> None:
    with SumoSession("long_straights", seed=3) as s:
        e = s.engine
        e.add_vehicle("ego", ["south"], lane=1, pos=1000.0, ego=True)
        e.step()
        e.configure_traffic(TrafficConfig(density=4.0, min_spawn_distance=150.0))
        e.populate_traffic()
        e.step()
        ex, ey = s.call("vehicle", "getPosition", "ego")
        for vid in e.traffic.vehicle_ids():
            if vid in e.vehicle_ids():
                x, y = s.call("vehicle", "getPosition", vid)
                assert ((x - ex) ** 2 + (y - ey) ** 2) ** 0.5 > 140.0


def test_density_zero_means_no_traffic() -> None:
    with SumoSession("highway_eight") as s:
        s.engine.configure_traffic(TrafficConfig(density=0.0))
        s.reset(0)
        s.engine.run(50)
        assert s.engine.vehicle_ids() == []
