"""The command surface: an episode of several learning cars from one EpisodeSpec, and the
in-process engine and a worker answering it identically."""

from __future__ import annotations

from sumo_rl_drive.road.sumo_map import SumoRoadMap
from sumo_rl_drive.sim import (
    FrontVehicleConfig,
    SessionConfig,
    SumoSession,
    TrafficConfig,
    resolve_network,
)
from sumo_rl_drive.sim.protocol import CarSpec, EngineCommands, EpisodeSpec
from sumo_rl_drive.sim.recovery import same_result
from sumo_rl_drive.vehicle.ego import EgoVehicle


def _two_cars() -> tuple[EpisodeSpec, list[EgoVehicle]]:
    road = SumoRoadMap.from_network(resolve_network("highway_eight"))
    cars, egos = [], []
    for vid, lane, s in (("ego", "bridge_1", 80.0), ("ego2", "bridge_2", 110.0)):
        ego = EgoVehicle(vid, road)
        ego.place(lane, s, 15.0)
        front_lane, front_s = ego.front_position()
        front = FrontVehicleConfig(start_probability=1.0 if vid == "ego" else 0.0)
        cars.append(CarSpec(vid, front_lane, front_s, 15.0, ego.sumo_move(), front_vehicle=front))
        egos.append(ego)
    return EpisodeSpec(7, tuple(cars), TrafficConfig(density=1.0), 60.0), egos


def _episode(engine: EngineCommands) -> list[object]:
    spec, egos = _two_cars()
    out: list[object] = [engine.begin_episode(spec)]
    for _ in range(30):
        for ego in egos:
            ego.drive(0.3, 0.0)
            ego.locate()
        out.append(engine.step_egos([ego.sumo_move() for ego in egos], 60.0))
    return out


def test_two_cars_and_both_engines_agree() -> None:
    net = resolve_network("highway_eight")
    with SumoSession(net) as local:
        here = _episode(local.engine)
    with SumoSession(SessionConfig(network=net, isolation="process")) as remote:
        there = _episode(remote.engine)
    first = here[0]
    assert set(first.egos) == {"ego", "ego2"}  # type: ignore[attr-defined]
    assert "ego2" in first.egos["ego"].neighbours.ids  # type: ignore[attr-defined]
    assert "ego" in first.egos["ego2"].neighbours.ids  # type: ignore[attr-defined]
    assert first.egos["ego"].front_present and not first.egos["ego2"].front_present  # type: ignore[attr-defined]
    assert len(here) == len(there) == 31
    assert all(same_result(a, b) for a, b in zip(here, there, strict=True))
