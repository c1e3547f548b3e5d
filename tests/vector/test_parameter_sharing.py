"""Parameter-shared training: the VecEnv adapter on a real simulation, a short SB3 run
through the experiment runner, and the run settings a multi-agent task takes."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from pydantic import ValidationError

from sumo_rl_drive.experiments.run import RunSpec, train_run
from sumo_rl_drive.experiments.runfiles import read_csv
from sumo_rl_drive.multiagent import parallel_env
from sumo_rl_drive.vector.parameter_sharing import ParameterSharingVecEnv

ACC = "MultiAgentAdaptiveCombinedControl-v0"


def test_one_slot_per_car_and_every_car_ends_when_one_does() -> None:
    env = parallel_env(ACC, n_agents=3)
    venv = ParameterSharingVecEnv(env, seed=4)
    obs = venv.reset()
    assert venv.num_envs == 3 and obs.shape == (3, 10)
    first = obs.copy()
    rng = np.random.default_rng(0)
    total, steps = np.zeros(3), 0
    while steps < 3000:
        obs, rewards, dones, infos = venv.step(rng.uniform(-1, 1, (3, 2)).astype(np.float32))
        total += rewards
        steps += 1
        if dones.any():
            break
    assert dones.all()  # one car ended: every slot's episode ends
    for i, info in enumerate(infos):
        assert info["episode"]["l"] == steps
        assert info["episode"]["r"] == pytest.approx(total[i], abs=1e-3)
        assert info["terminal_observation"].shape == (10,)
    truncated = [info["TimeLimit.truncated"] for info in infos]
    ended = [i for i, t in enumerate(truncated) if not t]
    assert ended and len(ended) < 3  # the car(s) that ended: terminated, not truncated
    for i in ended:  # ended by the env: off its lane or a collision
        assert abs(infos[i]["offset"]) > 1.62 or infos[i]["collision"] != "none"
    assert True in truncated  # the others are cut short: truncated, SB3 bootstraps
    assert obs.shape == (3, 10) and env.steps == 0  # a new episode began
    assert np.allclose(obs[:, 4], 0.0) and np.allclose(first[:, 4], 0.0)  # at rest again
    venv.close()


def test_sac_trains_one_policy_for_every_car_through_the_runner(tmp_path: Path) -> None:
    spec = RunSpec(
        task=ACC, agents=2, algo="sac", steps=240, eval_every=120, eval_episodes=1,
        overrides={"learning_starts": 40, "batch_size": 32}, baseline=False,
    )  # fmt: skip
    result = train_run(spec, tmp_path, progress=False)
    assert result.steps == 240  # agent-steps: 120 env steps of 2 cars
    rows = read_csv(spec.folder(tmp_path) / "evaluations.csv")
    assert [int(r["env_steps"]) for r in rows] == [0, 120, 240]
    assert all(int(r["episodes"]) == 2 for r in rows)  # each car's episode is one


def test_run_settings_of_multi_agent_tasks() -> None:
    with pytest.raises(ValidationError, match="multi-agent task: give the number of cars"):
        RunSpec(task=ACC)
    with pytest.raises(ValidationError, match="single-agent task: it takes no number of cars"):
        RunSpec(task="LaneKeeping-v0", agents=2)
    with pytest.raises(ValidationError, match="trains in one env"):
        RunSpec(task=ACC, agents=2, n_envs=2)
    spec = RunSpec(task=ACC, agents=4)
    assert spec.hyperparameter_task == "AdaptiveCombinedControl-v0"
    assert spec.hyperparameters() == RunSpec(task="AdaptiveCombinedControl-v0").hyperparameters()


def test_train_cli_needs_agents_for_a_multi_agent_task(tmp_path: Path) -> None:
    import subprocess
    import sys

    cli = [sys.executable, "-m", "sumo_rl_drive.cli", "train", "--out", str(tmp_path)]
    for extra, message in (
        (["--task", ACC], "multi-agent task: give the number of cars"),
        (["--task", "LaneKeeping-v0", "--agents", "2"], "single-agent task"),
    ):
        done = subprocess.run([*cli, *extra], capture_output=True, text=True, timeout=300)
        assert done.returncode != 0
        assert message in done.stderr + done.stdout
        assert "Traceback" not in done.stderr
