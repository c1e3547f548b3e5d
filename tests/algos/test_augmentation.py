"""Random-shift augmentation (DrQ-v2) and AugmentedDictReplayBuffer: exact shifts, independent
per sample and between obs and next obs, reproducible, in SB3's SAC and DQN on the real pixel
task, and through save_replay_buffer / load_replay_buffer."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
import torch as th
from gymnasium import spaces
from numpy.typing import NDArray
from stable_baselines3 import DQN, SAC
from stable_baselines3.common.utils import set_random_seed

import sumo_rl_drive  # noqa: F401  (registers the envs)
from sumo_rl_drive.algos import (
    AugmentedDictReplayBuffer,
    ImageVectorExtractor,
    SharedExtractorSACPolicy,
)
from sumo_rl_drive.algos.common.augmentation import random_shift, shift_images
from sumo_rl_drive.envs.scenario import scenario_path

PAD = 4
SIZE = 84
SMALL_NETS: dict[str, Any] = dict(
    features_extractor_class=ImageVectorExtractor,
    features_extractor_kwargs=dict(cnn_output_dim=16),
    net_arch=[16],
)


def noise(n: int, c: int, dtype: th.dtype = th.uint8, seed: int = 0, size: int = SIZE) -> th.Tensor:
    """Random images: every shift of one of them is a different image."""
    g = th.Generator().manual_seed(seed)
    images = th.randint(0, 256, (n, c, size, size), generator=g, dtype=th.uint8)
    return images if dtype == th.uint8 else images.to(dtype) / 255.0


def offsets_of(out: th.Tensor, image: th.Tensor, pad: int = PAD) -> list[tuple[int, int]]:
    """The offsets (dy, dx) in [0, 2·pad]² at which the edge-padded ``image`` (C, H, W),
    cropped, equals ``out`` exactly (computed with NumPy, not with the code under test)."""
    img: NDArray[Any] = image.numpy()
    h, w = img.shape[1:]
    padded = np.pad(img, ((0, 0), (pad, pad), (pad, pad)), mode="edge")
    target = out.numpy()
    return [
        (dy, dx)
        for dy in range(2 * pad + 1)
        for dx in range(2 * pad + 1)
        if np.array_equal(padded[:, dy : dy + h, dx : dx + w], target)
    ]


# ------------------------------------------------------------------ random_shift


@pytest.mark.parametrize("dtype", [th.uint8, th.float32])
@pytest.mark.parametrize("channels", [1, 3])
def test_shape_dtype_and_exact_crops(dtype: th.dtype, channels: int) -> None:
    images = noise(32, channels, dtype)
    out = random_shift(images, pad=PAD, generator=th.Generator().manual_seed(1))
    assert out.shape == images.shape and out.dtype == dtype
    found = [offsets_of(out[i], images[i]) for i in range(len(images))]
    assert all(len(offsets) == 1 for offsets in found), found  # one offset, in range
    assert len({offsets[0] for offsets in found}) > 10  # different samples, different shifts
    assert images.equal(noise(32, channels, dtype))  # the input is not modified


def test_shifts_cover_the_range_and_a_channel_moves_with_its_image() -> None:
    image = noise(1, 3)
    batch = image.expand(400, -1, -1, -1).contiguous()
    out = random_shift(batch, pad=PAD, generator=th.Generator().manual_seed(0))
    seen = set()
    for i in range(len(batch)):
        (offset,) = offsets_of(out[i], image[0])  # all 3 channels at one offset
        seen.add(offset)
    assert {dy for dy, _ in seen} == set(range(2 * PAD + 1))
    assert {dx for _, dx in seen} == set(range(2 * PAD + 1))


def test_same_generator_seed_same_result() -> None:
    images = noise(16, 1)
    a = random_shift(images, generator=th.Generator().manual_seed(7))
    b = random_shift(images, generator=th.Generator().manual_seed(7))
    c = random_shift(images, generator=th.Generator().manual_seed(8))
    assert a.equal(b) and not a.equal(c)


def test_shift_images_known_offsets() -> None:
    images = noise(3, 2, th.float32, size=12)
    offsets = th.tensor([[PAD, PAD], [0, 0], [2 * PAD, 1]])
    out = shift_images(images, offsets, PAD)
    assert out[0].equal(images[0])  # (pad, pad): the identity
    for i, (dy, dx) in enumerate(offsets.tolist()):
        assert offsets_of(out[i], images[i]) == [(dy, dx)]
    assert random_shift(images, pad=0).equal(images)


@pytest.mark.parametrize("pad", [-1, 1.5, True, "4"])
def test_bad_pad(pad: Any) -> None:
    with pytest.raises(ValueError, match="pad"):
        random_shift(noise(2, 1), pad=pad)


def test_bad_shapes() -> None:
    with pytest.raises(ValueError, match="N, C, H, W"):
        random_shift(noise(2, 1)[0])
    with pytest.raises(ValueError, match="offsets"):
        shift_images(noise(2, 1), th.zeros(3, 2, dtype=th.long), PAD)
    with pytest.raises(ValueError, match="offsets"):
        shift_images(noise(2, 1), th.full((2, 2), 2 * PAD + 1), PAD)


# ------------------------------------------------------------------ the replay buffer


def dict_space(channels: int = 1) -> spaces.Dict:
    return spaces.Dict(
        image=spaces.Box(0, 255, (channels, SIZE, SIZE), np.uint8),
        vector=spaces.Box(-1.0, 1.0, (2,), np.float32),
    )


def filled_buffer(n: int = 20, channels: int = 1) -> tuple[AugmentedDictReplayBuffer, th.Tensor]:
    """A buffer holding ``n`` transitions whose obs and next obs show the same noise image."""
    buffer = AugmentedDictReplayBuffer(
        100, dict_space(channels), spaces.Discrete(3), device="cpu", pad=PAD
    )
    image = noise(1, channels)[0]
    for t in range(n):
        obs = {"image": image.numpy()[None], "vector": np.full((1, 2), t / n, np.float32)}
        buffer.add(obs, obs, np.array([t % 3]), np.array([1.0]), np.array([False]), [{}])
    return buffer, image


def test_buffer_shifts_obs_and_next_obs_independently() -> None:
    buffer, image = filled_buffer()
    np.random.seed(0)
    batch = buffer.sample(64)
    obs, next_obs = batch.observations["image"], batch.next_observations["image"]
    assert obs.shape == next_obs.shape == (64, 1, SIZE, SIZE)
    assert obs.dtype == next_obs.dtype == th.uint8
    obs_offsets = [offsets_of(obs[i], image) for i in range(64)]
    next_offsets = [offsets_of(next_obs[i], image) for i in range(64)]
    assert all(len(o) == 1 for o in obs_offsets + next_offsets)
    assert len({o[0] for o in obs_offsets}) > 10
    assert sum(a != b for a, b in zip(obs_offsets, next_offsets, strict=True)) > 50
    # the vector is untouched and what is stored is not augmented
    t = (batch.observations["vector"][:, 0] * 20).round().long()
    assert batch.actions.flatten().equal(t % 3)
    np.testing.assert_array_equal(buffer.observations["image"][0, 0], image.numpy())


def test_buffer_is_reproducible_with_the_seed() -> None:
    buffer, _ = filled_buffer()
    set_random_seed(3)
    a = buffer.sample(16)
    set_random_seed(3)
    b = buffer.sample(16)
    c = buffer.sample(16)
    for x, y in ((a.observations, b.observations), (a.next_observations, b.next_observations)):
        assert x["image"].equal(y["image"]) and x["vector"].equal(y["vector"])
    assert not a.observations["image"].equal(c.observations["image"])


def test_buffer_arguments() -> None:
    with pytest.raises(ValueError, match="'pixels'"):
        AugmentedDictReplayBuffer(10, dict_space(), spaces.Discrete(3), image_key="pixels")
    with pytest.raises(ValueError, match="vector"):
        AugmentedDictReplayBuffer(10, dict_space(), spaces.Discrete(3), image_key="vector")
    with pytest.raises(ValueError, match="pad"):
        AugmentedDictReplayBuffer(10, dict_space(), spaces.Discrete(3), pad=-2)


# ------------------------------------------------------------------ SB3 on the pixel task


def pixel_env(tmp_path: Path, **kwargs: Any) -> gym.Env:
    """LaneKeepingPixels-v0 with 60-step episodes (so a 100-step run sees resets)."""
    text = scenario_path("LaneKeepingPixels-v0").read_text()
    path = tmp_path / "short.yaml"
    path.write_text(text.replace("time_limit: 3000", "time_limit: 60"))
    return gym.make("sumo_rl_drive/LaneKeepingPixels-v0", scenario=str(path), **kwargs)


def count_augmentations(monkeypatch: pytest.MonkeyPatch) -> list[int]:
    calls: list[int] = []
    original = AugmentedDictReplayBuffer._augment

    def spy(self: AugmentedDictReplayBuffer, images: th.Tensor) -> th.Tensor:
        calls.append(images.shape[0])
        return original(self, images)

    monkeypatch.setattr(AugmentedDictReplayBuffer, "_augment", spy)
    return calls


def assert_same_contents(a: AugmentedDictReplayBuffer, b: AugmentedDictReplayBuffer) -> None:
    assert type(b) is AugmentedDictReplayBuffer
    assert (b.pad, b.image_key, b.pos, b.full) == (a.pad, a.image_key, a.pos, a.full)
    for key in a.observations:
        np.testing.assert_array_equal(a.observations[key], b.observations[key])
        np.testing.assert_array_equal(a.next_observations[key], b.next_observations[key])
    for name in ("actions", "rewards", "dones", "timeouts"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))


def test_sac_learns_with_it_and_the_buffer_round_trips(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    calls = count_augmentations(monkeypatch)
    env = pixel_env(tmp_path)
    try:
        model = SAC(
            SharedExtractorSACPolicy,
            env,
            replay_buffer_class=AugmentedDictReplayBuffer,
            replay_buffer_kwargs=dict(pad=PAD),
            buffer_size=500,
            learning_starts=50,
            batch_size=16,
            policy_kwargs=dict(SMALL_NETS),  # SB3 adds keys to the dict it is given
            seed=0,
            device="cpu",
        )
        model.learn(100)
        assert isinstance(model.replay_buffer, AugmentedDictReplayBuffer)
        assert model.replay_buffer.pos == 100 and model._n_updates == 50
        assert calls == [16] * 100  # obs and next obs of each of the 50 batches
        params = [p for p in model.policy.parameters()]
        assert all(th.isfinite(p).all() for p in params)

        model.save_replay_buffer(tmp_path / "buffer.pkl")
        saved = model.replay_buffer
        fresh = SAC(
            SharedExtractorSACPolicy,
            env,
            replay_buffer_class=AugmentedDictReplayBuffer,
            buffer_size=500,
            policy_kwargs=dict(SMALL_NETS),  # SB3 adds keys to the dict it is given
            device="cpu",
        )
        fresh.load_replay_buffer(tmp_path / "buffer.pkl")
        assert isinstance(fresh.replay_buffer, AugmentedDictReplayBuffer)
        assert_same_contents(saved, fresh.replay_buffer)
        batch = fresh.replay_buffer.sample(8)
        assert batch.observations["image"].dtype == th.uint8
    finally:
        env.close()


def test_dqn_learns_with_it_on_the_discrete_variant(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    calls = count_augmentations(monkeypatch)
    env = pixel_env(tmp_path, action_type="discrete")
    try:
        model = DQN(
            "MultiInputPolicy",
            env,
            replay_buffer_class=AugmentedDictReplayBuffer,
            buffer_size=500,
            learning_starts=50,
            batch_size=16,
            policy_kwargs=dict(SMALL_NETS),  # SB3 adds keys to the dict it is given
            seed=0,
            device="cpu",
        )
        model.learn(100)
        assert isinstance(model.replay_buffer, AugmentedDictReplayBuffer)
        assert model._n_updates > 0 and len(calls) == 2 * model._n_updates
        assert model.replay_buffer.pad == PAD  # the default
    finally:
        env.close()
