"""Rewards as small objects looked up by name; each reads a DrivingState and calls the pure
functions of :mod:`sumo_rl_drive.envs.rewards.functions`."""

from __future__ import annotations

from collections.abc import Callable

from sumo_rl_drive.envs.rewards import functions as r
from sumo_rl_drive.envs.state import DrivingState

Reward = Callable[[DrivingState], float]


def _lane_keeping(s: DrivingState) -> float:
    return r.lane_keeping(
        s.offset, s.controls.steer, s.prev_controls.steer, s.max_offset, s.terminal
    )


def _cruise_control(s: DrivingState) -> float:
    return r.cruise_control(s.speed_kmh, s.target_speed, s.terminal)


def _adaptive_cruise_control(s: DrivingState) -> float:
    return r.adaptive_cruise_control(s.speed_kmh, s.target_speed, s.front_distance, s.terminal)


def _combined(s: DrivingState) -> float:
    return r.combined_control(
        s.speed_kmh, s.target_speed, s.offset, s.controls.steer, s.prev_controls.steer,
        s.max_offset, s.terminal,
    )  # fmt: skip


def _adaptive_combined(s: DrivingState) -> float:
    return r.adaptive_combined_control(
        s.speed_kmh, s.target_speed, s.front_distance, s.offset, s.controls.steer,
        s.prev_controls.steer, s.max_offset, s.terminal,
    )  # fmt: skip


def _obstacle_avoidance(s: DrivingState) -> float:
    return r.obstacle_avoidance(
        s.speed_kmh, s.front_distance, s.offset, s.controls.steer, s.prev_controls.steer,
        s.lane_change._value_, s.max_offset, s.terminal,  # (.value: a Python-level property)
    )  # fmt: skip


REWARDS: dict[str, Reward] = {
    "lane_keeping": _lane_keeping,
    "cruise_control": _cruise_control,
    "adaptive_cruise_control": _adaptive_cruise_control,
    "combined_control": _combined,
    "adaptive_combined_control": _adaptive_combined,
    "obstacle_avoidance": _obstacle_avoidance,
}
