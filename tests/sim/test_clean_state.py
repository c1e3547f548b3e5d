"""Episodes without background traffic start from the state saved after a reload
(``loadState``) instead of a reload: they must be the reloaded episodes, bit for bit."""

from __future__ import annotations

import hashlib
from typing import Any

import gymnasium as gym
import pytest

import sumo_rl_drive  # noqa: F401  (registers the envs)
from sumo_rl_drive.tools.fingerprint import (
    ActionSource,
    NoisyBaseline,
    canonical_info,
    observation_bytes,
)


def _rollout(task: str, policy: str, steps: int, reload: bool) -> tuple[str, int]:
    """Digest of everything ``steps`` seeded steps return, and the episodes begun; with
    ``reload`` every episode reloads SUMO."""
    env: Any = gym.make(f"sumo_rl_drive/{task}")
    digest = hashlib.sha256()
    try:
        env.reset(seed=0)  # starts the simulation
        env.unwrapped.session.local_engine.reload_every_episode = reload
        driver = NoisyBaseline(env, task, 0) if policy == "baseline" else None
        actions = driver or ActionSource(env.action_space, 0)
        obs, _ = env.reset(seed=0)
        if driver is not None:
            driver.reset()
        episodes = 1
        for _ in range(steps):
            obs, reward, term, trunc, info = env.step(actions())
            digest.update(observation_bytes(obs) + canonical_info(info) + repr(reward).encode())
            if term or trunc:
                obs, _ = env.reset()
                if driver is not None:
                    driver.reset()
                episodes += 1
    finally:
        env.close()
    return digest.hexdigest(), episodes


@pytest.mark.parametrize(
    ("task", "policy", "steps"),
    [
        ("AdaptiveCruiseControl-v0", "baseline", 2500),  # front vehicle, long_straights
        ("AdaptiveCruiseControl-v0", "random", 1500),
        ("AdaptiveCombinedControl-v0", "baseline", 2500),  # front vehicle, highway_eight
        ("ObstacleAvoidance-v0", "random", 1500),  # obstacles
    ],
)
def test_restored_state_gives_the_reloaded_episodes(task: str, policy: str, steps: int) -> None:
    restored, episodes = _rollout(task, policy, steps, reload=False)
    assert episodes >= 5  # several episodes, each after the previous one's vehicles
    assert _rollout(task, policy, steps, reload=True) == (restored, episodes)
