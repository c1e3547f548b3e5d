"""The shipped trained policies (``models/<task>/``, ``sumo_rl_drive.pretrained``): each one loads
from the package, repeats its recorded figures within the CPU tolerance and meets its task's
threshold; the sizes; the errors of bad input; shipping a run (and refusing one below its
threshold); ``evaluate`` and ``record`` with ``--pretrained``."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
import yaml

from sumo_rl_drive import pretrained
from sumo_rl_drive.algos.common.threads import torch_threads
from sumo_rl_drive.cli import main
from sumo_rl_drive.envs import ENVS, env_id
from sumo_rl_drive.experiments.evaluation import eval_seeds
from sumo_rl_drive.experiments.policy import load_run_policy
from sumo_rl_drive.experiments.pretrained import (
    CHECK_EPISODES,
    CHECK_STEPS,
    SHIPPED_FILES,
    Threshold,
    check_figures,
)
from sumo_rl_drive.tools.ship_model import MAX_MODEL_BYTES, ship

SHIPPED = pretrained.available()

REWARD_TOLERANCE = 0.02
"""How far a shipped model's reward per step may move on another CPU. On the CPU that shipped
it the figures repeat exactly (the episodes are deterministic). Torch's kernels on another CPU
type round differently, in float32 by about 1e-7 of a value; in closed loop that changes the
trajectory.
Perturbing every action by Gaussian noise of 1e-6 and 1e-4 moved the reward per step of the
first two evaluation episodes by at most 9e-4 (LaneKeeping-v0) and 6e-4 (LaneKeepingPixels-v0),
and no ending changed (docs/models.md): the tolerance is 20-30 times that."""


def _close(measured: float, recorded: float, on_this_cpu: bool) -> bool:
    return measured == pytest.approx(recorded, abs=1e-9 if on_this_cpu else REWARD_TOLERANCE)


def _same_cpu(result: dict[str, Any]) -> bool:
    from sumo_rl_drive.experiments.provenance import cpu_model, installed_version

    made = result["evaluated_by"]
    return bool(
        made["cpu"] == cpu_model() and made["packages"]["torch"] == installed_version("torch")
    )


def test_something_is_shipped_and_every_folder_is_complete() -> None:
    assert SHIPPED, "no shipped model found under models/"
    root = pretrained.models_dir()
    total = 0
    for task in SHIPPED:
        folder = pretrained.model_dir(task)
        assert folder == root / task
        assert all((folder / name).is_file() for name in SHIPPED_FILES)
        size = (folder / "model.zip").stat().st_size
        assert size <= MAX_MODEL_BYTES, (task, size)
        total += sum(f.stat().st_size for f in folder.iterdir())
        info = pretrained.info(task)
        assert info["task"] == task and info["threshold"]["met"] is True
        config = yaml.safe_load((folder / "config.yaml").read_text())
        norm = bool(config["hyperparameters"].get("normalize_observations"))
        assert norm == (folder / "vecnormalize.pkl").is_file()
    assert total <= 40 * 2**20  # all eleven together, as the wheel carries them


@pytest.mark.parametrize("task", SHIPPED)
def test_shipped_model_meets_its_threshold_as_recorded(task: str) -> None:
    """The recorded evaluation (on its seeds, beside the baseline on the same seeds) meets the
    threshold of the task and method, as the single source of truth states it today."""
    info = pretrained.info(task)
    rule = pretrained.threshold(task, info["method"])
    assert info["threshold"]["text"] == rule.describe()
    assert rule.problems(info["evaluation"], info["baseline"], info.get("teacher")) == []
    assert info["evaluation"]["seeds"] == list(eval_seeds(info["evaluation"]["episodes"]))


@pytest.mark.parametrize("task", SHIPPED)
def test_shipped_model_repeats_its_check_episodes(task: str) -> None:
    """The first CHECK_STEPS steps of the first two evaluation episodes, driven now by the
    model as the package loads it, give the recorded reward per step and ending (exactly on
    the CPU and torch that shipped it; within REWARD_TOLERANCE elsewhere)."""
    info = pretrained.info(task)
    policy = pretrained.load(task)
    seeds = tuple(e["seed"] for e in info["check"]["episodes"])
    assert seeds == tuple(eval_seeds(CHECK_EPISODES)) and info["check"]["steps"] == CHECK_STEPS
    with torch_threads(info["check"]["torch_threads"]):
        got = check_figures(policy, seeds, CHECK_STEPS)
    same = _same_cpu(info)
    for now, then in zip(got, info["check"]["episodes"], strict=True):
        assert now["seed"] == then["seed"]
        assert now["ended"] == then["ended"], (task, now, then)
        assert _close(now["reward_per_step"], then["reward_per_step"], same), (task, now, then)


@pytest.mark.slow
@pytest.mark.parametrize("task", SHIPPED)
def test_shipped_model_full_episodes_on_two_seeds(task: str) -> None:
    """Two whole evaluation episodes: the recorded per-episode figures repeat (within the
    tolerance) and the two meet the task's threshold."""
    info = pretrained.info(task)
    policy = pretrained.load(task)
    seeds = tuple(info["evaluation"]["seeds"][:2])
    with torch_threads(info["evaluation"]["torch_threads"]):
        result = policy.evaluate(seeds)
    same = _same_cpu(info)
    for now, then in zip(result.details, info["evaluation"]["per_episode"], strict=False):
        assert now.seed == then["seed"] and now.terminated == then["terminated"]
        assert _close(now.episode_return / now.length, then["reward_per_step"], same)
    base = {**info["baseline"]}
    rule = pretrained.threshold(task, info["method"])
    assert rule.problems(result.summary(), base, info.get("teacher")) == []


