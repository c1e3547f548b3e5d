"""Routes between edges and the navigation instructions a driver following them receives.

Instruction codes (the integer in the navigation observation):

====  ==================  ==========================================================
code  instruction         given when
====  ==================  ==========================================================
0     FOLLOW_LANE         not approaching a junction, or the junction offers no choice
1     LEFT                approaching a junction where the route turns left
2     RIGHT               approaching a junction where the route turns right
3     STRAIGHT            approaching a junction where the route goes straight on
4     CHANGE_LANE_LEFT    approaching a junction, and the route's turn needs a lane
                          further left than the current one
5     CHANGE_LANE_RIGHT   as 4, to the right
====  ==================  ==========================================================

"Approaching" means within ``approach_distance`` of the end of the current edge, or inside the
junction itself (where the instruction of the turn being made is kept).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum
from typing import Any

from sumo_rl_drive.common.frozen import fast_init
from sumo_rl_drive.sim.errors import RouteNotFoundError, UnknownIdError
from sumo_rl_drive.sim.topology import Topology


class Instruction(IntEnum):
    """Navigation instructions; the values are the observation codes."""

    FOLLOW_LANE = 0
    LEFT = 1
    RIGHT = 2
    STRAIGHT = 3
    CHANGE_LANE_LEFT = 4
    CHANGE_LANE_RIGHT = 5


_DIRECTION = {
    "s": Instruction.STRAIGHT,
    "l": Instruction.LEFT,
    "L": Instruction.LEFT,
    "t": Instruction.LEFT,
    "r": Instruction.RIGHT,
    "R": Instruction.RIGHT,
}


@dataclass(frozen=True)
class Route:
    """A route: its edges and its length from the start of the first to the end of the last [m]."""

    edges: tuple[str, ...]
    length: float


@dataclass(frozen=True)
class RouteStep:
    """What a route does at the end of one of its edges."""

    edge: str
    start: float  # distance from the start of the route to the start of this edge [m]
    length: float  # [m]
    turn: Instruction  # instruction at the end of this edge (FOLLOW_LANE where no choice)
    lanes: frozenset[int]  # lane indices of this edge that lead on along the route
    junction_length: float  # length of the junction passage to the next edge [m]


class Router:
    """Finds routes with SUMO's router (``simulation.findRoute``) and checks ids."""

    def __init__(self, api: Any, topology: Topology) -> None:
        self.api = api
        self.topo = topology

    def route(self, from_edge: str, to_edge: str) -> Route:
        """Fastest route from the start of ``from_edge`` to the end of ``to_edge``.

        Raises:
            UnknownIdError: an edge id the network does not have.
            RouteNotFoundError: ``to_edge`` cannot be reached from ``from_edge``.
        """
        self.topo.edge(from_edge)
        self.topo.edge(to_edge)
        result = self.api.simulation.findRoute(from_edge, to_edge)
        if not result.edges:
            raise RouteNotFoundError(
                f"no route from edge {from_edge!r} to edge {to_edge!r}: the target cannot be "
                "reached from the start (one-way roads, no U-turns)"
            )
        edges = tuple(result.edges)
        return Route(edges, plan_length(self.topo, edges))

    def random_route(
        self, rng: Any, min_length: float = 200.0, start_edges: list[str] | None = None
    ) -> Route:
        """A random route of at least ``min_length`` [m] within one strongly connected part."""
        pool = start_edges or self.topo.largest_component()
        targets = self.topo.largest_component()
        for _ in range(200):
            a = pool[int(rng.integers(len(pool)))]
            b = targets[int(rng.integers(len(targets)))]
            if a == b or not self.topo.same_component(a, b):
                continue
            route = self.route(a, b)
            if route.length >= min_length:
                return route
        raise RouteNotFoundError(
            f"no route of at least {min_length:.0f} m found on this network in 200 tries"
        )


def plan_length(topo: Topology, edges: tuple[str, ...]) -> float:
    steps = plan_steps(topo, edges)
    return steps[-1].start + steps[-1].length


