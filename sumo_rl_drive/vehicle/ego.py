"""The learning vehicle: our dynamics drive it, SUMO carries its pose so traffic reacts to it."""

from __future__ import annotations

import math

import numpy as np

from sumo_rl_drive.road.base import LanePose, RoadMap
from sumo_rl_drive.sim.egos import EgoMove
from sumo_rl_drive.vehicle.config import VehicleParams
from sumo_rl_drive.vehicle.dynamics import VehicleDynamics, VehicleState
from sumo_rl_drive.vehicle.geometry import Box2D, sumo_angle_from_yaw


class EgoVehicle:
    """One ego: the dynamics model plus its place on the road map.

    Each step: :meth:`drive` integrates the dynamics, :meth:`locate` finds the lane (keeping
    the previous lane through overlapping junction lanes, and the level at an overpass) and
    :meth:`sumo_move` gives the ``moveToXY`` command that puts the SUMO twin there (front-bumper
    reference point, edge/lane hint from our own lane match).
    """

    def __init__(self, vid: str, road: RoadMap, params: VehicleParams | None = None) -> None:
        self.vid = vid
        self.road = road
        self.dynamics = VehicleDynamics(params)
        self.params = self.dynamics.params
        self.pose: LanePose | None = None
        self.z = 0.0  # height of the road under the ego [m]
        self.last_lane: str | None = None  # last lane that was not inside a junction
        self._box: Box2D | None = None  # footprint of the current state (cached per step)

    # ------------------------------------------------------------------ placement
    def place(self, lane_id: str, s: float, speed: float = 0.0) -> VehicleState:
        """Put the body centre on the centre line of ``lane_id`` at ``s`` [m], along the lane."""
        lane = self.road.lane(lane_id)
        x, y, z = self.road.point_at(lane_id, s)
        xa, ya, _ = self.road.point_at(lane_id, s + 1.0)
        yaw = math.atan2(ya - y, xa - x)
        off = self.params.cog_to_body_centre  # CoG = body centre - off along the heading
        state = self.dynamics.reset(x - off * math.cos(yaw), y - off * math.sin(yaw), yaw, speed)
        self._box = None
        self.z = z
        self.pose = None
        self.last_lane = None if lane.internal else lane_id
        self.locate()
        return state

    def front_position(self) -> tuple[str, float]:
        """(lane, s of the front bumper) right after :meth:`place`, for inserting the twin."""
        assert self.pose is not None
        return self.pose.lane, min(
            self.pose.s + 0.5 * self.params.length, self.road.lane(self.pose.lane).length
        )

    # ------------------------------------------------------------------ per step
    def drive(self, throttle: float, steer: float, dt: float = 0.1) -> VehicleState:
        """Integrate the dynamics for ``dt`` [s] under the unified throttle and steering."""
        self._box = None
        return self.dynamics.step(throttle, steer, dt)

    def footprint(self) -> Box2D:
        """The body box at the current state [m, rad]."""
        if self._box is None:
            self._box = self.dynamics.footprint()
        return self._box

    def locate(self) -> LanePose | None:
        """Match the body centre to a lane (direction of travel and level respected)."""
        box = self.footprint()
        prefer = self.pose.lane if self.pose is not None else self.last_lane
        pose = self.road.locate(box.x, box.y, yaw=box.yaw, z=self.z, prefer=prefer)
        if pose is not None:
            lane = self.road.lane(pose.lane)
            self.z = self.road.height_at(pose.lane, pose.s)
            if not lane.internal:
                self.last_lane = pose.lane
        self.pose = pose
        return pose

    def sumo_move(self) -> EgoMove:
        """The command that puts the SUMO twin at the current pose."""
        box = self.footprint()
        h = 0.5 * box.length
        fx = box.x + h * math.cos(box.yaw)
        fy = box.y + h * math.sin(box.yaw)
        edge, lane = "", -1
        if self.pose is not None:
            info = self.road.lane(self.pose.lane)
            if info.internal:
                # inside a junction too, where the lanes of several connections overlap:
                # without the hint SUMO may map the twin onto another connection than the one
                # it drives; the hint is the lane of the front bumper (SUMO's reference point)
                ahead = self.pose.s + h - info.length
                if ahead > 0.0 and len(info.successors) == 1:
                    info = self.road.lane(info.successors[0])
            edge, lane = info.road, info.index
        return EgoMove(self.vid, fx, fy, float(sumo_angle_from_yaw(float(box.yaw))), edge, lane)

    def corners(self) -> np.ndarray:
        return self.footprint().corners()
