"""Action repeat: one agent step is ``repeat`` simulation steps with the same action.

A lever for learning from pixels on a CPU (docs/algorithms/pixels-on-cpu.md): the policy (a
CNN forward pass) runs once per ``repeat`` simulation steps, and every transition in the replay
buffer spans ``repeat`` times as much simulated time, as in DrQ / DrQ-v2 (action repeat 2-8 on
the DeepMind Control Suite).

The wrapper sums the rewards of the repeated steps and returns the last observation and info,
with ``info["sim_steps"]``: how many simulation steps this agent step took (``repeat``, or fewer
when the episode terminated or was truncated part-way). Evaluation
(:func:`sumo_rl_drive.experiments.evaluation.run_episodes`) counts episode lengths in
simulation steps through it, so the reward per step stays a reward per *simulation* step and
compares across repeat values.
"""

from __future__ import annotations

from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np

from sumo_rl_drive.errors import ConfigError


class ActionRepeat(gym.Wrapper[Any, Any, Any, Any], gym.utils.RecordConstructorArgs):
    """Apply each action ``repeat`` times, summing the rewards.

    The inner env is stepped with the same action until it has taken ``repeat`` steps or the
    episode has ended (terminated or truncated), whichever comes first. The wrapper returns the
    last observation, the sum of the rewards, the last ``terminated`` / ``truncated`` flags and
    a copy of the last ``info`` with ``info["sim_steps"]`` set to the number of simulation
    steps taken (an inner env that reports ``sim_steps`` itself, a nested ``ActionRepeat``,
    counts with its own values). Spaces, ``reset`` and ``render`` pass through unchanged.

    A discrete action of the relative-control variant (a steering *increment*) is applied
    ``repeat`` times too, so it moves the steering ``repeat`` increments.

    Args:
        env: the environment to wrap.
        repeat: simulation steps per agent step (an int >= 1; 1 leaves the env unchanged apart
            from ``info["sim_steps"] == 1``).

    Raises:
        ConfigError: (a ValueError) if ``repeat`` is not an int >= 1.

    Example:
        >>> import gymnasium as gym
        >>> import sumo_rl_drive
        >>> from sumo_rl_drive.wrappers import ActionRepeat
        >>> env = ActionRepeat(gym.make("sumo_rl_drive/LaneKeepingPixels-v0"), repeat=4)
    """

    def __init__(self, env: gym.Env[Any, Any], repeat: int = 2) -> None:
        if isinstance(repeat, bool) or not isinstance(repeat, int | np.integer):
            raise ConfigError(f"ActionRepeat: repeat must be an int >= 1, got {repeat!r}")
        if repeat < 1:
            raise ConfigError(f"ActionRepeat: repeat must be an int >= 1, got {repeat}")
        gym.utils.RecordConstructorArgs.__init__(self, repeat=int(repeat))
        gym.Wrapper.__init__(self, env)
        self.repeat: int = int(repeat)

    def step(self, action: Any) -> tuple[Any, SupportsFloat, bool, bool, dict[str, Any]]:
        """Step the inner env up to ``repeat`` times with ``action``; see the class docstring."""
        total = 0.0
        sim_steps = 0
        for _ in range(self.repeat):
            obs, reward, terminated, truncated, info = self.env.step(action)
            total += float(reward)
            sim_steps += int(info.get("sim_steps", 1))
            if terminated or truncated:
                break
        info = {**info, "sim_steps": sim_steps}
        return obs, total, bool(terminated), bool(truncated), info
