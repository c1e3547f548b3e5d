"""The thesis's reward functions (section 3.3), pure and in [-1, 1].

Units: velocities ``v``, ``v_target`` in km/h; distances ``d`` and offsets in m; ``steer`` and
``prev_steer`` the current and previous steering controls in [-1, 1]; ``terminal`` whether the
step ended the episode (collision or too large an offset); ``lane_change`` one of ``"none"``,
``"left"``, ``"right"``.

Two deliberate readings of the thesis (see docs/rewards.md):

* it prints ``max(|v - v_t| / 153, 0.85)``, which is constant (>= 0.85) and gives no signal;
  its text shows the intent is ``min``, used here;
* it puts "or terminal" into the first case of the adaptive cruise-control reward, but also says
  every combined task's terminal reward is -1, which needs ``r_ac = 0`` there: used here.
"""

from __future__ import annotations

import math

SPEED_SCALE = 153.0  # [km/h]
MAX_SPEED_PENALTY = 0.85
OVERSPEED_PENALTY = 0.15
STANDSTILL = 0.5  # below this the car counts as standing [km/h]


def _moving(v: float, v_target: float) -> float:
    """The cruise-control cases for a moving car: 1 - min(|v - v_t|/153, 0.85), a further
    -0.15 at or above v_t + 0.5."""
    penalty = min(abs(v - v_target) / SPEED_SCALE, MAX_SPEED_PENALTY)
    if v < v_target + STANDSTILL:
        return 1.0 - penalty
    return 1.0 - penalty - OVERSPEED_PENALTY


def min_distance(v: float) -> float:
    """Minimum safe distance d_m(v) = max(v / 2, 2.5) [m] at velocity ``v`` [km/h]."""
    return max(v / 2.0, 2.5)


def cruise_control(v: float, v_target: float, terminal: bool) -> float:
    """r_c in [0, 1]: 0 standing still (while a target > 0 is set) or terminal, else
    1 - min(|v - v_t|/153, 0.85), with a further -0.15 at or above v_t + 0.5."""
    if (v < STANDSTILL and v_target > 0) or terminal:
        return 0.0
    return _moving(v, v_target)


def adaptive_cruise_control(v: float, v_target: float, d: float, terminal: bool) -> float:
    """r_ac in [0, 1]: 0 on a terminal step; 0.15 - (d_m - d)/(20 d_m) closer than d_m(v);
    0 standing still with no vehicle within 5 m; otherwise the cruise-control cases."""
    if terminal:
        return 0.0
    dm = min_distance(v)
    if d < dm:
        return 0.15 - (dm - d) / (20.0 * dm)
    if v < STANDSTILL and v_target > 0 and d > 5.0:
        return 0.0
    return _moving(v, v_target)


def lane_keeping(
    offset: float, steer: float, prev_steer: float, max_offset: float, terminal: bool
) -> float:
    """r_l in [0, 1]: 0 beyond ``max_offset`` or terminal, else
    (1 - sqrt(|o|/o_m)) * (1 - min(|s - s_p|, 0.9))."""
    if terminal or abs(offset) > max_offset:
        return 0.0
    return (1.0 - math.sqrt(abs(offset) / max_offset)) * (1.0 - min(abs(steer - prev_steer), 0.9))


def combined_control(
    v: float,
    v_target: float,
    offset: float,
    steer: float,
    prev_steer: float,
    max_offset: float,
    terminal: bool,
) -> float:
    """r_cc = r_c - 1 + r_l in [-1, 1]; -1 on a terminal step."""
    if terminal:
        return -1.0
    return _combine(cruise_control(v, v_target, False), offset, steer, prev_steer, max_offset)


def adaptive_combined_control(
    v: float,
    v_target: float,
    d: float,
    offset: float,
    steer: float,
    prev_steer: float,
    max_offset: float,
    terminal: bool,
) -> float:
    """r_acc = r_ac - 1 + r_l in [-1, 1]; -1 on a terminal step."""
    if terminal:
        return -1.0
    r_ac = adaptive_cruise_control(v, v_target, d, False)
    return _combine(r_ac, offset, steer, prev_steer, max_offset)


def _combine(
    speed_reward: float, offset: float, steer: float, prev_steer: float, max_offset: float
) -> float:
    """A speed reward in [0, 1] minus 1 plus the lane-keeping reward (thesis 3.3.4)."""
    return speed_reward - 1.0 + lane_keeping(offset, steer, prev_steer, max_offset, False)


def obstacle_avoidance(
    v: float,
    d: float,
    offset: float,
    steer: float,
    prev_steer: float,
    lane_change: str,
    max_offset: float,
    terminal: bool,
) -> float:
    """r_lc = (r'_ac + r'_l) / 2 with r'_ac = 0 on a lane change else r_ac(v, v, d), and
    r'_l = -0.5 for a change to the left, -1 to the right, else r_l."""
    if lane_change not in ("none", "left", "right"):
        raise ValueError(f"lane_change must be 'none', 'left' or 'right', got {lane_change!r}")
    if lane_change == "none":
        r_ac = adaptive_cruise_control(v, v, d, terminal)
        r_l = lane_keeping(offset, steer, prev_steer, max_offset, terminal)
    else:
        r_ac = 0.0
        r_l = -0.5 if lane_change == "left" else -1.0
    return (r_ac + r_l) / 2.0
