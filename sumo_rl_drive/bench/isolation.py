"""What running SUMO in a worker process costs: each task in this process and in a worker.

``sumo-rl-drive bench isolation`` (or ``bench --isolation``) times every task with
``sim_isolation="inprocess"``, with ``sim_isolation="process"`` (only SUMO in a worker) and as
a :class:`~sumo_rl_drive.vector.worker_env.WorkerEnv` (the whole env in a worker) in interleaved
rounds (the three one after the other per task and round, so that a slow spell of the machine
hits them alike), with the same seeded random actions, and reports the ratio worker / in-process
of

- the env step alone (resets timed apart) and
- the whole loop, resets included (what a learner waits for per step),

each the median over the rounds. :func:`sumo_rl_drive.bench.training.bench_training` times a
short training run both ways (``bench isolation --train-steps N``): the cost a training run
sees, where the learner's own work dilutes the env's.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from sumo_rl_drive.bench.common import Column, Row, interleaved, median, warm_up

ISOLATIONS = ("inprocess", "process")
MODES = (*ISOLATIONS, "worker env")
"""SUMO here, SUMO in a worker, the whole env in a worker"""


@dataclass(frozen=True)
class IsolationRow(Row):
    """One task's figures (medians over the rounds) [µs per step]."""

    DERIVED = ("step_ratio", "loop_ratio", "worker_env_step_ratio", "worker_env_loop_ratio")

    task: str
    steps: int
    inprocess_step_us: float
    process_step_us: float
    inprocess_loop_us: float  # steps and resets, per step
    process_loop_us: float
    worker_env_step_us: float  # the whole env in a worker (WorkerEnv)
    worker_env_loop_us: float

    @property
    def step_ratio(self) -> float:
        """SUMO in a worker over in this process, the env step alone."""
        return self.process_step_us / self.inprocess_step_us

    @property
    def loop_ratio(self) -> float:
        """SUMO in a worker over in this process, resets included."""
        return self.process_loop_us / self.inprocess_loop_us

    @property
    def worker_env_step_ratio(self) -> float:
        """The whole env in a worker over in this process, the env step alone."""
        return self.worker_env_step_us / self.inprocess_step_us

    @property
    def worker_env_loop_ratio(self) -> float:
        """The whole env in a worker over in this process, resets included."""
        return self.worker_env_loop_us / self.inprocess_loop_us


def _time_env(task: str, isolation: str, steps: int, seed: int) -> tuple[float, float]:
    """(env step [µs], steps and resets per step [µs]) with seeded random actions, after
    :data:`~sumo_rl_drive.bench.common.WARMUP_STEPS` (50) untimed warm-up steps."""
    import gymnasium as gym

    from sumo_rl_drive.envs import env_id

    if isolation == "worker env":
        from sumo_rl_drive.vector.worker_env import WorkerEnv

        env: Any = WorkerEnv(task)
    else:
        env = gym.make(env_id(task), sim_isolation=isolation)
    try:
        env.action_space.seed(seed)
        warm_up(env, seed + 1)
        env.reset(seed=seed)
        step_time = 0.0
        start = time.perf_counter()
        for _ in range(steps):
            action = env.action_space.sample()
            t = time.perf_counter()
            _, _, terminated, truncated, _ = env.step(action)
            step_time += time.perf_counter() - t
            if terminated or truncated:
                env.reset()
        loop_time = time.perf_counter() - start
    finally:
        env.close()
    return 1e6 * step_time / steps, 1e6 * loop_time / steps


def bench_isolation(tasks: Sequence[str], steps: int = 3000, rounds: int = 3) -> list[IsolationRow]:
    """Time every task in this process, with SUMO in a worker and as a WorkerEnv, ``rounds``
    times interleaved."""
    samples = interleaved(
        [(task, iso) for task in tasks for iso in MODES],
        rounds,
        lambda key, r: _time_env(key[0], key[1], steps, r),
    )
    rows = []
    for task in tasks:
        med = {
            iso: (
                median(s for s, _ in samples[task, iso]),
                median(loop for _, loop in samples[task, iso]),
            )
            for iso in MODES
        }
        (step_in, loop_in), (step_w, loop_w) = med["inprocess"], med["process"]
        step_e, loop_e = med["worker env"]
        rows.append(IsolationRow(task, steps, step_in, step_w, loop_in, loop_w, step_e, loop_e))
    return rows


COLUMNS = (
    Column("task", "task"),
    Column("step", "inprocess_step_us", ".0f"),
    Column("SUMO in worker", "process_step_us", ".0f"),
    Column("×", "step_ratio", ".2f"),
    Column("env in worker", "worker_env_step_us", ".0f"),
    Column("×", "worker_env_step_ratio", ".2f"),
    Column("with resets", "inprocess_loop_us", ".0f"),
    Column("SUMO in worker", "process_loop_us", ".0f"),
    Column("×", "loop_ratio", ".2f"),
    Column("env in worker", "worker_env_loop_us", ".0f"),
    Column("×", "worker_env_loop_ratio", ".2f"),
)
"""The columns of the table (:class:`IsolationRow`) [µs per step]."""
