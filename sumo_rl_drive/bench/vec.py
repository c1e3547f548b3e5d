"""What several envs over several cores give: vectorised envs against one env in this process.

``sumo-rl-drive bench vec`` (or ``bench --vec``) steps each task's envs with seeded random
actions, resets inside the timed loop (SB3's VecEnvs reset an env when its episode ends, as a
learner sees them), in interleaved rounds (every configuration of a task once per round, so a
slow spell of the machine hits them alike), and reports each configuration's env-steps per
second (all envs together, wall clock) and its ratio to one env in this process, both the
median over the rounds:

- one env in this process (SB3 ``DummyVecEnv``): the baseline;
- SB3's ``SubprocVecEnv`` with 2 workers (one pipe round trip per env and step);
- :func:`sumo_rl_drive.vector.batched.make_vec_env` on two processes (this one stepping its block
  while one worker steps the other): 2 envs, and 8 envs (4 + 4);
- ``make_vec_env`` with 8 envs in 2 workers, this process only waiting (``local_block=False``).

The ratios mean something only on an otherwise idle machine: each worker's answer waits for
the scheduler, so other work on the cores shows up as a lower ratio.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from sumo_rl_drive.bench.common import Column, Row, interleaved, median, ratios
from sumo_rl_drive.envs.tasks.lane_keeping import LaneKeepingEnv, LaneKeepingPixelsEnv

DEFAULT_TASKS = (LaneKeepingEnv.TASK, LaneKeepingPixelsEnv.TASK)
"""a vector and a pixel task without other road users (the ids come from ``envs.ENVS``)"""
BASELINE = "1 env, this process"


def _configurations(task: str) -> dict[str, Callable[[], Any]]:
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

    from sumo_rl_drive.vector.batched import make_one, make_vec_env

    def one() -> Any:
        return make_one(task, {}, True)

    return {
        BASELINE: lambda: DummyVecEnv([one]),
        "SubprocVecEnv, 2 workers": lambda: SubprocVecEnv([one, one]),
        "make_vec_env, 2 envs: 1 here + 1 in a worker": lambda: make_vec_env(task, 2, n_workers=1),
        "make_vec_env, 8 envs: 4 here + 4 in a worker": lambda: make_vec_env(task, 8, n_workers=1),
        "make_vec_env, 8 envs in 2 workers": lambda: make_vec_env(
            task, 8, n_workers=2, local_block=False
        ),
    }


def _steps_per_second(make: Callable[[], Any], env_steps: int, seed: int) -> float:
    """Env-steps per second of one VecEnv over ``env_steps`` steps (all envs together)."""
    vec = make()
    try:
        space = vec.action_space
        rng = np.random.default_rng(seed)

        def actions() -> np.ndarray:
            return np.stack(
                [
                    rng.uniform(space.low, space.high).astype(space.dtype)
                    for _ in range(vec.num_envs)
                ]
            )

        vec.seed(seed)
        vec.reset()
        for _ in range(max(100 // vec.num_envs, 20)):  # warm-up: workers started, caches full
            vec.step(actions())
        n = max(env_steps // vec.num_envs, 1)
        drawn = [actions() for _ in range(n)]  # drawn before the timed loop
        start = time.perf_counter()
        for a in drawn:
            vec.step(a)
        return n * vec.num_envs / (time.perf_counter() - start)
    finally:
        vec.close()


@dataclass(frozen=True)
class VecRow(Row):
    """One configuration of one task (medians over the rounds)."""

    task: str
    configuration: str
    steps_per_s: float
    """env-steps per second, all envs together [steps/s]"""
    ratio: float
    """steps/s against one env in this process, the median of the rounds' ratios"""


def bench_vec(
    tasks: Sequence[str] = DEFAULT_TASKS, env_steps: int = 3000, rounds: int = 3, seed: int = 0
) -> list[VecRow]:
    """Time every configuration of every task, ``rounds`` interleaved rounds of ``env_steps``
    env-steps each; the rows in task order, the baseline first."""
    configurations = {
        (task, name): make for task in tasks for name, make in _configurations(task).items()
    }
    samples = interleaved(
        list(configurations),
        rounds,
        lambda key, _round: _steps_per_second(configurations[key], env_steps, seed),
    )
    rows = []
    for task, name in configurations:
        values = samples[task, name]
        rows.append(
            VecRow(task, name, median(values), median(ratios(values, samples[task, BASELINE])))
        )
    return rows


COLUMNS = (
    Column("task", "task"),
    Column("configuration", "configuration"),
    Column("env-steps/s", "steps_per_s", ",.0f"),
    Column("×", "ratio", ".2f"),
)
"""The columns of the table (:class:`VecRow`)."""
