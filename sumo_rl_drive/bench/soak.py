"""Soak benchmark: a long run of one task with random actions and resets, watching memory.

``sumo-rl-drive bench soak`` (or ``bench --soak``) steps a task (default
AdaptiveCombinedControlPixels-v0: pixels, three stacked frames, a front vehicle) ``steps`` times
with seeded random actions, resetting after every termination or truncation, and samples the
resident set size (RSS) of this process and of its child processes (a SUMO worker, where there
is one) every ``sample_every`` steps. It reports the growth from the first sample after
``warmup`` steps (caches, JIT compilation and allocator pools fill early) to the end, the
largest value, the speed and the first error, if any. It is not a test: one million steps take
tens of minutes.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sumo_rl_drive.bench.common import Row

DEFAULT_TASK = "AdaptiveCombinedControlPixels-v0"
_PAGE = os.sysconf("SC_PAGE_SIZE") if hasattr(os, "sysconf") else 4096


def _rss_bytes(pid: int) -> int:
    """Resident set size of one process [bytes] (0 if it is gone)."""
    try:
        fields = Path(f"/proc/{pid}/statm").read_text().split()
    except OSError:
        return 0
    return int(fields[1]) * _PAGE


def _children(pid: int) -> list[int]:
    """The pids of ``pid``'s descendants (Linux ``/proc``)."""
    out: list[int] = []
    todo = [pid]
    while todo:
        p = todo.pop()
        try:
            tasks = os.listdir(f"/proc/{p}/task")
        except OSError:
            continue
        for t in tasks:
            try:
                kids = Path(f"/proc/{p}/task/{t}/children").read_text().split()
            except OSError:
                continue
            for k in kids:
                out.append(int(k))
                todo.append(int(k))
    return out


def tree_rss_mb(pid: int | None = None) -> float:
    """RSS of a process and all its descendants [MB] (this process by default)."""
    root = os.getpid() if pid is None else pid
    return sum(_rss_bytes(p) for p in [root, *_children(root)]) / 1e6


@dataclass(frozen=True)
class SoakSample(Row):
    """Memory and progress at one point of the run."""

    step: int
    episodes: int
    seconds: float  # since the run started [s]
    rss_mb: float  # this process and its children [MB]


@dataclass(frozen=True)
class SoakResult(Row):
    """What a soak run found (its row)."""

    DERIVED = ("growth_mb", "steps_per_s")

    task: str
    steps: int  # steps done (fewer than asked only after an error)
    episodes: int  # resets made, the first included
    seconds: float  # wall-clock time [s]
    start_rss_mb: float  # after the env was built and first reset [MB]
    warm_rss_mb: float  # at the first sample at or after the warm-up [MB]
    end_rss_mb: float  # at the end [MB]
    max_rss_mb: float  # largest sample [MB]
    error: str | None = None  # the first exception, as "Type: message"
    samples: list[SoakSample] = field(default_factory=list)

    @property
    def growth_mb(self) -> float:
        """RSS growth from the warm-up sample to the end [MB]."""
        return self.end_rss_mb - self.warm_rss_mb

    @property
    def steps_per_s(self) -> float:
        """Steps per second over the whole run [steps/s]."""
        return self.steps / self.seconds if self.seconds > 0 else 0.0


def soak(
    task: str = DEFAULT_TASK,
    steps: int = 1_000_000,
    seed: int = 0,
    sample_every: int = 10_000,
    warmup: int = 50_000,
    progress: Callable[[SoakSample], None] | None = None,
    **make_kwargs: Any,
) -> SoakResult:
    """Step ``task`` ``steps`` times with random actions and resets; sample the RSS.

    Args:
        task: a task id.
        steps: env steps in all, resets not counted.
        seed: the first reset's and the action generator's seed.
        sample_every: steps between RSS samples.
        warmup: growth is measured from the first sample at or after this step.
        progress: called with every sample.
        make_kwargs: passed to ``gym.make``.

    An env that cannot be built raises as ``gym.make`` does; an exception while stepping or
    resetting ends the run, and the result reports it (``error``).
    """
    import gymnasium as gym

    from sumo_rl_drive.envs import env_id
    from sumo_rl_drive.tools.fingerprint import ActionSource

    env = gym.make(env_id(task), **make_kwargs)
    actions = ActionSource(env.action_space, seed)
    t0 = time.perf_counter()
    env.reset(seed=seed)
    episodes, done, error = 1, 0, None
    start = tree_rss_mb()
    samples = [SoakSample(0, episodes, 0.0, start)]
    warm: float | None = None
    try:
        while done < steps:
            _, _, terminated, truncated, _ = env.step(actions())
            done += 1
            if terminated or truncated:
                env.reset()
                episodes += 1
            if done % sample_every == 0 or done == steps:
                sample = SoakSample(done, episodes, time.perf_counter() - t0, tree_rss_mb())
                samples.append(sample)
                if warm is None and done >= min(warmup, steps):
                    warm = sample.rss_mb
                if progress is not None:
                    progress(sample)
    except Exception as exc:  # a soak run reports its first error instead of raising it
        error = f"{type(exc).__name__}: {exc}"
    finally:
        end = tree_rss_mb()
        env.close()
    return SoakResult(
        task=task,
        steps=done,
        episodes=episodes,
        seconds=time.perf_counter() - t0,
        start_rss_mb=start,
        warm_rss_mb=start if warm is None else warm,
        end_rss_mb=end,
        max_rss_mb=max(s.rss_mb for s in samples),
        error=error,
        samples=samples,
    )


def format_sample(sample: SoakSample) -> str:
    """One progress line."""
    rate = sample.step / sample.seconds if sample.seconds > 0 else 0.0
    return (
        f"step {sample.step:,}  episodes {sample.episodes:,}  RSS {sample.rss_mb:.1f} MB  "
        f"{rate:,.0f} steps/s"
    )


def summary(result: SoakResult, goal_mb: float = 50.0) -> str:
    """The result in a few lines, with the verdict against the growth goal [MB]."""
    ok = result.error is None and result.growth_mb < goal_mb
    lines = [
        f"{result.task}: {result.steps:,} steps, {result.episodes:,} episodes in "
        f"{result.seconds / 60:.1f} min ({result.steps_per_s:,.0f} steps/s)",
        f"RSS: {result.start_rss_mb:.1f} MB after the first reset, {result.warm_rss_mb:.1f} MB "
        f"after the warm-up, {result.end_rss_mb:.1f} MB at the end (max {result.max_rss_mb:.1f})",
        f"growth after the warm-up: {result.growth_mb:+.1f} MB (goal < {goal_mb:g} MB); "
        f"error: {result.error or 'none'}; {'PASS' if ok else 'FAIL'}",
    ]
    return "\n".join(lines)
