"""The read-only snapshot of one step that observations and rewards see (never the env)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from sumo_rl_drive.common.frozen import fast_init
from sumo_rl_drive.road.base import LaneChange
from sumo_rl_drive.sim.obstacles import Obstacle
from sumo_rl_drive.sim.signals import NextSignal
from sumo_rl_drive.vehicle.collision import Collision
from sumo_rl_drive.vehicle.dynamics import VehicleState
from sumo_rl_drive.vehicle.geometry import Box2D

NO_FRONT_DISTANCE = 100.0  # distance reported when no vehicle is ahead within it [m]


@fast_init
@dataclass(frozen=True)
class Controls:
    """Absolute control values in [-1, 1]: unified throttle (< 0 brakes) and steering."""

    throttle: float = 0.0
    steer: float = 0.0


@fast_init
@dataclass(frozen=True)
class Scene:
    """What a renderer draws: the ego and the vehicles around it on its level.

    Attributes:
        ego: the ego body box [m, rad].
        z: height of the road under the ego [m].
        centres: other vehicles' body centres (N, 2) [m].
        yaws: (N,) [rad]; lengths, widths: (N,) [m]; obstacle: (N,) whether each is an obstacle.
        target: navigation target (x, y) [m], or None.
        speeds: (N,) the other vehicles' speeds [m/s] (None: not known; the privileged
            observation reads them).
        signals: traffic light id -> SUMO state string (None: a map without lights): the
            stop lines are drawn in their state.
    """

    ego: Box2D
    z: float
    centres: NDArray[np.float64]
    yaws: NDArray[np.float64]
    lengths: NDArray[np.float64]
    widths: NDArray[np.float64]
    obstacle: NDArray[np.bool_]
    target: tuple[float, float] | None = None
    speeds: NDArray[np.float64] | None = None
    signals: dict[str, str] | None = None


@fast_init
@dataclass(frozen=True)
class DrivingState:
    """Everything about one step that an observation or a reward may use.

    Attributes:
        vehicle: the ego's dynamic state (SI units).
        controls: controls applied this step; prev_controls: those of the step before.
        lane: lane id the ego is on ("" when none was found).
        offset: lateral offset from the lane centre, positive to the left [m].
        heading_error: vehicle axis minus lane tangent [rad] (positive: pointing left).
        curvature: signed road curvature at the ego [1/m] (positive: bends left).
        lane_width: [m].
        lane_change: lane change this step.
        collision: collision check result.
        off_road: whether the body left the drivable area.
        target_speed: target velocity [km/h] (NaN where the task has none).
        front_distance: distance to the vehicle ahead in the lane [m], capped at 100.
        front_speed: that vehicle's speed [km/h] (0 when there is none).
        instruction: navigation instruction code (0 where the task has none).
        distance_to_target: along the route [m] (NaN where the task has none).
        success: the task's success criterion held at this step.
        step: steps taken in the episode (1 after the first step).
        max_offset: the task's o_m [m] (inf where it has none).
        terminal: the step ends the episode (too large an offset, a collision, or a red light
            run where the task ends episodes for it).
        scene: what a renderer draws.
        lane_s: where the ego's body centre is along ``lane`` [m] (NaN when no lane).
        obstacles: the active obstacles placed for the ego (obstacle avoidance).
        route: the navigation route's edges (the current plan; empty without navigation).
        right_of_way: whether the ego has the right of way at its current or next junction
            within 50 m (``info["right_of_way"]``; None: no junction, or not known).
        signal: the next traffic light on the ego's route (None: none).
        red_light: the ego entered a junction this step while its light showed red.

    ``obstacles``, ``route`` and ``right_of_way`` are read only by the privileged observation
    (:mod:`sumo_rl_drive.envs.privileged`).
    """

    vehicle: VehicleState
    controls: Controls
    prev_controls: Controls
    lane: str
    offset: float
    heading_error: float
    curvature: float
    lane_width: float
    lane_change: LaneChange
    collision: Collision
    off_road: bool
    target_speed: float
    front_distance: float
    front_speed: float
    instruction: int
    distance_to_target: float
    success: bool
    step: int
    max_offset: float
    terminal: bool
    scene: Scene
    lane_s: float = math.nan
    obstacles: tuple[Obstacle, ...] = ()
    route: tuple[str, ...] = ()
    right_of_way: bool | None = None
    signal: NextSignal | None = None
    red_light: bool = False

    @property
    def speed_kmh(self) -> float:
        """Speedometer reading [km/h] (never negative)."""
        return max(self.vehicle.speed, 0.0) * 3.6
