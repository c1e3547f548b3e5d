"""The thesis's rewards (section 3.3) on hand-computed values, case by case, and their ranges.

v, v_t in km/h; d, offsets in m. The arithmetic behind every expected value is in the comment
or the expression beside it. Two readings documented in
``sumo_rl_drive/envs/rewards/functions.py`` are tested as such: ``min(|v - v_t|/153, 0.85)``
(the thesis prints ``max``) and r_ac = 0 on a terminal step.
"""

from __future__ import annotations

import itertools
from typing import Any

import numpy as np
import pytest

from sumo_rl_drive.envs.rewards.functions import (
    adaptive_combined_control,
    adaptive_cruise_control,
    combined_control,
    cruise_control,
    lane_keeping,
    min_distance,
    obstacle_avoidance,
)


def approx(x: float) -> Any:
    return pytest.approx(x, rel=0.0, abs=1e-12)


# ------------------------------------------------------------------ cruise control r_c


@pytest.mark.parametrize(
    ("v", "v_t", "expected"),
    [
        # standing still while a target > 0 is set: 1 + (-1) = 0, whatever the delta
        (0.0, 100.0, 0.0),
        (0.49, 100.0, 0.0),
        (0.3, 0.1, 0.0),  # v_t = 0.1 > 0, v = 0.3 < 0.5
        # v = 0.5 exactly is no longer standing: 1 - |0.5 - 100|/153 = 1 - 99.5/153
        (0.5, 100.0, 1 - 99.5 / 153),
        # v_t = 0 at standstill: not the standing case; 0 < 0 + 0.5, so 1 - 0/153 = 1
        (0.0, 0.0, 1.0),
        (0.3, 0.0, 1 - 0.3 / 153),  # 0.3 < 0 + 0.5: no overspeed penalty
        (0.5, 0.0, 1 - 0.5 / 153 - 0.15),  # 0.5 >= 0 + 0.5: overspeed penalty
        # below the target
        (80.0, 100.0, 1 - 20 / 153),  # ≈ 0.8693
        (30.0, 50.0, 1 - 20 / 153),
        (99.0, 100.0, 1 - 1 / 153),
        # at the target: 1 - 0 = 1
        (100.0, 100.0, 1.0),
        # above the target but below v_t + 0.5: still no overspeed penalty
        (100.4, 100.0, 1 - 0.4 / 153),
        # exactly v_t + 0.5: the overspeed penalty starts, 1 - 0.5/153 - 0.15
        (100.5, 100.0, 1 - 0.5 / 153 - 0.15),
        # above: 1 - 20/153 - 0.15 = 0.85 - 20/153 (same delta as 80 km/h, 0.15 less)
        (120.0, 100.0, 0.85 - 20 / 153),
        # just inside the cap: |v - v_t| = 130 -> 130/153 ≈ 0.8497 < 0.85: 1 - 130/153 = 23/153
        (1.0, 131.0, 23 / 153),
        # at the cap: |v - v_t| = 130.05 = 0.85 · 153 -> 1 - 0.85 = 0.15
        (10.0, 140.05, 0.15),
        # beyond the cap the speed term stays 0.85: 1 - 0.85 = 0.15
        (1.0, 200.0, 0.15),  # 199/153 ≈ 1.30 -> 0.85
        (5.0, 200.0, 0.15),
        # above the target and capped: 1 - 0.85 - 0.15 = 0
        (200.0, 0.0, 0.0),
        (200.0, 30.0, 0.0),  # 170/153 > 0.85
    ],
)
def test_cruise_control_cases(v: float, v_t: float, expected: float) -> None:
    assert cruise_control(v, v_t, False) == approx(expected)


def test_cruise_control_standing_is_exactly_zero() -> None:
    assert cruise_control(0.0, 100.0, False) == 0.0
    assert cruise_control(0.4999, 30.0, False) == 0.0


@pytest.mark.parametrize(("v", "v_t"), [(100.0, 100.0), (80.0, 100.0), (0.0, 0.0), (150.0, 30.0)])
def test_cruise_control_terminal_is_zero(v: float, v_t: float) -> None:
    assert cruise_control(v, v_t, True) == 0.0


