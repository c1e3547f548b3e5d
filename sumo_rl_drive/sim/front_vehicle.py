"""The front vehicle of the adaptive tasks: appears ahead in the ego's lane, varies its speed."""

from __future__ import annotations

import math
from collections.abc import Collection
from typing import Any

import numpy as np

from sumo_rl_drive.sim.config import FrontVehicleConfig
from sumo_rl_drive.sim.topology import Topology, follow_lane, road_ahead
from sumo_rl_drive.sim.vtypes import ensure_vtype

FRONT_TYPE = "srd_front"
ROUTE_HORIZON = 3000.0  # the front vehicle's route reaches this far ahead [m]
SPEED_FACTOR = 2.0
"""The front vehicle's speed factor [-]: it may follow its target speed up to this many times
the speed limit. SUMO would draw one at insertion from its own random generator (the default
type's 10 % spread) and cap every target at factor × limit: a target the scenario drew would
then not be reached, and the episode would depend on SUMO's random state."""


class FrontVehicle:
    """One ego's front vehicle (SUMO id ``front.<ego>``).

    It is a SUMO vehicle on the road ahead of the ego, keeping its lane (lane changes off) and
    following a target speed drawn from ``speed_range`` anew at random intervals (whatever the
    speed limit: see :data:`SPEED_FACTOR`); SUMO's car-following model keeps it from hitting
    whatever is ahead of it. Nothing about it depends on SUMO's random state.
    """

    def __init__(self, api: Any, topology: Topology, ego: str) -> None:
        self.api = api
        self.topo = topology
        self.ego = ego
        self.vid = f"front.{ego}"
        self.config = FrontVehicleConfig()
        self.rng = np.random.default_rng(0)
        self.present = False
        self.target_speed = 0.0  # [m/s]
        self.appearances = 0
        self.speed_changes = 0
        self._next_change = 0.0  # simulation time of the next speed change [s]
        self._leave_at = 0.0  # [s]
        self._route_counter = 0
        self._step_length: float | None = None  # SUMO's step [s], asked once

    def configure(self, config: FrontVehicleConfig) -> None:
        self.config = config

    def reset(self, rng: np.random.Generator) -> None:
        """Start an episode (the simulation was reloaded, so no front vehicle exists)."""
        self.rng = rng
        self.present = False
        self.appearances = 0
        self.speed_changes = 0
        if self.config.start_probability > 0 and rng.random() < self.config.start_probability:
            self._appear()

    @property
    def busy(self) -> bool:
        """Whether :meth:`after_step` has anything to do (a vehicle present or one may come)."""
        return self.present or self.config.appear_rate > 0.0

    def after_step(self, alive: Collection[str] | None = None, now: float | None = None) -> None:
        """Per-step update: appear, change speed, leave.

        Args:
            alive: the ids of the vehicles in the simulation now (``vehicle.getIDList()``),
                when the caller has them; read here otherwise.
            now: the simulation time [s] (``simulation.getTime()``), likewise.
        """
        if not self.busy:
            return  # nothing can happen
        if alive is None:
            alive = set(self.api.vehicle.getIDList())
        if now is None:
            now = self.api.simulation.getTime()
        if self.ego not in alive:
            self.remove()  # no ego, no front vehicle
            return
        if (
            self.present
            and self.vid not in alive
            and self.vid not in self.api.simulation.getPendingVehicles()
        ):
            self.present = False  # arrived or removed by SUMO
        if not self.present:
            rate = self.config.appear_rate
            if rate > 0 and self.rng.random() < rate * self._delta_t():
                self._appear()
            return
        if self.vid not in alive:
            return  # still waiting for insertion
        if now >= self._leave_at or self._too_far():
            self.remove()
            return
        if now >= self._next_change:
            self._new_speed(now)
            self.speed_changes += 1
        self._extend_route()

    def _delta_t(self) -> float:
        """SUMO's step length [s] (fixed for the simulation: asked once)."""
        if self._step_length is None:
            self._step_length = float(self.api.simulation.getDeltaT())
        return self._step_length

    def remove(self) -> None:
        if self.present:
            try:
                self.api.vehicle.remove(self.vid)
            except self.api.TraCIException:
                pass
        self.present = False

    def distance(self) -> float | None:
        """Distance from the ego's front bumper to the front vehicle's rear [m], if ahead."""
        if not self.present:
            return None
        try:
            leader = self.api.vehicle.getLeader(self.ego, self.config.max_distance)
        except self.api.TraCIException:
            return None
        if leader and leader[0] == self.vid:
            return float(leader[1]) + self._min_gap()
        return None

    # ------------------------------------------------------------------ internals
    def _min_gap(self) -> float:
        # getLeader reports the gap minus the ego type's minGap
        return float(self.api.vehicle.getMinGap(self.ego))

    def _too_far(self) -> bool:
        ex, ey = self.api.vehicle.getPosition(self.ego)
        fx, fy = self.api.vehicle.getPosition(self.vid)
        return math.hypot(fx - ex, fy - ey) > self.config.max_distance

    def _ensure_type(self) -> None:
        cfg = self.config
        ensure_vtype(
            self.api, FRONT_TYPE, cfg.length, cfg.width, (230, 160, 30, 255),
            imperfection=0.0, accel=2.6, decel=4.5,
        )  # fmt: skip

    def _appear(self) -> bool:
        veh = self.api.vehicle
        if self.ego not in veh.getIDList():
            return False
        lane = veh.getLaneID(self.ego)
        if lane not in self.topo.lanes:  # on a junction: try again later
            return False
        lo, hi = self.config.distance_range
        gap = float(self.rng.uniform(lo, hi))
        # the front vehicle's reference point is its front bumper: rear = front - length
        spot = follow_lane(self.topo, lane, veh.getLanePosition(self.ego), gap + self.config.length)
        if spot is None:
            return False
        lane_id, pos, _ = spot
        info = self.topo.lanes[lane_id]
        pos = min(max(pos, self.config.length), info.length)
        self._ensure_type()
        edges = road_ahead(self.topo, lane_id, ROUTE_HORIZON)
        rid = f"{self.vid}.route{self._route_counter}"
        self._route_counter += 1
        self.api.route.add(rid, edges)
        now = self.api.simulation.getTime()
        self.target_speed = self._draw_speed()
        veh.add(
            self.vid,
            rid,
            typeID=FRONT_TYPE,
            depart="now",
            departLane=str(info.index),
            departPos=f"{pos:.3f}",
            departSpeed=f"{min(self.target_speed, veh.getSpeed(self.ego) + 5.0):.3f}",
        )
        # moveTo inserts a pending vehicle at once, without SUMO's insertion safety checks
        # (which refuse a spot in front of a fast ego)
        veh.moveTo(self.vid, lane_id, pos)
        veh.setSpeedFactor(self.vid, SPEED_FACTOR)
        veh.setLaneChangeMode(self.vid, 0)
        veh.setSpeed(self.vid, self.target_speed)
        self._next_change = now + float(self.rng.uniform(*self.config.speed_change_interval))
        self._leave_at = now + float(self.rng.uniform(*self.config.lifetime_range))
        self.present = True
        self.appearances += 1
        return True

    def _draw_speed(self) -> float:
        lo, hi = self.config.speed_range
        return float(self.rng.uniform(lo, hi)) / 3.6

    def _new_speed(self, now: float) -> None:
        self.target_speed = self._draw_speed()
        self.api.vehicle.setSpeed(self.vid, self.target_speed)
        self._next_change = now + float(self.rng.uniform(*self.config.speed_change_interval))

    def _extend_route(self) -> None:
        veh = self.api.vehicle
        route = veh.getRoute(self.vid)
        index = veh.getRouteIndex(self.vid)
        if index >= len(route) - 2:
            lane = self.topo.edge(route[-1]).lanes[0]  # the rightmost lane a car may use
            tail = road_ahead(self.topo, lane, ROUTE_HORIZON)
            if len(tail) > 1:
                veh.setRoute(self.vid, list(route[index:]) + tail[1:])
