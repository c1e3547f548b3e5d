"""The renderer's shortcut on plain floats (boxes outside the image): the numpy code's results."""

from __future__ import annotations

import math

import numpy as np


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