def test_cruise_control_slower_beats_faster_by_the_same_delta() -> None:
    # thesis idea 4: same |v - v_t| = 10, above the target 0.15 less
    below = cruise_control(90.0, 100.0, False)  # 1 - 10/153
    above = cruise_control(110.0, 100.0, False)  # 1 - 10/153 - 0.15
    assert below - above == approx(0.15)


# -------------------------------------------------------- adaptive cruise control r_ac


@pytest.mark.parametrize(
    ("v", "expected"),
    [
        (0.0, 2.5),  # max(0/2, 2.5)
        (4.0, 2.5),  # max(2, 2.5)
        (5.0, 2.5),  # max(2.5, 2.5)
        (6.0, 3.0),  # max(3, 2.5)
        (60.0, 30.0),
        (130.0, 65.0),
    ],
)
def test_min_distance(v: float, expected: float) -> None:
    assert min_distance(v) == expected


@pytest.mark.parametrize(
    ("v", "v_t", "d", "expected"),
    [
        # closer than d_m(v): 0.15 - (d_m - d)/(20 d_m)
        (60.0, 100.0, 15.0, 0.125),  # d_m = 30: 0.15 - 15/600 = 0.15 - 0.025
        (60.0, 100.0, 0.0, 0.1),  # 0.15 - 30/600: the lowest value, at contact
        (60.0, 100.0, 29.9, 0.15 - 0.1 / 600),
        (120.0, 100.0, 30.0, 0.15 - 30 / 1200),  # overspeed does not matter: d_m = 60
        # v below 5 km/h: d_m = 2.5
        (4.0, 50.0, 2.0, 0.14),  # 0.15 - 0.5/50
        (4.0, 50.0, 2.4, 0.15 - 0.1 / 50),  # 0.148
        # d = d_m exactly is not "closer": the cruise cases apply
        (4.0, 50.0, 2.5, 1 - 46 / 153),
        (60.0, 100.0, 30.0, 1 - 40 / 153),
        # standing still (v < 0.5, v_t > 0)
        (0.0, 50.0, 1.0, 0.12),  # d < d_m = 2.5 comes first: 0.15 - 1.5/50
        (0.0, 50.0, 2.4, 0.15 - 0.1 / 50),
        (0.0, 50.0, 10.0, 0.0),  # nobody within 5 m: standing is penalised
        (0.0, 50.0, 5.01, 0.0),
        (0.49, 50.0, 100.0, 0.0),
        (0.0, 50.0, 5.0, 1 - 50 / 153),  # d = 5 is not > 5: stuck behind a car, cruise case
        (0.0, 50.0, 4.0, 1 - 50 / 153),
        (0.0, 50.0, 2.5, 1 - 50 / 153),  # d = d_m exactly, d <= 5
        (0.5, 50.0, 10.0, 1 - 49.5 / 153),  # v = 0.5 is not standing
        (0.0, 0.0, 50.0, 1.0),  # v_t = 0: not the standing case; 1 - 0/153
        # the cruise cases, no vehicle near
        (80.0, 100.0, 100.0, 1 - 20 / 153),
        (100.0, 100.0, 100.0, 1.0),
        (100.4, 100.0, 100.0, 1 - 0.4 / 153),
        (100.5, 100.0, 100.0, 1 - 0.5 / 153 - 0.15),  # v = v_t + 0.5: overspeed penalty
        (120.0, 100.0, 100.0, 0.85 - 20 / 153),
        (10.0, 140.05, 100.0, 0.15),  # |v - v_t| = 130.05: capped at 0.85
        (1.0, 200.0, 100.0, 0.15),  # capped
        (200.0, 0.0, 100.0, 0.0),  # 1 - 0.85 - 0.15
    ],
)
def test_adaptive_cruise_control_cases(v: float, v_t: float, d: float, expected: float) -> None:
    assert adaptive_cruise_control(v, v_t, d, False) == approx(expected)


def test_adaptive_too_close_is_below_the_worst_cruise_reward_beneath_target() -> None:
    # thesis idea 3: closer than d_m gives at most 0.15 = the capped cruise reward below v_t
    worst_cruise_below = cruise_control(1.0, 200.0, False)  # 1 - 0.85
    for d in np.linspace(0.0, 29.99, 50):
        r = adaptive_cruise_control(60.0, 100.0, float(d), False)
        assert 0.1 - 1e-12 <= r <= worst_cruise_below


