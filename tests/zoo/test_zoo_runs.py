"""Smoke runs through rl-zoo3's own train, enjoy and optimize: SAC and IQN on a vector and a
pixel task, and a search of 2 trials, through ``sumo_rl_drive.zoo.run``, the console script's
``sumo-rl-drive zoo`` and (SAC) rl-zoo3's own modules with our file. Each runs as a user's
plain script (no main guard) in its own process: one SUMO per process."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

pytest.importorskip("rl_zoo3", reason="the zoo extra is not installed")

import optuna
from stable_baselines3.common.monitor import load_results

from sumo_rl_drive.algos import ALGORITHMS, ImageVectorExtractor
from sumo_rl_drive.envs import ENVS, NAMESPACE
from sumo_rl_drive.zoo import zoo_conf_path
from tests.helpers import REPO


def _line(mode: str, command: list[str]) -> str:
    """One call of a zoo command: through ``sumo_rl_drive.zoo.run`` (``run``), the console
    script's ``main`` (``cli``), or rl-zoo3's own module with our files (``plain``)."""
    if mode == "run":
        return f"from sumo_rl_drive.zoo import run; run({command[0]!r}, {command[1:]!r})"
    if mode == "cli":
        return f"from sumo_rl_drive.cli import main; assert main({['zoo', *command]!r}) == 0"
    module = "enjoy" if command[0] == "enjoy" else "train"
    args = [a if a not in ENVS else f"{NAMESPACE}/{a}" for a in command[1:]]
    args += ["--gym-packages", "sumo_rl_drive"]
    if module == "train":
        args += ["--conf-file", str(zoo_conf_path(command[command.index("--algo") + 1]))]
    return (
        f"import sys, rl_zoo3.{module} as m; sys.argv = ['rl_zoo3.{module}', *{args!r}]; "
        f"m.{module}()"
    )


def _script(cwd: Path, mode: str, *commands: list[str]) -> str:
    """Run the zoo commands one after the other in one fresh process, as a plain script."""
    code = "\n".join(_line(mode, command) for command in commands)
    env = {**os.environ, "PYTHONPATH": str(REPO), "MPLBACKEND": "Agg"}
    proc = subprocess.run(
        [sys.executable, "-c", code],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc.stdout


def _run_folder(logs: Path, algo: str, task: str) -> Path:
    folder = logs / algo / f"sumo_rl_drive-{task}_1"
    assert folder.is_dir(), sorted(str(p) for p in logs.rglob("*"))
    return folder


def _train_and_enjoy(
    tmp_path: Path,
    algo: str,
    task: str,
    steps: int,
    params: list[str],
    eval_freq: int,
    mode: str = "run",
) -> tuple[Path, str]:
    common = ["--algo", algo, "--env", task, "--num-threads", "1"]
    train = ["train", *common, "-n", str(steps), "-f", "logs", "--seed", "3"]
    train += ["--eval-freq", str(eval_freq), "--eval-episodes", "1"]
    train += ["--eval-env-kwargs", "max_episode_steps:40", "-params", *params]
    enjoy = ["enjoy", *common, "-f", "logs", "-n", "45", "--no-render"]
    enjoy += ["--env-kwargs", "max_episode_steps:20"]
    out = _script(tmp_path, mode, train, enjoy)
    return _run_folder(tmp_path / "logs", algo, task), out


def _check_enjoyed(out: str) -> None:
    # 45 steps of episodes of at most 20 steps: two or more whole episodes, reported by enjoy
    lengths = [
        int(line.split()[-1]) for line in out.splitlines() if line.startswith("Episode Length")
    ]
    assert len(lengths) >= 2 and max(lengths) <= 20, out[-2000:]
    assert f"{len(lengths)} Episodes" in out


def test_sac_on_a_vector_task(tmp_path: Path) -> None:
    folder, out = _train_and_enjoy(
        tmp_path, "sac", "LaneKeeping-v0", 200, ["learning_starts:100"], 100, mode="cli"
    )
    saved = (folder / "sumo_rl_drive-LaneKeeping-v0" / "config.yml").read_text()
    config = dict(yaml.load(saved, Loader=yaml.UnsafeLoader))  # rl-zoo3 dumps an OrderedDict
    # the file's tuned values (train/LaneKeeping-v0/sac.yaml) reached rl-zoo3
    assert {k: config[k] for k in ("learning_rate", "gamma")} == {
        "learning_rate": 0.001,
        "gamma": 0.98,
    }
    assert (folder / "sumo_rl_drive-LaneKeeping-v0" / "vecnormalize.pkl").is_file()
    evaluations = np.load(folder / "evaluations.npz")
    assert evaluations["timesteps"].tolist() == [100, 200]
    assert evaluations["ep_lengths"].shape == (2, 1) and evaluations["ep_lengths"].max() <= 40
    monitor = load_results(str(folder))
    assert (monitor["l"] >= 1).all() and (monitor["r"] >= 0).all()
    _check_enjoyed(out)


def test_iqn_on_a_vector_task(tmp_path: Path) -> None:
    folder, out = _train_and_enjoy(
        tmp_path, "iqn", "CruiseControl-v0", 200, ["learning_starts:100"], eval_freq=200
    )
    model = ALGORITHMS["iqn"].load(folder / "sumo_rl_drive-CruiseControl-v0.zip", device="cpu")
    assert model.action_space.n > 1  # the discrete (relative-control) variant
    assert model.policy.quantile_net.state_net_arch == [256]  # the file's ψ layer
    assert np.load(folder / "evaluations.npz")["timesteps"].tolist() == [200]
    _check_enjoyed(out)


def _extractors(model: object) -> list[type]:
    return [type(m) for m in model.policy.modules() if isinstance(m, ImageVectorExtractor)]  # type: ignore[attr-defined]


# SAC through rl-zoo3's own modules with our file (it knows SAC), IQN through ours
@pytest.mark.parametrize(("algo", "mode"), [("sac", "plain"), ("iqn", "run")])
def test_on_a_pixel_task_with_the_dict_extractor(algo: str, mode: str, tmp_path: Path) -> None:
    params = ["learning_starts:40", "buffer_size:1000", "batch_size:8"]
    folder, out = _train_and_enjoy(tmp_path, algo, "LaneKeepingPixels-v0", 60, params, -1, mode)
    model = ALGORITHMS[algo].load(folder / "sumo_rl_drive-LaneKeepingPixels-v0.zip", device="cpu")
    assert _extractors(model), "the pixel task's ImageVectorExtractor"
    assert set(model.observation_space.spaces) == {"image", "vector"}
    _check_enjoyed(out)


def test_optimize_two_trials(tmp_path: Path) -> None:
    storage = tmp_path / "study.log"
    args = ["--algo", "iqn", "--env", "CruiseControl-v0", "-n", "150", "--n-trials", "2"]
    args += ["--n-startup-trials", "1", "--n-evaluations", "1", "--eval-episodes", "1"]
    args += ["--eval-env-kwargs", "max_episode_steps:30", "--pruner", "none", "--seed", "4"]
    args += ["--num-threads", "1", "--no-optim-plots", "-f", "logs", "--cpu-search"]
    args += ["--storage", str(storage), "--study-name", "smoke", "-params", "learning_starts:50"]
    _script(tmp_path, "run", ["optimize", *args])
    journal = optuna.storages.JournalStorage(
        optuna.storages.journal.JournalFileBackend(str(storage))
    )
    trials = optuna.load_study(study_name="smoke", storage=journal).trials
    assert [t.state for t in trials] == [optuna.trial.TrialState.COMPLETE] * 2
    for trial in trials:
        assert 4 <= trial.params["batch_size_pow"] <= 8  # the CPU-sized space
        assert trial.params["net_arch"] in ("small", "medium")
        assert np.isfinite(trial.value)
    assert list(
        (tmp_path / "logs" / "iqn").glob("report_sumo_rl_drive-CruiseControl-v0_2-trials-*.csv")
    )
