"""Shortcuts on plain floats for a few boxes or angles: the results of the numpy code."""

from __future__ import annotations

import math

import numpy as np

from sumo_rl_drive.sim.neighbours import LEVEL_TOLERANCE, _surely_same_level, same_level


def test_the_shortcut_never_keeps_what_same_level_drops() -> None:
    rng = np.random.default_rng(0)
    specials = [math.nan, math.inf, -math.inf, 0.0, -0.0, LEVEL_TOLERANCE, -LEVEL_TOLERANCE]
    taken = 0
    for _ in range(3000):
        n = int(rng.integers(1, 5))
        rows = rng.uniform(-80.0, 80.0, size=(n, 7))
        rows[:, 2] = rng.choice([0.0, 2.9, 3.0, 3.1, 8.0, -2.99]) * rng.uniform(0.5, 1.2, n)
        flat = rows.ravel().tolist()
        if rng.random() < 0.2:  # a special value somewhere in x, y or z
            flat[int(rng.integers(n)) * 7 + int(rng.integers(3))] = float(rng.choice(specials))
        ex, ey, ez = (float(v) for v in rng.uniform(-80.0, 80.0, 3))
        if rng.random() < 0.05:
            ex = math.nan
        ez = float(rng.choice([0.0, ez / 40.0]))
        data = np.array(flat).reshape(-1, 7)
        horizontal = np.hypot(data[:, 0] - ex, data[:, 1] - ey)
        exact = bool(same_level(data[:, 2] - ez, horizontal).all())
        if _surely_same_level(flat, ex, ey, ez):
            taken += 1
            assert exact, (flat, ex, ey, ez)
    assert taken > 500  # the shortcut is the common case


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


def test_boxes_called_outside_leave_no_pixel() -> None:
    import cv2

    from sumo_rl_drive.render.renderer import _ONE, SHIFT, _all_outside, _corners_px

    rng = np.random.default_rng(3)
    w, h, ppm = 84, 84, 1.4
    outside = 0
    for _ in range(3000):
        yaw = rng.uniform(-math.pi, math.pi)
        c, s = math.cos(yaw), math.sin(yaw)
        a11, a12, a21, a22 = ppm * s, -ppm * c, -ppm * c, -ppm * s
        b1, b2 = rng.uniform(-100, 180, 2)
        n = int(rng.integers(1, 4))
        data = np.zeros((n, 7))
        data[:, 0:2] = rng.uniform(-80.0, 80.0, (n, 2))
        data[:, 2] = rng.uniform(-math.pi, math.pi, n)
        data[:, 3], data[:, 4] = rng.uniform(2.0, 12.0, n), rng.uniform(1.0, 3.0, n)
        if _all_outside(data, a11, a12, b1, a21, a22, b2, ppm, w, h):
            outside += 1
            img = np.zeros((h, w), dtype=np.uint8)
            fixed = np.rint(_corners_px(data, a11, a12, b1, a21, a22, b2, _ONE)).astype(np.int32)
            for poly in fixed:
                cv2.fillConvexPoly(img, poly, 255, cv2.LINE_8, SHIFT)
            assert not img.any()
    assert outside > 300