@pytest.mark.parametrize(
    ("v", "v_t", "d"), [(60.0, 100.0, 15.0), (80.0, 100.0, 100.0), (0.0, 50.0, 4.0)]
)
def test_adaptive_cruise_control_terminal_is_zero(v: float, v_t: float, d: float) -> None:
    # reading documented in rewards.py: r_ac = 0 on a terminal step (not 0.15 - ...)
    assert adaptive_cruise_control(v, v_t, d, True) == 0.0


# -------------------------------------------------------------------- lane keeping r_l


@pytest.mark.parametrize(
    ("offset", "steer", "prev_steer", "max_offset", "expected"),
    [
        # beyond the maximum offset: 0
        (2.01, 0.0, 0.0, 2.0, 0.0),
        (5.0, 0.3, 0.3, 2.0, 0.0),
        (1.63, 0.0, 0.0, 1.62, 0.0),
        # |o| = o_m: (1 - sqrt(1)) · ... = 0
        (2.0, 0.0, 0.0, 2.0, 0.0),
        (1.62, 0.1, 0.0, 1.62, 0.0),
        # centred, no steering change: (1 - 0) · (1 - 0) = 1
        (0.0, 0.0, 0.0, 2.0, 1.0),
        (0.0, 0.3, 0.3, 1.62, 1.0),
        # (1 - sqrt(0.5/2)) = 1 - 0.5 = 0.5
        (0.5, 0.2, 0.2, 2.0, 0.5),
        # (1 - sqrt(1.28/2)) = 1 - sqrt(0.64) = 1 - 0.8 = 0.2
        (1.28, 0.0, 0.0, 2.0, 0.2),
        # o_m = 1.62: 0.405/1.62 = 0.25 -> 1 - 0.5 = 0.5
        (0.405, 0.0, 0.0, 1.62, 0.5),
        # steering change 0.2: 0.5 · (1 - 0.2) = 0.4
        (0.5, 0.3, 0.1, 2.0, 0.4),
        # centred, change 0.85 < 0.9: 1 - 0.85 = 0.15
        (0.0, 0.45, -0.4, 2.0, 0.15),
        # change capped at 0.9: 1 - min(0.9, 0.9) = 0.1, 1 - min(2, 0.9) = 0.1
        (0.0, 0.5, -0.4, 2.0, 0.1),
        (0.0, 1.0, -1.0, 2.0, 0.1),
        (0.0, -1.0, 1.0, 2.0, 0.1),
        (0.5, 1.0, -1.0, 2.0, 0.05),  # 0.5 · 0.1
    ],
)
def test_lane_keeping_cases(
    offset: float, steer: float, prev_steer: float, max_offset: float, expected: float
) -> None:
    assert lane_keeping(offset, steer, prev_steer, max_offset, False) == approx(expected)
    # negative offsets are symmetric
    assert lane_keeping(-offset, steer, prev_steer, max_offset, False) == approx(expected)


def test_lane_keeping_at_max_offset_is_exactly_zero() -> None:
    assert lane_keeping(1.62, 0.0, 0.0, 1.62, False) == 0.0
    assert lane_keeping(-1.62, 0.0, 0.0, 1.62, False) == 0.0


def test_lane_keeping_steering_change_is_symmetric() -> None:
    for s, sp in [(0.3, 0.1), (-0.7, 0.2), (1.0, -1.0)]:
        assert lane_keeping(0.3, s, sp, 1.62, False) == lane_keeping(0.3, sp, s, 1.62, False)


@pytest.mark.parametrize(("offset", "steer", "prev_steer"), [(0.0, 0.0, 0.0), (0.5, 0.3, 0.1)])
def test_lane_keeping_terminal_is_zero(offset: float, steer: float, prev_steer: float) -> None:
    assert lane_keeping(offset, steer, prev_steer, 2.0, True) == 0.0


# ------------------------------------------------------------- combined r_cc and r_acc


