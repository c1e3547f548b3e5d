"""Physics checks of the ego-vehicle dynamics (no SUMO)."""

from __future__ import annotations

import math
import os
import random
import subprocess
import sys

import numpy as np
import pydantic
import pytest

from sumo_rl_drive.vehicle import VehicleDynamics, VehicleParams, VehicleState, dynamics

KMH = 1.0 / 3.6
DT = 0.1


def _fit_circle(xy: np.ndarray) -> tuple[float, float, float]:
    """Least-squares (Kåsa) circle fit: centre x, centre y, radius [m]."""
    x, y = xy[:, 0], xy[:, 1]
    a = np.column_stack([x, y, np.ones_like(x)])
    b = x * x + y * y
    (c0, c1, c2), *_ = np.linalg.lstsq(a, b, rcond=None)
    cx, cy = c0 / 2.0, c1 / 2.0
    return float(cx), float(cy), float(math.sqrt(c2 + cx * cx + cy * cy))


def _speed_hold(
    car: VehicleDynamics, target: float, steer: float, steps: int
) -> list[VehicleState]:
    """Drive with a P speed controller at a constant steering input; returns the states."""
    out = []
    for _ in range(steps):
        u = car.state.speed
        thr = float(np.clip(0.05 + 0.5 * (target - u), -1.0, 1.0))
        out.append(car.step(thr, steer))
    return out


@pytest.fixture
def car() -> VehicleDynamics:
    return VehicleDynamics(VehicleParams())


# --- longitudinal ---------------------------------------------------------------------------


def test_zero_to_hundred_time(car: VehicleDynamics) -> None:
    car.reset(0.0, 0.0, 0.0)
    t, prev = 0.0, 0.0
    target = 100.0 * KMH
    while car.state.speed < target:
        prev = car.state.speed
        car.step(1.0, 0.0)
        t += DT
        assert t < 20.0
    # interpolate the crossing inside the last step
    t_cross = t - DT + DT * (target - prev) / (car.state.speed - prev)
    assert 5.0 <= t_cross <= 6.5, t_cross
    # straight line: no lateral motion at all
    assert car.state.y == 0.0 and car.state.yaw == 0.0


def test_braking_distance_from_100(car: VehicleDynamics) -> None:
    v0 = 100.0 * KMH
    car.reset(0.0, 0.0, 0.0, speed=v0)
    steps = 0
    while car.state.speed > 0.0:
        car.step(-1.0, 0.0)
        steps += 1
        assert steps < 100
    expected = v0 * v0 / (2.0 * 9.0)
    assert car.state.x == pytest.approx(expected, rel=0.10)
    mean_decel = v0 / (steps * DT)
    assert 8.0 < mean_decel < 10.5
    # keep braking: stays stopped, no reverse
    x_stop = car.state.x
    for _ in range(50):
        s = car.step(-1.0, 0.0)
        assert s.speed == 0.0
    assert abs(car.state.x - x_stop) < 1e-9


def test_braking_is_friction_limited_on_low_mu() -> None:
    params = VehicleParams(friction_coefficient=0.5)
    car = VehicleDynamics(params)
    v0 = 20.0
    car.reset(0.0, 0.0, 0.0, speed=v0)
    while car.state.speed > 0.0:
        car.step(-1.0, 0.0)
    # about μ·g = 4.9 m/s² instead of 9 m/s² (drag and rolling resistance add a little)
    assert car.state.x == pytest.approx(v0 * v0 / (2.0 * 0.5 * 9.81), rel=0.10)


def test_top_speed_at_least_200(car: VehicleDynamics) -> None:
    car.reset(0.0, 0.0, 0.0)
    for _ in range(900):  # 90 s at full throttle
        car.step(1.0, 0.0)
    v = car.state.speed
    assert v >= 200.0 * KMH
    assert v <= car.params.max_speed + 1e-9  # the electronic limiter holds


def test_power_limited_acceleration(car: VehicleDynamics) -> None:
    p = car.params
    u = 30.0
    car.reset(0.0, 0.0, 0.0, speed=u)
    s = car.step(1.0, 0.0)
    drag = 0.5 * p.air_density * p.drag_coefficient * p.frontal_area * u * u
    roll = p.rolling_resistance * p.mass * p.gravity
    expected = (p.max_power / u - drag - roll) / p.mass
    assert s.accel_long == pytest.approx(expected, rel=0.03)


