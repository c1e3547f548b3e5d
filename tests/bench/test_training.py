"""sumo_rl_drive.bench.training: the learner's throughput (docs/algorithms) and a short training
run with SUMO in this process and in a worker."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium import spaces
from rich.console import Console

from sumo_rl_drive.bench.common import table
from sumo_rl_drive.bench.training import (
    RATE_COLUMNS,
    BoxToDiscreteAction,
    bench_algorithms,
    bench_training,
    main,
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


def test_bench_algorithms_rows_and_table() -> None:
    seen = []
    rows = bench_algorithms("CartPole-v1", 120, ["dqn"], threads=1, progress=seen.append)
    assert seen == rows and [(r.algo, r.env, r.steps, r.threads) for r in rows] == [
        ("dqn", "CartPole-v1", 120, 1)
    ]
    assert rows[0].steps_per_s > 0 and rows[0].as_dict()["steps_per_s"] == rows[0].steps_per_s
    console = Console(record=True, width=120)
    console.print(table("training", RATE_COLUMNS, rows))
    assert "CartPole-v1" in console.export_text()


def test_the_module_is_a_script(capsys: pytest.CaptureFixture[str]) -> None:
    main(["--env", "CartPole-v1", "--steps", "100", "--algos", "dqn", "--threads", "1"])
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "env=CartPole-v1 steps=100 torch_threads=1"
    assert lines[1].startswith("dqn ") and lines[1].endswith(" steps/s")


def test_bench_training_times_both_ways() -> None:
    row = bench_training("CruiseControl-v0", algo="dqn", steps=120, rounds=1)
    assert row.inprocess_s > 0 and row.process_s > 0 and row.ratio > 0
    assert row.as_dict()["ratio"] == row.ratio
    with pytest.raises(ValueError, match="algo"):
        bench_training(algo="ppo")
