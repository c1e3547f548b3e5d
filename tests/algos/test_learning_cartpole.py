"""Learning checks (slow): DoubleDQN and IQN solve CartPole-v1 within 50,000 steps.

Hyperparameters: rl-zoo3's tuned CartPole-v1 settings for DQN (``hyperparams/dqn.yml``), which
rl-zoo3 also uses for QR-DQN (with ``n_quantiles=10``); IQN keeps its own m = m' = 64, m~ = 32.
Success: the best evaluation (10 deterministic episodes every 5,000 steps) reaches a mean return of
at least 450. Run with ``pytest -m slow tests/algos/test_learning_cartpole.py -s``.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.callbacks import EvalCallback
from stable_baselines3.common.monitor import Monitor

from sumo_rl_drive.algos import IQN, DoubleDQN

RL_ZOO3_CARTPOLE_DQN: dict[str, Any] = dict(
    learning_rate=2.3e-3,
    batch_size=64,
    buffer_size=100_000,
    learning_starts=1_000,
    gamma=0.99,
    target_update_interval=10,
    train_freq=256,
    gradient_steps=128,
    exploration_fraction=0.16,
    exploration_final_eps=0.04,
    policy_kwargs=dict(net_arch=[256, 256]),
)
TOTAL_STEPS = 50_000


def train_and_evaluate(algo: Any, seed: int, log_path: Path) -> list[float]:
    """Train for ``TOTAL_STEPS`` and return the mean evaluation return at each evaluation."""
    eval_env = Monitor(gym.make("CartPole-v1"))
    # EvalCallback keeps its evaluation history only when it has a log_path.
    callback = EvalCallback(
        eval_env,
        n_eval_episodes=10,
        eval_freq=5_000,
        log_path=str(log_path),
        deterministic=True,
        verbose=0,
    )
    model = algo("MlpPolicy", "CartPole-v1", seed=seed, device="cpu", **RL_ZOO3_CARTPOLE_DQN)
    start = time.perf_counter()
    model.learn(TOTAL_STEPS, callback=callback)
    elapsed = time.perf_counter() - start
    means = [float(np.mean(r)) for r in callback.evaluations_results]
    print(
        f"{algo.__name__} seed={seed} wall={elapsed:.0f}s "
        f"eval means every 5k steps: {[round(m, 1) for m in means]}"
    )
    return means


@pytest.mark.slow
@pytest.mark.timeout(3600)
@pytest.mark.parametrize("algo", [DoubleDQN, IQN], ids=["DoubleDQN", "IQN"])
def test_solves_cartpole_within_50k_steps(algo: Any, tmp_path: Path) -> None:
    means = train_and_evaluate(algo, seed=0, log_path=tmp_path)
    assert len(means) == TOTAL_STEPS // 5_000
    assert max(means) >= 450, f"best mean evaluation return {max(means):.1f} < 450"