def test_coasting_decelerates_by_drag_and_rolling(car: VehicleDynamics) -> None:
    p = car.params
    u = 40.0
    car.reset(0.0, 0.0, 0.0, speed=u)
    s = car.step(0.0, 0.0)
    drag = 0.5 * p.air_density * p.drag_coefficient * p.frontal_area * u * u
    roll = p.rolling_resistance * p.mass * p.gravity
    assert s.accel_long == pytest.approx(-(drag + roll) / p.mass, rel=0.02)


# --- standstill -----------------------------------------------------------------------------


@pytest.mark.parametrize("pedal", [0.0, -0.3, -1.0, 0.005])
def test_no_creep_at_rest(car: VehicleDynamics, pedal: float) -> None:
    # 0.005 throttle is below the rolling resistance: the car must not move either
    car.reset(10.0, -5.0, 0.7)
    for _ in range(100):
        s = car.step(pedal, 0.0)
        assert s.speed == 0.0
    assert math.hypot(s.x - 10.0, s.y + 5.0) < 1e-3
    assert s.yaw == pytest.approx(0.7, abs=1e-12)


def test_stable_at_standstill_with_full_steering(car: VehicleDynamics) -> None:
    car.reset(0.0, 0.0, 0.0)
    angles = []
    for k in range(200):
        steer = 1.0 if (k // 20) % 2 == 0 else -1.0
        s = car.step(0.0 if k < 100 else -1.0, steer)
        angles.append(s.steer_angle)
        assert s.speed == 0.0 and s.lateral_velocity == 0.0 and s.yaw_rate == 0.0
    assert math.hypot(s.x, s.y) < 1e-3 and s.yaw == 0.0
    dmax = car.params.max_steer_angle
    assert max(angles) == pytest.approx(dmax) and min(angles) == pytest.approx(-dmax)
    assert all(math.isfinite(a) for a in angles)


def test_steering_rate_limit(car: VehicleDynamics) -> None:
    car.reset(0.0, 0.0, 0.0)
    s = car.step(0.0, 1.0)
    assert s.steer_angle == pytest.approx(car.params.max_steer_rate * DT)
    for _ in range(10):
        s = car.step(0.0, 1.0)
    assert s.steer_angle == pytest.approx(car.params.max_steer_angle)
    dmax, rate = car.params.max_steer_angle, car.params.max_steer_rate
    s = car.step(0.0, 0.5)
    assert s.steer_angle == pytest.approx(dmax - rate * DT)
    for _ in range(3):
        s = car.step(0.0, 0.5)
    assert s.steer_angle == pytest.approx(0.5 * dmax)


def test_pull_away_from_rest_with_full_lock(car: VehicleDynamics) -> None:
    """Kinematic regime: the CoG path at full lock has the kinematic bicycle radius."""
    p = car.params
    car.reset(0.0, 0.0, 0.0)
    for _ in range(10):  # steer to full left lock at standstill
        car.step(0.0, -1.0)
    states = _speed_hold(car, 0.8, -1.0, 400)
    xy = np.array([(s.x, s.y) for s in states[100:]])
    _, _, radius = _fit_circle(xy)
    lr = p.cog_to_rear_axle
    expected = math.hypot(lr, p.wheelbase / math.tan(p.max_steer_angle))
    assert radius == pytest.approx(expected, rel=0.03)
    assert all(s.yaw_rate > 0.0 for s in states[100:])  # left = counter-clockwise


# --- lateral --------------------------------------------------------------------------------


@pytest.mark.parametrize("steer", [0.06, -0.1])
def test_steady_state_cornering(car: VehicleDynamics, steer: float) -> None:
    p = car.params
    target = 60.0 * KMH
    car.reset(0.0, 0.0, 0.0, speed=target)
    _speed_hold(car, target, steer, 150)  # settle
    states = _speed_hold(car, target, steer, 150)
    xy = np.array([(s.x, s.y) for s in states])
    _, _, radius = _fit_circle(xy)
    # path speed from the travelled arc length, independent of the state's velocities
    arc = float(np.sum(np.hypot(np.diff(xy[:, 0]), np.diff(xy[:, 1]))))
    v_path = arc / ((len(states) - 1) * DT)
    a_lat = np.array([s.accel_lat for s in states])
    assert np.std(a_lat) < 0.02 * abs(np.mean(a_lat))  # steady state
    assert abs(np.mean(a_lat)) == pytest.approx(v_path**2 / radius, rel=0.05)
    # right steer -> clockwise (negative) yaw rate and rightward (negative) lateral acceleration
    assert np.sign(np.mean(a_lat)) == -np.sign(steer)
    assert all(np.sign(s.yaw_rate) == -np.sign(steer) for s in states)
    # and the radius agrees with linear bicycle theory R = (L + K·v²)/δ
    delta = abs(steer) * p.max_steer_angle
    r_theory = (p.wheelbase + p.understeer_gradient * v_path**2) / delta
    assert radius == pytest.approx(r_theory, rel=0.10)
    # understeer: larger radius than the kinematic (Ackermann) one
    assert radius > p.wheelbase / math.tan(delta)


def test_sign_convention_positive_steer_turns_right(car: VehicleDynamics) -> None:
    car.reset(0.0, 0.0, 0.0, speed=30.0 * KMH)
    for _ in range(20):
        s = car.step(0.1, 0.5)
    assert s.yaw < 0.0 and s.yaw_rate < 0.0 and s.y < 0.0 and s.steer_angle > 0.0
    car.reset(0.0, 0.0, 0.0, speed=30.0 * KMH)
    for _ in range(20):
        s = car.step(0.1, -0.5)
    assert s.yaw > 0.0 and s.yaw_rate > 0.0 and s.y > 0.0 and s.steer_angle < 0.0


def test_left_right_mirror_symmetry(car: VehicleDynamics) -> None:
    other = VehicleDynamics(car.params)
    car.reset(0.0, 0.0, 0.0, speed=25.0)
    other.reset(0.0, 0.0, 0.0, speed=25.0)
    rng = np.random.default_rng(3)
    for _ in range(100):
        thr, st = rng.uniform(-1, 1), rng.uniform(-1, 1)
        a, b = car.step(thr, st), other.step(thr, -st)
        assert a.x == pytest.approx(b.x, abs=1e-9)
        assert a.y == pytest.approx(-b.y, abs=1e-9)
        assert a.yaw == pytest.approx(-b.yaw, abs=1e-9)


def test_blend_zone_is_smooth(car: VehicleDynamics) -> None:
    """Accelerating gently through 1-3 m/s with steering: no jumps in yaw rate or lateral accel."""
    car.reset(0.0, 0.0, 0.0)
    states = [car.step(0.15, 0.3) for _ in range(60)]
    assert states[-1].speed > 4.0
    r = np.array([s.yaw_rate for s in states])
    ay = np.array([s.accel_lat for s in states])
    assert np.max(np.abs(np.diff(r))) < 0.05  # [rad/s] per 0.1 s step
    assert np.max(np.abs(np.diff(ay))) < 0.5  # [m/s²] per 0.1 s step


def test_gentle_steering_at_high_speed_is_stable(car: VehicleDynamics) -> None:
    car.reset(0.0, 0.0, 0.0, speed=150.0 * KMH)
    for _ in range(50):
        s = car.step(0.2, 0.02)
        assert abs(s.sideslip) < math.radians(2.0)
    assert abs(s.accel_lat) < 0.6 * 9.81


@pytest.mark.parametrize(
    ("pedal", "min_beta_deg"),
    [(0.0, 45.0), (1.0, 15.0), (-1.0, 10.0)],  # lift-off spins; power and brake slides
)
def test_full_steer_step_at_150_kmh_slides_or_spins(
    car: VehicleDynamics, pedal: float, min_beta_deg: float
) -> None:
    p = car.params
    v0 = 150.0 * KMH
    car.reset(0.0, 0.0, 0.0, speed=v0)
    states = [car.step(pedal, 1.0) for _ in range(30)]
    max_beta = max(abs(s.sideslip) for s in states)
    max_r = max(abs(s.yaw_rate) for s in states)
    # the friction limit allows a steady yaw rate of at most μ·g/v; a car rotating faster than
    # that, with a large sideslip angle, is sliding / spinning
    r_limit = p.friction_coefficient * p.gravity / v0
    assert max_beta > math.radians(min_beta_deg)
    assert max_r > 1.5 * r_limit
    # lateral acceleration stays bounded by friction (a little margin for load transfer)
    assert max(abs(s.accel_lat) for s in states) < 1.1 * p.friction_coefficient * p.gravity
    assert all(math.isfinite(s.x) and math.isfinite(s.yaw) for s in states)


def test_spin_ends_at_rest(car: VehicleDynamics) -> None:
    car.reset(0.0, 0.0, 0.0, speed=150.0 * KMH)
    for _ in range(150):
        s = car.step(-1.0 if car.state.speed < 30 else 0.0, 1.0)
        assert math.isfinite(s.x) and abs(s.accel_lat) < 15.0
    assert s.ground_speed < 1e-6
    x, y = s.x, s.y
    for _ in range(50):
        s = car.step(0.0, -1.0)
    assert math.hypot(s.x - x, s.y - y) < 1e-3


# --- API --------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("throttle", "steer", "name"),
    [
        (math.nan, 0.0, "throttle"),
        (0.0, math.nan, "steer"),
        (math.inf, 0.0, "throttle"),
        (0.0, -math.inf, "steer"),
        (1.01, 0.0, "throttle"),
        (-1.5, 0.0, "throttle"),
        (0.0, 1.0001, "steer"),
        (0.0, -2.0, "steer"),
        ("abc", 0.0, "throttle"),
    ],
)
def test_invalid_controls_raise(
    car: VehicleDynamics, throttle: float, steer: float, name: str
) -> None:
    car.reset(0.0, 0.0, 0.0, speed=10.0)
    before = car.state
    with pytest.raises(ValueError, match=name):
        car.step(throttle, steer)
    assert car.state == before  # nothing was integrated