@pytest.mark.parametrize(
    ("v", "v_t", "offset", "steer", "prev_steer", "expected"),
    [
        # r_c = 1 - 20/153, r_l = 0.5 · 0.8 = 0.4: (1 - 20/153) - 1 + 0.4 = 0.4 - 20/153
        (80.0, 100.0, 0.5, 0.3, 0.1, 0.4 - 20 / 153),
        # perfect: 1 - 1 + 1 = 1, the maximum
        (100.0, 100.0, 0.0, 0.0, 0.0, 1.0),
        # standing in the lane centre: 0 - 1 + 1 = 0
        (0.0, 100.0, 0.0, 0.2, 0.2, 0.0),
        # standing and beyond the maximum offset (not terminal here): 0 - 1 + 0 = -1
        (0.0, 100.0, 2.5, 0.0, 0.0, -1.0),
        # overspeed: (0.85 - 20/153) - 1 + 1
        (120.0, 100.0, 0.0, 0.0, 0.0, 0.85 - 20 / 153),
        # at v_t + 0.5, offset 1.28: (1 - 0.5/153 - 0.15) - 1 + 0.2
        (100.5, 100.0, 1.28, 0.0, 0.0, 0.05 - 0.5 / 153),
        # capped cruise (0.15) with a full steering swing (0.1): 0.15 - 1 + 0.1
        (1.0, 200.0, 0.0, 1.0, -1.0, -0.75),
    ],
)
def test_combined_control_cases(
    v: float, v_t: float, offset: float, steer: float, prev_steer: float, expected: float
) -> None:
    assert combined_control(v, v_t, offset, steer, prev_steer, 2.0, False) == approx(expected)


@pytest.mark.parametrize(
    ("v", "v_t", "d", "offset", "steer", "prev_steer", "expected"),
    [
        # too close: r_ac = 0.125 (see above), r_l = 0.5: 0.125 - 1 + 0.5 = -0.375
        (60.0, 100.0, 15.0, 0.5, 0.0, 0.0, -0.375),
        # free road: (1 - 20/153) - 1 + 1
        (80.0, 100.0, 100.0, 0.0, 0.0, 0.0, 1 - 20 / 153),
        # standing, nobody within 5 m: 0 - 1 + 1 = 0
        (0.0, 50.0, 10.0, 0.0, 0.0, 0.0, 0.0),
        # standing behind a car at 4 m (>= d_m = 2.5, <= 5): (1 - 50/153) - 1 + 1
        (0.0, 50.0, 4.0, 0.0, 0.0, 0.0, 1 - 50 / 153),
        # d = d_m exactly at v = 4: cruise, (1 - 46/153) - 1 + 0.4
        (4.0, 50.0, 2.5, 0.5, 0.3, 0.1, 0.4 - 46 / 153),
        # overspeed at v_t + 0.5 and off the lane: (0.85 - 0.5/153) - 1 + 0
        (100.5, 100.0, 100.0, 2.5, 0.0, 0.0, -0.15 - 0.5 / 153),
    ],
)
def test_adaptive_combined_control_cases(
    v: float,
    v_t: float,
    d: float,
    offset: float,
    steer: float,
    prev_steer: float,
    expected: float,
) -> None:
    r = adaptive_combined_control(v, v_t, d, offset, steer, prev_steer, 2.0, False)
    assert r == approx(expected)


@pytest.mark.parametrize(
    ("v", "v_t", "d", "offset"),
    [(100.0, 100.0, 100.0, 0.0), (60.0, 100.0, 15.0, 0.5), (0.0, 50.0, 10.0, 2.5)],
)
def test_combined_terminal_is_exactly_minus_one(
    v: float, v_t: float, d: float, offset: float
) -> None:
    assert combined_control(v, v_t, offset, 0.0, 0.0, 2.0, True) == -1.0
    assert adaptive_combined_control(v, v_t, d, offset, 0.0, 0.0, 2.0, True) == -1.0


def test_combined_is_the_sum_minus_one() -> None:
    vs = [0.0, 0.3, 0.5, 80.0, 100.5, 190.0]
    vts = [0.0, 50.0, 100.0]
    ds = [0.0, 3.0, 100.0]
    offs = [-1.7, -0.4, 0.0, 1.0]
    for v, v_t, d, o in itertools.product(vs, vts, ds, offs):
        r_l = lane_keeping(o, 0.3, -0.1, 1.62, False)
        assert combined_control(v, v_t, o, 0.3, -0.1, 1.62, False) == approx(
            cruise_control(v, v_t, False) - 1 + r_l
        )
        assert adaptive_combined_control(v, v_t, d, o, 0.3, -0.1, 1.62, False) == approx(
            adaptive_cruise_control(v, v_t, d, False) - 1 + r_l
        )


