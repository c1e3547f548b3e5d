"""A peer simulator timed in the same run as our envs: highway-env's ``highway-fast-v0``.

A module of its own, apart from the env benchmark (:mod:`sumo_rl_drive.bench.envs`, which
interleaves it with our envs round by round): it is the only code that runs another simulator,
it needs an optional extra (``peers``: highway-env) that the rest of the package never imports,
and its figure is simulated seconds per wall-clock second (its step is not 0.1 s), where our
envs' rows are measured against their SUMO floor.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

from sumo_rl_drive.bench.common import Row, warm_up

__all__ = ["PEER_NAME", "PeerBenchRow", "bench_highway_env"]

PEER_NAME = "highway-env highway-fast-v0 (84x84x4 grayscale)"


@dataclass(frozen=True)
class PeerBenchRow(Row):
    """A peer simulator measured in the same run (random actions)."""

    DERIVED = ("sim_seconds_per_s",)

    name: str
    steps_per_s: float
    step_seconds: float  # simulated time per step [s]

    @property
    def sim_seconds_per_s(self) -> float:
        """Simulated seconds per wall-clock second."""
        return self.steps_per_s * self.step_seconds


def bench_highway_env(steps: int = 200, seed: int = 0) -> PeerBenchRow | None:
    """highway-env's ``highway-fast-v0`` with its 84x84x4 grayscale observation, or None when
    highway-env (the ``peers`` extra) is not installed."""
    import importlib.util
    import os

    if importlib.util.find_spec("highway_env") is None:
        return None
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    import gymnasium as gym
    import highway_env  # noqa: F401  (registers its envs)

    config = {
        "observation": {
            "type": "GrayscaleObservation",
            "observation_shape": (84, 84),
            "stack_size": 4,
            "weights": [0.2989, 0.5870, 0.1140],
            "scaling": 1.75,
        },
    }
    env = gym.make("highway-fast-v0", config=config)
    try:
        env.action_space.seed(seed)
        warm_up(env, seed + 1)
        env.reset(seed=seed)
        step_time, done = 0.0, 0
        while done < steps:
            action = env.action_space.sample()
            t = time.perf_counter()
            _, _, term, trunc, _ = env.step(action)
            step_time += time.perf_counter() - t
            done += 1
            if term or trunc:
                env.reset()
        cfg = env.unwrapped.config  # type: ignore[attr-defined]
        seconds = 1.0 / float(cfg["policy_frequency"])
    finally:
        env.close()
    return PeerBenchRow(PEER_NAME, steps / step_time, seconds)
