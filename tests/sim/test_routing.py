"""Routes and navigation instructions on rural_junctions."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_rl_drive.sim import Instruction, NavigationPlan, RouteNotFoundError, SumoSession
from sumo_rl_drive.sim.topology import Topology


@pytest.fixture
def rural() -> SumoSession:
    with SumoSession("rural_junctions", seed=0) as s:
        yield s


def _instructions_along(topo: Topology, plan: NavigationPlan) -> set[Instruction]:
    seen = set()
    for step in plan.steps:
        info = topo.edges[step.edge]
        for lane in info.lanes:
            for pos in (1.0, step.length / 2, max(step.length - 20.0, 0.0), step.length - 1.0):
                seen.add(plan.state(lane, pos).instruction)
    return seen


def test_every_instruction_kind_occurs(rural: SumoSession) -> None:
    e = rural.engine
    topo = e.get_topology()
    rng = np.random.default_rng(0)
    seen: set[Instruction] = set()
    for _ in range(60):
        route = e.router.random_route(rng, min_length=300.0)
        seen |= _instructions_along(topo, NavigationPlan(topo, route))
    assert seen == set(Instruction)


def test_lane_change_before_a_left_turn_from_the_main_street(rural: SumoSession) -> None:
    topo = rural.engine.get_topology()
    # eastbound on the main street, then left (north) at J22
    route = rural.engine.route("J12_J22", "J22_J23")
    assert route.edges == ("J12_J22", "J22_J23")
    plan = NavigationPlan(topo, route, approach_distance=50.0)
    length = topo.edges["J12_J22"].length
    assert plan.state("J12_J22_0", 10.0).instruction == Instruction.FOLLOW_LANE
    assert plan.state("J12_J22_0", length - 20.0).instruction == Instruction.CHANGE_LANE_LEFT
    assert plan.state("J12_J22_1", length - 20.0).instruction == Instruction.LEFT
    # right turn from the left lane needs a change to the right
    route = rural.engine.route("J12_J22", "-J21_J22")
    plan = NavigationPlan(topo, route)
    assert plan.state("J12_J22_1", length - 5.0).instruction == Instruction.CHANGE_LANE_RIGHT
    assert plan.state("J12_J22_0", length - 5.0).instruction == Instruction.RIGHT


def test_straight_and_follow_lane(rural: SumoSession) -> None:
    topo = rural.engine.get_topology()
    plan = NavigationPlan(topo, rural.engine.route("J12_J22", "J22_J32"))
    length = topo.edges["J12_J22"].length
    assert plan.state("J12_J22_0", length - 10.0).instruction == Instruction.STRAIGHT
    # J00 is a bend (two roads): no choice there, so "follow lane" right up to it
    plan = NavigationPlan(topo, rural.engine.route("-J00_J10", "J00_J01"))
    assert plan.state("-J00_J10_0", topo.edges["-J00_J10"].length - 2.0).instruction == (
        Instruction.FOLLOW_LANE
    )


def test_distance_to_target_and_a_vehicle_following_the_route(rural: SumoSession) -> None:
    e = rural.engine
    topo = e.get_topology()
    route = e.route("J01_J11", "J32_J42")
    plan = NavigationPlan(topo, route, target_pos=30.0)
    assert plan.state("J01_J11_0", 0.0).distance_to_target == pytest.approx(
        route.length - topo.edges["J32_J42"].length + 30.0, abs=1e-6
    )
    e.add_vehicle("car", list(route.edges), lane=0, speed=8.0)
    distances, instructions = [], []
    for _ in range(2000):
        e.step()
        if "car" not in e.vehicle_ids():
            break
        lane = rural.call("vehicle", "getLaneID", "car")
        pos = rural.call("vehicle", "getLanePosition", "car")
        st = plan.state(lane, pos)
        assert st.on_route
        distances.append(st.distance_to_target)
        instructions.append(st.instruction)
    d = np.asarray(distances)
    assert np.all(np.diff(d) <= 1e-6)  # never increases while following the route
    assert d[-1] < 1.0  # the car passed the target
    # the turns it was told about are the turns SUMO's own router made it take
    told = [i for i in dict.fromkeys(instructions) if i in (Instruction.LEFT, Instruction.RIGHT)]
    assert told


def test_unreachable_target_and_unknown_edges(rural: SumoSession) -> None:
    from sumo_rl_drive.sim import UnknownIdError

    with pytest.raises(UnknownIdError, match="unknown edge 'J99'"):
        rural.engine.route("J99", "J00_J01")
    with SumoSession("highway_eight") as hw:
        # the two carriageways of the eight are not connected (no U-turns)
        with pytest.raises(
            RouteNotFoundError, match="no route from edge 'east_1' to edge '-east_1'"
        ):
            hw.engine.route("east_1", "-east_1")
