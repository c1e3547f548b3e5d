"""Classical lateral control: Stanley steering with road-curvature feed-forward."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sumo_rl_drive.road.base import LanePose, RoadMap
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
        span: half-length of the three-point circle that measures that curvature [m] (short,
            so junction turns are measured as they are).
    """

    road: RoadMap
    params: VehicleParams
    gain: float = 6.0
    soft: float = 2.0
    yaw_damping: float = 0.0
    preview: float = 0.0
    span: float = 5.0
    _lane: str | None = None

    def reset(self) -> None:
        self._lane = None

    def steer(
        self,
        state: VehicleState,
        z: float | None = None,
        lane: str | None = None,
        max_error: float = 1.0,
    ) -> float:
        """Steering control for ``state``; with ``lane``, track that lane's centre (e.g. the
        target of a lane change), the lateral error limited to ``max_error`` [m] so the change
        is gradual."""
        p = self.params
        lf = p.cog_to_front_axle
        fx = state.x + lf * math.cos(state.yaw)
        fy = state.y + lf * math.sin(state.yaw)
        pose: LanePose | None
        if lane is not None:
            pose = self.road.project(lane, fx, fy, yaw=state.yaw)
        else:
            pose = self.road.locate(fx, fy, yaw=state.yaw, z=z, prefer=self._lane)
        if pose is None:
            return 0.0
        self._lane = pose.lane
        v = max(state.speed, 0.0)
        kappa = self.road.exact_curvature(pose.lane, pose.s + self.preview, self.span)
        understeer = 1.0 + p.understeer_gradient * v * v / p.wheelbase
        delta = (
            math.atan(p.wheelbase * kappa) * understeer
            - pose.heading_error
            - math.atan(self.gain * max(-max_error, min(max_error, pose.offset)) / (v + self.soft))
            - self.yaw_damping * (state.yaw_rate - v * kappa)
        )
        return max(-1.0, min(1.0, -delta / p.max_steer_angle))


class PathTracker:
    """Stanley steering along a fixed polyline (e.g. the lanes of a planned route, junction
    lanes included, joined into one path), with three-point curvature feed-forward.

    The nearest path point is searched in a window after the previous one, so the path may
    cross itself.

    Args:
        points: (N, 2) path points [m].
        params: the vehicle.
        gain: Stanley gain k [1/s]; soft: v0 [m/s]; span: half-length of the curvature circle
            [m]; preview: feed-forward look-ahead [m]; max_error: lateral error used at most [m].
    """

    def __init__(
        self,
        points: np.ndarray,
        params: VehicleParams,
        gain: float = 4.0,
        soft: float = 2.0,
        span: float = 4.0,
        preview: float = 2.0,
        max_error: float = 0.6,
        reference: float | None = None,
    ) -> None:
        pts = np.asarray(points, dtype=np.float64)[:, :2]
        keep = np.concatenate([[True], np.linalg.norm(np.diff(pts, axis=0), axis=1) > 0.05])
        self.points = pts[keep]
        seg = np.diff(self.points, axis=0)
        self.lengths = np.linalg.norm(seg, axis=1)
        self.unit = seg / self.lengths[:, None]
        self.cum = np.concatenate([[0.0], np.cumsum(self.lengths)])
        self.params = params
        self.gain, self.soft, self.span, self.preview = gain, soft, span, preview
        self.max_error = max_error
        # the point of the car kept on the path, ahead of the CoG [m] (default: the front axle)
        self.reference = params.cog_to_front_axle if reference is None else reference
        self._i = 0

    @property
    def length(self) -> float:
        return float(self.cum[-1])

    def _nearest(self, x: float, y: float) -> tuple[float, float, float]:
        """(s along the path [m], signed lateral offset [m], path yaw [rad])."""
        lo = max(self._i - 3, 0)
        hi = min(self._i + 120, len(self.lengths))
        p0 = self.points[lo:hi]
        u = self.unit[lo:hi]
        d = np.array([x, y]) - p0
        t = np.clip((d * u).sum(axis=1), 0.0, self.lengths[lo:hi])
        foot = p0 + t[:, None] * u
        dist = np.linalg.norm(np.array([x, y]) - foot, axis=1)
        k = int(np.argmin(dist))
        self._i = lo + k
        ux, uy = u[k]
        lateral = ux * (y - foot[k, 1]) - uy * (x - foot[k, 0])
        return float(self.cum[lo + k] + t[k]), float(lateral), math.atan2(uy, ux)

    def point(self, s: float) -> tuple[float, float]:
        s = min(max(s, 0.0), self.length)
        return float(np.interp(s, self.cum, self.points[:, 0])), float(
            np.interp(s, self.cum, self.points[:, 1])
        )

    def curvature(self, s: float) -> float:
        from sumo_rl_drive.road.sumo_map import circle_curvature

        return circle_curvature(self.point(s - self.span), self.point(s), self.point(s + self.span))

    def progress(self, state: VehicleState) -> float:
        """How far along the path the front axle is [m]."""
        r = self.reference
        return self._nearest(state.x + r * math.cos(state.yaw), state.y + r * math.sin(state.yaw))[
            0
        ]

    def max_curvature(self, s: float, ahead: float) -> float:
        """The largest |curvature| [1/m] from ``s`` to ``s + ahead`` along the path."""
        return max(abs(self.curvature(s + d)) for d in np.linspace(0.0, ahead, 13))

    def steer(self, state: VehicleState) -> float:
        p = self.params
        r = self.reference
        s, offset, path_yaw = self._nearest(
            state.x + r * math.cos(state.yaw), state.y + r * math.sin(state.yaw)
        )
        v = max(state.speed, 0.0)
        kappa = self.curvature(s + self.preview)
        heading = (state.yaw - path_yaw + math.pi) % (2 * math.pi) - math.pi
        err = max(-self.max_error, min(self.max_error, offset))
        understeer = 1.0 + p.understeer_gradient * v * v / p.wheelbase
        delta = (
            math.atan(p.wheelbase * kappa) * understeer
            - heading
            - math.atan(self.gain * err / (v + self.soft))
        )
        return max(-1.0, min(1.0, -delta / p.max_steer_angle))
