"""Slow learning check: IQN is at least as good as QR-DQN on CruiseControl-v0 (discrete).

Both are built from their hyperparameter files (``train/CruiseControl-v0/{iqn,qrdqn}.yaml``) by
:func:`sumo_rl_drive.experiments.hyperparams.make_model`, with the same seeds and the same budget of 30,000
steps. The files' schedule is meant for runs of 10^6 steps (at their learning rate of 5e-5 neither
algorithm moves in 30,000 steps), so both get the same four short-budget overrides: learning rate
1e-3, learning from step 1,000, the target network copied every 1,000 steps and ε decayed over the
first 20 % of the run. Evaluation: the deterministic policy on the five fixed seeds of
``sumo_rl_drive.experiments.evaluation.EVAL_SEEDS``, mean reward per step (rewards are in [0, 1]; the PID
baseline reaches 0.80), averaged over three training seeds: single runs of either algorithm swing
by more than the gap between them.

The measured figures are in ``docs/algorithms/hyperparameters.md``. Run with
``pytest -m slow tests/algos/test_learning_cruise.py -s`` (about 15 minutes on two cores).
"""

from __future__ import annotations

import time
from typing import Any

import gymnasium as gym
import pytest
import torch as th
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm

from sumo_rl_drive.experiments.hyperparams import make_model
from sumo_rl_drive.experiments.evaluation import EVAL_SEEDS, EvalResult, run_episodes

TASK = "CruiseControl-v0"
STEPS = 30_000
SEEDS = (0, 1, 2)
SHORT_BUDGET: dict[str, Any] = {
    "learning_rate": 1e-3,
    "learning_starts": 1_000,
    "target_update_interval": 1_000,
    "exploration_fraction": 0.2,
}


def evaluate(model: OffPolicyAlgorithm) -> EvalResult:
    """The model's deterministic policy on the fixed evaluation seeds."""
    env = gym.make(f"sumo_rl_drive/{TASK}", action_type="discrete")
    try:
        return run_episodes(env, lambda obs: model.predict(obs, deterministic=True)[0], EVAL_SEEDS)
    finally:
        env.close()


def train_and_evaluate(algo: str, seed: int) -> tuple[EvalResult, EvalResult, float]:
    """Evaluation before and after ``STEPS`` steps of learning, and the learning time [s]."""
    model = make_model(TASK, algo, seed=seed, device="cpu", **SHORT_BUDGET)
    before = evaluate(model)
    start = time.perf_counter()
    model.learn(total_timesteps=STEPS)
    wall = time.perf_counter() - start
    train_env = model.get_env()
    assert train_env is not None
    train_env.close()
    return before, evaluate(model), wall


@pytest.mark.slow
@pytest.mark.timeout(3600)
def test_iqn_at_least_as_good_as_qrdqn_on_cruise_control() -> None:
    th.set_num_threads(1)
    means = {}
    for algo in ("qrdqn", "iqn"):
        after_seeds = []
        for seed in SEEDS:
            before, after, wall = train_and_evaluate(algo, seed)
            print(
                f"{algo} seed {seed}: mean reward per step {before.mean_reward_per_step:.4f} "
                f"untrained -> {after.mean_reward_per_step:.4f} after {STEPS} steps "
                f"({wall:.0f} s); termination rate {after.termination_rate:.2f}"
            )
            assert after.mean_reward_per_step > before.mean_reward_per_step, (
                f"{algo} seed {seed} did not learn"
            )
            after_seeds.append(after.mean_reward_per_step)
        means[algo] = sum(after_seeds) / len(after_seeds)
        print(f"{algo}: mean over seeds {SEEDS}: {means[algo]:.4f}")
    assert means["iqn"] >= means["qrdqn"]
