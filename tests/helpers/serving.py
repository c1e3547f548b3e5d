"""Checks that a network's report (``sumo_rl_drive.envs.serves``) agrees with the envs: every
task it serves builds and drives, every other one is refused with exactly its reason."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import pytest

from sumo_rl_drive.envs import ENVS, env_id
from sumo_rl_drive.envs.serves import check_network
from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.multiagent import MULTIAGENT_ENVS, parallel_env


def build_task(task: str, net: Path | str, vclass: str) -> Any:
    """The env of ``task`` on ``net`` (a multi-agent task with 2 cars)."""
    if task in MULTIAGENT_ENVS:
        return parallel_env(task, n_agents=2, network=net, vehicle_class=vclass)
    return gym.make(env_id(task), network=net, vehicle_class=vclass)


def drive(task: str, env: Any, steps: int, seed: int = 0) -> None:
    """``steps`` random actions, resetting at each episode's end."""
    env.reset(seed=seed)
    if task in MULTIAGENT_ENVS:
        for _ in range(steps):
            if not env.agents:
                env.reset()
            env.step({a: env.action_space(a).sample() for a in env.agents})
        return
    env.action_space.seed(seed)
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step(env.action_space.sample())
        if terminated or truncated:
            env.reset()


def agrees(net: Path | str, vclass: str, steps: int) -> dict[str, bool]:
    """Check the report of ``net`` against the envs (see the module); task -> served."""
    report = check_network(net, vclass)
    assert {v.task for v in report.verdicts} == set(ENVS) | set(MULTIAGENT_ENVS)
    for v in report.verdicts:
        if v.serves:
            env = build_task(v.task, net, vclass)
            try:
                drive(v.task, env, steps)
            finally:
                env.close()
        else:
            with pytest.raises(SumoRlDriveError) as refused:
                build_task(v.task, net, vclass)
            assert str(refused.value) == v.reason, v.task
            assert v.fix
    return {v.task: v.serves for v in report.verdicts}


__all__ = ["agrees", "build_task", "drive"]
