"""Navigation for an env: a random reachable target, the route, instructions, success."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sumo_rl_drive.common.frozen import fast_init
from sumo_rl_drive.envs.config import NavigationConfig
from sumo_rl_drive.road.base import RoadMap
from sumo_rl_drive.sim.errors import RouteNotFoundError
from sumo_rl_drive.sim.protocol import EngineCommands
from sumo_rl_drive.sim.routing import Instruction, NavigationPlan, Route
from sumo_rl_drive.sim.topology import Topology

MAX_TRIES = 100


@fast_init
@dataclass(frozen=True)
class NavigationStatus:
    """The navigation facts of one step."""

    instruction: Instruction
    distance_to_target: float  # along the route [m]
    target_speed: float  # [km/h]
    distance_to_target_xy: float  # straight-line, ego centre to the target point [m]
    success: bool


class Navigator:
    """Owns one car's route in an episode and answers per step (no simulation calls except
    rerouting the car ``vid``)."""

    def __init__(
        self, config: NavigationConfig, topology: Topology, road: RoadMap, vid: str = "ego"
    ) -> None:
        self.config = config
        self.vid = vid  # the car whose route this is (its SUMO twin is rerouted)
        self.topo = topology
        self.road = road
        self.plan: NavigationPlan | None = None
        self.target_edge = ""
        self.target_pos = 0.0
        self.target_xy = (0.0, 0.0)
        self.reroutes = 0

    def new_route(self, engine: EngineCommands, start_edge: str, rng: np.random.Generator) -> Route:
        """A random route from ``start_edge`` whose length is within the configured range
        (the ego's SUMO twin gets it with the episode: ``CarSpec.route``): to an edge of the
        start's strongly connected part, or, from a road that enters the map (no such part),
        to one that leaves it."""
        cfg = self.config
        pool = [e for e in self.topo.edges if self.topo.same_component(start_edge, e)]
        pool.sort()
        if len(pool) < 2:  # a start on a road entering the map: to a road that leaves it
            pool = self.topo.reachable_exits(start_edge)
        if not any(e != start_edge for e in pool):
            raise RouteNotFoundError(
                f"no target reachable from edge {start_edge!r}: navigation needs a network "
                "where routes with junctions exist"
            )
        for _ in range(MAX_TRIES):
            target = pool[int(rng.integers(len(pool)))]
            if target == start_edge:
                continue
            route = engine.route(start_edge, target)
            if cfg.min_route_length <= route.length <= cfg.max_route_length:
                self._set(route, float(rng.uniform(0.3, 0.7)))
                return route
        raise RouteNotFoundError(
            f"no route of {cfg.min_route_length:.0f}-{cfg.max_route_length:.0f} m from edge "
            f"{start_edge!r} in {MAX_TRIES} tries"
        )

    def _set(self, route: Route, target_fraction: float | None = None) -> None:
        last = self.topo.edges[route.edges[-1]]
        if target_fraction is not None:
            self.target_edge = last.id
            self.target_pos = target_fraction * last.length
            x, y, _ = self.road.point_at(last.lanes[0], self.target_pos)
            self.target_xy = (x, y)
        self.plan = NavigationPlan(
            self.topo, route, self.target_pos, approach_distance=self.config.approach_distance
        )

    def status(
        self, engine: EngineCommands, lane: str, s: float, x: float, y: float, speed_kmh: float
    ) -> NavigationStatus:
        """Instruction, distance, target velocity and success for the ego at ``s`` on ``lane``."""
        assert self.plan is not None, "call new_route first"
        cfg = self.config
        if lane and not lane.startswith(":") and lane.rsplit("_", 1)[0] not in self.plan.index:
            self._reroute(engine, lane.rsplit("_", 1)[0])
        if lane:
            st = self.plan.state(lane, s)
            instruction, along = st.instruction, st.distance_to_target
        else:
            instruction, along = Instruction.FOLLOW_LANE, math.inf
        xy = math.hypot(x - self.target_xy[0], y - self.target_xy[1])
        near = min(along, xy) <= cfg.stop_distance
        target = 0.0 if near else cfg.cruise_speed
        success = xy <= cfg.target_radius and speed_kmh < cfg.stopped_speed
        return NavigationStatus(instruction, along, target, xy, success)

    def _reroute(self, engine: EngineCommands, edge: str) -> None:
        """The ego left the route: plan anew from where it is (as a satnav would)."""
        try:
            route = engine.route(edge, self.target_edge)
        except (RouteNotFoundError, KeyError, ValueError):
            return
        self.reroutes += 1
        self._set(route)
        engine.set_ego_route(self.vid, list(route.edges))