def test_numpy_scalars_and_bounds_accepted(car: VehicleDynamics) -> None:
    car.reset(0.0, 0.0, 0.0)
    s = car.step(np.float32(1.0), np.float64(-1.0))  # type: ignore[arg-type]
    assert s.speed > 0.0
    s = car.step(-1, 1)
    assert isinstance(s.speed, float)


@pytest.mark.parametrize("dt", [0.0, -0.1, math.nan, 5.0])
def test_invalid_dt_raises(car: VehicleDynamics, dt: float) -> None:
    car.reset(0.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="dt"):
        car.step(0.0, 0.0, dt=dt)


def test_invalid_reset_raises(car: VehicleDynamics) -> None:
    with pytest.raises(ValueError, match="speed"):
        car.reset(0.0, 0.0, 0.0, speed=-1.0)
    with pytest.raises(ValueError, match="x"):
        car.reset(math.nan, 0.0, 0.0)
    with pytest.raises(ValueError, match="yaw"):
        car.reset(0.0, 0.0, math.inf)


def test_reset_and_state(car: VehicleDynamics) -> None:
    s = car.reset(1.0, 2.0, 3.0 * math.pi, speed=5.0)
    assert car.state is s
    assert s.yaw == pytest.approx(-math.pi)  # wrapped into [-π, π)
    assert (s.x, s.y, s.speed, s.lateral_velocity, s.yaw_rate, s.steer_angle) == (
        1.0,
        2.0,
        5.0,
        0.0,
        0.0,
        0.0,
    )
    s2 = car.step(0.0, 0.0)
    assert car.state is s2 and s2.x < 1.0  # heading -π: moves towards -x
    with pytest.raises(AttributeError):
        s2.x = 0.0  # type: ignore[misc]


