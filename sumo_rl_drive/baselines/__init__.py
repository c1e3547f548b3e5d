"""Classical reference controllers: they prove each task solvable and give every results table
a reference row. They act on the continuous action space and read privileged state (the env's
road map, ego and last DrivingState)."""

from __future__ import annotations

from typing import Any, Protocol

import numpy as np

from sumo_rl_drive.baselines.steering import StanleyController
from sumo_rl_drive.baselines.tasks import (
    AdaptiveCombinedControlBaseline,
    AdaptiveCruiseControlBaseline,
    CombinedControlBaseline,
    CruiseControlBaseline,
    LaneKeepingBaseline,
    NavigationBaseline,
    ObstacleAvoidanceBaseline,
)
from sumo_rl_drive.errors import ConfigError


class Baseline(Protocol):
    """A controller that acts in an env using privileged state."""

    def reset(self, env: Any) -> None: ...

    def act(self, env: Any) -> np.ndarray: ...


BASELINES: dict[str, type[Any]] = {
    "CruiseControl-v0": CruiseControlBaseline,
    "AdaptiveCruiseControl-v0": AdaptiveCruiseControlBaseline,
    "LaneKeeping-v0": LaneKeepingBaseline,
    "LaneKeepingPixels-v0": LaneKeepingBaseline,
    "CombinedControl-v0": CombinedControlBaseline,
    "CombinedControlPixels-v0": CombinedControlBaseline,
    "AdaptiveCombinedControl-v0": AdaptiveCombinedControlBaseline,
    "AdaptiveCombinedControlPixels-v0": AdaptiveCombinedControlBaseline,
    "ObstacleAvoidance-v0": ObstacleAvoidanceBaseline,
    "Navigation-v0": NavigationBaseline,
    "AdaptiveNavigation-v0": NavigationBaseline,
}


def make_baseline(task: str) -> Baseline:
    """The reference controller of ``task`` (e.g. "LaneKeeping-v0")."""
    name = task.split("/")[-1]
    if name not in BASELINES:
        raise ConfigError(f"no baseline controller for {task!r}; known: {sorted(BASELINES)}")
    baseline: Baseline = BASELINES[name]()
    return baseline


__all__ = ["BASELINES", "Baseline", "StanleyController", "make_baseline"]
