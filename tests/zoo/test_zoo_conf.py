"""The rl-zoo3 files train/zoo/<algo>.yml: generated with train/<task>/<algo>.yaml, and read by
rl-zoo3's own ExperimentManager into the model our runner builds from our file."""

from __future__ import annotations

import argparse
import functools
import importlib.util
import inspect
import sys
from pathlib import Path
from types import ModuleType
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
import yaml

pytest.importorskip("rl_zoo3", reason="the zoo extra is not installed")

from rl_zoo3.exp_manager import ExperimentManager
from stable_baselines3.common.noise import NormalActionNoise

from sumo_rl_drive.algos import ALGORITHMS
from sumo_rl_drive.envs import ENVS, NAMESPACE
from sumo_rl_drive.experiments.hyperparams import load_hyperparameters, train_dir
from sumo_rl_drive.experiments.run import DEFAULT_STEPS
from sumo_rl_drive.zoo import register, zoo_conf_path
from tests.helpers import REPO


@functools.cache
def _generator() -> ModuleType:
    spec = importlib.util.spec_from_file_location(
        "train_generate_zoo", REPO / "train" / "generate.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


@functools.cache
def _action_space(task: str, action_type: str) -> gym.Space[Any]:
    env = gym.make(f"{NAMESPACE}/{task}", action_type=action_type)  # no SUMO until reset
    try:
        return env.action_space
    finally:
        env.close()


@functools.cache
def _pixels(task: str) -> bool:
    env = gym.make(f"{NAMESPACE}/{task}")
    try:
        return isinstance(env.observation_space, gym.spaces.Dict)
    finally:
        env.close()


class _Spaces:
    """What our config and rl-zoo3's noise read of an env: its action space."""

    def __init__(self, action_space: gym.Space[Any]) -> None:
        self.action_space = action_space


def test_the_generator_reproduces_the_committed_zoo_files() -> None:
    expected = _generator().render_zoo_all()
    assert sorted(expected) == sorted(Path("zoo") / f"{a}.yml" for a in ALGORITHMS)
    stale = [str(rel) for rel, text in expected.items() if (train_dir() / rel).read_text() != text]
    assert not stale, f"rerun python train/generate.py: {stale}"


def test_every_algorithm_file_holds_every_task() -> None:
    for algo in ALGORITHMS:
        data = yaml.safe_load(zoo_conf_path(algo).read_text())
        assert list(data) == [f"{NAMESPACE}/{task}" for task in ENVS], algo
        assert {hp["n_timesteps"] for hp in data.values()} == {DEFAULT_STEPS}


def _zoo_model_kwargs(task: str, algo: str, tmp: Path) -> tuple[ExperimentManager, dict[str, Any]]:
    """What rl-zoo3's ExperimentManager passes to the algorithm's constructor for our file."""
    manager = ExperimentManager(
        argparse.Namespace(), algo, f"{NAMESPACE}/{task}", str(tmp), config=str(zoo_conf_path(algo))
    )
    hyperparams, saved = manager.read_hyperparameters()
    hyperparams, *_ = manager._preprocess_hyperparams(hyperparams)
    action_space = _action_space(task, manager.env_kwargs["action_type"])
    hyperparams = manager._preprocess_action_noise(hyperparams, saved, _Spaces(action_space))
    return manager, hyperparams


def _defaults(cls: type) -> dict[str, Any]:
    """The keyword defaults of a class's constructor."""
    return {
        name: p.default
        for name, p in inspect.signature(cls.__init__).parameters.items()  # type: ignore[misc]
        if p.default is not inspect.Parameter.empty
    }


@pytest.mark.parametrize("algo", list(ALGORITHMS))
def test_rl_zoo3_builds_the_model_our_file_gives(algo: str, tmp_path: Path) -> None:
    register()
    cls = ALGORITHMS[algo]
    defaults = _defaults(cls)
    for task in ENVS:
        ours = load_hyperparameters(task, algo)
        manager, zoo = _zoo_model_kwargs(task, algo, tmp_path)
        where = f"{task} {algo}"
        assert manager.env_kwargs == {"action_type": ours.action_type}, where
        assert manager.n_timesteps == DEFAULT_STEPS
        assert manager.normalize == ours.normalize_observations, where
        if ours.normalize_observations:
            expected = {"norm_obs": True, "norm_reward": False}
            expected |= {"norm_obs_keys": ["vector"]} if _pixels(task) else {}
            assert manager.normalize_kwargs == expected | {"gamma": ours.gamma}, where
        kwargs = ours.algorithm_kwargs(_Spaces(_action_space(task, ours.action_type)))
        assert zoo.pop("policy") == ours.policy_class(), where
        policy = ours.policy_class()
        policy_cls = cls.policy_aliases[policy] if isinstance(policy, str) else policy
        own_policy_kwargs = kwargs.pop("policy_kwargs")
        for key, value in zoo.pop("policy_kwargs").items():
            assert own_policy_kwargs.pop(key) == value, f"{where}: policy_kwargs.{key}"
        policy_defaults = _defaults(policy_cls)
        for key, value in own_policy_kwargs.items():
            default = policy_defaults[key]
            # IQNPolicy's state_net_arch=None is no layer, as our file's []
            same = default == value or (default is None and value == [])
            assert same, f"{where}: policy_kwargs.{key} = {value}, {policy_cls.__name__} default"
        if "learning_rate" in zoo:
            assert zoo.pop("learning_rate")(1.0) == kwargs.pop("learning_rate"), where
        if "action_noise" in zoo or "action_noise" in kwargs:
            noise, own = zoo.pop("action_noise"), kwargs.pop("action_noise")
            assert isinstance(noise, NormalActionNoise) and isinstance(own, NormalActionNoise)
            assert np.array_equal(noise._sigma, own._sigma), where
            assert np.array_equal(noise._mu, own._mu), where
        for key, value in zoo.items():
            assert kwargs.pop(key) == value, f"{where}: {key}"
        # what the zoo file leaves out is the class's default, as our model's value
        for key, value in kwargs.items():
            assert defaults[key] == value, f"{where}: {key} = {value}, {cls.__name__} default"


def test_the_evaluation_env_takes_the_files_env_kwargs(tmp_path: Path) -> None:
    from sumo_rl_drive.zoo.manager import ExperimentManager as OurManager

    for cli_eval_kwargs in (None, {"max_episode_steps": 30}):
        manager = OurManager(
            argparse.Namespace(),
            "iqn",
            f"{NAMESPACE}/CruiseControl-v0",
            str(tmp_path),
            eval_env_kwargs=cli_eval_kwargs,
            config=str(zoo_conf_path("iqn")),
        )
        hyperparams, _ = manager.read_hyperparameters()
        manager._preprocess_hyperparams(hyperparams)
        assert manager.eval_env_kwargs == {"action_type": "discrete", **(cli_eval_kwargs or {})}
        env = manager.create_envs(1, eval_env=True)  # no SUMO until the first reset
        try:
            assert isinstance(env.action_space, gym.spaces.Discrete)
        finally:
            env.close()
