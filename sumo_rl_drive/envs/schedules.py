"""What the agent does not control: random throttle and target-velocity schedules."""

from __future__ import annotations

import numpy as np

from sumo_rl_drive.envs.config import TargetSpeedSchedule, ThrottleSchedule


class ThrottleScheduler:
    """Plays a :class:`ThrottleSchedule`: random throttle values held for random durations,
    cut to 0 above the speed limit."""

    def __init__(self, schedule: ThrottleSchedule, rng: np.random.Generator) -> None:
        self.schedule = schedule
        self.rng = rng
        self.value = 0.0
        self._left = 0

    def __call__(self, speed_kmh: float) -> float:
        if self._left <= 0:
            self.value = float(self.rng.uniform(*self.schedule.range))
            lo, hi = self.schedule.interval
            self._left = int(self.rng.integers(lo, hi + 1))
        self._left -= 1
        return 0.0 if speed_kmh > self.schedule.speed_limit else self.value


class TargetSpeedScheduler:
    """Plays a :class:`TargetSpeedSchedule`: a target velocity [km/h] drawn at random
    intervals; 0 within ``stop_before_road_end`` of the end of the road."""

    def __init__(self, schedule: TargetSpeedSchedule, rng: np.random.Generator) -> None:
        self.schedule = schedule
        self.rng = rng
        self.value = 0.0
        self._left = 0

    def __call__(self, road_left: float) -> float:
        """The target for this step; ``road_left`` [m] is the road ahead to its end."""
        if self._left <= 0:
            self.value = float(self.rng.uniform(*self.schedule.range))
            lo, hi = self.schedule.interval
            self._left = int(self.rng.integers(lo, hi + 1))
        self._left -= 1
        stop = self.schedule.stop_before_road_end
        if stop is not None and road_left <= stop:
            return 0.0
        return self.value
