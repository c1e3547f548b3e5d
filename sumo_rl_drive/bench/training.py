"""What training costs: the learner's throughput, and a short training run with SUMO in a worker.

- :func:`measure_train_steps_per_second` (``sumo-rl-drive bench training``) times
  ``model.learn(steps)`` -- environment stepping, action selection, replay and every gradient
  update the algorithm performs at its default hyperparameters -- on one (non-vectorised)
  environment. ``learning_starts`` defaults to a small value so that almost the whole measured
  run trains, and the replay buffer is sized to the run. Continuous-action algorithms (DDPG,
  TD3, SAC, TQC) on a ``Discrete`` environment such as CartPole-v1 act through
  :class:`BoxToDiscreteAction`: a ``Box(-1, 1, (1,))`` action is binned into the ``n`` discrete
  actions, so that all eight algorithms can be timed on the same task. Run
  ``python -m sumo_rl_drive.bench.training --env CartPole-v1 --steps 3000`` for a list.
- :func:`bench_training` (``sumo-rl-drive bench isolation --train-steps N``) times a short
  training run on a task with SUMO in this process and in a worker (SAC as the main job, one
  gradient step per env step; or DQN, one per four): the cost a training run sees, where the
  learner's own work dilutes the env's.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import gymnasium as gym
import numpy as np
import torch as th
from gymnasium import spaces

from sumo_rl_drive.algos import ALGORITHMS, CONTINUOUS_ALGORITHMS
from sumo_rl_drive.algos.common.threads import torch_threads
from sumo_rl_drive.bench.common import Column, Row, interleaved, median
from sumo_rl_drive.bench.isolation import ISOLATIONS
from sumo_rl_drive.errors import ConfigError

__all__ = [
    "RATE_COLUMNS",
    "BoxToDiscreteAction",
    "TrainRateRow",
    "TrainingRow",
    "bench_algorithms",
    "bench_training",
    "main",
    "make_bench_env",
    "measure_train_steps_per_second",
]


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
        raise ConfigError(f"steps must be >= 1, got {steps}")
    kwargs: dict[str, Any] = dict(
        learning_starts=min(learning_starts, steps),
        buffer_size=max(steps, 1),
        seed=seed,
        device="cpu",
        verbose=0,
    )
    kwargs.update(hyperparams or {})
    with torch_threads(num_threads):
        env = make_bench_env(algo_name, env_id)
        model = ALGORITHMS[algo_name]("MlpPolicy", env, **kwargs)
        start = time.perf_counter()
        model.learn(total_timesteps=steps)
        elapsed = time.perf_counter() - start
        env.close()
    return steps / elapsed


@dataclass(frozen=True)
class TrainRateRow(Row):
    """One algorithm's training throughput on one environment."""

    algo: str
    env: str
    steps: int
    threads: int  # torch intra-op threads during the run
    steps_per_s: float  # environment steps per wall-clock second of learn() [steps/s]


def bench_algorithms(
    env_id: str,
    steps: int = 3000,
    algos: Sequence[str] = tuple(ALGORITHMS),
    *,
    threads: int | None = None,
    seed: int = 0,
    progress: Callable[[TrainRateRow], None] | None = None,
) -> list[TrainRateRow]:
    """:func:`measure_train_steps_per_second` of each of ``algos`` in turn on ``env_id``
    (``progress`` called with each row as it is measured)."""
    used = threads or th.get_num_threads()
    rows = []
    for name in algos:
        rate = measure_train_steps_per_second(name, env_id, steps, seed=seed, num_threads=threads)
        rows.append(TrainRateRow(name, env_id, steps, used, rate))
        if progress is not None:
            progress(rows[-1])
    return rows


RATE_COLUMNS = (
    Column("algorithm", "algo"),
    Column("env", "env"),
    Column("steps", "steps"),
    Column("torch threads", "threads"),
    Column("steps/s", "steps_per_s", ",.1f"),
)
"""The columns of the throughput table (:class:`TrainRateRow`)."""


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
    bench_algorithms(
        args.env,
        args.steps,
        args.algos,
        threads=args.threads,
        seed=args.seed,
        progress=lambda row: print(f"{row.algo:10s} {row.steps_per_s:9.1f} steps/s", flush=True),
    )


@dataclass(frozen=True)
class TrainingRow(Row):
    """Wall time of a short training run, in this process and in a worker [s] (medians)."""

    DERIVED = ("ratio",)

    task: str
    algo: str
    steps: int
    inprocess_s: float
    process_s: float

    @property
    def ratio(self) -> float:
        """The run's time with SUMO in a worker over in this process."""
        return self.process_s / self.inprocess_s


def _time_training(task: str, algo: str, isolation: str, steps: int, seed: int) -> float:
    from stable_baselines3 import DQN, SAC

    from sumo_rl_drive.envs import env_id

    th.set_num_threads(1)  # the learner on one core, the worker (if any) beside it
    action_type = "discrete" if algo == "dqn" else "continuous"
    env: Any = gym.make(env_id(task), action_type=action_type, sim_isolation=isolation)
    try:
        policy = (
            "MultiInputPolicy"
            if isinstance(env.observation_space, gym.spaces.Dict)
            else "MlpPolicy"
        )
        cls: Any = DQN if algo == "dqn" else SAC
        model = cls(
            policy,
            env,
            learning_starts=100,
            seed=seed,
            device="cpu",
            policy_kwargs={"net_arch": [64, 64] if algo == "sac" else [256, 256]},
        )
        t = time.perf_counter()
        model.learn(steps)
        return time.perf_counter() - t
    finally:
        env.close()


def bench_training(
    task: str = "LaneKeeping-v0", algo: str = "sac", steps: int = 2000, rounds: int = 3
) -> TrainingRow:
    """Time ``steps`` steps of training in this process and in a worker, ``rounds`` times
    interleaved: ``"sac"`` as the main job (one gradient step per env step after 100, batch
    256, 2 x 64 units) or ``"dqn"`` (SB3's defaults: a gradient step every 4 env steps, 2 x 256
    units, discrete actions); torch on one thread."""
    if algo not in ("sac", "dqn"):
        raise ConfigError(f"algo must be 'sac' or 'dqn', got {algo!r}")
    times = interleaved(
        ISOLATIONS, rounds, lambda iso, r: _time_training(task, algo, iso, steps, r)
    )
    return TrainingRow(task, algo, steps, median(times["inprocess"]), median(times["process"]))


if __name__ == "__main__":
    main()
