"""Evaluation (thesis 4.1): fixed-seed episodes of a policy, metrics as in docs/experiments/runs.md.

Every evaluation runs one episode per seed of a fixed list (:func:`eval_seeds`) with the
deterministic policy, and reports per episode the return, the length, whether it ended by
termination, truncation or success, and over all episodes the mean return, the reward per step
(the sum of rewards divided by the sum of lengths), the termination rate and the success rate.
A navigation episode that reaches its target ends ``terminated`` with ``info["is_success"]``; it
counts as a success, not as a termination.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from typing import Any

import gymnasium as gym
import numpy as np

from sumo_rl_drive.envs import env_id
from sumo_rl_drive.errors import ConfigError

EVAL_SEED_START = 1000
"""First environment seed of the evaluation episodes (training seeds are small integers, so
evaluation episodes are never training episodes of the same seed)."""


def eval_seeds(n: int) -> tuple[int, ...]:
    """The fixed environment seeds s_1..s_n of ``n`` evaluation episodes: 1000, 1001, ..."""
    if n < 1:
        raise ConfigError(f"the number of evaluation episodes must be at least 1, got {n}")
    return tuple(range(EVAL_SEED_START, EVAL_SEED_START + n))


EVAL_SEEDS = eval_seeds(5)
"""The default five evaluation seeds."""


@dataclass(frozen=True)
class EpisodeResult:
    """One evaluation episode."""

    seed: int
    episode_return: float
    length: int
    terminated: bool
    truncated: bool
    success: bool

    @property
    def failed(self) -> bool:
        """Ended by termination that is not a success (a collision, leaving the road)."""
        return self.terminated and not self.success


@dataclass(frozen=True)
class EvalResult:
    """Evaluation over fixed-seed episodes."""

    episodes: int
    mean_reward_per_step: float
    termination_rate: float
    mean_return: float
    mean_length: float
    success_rate: float
    details: tuple[EpisodeResult, ...] = ()

    @property
    def returns(self) -> list[float]:
        return [e.episode_return for e in self.details]

    @property
    def lengths(self) -> list[int]:
        return [e.length for e in self.details]

    @classmethod
    def from_episodes(cls, episodes: Sequence[EpisodeResult]) -> EvalResult:
        """Aggregate per-episode results (the metrics of docs/experiments/runs.md)."""
        if not episodes:
            raise ValueError("an evaluation needs at least one episode")
        returns = np.array([e.episode_return for e in episodes], dtype=np.float64)
        lengths = np.array([e.length for e in episodes], dtype=np.float64)
        n = len(episodes)
        return cls(
            episodes=n,
            mean_reward_per_step=float(returns.sum() / max(lengths.sum(), 1.0)),
            termination_rate=sum(e.failed for e in episodes) / n,
            mean_return=float(returns.mean()),
            mean_length=float(lengths.mean()),
            success_rate=sum(e.success for e in episodes) / n,
            details=tuple(episodes),
        )

    def summary(self) -> dict[str, float | int]:
        """The aggregate metrics as a flat dict (no per-episode details)."""
        out = asdict(self)
        out.pop("details")
        return out


def run_episodes(
    env: gym.Env[Any, Any],
    act: Callable[[Any], Any],
    seeds: Sequence[int] = EVAL_SEEDS,
    on_reset: Callable[[], None] | None = None,
) -> EvalResult:
    """Run one episode per seed with ``act(obs) -> action`` and aggregate the results.

    Args:
        env: the env (reset with each seed in turn).
        act: the policy.
        seeds: the environment seeds, one episode each.
        on_reset: called after each reset (a baseline controller resets its own state here).
    """
    results = []
    for seed in seeds:
        obs, _ = env.reset(seed=int(seed))
        if on_reset is not None:
            on_reset()
        total, steps, term, trunc = 0.0, 0, False, False
        info: dict[str, Any] = {}
        while not (term or trunc):
            obs, r, term, trunc, info = env.step(act(obs))
            total += float(r)
            steps += int(info.get("sim_steps", 1))
        success = bool(info.get("is_success", False))
        results.append(EpisodeResult(int(seed), total, steps, bool(term), bool(trunc), success))
    return EvalResult.from_episodes(results)


def is_discrete_model(model: Any) -> bool:
    """Whether an SB3 model acts on a discrete action space (the relative-control variant)."""
    return isinstance(model.action_space, gym.spaces.Discrete)


def make_eval_env(
    task: str, action_type: str = "continuous", in_worker: bool | None = False, **kwargs: Any
) -> gym.Env[Any, Any]:
    """The env an evaluation runs on: the task with the given action type.

    ``in_worker``: True puts all of it in a worker process
    (:class:`~sumo_rl_drive.vector.worker_env.WorkerEnv`); None (what a training run uses beside its
    training env, which holds this process's SUMO) does so for a task whose car has a SUMO
    twin, and keeps the env here otherwise (its SUMO then in a worker, asked nothing per step).
    """
    if in_worker is None:
        from sumo_rl_drive.vector.batched import is_solo

        in_worker = not is_solo(task, {"action_type": action_type, **kwargs})
    if in_worker:
        from sumo_rl_drive.vector.worker_env import WorkerEnv

        return WorkerEnv(env_id(task), action_type=action_type, **kwargs)
    return gym.make(env_id(task), action_type=action_type, **kwargs)


def policy_act(model: Any, normalizer: Any | None = None) -> Callable[[Any], Any]:
    """The deterministic policy of an SB3 model as ``act(obs) -> action`` for one env.

    Observations are scaled first by ``normalizer`` (a ``VecNormalize``), or by the model's own
    when it trains on one (``normalize_observations`` in its hyperparameter file).
    """
    norm = normalizer if normalizer is not None else model.get_vec_normalize_env()
    if norm is None:
        return lambda obs: model.predict(obs, deterministic=True)[0]
    return lambda obs: model.predict(norm.normalize_obs(obs), deterministic=True)[0]


def evaluate_model(
    model: Any,
    task: str,
    seeds: Sequence[int] = EVAL_SEEDS,
    env: gym.Env[Any, Any] | None = None,
    normalizer: Any | None = None,
) -> EvalResult:
    """The deterministic policy of an SB3 model on fixed-seed episodes.

    A model with a discrete action space is evaluated on the task's discrete, relative-control
    variant. ``env`` (kept open by the caller) is used when given, else one is made and closed.
    ``normalizer``: the observation statistics of a model trained with
    ``normalize_observations`` (see :func:`policy_act`).
    """
    own = env is None
    if env is None:
        env = make_eval_env(task, "discrete" if is_discrete_model(model) else "continuous")
    try:
        return run_episodes(env, policy_act(model, normalizer), seeds)
    finally:
        if own:
            env.close()


def evaluate_baseline(
    task: str, seeds: Sequence[int] = EVAL_SEEDS, scenario: str | os.PathLike[str] | None = None
) -> EvalResult:
    """The task's classical reference controller on the same fixed-seed episodes (of
    ``scenario`` where a file replaces the task's own)."""
    from sumo_rl_drive.baselines import make_baseline

    extra: dict[str, Any] = {} if scenario is None else {"scenario": scenario}
    env = gym.make(env_id(task), **extra)
    baseline = make_baseline(task)
    try:
        return run_episodes(
            env, lambda obs: baseline.act(env), seeds, on_reset=lambda: baseline.reset(env)
        )
    finally:
        env.close()


__all__ = [
    "EVAL_SEEDS",
    "EVAL_SEED_START",
    "EpisodeResult",
    "EvalResult",
    "eval_seeds",
    "evaluate_baseline",
    "evaluate_model",
    "is_discrete_model",
    "make_eval_env",
    "policy_act",
    "run_episodes",
]
