"""The frozen encoder, its extractor and the replay buffer of features, on a real pixel env."""

from __future__ import annotations

import pickle
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
import torch as th
from stable_baselines3 import DQN, SAC

import sumo_rl_drive.envs  # noqa: F401  (registers the tasks)
from sumo_rl_drive.algos import (
    FeatureReplayBuffer,
    FrozenEncoderExtractor,
    PixelEncoder,
    attach_encoder,
    set_encoder_weights,
)


def _policy_kwargs() -> dict[str, object]:
    return {
        "features_extractor_class": FrozenEncoderExtractor,
        "features_extractor_kwargs": {"encoder_dim": 16},
        "normalize_images": False,
        "net_arch": [32],
    }


def test_pixel_encoder_scales_bounds_and_shapes() -> None:
    th.manual_seed(0)
    encoder = PixelEncoder(3, 84, 84, features_dim=16)
    images = th.randint(0, 256, (5, 3, 84, 84), dtype=th.uint8)
    out = encoder(images)
    assert out.shape == (5, 16) and out.dtype == th.float32
    assert float(out.abs().max()) <= 1.0  # tanh
    assert th.allclose(out, encoder(images.float()))  # uint8 and float alike, both / 255
    np.testing.assert_allclose(encoder.encode(images.numpy()), out.detach().numpy(), rtol=1e-6)


def test_extractor_is_frozen_and_takes_images_or_their_features() -> None:
    space = gym.spaces.Dict(
        {
            "image": gym.spaces.Box(0, 255, (1, 84, 84), np.uint8),
            "vector": gym.spaces.Box(-1.0, 1.0, (3,), np.float32),
        }
    )
    extractor = FrozenEncoderExtractor(space, encoder_dim=16)
    assert extractor.features_dim == 19
    assert not [p for p in extractor.parameters() if p.requires_grad]
    extractor.train()
    assert not extractor.encoder.training  # stays in eval mode
    image = th.randint(0, 256, (4, 1, 84, 84), dtype=th.uint8).float()
    vector = th.rand(4, 3)
    raw = extractor({"image": image, "vector": vector})
    cached = extractor({"image": extractor.encoder(image), "vector": vector})
    assert th.equal(raw, cached)
    assert th.equal(raw[:, 16:], vector)
    with pytest.raises(TypeError, match="Dict observation space"):
        FrozenEncoderExtractor(space["image"])


def test_buffer_stores_the_features_of_each_image() -> None:
    env = gym.make("sumo_rl_drive/LaneKeepingPixels-v0")
    try:
        encoder = PixelEncoder(1, 84, 84, 16)
        space = env.observation_space
        buffer = FeatureReplayBuffer(50, space, env.action_space, device="cpu", encoder_dim=16)
        obs, _ = env.reset(seed=3)
        with pytest.raises(RuntimeError, match="no encoder"):
            buffer.add(
                {k: v[None] for k, v in obs.items()}, {k: v[None] for k, v in obs.items()},
                np.zeros((1, 1)), np.zeros(1), np.zeros(1), [{}],
            )  # fmt: skip
        buffer.set_encoder(encoder)
        images = []
        for _ in range(10):
            action = env.action_space.sample()
            nxt, r, term, _, _ = env.step(action)
            batch = {k: v[None] for k, v in obs.items()}
            next_batch = {k: v[None] for k, v in nxt.items()}
            buffer.add(batch, next_batch, action[None], np.array([r]), np.array([term]), [{}])
            images.append(obs["image"])
            obs = nxt
        stored = buffer.observations["image"][:10, 0]
        assert stored.dtype == np.float32 and stored.shape == (10, 16)
        # the buffer encoded one image at a time, this all ten at once: torch's float32
        # kernels for a batch of 1 and of 10 round differently (seen: 1.1e-6 apart on CI)
        np.testing.assert_allclose(stored, encoder.encode(np.stack(images)), rtol=1e-5, atol=1e-5)
        # the next obs of one transition is the obs of the next: encoded once, the same features
        np.testing.assert_array_equal(buffer.next_observations["image"][:9, 0], stored[1:10])
        sample = buffer.sample(4)
        assert sample.observations["image"].shape == (4, 16)
        clone = pickle.loads(pickle.dumps(buffer))
        assert isinstance(clone, FeatureReplayBuffer) and clone.encoder is not None
        np.testing.assert_array_equal(clone.observations["image"], buffer.observations["image"])
    finally:
        env.close()


@pytest.mark.parametrize("cls", [SAC, DQN])
def test_models_learn_on_cached_features_and_keep_the_encoder(cls: type, tmp_path: Path) -> None:
    kwargs = {"action_type": "discrete"} if cls is DQN else {}
    env = gym.make("sumo_rl_drive/LaneKeepingPixels-v0", **kwargs)
    try:
        model = cls(
            "MultiInputPolicy", env, seed=0, buffer_size=300, learning_starts=50, batch_size=16,
            replay_buffer_class=FeatureReplayBuffer, replay_buffer_kwargs={"encoder_dim": 16},
            policy_kwargs=_policy_kwargs(), device="cpu",
        )  # fmt: skip
        th.manual_seed(1)
        weights = PixelEncoder(1, 84, 84, 16).state_dict()
        assert set_encoder_weights(model.policy, weights) >= 2  # online and target networks
        assert attach_encoder(model)
        model.learn(120)
        for extractor in (
            m for m in model.policy.modules() if isinstance(m, FrozenEncoderExtractor)
        ):
            for name, value in extractor.encoder.state_dict().items():
                assert th.equal(value, weights[name]), name  # RL never trains the encoder
        assert model.replay_buffer.observations["image"].shape[-1] == 16
        model.save(tmp_path / "model.zip")
        loaded = cls.load(tmp_path / "model.zip", device="cpu")
        obs, _ = env.reset(seed=5)
        np.testing.assert_array_equal(
            model.predict(obs, deterministic=True)[0], loaded.predict(obs, deterministic=True)[0]
        )
        assert not attach_encoder(DQN("MlpPolicy", "CartPole-v1", buffer_size=10))
    finally:
        env.close()
