"""What ``sumo-rl-drive zoo`` hands to rl-zoo3, and the search helpers (no training here)."""

from __future__ import annotations

from pathlib import Path

import pytest

pytest.importorskip("rl_zoo3", reason="the zoo extra is not installed")

import optuna
import rl_zoo3
import rl_zoo3.hyperparams_opt as opt
import rl_zoo3.train

from sumo_rl_drive.algos import ALGORITHMS
from sumo_rl_drive.zoo import ZooArgumentError, register, zoo_argv, zoo_conf_path
from sumo_rl_drive.zoo.manager import ExperimentManager, merged_policy_kwargs
from sumo_rl_drive.zoo.samplers import CpuSizedTrial, convert_iqn_params, split_iqn_net_arch


def test_task_ids_get_their_namespace_and_our_file() -> None:
    argv = zoo_argv(
        "train", ["--algo", "iqn", "--env", "CruiseControl-v0", "-n", "10"], zoo_conf_path
    )
    assert argv == [
        "--algo", "iqn", "--env", "sumo_rl_drive/CruiseControl-v0", "-n", "10",
        "--conf-file", str(zoo_conf_path("iqn")),
    ]  # fmt: skip
    assert zoo_conf_path("iqn").is_file()
    assert zoo_argv("enjoy", ["--env=LaneKeeping-v0"], zoo_conf_path) == [
        "--env=sumo_rl_drive/LaneKeeping-v0"
    ]


def test_given_arguments_are_kept() -> None:
    args = [
        "--algo",
        "sac",
        "--env",
        "CartPole-v1",
        "-conf",
        "mine.yml",
        "--optimize-hyperparameters",
    ]
    assert zoo_argv("optimize", args, zoo_conf_path) == args
    # an algorithm we have no file for runs on rl-zoo3's own files
    assert zoo_argv("train", ["--algo", "ppo"], zoo_conf_path) == ["--algo", "ppo"]
    assert (
        zoo_argv("optimize", ["--algo", "ppo"], zoo_conf_path)[-1] == "--optimize-hyperparameters"
    )
    with pytest.raises(ZooArgumentError, match="known commands: train, enjoy, optimize"):
        zoo_argv("plot", [], zoo_conf_path)


def test_register_adds_our_algorithms(tmp_path: Path) -> None:
    register()
    register()  # idempotent
    for key, cls in ALGORITHMS.items():
        assert rl_zoo3.ALGOS[key] is cls
        assert key in opt.HYPERPARAMS_SAMPLER and key in opt.HYPERPARAMS_CONVERTER
    assert rl_zoo3.train.ExperimentManager is ExperimentManager


def test_iqn_search_splits_the_network_as_our_files() -> None:
    sampled = {"one_minus_gamma": 0.01, "batch_size_pow": 5, "learning_rate": 1e-3}
    sampled |= {"train_freq": 4, "subsample_steps": 2, "exploration_final_eps": 0.05}
    sampled |= {"exploration_fraction": 0.2, "target_update_interval": 500, "net_arch": "big"}
    settings = convert_iqn_params(sampled)
    assert settings["policy_kwargs"] == {"state_net_arch": [400], "net_arch": [300]}
    assert settings["batch_size"] == 32 and settings["gradient_steps"] == 2
    assert split_iqn_net_arch({"policy_kwargs": {"net_arch": [64]}}) == {
        "policy_kwargs": {"net_arch": [64]}
    }


def test_a_trial_keeps_the_files_extractor() -> None:
    base = {"net_arch": [256, 256], "features_extractor_class": "ImageVectorExtractor"}
    sampled = {"gamma": 0.9, "policy_kwargs": {"net_arch": [64, 64]}}
    assert merged_policy_kwargs(base, sampled) == {
        "gamma": 0.9,
        "policy_kwargs": {"net_arch": [64, 64], "features_extractor_class": "ImageVectorExtractor"},
    }
    assert merged_policy_kwargs(base, {"gamma": 0.9}) == {"gamma": 0.9}


def test_cpu_sized_search_space() -> None:
    study = optuna.create_study(sampler=optuna.samplers.RandomSampler(seed=0))
    for _ in range(20):
        trial = CpuSizedTrial(study.ask())
        assert 4 <= trial.suggest_int("batch_size_pow", 2, 11) <= 8
        assert trial.suggest_categorical("net_arch", ["small", "medium", "big"]) != "big"
        assert 1 <= trial.suggest_int("train_freq", 1, 10) <= 10  # not limited
