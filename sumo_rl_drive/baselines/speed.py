"""Classical longitudinal control: desired acceleration → unified pedal, speed tracking, IDM."""

from __future__ import annotations

import math
from dataclasses import dataclass

from sumo_rl_drive.vehicle.config import VehicleParams


def pedal_for(accel: float, speed: float, params: VehicleParams) -> float:
    """The unified pedal in [-1, 1] that gives ``accel`` [m/s²] at ``speed`` [m/s] on a level
    road: drive force against drag and rolling resistance, or braking."""
    p = params
    v = max(speed, 0.0)
    resist = 0.5 * p.air_density * p.drag_coefficient * p.frontal_area * v * v
    resist += p.rolling_resistance * p.mass * p.gravity if v > 0.1 else 0.0
    force = p.mass * accel + resist
    if force >= 0.0:
        available = min(p.max_drive_force, p.max_power / max(v, 0.1))
        return min(force / available, 1.0)
    return max(force / (p.mass * p.max_brake_deceleration), -1.0)


@dataclass
class SpeedController:
    """Tracks a target speed with a proportional acceleration demand (and feed-forward of the
    resistances through :func:`pedal_for`).

    Attributes:
        params: the vehicle.
        gain: acceleration demand per speed error [1/s].
        max_accel: [m/s²]; max_decel: [m/s²] (positive number).
    """

    params: VehicleParams
    gain: float = 0.8
    max_accel: float = 2.5
    max_decel: float = 5.0

    def accel(self, speed: float, target: float) -> float:
        """Desired acceleration [m/s²] to reach ``target`` [m/s] from ``speed`` [m/s]."""
        return max(-self.max_decel, min(self.max_accel, self.gain * (target - speed)))

    def pedal(self, speed: float, target: float) -> float:
        if target <= 0.05 and speed < 0.3:
            return -1.0  # hold at standstill
        return pedal_for(self.accel(speed, target), speed, self.params)


@dataclass
class IDM:
    """The Intelligent Driver Model (Treiber et al. 2000) as a distance-keeping controller.

    a = a_max [1 - (v/v0)^4 - (s*/s)^2], s* = s0 + v T + v Δv / (2 sqrt(a_max b)).
    """

    max_accel: float = 2.0  # a_max [m/s²]
    comfort_decel: float = 3.0  # b [m/s²]
    time_headway: float = 1.4  # T [s]
    min_gap: float = 3.0  # s0 [m]
    max_decel: float = 8.0  # clip [m/s²]

    def accel(self, speed: float, target: float, gap: float | None, leader_speed: float) -> float:
        """Acceleration [m/s²] at ``speed`` toward ``target`` [m/s] behind a leader ``gap`` [m]
        ahead driving ``leader_speed`` [m/s] (``gap`` None: free road)."""
        v0 = max(target, 0.1)
        free = 1.0 - (max(speed, 0.0) / v0) ** 4
        inter = 0.0
        if gap is not None:
            dv = speed - leader_speed
            s_star = self.min_gap + max(
                0.0,
                speed * self.time_headway
                + speed * dv / (2.0 * math.sqrt(self.max_accel * self.comfort_decel)),
            )
            inter = (s_star / max(gap, 0.1)) ** 2
        a = self.max_accel * (free - inter)
        if target <= 0.05:
            a = min(a, -self.comfort_decel * min(1.0, speed / 2.0 + 0.2))
        return max(-self.max_decel, min(self.max_accel, a))
