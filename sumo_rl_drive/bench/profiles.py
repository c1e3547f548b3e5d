"""What one environment step of training costs under each hyperparameter profile, and what
each lever of docs/algorithms/pixels-on-cpu.md saves (``sumo-rl-drive bench profiles``).

A training step is: one env step, one action of the policy, one transition into the replay
buffer, and the algorithm's gradient updates per env step (``gradient_steps / train_freq``).
Each part is timed on its own on the real task (torch on the given threads, CPU time is the
learner's and the env's alike, both in this process):

- ``env_ms``: ``learn()`` before ``learning_starts`` (env step, random action, buffer add;
  the CPU profile encodes each image here) [ms per env step];
- ``act_ms``: ``model.predict`` on one observation [ms];
- ``update_ms``: ``model.train`` over mini-batches of real transitions [ms per update].

``steps_per_s = 1000 / (env_ms + act_ms + update_ms * updates_per_step)``: the training
throughput that the parts give, without evaluations. Times are this process's CPU time
(``time.process_time``, all its threads), so that other work on a shared machine does not
inflate them; the lever "2 torch threads" is timed on the wall clock, since two threads save
wall time, not CPU time. A CPU-profile model is timed with an
encoder of random weights: the cost of a forward pass does not depend on the weights, and the
encoder's pretraining is a one-off, cached cost (its time is in each run's ``encoder.json``).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from contextlib import nullcontext
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import torch as th

from sumo_rl_drive.algos import PixelEncoder
from sumo_rl_drive.algos.common.precision import train_precision
from sumo_rl_drive.algos.common.threads import torch_threads
from sumo_rl_drive.bench.common import Column, Row
from sumo_rl_drive.envs import env_id
from sumo_rl_drive.experiments.encoders import EncoderArtifact
from sumo_rl_drive.experiments.hyperparams import load_hyperparameters, make_model

__all__ = [
    "LEVERS",
    "LEVER_COLUMNS",
    "PROFILE_COLUMNS",
    "LeverRow",
    "ProfileRow",
    "bench_levers",
    "bench_profiles",
    "measure",
    "pixel_tasks",
]


def pixel_tasks() -> list[str]:
    """The tasks that observe images (their scenario files' ``pixels``), one per family."""
    from sumo_rl_drive.experiments.distill_spec import pixel_tasks as tasks

    return tasks()


@dataclass(frozen=True)
class Cost:
    """The parts of one training step [ms] and the updates per env step."""

    env_ms: float
    act_ms: float
    update_ms: float
    updates_per_step: float
    batch_size: int

    def per_sim_step(self, repeat: int = 1) -> float:
        """Milliseconds per simulation step when each action is held ``repeat`` steps."""
        return self.env_ms + (self.act_ms + self.update_ms * self.updates_per_step) / repeat


def _random_encoder(task: str, profile: str, algo: str) -> EncoderArtifact | None:
    spec = load_hyperparameters(task, algo, profile).pretrained_encoder
    if spec is None:
        return None
    env = gym.make(env_id(task))
    channels = env.observation_space["image"].shape[0]  # type: ignore[index]
    env.close()
    th.manual_seed(0)
    state = PixelEncoder(channels, 84, 84, spec.features_dim).state_dict()
    return EncoderArtifact(state, {"random": True}, Path("random"))


def measure(
    task: str,
    algo: str,
    profile: str = "thesis",
    *,
    overrides: dict[str, Any] | None = None,
    fill: int = 300,
    updates: int = 10,
    threads: int = 1,
    precision: str = "float32",
    seed: int = 0,
    clock: str = "cpu",
) -> Cost:
    """Time the parts of a training step of ``algo`` on ``task`` under ``profile``.

    Args:
        task: a task id.
        algo: an algorithm key.
        profile: ``"thesis"``, ``"cpu"`` or a folder of hyperparameter files.
        overrides: hyperparameters replacing the file's (e.g. ``{"batch_size": 64}``).
        fill: env steps collected (and timed) before the updates [steps].
        updates: timed gradient updates (after one untimed) [updates].
        threads: torch intra-op threads while timing.
        precision: ``"float32"`` or ``"bfloat16"`` (autocast of the updates).
        seed: seed of the model and the env.
        clock: ``"cpu"`` (this process's CPU time) or ``"wall"``.
    """
    now = time.process_time if clock == "cpu" else time.perf_counter
    over = dict(overrides or {})
    batch = int(over.get("batch_size", load_hyperparameters(task, algo, profile).batch_size))
    over |= {"buffer_size": fill + 10, "learning_starts": fill + 1}
    with torch_threads(threads):
        model = make_model(
            task, algo, seed=seed, root=profile, device="cpu",
            encoder=_random_encoder(task, profile, algo), **over,
        )  # fmt: skip
        env = model.get_env()
        assert env is not None
        try:
            start = now()
            model.learn(fill)
            env_ms = (now() - start) / fill * 1000
            obs: Any = env.reset()
            model.predict(obs, deterministic=False)
            start = now()
            for _ in range(20):
                model.predict(obs, deterministic=False)
            act_ms = (now() - start) / 20 * 1000
            batch = min(batch, fill)
            context: Callable[[], Any] = (
                (lambda: train_precision("bfloat16")) if precision == "bfloat16" else nullcontext
            )
            with context():
                model.train(gradient_steps=1, batch_size=batch)
                start = now()
                model.train(gradient_steps=updates, batch_size=batch)
                update_ms = (now() - start) / updates * 1000
        finally:
            env.close()
    gradient_steps = model.gradient_steps if model.gradient_steps > 0 else 1
    train_freq: Any = model.train_freq  # a TrainFreq once the model is set up
    ratio = gradient_steps / train_freq.frequency
    return Cost(env_ms, act_ms, update_ms, ratio, batch)


@dataclass(frozen=True)
class ProfileRow(Row):
    """One (task, algorithm)'s training step under one profile."""

    DERIVED = ("steps_per_s",)

    task: str
    algo: str
    profile: str
    batch_size: int
    updates_per_step: float
    env_ms: float  # env step, buffer add (and encoding) [ms]
    act_ms: float  # one policy action [ms]
    update_ms: float  # one gradient update [ms]

    @property
    def steps_per_s(self) -> float:
        """Training env steps per second that the parts give [steps/s]."""
        step = self.env_ms + self.act_ms + self.update_ms * self.updates_per_step
        return 1000.0 / step


PROFILE_COLUMNS = (
    Column("task", "task"),
    Column("algorithm", "algo"),
    Column("profile", "profile"),
    Column("batch", "batch_size"),
    Column("updates/step", "updates_per_step", ".2f"),
    Column("env ms", "env_ms", ".2f"),
    Column("act ms", "act_ms", ".2f"),
    Column("update ms", "update_ms", ".1f"),
    Column("steps/s", "steps_per_s", ",.1f"),
)


def bench_profiles(
    tasks: Sequence[str] | None = None,
    algos: Sequence[str] = ("dqn", "double_dqn", "qrdqn", "iqn", "ddpg", "td3", "sac", "tqc"),
    profiles: Sequence[str] = ("thesis", "cpu"),
    *,
    updates: int = 10,
    threads: int = 1,
    progress: Callable[[ProfileRow], None] | None = None,
) -> list[ProfileRow]:
    """:func:`measure` of every (task, algorithm, profile), the profiles of a pair one after
    the other (``tasks``: default :func:`pixel_tasks`)."""
    rows = []
    for task in tasks if tasks is not None else pixel_tasks():
        for algo in algos:
            for profile in profiles:
                c = measure(task, algo, profile, updates=updates, threads=threads)
                row = ProfileRow(
                    task, algo, profile, c.batch_size, c.updates_per_step, c.env_ms, c.act_ms,
                    c.update_ms,
                )  # fmt: skip
                rows.append(row)
                if progress is not None:
                    progress(row)
    return rows


LEVERS: dict[str, dict[str, Any]] = {
    "thesis configuration": {},
    "batch 64": {"overrides": {"batch_size": 64}},
    "1 update per 2 env steps": {"overrides": {"train_freq": 2}},
    "random-shift augmentation": {"overrides": {"augmentation": "random_shift"}},
    "action repeat 2": {"repeat": 2},
    "bf16 autocast": {"precision": "bfloat16"},
    "2 torch threads": {"threads": 2, "clock": "wall"},
    "batch 64 + 1 update per 2 steps + repeat 2 + bf16": {
        "overrides": {"batch_size": 64, "train_freq": 2},
        "repeat": 2,
        "precision": "bfloat16",
    },
    "frozen pretrained encoder (CPU profile)": {"profile": "cpu"},
    "CPU profile + 2 torch threads": {"profile": "cpu", "threads": 2, "clock": "wall"},
}
"""The levers of docs/algorithms/pixels-on-cpu.md, alone and combined, as :func:`measure`
settings (``repeat``: action repeat, which divides the agent's costs by the steps an action is
held)."""


@dataclass(frozen=True)
class LeverRow(Row):
    """The cost of one simulation step of training with one lever (or combination)."""

    DERIVED = ("sim_steps_per_s",)

    task: str
    algo: str
    lever: str
    update_ms: float  # one gradient update [ms]
    updates_per_sim_step: float
    ms_per_sim_step: float  # everything, per simulation step [ms]
    speedup: float  # the thesis configuration's ms per step over this one's

    @property
    def sim_steps_per_s(self) -> float:
        """Simulation steps of training per second [steps/s]."""
        return 1000.0 / self.ms_per_sim_step


LEVER_COLUMNS = (
    Column("lever", "lever"),
    Column("update ms", "update_ms", ".1f"),
    Column("updates/sim step", "updates_per_sim_step", ".2f"),
    Column("ms/sim step", "ms_per_sim_step", ".1f"),
    Column("sim steps/s", "sim_steps_per_s", ",.1f"),
    Column("speed-up", "speedup", ".1f"),
)


def bench_levers(
    task: str = "LaneKeepingPixels-v0",
    algo: str = "sac",
    levers: Sequence[str] = tuple(LEVERS),
    *,
    updates: int = 10,
    progress: Callable[[LeverRow], None] | None = None,
) -> list[LeverRow]:
    """The cost per simulation step of each lever of :data:`LEVERS` on one (task, algorithm),
    against the thesis configuration measured in the same run (first)."""
    rows: list[LeverRow] = []
    base_ms: float | None = None
    for name in ("thesis configuration", *[n for n in levers if n != "thesis configuration"]):
        settings = dict(LEVERS[name])
        repeat = int(settings.pop("repeat", 1))
        cost = measure(task, algo, updates=updates, **settings)
        ms = cost.per_sim_step(repeat)
        base_ms = ms if base_ms is None else base_ms
        row = LeverRow(
            task, algo, name, cost.update_ms, cost.updates_per_step / repeat, ms, base_ms / ms
        )
        rows.append(row)
        if progress is not None:
            progress(row)
    return rows
