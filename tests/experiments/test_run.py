"""One run through ``sumo-rl-drive train``: the run folder, every algorithm family on a vector and
a pixel task, determinism, resume after SIGKILL, and the errors of bad input."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from sumo_rl_drive.algos import ALGORITHMS
from sumo_rl_drive.cli import main
from sumo_rl_drive.experiments.checkpoint import load_buffer, save_buffer
from sumo_rl_drive.experiments.run import RunError, RunSpec, parse_override, train_run
from sumo_rl_drive.experiments.runfiles import (
    EPISODE_FIELDS,
    EVALUATION_FIELDS,
    RunPaths,
    read_csv,
)

# Small networks, an early first update and a tiny buffer: every run does real gradient steps.
TINY = [
    "--set", "learning_starts=100", "--set", "buffer_size=2000", "--set", "batch_size=16",
    "--set", "policy_kwargs.net_arch=[32]",
]  # fmt: skip
QUANTILES = {
    "qrdqn": ["--set", "policy_kwargs.n_quantiles=8"],
    "iqn": ["--set", "n_quantiles=8", "--set", "n_target_quantiles=8",
            "--set", "n_action_quantiles=8"],
    "tqc": ["--set", "policy_kwargs.n_quantiles=5"],
}  # fmt: skip
PIXELS = ["--set", "policy_kwargs.features_extractor_kwargs.cnn_output_dim=32"]


def train(out: Path, *args: str) -> int:
    return main(["train", "--out", str(out), "--no-progress", *args])


def check_run_folder(paths: RunPaths, steps: int, eval_every: int, episodes: int) -> None:
    """The files of a finished run hold what they promise."""
    rows = read_csv(paths.episodes)
    assert rows and list(rows[0]) == list(EPISODE_FIELDS)
    env_steps = [int(r["env_steps"]) for r in rows]
    assert env_steps == sorted(env_steps) and env_steps[-1] <= steps
    assert [int(r["episode"]) for r in rows] == list(range(len(rows)))
    for r in rows:
        assert int(r["terminated"]) + int(r["truncated"]) == 1
        assert float(r["wall_s"]) >= 0.0 and int(r["length"]) >= 1
    evals = read_csv(paths.evaluations)
    assert list(evals[0]) == list(EVALUATION_FIELDS)
    assert [int(r["env_steps"]) for r in evals] == list(range(0, steps + 1, eval_every))
    walls = [float(r["wall_s"]) for r in evals]
    assert walls == sorted(walls)
    assert all(int(r["episodes"]) == episodes for r in evals)
    eval_eps = read_csv(paths.evaluation_episodes)
    assert len(eval_eps) == episodes * len(evals)
    assert [int(r["seed"]) for r in eval_eps[:episodes]] == list(range(1000, 1000 + episodes))
    for step in range(0, steps + 1, eval_every):
        assert paths.checkpoint_model(step).is_file()
    assert paths.checkpoint_buffer(steps).is_file()
    assert len(list(paths.checkpoints.glob("replay_buffer_*.pkl"))) == 1
    assert any(paths.tensorboard.rglob("events.out.tfevents.*"))
    result = json.loads(paths.result.read_text())
    assert result["status"] == "finished" and result["steps"] == steps
    last = evals[-1]
    assert result["final"]["reward_per_step"] == pytest.approx(float(last["reward_per_step"]))
    assert result["best"]["reward_per_step"] == pytest.approx(
        max(float(r["reward_per_step"]) for r in evals)
    )
    versions = json.loads(paths.versions.read_text())
    assert versions[0]["packages"]["torch"].startswith("2.13.0")
    assert versions[0]["sumo"].startswith("SUMO ")


def test_run_folder_of_sac_on_lane_keeping(tmp_path: Path) -> None:
    assert train(tmp_path, "--steps", "400", "--eval-every", "200", "--eval-episodes", "2",
                 "--set", "gamma=0.95", *TINY) == 0  # fmt: skip
    paths = RunPaths(tmp_path / "LaneKeeping-v0" / "sac" / "seed0")
    check_run_folder(paths, 400, 200, 2)
    config = yaml.safe_load(paths.config.read_text())
    assert config["run"]["overrides"]["gamma"] == 0.95
    assert config["hyperparameters"]["gamma"] == 0.95
    assert config["hyperparameters"]["batch_size"] == 16
    assert config["hyperparameters"]["tau"] == 0.005  # from the file
    assert config["hyperparameters"]["normalize_observations"]  # from the file
    assert config["eval_seeds"] == [1000, 1001]
    result = json.loads(paths.result.read_text())
    # the baseline controller on the same two episodes (Stanley: README figures)
    assert result["baseline"]["episodes"] == 2
    assert result["baseline"]["mean_reward_per_step"] > 0.85

    from sumo_rl_drive.experiments.evaluation import make_eval_env, run_episodes
    from sumo_rl_drive.experiments.policy import load_run_policy

    policy = load_run_policy(paths.root)
    assert policy.model.num_timesteps == 400 and policy.model.gamma == 0.95
    # the evaluation recorded at the last checkpoint is the saved model's own
    env = make_eval_env("LaneKeeping-v0", policy.action_type)
    try:
        again = run_episodes(env, policy.act_fn(), (1000, 1001))
    finally:
        env.close()
    last = read_csv(paths.evaluations)[-1]
    assert again.mean_reward_per_step == pytest.approx(float(last["reward_per_step"]))


@pytest.mark.parametrize("algo", list(ALGORITHMS))
def test_every_algorithm_trains_on_a_vector_task(algo: str, tmp_path: Path) -> None:
    args = ["--task", "CruiseControl-v0", "--algo", algo, "--steps", "300", "--eval-every",
            "300", "--eval-episodes", "1", "--no-baseline", *TINY,
            *QUANTILES.get(algo, [])]  # fmt: skip
    if algo in ("dqn", "double_dqn", "qrdqn", "iqn"):
        args += ["--set", "target_update_interval=50"]
    assert train(tmp_path, *args) == 0
    paths = RunPaths(tmp_path / "CruiseControl-v0" / algo / "seed0")
    check_run_folder(paths, 300, 300, 1)
    config = yaml.safe_load(paths.config.read_text())
    discrete = algo in ("dqn", "double_dqn", "qrdqn", "iqn")
    assert config["hyperparameters"]["action_type"] == ("discrete" if discrete else "continuous")
    model = ALGORITHMS[algo].load(paths.model, device="cpu")
    assert model._n_updates > 0


@pytest.mark.parametrize("algo", ["iqn", "td3", "sac"])
def test_algorithm_families_train_on_a_pixel_task(algo: str, tmp_path: Path) -> None:
    args = ["--task", "LaneKeepingPixels-v0", "--algo", algo, "--steps", "200", "--eval-every",
            "200", "--eval-episodes", "1", "--no-baseline", *TINY, *PIXELS,
            *QUANTILES.get(algo, [])]  # fmt: skip
    assert train(tmp_path, *args) == 0
    paths = RunPaths(tmp_path / "LaneKeepingPixels-v0" / algo / "seed0")
    check_run_folder(paths, 200, 200, 1)
    model = ALGORITHMS[algo].load(paths.model, device="cpu")
    from sumo_rl_drive.algos import ImageVectorExtractor

    assert any(isinstance(m, ImageVectorExtractor) for m in model.policy.modules())
    buffer = load_buffer(paths.checkpoint_buffer(200))
    assert buffer.observations["image"].shape[-3:] == (1, 84, 84)
    assert buffer.pos == 200


def test_same_seed_same_run(tmp_path: Path) -> None:
    """Twice the same run, the second with its training SUMO in a worker process."""
    args = ["--task", "CruiseControl-v0", "--algo", "dqn", "--steps", "600", "--eval-every",
            "300", "--eval-episodes", "1", "--no-baseline", *TINY]  # fmt: skip
    assert train(tmp_path / "a", *args) == 0
    assert train(tmp_path / "b", *args, "--sim-isolation", "process") == 0
    config = yaml.safe_load(
        (tmp_path / "b" / "CruiseControl-v0" / "dqn" / "seed0" / "config.yaml").read_text()
    )
    assert config["run"]["sim_isolation"] == "process"

    def without_clock(folder: Path, name: str) -> list[dict[str, str]]:
        rows = read_csv(folder / "CruiseControl-v0" / "dqn" / "seed0" / name)
        return [{k: v for k, v in r.items() if k not in ("wall_s", "eval_s")} for r in rows]

    for name in ("episodes.csv", "evaluations.csv", "evaluation_episodes.csv"):
        assert without_clock(tmp_path / "a", name) == without_clock(tmp_path / "b", name)


def test_trimmed_replay_buffer_round_trip(tmp_path: Path) -> None:
    from gymnasium import spaces
    from stable_baselines3.common.buffers import DictReplayBuffer

    obs_space = spaces.Dict(
        image=spaces.Box(0, 255, (1, 8, 8), np.uint8), vector=spaces.Box(-1, 1, (3,))
    )
    buffer = DictReplayBuffer(50, obs_space, spaces.Box(-1, 1, (2,)), device="cpu")
    rng = np.random.default_rng(0)
    for _ in range(20):
        obs = {k: s.sample()[None] for k, s in obs_space.spaces.items()}
        nxt = {k: s.sample()[None] for k, s in obs_space.spaces.items()}
        buffer.add(obs, nxt, rng.uniform(-1, 1, (1, 2)), rng.normal(size=1),
                   np.array([False]), [{}])  # fmt: skip
    path = tmp_path / "buffer.pkl"
    save_buffer(buffer, path)
    assert path.stat().st_size < 20_000  # 20 of 50 rows saved, not the capacity
    loaded = load_buffer(path)
    assert loaded.pos == 20 and loaded.buffer_size == 50 and not loaded.full
    for key in ("image", "vector"):
        np.testing.assert_array_equal(loaded.observations[key], buffer.observations[key])
        np.testing.assert_array_equal(loaded.next_observations[key], buffer.next_observations[key])
    np.testing.assert_array_equal(loaded.rewards, buffer.rewards)
    np.testing.assert_array_equal(loaded.actions, buffer.actions)


def _cli(*args: str) -> list[str]:
    return [sys.executable, "-m", "sumo_rl_drive.cli", *args]


def _wait_for_checkpoint(paths: RunPaths, step: int, proc: subprocess.Popen[Any]) -> None:
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline:
        assert proc.poll() is None, "the run ended before it was killed"
        if paths.state.exists():
            state = json.loads(paths.state.read_text())
            if state["env_steps"] >= step:
                return
        time.sleep(0.05)
    raise AssertionError(f"no checkpoint at {step} steps in time")


def test_resume_after_sigkill_keeps_every_earlier_row(tmp_path: Path) -> None:
    # observations normalised too: their statistics must survive the kill with the model
    args = ["train", "--out", str(tmp_path), "--no-progress", "--task", "CruiseControl-v0",
            "--algo", "sac", "--steps", "1500", "--eval-every", "300", "--eval-episodes", "1",
            "--no-baseline", "--set", "normalize_observations=true", *TINY]  # fmt: skip
    paths = RunPaths(tmp_path / "CruiseControl-v0" / "sac" / "seed0")
    proc = subprocess.Popen(_cli(*args), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        _wait_for_checkpoint(paths, 600, proc)
        time.sleep(1.0)  # let it train past the checkpoint
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    assert not paths.result.exists()
    state = json.loads(paths.state.read_text())
    checkpoint = state["env_steps"]
    before = {name: read_csv(paths.root / name) for name in ("episodes.csv", "evaluations.csv")}

    # without --resume the unfinished run is refused, and nothing is touched
    assert main(args) == 2
    assert read_csv(paths.episodes) == before["episodes.csv"]

    assert main([*args, "--resume"]) == 0
    check_run_folder(paths, 1500, 300, 1)
    after = read_csv(paths.episodes)
    kept = [r for r in before["episodes.csv"] if int(r["env_steps"]) <= checkpoint]
    assert after[: len(kept)] == kept  # every row up to the checkpoint intact
    discarded = read_csv(paths.discarded / "episodes.csv")
    assert kept + discarded == before["episodes.csv"]  # the rest moved, not lost
    evals = read_csv(paths.evaluations)
    kept_evals = [r for r in before["evaluations.csv"] if int(r["env_steps"]) <= checkpoint]
    assert evals[: len(kept_evals)] == kept_evals
    versions = json.loads(paths.versions.read_text())
    assert len(versions) == 2  # the first start and the resume
    assert json.loads(paths.state.read_text())["starts"] == 2

    # a finished run: --resume reports and skips it, without --resume it is refused
    mtime = paths.result.stat().st_mtime_ns
    assert main([*args, "--resume"]) == 0
    assert paths.result.stat().st_mtime_ns == mtime
    assert main(args) == 2


def test_resume_refuses_other_settings(tmp_path: Path, capsys: Any) -> None:
    args = ["--task", "CruiseControl-v0", "--algo", "dqn", "--steps", "300", "--eval-every",
            "300", "--eval-episodes", "1", "--no-baseline", *TINY]  # fmt: skip
    assert train(tmp_path, *args) == 0
    paths = RunPaths(tmp_path / "CruiseControl-v0" / "dqn" / "seed0")
    paths.result.unlink()  # as if it had been killed after its last checkpoint
    capsys.readouterr()
    assert train(tmp_path, *args, "--resume", "--set", "gamma=0.5") == 2
    out = capsys.readouterr().out
    assert "cannot resume with other settings" in out and "gamma" in out
    assert train(tmp_path, *args, "--resume") == 0  # writes the missing summary
    assert json.loads(paths.result.read_text())["steps"] == 300


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--task", "NoSuchTask-v0"], "unknown task 'NoSuchTask-v0'; known tasks: CruiseControl"),
        (["--algo", "ppo"], "unknown algorithm 'ppo'; known: dqn, double_dqn"),
        (["--set", "no_such_key=1"], "no_such_key: unknown key (known keys:"),
        (["--set", "gamma=2"], "gamma: Input should be less than 1"),
        (["--set", "gamma"], "expected key=value"),
        (["--steps", "0"], "steps: Input should be greater than 0"),
        (["--device", "cuda"], "torch sees no CUDA device"),
    ],
)
def test_bad_input_is_one_clear_line(
    args: list[str], message: str, tmp_path: Path, capsys: Any
) -> None:
    if "cuda" in args:
        import torch

        if torch.cuda.is_available():
            pytest.skip("this machine has CUDA")
    assert train(tmp_path, *args) == 2
    out = " ".join(capsys.readouterr().out.split())
    assert message in out
    assert not any(tmp_path.iterdir())  # nothing was written


def test_parse_override() -> None:
    assert parse_override("gamma=0.9") == {"gamma": 0.9}
    assert parse_override("policy_kwargs.net_arch=[64, 64]") == {
        "policy_kwargs": {"net_arch": [64, 64]}
    }
    assert parse_override("action_noise=null") == {"action_noise": None}
    assert parse_override("ent_coef=auto_0.1") == {"ent_coef": "auto_0.1"}


def test_train_run_from_python(tmp_path: Path) -> None:
    spec = RunSpec(task="CruiseControl-v0", algo="tqc", steps=300, eval_every=150,
                   eval_episodes=1, baseline=False,
                   overrides={"learning_starts": 100, "batch_size": 16, "buffer_size": 1000,
                              "policy_kwargs": {"net_arch": [32], "n_quantiles": 5}})  # fmt: skip
    result = train_run(spec, tmp_path, progress=False)
    assert result.steps == 300 and not result.skipped
    assert result.final["env_steps"] == 300
    with pytest.raises(RunError, match="holds a finished run"):
        train_run(spec, tmp_path, progress=False)
    assert train_run(spec, tmp_path, resume=True, progress=False).skipped
    assert os.path.isdir(result.folder)


def test_normalized_observations_are_saved_and_used(tmp_path: Path) -> None:
    from sumo_rl_drive.experiments.evaluation import make_eval_env, run_episodes
    from sumo_rl_drive.experiments.policy import RunFolderError, load_run_policy

    assert train(tmp_path, "--task", "CruiseControl-v0", "--algo", "td3", "--steps", "400",
                 "--eval-every", "200", "--eval-episodes", "1", "--no-baseline",
                 "--set", "normalize_observations=true", *TINY) == 0  # fmt: skip
    paths = RunPaths(tmp_path / "CruiseControl-v0" / "td3" / "seed0")
    assert paths.normalizer.is_file()
    assert all(paths.checkpoint_normalizer(s).is_file() for s in (0, 200, 400))
    evals = {int(r["env_steps"]): float(r["mean_return"]) for r in read_csv(paths.evaluations)}
    env = make_eval_env("CruiseControl-v0", "continuous")
    try:
        for step in (None, 200):
            policy = load_run_policy(paths.root, step)
            assert policy.normalizer is not None and not policy.normalizer.training
            # the mean of the velocity channel [km/h] was learnt, not left at 0
            assert abs(float(policy.normalizer.obs_rms.mean[0])) > 1.0
            got = run_episodes(env, policy.act_fn(), (1000,)).mean_return
            assert got == pytest.approx(evals[policy.env_steps])
        assert load_run_policy(paths.root, 200).env_steps == 200
    finally:
        env.close()
    with pytest.raises(RunFolderError, match=r"no checkpoint at 300 steps \(saved: 0, 200, 400\)"):
        load_run_policy(paths.root, 300)
    with pytest.raises(RunFolderError, match="not a run folder"):
        load_run_policy(tmp_path)


def test_keep_only_the_last_checkpoint(tmp_path: Path) -> None:
    from sumo_rl_drive.experiments.study import train_args

    args = ["--task", "CruiseControl-v0", "--algo", "dqn", "--steps", "400", "--eval-every",
            "200", "--eval-episodes", "1", "--no-baseline", "--keep-checkpoints", "last",
            "--set", "normalize_observations=true", *TINY]  # fmt: skip
    assert train(tmp_path, *args) == 0
    paths = RunPaths(tmp_path / "CruiseControl-v0" / "dqn" / "seed0")
    assert paths.checkpoint_steps() == [400]
    assert sorted(p.name for p in paths.checkpoints.iterdir()) == [
        "model_400.zip", "replay_buffer_400.pkl", "state.json", "vecnormalize_400.pkl",
    ]  # fmt: skip
    # every checkpoint was still evaluated when it was taken
    assert [int(r["env_steps"]) for r in read_csv(paths.evaluations)] == [0, 200, 400]
    spec = RunSpec(task="CruiseControl-v0", algo="dqn", keep_checkpoints="last")
    assert train_args(spec, tmp_path)[-4:] == ["--keep-checkpoints", "last", "--resume",
                                              "--no-progress"]  # fmt: skip


def test_several_envs_train_through_make_vec_env(tmp_path: Path) -> None:
    from sumo_rl_drive.experiments.run import make_train_env
    from sumo_rl_drive.vector.batched import BatchedVecEnv

    vec = make_train_env("LaneKeeping-v0", "continuous", 2)
    try:
        assert isinstance(vec, BatchedVecEnv) and vec.num_envs == 2
    finally:
        vec.close()
    spec = RunSpec(task="LaneKeeping-v0", algo="sac", steps=300, eval_every=300, n_envs=2,
                   eval_episodes=1, baseline=False,
                   overrides={"learning_starts": 100, "batch_size": 16, "buffer_size": 1000,
                              "policy_kwargs": {"net_arch": [32]}})  # fmt: skip
    result = train_run(spec, tmp_path, progress=False)
    assert result.final["env_steps"] == 300
