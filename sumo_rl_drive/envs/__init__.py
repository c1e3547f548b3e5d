"""The driving tasks as Gymnasium environments, registered as ``sumo_rl_drive/<Id>``."""

from __future__ import annotations

import gymnasium as gym

NAMESPACE = "sumo_rl_drive"

# id -> (entry point, max_episode_steps); the env itself truncates at its time limit too.
ENVS: dict[str, str] = {
    "LaneKeeping-v0": "sumo_rl_drive.envs.lane_keeping:LaneKeepingEnv",
    "LaneKeepingPixels-v0": "sumo_rl_drive.envs.lane_keeping:LaneKeepingPixelsEnv",
}


def register_envs() -> list[str]:
    """Register every task with Gymnasium (idempotent); returns the full ids."""
    ids = []
    for name, entry in ENVS.items():
        env_id = f"{NAMESPACE}/{name}"
        if env_id not in gym.registry:
            gym.register(id=env_id, entry_point=entry, disable_env_checker=False)
        ids.append(env_id)
    return ids


__all__ = ["ENVS", "NAMESPACE", "register_envs"]
