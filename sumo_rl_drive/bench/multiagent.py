"""``sumo-rl-drive bench multiagent`` (or ``bench --multiagent``): agent-steps per second of
the multi-agent tasks for several numbers of cars, beside the single-agent task each is built
from, in one run.

Random actions (or, with ``policy="baseline"``, every car driven by its classical controller,
whose own time is not counted: cars then stay on the road, so N cars are live most of the
time), one process (SUMO in this process), resets timed apart. An agent-step is one
car's step; an env step with k live cars is k agent-steps. Cars that end leave the episode,
so the mean number of live cars per step is below N: it is reported beside each row.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from sumo_rl_drive.bench.common import Column, Row, interleaved, median_row
from sumo_rl_drive.multiagent import SINGLE_AGENT_TASK as PAIRS

AGENTS = (1, 2, 4, 8, 16)
WARMUP_STEPS = 30


@dataclass(frozen=True)
class AgentStepRow(Row):
    """One measurement: ``agents`` cars (0: a single-agent DrivingEnv; its ``task`` is the
    single-agent task, or the multi-agent task whose scenario it runs with one car)."""

    DERIVED = ("agent_step_us", "agent_step_cpu_us", "agent_steps_per_s", "mean_live")

    task: str
    agents: int
    env_steps: int
    agent_steps: int
    step_seconds: float  # wall-clock time in step() [s], resets excluded
    step_cpu_seconds: float  # this process's CPU time in step() [s] (SUMO runs in it)
    resets: int
    reset_seconds: float  # time in reset() [s]
    policy: str = "random"  # what drove the cars: "random" or "baseline"

    @property
    def agent_step_us(self) -> float:
        """Time per agent-step [µs]."""
        return 1e6 * self.step_seconds / self.agent_steps

    @property
    def agent_step_cpu_us(self) -> float:
        """CPU time of this process per agent-step [µs]: SUMO runs in this process, so this
        is all the work, and it depends less than the wall clock on what else the machine
        runs."""
        return 1e6 * self.step_cpu_seconds / self.agent_steps

    @property
    def agent_steps_per_s(self) -> float:
        """Agent-steps per second of time in step() [steps/s]."""
        return self.agent_steps / self.step_seconds

    @property
    def mean_live(self) -> float:
        """Live cars per env step, on average."""
        return self.agent_steps / self.env_steps


def _single_env(task: str) -> Any:
    """The single-agent ``task``, or for a multi-agent task id a single-agent DrivingEnv on
    its scenario (same map, traffic and car setup, one car), frames stacked as the task
    says."""
    from sumo_rl_drive.envs import make_task

    if task not in PAIRS:
        return make_task(task, sim_isolation="inprocess")
    from sumo_rl_drive.envs.core import DrivingEnv
    from sumo_rl_drive.envs.scenario import load_scenario, scenario_path
    from sumo_rl_drive.wrappers import FrameStack

    config = load_scenario(scenario_path(task))
    env: Any = DrivingEnv(config, sim_isolation="inprocess")
    return FrameStack(env, config.frame_stack) if config.frame_stack > 1 else env


Policy = Literal["random", "baseline"]


DRIVERS = {"random": "random actions", "baseline": "baseline controllers"}


def _controller(task: str) -> Any:
    from sumo_rl_drive.baselines import make_baseline

    return make_baseline(PAIRS.get(task, task))


def bench_single(
    task: str, agent_steps: int, seed: int = 0, policy: Policy = "random"
) -> AgentStepRow:
    """``agent_steps`` steps of a single-agent env (see :func:`_single_env`), driven by
    uniform random actions or by the task's baseline controller (its time not counted)."""
    env = _single_env(task)
    rng = np.random.default_rng(seed)
    base = env.unwrapped
    controller = _controller(task) if policy == "baseline" else None
    space = env.action_space

    def reset(s: int | None = None) -> None:
        env.reset(seed=s)
        if controller is not None:
            controller.reset(base)

    def action() -> Any:
        if controller is not None:
            return controller.act(base)
        return rng.uniform(space.low, space.high).astype(np.float32)

    try:
        reset(seed + 1)
        for _ in range(WARMUP_STEPS):
            *_, term, trunc, _ = env.step(action())
            if term or trunc:
                reset()
        t = time.perf_counter()
        reset(seed)
        reset_s, resets, step_s, cpu_s = time.perf_counter() - t, 1, 0.0, 0.0
        for _ in range(agent_steps):
            act = action()
            t, c = time.perf_counter(), time.process_time()
            *_, term, trunc, _ = env.step(act)
            step_s += time.perf_counter() - t
            cpu_s += time.process_time() - c
            if term or trunc:
                t = time.perf_counter()
                reset()
                reset_s += time.perf_counter() - t
                resets += 1
    finally:
        env.close()
    return AgentStepRow(task, 0, agent_steps, agent_steps, step_s, cpu_s, resets, reset_s, policy)


