"""Dynamic single-track (bicycle) model of the ego vehicle, blended to kinematic at low speed.

Pure Python float math (no numpy in the hot loop: for a handful of scalars it is several times
faster than numpy). One :meth:`VehicleDynamics.step` integrates ``dt`` (0.1 s by default) in
sub-steps of ``VehicleParams.substep`` (0.01 s) with semi-implicit (symplectic) Euler: velocities
first (force terms by Euler, the transport terms +v·r, −u·r as an exact rotation, so that a
spinning car cannot gain energy numerically), then the pose with the new velocities.

Frame and sign conventions:

* world: x east [m], y north [m], yaw [rad] counter-clockwise from +x;
* body: longitudinal velocity ``speed`` forward [m/s], ``lateral_velocity`` to the left [m/s],
  ``yaw_rate`` counter-clockwise [rad/s];
* controls: ``throttle`` in [−1, 1] (≥ 0 drive, < 0 brake with |throttle|); ``steer`` in [−1, 1]
  (−1 full left, +1 full right). Positive steer turns **right** = clockwise = negative yaw rate.
  ``VehicleState.steer_angle`` follows the control's sign (positive = right).

See ``docs/vehicle.md`` for the equations.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from sumo_rl_drive.common.jit import njit
from sumo_rl_drive.vehicle.config import VehicleParams
from sumo_rl_drive.vehicle.geometry import Box2D

__all__ = ["VehicleDynamics", "VehicleState"]

_PI = math.pi
_TWO_PI = 2.0 * math.pi


@dataclass(frozen=True, slots=True)
class VehicleState:
    """Immutable snapshot of the ego vehicle after a step.

    Attributes:
        x: CoG x position [m] (east).
        y: CoG y position [m] (north).
        yaw: heading [rad], counter-clockwise from +x, wrapped to [−π, π).
        speed: longitudinal (body-forward) velocity [m/s]. Brakes and resistances bring it to
            0 and hold it there (no reverse, no creep); it is negative only while the car slides
            backwards after a spin of more than 90° (use ``max(speed, 0)`` or
            :attr:`ground_speed` for a speedometer reading).
        lateral_velocity: body-lateral velocity at the CoG [m/s], positive to the left.
        yaw_rate: yaw rate [rad/s], positive counter-clockwise (a right turn is negative).
        steer_angle: current road-wheel angle [rad], positive to the **right** (sign of the
            steering control).
        accel_long: body-frame longitudinal acceleration u̇ − v·r [m/s²], mean over the step.
        accel_lat: body-frame lateral acceleration v̇ + u·r [m/s²] (positive to the left),
            mean over the step.
    """

    x: float
    y: float
    yaw: float
    speed: float
    lateral_velocity: float
    yaw_rate: float
    steer_angle: float
    accel_long: float
    accel_lat: float

    @property
    def speed_kmh(self) -> float:
        """Longitudinal velocity [km/h]."""
        return self.speed * 3.6

    @property
    def ground_speed(self) -> float:
        """Magnitude of the CoG velocity over ground [m/s]."""
        return math.hypot(self.speed, self.lateral_velocity)

    @property
    def sideslip(self) -> float:
        """Vehicle sideslip angle β = atan2(v, u) [rad] (0 at standstill)."""
        if self.speed == 0.0 and self.lateral_velocity == 0.0:
            return 0.0
        return math.atan2(self.lateral_velocity, self.speed)


def _check_control(name: str, value: float) -> float:
    """Return ``value`` as float; raise ValueError if it is not finite or outside [−1, 1]."""
    try:
        f = float(value)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a real number in [-1, 1], got {value!r}") from exc
    if not math.isfinite(f):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if f < -1.0 or f > 1.0:
        raise ValueError(f"{name} must lie in [-1, 1], got {value!r}")
    return f


def _check_finite(name: str, value: float) -> float:
    try:
        f = float(value)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a real number, got {value!r}") from exc
    if not math.isfinite(f):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return f


class VehicleDynamics:
    """Ego-vehicle dynamics: dynamic bicycle model with saturating tyres, blended to kinematic.

    Usage::

        car = VehicleDynamics(VehicleParams())
        car.reset(x=0.0, y=0.0, yaw=0.0, speed=0.0)
        state = car.step(throttle=1.0, steer=0.0)  # 0.1 s at full throttle

    The pose (x, y) is that of the centre of gravity; :meth:`footprint` gives the body box.
    """

    __slots__ = (
        "_ax",
        "_c",
        "_delta",
        "_params",
        "_r",
        "_state",
        "_u",
        "_v",
        "_x",
        "_y",
        "_yaw",
    )

    def __init__(self, params: VehicleParams | None = None) -> None:
        """Build the model; ``params`` defaults to :class:`VehicleParams` ()."""
        p = params if params is not None else VehicleParams()
        self._params = p
        m = p.mass
        g = p.gravity
        mg = m * g
        lf = p.cog_to_front_axle
        lr = p.cog_to_rear_axle
        wb = p.wheelbase
        self._c = (
            1.0 / m,  # 0 inv_m
            1.0 / p.yaw_inertia,  # 1 inv_iz
            lf,  # 2
            lr,  # 3
            1.0 / wb,  # 4 inv_L
            mg,  # 5
            1.0 / mg,  # 6
            mg * lr / wb,  # 7 static front load
            m * p.cog_height / wb,  # 8 load transfer per (m/s²)
            p.max_power,  # 9
            p.max_drive_force,  # 10
            p.drive_split_front,  # 11
            p.max_speed,  # 12
            m * p.max_brake_deceleration,  # 13 nominal full-brake force
            0.5 * p.air_density * p.drag_coefficient * p.frontal_area,  # 14
            p.rolling_resistance * mg,  # 15
            p.friction_coefficient,  # 16
            p.tyre_b_front,  # 17
            p.tyre_b_rear,  # 18
            p.tyre_c,  # 19
            p.tyre_e,  # 20
            p.max_steer_angle,  # 21
            p.max_steer_rate,  # 22
            p.kinematic_blend_low,  # 23
            1.0 / (p.kinematic_blend_high - p.kinematic_blend_low),  # 24
            p.substep,  # 25
        )
        self._x = self._y = self._yaw = 0.0
        self._u = self._v = self._r = self._delta = self._ax = 0.0
        self._state = self._make_state(0.0, 0.0)

    # ------------------------------------------------------------------------------------------
    @property
    def params(self) -> VehicleParams:
        """The model's parameters."""
        return self._params

    @property
    def state(self) -> VehicleState:
        """The current state (after the last :meth:`reset` or :meth:`step`)."""
        return self._state

    def _make_state(self, accel_long: float, accel_lat: float) -> VehicleState:
        return VehicleState(
            self._x,
            self._y,
            self._yaw,
            self._u,
            self._v,
            self._r,
            -self._delta,
            accel_long,
            accel_lat,
        )

    def reset(self, x: float, y: float, yaw: float, speed: float = 0.0) -> VehicleState:
        """Place the car at CoG position (x, y) [m], heading yaw [rad], driving straight.

        Args:
            x: CoG x [m].
            y: CoG y [m].
            yaw: heading [rad], counter-clockwise from +x.
            speed: initial longitudinal velocity [m/s], ≥ 0.

        Lateral velocity, yaw rate, steering angle and accelerations start at 0.
        """
        x = _check_finite("x", x)
        y = _check_finite("y", y)
        yaw = _check_finite("yaw", yaw)
        speed = _check_finite("speed", speed)
        if speed < 0.0:
            raise ValueError(f"speed must be >= 0 (no reverse), got {speed!r}")
        self._x, self._y = x, y
        self._yaw = (yaw + _PI) % _TWO_PI - _PI
        self._u = speed
        self._v = self._r = self._delta = self._ax = 0.0
        self._state = self._make_state(0.0, 0.0)
        return self._state

    def footprint(self) -> Box2D:
        """The body's bounding box at the current pose (centre, yaw, length, width) [m, rad]."""
        p = self._params
        off = p.cog_to_body_centre
        return Box2D(
            self._x + off * math.cos(self._yaw),
            self._y + off * math.sin(self._yaw),
            self._yaw,
            p.length,
            p.width,
        )

    # ------------------------------------------------------------------------------------------
    def step(self, throttle: float, steer: float, dt: float = 0.1) -> VehicleState:
        """Advance the model by ``dt`` seconds under constant controls.

        Args:
            throttle: unified pedal in [−1, 1]: ≥ 0 drive (fraction of available force),
                < 0 brake with |throttle| (fraction of the full-brake force).
            steer: steering in [−1, 1]: −1 full left, +1 full right. It sets the target
                road-wheel angle ``steer · max_steer_angle``, reached at ``max_steer_rate``.
            dt: step length [s], in (0, 1].

        Returns:
            The new :class:`VehicleState` (also available as :attr:`state`).

        Raises:
            ValueError: a control is NaN/inf or outside [−1, 1], or ``dt`` is invalid.
        """
        a_cmd = _check_control("throttle", throttle)
        s_cmd = _check_control("steer", steer)
        dt = _check_finite("dt", dt)
        if dt <= 0.0 or dt > 1.0:
            raise ValueError(f"dt must lie in (0, 1] s, got {dt!r}")
        x, y, yaw, u, v, r, delta, ax, mean_ax, mean_ay = (_INTEGRATE or integrator())(
            self._c, self._x, self._y, self._yaw, self._u, self._v, self._r, self._delta,
            self._ax, a_cmd, s_cmd, dt,
        )  # fmt: skip
        self._x, self._y = x, y
        self._yaw = (yaw + _PI) % _TWO_PI - _PI
        self._u, self._v, self._r = u, v, r
        self._delta, self._ax = delta, ax
        self._state = VehicleState(x, y, self._yaw, u, v, r, -delta, mean_ax, mean_ay)
        return self._state


