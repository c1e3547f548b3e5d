"""Static obstacles placed ahead of the ego in its lane and removed once passed."""

from __future__ import annotations

import math
from collections.abc import Collection
from dataclasses import dataclass
from typing import Any

import numpy as np

from sumo_rl_drive.sim.config import ObstacleConfig
from sumo_rl_drive.sim.topology import Topology, follow_lane, road_ahead
from sumo_rl_drive.sim.vtypes import ensure_vtype

OBSTACLE_TYPE = "srd_obstacle"


@dataclass(frozen=True)
class Obstacle:
    """A placed obstacle: SUMO id, lane, front-bumper position on the lane [m]."""

    id: str
    lane: str
    pos: float
    x: float  # body centre [m]
    y: float  # body centre [m]


class Obstacles:
    """Places stationary vehicles (SUMO type ``srd_obstacle``) ahead of one ego.

    An obstacle is a SUMO vehicle held at speed 0 with lane changes off, so background traffic
    queues behind it or changes lanes around it. It is removed once the ego is
    ``remove_behind`` metres past it.
    """

    def __init__(self, api: Any, topology: Topology, ego: str) -> None:
        self.api = api
        self.topo = topology
        self.ego = ego
        self.config = ObstacleConfig()
        self.rng = np.random.default_rng(0)
        self.active: dict[str, Obstacle] = {}
        self.placed = 0
        self.removed = 0
        self._counter = 0
        self._step_length: float | None = None  # SUMO's step [s], asked once

    def configure(self, config: ObstacleConfig) -> None:
        self.config = config

    def reset(self, rng: np.random.Generator) -> None:
        self.rng = rng
        self.active = {}
        self.placed = 0
        self.removed = 0
        self._counter = 0

    def obstacles(self) -> tuple[Obstacle, ...]:
        """The active obstacles, ordered by id."""
        return tuple(self.active[k] for k in sorted(self.active))

    @property
    def busy(self) -> bool:
        """Whether :meth:`after_step` has anything to do (obstacles out or more to come)."""
        return bool(self.active) or self.config.rate > 0.0

    def after_step(self, alive: Collection[str] | None = None) -> None:
        """Per-step update: remove the obstacles the ego has passed, maybe place a new one.

        Args:
            alive: the ids of the vehicles in the simulation now (``vehicle.getIDList()``),
                when the caller has them; read here otherwise.
        """
        if not self.busy:
            return  # nothing to place or remove
        veh = self.api.vehicle
        if alive is None:
            alive = set(veh.getIDList())
        if self.ego not in alive:
            return
        ex, ey = veh.getPosition(self.ego)
        yaw = math.radians(90.0 - veh.getAngle(self.ego))
        hx, hy = math.cos(yaw), math.sin(yaw)
        behind = -self.config.remove_behind - self.config.length
        for oid, obs in list(self.active.items()):
            if oid not in alive:  # SUMO dropped it (e.g. teleported): forget it
                self.active.pop(oid)
                self.removed += 1
            elif (obs.x - ex) * hx + (obs.y - ey) * hy < behind:
                self._remove(oid)
            # else it stays: setSpeed(0) in place() holds it until removed
        rate = self.config.rate
        if (
            rate > 0
            and len(self.active) < self.config.max_active
            and self.rng.random() < rate * self._delta_t()
        ):
            self.place()

    def _delta_t(self) -> float:
        """SUMO's step length [s] (fixed for the simulation: asked once)."""
        if self._step_length is None:
            self._step_length = float(self.api.simulation.getDeltaT())
        return self._step_length

    def place(self, distance: float | None = None) -> Obstacle | None:
        """Put an obstacle ``distance`` [m] ahead of the ego (default: drawn) in its lane."""
        veh = self.api.vehicle
        lane = veh.getLaneID(self.ego)
        if lane not in self.topo.lanes:
            return None
        if distance is None:
            distance = float(self.rng.uniform(*self.config.distance_range))
        spot = follow_lane(self.topo, lane, veh.getLanePosition(self.ego), distance)
        if spot is None:
            return None
        lane_id, pos, _ = spot
        info = self.topo.lanes[lane_id]
        # front bumper on the lane, not at its very end (a vehicle there would arrive at once)
        pos = min(max(pos + self.config.length / 2, self.config.length), info.length - 0.1)
        x, y = self.api.simulation.convert2D(info.edge, pos - self.config.length / 2, info.index)
        for other in self.active.values():
            if np.hypot(other.x - x, other.y - y) < self.config.min_gap:
                return None
        self._ensure_type()
        oid = f"obstacle.{self.ego}.{self._counter}"
        self._counter += 1
        rid = f"{oid}.route"
        self.api.route.add(rid, road_ahead(self.topo, lane_id, 200.0))
        veh.add(
            oid,
            rid,
            typeID=OBSTACLE_TYPE,
            depart="now",
            departLane=str(info.index),
            departPos=f"{pos:.3f}",
            departSpeed="0",
        )
        veh.moveTo(oid, lane_id, pos)  # insert now, without insertion checks
        veh.setSpeedMode(oid, 0)
        veh.setLaneChangeMode(oid, 0)
        veh.setSpeed(oid, 0.0)
        obs = Obstacle(oid, lane_id, pos, float(x), float(y))
        self.active[oid] = obs
        self.placed += 1
        return obs

    def remove_all(self) -> None:
        """Take every active obstacle out of the simulation (its ego left the episode)."""
        for oid in sorted(self.active):
            self._remove(oid)

    def _remove(self, oid: str) -> None:
        try:
            self.api.vehicle.remove(oid)
        except self.api.TraCIException:
            pass
        self.active.pop(oid, None)
        self.removed += 1

    def _ensure_type(self) -> None:
        cfg = self.config
        ensure_vtype(self.api, OBSTACLE_TYPE, cfg.length, cfg.width, (200, 30, 30, 255))
