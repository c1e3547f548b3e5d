"""``sumo-rl-drive record``: videos of real tiny runs (a discrete and a continuous algorithm, a
vector and a pixel task), of a checkpoint, of a baseline; pictures; the errors of bad input."""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest

from sumo_rl_drive.baselines import make_baseline
from sumo_rl_drive.cli import main
from sumo_rl_drive.experiments import record
from sumo_rl_drive.experiments.evaluation import env_id, make_eval_env, run_episodes
from sumo_rl_drive.experiments.policy import RunFolderError, load_run_policy
from sumo_rl_drive.experiments.runfiles import RunPaths, read_csv

imageio = pytest.importorskip("imageio.v2")

TINY = [
    "--eval-episodes", "1", "--no-baseline", "--threads", "1",
    "--set", "learning_starts=100", "--set", "batch_size=16", "--set", "buffer_size=500",
    "--set", "policy_kwargs.net_arch=[32]",
]  # fmt: skip
HOLD = round(record.HOLD_S * record.FPS)  # 10 held frames
SEED = 1000  # the first evaluation seed: the run's own evaluation episode is the same episode


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """A dqn run on CruiseControl-v0 (observations normalised; 100 gradient steps) and an sac run
    on LaneKeepingPixels-v0 (checkpoints before its first update: a real, untrained policy)."""
    out = tmp_path_factory.mktemp("runs")
    common = ["train", "--out", str(out), "--no-progress", *TINY]
    dqn = ["--task", "CruiseControl-v0", "--algo", "dqn", "--steps", "200", "--eval-every", "100",
           "--set", "normalize_observations=true"]  # fmt: skip
    sac = ["--task", "LaneKeepingPixels-v0", "--algo", "sac", "--steps", "40", "--eval-every",
           "40", "--set", "policy_kwargs.features_extractor_kwargs.cnn_output_dim=32"]  # fmt: skip
    assert main([*common, *dqn]) == 0
    assert main([*common, *sac]) == 0
    return {
        "dqn": out / "CruiseControl-v0" / "dqn" / "seed0",
        "sac": out / "LaneKeepingPixels-v0" / "sac" / "seed0",
    }


def read_frames(path: Path) -> list[np.ndarray]:
    reader = imageio.get_reader(str(path))
    try:
        return [np.asarray(frame) for frame in reader]
    finally:
        reader.close()


def raw_first_frame(task: str, action_type: str) -> np.ndarray:
    """The reset frame of the recorded episode, rendered without overlay."""
    env = gym.make(env_id(task), action_type=action_type, render_mode="rgb_array")
    try:
        env.reset(seed=SEED)
        frame = env.render()
        assert isinstance(frame, np.ndarray)
        return frame
    finally:
        env.close()


def same_episode_by_evaluation(folder: Path) -> tuple[Any, list[Any]]:
    """The run's policy evaluated on the recorded seed, and the actions it took."""
    policy = load_run_policy(folder)
    act, actions = policy.act_fn(), []

    def logged(obs: Any) -> Any:
        actions.append(act(obs))
        return actions[-1]

    env = make_eval_env(policy.task, policy.action_type)
    try:
        return run_episodes(env, logged, [SEED]).details[0], actions
    finally:
        env.close()


@pytest.mark.parametrize("algo", ["dqn", "sac"])
def test_video_of_a_run_is_its_policy_with_an_overlay(
    runs: dict[str, Path], tmp_path: Path, algo: str
) -> None:
    folder = runs[algo]
    driver = record.run_driver(folder)
    task = {"dqn": "CruiseControl-v0", "sac": "LaneKeepingPixels-v0"}[algo]
    assert driver.task == task
    assert driver.action_type == ("discrete" if algo == "dqn" else "continuous")
    trained = 200 if algo == "dqn" else 40
    assert driver.label == f"{algo}, {trained} steps trained"
    rec = record.video(driver, tmp_path / f"{algo}.mp4", seed=SEED)

    # the episode is the policy's: the same actions, return and length as an evaluation of the
    # policy on the same seed, and as the run's own evaluation at its last checkpoint
    episode, actions = same_episode_by_evaluation(folder)
    assert rec.steps == episode.length and len(rec.actions) == rec.steps
    assert rec.episode_return == episode.episode_return
    assert all(np.array_equal(a, b) for a, b in zip(rec.actions, actions, strict=True))
    (own,) = [
        r for r in read_csv(RunPaths(folder).evaluation_episodes) if int(r["env_steps"]) == trained
    ]
    assert float(own["return"]) == pytest.approx(rec.episode_return, rel=1e-12)
    assert (rec.terminated, rec.truncated) == (episode.terminated, episode.truncated)
    assert rec.ending.startswith("terminated" if rec.terminated else "truncated")

    # the file: the reset frame, one frame per step, the held frames; 480x480 RGB
    frames = read_frames(rec.path)
    assert len(frames) == rec.frames == rec.steps + 1 + HOLD
    assert all(f.shape == (480, 480, 3) for f in frames) and rec.size == (480, 480)

    # the overlay: the top-left box differs from the same frame without it and holds white text;
    # the rest of the frame is the env's view (up to the video compression)
    raw = raw_first_frame(task, driver.action_type).astype(np.int16)
    first = frames[0].astype(np.int16)
    box = (slice(0, 100), slice(0, 160))
    assert np.abs(first[box] - raw[box]).mean() > 30
    assert np.abs(first[200:, 260:] - raw[200:, 260:]).mean() < 3
    assert (first[box].min(axis=2) > 200).sum() > 200  # text pixels

    # the held frames: all alike, with the ending's banner over the bottom of the last step's
    held = np.stack(frames[-HOLD:]).astype(np.int16)
    assert np.abs(held - held[0]).mean() < 1
    last_step = frames[-HOLD - 1].astype(np.int16)
    assert np.abs(held[0][-30:] - last_step[-30:]).mean() > 20
    assert np.abs(held[0][:400] - last_step[:400]).mean() < 3


