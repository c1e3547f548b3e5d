"""sumo_rl_drive.bench.algos: the throughput measurement used for docs/algorithms."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium import spaces

from sumo_rl_drive.bench.algos import (
    BoxToDiscreteAction,
    make_bench_env,
    measure_train_steps_per_second,
)


def test_box_to_discrete_bins() -> None:
    env = BoxToDiscreteAction(gym.make("CartPole-v1"))
    assert isinstance(env.action_space, spaces.Box) and env.action_space.shape == (1,)
    assert [env.action(np.array([a])) for a in (-1.0, -0.01, 0.0, 0.99, 1.0, 5.0)] == [
        0,
        0,
        1,
        1,
        1,
        1,
    ]
    with pytest.raises(TypeError):
        BoxToDiscreteAction(gym.make("Pendulum-v1"))


def test_make_bench_env_adapts_only_continuous_algorithms() -> None:
    assert isinstance(make_bench_env("sac", "CartPole-v1").action_space, spaces.Box)
    assert isinstance(make_bench_env("iqn", "CartPole-v1").action_space, spaces.Discrete)
    assert isinstance(make_bench_env("td3", "Pendulum-v1").action_space, spaces.Box)


@pytest.mark.parametrize("name", ["double_dqn", "tqc"])
def test_measure_returns_positive_rate(name: str) -> None:
    rate = measure_train_steps_per_second(
        name, "CartPole-v1", 150, learning_starts=50, hyperparams=dict(batch_size=8)
    )
    assert np.isfinite(rate) and rate > 0


def test_measure_rejects_unknown_algorithm() -> None:
    with pytest.raises(KeyError):
        measure_train_steps_per_second("PPO", "CartPole-v1", 10)
