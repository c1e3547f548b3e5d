"""The neighbours' shortcut on plain floats: the results of the numpy code."""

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