def test_determinism() -> None:
    rng = np.random.default_rng(7)
    controls = rng.uniform(-1.0, 1.0, size=(200, 2))
    runs = []
    for _ in range(2):
        car = VehicleDynamics()
        car.reset(0.0, 0.0, 0.3, speed=15.0)
        runs.append([car.step(float(a), float(b)) for a, b in controls])
    assert runs[0] == runs[1]


def test_dt_substeps_consistent(car: VehicleDynamics) -> None:
    """One 0.1 s step equals two 0.05 s steps (same 0.01 s sub-steps)."""
    other = VehicleDynamics(car.params)
    car.reset(0.0, 0.0, 0.0, speed=20.0)
    other.reset(0.0, 0.0, 0.0, speed=20.0)
    a = car.step(0.5, 0.3)
    other.step(0.5, 0.3, dt=0.05)
    b = other.step(0.5, 0.3, dt=0.05)
    assert (a.x, a.y, a.yaw, a.speed) == pytest.approx((b.x, b.y, b.yaw, b.speed), abs=1e-12)


def test_footprint_matches_body_geometry(car: VehicleDynamics) -> None:
    p = car.params
    car.reset(3.0, 4.0, math.radians(30.0))
    box = car.footprint()
    assert (box.length, box.width, box.yaw) == (p.length, p.width, car.state.yaw)
    # the front bumper lies front_overhang + l_f ahead of the CoG
    front = np.array([box.x, box.y]) + 0.5 * p.length * np.array(
        [math.cos(box.yaw), math.sin(box.yaw)]
    )
    ahead = p.front_overhang + p.cog_to_front_axle
    expected = np.array([3.0, 4.0]) + ahead * np.array([math.cos(box.yaw), math.sin(box.yaw)])
    np.testing.assert_allclose(front, expected, atol=1e-12)


# --- parameters -------------------------------------------------------------------------------


