"""Classical reference controllers: they prove each task solvable and give every results table
a reference row."""

from __future__ import annotations

from typing import Any, Protocol

import numpy as np

from sumo_rl_drive.baselines.steering import StanleyController


class Baseline(Protocol):
    """A controller that acts in an env using privileged state (the env's road map, the ego)."""

    def reset(self, env: Any) -> None: ...

    def act(self, env: Any) -> np.ndarray: ...


class LaneKeepingBaseline:
    """Stanley steering for the lane-keeping tasks (the throttle is not the agent's)."""

    def __init__(self) -> None:
        self.controller: StanleyController | None = None

    def reset(self, env: Any) -> None:
        env = env.unwrapped
        self.controller = StanleyController(env.road, env.ego.params)

    def act(self, env: Any) -> np.ndarray:
        env = env.unwrapped
        assert self.controller is not None, "call reset(env) first"
        return np.array([self.controller.steer(env.ego.dynamics.state, env.ego.z)], np.float32)


BASELINES: dict[str, type[Any]] = {
    "LaneKeeping-v0": LaneKeepingBaseline,
    "LaneKeepingPixels-v0": LaneKeepingBaseline,
}


def make_baseline(task: str) -> Baseline:
    """The reference controller of ``task`` (e.g. "LaneKeeping-v0")."""
    name = task.split("/")[-1]
    if name not in BASELINES:
        raise ValueError(f"no baseline controller for {task!r}; known: {sorted(BASELINES)}")
    baseline: Baseline = BASELINES[name]()
    return baseline


__all__ = ["BASELINES", "Baseline", "LaneKeepingBaseline", "StanleyController", "make_baseline"]