def test_checkpoint_by_step_and_unfinished_runs(
    runs: dict[str, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    folder = runs["dqn"]
    assert main(["record", "--run", str(folder), "--step", "100", "--steps", "15"]) == 0
    out = folder / "videos" / "model_100_seed0.mp4"
    assert len(read_frames(out)) == 15 + 1 + HOLD
    said = capsys.readouterr().out
    assert "dqn, 100 steps trained" in said and "15 steps" in said
    assert "stopped after 15 steps" in said
    assert record.run_driver(folder, step=0).label == "dqn, 0 steps trained"
    # a run without its final model (not finished): the latest checkpoint
    partial = tmp_path / "partial"
    shutil.copytree(folder, partial, ignore=shutil.ignore_patterns("videos", "tb"))
    (partial / "model.zip").unlink()
    (partial / "checkpoints" / "model_200.zip").unlink()
    assert record.run_driver(partial).label == "dqn, 100 steps trained"


def test_baseline_video_and_pictures(
    runs: dict[str, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "baseline.mp4"
    assert (
        main(
            ["record", "--task", "Navigation-v0", "--seed", "1", "--steps", "12", "--out", str(out)]
        )
        == 0
    )
    assert "baseline controller" in capsys.readouterr().out
    frames = read_frames(out)
    assert len(frames) == 12 + 1 + HOLD
    # the recorded actions are the controller's own on the same seed
    rec = record.video("Navigation-v0", tmp_path / "again.mp4", seed=1, steps=12)
    assert rec.driver == "baseline controller" and rec.steps == 12
    assert np.abs(read_frames(rec.path)[5].astype(int) - frames[5]).max() == 0
    env = gym.make(env_id("Navigation-v0"))
    try:
        env.reset(seed=1)
        baseline, expected = make_baseline("Navigation-v0"), []
        baseline.reset(env)
        for _ in range(12):
            expected.append(baseline.act(env))
            env.step(expected[-1])
    finally:
        env.close()
    assert all(np.array_equal(a, b) for a, b in zip(rec.actions, expected, strict=True))
    lines = record.overlay_lines(
        ["t", "d"],
        3,
        {
            "speed": 36.0,
            "target_speed": 50.0,
            "instruction": 1,
            "distance_to_target": 120.0,
            "throttle": 0.5,
            "steer": 0.0,
        },
        0.25,
        1.5,
    )
    assert lines[2:] == [
        "step 3  (0.3 s)",
        "speed 36.0 km/h   target 50.0 km/h",
        "throttle +0.50   steer +0.000",
        "instruction: left   target in 120 m",
        "reward +0.250   return 1.50",
    ]

    # pictures: a baseline (vector task: the RGB view only) and a run on a pixel task
    pictures = tmp_path / "png"
    assert (
        main(["record", "--task", "CruiseControl-v0", "--steps", "3", "--out", str(pictures)]) == 0
    )
    assert sorted(p.name for p in pictures.iterdir()) == ["cruisecontrol_rgb.png"]
    paths = record.snapshot(record.run_driver(runs["sac"]), pictures, steps=3)
    assert [p.name for p in paths] == [
        "lanekeepingpixels_obs.png",
        "lanekeepingpixels_obs_x4.png",
        "lanekeepingpixels_rgb.png",
    ]
    assert all(p.stat().st_size > 100 for p in paths)


def test_errors_are_one_line(
    runs: dict[str, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    folder = str(runs["dqn"])
    cases = [
        (["--run", folder, "--step", "7"], "no checkpoint at 7 steps (saved: 0, 100, 200)"),
        (["--run", str(tmp_path)], "not a run folder (no config.yaml)"),
        (["--run", str(tmp_path / "nothing")], "run folder not found"),
        (["--task", "NoSuchTask-v0"], "unknown task 'NoSuchTask-v0'"),
        (["--task", "CruiseControl-v0", "--step", "100"], "--step needs --run"),
        (["--task", "CruiseControl-v0", "--steps", "0"], "steps must be at least 1"),
    ]
    for args, message in cases:
        assert main(["record", *args, "--out", str(tmp_path / "x.mp4")]) == 2, args
        said = capsys.readouterr().out
        assert said.startswith("error:") and message in " ".join(said.split()), said
    assert not (tmp_path / "x.mp4").exists()
    with pytest.raises(SystemExit):  # argparse: --run and --task exclude each other
        main(["record", "--run", folder, "--task", "CruiseControl-v0"])
    with pytest.raises(RunFolderError):
        record.run_driver(folder, step=7)
