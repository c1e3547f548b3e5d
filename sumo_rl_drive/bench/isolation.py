"""What running SUMO in a worker process costs: each task in this process and in a worker.

``sumo-rl-drive bench --isolation`` times every task with ``sim_isolation="inprocess"``, with
``sim_isolation="process"`` (only SUMO in a worker) and as a
:class:`~sumo_rl_drive.vector.worker_env.WorkerEnv` (the whole env in a worker) in interleaved
rounds (the three one after the other per task and round, so that a slow spell of the machine
hits them alike), with the same seeded random actions, and reports the ratio worker / in-process
of

- the env step alone (resets timed apart) and
- the whole loop, resets included (what a learner waits for per step),

each the median over the rounds. :func:`bench_training` times a short training run both ways
(SAC as the main job, one gradient step per env step; or DQN, one per four): the cost a
training run sees, where the learner's own work dilutes the env's.
"""

from __future__ import annotations

import statistics
import time
from dataclasses import asdict, dataclass
from typing import Any

ISOLATIONS = ("inprocess", "process")
MODES = (*ISOLATIONS, "worker env")
"""SUMO here, SUMO in a worker, the whole env in a worker"""


@dataclass(frozen=True)
class IsolationRow:
    """One task's figures (medians over the rounds) [µs per step]."""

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
        return self.process_step_us / self.inprocess_step_us

    @property
    def loop_ratio(self) -> float:
        return self.process_loop_us / self.inprocess_loop_us

    @property
    def worker_env_step_ratio(self) -> float:
        return self.worker_env_step_us / self.inprocess_step_us

    @property
    def worker_env_loop_ratio(self) -> float:
        return self.worker_env_loop_us / self.inprocess_loop_us

    def as_dict(self) -> dict[str, float | int | str]:
        d: dict[str, float | int | str] = dict(asdict(self))
        d["step_ratio"] = self.step_ratio
        d["loop_ratio"] = self.loop_ratio
        d["worker_env_step_ratio"] = self.worker_env_step_ratio
        d["worker_env_loop_ratio"] = self.worker_env_loop_ratio
        return d


def _time_env(task: str, isolation: str, steps: int, seed: int) -> tuple[float, float]:
    """(env step [µs], steps and resets per step [µs]) with seeded random actions, after 50
    untimed warm-up steps."""
    import gymnasium as gym

    from sumo_rl_drive.envs import env_id

    if isolation == "worker env":
        from sumo_rl_drive.vector.worker_env import WorkerEnv

        env: Any = WorkerEnv(task)
    else:
        env = gym.make(env_id(task), sim_isolation=isolation)
    try:
        env.action_space.seed(seed)
        env.reset(seed=seed + 1)
        for _ in range(50):
            if any(env.step(env.action_space.sample())[2:4]):
                env.reset()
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


def bench_isolation(tasks: list[str], steps: int = 3000, rounds: int = 3) -> list[IsolationRow]:
    """Time every task in this process, with SUMO in a worker and as a WorkerEnv, ``rounds``
    times interleaved."""
    if rounds < 1:
        raise ValueError(f"rounds must be >= 1, got {rounds}")
    samples: dict[tuple[str, str], list[tuple[float, float]]] = {}
    for r in range(rounds):
        for task in tasks:
            for iso in MODES:
                samples.setdefault((task, iso), []).append(_time_env(task, iso, steps, r))
    rows = []
    for task in tasks:
        med = {
            iso: (
                statistics.median(s for s, _ in samples[task, iso]),
                statistics.median(loop for _, loop in samples[task, iso]),
            )
            for iso in MODES
        }
        (step_in, loop_in), (step_w, loop_w) = med["inprocess"], med["process"]
        step_e, loop_e = med["worker env"]
        rows.append(IsolationRow(task, steps, step_in, step_w, loop_in, loop_w, step_e, loop_e))
    return rows


@dataclass(frozen=True)
class TrainingRow:
    """Wall time of a short training run, in this process and in a worker [s] (medians)."""

    task: str
    algo: str
    steps: int
    inprocess_s: float
    process_s: float

    @property
    def ratio(self) -> float:
        return self.process_s / self.inprocess_s

    def as_dict(self) -> dict[str, float | int | str]:
        d: dict[str, float | int | str] = dict(asdict(self))
        d["ratio"] = self.ratio
        return d


def _time_training(task: str, algo: str, isolation: str, steps: int, seed: int) -> float:
    import gymnasium as gym
    import torch
    from stable_baselines3 import DQN, SAC

    from sumo_rl_drive.envs import env_id

    torch.set_num_threads(1)  # the learner on one core, the worker (if any) beside it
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
        raise ValueError(f"algo must be 'sac' or 'dqn', got {algo!r}")
    times: dict[str, list[float]] = {iso: [] for iso in ISOLATIONS}
    for r in range(rounds):
        for iso in ISOLATIONS:
            times[iso].append(_time_training(task, algo, iso, steps, r))
    return TrainingRow(
        task,
        algo,
        steps,
        statistics.median(times["inprocess"]),
        statistics.median(times["process"]),
    )