@pytest.mark.parametrize("task", SHIPPED[:1])
def test_predict_acts_on_raw_observations_like_the_evaluation(task: str) -> None:
    """``policy.predict`` (raw observations, SB3's signature) gives the evaluation's actions."""
    policy = pretrained.load(task)
    env = gym.make(env_id(task), **policy.env_kwargs())
    act = policy.act_fn()
    try:
        obs, _ = env.reset(seed=1000)
        for _ in range(20):
            action, state = policy.predict(obs)
            assert state is None
            np.testing.assert_array_equal(action, act(obs))
            obs, *_ = env.step(action)
    finally:
        env.close()


def test_unknown_and_unshipped_tasks_are_refused_with_what_there_is() -> None:
    with pytest.raises(pretrained.PretrainedError, match="unknown task 'Nope-v0'.*LaneKeeping-v0"):
        pretrained.load("Nope-v0")
    missing = [t for t in ENVS if t not in SHIPPED]
    if not missing:
        pytest.skip("every task has a shipped model")
    with pytest.raises(pretrained.PretrainedError, match=f"no trained policy is shipped for "
                       f"{missing[0]} \\(shipped: {SHIPPED[0]}"):  # fmt: skip
        pretrained.load(missing[0])
    assert main(["evaluate", "--pretrained", missing[0]]) == 2
    assert main(["record", "--pretrained", "Nope-v0"]) == 2


def test_threshold_rules() -> None:
    fig = {"mean_reward_per_step": 0.82, "termination_rate": 0.0, "success_rate": 0.0}
    assert Threshold(reward_per_step=0.80, max_termination_rate=0.0).problems(fig) == []
    assert Threshold(reward_per_step=0.85).problems(fig) == ["reward per step 0.820 < 0.85"]
    base = {"mean_reward_per_step": 0.90, "termination_rate": 0.0}
    share = Threshold(baseline_share=0.95)
    assert share.problems(fig, base) == ["reward per step 0.820 < 95% of the baseline's (0.855)"]
    assert share.problems(fig) == ["no baseline figures to compare the reward per step with"]
    teacher = {"mean_reward_per_step": 0.84, "termination_rate": 0.2}
    student = Threshold(teacher_share=0.95, teacher_termination_margin=0.05)
    assert student.problems({**fig, "termination_rate": 0.25}, None, teacher) == []
    assert student.problems({**fig, "termination_rate": 0.3}, None, teacher) == [
        "termination rate 30% > 25%"
    ]
    nav = Threshold(success_rate=0.9)
    assert nav.problems({**fig, "success_rate": 0.88}) == ["success rate 88% < 90%"]
    assert nav.describe() == "success rate >= 90%, terminations <= 100%"
    for task in ENVS:
        assert "rl" in pretrained.THRESHOLDS[task]
    with pytest.raises(pretrained.PretrainedError, match="no threshold for 'student'"):
        pretrained.threshold("CruiseControl-v0", "student")


