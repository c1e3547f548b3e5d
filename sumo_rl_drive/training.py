"""Training and evaluation: the main job behind ``make train`` and ``sumo-rl-drive train``."""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from sumo_rl_drive.envs import NAMESPACE

EVAL_SEEDS = (1000, 1001, 1002, 1003, 1004)


@dataclass(frozen=True)
class EvalResult:
    """Evaluation over fixed-seed episodes (a successful navigation episode ends terminated but
    counts as a success, not as a termination)."""

    episodes: int
    mean_reward_per_step: float
    termination_rate: float
    mean_return: float
    mean_length: float
    success_rate: float = 0.0
    returns: list[float] = field(default_factory=list)
    lengths: list[int] = field(default_factory=list)


def env_id(task: str) -> str:
    return task if "/" in task else f"{NAMESPACE}/{task}"


def run_episodes(
    env: gym.Env[Any, Any],
    act: Callable[[Any], Any],
    seeds: Sequence[int] = EVAL_SEEDS,
    on_reset: Callable[[], None] | None = None,
) -> EvalResult:
    """Run one episode per seed with ``act(obs) -> action``."""
    returns, lengths, terminated, succeeded = [], [], 0, 0
    for seed in seeds:
        obs, _ = env.reset(seed=int(seed))
        if on_reset is not None:
            on_reset()
        total, steps, term, trunc = 0.0, 0, False, False
        info: dict[str, Any] = {}
        while not (term or trunc):
            obs, r, term, trunc, info = env.step(act(obs))
            total += float(r)
            steps += 1
        returns.append(total)
        lengths.append(steps)
        success = bool(info.get("is_success", False))
        succeeded += int(success)
        terminated += int(term and not success)
    return EvalResult(
        episodes=len(seeds),
        mean_reward_per_step=float(np.sum(returns) / np.sum(lengths)),
        termination_rate=terminated / len(seeds),
        mean_return=float(np.mean(returns)),
        mean_length=float(np.mean(lengths)),
        success_rate=succeeded / len(seeds),
        returns=returns,
        lengths=lengths,
    )


def evaluate_model(model: Any, task: str, seeds: Sequence[int] = EVAL_SEEDS) -> EvalResult:
    """Deterministic policy of an SB3 model on fixed-seed episodes (a model with a discrete
    action space is evaluated on the task's discrete, relative-control variant)."""
    from gymnasium import spaces

    discrete = isinstance(model.action_space, spaces.Discrete)
    env = gym.make(env_id(task), action_type="discrete" if discrete else "continuous")
    try:
        return run_episodes(env, lambda obs: model.predict(obs, deterministic=True)[0], seeds)
    finally:
        env.close()


def evaluate_baseline(task: str, seeds: Sequence[int] = EVAL_SEEDS) -> EvalResult:
    """The task's classical reference controller on the same fixed-seed episodes."""
    from sumo_rl_drive.baselines import make_baseline

    env = gym.make(env_id(task))
    baseline = make_baseline(task)
    try:
        return run_episodes(
            env, lambda obs: baseline.act(env), seeds, on_reset=lambda: baseline.reset(env)
        )
    finally:
        env.close()


@dataclass(frozen=True)
class SACSettings:
    """SAC hyperparameters (thesis table 4.1 where it gives them, SB3 defaults elsewhere)."""

    learning_rate: float = 3e-4
    buffer_size: int = 300_000
    learning_starts: int = 2_000
    batch_size: int = 256
    tau: float = 0.005
    gamma: float = 0.99
    train_freq: int = 1
    gradient_steps: int = 1
    net_arch: tuple[int, ...] = (256, 256)


@dataclass(frozen=True)
class TrainResult:
    task: str
    algo: str
    steps: int
    seed: int
    wall_s: float
    model_path: str
    evaluation: EvalResult
    baseline: EvalResult | None


def train(
    task: str = "LaneKeeping-v0",
    steps: int = 50_000,
    seed: int = 0,
    out_dir: Path = Path("runs"),
    progress: bool = True,
    evaluate: bool = True,
    settings: SACSettings | None = None,
) -> TrainResult:
    """Train SAC on ``task`` for ``steps`` environment steps, save, evaluate beside the
    baseline controller. Uses one torch thread (small networks: more threads only contend)."""
    import torch
    from stable_baselines3 import SAC
    from stable_baselines3.common.monitor import Monitor

    torch.set_num_threads(1)
    s = settings or SACSettings()
    run_dir = Path(out_dir) / f"{task.split('/')[-1]}_sac_seed{seed}"
    run_dir.mkdir(parents=True, exist_ok=True)
    env = Monitor(gym.make(env_id(task)), str(run_dir / "monitor.csv"))
    model = SAC(
        "MlpPolicy",
        env,
        learning_rate=s.learning_rate,
        buffer_size=s.buffer_size,
        learning_starts=s.learning_starts,
        batch_size=s.batch_size,
        tau=s.tau,
        gamma=s.gamma,
        train_freq=s.train_freq,
        gradient_steps=s.gradient_steps,
        policy_kwargs={"net_arch": list(s.net_arch)},
        seed=seed,
        device="cpu",
        verbose=0,
    )
    t0 = time.perf_counter()
    model.learn(total_timesteps=steps, progress_bar=progress)
    wall = time.perf_counter() - t0
    path = run_dir / "model.zip"
    model.save(path)
    env.close()
    evaluation = evaluate_model(model, task) if evaluate else EvalResult(0, 0.0, 0.0, 0.0, 0.0)
    baseline = evaluate_baseline(task) if evaluate else None
    result = TrainResult(task, "sac", steps, seed, wall, str(path), evaluation, baseline)
    (run_dir / "result.json").write_text(json.dumps(asdict(result), indent=2))
    return result
