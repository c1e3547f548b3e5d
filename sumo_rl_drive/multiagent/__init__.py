"""Several learning cars in one SUMO simulation, as PettingZoo environments.

Example::

    from sumo_rl_drive.multiagent import parallel_env

    env = parallel_env("MultiAgentAdaptiveCombinedControl-v0", n_agents=4)
    obs, infos = env.reset(seed=0)
    while env.agents:
        actions = {a: env.action_space(a).sample() for a in env.agents}
        obs, rewards, terminations, truncations, infos = env.step(actions)

``env(...)`` gives the same task as an AEC env (PettingZoo's ``parallel_to_aec``).
"""

from __future__ import annotations

import importlib
from typing import Any

from sumo_rl_drive.errors import ConfigError

# task id -> the env class (module:Class); one scenario file per task in scenarios/.
MULTIAGENT_ENVS: dict[str, str] = {
    "MultiAgentAdaptiveCombinedControl-v0": (
        "sumo_rl_drive.multiagent.tasks:MultiAgentAdaptiveCombinedControlEnv"
    ),
    "MultiAgentAdaptiveNavigation-v0": (
        "sumo_rl_drive.multiagent.tasks:MultiAgentAdaptiveNavigationEnv"
    ),
}

# multi-agent task -> the single-agent task it is built from (its hyperparameter files, its
# baseline controller, its bench comparison)
SINGLE_AGENT_TASK: dict[str, str] = {
    task: task.removeprefix("MultiAgent") for task in MULTIAGENT_ENVS
}


def parallel_env(task: str, n_agents: int = 2, **kwargs: Any) -> Any:
    """The multi-agent task ``task`` (an id of :data:`MULTIAGENT_ENVS`) as a PettingZoo
    ``ParallelEnv`` with ``n_agents`` cars; ``kwargs`` as for the task class."""
    name = task.split("/")[-1]
    if name not in MULTIAGENT_ENVS:
        raise ConfigError(f"unknown multi-agent task {task!r}; known: {', '.join(MULTIAGENT_ENVS)}")
    module, cls_name = MULTIAGENT_ENVS[name].split(":")
    return getattr(importlib.import_module(module), cls_name)(n_agents=n_agents, **kwargs)


def env(task: str, n_agents: int = 2, **kwargs: Any) -> Any:
    """The same task as a PettingZoo AEC env (``parallel_to_aec`` of :func:`parallel_env`)."""
    from pettingzoo.utils.conversions import parallel_to_aec

    return parallel_to_aec(parallel_env(task, n_agents, **kwargs))


__all__ = ["MULTIAGENT_ENVS", "SINGLE_AGENT_TASK", "env", "parallel_env"]