# -------------------------------------------------------------- obstacle avoidance r_lc


@pytest.mark.parametrize(
    ("v", "d", "offset", "steer", "prev_steer"),
    [(60.0, 100.0, 0.0, 0.0, 0.0), (60.0, 5.0, 1.0, 0.5, -0.5), (0.0, 100.0, 2.5, 0.0, 0.0)],
)
def test_obstacle_avoidance_lane_changes(
    v: float, d: float, offset: float, steer: float, prev_steer: float
) -> None:
    # r'_ac = 0 on a lane change; r'_l = -0.5 left, -1 right
    left = obstacle_avoidance(v, d, offset, steer, prev_steer, "left", 2.0, False)
    right = obstacle_avoidance(v, d, offset, steer, prev_steer, "right", 2.0, False)
    assert left == -0.25  # (0 + -0.5) / 2
    assert right == -0.5  # (0 + -1) / 2


@pytest.mark.parametrize(
    ("v", "d", "offset", "steer", "prev_steer", "expected"),
    [
        # v_t = v: r_ac = 1 - 0/153 = 1 on a free road; r_l = 1: (1 + 1)/2
        (60.0, 100.0, 0.0, 0.0, 0.0, 1.0),
        # r_ac = 1, r_l = 0.5 · 0.8 = 0.4: (1 + 0.4)/2 = 0.7
        (60.0, 100.0, 0.5, 0.3, 0.1, 0.7),
        # too close: r_ac = 0.15 - 15/600 = 0.125, r_l = 0.5: (0.125 + 0.5)/2 = 0.3125
        (60.0, 15.0, 0.5, 0.0, 0.0, 0.3125),
        # beyond the maximum offset: r_l = 0, r_ac = 1: 0.5
        (60.0, 100.0, 2.5, 0.0, 0.0, 0.5),
        # creeping, v = v_t = 0.3 > 0, d > 5: the standing case, r_ac = 0: (0 + 1)/2
        (0.3, 10.0, 0.0, 0.0, 0.0, 0.5),
        # v = v_t = 0 exactly: not the standing case (v_t = 0), r_ac = 1: (1 + 1)/2
        (0.0, 10.0, 0.0, 0.0, 0.0, 1.0),
    ],
)
def test_obstacle_avoidance_no_lane_change(
    v: float, d: float, offset: float, steer: float, prev_steer: float, expected: float
) -> None:
    r = obstacle_avoidance(v, d, offset, steer, prev_steer, "none", 2.0, False)
    assert r == approx(expected)
    # and it is (r_ac(v, v, d) + r_l) / 2
    r_ac = adaptive_cruise_control(v, v, d, False)
    r_l = lane_keeping(offset, steer, prev_steer, 2.0, False)
    assert r == approx((r_ac + r_l) / 2)


def test_obstacle_avoidance_terminal() -> None:
    # no lane change: r_ac = 0 and r_l = 0 on a terminal step: (0 + 0)/2
    assert obstacle_avoidance(60.0, 100.0, 0.0, 0.0, 0.0, "none", 2.0, True) == 0.0
    # a lane change keeps its value, as the thesis writes the cases (lane change first)
    assert obstacle_avoidance(60.0, 100.0, 0.0, 0.0, 0.0, "left", 2.0, True) == -0.25
    assert obstacle_avoidance(60.0, 100.0, 0.0, 0.0, 0.0, "right", 2.0, True) == -0.5


@pytest.mark.parametrize("lane_change", ["", "Left", "RIGHT", "straight", "up", None, 1])
def test_obstacle_avoidance_invalid_lane_change(lane_change: Any) -> None:
    with pytest.raises(ValueError, match="lane_change"):
        obstacle_avoidance(60.0, 100.0, 0.0, 0.0, 0.0, lane_change, 2.0, False)


# --------------------------------------------------------------- ranges over wide input

N = 20_000