def test_default_params_describe_a_midsize_ev_sedan() -> None:
    p = VehicleParams()
    assert 1750.0 <= p.mass <= 1950.0
    assert 2.8 <= p.wheelbase <= 3.0
    assert 4.6 <= p.length <= 4.8 and 1.8 <= p.width <= 1.9
    assert p.cog_to_front_axle + p.cog_to_rear_axle == pytest.approx(p.wheelbase)
    assert p.max_brake_deceleration == pytest.approx(9.0)
    assert p.max_speed >= 200.0 * KMH
    assert p.understeer_gradient > 0.0  # mildly understeering
    assert 0.0 < p.rear_overhang < 1.5


def test_params_frozen_and_strict() -> None:
    p = VehicleParams()
    with pytest.raises(pydantic.ValidationError):
        setattr(p, "mass", 1000.0)  # noqa: B010 (frozen model: assignment must raise)
    with pytest.raises(pydantic.ValidationError):
        VehicleParams(unknown_field=1.0)  # type: ignore[call-arg]
    with pytest.raises(pydantic.ValidationError):
        VehicleParams(mass=-5.0)
    with pytest.raises(pydantic.ValidationError, match="cog_to_front_axle"):
        VehicleParams(cog_to_front_axle=3.0)
    with pytest.raises(pydantic.ValidationError, match="kinematic_blend_high"):
        VehicleParams(kinematic_blend_low=3.0, kinematic_blend_high=2.0)
    with pytest.raises(pydantic.ValidationError, match="length"):
        VehicleParams(length=3.0)


def test_every_param_has_a_unit() -> None:
    for name, field in VehicleParams.model_fields.items():
        assert field.description, name
        assert "[" in field.description and field.description.rstrip().endswith("]"), name


def test_params_round_trip_json() -> None:
    p = VehicleParams(mass=2000.0, friction_coefficient=0.7)
    assert VehicleParams.model_validate_json(p.model_dump_json()) == p


@pytest.mark.parametrize("mu", [1.0, 0.3])
def test_random_controls_stay_physical(mu: float) -> None:
    """Fuzz: random, random-walk and bang-bang controls on dry and icy roads never blow up."""
    params = VehicleParams(friction_coefficient=mu)
    car = VehicleDynamics(params)
    rng = np.random.default_rng(2024)
    limit = mu * params.gravity
    for episode in range(12):
        car.reset(0.0, 0.0, 0.0, speed=float(rng.uniform(0.0, 50.0)))
        thr = st = 0.0
        for k in range(300):
            mode = episode % 3
            if mode == 0:
                thr, st = (float(c) for c in rng.uniform(-1.0, 1.0, 2))
            elif mode == 1:
                thr = float(np.clip(thr + rng.normal(0.0, 0.1), -1.0, 1.0))
                st = float(np.clip(st + rng.normal(0.0, 0.1), -1.0, 1.0))
            elif k % 30 == 0:
                thr, st = (float(c) for c in rng.choice([-1.0, 0.0, 1.0], 2))
            s = car.step(thr, st)
            values = (s.x, s.y, s.yaw, s.speed, s.lateral_velocity, s.yaw_rate)
            assert all(math.isfinite(q) for q in values)
            # tyre forces are bounded by friction; drag may add a little longitudinally
            assert abs(s.accel_lat) < 1.1 * limit + 0.5
            assert abs(s.accel_long) < 1.1 * limit + 1.5
            assert s.ground_speed <= params.max_speed + 1e-6
            assert abs(s.yaw_rate) < 4.0


def test_compiled_integration_is_bit_identical_to_pure_python(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """numba (when installed) compiles the sub-step loop; the states must not change by a bit,
    through drive, brake, full-lock steering (spins) and standstill."""

    if not dynamics.jit_active():
        pytest.skip("numba is not installed or SUMO_RL_DRIVE_JIT=0: only the pure loop runs")

    def run(integrate: object, seed: int) -> list[VehicleState]:
        monkeypatch.setattr(dynamics, "_INTEGRATE", integrate)
        car = VehicleDynamics()
        car.reset(1.0, 2.0, 0.3, 0.0)
        rng = random.Random(seed)
        states = []
        for i in range(1500):
            throttle = 1.0 if i % 50 == 0 else rng.uniform(-1.0, 1.0)
            steer = rng.uniform(-1.0, 1.0) * (0.1 if i % 300 < 200 else 1.0)
            states.append(car.step(throttle, steer))
        return states

    compiled = dynamics.integrator()
    for seed in range(3):
        assert run(compiled, seed) == run(dynamics._integrate, seed)


def test_pure_python_integration_when_the_jit_is_switched_off() -> None:
    code = "from sumo_rl_drive.vehicle import dynamics as d; print(d.jit_active())"
    env = {**os.environ, "SUMO_RL_DRIVE_JIT": "0"}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "False"
