"""Every task on networks nobody tuned for it (``tests/helpers/networks.py``): small OpenStreetMap
files imported with ``netconvert --osm`` (plain, with sidewalks and bike lanes, with the OSM
web wizard's guesses) and a ``netgenerate`` grid with sidewalks and bike lanes.

Each task either runs (random actions, resets included: 200 steps here, 3,000 in the slow
test) or is refused when it is built, with the reason. Spawn points, routes, targets and
navigation instructions use only lanes and edges a passenger car may use (checked against
sumolib's reading of the permissions, independently of the project's road map), keep off
junctions and, for navigation, off dead ends.
"""

from __future__ import annotations

import itertools
import re
from functools import cache
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
import sumolib

import sumo_rl_drive  # noqa: F401
from sumo_rl_drive.envs import ENVS
from sumo_rl_drive.envs.spawn import SpawnError
from sumo_rl_drive.sim.routing import Instruction
from sumo_rl_drive.tools.fingerprint import ActionSource
from tests.helpers.networks import NETWORKS, build

TASKS = sorted(ENVS)
NAVIGATION = ("Navigation-v0", "AdaptiveNavigation-v0")
CRUISE = ("CruiseControl-v0", "AdaptiveCruiseControl-v0")
NO_LONG_STRAIGHT = (
    r"no straight road long enough for this task: the longest is \d+ m .*needs 1600 m"
)
NO_THROUGH_ROAD = (
    r"on a road a car can drive on from and come back to, or on a road that enters the map"
    r"|no start road has a route of \d+-\d+ m"
)


def refusal(net: str, task: str) -> str | None:
    """The reason ``task`` is refused on ``net`` (a regex), or None where it runs."""
    if task in CRUISE and net != "osm_long_road":
        return NO_LONG_STRAIGHT  # town blocks and grid streets are 200-600 m long
    # (navigation on the country road, whose ends leave the map: from an end to a road that
    # leaves the map, as the navigator routes where no road comes back)
    return None


