"""The driving tasks as Gymnasium environments, registered as ``sumo_rl_drive/<Id>``."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import gymnasium as gym

NAMESPACE = "sumo_rl_drive"

# task id -> the env class (module:Class); one scenario file per task in scenarios/.
ENVS: dict[str, str] = {
    "CruiseControl-v0": "sumo_rl_drive.envs.tasks.cruise_control:CruiseControlEnv",
    "AdaptiveCruiseControl-v0": "sumo_rl_drive.envs.tasks.cruise_control:AdaptiveCruiseControlEnv",
    "LaneKeeping-v0": "sumo_rl_drive.envs.tasks.lane_keeping:LaneKeepingEnv",
    "LaneKeepingPixels-v0": "sumo_rl_drive.envs.tasks.lane_keeping:LaneKeepingPixelsEnv",
    "CombinedControl-v0": "sumo_rl_drive.envs.tasks.combined_control:CombinedControlEnv",
    "CombinedControlPixels-v0": (
        "sumo_rl_drive.envs.tasks.combined_control:CombinedControlPixelsEnv"
    ),
    "AdaptiveCombinedControl-v0": (
        "sumo_rl_drive.envs.tasks.combined_control:AdaptiveCombinedControlEnv"
    ),
    "AdaptiveCombinedControlPixels-v0": (
        "sumo_rl_drive.envs.tasks.combined_control:AdaptiveCombinedControlPixelsEnv"
    ),
    "ObstacleAvoidance-v0": "sumo_rl_drive.envs.tasks.obstacle_avoidance:ObstacleAvoidanceEnv",
    "Navigation-v0": "sumo_rl_drive.envs.tasks.navigation:NavigationEnv",
    "AdaptiveNavigation-v0": "sumo_rl_drive.envs.tasks.navigation:AdaptiveNavigationEnv",
}


def env_id(task: str) -> str:
    """The registered id of a task: ``sumo_rl_drive/<task>`` (a full id is kept as it is)."""
    return task if "/" in task else f"{NAMESPACE}/{task}"


def task_of_class(cls: type, table: Mapping[str, str], inherited: str = "") -> str:
    """The task id whose entry in ``table`` (id -> ``module:Class``) names ``cls``, or
    ``inherited`` (its base's id) when no entry names it: how the env classes learn their id
    from :data:`ENVS` (and the multi-agent ones from their table) without spelling it again."""
    entry = f"{cls.__module__}:{cls.__qualname__}"
    return next((task for task, path in table.items() if path == entry), inherited)


def make_task(task: str, **kwargs: Any) -> gym.Env[Any, Any]:
    """Build a task's env; tasks whose scenario stacks frames come wrapped in FrameStack
    (not with ``observation="privileged"``: that vector describes one step)."""
    import importlib

    module, cls_name = ENVS[task].split(":")
    env: gym.Env[Any, Any] = getattr(importlib.import_module(module), cls_name)(**kwargs)
    stack = env.unwrapped.config.frame_stack  # type: ignore[attr-defined]
    if stack > 1 and kwargs.get("observation", "default") == "default":
        from sumo_rl_drive.wrappers import FrameStack

        env = FrameStack(env, stack)
    return env


def register_envs() -> list[str]:
    """Register every task with Gymnasium (idempotent); returns the full ids."""
    ids = []
    for name in ENVS:
        env_id = f"{NAMESPACE}/{name}"
        if env_id not in gym.registry:
            gym.register(
                id=env_id,
                entry_point="sumo_rl_drive.envs:make_task",
                kwargs={"task": name},
                disable_env_checker=False,
            )
        ids.append(env_id)
    return ids


__all__ = ["ENVS", "NAMESPACE", "env_id", "make_task", "register_envs", "task_of_class"]