def bench_multi(
    task: str, n: int, agent_steps: int, seed: int = 0, policy: Policy = "random"
) -> AgentStepRow:
    """``n`` cars of the multi-agent ``task`` until ``agent_steps`` agent-steps are taken,
    driven by uniform random actions or each by its baseline controller (not timed)."""
    from sumo_rl_drive.multiagent import parallel_env

    env: Any = parallel_env(task, n_agents=n, sim_isolation="inprocess")
    rng = np.random.default_rng(seed)
    controllers = (
        {a: _controller(task) for a in env.possible_agents} if policy == "baseline" else {}
    )

    def reset(s: int | None = None) -> None:
        env.reset(seed=s)
        for a, c in controllers.items():
            c.reset(env.cars[a])

    def actions() -> dict[str, Any]:
        if controllers:
            return {a: controllers[a].act(env.cars[a]) for a in env.agents}
        out = {}
        for a in env.agents:
            space = env.action_space(a)
            out[a] = rng.uniform(space.low, space.high).astype(np.float32)
        return out

    try:
        reset(seed + 1)
        for _ in range(WARMUP_STEPS):
            env.step(actions())
            if not env.agents:
                reset()
        t = time.perf_counter()
        reset(seed)
        reset_s, resets, taken, env_steps = time.perf_counter() - t, 1, 0, 0
        step_s = cpu_s = 0.0
        while taken < agent_steps:
            acts = actions()
            t, c = time.perf_counter(), time.process_time()
            env.step(acts)
            step_s += time.perf_counter() - t
            cpu_s += time.process_time() - c
            taken += len(acts)
            env_steps += 1
            if not env.agents:
                t = time.perf_counter()
                reset()
                reset_s += time.perf_counter() - t
                resets += 1
    finally:
        env.close()
    return AgentStepRow(task, n, env_steps, taken, step_s, cpu_s, resets, reset_s, policy)


def bench_multiagent(
    tasks: Sequence[str] | None = None,
    agents: tuple[int, ...] = AGENTS,
    agent_steps: int = 3000,
    seed: int = 0,
    rounds: int = 1,
    policy: Policy = "random",
) -> list[AgentStepRow]:
    """Per multi-agent task: its single-agent task, a single-agent env on its scenario, then
    each number of cars; ``rounds`` times interleaved (round r seeded ``seed + r``), the row
    of median CPU cost per agent-step kept (for an even count the upper middle one)."""
    plan: list[tuple[str, int]] = []
    for task in tasks or list(PAIRS):
        plan += [(PAIRS[task], 0), (task, 0), *((task, n) for n in agents)]

    def measure(key: tuple[str, int], r: int) -> AgentStepRow:
        task, n = key
        if n == 0:
            return bench_single(task, agent_steps, seed + r, policy)
        return bench_multi(task, n, agent_steps, seed + r, policy)

    measured = interleaved(plan, rounds, measure)
    return [median_row(measured[k], key=lambda row: row.agent_step_cpu_us, high=True) for k in plan]


def title(policy: Policy = "random") -> str:
    """The title of the table."""
    return (
        f"agent-steps per second, {DRIVERS[policy]} (one process; resets timed apart); "
        "×: CPU per agent-step ÷ a single-agent env's on the same scenario"
    )


def columns(rows: Sequence[AgentStepRow]) -> tuple[Column, ...]:
    """The columns of the table: per multi-agent task, the single-agent task, a single-agent
    env on the multi-agent scenario ("single, same scenario") and each N; "×" is the CPU cost
    per agent-step over that of the single-agent env on the same scenario (in ``rows``)."""
    same = {r.task: r.agent_step_cpu_us for r in rows if r.agents == 0 and r.task in PAIRS}
    block = {single: multi for multi, single in PAIRS.items()}

    def kind(r: AgentStepRow) -> str:
        if r.agents == 0:
            return "single, same scenario" if r.task in PAIRS else "single-agent task"
        return str(r.agents)

    def times(r: AgentStepRow) -> str:
        base = same.get(r.task if r.task in PAIRS else block.get(r.task, ""), 0.0)
        return f"{r.agent_step_cpu_us / base:.2f}" if base else ""

    return (
        Column("task", "task"),
        Column("cars", kind),
        Column("mean live", "mean_live", ".1f"),
        Column("agent-steps/s", "agent_steps_per_s", ",.0f"),
        Column("µs per agent-step", "agent_step_us", ".0f"),
        Column("CPU µs", "agent_step_cpu_us", ".0f"),
        Column("×", times),
        Column("resets", "resets"),
    )