@pytest.fixture(scope="module")
def nets(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("any_networks")
    return {name: build(name, folder) for name in NETWORKS}


@cache
def _sumolib_net(path: str) -> Any:
    return sumolib.net.readNet(path, withInternal=True)


def car_lanes(path: Path) -> set[str]:
    """Lanes of normal edges a passenger car may use, as sumolib reads the permissions."""
    net = _sumolib_net(str(path))
    return {
        lane.getID()
        for edge in net.getEdges()
        if edge.getFunction() in ("", "normal")
        for lane in edge.getLanes()
        if lane.allows("passenger")
    }


def car_exits(path: Path, edge_id: str) -> set[str]:
    """Edges a car can drive on to from ``edge_id``, U-turns left out (sumolib)."""
    net = _sumolib_net(str(path))
    edge = net.getEdge(edge_id)
    return {
        c.getTo().getID()
        for lane in edge.getLanes()
        if lane.allows("passenger")
        for c in lane.getOutgoing()
        if c.getToLane().allows("passenger") and c.getDirection() != "t"
    }


def _drive(env: gym.Env[Any, Any], steps: int, lanes: set[str]) -> int:
    """Random actions with resets (after every end, and one halfway in any case); every
    observation in its space, every reward in [-1, 1], the ego only ever matched to lanes a
    car may use. Returns the episodes begun."""
    actions = ActionSource(env.action_space, 0)
    obs, info = env.reset(seed=0)
    episodes = 1
    for i in range(steps):
        obs, reward, terminated, truncated, info = env.step(actions())
        assert env.observation_space.contains(obs)
        assert -1.0 <= reward <= 1.0
        lane = info["lane"]
        assert not lane or lane.startswith(":") or lane in lanes, lane
        if terminated or truncated or i == steps // 2:
            obs, info = env.reset()
            episodes += 1
    return episodes


def _run_or_refused(nets: dict[str, Path], net: str, task: str, steps: int) -> None:
    reason = refusal(net, task)
    if reason is not None:
        with pytest.raises(SpawnError, match=reason) as err:
            gym.make(f"sumo_rl_drive/{task}", network=str(nets[net]))
        assert nets[net].name in str(err.value)  # the message names the network
        return
    env = gym.make(f"sumo_rl_drive/{task}", network=str(nets[net]))
    try:
        assert _drive(env, steps, car_lanes(nets[net])) >= 2
    finally:
        env.close()


@pytest.mark.parametrize("task", TASKS)
@pytest.mark.parametrize("net", NETWORKS)
def test_every_task_runs_or_is_refused_with_the_reason(
    nets: dict[str, Path], net: str, task: str
) -> None:
    _run_or_refused(nets, net, task, 200)


@pytest.mark.slow
@pytest.mark.parametrize("task", TASKS)
@pytest.mark.parametrize("net", NETWORKS)
def test_every_task_runs_3000_steps_or_is_refused(
    nets: dict[str, Path], net: str, task: str
) -> None:
    _run_or_refused(nets, net, task, 3000)


@pytest.mark.parametrize("net", NETWORKS)
def test_spawn_points_are_on_lanes_a_car_may_use(nets: dict[str, Path], net: str) -> None:
    lanes = car_lanes(nets[net])
    for task in TASKS:
        if refusal(net, task) is not None:
            continue
        env = gym.make(f"sumo_rl_drive/{task}", network=str(nets[net]))
        spawns = env.unwrapped.spawns  # type: ignore[attr-defined]
        env.close()
        assert spawns, task
        for lane, _ in spawns:
            assert lane in lanes, (task, lane)  # not a sidewalk, cycle lane, track, junction
            if task in NAVIGATION:  # navigation starts anywhere: never on a dead end
                edge = lane.rsplit("_", 1)[0]
                assert car_exits(nets[net], edge), (task, lane)


def test_the_networks_hold_what_real_imports_hold(nets: dict[str, Path]) -> None:
    """Guard for the test networks themselves: each has lanes a car may not use."""
    for net in NETWORKS:
        sumo_net = _sumolib_net(str(nets[net]))
        lanes = [lane for e in sumo_net.getEdges() for lane in e.getLanes()]
        others = [lane for lane in lanes if not lane.allows("passenger")]
        assert len(others) >= 10, net
        mixed = [
            e
            for e in sumo_net.getEdges()
            if len({ln.allows("passenger") for ln in e.getLanes()}) > 1
        ]
        if net != "osm_town":  # sidewalks and bike lanes beside car lanes on one edge
            assert mixed, net
    town = _sumolib_net(str(nets["osm_town"]))
    kinds = {e.getType() for e in town.getEdges()}
    for kind in ("footway", "cycleway", "pedestrian", "service", "railway.rail"):
        assert any(kind in k for k in kinds), kind
    ids = {e.getID() for e in town.getEdges()}
    assert not any(re.match(r"-1002#", i) for i in ids)  # the one-way row
    assert any(i.startswith("1008") for i in ids)  # the roundabout


@pytest.mark.parametrize(
    "net", ["osm_town", "osm_town_walk_bike", "osm_town_guess", "grid_walk_bike"]
)
def test_routes_targets_and_instructions_use_only_car_lanes(
    nets: dict[str, Path], net: str
) -> None:
    path = nets[net]
    lanes = car_lanes(path)
    edges_for_cars = {lane.rsplit("_", 1)[0] for lane in lanes}
    env = gym.make("sumo_rl_drive/Navigation-v0", network=str(path)).unwrapped
    turns = 0
    try:
        for seed in range(15):
            env.reset(seed=seed)
            nav = env.navigator
            plan = nav.plan
            route = plan.route.edges
            assert set(route) <= edges_for_cars, route
            for a, b in itertools.pairwise(route):
                assert b in car_exits(path, a) or b in _uturns(path, a), (a, b)
            assert nav.target_edge == route[-1]
            for step in plan.steps:
                for k in step.lanes:  # the lanes that lead on are car lanes
                    assert f"{step.edge}_{k}" in lanes, (step.edge, k)
                if step.turn in (Instruction.LEFT, Instruction.RIGHT, Instruction.STRAIGHT):
                    turns += 1
                    assert len(car_exits(path, step.edge)) > 1  # a choice a car has
                # on every car lane near the junction, the instruction leads to a car lane
                for lane in (k for k in lanes if k.rsplit("_", 1)[0] == step.edge):
                    pos = max(step.length - 10.0, 0.0)
                    st = plan.state(lane, pos)
                    index = int(lane.rsplit("_", 1)[1])
                    if st.instruction == Instruction.CHANGE_LANE_LEFT:
                        assert f"{step.edge}_{index + 1}" in lanes, lane
                    if st.instruction == Instruction.CHANGE_LANE_RIGHT:
                        assert f"{step.edge}_{index - 1}" in lanes, lane
            assert np.isfinite(env.state.distance_to_target)
    finally:
        env.close()
    assert turns > 0  # the routes do turn at junctions


def _uturns(path: Path, edge_id: str) -> set[str]:
    net = _sumolib_net(str(path))
    return {
        c.getTo().getID()
        for lane in net.getEdge(edge_id).getLanes()
        if lane.allows("passenger")
        for c in lane.getOutgoing()
        if c.getToLane().allows("passenger") and c.getDirection() == "t"
    }


SHIPPED = (
    "DRT/osm.net.xml",
    "A10KW/osm.net.xml",
    "kuehne/kuehne.net.xml",
    "highway/highway.net.xml",
)


@pytest.mark.slow
@pytest.mark.parametrize("name", SHIPPED)
def test_networks_that_ship_with_sumo(name: str) -> None:
    """Two OpenStreetMap imports, a small town grid and a highway from SUMO's own game
    scenarios: every task runs 1,000 steps or is refused when built, with the reason."""
    from sumo_rl_drive.sim.sumo_home import sumo_home

    path = sumo_home() / "tools" / "game" / name
    if not path.exists():
        pytest.skip(f"{path} is not part of this SUMO installation")
    ran = 0
    for task in TASKS:
        try:
            env = gym.make(f"sumo_rl_drive/{task}", network=str(path))
        except SpawnError as err:
            assert path.name in str(err), err  # the network, and why
            assert re.search(f"{NO_LONG_STRAIGHT}|{NO_THROUGH_ROAD}", str(err)), err
            continue
        try:
            _drive(env, 1000, car_lanes(path))
            ran += 1
        finally:
            env.close()
    assert ran >= 7
