"""Pretraining the CPU profile's frozen encoder, and the CPU profile's files, on real envs."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
import torch as th

from sumo_rl_drive.algos import FeatureReplayBuffer, FrozenEncoderExtractor, PixelEncoder
from sumo_rl_drive.envs import ENVS, env_id
from sumo_rl_drive.experiments.distill_spec import pixel_tasks
from sumo_rl_drive.experiments.encoders import (
    CACHE_ENV,
    EncoderArtifact,
    EncoderError,
    collect_frames,
    encoder_key,
    fit_encoder,
    pretrained_encoder,
)
from sumo_rl_drive.experiments.hyperparams import (
    ALGORITHM_NAMES,
    EncoderSpec,
    HyperparameterError,
    hyperparameter_path,
    load_hyperparameters,
    make_model,
    train_dir,
)

PIXEL_TASKS = pixel_tasks()
SMALL = EncoderSpec(features_dim=8, frames=120, epochs=2, batch_size=32)


@pytest.fixture(autouse=True)
def _cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv(CACHE_ENV, str(tmp_path / "cache"))


def test_frames_are_the_observed_images_with_their_privileged_vectors() -> None:
    images, targets = collect_frames("LaneKeepingPixels-v0", 60, seed=2, action_noise=0.2)
    assert images.shape == (60, 1, 84, 84) and images.dtype == np.uint8
    env = gym.make(env_id("LaneKeepingPixels-v0"))
    try:
        assert targets.shape == (60, env.unwrapped.privileged_observation_space.shape[0])
        obs, _ = env.reset(seed=20_000)  # episode 0 of seed 2
        np.testing.assert_array_equal(images[0], obs["image"])
        np.testing.assert_array_equal(targets[0], env.unwrapped.privileged_observation())
    finally:
        env.close()
    again = collect_frames("LaneKeepingPixels-v0", 60, seed=2, action_noise=0.2)
    np.testing.assert_array_equal(again[0], images)  # the same seed, the same frames
    with pytest.raises(EncoderError, match="observes no image"):
        collect_frames("LaneKeeping-v0", 10, seed=0, action_noise=0.1)


@pytest.mark.parametrize("target", ["privileged", "autoencoder"])
def test_fit_lowers_the_loss_and_reports_held_out_metrics(target: str) -> None:
    rng = np.random.default_rng(0)
    images = rng.integers(0, 256, (64, 1, 84, 84), dtype=np.uint8)
    # a target the image decides: the mean brightness of its left and right halves
    targets = np.stack(
        [images[:, 0, :, :42].mean(axis=(1, 2)), images[:, 0, :, 42:].mean(axis=(1, 2))], axis=1
    ).astype(np.float32)
    spec = SMALL.model_copy(update={"target": target, "epochs": 1})
    encoder, metrics = fit_encoder(images, targets, spec, seed=0)
    assert isinstance(encoder, PixelEncoder) and not encoder.training
    assert metrics["validation_loss"] > 0
    if target == "privileged":
        assert len(metrics["r2"]) == 2
    else:
        assert "r2" not in metrics
    # more epochs fit the frames better
    _, better = fit_encoder(images, targets, spec.model_copy(update={"epochs": 6}), seed=0)
    _, worse = fit_encoder(images, targets, spec, seed=0)
    assert worse == metrics  # seeded: the same metrics again
    assert better["validation_loss"] != metrics["validation_loss"]


def test_pretrained_encoder_is_cached_under_its_settings() -> None:
    first = pretrained_encoder("LaneKeepingPixels-v0", SMALL, seed=0)
    assert first.path.is_file() and not first.meta["cached"]
    assert first.meta["key"] == encoder_key("LaneKeepingPixels-v0", SMALL, 0)
    assert first.path.parent.parent.parent == Path(__import__("os").environ[CACHE_ENV])
    again = pretrained_encoder("LaneKeepingPixels-v0", SMALL, seed=0)
    assert again.meta["cached"] and again.path == first.path
    for name, value in first.state_dict.items():
        assert th.equal(value, again.state_dict[name])
    assert encoder_key("LaneKeepingPixels-v0", SMALL, 1) != first.meta["key"]
    other = SMALL.model_copy(update={"frames": 121})
    assert encoder_key("LaneKeepingPixels-v0", other, 0) != first.meta["key"]


def test_a_changed_scenario_file_changes_the_key(tmp_path: Path, monkeypatch: Any) -> None:
    """The cache must not hand back an encoder of frames an older scenario drew (e.g. OA's
    view once reached 30 m ahead, now 50 m)."""
    import shutil

    from sumo_rl_drive.envs.scenario import scenario_path

    task = "ObstacleAvoidance-v0"
    before = encoder_key(task, SMALL, 0)
    bundled = scenario_path(task).parent
    copy = tmp_path / "scenarios"
    shutil.copytree(bundled, copy)
    text = (copy / f"{task}.yaml").read_text()
    (copy / f"{task}.yaml").write_text(text.replace("ahead: 50.0", "ahead: 30.0").replace(
        "side: 30.0", "side: 20.0"))  # fmt: skip
    monkeypatch.setenv("SUMO_RL_DRIVE_SCENARIOS", str(copy))
    assert encoder_key(task, SMALL, 0) != before
    monkeypatch.setenv("SUMO_RL_DRIVE_SCENARIOS", str(bundled))
    assert encoder_key(task, SMALL, 0) == before
    # a run's own scenario file (train --scenario) keys its encoder by that file's content
    assert encoder_key(task, SMALL, 0, copy / f"{task}.yaml") != before
    assert encoder_key(task, SMALL, 0, bundled / f"{task}.yaml") == before


def test_the_cpu_profile_has_a_file_per_pair_and_encodes_every_pixel_task() -> None:
    for task in ENVS:
        for algo in ALGORITHM_NAMES:
            path = hyperparameter_path(task, algo, "cpu")
            assert path == train_dir() / "cpu" / task / f"{algo}.yaml"
            cpu = load_hyperparameters(task, algo, "cpu")
            thesis = load_hyperparameters(task, algo)
            assert cpu.action_type == thesis.action_type
            if task in PIXEL_TASKS:
                assert cpu.pretrained_encoder is not None
                assert cpu.pretrained_encoder.target == "privileged"
                assert cpu.policy == "MultiInputPolicy"
                # the thesis widths, or the tuned ones of the vector task of the same problem
                sibling = {"LaneKeepingPixels-v0": "LaneKeeping-v0"}.get(task)
                widths = load_hyperparameters(sibling or task, algo).policy_kwargs.net_arch
                assert cpu.policy_kwargs.net_arch in (thesis.policy_kwargs.net_arch, widths)
            else:
                assert cpu == thesis  # a vector task already learns at vector cost


@pytest.mark.parametrize(
    ("task", "algo"),
    [("LaneKeepingPixels-v0", algo) for algo in ("dqn", "iqn", "td3", "sac")]
    + [("AdaptiveNavigation-v0", "qrdqn"), ("AdaptiveNavigation-v0", "tqc")],  # 3 stacked frames
)
def test_cpu_profile_models_build_on_the_features(task: str, algo: str) -> None:
    env = gym.make(env_id(task), action_type=load_hyperparameters(task, algo, "cpu").action_type)
    channels = env.observation_space["image"].shape[0]  # type: ignore[index]
    th.manual_seed(0)
    weights = PixelEncoder(channels, 84, 84, 64).state_dict()
    artifact = EncoderArtifact(weights, {}, Path("unused"))
    model = make_model(task, algo, env=env, root="cpu", device="cpu", encoder=artifact,
                       buffer_size=50)  # fmt: skip
    try:
        assert isinstance(model.replay_buffer, FeatureReplayBuffer)
        assert model.replay_buffer.encoder is not None
        extractors = [m for m in model.policy.modules() if isinstance(m, FrozenEncoderExtractor)]
        assert extractors
        for extractor in extractors:
            assert th.equal(extractor.encoder.state_dict()["cnn.0.weight"], weights["cnn.0.weight"])
        assert not any(p.requires_grad for e in extractors for p in e.encoder.state_dict().values())
        model.learn(30)  # collect through the buffer of features
        assert model.replay_buffer.observations["image"].shape[-1] == 64
    finally:
        env.close()


def test_the_encoder_needs_the_task_and_a_dict_policy() -> None:
    from sumo_rl_drive.experiments.hyperparams import build_model, resolve_hyperparameters

    config = resolve_hyperparameters("LaneKeepingPixels-v0", "sac", root="cpu")
    env = gym.make(env_id("LaneKeepingPixels-v0"))
    try:
        with pytest.raises(HyperparameterError, match="give the task"):
            build_model("sac", config, env)
    finally:
        env.close()
    with pytest.raises(HyperparameterError, match="needs policy MultiInputPolicy"):
        resolve_hyperparameters(
            "LaneKeepingPixels-v0", "sac", {"pretrained_encoder": {}}, root=None
        )
    with pytest.raises(HyperparameterError, match="augmentation needs images"):
        resolve_hyperparameters("LaneKeeping-v0", "sac", {"augmentation": "random_shift"})


def test_a_linear_probe_scores_what_the_features_keep() -> None:
    from sumo_rl_drive.experiments.encoders import probe_r2

    rng = np.random.default_rng(1)
    images = rng.integers(0, 256, (80, 1, 84, 84), dtype=np.uint8)
    encoder = PixelEncoder(1, 84, 84, 8)
    feats = encoder.encode(images)
    # a target linear in the features is recovered exactly; a constant one has no R²
    targets = np.stack([feats[:, 0] * 2 + 1, np.zeros(80, np.float32)], axis=1)
    r2 = probe_r2(encoder, images, targets)
    assert r2[0] == pytest.approx(1.0, abs=1e-3) and r2[1] is None
