"""A reset keeps its promise however cheap it is: the same seed gives the same episode, bit
for bit, whatever ran before in that simulation, and the same as in a fresh worker process.

Each task class has its own reset path (no SUMO twin: no reload; front vehicle, obstacles,
traffic: a clean SUMO state), so one task of each is checked.
"""

from __future__ import annotations

import hashlib
from typing import Any

import gymnasium as gym
import numpy as np
import pytest

import sumo_rl_drive  # noqa: F401  (registers the envs)

STEPS = 150


def _episode(env: Any, seed: int, steps: int = STEPS) -> str:
    """Digest of the observations, rewards and ends of ``steps`` seeded random steps after
    ``reset(seed=seed)`` (resetting without a seed when an episode ends)."""
    digest = hashlib.sha256()
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    space = env.action_space
    for _ in range(steps):
        for key in sorted(obs) if isinstance(obs, dict) else [None]:
            digest.update(np.ascontiguousarray(obs if key is None else obs[key]).tobytes())
        if isinstance(space, gym.spaces.Discrete):
            action: Any = int(rng.integers(space.n))
        else:
            action = rng.uniform(space.low, space.high).astype(space.dtype)
        obs, reward, term, trunc, _ = env.step(action)
        digest.update(np.float64(reward).tobytes() + bytes([term, trunc]))
        if term or trunc:
            obs, _ = env.reset()
    return digest.hexdigest()


@pytest.mark.parametrize(
    "task",
    [
        "LaneKeeping-v0",  # no other road users: no SUMO twin
        "Navigation-v0",  # no twin, routes from SUMO
        "AdaptiveCruiseControl-v0",  # front vehicle
        "ObstacleAvoidance-v0",  # obstacles
        "AdaptiveNavigation-v0",  # background traffic
    ],
)
def test_same_seed_same_episode_whatever_came_before(task: str) -> None:
    env = gym.make(f"sumo_rl_drive/{task}").unwrapped
    fresh = gym.make(f"sumo_rl_drive/{task}", sim_isolation="process").unwrapped
    try:
        first = _episode(env, 7)
        for seed, steps in ((3, 40), (11, 230), (5, 1)):  # a history of other episodes
            _episode(env, seed, steps)
        assert _episode(env, 7) == first
        assert _episode(fresh, 7) == first  # a new process: nothing came before
        assert _episode(env, 8) != first
    finally:
        env.close()
        fresh.close()