def plan_steps(topo: Topology, edges: tuple[str, ...]) -> list[RouteStep]:
    """Per-edge navigation facts of a route."""
    steps: list[RouteStep] = []
    start = 0.0
    for i, eid in enumerate(edges):
        info = topo.edge(eid)
        if i + 1 < len(edges):
            nxt = edges[i + 1]
            links = topo.links_between(eid, nxt)
            if not links:
                raise RouteNotFoundError(f"route edges {eid!r} -> {nxt!r} are not connected")
            lanes = frozenset(topo.lanes[lk.from_lane].index for lk in links)
            if len(topo.choices(eid)) <= 1:
                turn = Instruction.FOLLOW_LANE
            else:
                # the direction of the links from the lanes that lead on; prefer 's'
                dirs = sorted({lk.direction for lk in links}, key=lambda d: d != "s")
                turn = _DIRECTION.get(dirs[0], Instruction.STRAIGHT)
            jlen = min(lk.length for lk in links)
        else:
            lanes = frozenset(topo.lanes[k].index for k in info.lanes)
            turn = Instruction.FOLLOW_LANE
            jlen = 0.0
        steps.append(RouteStep(eid, start, info.length, turn, lanes, jlen))
        start += info.length + jlen
    return steps


@fast_init
@dataclass(frozen=True)
class NavigationState:
    """Where a vehicle is along a route and what it is told."""

    instruction: Instruction
    distance_to_target: float  # along the route [m]
    route_index: int  # index of the current (or last passed) edge in the route
    on_route: bool


class NavigationPlan:
    """A route prepared for fast per-step queries of instruction and distance to target.

    Args:
        topology: the network.
        route: the route to follow.
        target_pos: position of the target on the route's last edge [m] (default its middle).
        approach_distance: instructions are given within this distance of a junction [m].
    """

    def __init__(
        self,
        topology: Topology,
        route: Route,
        target_pos: float | None = None,
        approach_distance: float = 50.0,
    ) -> None:
        self.topo = topology
        self.route = route
        self.steps = plan_steps(topology, route.edges)
        self.index = {e: i for i, e in enumerate(route.edges)}
        last = self.steps[-1]
        self.target_pos = last.length / 2 if target_pos is None else float(target_pos)
        if not 0.0 <= self.target_pos <= last.length:
            raise ValueError(
                f"target_pos {self.target_pos} outside the last edge {last.edge!r} "
                f"(length {last.length:.1f} m)"
            )
        self.target_distance = last.start + self.target_pos  # from the route start [m]
        self.approach_distance = approach_distance
        self._internal_owner: dict[str, int] = {}
        for i, step in enumerate(self.steps[:-1]):
            for link in topology.links_between(step.edge, self.steps[i + 1].edge):
                if link.via:
                    self._internal_owner[link.via] = i
        self._last_index = 0

    def target_xy(self, api: Any) -> tuple[float, float]:
        """Position of the target [m] (needs the libsumo module ``api``)."""
        last = self.steps[-1]
        x, y = api.simulation.convert2D(last.edge, self.target_pos, 0)
        return float(x), float(y)

    def locate(self, lane_id: str, lane_pos: float) -> tuple[int, float, bool]:
        """Route index, distance from the route start [m] and whether the lane is on the route."""
        if lane_id.startswith(":"):
            owner = self._internal_owner.get(lane_id)
            if owner is None:
                # an internal lane of a junction the route does not use (or a wrong turn)
                return self._last_index, self.steps[self._last_index].start, False
            step = self.steps[owner]
            return owner, step.start + step.length + lane_pos, True
        edge = lane_id.rsplit("_", 1)[0]
        i = self.index.get(edge)
        if i is None:
            if edge not in self.topo.edges:
                raise UnknownIdError("lane", lane_id, self.topo.lanes, "the loaded network")
            return self._last_index, self.steps[self._last_index].start, False
        self._last_index = i
        return i, self.steps[i].start + lane_pos, True

    def state(self, lane_id: str, lane_pos: float) -> NavigationState:
        """Instruction and distance to the target for a vehicle at ``lane_pos`` on ``lane_id``."""
        i, travelled, on_route = self.locate(lane_id, lane_pos)
        step = self.steps[i]
        remaining = max(0.0, self.target_distance - travelled)
        if not on_route:
            return NavigationState(Instruction.FOLLOW_LANE, remaining, i, False)
        instruction = Instruction.FOLLOW_LANE
        if lane_id.startswith(":"):
            instruction = step.turn
        elif i + 1 < len(self.steps) and step.length - lane_pos <= self.approach_distance:
            lane_index = self.topo.lanes[lane_id].index
            if lane_index not in step.lanes:
                nearest = min(step.lanes, key=lambda k: (abs(k - lane_index), k))
                instruction = (
                    Instruction.CHANGE_LANE_LEFT
                    if nearest > lane_index
                    else Instruction.CHANGE_LANE_RIGHT
                )
            else:
                instruction = step.turn
        return NavigationState(instruction, remaining, i, True)
