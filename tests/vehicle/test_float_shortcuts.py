"""The vehicle's shortcuts on plain floats (near test, SUMO angles): the numpy code's results."""

from __future__ import annotations

import math

import numpy as np


def test_the_near_test_never_calls_apart_what_overlaps_any_calls_near() -> None:
    from sumo_rl_drive.vehicle.collision import _any_near
    from sumo_rl_drive.vehicle.geometry import Box2D, overlaps_any

    rng = np.random.default_rng(1)
    apart = 0
    for _ in range(5000):
        ego = Box2D(*rng.uniform(-5.0, 5.0, 2), rng.uniform(-math.pi, math.pi), 4.72, 1.85)
        n = int(rng.integers(1, 5))
        # centres around the circumscribed-circle distance, some exactly on it
        reach = math.hypot(2.36, 0.925) + math.hypot(2.5, 0.9)
        r = reach + rng.choice([-0.5, 0.0, 1e-12, 0.005, 0.02, 3.0], n)
        a = rng.uniform(-math.pi, math.pi, n)
        centres = np.stack([ego.x + r * np.cos(a), ego.y + r * np.sin(a)], axis=1)
        lengths, widths = np.full(n, 5.0), np.full(n, 1.8)
        hit = overlaps_any(ego, centres, rng.uniform(-3, 3, n), lengths, widths)
        if not _any_near(ego, centres, lengths, widths):
            apart += 1
            assert not hit.any()
    assert apart > 300


def test_a_few_sumo_angles_give_the_yaws_of_the_array_formula_bit_for_bit() -> None:
    from sumo_rl_drive.vehicle.geometry import _TWO_PI, yaw_from_sumo_angle

    rng = np.random.default_rng(2)
    specials = [0.0, -0.0, 90.0, 180.0, 270.0, 360.0, -90.0, 450.0, 1e-300, math.nan, math.inf]
    for _ in range(3000):
        angles = rng.uniform(-720.0, 720.0, int(rng.integers(1, 9)))
        if rng.random() < 0.3:
            angles[0] = rng.choice(specials)
        got = yaw_from_sumo_angle(angles)
        want = np.mod(np.radians(90.0 - angles) + math.pi, _TWO_PI) - math.pi
        assert got.dtype == np.float64 and got.shape == want.shape
        assert got.tobytes() == want.tobytes(), angles