def _samples(seed: int) -> dict[str, np.ndarray]:
    """Wide random inputs, with every branch boundary mixed in at a fixed share."""
    rng = np.random.default_rng(seed)
    v_t = np.where(rng.random(N) < 0.1, 0.0, rng.uniform(0.0, 250.0, N))
    v = rng.uniform(-20.0, 350.0, N)
    special_v = rng.choice([0.0, 0.49, 0.5, 5.0], N)
    v = np.where(rng.random(N) < 0.15, special_v, v)
    v = np.where(rng.random(N) < 0.1, v_t + 0.5, v)  # the overspeed boundary
    v = np.where(rng.random(N) < 0.05, v_t + 130.05, v)  # the cap
    d = rng.uniform(0.0, 300.0, N)
    dm = np.maximum(v / 2.0, 2.5)
    special_d = np.stack([dm, np.full(N, 5.0), np.zeros(N), dm * rng.random(N)])
    pick = rng.integers(0, 4, N)
    d = np.where(rng.random(N) < 0.3, special_d[pick, np.arange(N)], d)
    max_offset = rng.uniform(0.05, 4.0, N)
    offset = rng.uniform(-6.0, 6.0, N)
    offset = np.where(rng.random(N) < 0.1, max_offset * rng.choice([-1.0, 1.0], N), offset)
    offset = np.where(rng.random(N) < 0.05, 0.0, offset)
    steer = rng.uniform(-1.0, 1.0, N)
    prev = np.where(rng.random(N) < 0.2, steer, rng.uniform(-1.0, 1.0, N))
    return {
        "v": v,
        "v_t": v_t,
        "d": d,
        "offset": offset,
        "steer": steer,
        "prev": prev,
        "max_offset": max_offset,
        "terminal": rng.random(N) < 0.1,
        "lane_change": rng.choice(np.array(["none", "left", "right"]), N, p=[0.8, 0.1, 0.1]),
    }


@pytest.mark.parametrize("seed", [0, 1])
def test_rewards_stay_in_range(seed: int) -> None:
    x = _samples(seed)
    for i in range(N):
        v, v_t, d = float(x["v"][i]), float(x["v_t"][i]), float(x["d"][i])
        o, s, sp = float(x["offset"][i]), float(x["steer"][i]), float(x["prev"][i])
        om, term, lc = float(x["max_offset"][i]), bool(x["terminal"][i]), str(x["lane_change"][i])
        args = (v, v_t, d, o, s, sp, om, term, lc)
        assert 0.0 <= cruise_control(v, v_t, term) <= 1.0, args
        assert 0.0 <= adaptive_cruise_control(v, v_t, d, term) <= 1.0, args
        assert 0.0 <= lane_keeping(o, s, sp, om, term) <= 1.0, args
        assert -1.0 <= combined_control(v, v_t, o, s, sp, om, term) <= 1.0, args
        assert -1.0 <= adaptive_combined_control(v, v_t, d, o, s, sp, om, term) <= 1.0, args
        assert -1.0 <= obstacle_avoidance(v, d, o, s, sp, lc, om, term) <= 1.0, args


def test_range_samples_reach_the_extremes() -> None:
    # the sampled inputs do exercise both ends of every range, so the check above has teeth
    x = _samples(0)
    r_c = [
        cruise_control(float(v), float(vt), False) for v, vt in zip(x["v"], x["v_t"], strict=True)
    ]
    r_l = [
        lane_keeping(float(o), float(s), float(sp), float(om), False)
        for o, s, sp, om in zip(x["offset"], x["steer"], x["prev"], x["max_offset"], strict=True)
    ]
    assert min(r_c) == approx(0.0) and max(r_c) > 0.99
    assert min(r_l) == 0.0 and max(r_l) > 0.99


def test_cruise_control_is_monotone_in_the_speed_error() -> None:
    # rising up to v_t, falling above it (the overspeed step included)
    for v_t in [30.0, 100.0, 130.0]:
        below = [cruise_control(float(v), v_t, False) for v in np.linspace(0.5, v_t, 200)]
        above = [cruise_control(float(v), v_t, False) for v in np.linspace(v_t, 330.0, 200)]
        assert all(a <= b + 1e-12 for a, b in itertools.pairwise(below))
        assert all(a >= b - 1e-12 for a, b in itertools.pairwise(above))


def test_lane_keeping_falls_with_the_offset() -> None:
    values = [lane_keeping(float(o), 0.1, 0.0, 1.62, False) for o in np.linspace(0.0, 1.7, 200)]
    assert all(a >= b for a, b in itertools.pairwise(values))
    assert values[0] == approx(0.9) and values[-1] == 0.0  # (1 - 0) · (1 - 0.1); beyond o_m