def _integrate(
    consts: tuple[float, ...],
    x: float,
    y: float,
    yaw: float,
    u: float,
    v: float,
    r: float,
    delta: float,
    ax: float,
    a_cmd: float,
    s_cmd: float,
    dt: float,
) -> tuple[float, float, float, float, float, float, float, float, float, float]:
    """Integrate ``dt`` [s] from the state (x, y [m], yaw [rad], u, v [m/s], r [rad/s], delta
    [rad], ax [m/s²]) under the checked controls; ``consts`` are the model constants of
    :meth:`VehicleDynamics.__init__`. Returns the new state, then the mean longitudinal and
    lateral accelerations [m/s²]. Pure float math, so that numba can compile it unchanged."""
    (
        inv_m,
        inv_iz,
        lf,
        lr,
        inv_wb,
        mg,
        inv_mg,
        fzf0,
        k_transfer,
        p_max,
        f_max,
        split_f,
        v_max,
        f_brake_full,
        c_drag,
        f_roll,
        mu,
        b_f,
        b_r,
        c_shape,
        e_curv,
        delta_max,
        delta_rate,
        v_lo,
        inv_blend,
        h_nom,
    ) = consts
    n = max(1, math.ceil(dt / h_nom - 1e-9))
    h = dt / n
    inv_h = 1.0 / h

    thr = a_cmd if a_cmd > 0.0 else 0.0
    f_brake = -a_cmd * f_brake_full if a_cmd < 0.0 else 0.0
    delta_target = -s_cmd * delta_max  # internal road-wheel angle: counter-clockwise positive
    d_step = delta_rate * h
    split_r = 1.0 - split_f
    fz_min = 0.05 * mg
    fz_max = mg - fz_min
    dv_lim = mu * mg * inv_m  # friction-limited lateral acceleration [m/s²]
    dr_lim = mu * mg * (lf if lf > lr else lr) * inv_iz  # friction-limited yaw accel [rad/s²]

    atan = math.atan
    atan2 = math.atan2
    sin = math.sin
    cos = math.cos
    sqrt = math.sqrt

    sum_ax = 0.0
    sum_ay = 0.0

    for _ in range(n):
        # steering actuator: first-order position servo with a rate limit
        dd = delta_target - delta
        if dd > d_step:
            dd = d_step
        elif dd < -d_step:
            dd = -d_step
        delta += dd

        # drive force: torque-limited, then power-limited, faded out at the speed limit
        if thr > 0.0 and u < v_max:
            f_av = f_max if u * f_max <= p_max else p_max / u
            if v_max - u < 1.0:
                f_av *= v_max - u
            f_drive = thr * f_av
        else:
            f_drive = 0.0

        # axle loads with longitudinal load transfer (from the previous sub-step's ax)
        fzf = fzf0 - k_transfer * ax
        if fzf < fz_min:
            fzf = fz_min
        elif fzf > fz_max:
            fzf = fz_max
        fzr = mg - fzf
        muf = mu * fzf
        mur = mu * fzr

        # longitudinal tyre forces: brakes oppose the rolling direction, distributed in
        # proportion to axle load (ideal EBD); each axle limited to μ·F_z (ABS / TC)
        sgn = 1.0 if u > 0.0 else (-1.0 if u < 0.0 else 0.0)
        fxf = split_f * f_drive - sgn * f_brake * fzf * inv_mg
        fxr = split_r * f_drive - sgn * f_brake * fzr * inv_mg
        if fxf > muf:
            fxf = muf
        elif fxf < -muf:
            fxf = -muf
        if fxr > mur:
            fxr = mur
        elif fxr < -mur:
            fxr = -mur
        f_res_mag = c_drag * u * u + f_roll
        f_res = sgn * f_res_mag
        # deceleration the resistive forces (brakes, drag, rolling) can supply: they may bring
        # the car to rest but never reverse it; at rest they hold it (static friction)
        res = f_res_mag
        if f_brake > 0.0:
            res += (abs(fxf) + abs(fxr)) if sgn != 0.0 else min(f_brake, mu * mg)
        res *= inv_m

        # blend weight: 0 = kinematic, 1 = dynamic
        w = (sqrt(u * u + v * v) - v_lo) * inv_blend
        if w >= 1.0:
            w = 1.0
        elif w <= 0.0:
            w = 0.0

        if w > 0.0:
            # slip angles from the wheel-frame velocities (also valid when sliding backwards
            # after a spin: |u_w| keeps α in [−π/2, π/2]); magic-formula lateral forces with
            # peak μ·F_z; friction circle: where |(F_x, F_y)| > μ·F_z both are scaled down
            # (the resultant keeps its direction, so a sliding axle still damps the motion)
            cd = cos(delta)
            sd = sin(delta)
            vyf = v + lf * r
            alpha_f = -atan2(vyf * cd - u * sd, abs(u * cd + vyf * sd))
            alpha_r = -atan2(v - lr * r, abs(u))
            bx = b_f * alpha_f
            fyf = muf * sin(c_shape * atan(bx - e_curv * (bx - atan(bx))))
            bx = b_r * alpha_r
            fyr = mur * sin(c_shape * atan(bx - e_curv * (bx - atan(bx))))
            ff = fxf * fxf + fyf * fyf
            if ff > muf * muf:
                k = muf / sqrt(ff)
                fxf *= k
                fyf *= k
            ff = fxr * fxr + fyr * fyr
            if ff > mur * mur:
                k = mur / sqrt(ff)
                fxr *= k
                fyr *= k
            fy_front = fyf * cd + fxf * sd
            # body-frame force accelerations; the transport terms +v·r, −u·r are applied
            # below as an exact rotation of (u, v)
            du = (fxf * cd - fyf * sd + fxr - f_res) * inv_m
            dv = (fy_front + fyr) * inv_m
            dr = (lf * fy_front - lr * fyr) * inv_iz
            if w < 1.0:
                t = math.tan(delta) * inv_wb
                dv_k = (u * lr * t - v) * inv_h
                dr_k = (u * t - r) * inv_h
                dv_k = dv_lim if dv_k > dv_lim else (-dv_lim if dv_k < -dv_lim else dv_k)
                dr_k = dr_lim if dr_k > dr_lim else (-dr_lim if dr_k < -dr_lim else dr_k)
                wk = 1.0 - w
                du = w * du + wk * (fxf + fxr - f_res) * inv_m
                dv = w * dv + wk * dv_k
                dr = w * dr + wk * dr_k
        else:
            # kinematic bicycle: v and r are driven onto u·l_r·tanδ/L and u·tanδ/L within one
            # sub-step, at no more than the friction-limited accelerations
            t = math.tan(delta) * inv_wb
            du = (fxf + fxr - f_res) * inv_m
            dv = (u * lr * t - v) * inv_h
            dr = (u * t - r) * inv_h
            dv = dv_lim if dv > dv_lim else (-dv_lim if dv < -dv_lim else dv)
            dr = dr_lim if dr > dr_lim else (-dr_lim if dr < -dr_lim else dr)

        # semi-implicit Euler: velocities, then the pose with the new velocities.
        # 1) forces; brakes and resistances may stop the car but never reverse it
        u1 = u + h * du
        if sgn > 0.0:
            if u1 < 0.0:
                u1 = u + h * (du + res)  # keep only the non-resistive part
                if u1 > 0.0:
                    u1 = 0.0
        elif sgn < 0.0:
            if u1 > 0.0:
                u1 = u + h * (du - res)
                if u1 < 0.0:
                    u1 = 0.0
        elif u1 > h * res:
            u1 -= h * res
        elif u1 < -h * res:
            u1 += h * res
        else:
            u1 = 0.0  # held at rest: no creep
        v1 = v + h * dv
        r_new = r + h * dr
        # 2) transport terms u̇ = +v·r, v̇ = −u·r (dynamic part) as an exact rotation by
        # θ = w·r·h (Cayley form, norm-preserving): explicit Euler would add energy in spins
        wk = 1.0 - w
        sum_ax += (u1 - u) * inv_h - wk * v * r
        sum_ay += (v1 - v) * inv_h + wk * u * r
        ax = (u1 - u) * inv_h
        if w > 0.0:
            th = 0.25 * w * h * (r + r_new)  # half angle, mid-step yaw rate
            den = 1.0 / (1.0 + th * th)
            c = (1.0 - th * th) * den
            s = 2.0 * th * den
            u, v = c * u1 + s * v1, c * v1 - s * u1
        else:
            u, v = u1, v1
        r = r_new
        yaw += h * r
        c = cos(yaw)
        s = sin(yaw)
        x += h * (u * c - v * s)
        y += h * (u * s + v * c)
    return x, y, yaw, u, v, r, delta, ax, sum_ax / n, sum_ay / n


_INTEGRATE: Callable[..., Any] | None = None  # resolved at the first step (no import-time JIT)


def integrator() -> Callable[..., Any]:
    """The integration function in use: :func:`_integrate` compiled by numba when available
    (loaded from numba's on-disk cache after the first compilation), else :func:`_integrate`."""
    global _INTEGRATE
    if _INTEGRATE is None:
        _INTEGRATE = njit(_integrate) or _integrate
    return _INTEGRATE


def jit_active() -> bool:
    """Whether the integration runs numba-compiled."""
    return integrator() is not _integrate