@pytest.fixture(scope="module")
def shipped_again(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The shipped LaneKeeping-v0 folder shipped again into a folder of its own (1 episode)."""
    if "LaneKeeping-v0" not in SHIPPED:
        pytest.skip("LaneKeeping-v0 has no shipped model")
    root = tmp_path_factory.mktemp("models")
    with torch_threads(1):
        out = ship(pretrained.model_dir("LaneKeeping-v0"), episodes=1, root=root)
    assert out.folder == root / "LaneKeeping-v0"
    return out.folder


def test_shipping_writes_a_folder_that_loads_and_acts_as_the_source(shipped_again: Path) -> None:
    src = pretrained.model_dir("LaneKeeping-v0")
    assert all((shipped_again / name).is_file() for name in SHIPPED_FILES)
    result = json.loads((shipped_again / "result.json").read_text())
    before = pretrained.info("LaneKeeping-v0")
    assert result["training"] == before["training"] and result["retrain"] == before["retrain"]
    assert result["evaluation"]["seeds"] == [1000]
    first = before["evaluation"]["per_episode"][0]
    assert result["evaluation"]["torch_threads"] == result["check"]["torch_threads"] == 1
    assert _close(
        result["evaluation"]["per_episode"][0]["reward_per_step"], first["reward_per_step"],
        _same_cpu(before) and before["evaluation"]["torch_threads"] == 1,
    )  # fmt: skip
    assert result["check"]["episodes"] == before["check"]["episodes"] or not _same_cpu(before)
    card = (shipped_again / "README.md").read_text()
    assert 'pretrained.load("LaneKeeping-v0")' in card and result["retrain"] in card
    a, b = load_run_policy(src), load_run_policy(shipped_again)
    obs = np.random.default_rng(0).normal(size=(8, *a.model.observation_space.shape))
    np.testing.assert_array_equal(a.predict(obs)[0], b.predict(obs)[0])
    for opt in (b.model.actor.optimizer, b.model.critic.optimizer):
        assert opt.state_dict()["state"] == {}  # shipped without optimiser state


def test_a_run_below_its_threshold_is_not_shipped(tmp_path: Path) -> None:
    """A real 200-step run of LaneKeeping-v0 is refused, with what it misses, and nothing is
    written."""
    runs, root = tmp_path / "runs", tmp_path / "models"
    root.mkdir()
    assert main([
        "train", "--task", "LaneKeeping-v0", "--algo", "sac", "--steps", "200",
        "--eval-every", "200", "--eval-episodes", "1", "--no-baseline", "--threads", "1",
        "--out", str(runs), "--no-progress", "--set", "learning_starts=100",
        "--set", "batch_size=16", "--set", "policy_kwargs.net_arch=[32]",
    ]) == 0  # fmt: skip
    run = runs / "LaneKeeping-v0" / "sac" / "seed0"
    refused = r"not shipped, it misses LaneKeeping-v0's rl threshold \(reward per step >= 0.8, "
    with pytest.raises(pretrained.PretrainedError, match=refused + r"terminations <= 0%\): "):
        ship(run, episodes=1, root=root)
    assert list(root.iterdir()) == []
    assert main(["models", "ship", str(run), "--episodes", "1", "--root", str(root)]) == 2


@pytest.mark.parametrize("task", SHIPPED[:1])
def test_evaluate_and_record_a_shipped_policy(
    task: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "eval.json"
    info = pretrained.info(task)
    with torch_threads(info["evaluation"]["torch_threads"]):
        assert main(["evaluate", "--pretrained", task, "--episodes", "1", "--json", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "baseline controller" in printed and "recorded when shipped" in printed
    data = json.loads(out.read_text())
    first = pretrained.info(task)["evaluation"]["per_episode"][0]
    rps = data["policy"]["mean_reward_per_step"]
    assert _close(rps, first["reward_per_step"], _same_cpu(pretrained.info(task)))
    video = tmp_path / "v.mp4"
    assert main(["record", "--pretrained", task, "--steps", "30", "--out", str(video)]) == 0
    assert video.stat().st_size > 0
    assert f"shipped {pretrained.info(task)['algo']}" in capsys.readouterr().out
    assert main(["models", "list"]) == 0
    assert task in capsys.readouterr().out
