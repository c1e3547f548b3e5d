"""Classical lateral control: Stanley steering with road-curvature feed-forward."""

from __future__ import annotations

import math
from dataclasses import dataclass

from sumo_rl_drive.road.base import RoadMap
from sumo_rl_drive.vehicle.config import VehicleParams
from sumo_rl_drive.vehicle.dynamics import VehicleState


@dataclass
class StanleyController:
    """Stanley steering (Hoffmann et al. 2007) at the front axle plus curvature feed-forward.

    Road-wheel angle (positive left) δ = atan(L·κ)·(1 + K_us·v²/(g·L)) − ψ_e − atan(k·e/(v+v0))
    − d·(r − v·κ), with e the front-axle offset from the lane centre (positive left), ψ_e the
    heading error, κ the lane curvature at the look-ahead point and r the yaw rate.
    Returns the steering control (positive = right) in [-1, 1].

    Attributes:
        road: the road map (privileged geometry: this is a reference controller).
        params: the vehicle.
        gain: k [1/s].
        soft: v0 [m/s].
        yaw_damping: d [s].
        preview: look-ahead of the curvature feed-forward [m].
    """

    road: RoadMap
    params: VehicleParams
    gain: float = 6.0
    soft: float = 2.0
    yaw_damping: float = 0.0
    preview: float = 0.0
    _lane: str | None = None

    def reset(self) -> None:
        self._lane = None

    def steer(self, state: VehicleState, z: float | None = None) -> float:
        p = self.params
        lf = p.cog_to_front_axle
        fx = state.x + lf * math.cos(state.yaw)
        fy = state.y + lf * math.sin(state.yaw)
        pose = self.road.locate(fx, fy, yaw=state.yaw, z=z, prefer=self._lane)
        if pose is None:
            return 0.0
        self._lane = pose.lane
        v = max(state.speed, 0.0)
        kappa = self.road.curvature(pose.lane, pose.s + self.preview, span=8.0)
        understeer = 1.0 + p.understeer_gradient * v * v / p.wheelbase
        delta = (
            math.atan(p.wheelbase * kappa) * understeer
            - pose.heading_error
            - math.atan(self.gain * pose.offset / (v + self.soft))
            - self.yaw_damping * (state.yaw_rate - v * kappa)
        )
        return max(-1.0, min(1.0, -delta / p.max_steer_angle))
