"""The simulation layer on networks nobody tuned for it (``tests/helpers/networks.py``): the
topology holds only what a passenger car may use, routes respect one-way streets and the
roundabout, and background traffic departs and drives only on lanes a car may use, never on
a dead end. Every check is against sumolib's or libsumo's own reading of the network."""

from __future__ import annotations

from pathlib import Path

import pytest
import sumolib

from sumo_rl_drive.sim import SessionConfig, SumoSession, TrafficConfig
from sumo_rl_drive.sim.errors import UnknownIdError
from sumo_rl_drive.sim.permissions import allows
from sumo_rl_drive.sim.topology import Topology
from tests.helpers.networks import NETWORKS, build


@pytest.fixture(scope="module")
def nets(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("any_networks")
    return {name: build(name, folder) for name in NETWORKS}


def _session(path: Path, seed: int = 0) -> SumoSession:
    return SumoSession(SessionConfig(network=path, isolation="inprocess"), seed=seed).start()


def test_allows_reads_libsumo_permission_lists() -> None:
    assert allows(["passenger", "bus"]) and allows([]) and allows(["all"])
    assert not allows(["pedestrian", "bicycle"]) and not allows(["rail"])
    assert allows(["bicycle"], "bicycle")


@pytest.mark.parametrize("net", NETWORKS)
def test_the_topology_holds_only_what_a_car_may_use(nets: dict[str, Path], net: str) -> None:
    sumo_net = sumolib.net.readNet(str(nets[net]), withInternal=True)
    expected = {
        lane.getID()
        for e in sumo_net.getEdges()
        if e.getFunction() in ("", "normal")
        for lane in e.getLanes()
        if lane.allows("passenger")
    }
    with _session(nets[net]) as s:
        topo: Topology = s.local_engine.topology
        api = s.local_engine.api
        assert set(topo.lanes) == expected  # every car lane, and nothing else
        for lane in topo.lanes.values():
            assert f"{lane.edge}_{lane.index}" == lane.id
            assert "passenger" in api.lane.getAllowed(lane.id)
            for link in lane.links:
                assert link.to_lane in topo.lanes
                assert not link.via or "passenger" in api.lane.getAllowed(link.via)
        for edge in topo.edges.values():
            assert edge.lanes and all(k in topo.lanes for k in edge.lanes)
            assert [topo.lanes[k].index for k in edge.lanes] == sorted(
                topo.lanes[k].index for k in edge.lanes
            )
        # footways, cycleways and rail are not in it at all
        others = {e.getID() for e in sumo_net.getEdges() if not e.allows("passenger")}
        assert others and not others & set(topo.edges)


def test_routes_respect_one_way_streets_and_the_roundabout(nets: dict[str, Path]) -> None:
    with _session(nets["osm_town_walk_bike"]) as s:
        e = s.local_engine
        topo = e.topology
        one_way = sorted(k for k in topo.edges if k.startswith("1002#"))  # row 2, eastbound
        assert len(one_way) >= 2 and not any(k.startswith("-1002#") for k in topo.edges)
        # from the east end of the one-way street back to its west end: around a block
        back = e.route(one_way[-1], one_way[0])
        street = sum(topo.edges[k].length for k in one_way)
        assert back.length > street + 200.0
        assert not any(k.startswith("-1002") for k in back.edges)
        ring = [k for k in topo.edges if k.startswith("1008")]  # the roundabout
        assert ring and not any(k.startswith("-1008") for k in topo.edges)
        for k in ring:  # one way round: the ring edge's car successors hold the next ring edge
            assert any(n.startswith("1008") for n in topo.successors[k]), k
        with pytest.raises(UnknownIdError):  # the bus-only street: not for cars at all
            e.route("1019", one_way[0])


def test_traffic_drives_only_where_cars_may(nets: dict[str, Path]) -> None:
    path = nets["osm_town_walk_bike"]
    sumo_net = sumolib.net.readNet(str(path), withInternal=True)
    car_lane = {
        lane.getID(): lane.allows("passenger") for e in sumo_net.getEdges() for lane in e.getLanes()
    }
    with _session(path, seed=3) as s:
        e = s.local_engine
        api = e.api
        through = set(e.topology.largest_component())
        dead_ends = {k for k in e.topology.edges if not e.topology.choices(k)}
        assert dead_ends  # the town has some (the roundabout's east arm)
        e.configure_traffic(TrafficConfig(density=8.0))
        s.reset(3)
        departed: list[str] = []
        for _ in range(1500):
            e.step()
            for vid in api.simulation.getDepartedIDList():
                departed.append(api.vehicle.getLaneID(vid))
            for vid in api.vehicle.getIDList():
                lane = api.vehicle.getLaneID(vid)
                assert car_lane.get(lane, True), (vid, lane)  # internal lanes: True
        assert len(departed) >= e.traffic.target()
        for lane in departed:
            edge = lane.rsplit("_", 1)[0]
            assert car_lane[lane] and edge in through and edge not in dead_ends, lane
        assert e.traffic.stats.failed_spawns == 0
