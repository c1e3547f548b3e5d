"""A run on a pixel task's privileged vector: an MLP policy at vector cost, evaluated,
reloaded and recorded on the same observation."""

from __future__ import annotations

import json
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from pydantic import ValidationError

from sumo_rl_drive.experiments.policy import load_run_policy
from sumo_rl_drive.experiments.record import run_driver
from sumo_rl_drive.experiments.run import PRIVILEGED_OVERRIDES, RunSpec, train_run


def test_a_privileged_run_learns_on_the_vector_and_loads_back(tmp_path: Path) -> None:
    spec = RunSpec(
        task="ObstacleAvoidance-v0", algo="sac", steps=200, eval_every=200, eval_episodes=1,
        observation="privileged", baseline=False,
        overrides={"learning_starts": 100, "batch_size": 32, "policy_kwargs": {"net_arch": [32]}},
    )  # fmt: skip
    config = spec.hyperparameters()
    assert config.policy == "MlpPolicy" and config.policy_kwargs.features_extractor_class is None
    assert config.buffer_size == PRIVILEGED_OVERRIDES["buffer_size"]
    assert config.policy_kwargs.net_arch == (32,)  # the run's own overrides win
    result = train_run(spec, tmp_path)
    assert result.final["env_steps"] == 200
    settings = (spec.folder(tmp_path) / "config.yaml").read_text()
    assert "observation: privileged" in settings
    policy = load_run_policy(spec.folder(tmp_path))
    assert policy.observation == "privileged"
    assert isinstance(policy.model.observation_space, gym.spaces.Box)
    env = gym.make("sumo_rl_drive/ObstacleAvoidance-v0", **policy.env_kwargs())
    try:
        obs, _ = env.reset(seed=0)
        assert env.action_space.contains(policy.act_fn()(obs))
    finally:
        env.close()
    driver = run_driver(spec.folder(tmp_path))
    env = driver.make_env()
    try:
        assert env.observation_space == policy.model.observation_space
    finally:
        env.close()
    data = json.loads((spec.folder(tmp_path) / "result.json").read_text())
    assert np.isfinite(data["final"]["reward_per_step"])


def test_a_vector_task_file_is_kept_and_multi_agent_is_refused() -> None:
    spec = RunSpec(task="LaneKeeping-v0", algo="sac", observation="privileged")
    assert spec.hyperparameters() == RunSpec(task="LaneKeeping-v0", algo="sac").hyperparameters()
    with pytest.raises(ValidationError, match="no privileged observation"):
        RunSpec(task="MultiAgentAdaptiveNavigation-v0", agents=2, observation="privileged")


def test_a_run_started_before_a_setting_existed_resumes(tmp_path: Path) -> None:
    """Settings added later (observation, pretrained_encoder, augmentation) read as their
    defaults in the config.yaml of a run that started without them."""
    import yaml

    spec = RunSpec(
        task="CruiseControl-v0", algo="dqn", steps=200, eval_every=200, eval_episodes=1,
        baseline=False, overrides={"learning_starts": 50, "policy_kwargs": {"net_arch": [16]}},
    )  # fmt: skip
    train_run(spec, tmp_path)
    config = spec.folder(tmp_path) / "config.yaml"
    data = yaml.safe_load(config.read_text())
    del data["run"]["observation"]
    del data["hyperparameters"]["pretrained_encoder"], data["hyperparameters"]["augmentation"]
    config.write_text(yaml.safe_dump(data))
    (spec.folder(tmp_path) / "result.json").unlink()  # as if killed after its last checkpoint
    result = train_run(spec.model_copy(update={"steps": 400}), tmp_path, resume=True)
    assert result.final["env_steps"] == 400
