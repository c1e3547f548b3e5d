"""Traffic demand authored in a scenario: flows, the vehicle mix and SUMO route files as they
are, loaded, checked against the map (file, key, reason), and driven (real SUMO)."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import pytest

from sumo_rl_drive.envs.demand import check_flows, flow_warnings
from sumo_rl_drive.envs.scenario import ScenarioError, load_scenario, scenario_path
from sumo_rl_drive.envs.scenario_tools import check_scenario
from sumo_rl_drive.envs.spawn import road_graph
from sumo_rl_drive.road.sumo_map import SumoRoadMap
from sumo_rl_drive.sim import SessionConfig, SumoSession
from sumo_rl_drive.sim.config import FlowConfig, TrafficConfig
from sumo_rl_drive.sim.errors import RouteNotFoundError, UnknownIdError
from tests.helpers.networks import long_road_osm, netconvert_osm

TASK = "AdaptiveNavigation-v0"
ROUTES = """<routes>
    <vType id="delivery" vClass="delivery"/>
    <flow id="rf" type="delivery" begin="0" end="600" vehsPerHour="1200"
          from="J40_J41" to="J00_J10"/>
</routes>
"""


def _scenario(tmp_path: Path, traffic: str) -> Path:
    text = scenario_path(TASK).read_text()
    head, _, rest = text.partition("traffic:\n  density: 5.0")
    path = tmp_path / "demand.yaml"
    path.write_text(head + "traffic:\n  density: 2.0" + traffic + rest)
    return path


def test_a_scenario_with_flows_a_mix_and_a_route_file_drives(tmp_path: Path) -> None:
    (tmp_path / "routes").mkdir()
    (tmp_path / "routes" / "town.rou.xml").write_text(ROUTES)
    path = _scenario(
        tmp_path,
        "\n  mix: {car: 0.7, truck: 0.2, motorcycle: 0.1}"
        "\n  flows:"
        "\n    - {edges: [J00_J10, J30_J40], rate: 900}"
        "\n    - {edges: [J00_J01], rate: 600, kind: bus}"
        "\n  route_files: [routes/town.rou.xml]  # relative to this file",
    )
    config = load_scenario(path)
    assert config.traffic.route_files == (str((tmp_path / "routes/town.rou.xml").resolve()),)
    assert check_scenario(path).errors == ()
    env = gym.make(f"sumo_rl_drive/{TASK}", scenario=str(path), sim_isolation="inprocess")
    try:
        env.reset(seed=0)
        api = env.unwrapped.session.local_engine.api
        seen: set[str] = set()
        for _ in range(600):
            _, _, terminated, truncated, _ = env.step(env.action_space.sample() * 0.0)
            seen |= {api.vehicle.getTypeID(v) for v in api.vehicle.getIDList()}
            if terminated or truncated:
                env.reset()
        assert {"delivery", "srd_bus", "srd_truck", "srd_motorcycle", "srd_background"} <= seen
        assert any(v.startswith("rf.") for v in api.vehicle.getIDList())  # the file's own flow
    finally:
        env.close()


def test_a_missing_route_file_is_refused_with_its_key(tmp_path: Path) -> None:
    path = _scenario(tmp_path, "\n  route_files: [nowhere.rou.xml]")
    with pytest.raises(ScenarioError, match=r"traffic\.route_files\.0: SUMO route file not found"):
        load_scenario(path)


def test_an_unknown_flow_edge_is_refused_with_close_names(tmp_path: Path) -> None:
    path = _scenario(tmp_path, "\n  flows:\n    - {edges: [J00_J1O], rate: 100}")
    with pytest.raises(ScenarioError, match=r"traffic\.flows: unknown edge 'J00_J1O'.*'J00_J10'"):
        load_scenario(path)
    assert "traffic.flows: unknown edge 'J00_J1O'" in check_scenario(path).errors[0]
    config = load_scenario(path, check_network=False)
    with pytest.raises(UnknownIdError, match="traffic.flows.0"):
        gym.make(f"sumo_rl_drive/{TASK}", config=config)
    bad = {"rate": 0}
    with pytest.raises(ValueError, match="rate"):
        FlowConfig(edges=("J00_J10",), **bad)
    with pytest.raises(ValueError, match="end"):
        FlowConfig(edges=("J00_J10",), rate=10, begin=50, end=20)


def test_flow_edges_connect_where_sumo_finds_a_route(tmp_path: Path) -> None:
    """On a road that ends in dead ends both ways, the check agrees with SUMO's router for
    every pair of roads: connected where SUMO routes, refused where it does not."""
    osm = long_road_osm(tmp_path / "road.osm")
    net = netconvert_osm(osm, tmp_path / "road.net.xml", "--no-turnarounds", "true")
    road = SumoRoadMap.from_network(net)
    edges = sorted(road_graph(road))
    session = SumoSession(SessionConfig(network=net, isolation="inprocess")).start()
    refused = 0
    try:
        api = session.local_engine.api
        for a in edges:
            for b in edges:
                traffic = TrafficConfig(flows=(FlowConfig(edges=(a, b), rate=10),))
                routed = bool(api.simulation.findRoute(a, b).edges)
                try:
                    check_flows(road, traffic, "the long road")
                except RouteNotFoundError:
                    refused += 1
                    assert not routed, (a, b)
                else:
                    assert routed, (a, b)
    finally:
        session.close()
    assert refused > 0


def test_a_flow_faster_than_its_entry_is_warned_about() -> None:
    road = SumoRoadMap.from_network("rural_junctions")
    fast = TrafficConfig(flows=(FlowConfig(edges=("J00_J10",), rate=2500),))
    assert "2500 vehicles per hour enter on 'J00_J10'" in flow_warnings(road, fast)[0]
    slow = TrafficConfig(flows=(FlowConfig(edges=("J00_J10",), rate=900),))
    assert flow_warnings(road, slow) == []
