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
from sumo_rl_drive.envs import ENVS
from sumo_rl_drive.errors import ConfigError


class Baseline(Protocol):
    """A controller that acts in an env using privileged state."""

    def reset(self, env: Any) -> None: ...

    def act(self, env: Any) -> np.ndarray: ...


_BY_ENV_CLASS: dict[str, type[Any]] = {
    "CruiseControlEnv": CruiseControlBaseline,
    "AdaptiveCruiseControlEnv": AdaptiveCruiseControlBaseline,
    "LaneKeepingEnv": LaneKeepingBaseline,
    "LaneKeepingPixelsEnv": LaneKeepingBaseline,
    "CombinedControlEnv": CombinedControlBaseline,
    "CombinedControlPixelsEnv": CombinedControlBaseline,
    "AdaptiveCombinedControlEnv": AdaptiveCombinedControlBaseline,
    "AdaptiveCombinedControlPixelsEnv": AdaptiveCombinedControlBaseline,
    "ObstacleAvoidanceEnv": ObstacleAvoidanceBaseline,
    "NavigationEnv": NavigationBaseline,
    "AdaptiveNavigationEnv": NavigationBaseline,
}
"""The controller of each env class (the class name of its :data:`~sumo_rl_drive.envs.ENVS`
entry)."""

BASELINES: dict[str, type[Any]] = {
    task: _BY_ENV_CLASS[path.rpartition(":")[2]] for task, path in ENVS.items()
}
"""Task id -> its reference controller, for every task of :data:`sumo_rl_drive.envs.ENVS`."""


def make_baseline(task: str) -> Baseline:
    """The reference controller of ``task`` (e.g. "LaneKeeping-v0")."""
    name = task.split("/")[-1]
    if name not in BASELINES:
        raise ConfigError(f"no baseline controller for {task!r}; known: {sorted(BASELINES)}")
    baseline: Baseline = BASELINES[name]()
    return baseline


__all__ = ["BASELINES", "Baseline", "StanleyController", "make_baseline"]
