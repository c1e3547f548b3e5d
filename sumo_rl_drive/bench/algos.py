"""Training-throughput measurement of the algorithms (environment steps per second of ``learn``).

:func:`measure_train_steps_per_second` times ``model.learn(steps)`` -- environment stepping,
action selection, replay and every gradient update the algorithm performs at its default
hyperparameters -- on one (non-vectorised) environment. ``learning_starts`` defaults to a small
value so that almost the whole measured run trains, and the replay buffer is sized to the run.

Continuous-action algorithms (DDPG, TD3, SAC, TQC) on a ``Discrete`` environment such as
CartPole-v1 act through :class:`BoxToDiscreteAction`: a ``Box(-1, 1, (1,))`` action is binned into
the ``n`` discrete actions, so that all eight algorithms can be timed on the same task.

Run ``python -m sumo_rl_drive.bench.algos --env CartPole-v1 --steps 3000`` for a table.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import numpy as np
import torch as th
from gymnasium import spaces

from sumo_rl_drive.algos import ALGORITHMS, CONTINUOUS_ALGORITHMS

__all__ = ["BoxToDiscreteAction", "main", "make_bench_env", "measure_train_steps_per_second"]


class BoxToDiscreteAction(gym.ActionWrapper[Any, np.ndarray, Any]):
    """Expose a ``Discrete(n)`` environment through a ``Box(-1, 1, (1,))`` action space.

    The interval ``[-1, 1]`` is cut into ``n`` equal bins; bin ``k`` is discrete action ``k``.

    :param env: an environment with a ``Discrete`` action space.
    """

    def __init__(self, env: gym.Env[Any, Any]) -> None:
        super().__init__(env)
        if not isinstance(env.action_space, spaces.Discrete):
            raise TypeError(
                f"BoxToDiscreteAction needs a Discrete action space, got {env.action_space}"
            )
        self.n = int(env.action_space.n)
        self.action_space = spaces.Box(-1.0, 1.0, (1,), np.float32)

    def action(self, action: np.ndarray) -> Any:
        """Map a continuous action to its bin.

        :param action: array of shape ``(1,)`` in ``[-1, 1]``.
        :return: the discrete action.
        """
        value = float(np.clip(np.asarray(action, dtype=np.float64).reshape(-1)[0], -1.0, 1.0))
        return min(int((value + 1.0) / 2.0 * self.n), self.n - 1)


def make_bench_env(algo_name: str, env_id: str) -> gym.Env[Any, Any]:
    """Create ``env_id`` for ``algo_name``, adapting a discrete task for continuous algorithms.

    :param algo_name: a key of :data:`sumo_rl_drive.algos.ALGORITHMS`.
    :param env_id: a registered gymnasium id.
    :return: the environment.
    """
    env = gym.make(env_id)
    if algo_name in CONTINUOUS_ALGORITHMS and isinstance(env.action_space, spaces.Discrete):
        return BoxToDiscreteAction(env)
    return env


def measure_train_steps_per_second(
    algo_name: str,
    env_id: str,
    steps: int,
    *,
    seed: int = 0,
    learning_starts: int = 100,
    hyperparams: dict[str, Any] | None = None,
    num_threads: int | None = None,
) -> float:
    """Environment steps per second of ``learn(steps)`` at the algorithm's default settings.

    :param algo_name: a key of :data:`sumo_rl_drive.algos.ALGORITHMS` (``"dqn"``, ...,
        ``"tqc"``).
    :param env_id: a registered gymnasium id with vector observations (``MlpPolicy``).
    :param steps: number of environment steps to time (training included).
    :param seed: seed of the model and environment.
    :param learning_starts: steps collected before the first update (part of the timed run).
    :param hyperparams: constructor arguments overriding the defaults (e.g. rl-zoo3 settings).
    :param num_threads: torch intra-op threads during the measurement (restored afterwards).
    :return: ``steps / wall-clock seconds``.
    """
    if algo_name not in ALGORITHMS:
        raise KeyError(f"unknown algorithm {algo_name!r}; choose from {sorted(ALGORITHMS)}")
    if steps < 1:
        raise ValueError(f"steps must be >= 1, got {steps}")
    kwargs: dict[str, Any] = dict(
        learning_starts=min(learning_starts, steps),
        buffer_size=max(steps, 1),
        seed=seed,
        device="cpu",
        verbose=0,
    )
    kwargs.update(hyperparams or {})
    previous_threads = th.get_num_threads()
    if num_threads is not None:
        th.set_num_threads(num_threads)
    try:
        env = make_bench_env(algo_name, env_id)
        model = ALGORITHMS[algo_name]("MlpPolicy", env, **kwargs)
        start = time.perf_counter()
        model.learn(total_timesteps=steps)
        elapsed = time.perf_counter() - start
        env.close()
    finally:
        th.set_num_threads(previous_threads)
    return steps / elapsed


def main(argv: Sequence[str] | None = None) -> None:
    """Print steps/s of each requested algorithm on one environment.

    :param argv: command-line arguments (``--env``, ``--steps``, ``--algos``, ``--threads``).
    """
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None)
    parser.add_argument("--env", default="CartPole-v1")
    parser.add_argument("--steps", type=int, default=3000)
    parser.add_argument("--algos", nargs="+", default=list(ALGORITHMS))
    parser.add_argument("--threads", type=int, default=None)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    print(f"env={args.env} steps={args.steps} torch_threads={args.threads or th.get_num_threads()}")
    for name in args.algos:
        rate = measure_train_steps_per_second(
            name, args.env, args.steps, seed=args.seed, num_threads=args.threads
        )
        print(f"{name:10s} {rate:9.1f} steps/s", flush=True)


if __name__ == "__main__":
    main()
