"""A frozen, pretrained image encoder and a replay buffer that stores its features.

Learning from pixels costs one CNN forward and backward pass per image of every mini-batch
(obs and next obs, for every network that reads them): on a CPU that is > 99 % of a pixel
actor-critic's time. Freezing a pretrained encoder and caching its output moves the CNN out
of the update: each image is encoded once, when it enters the replay buffer, and an update
then costs what an update on a vector observation costs.

- :class:`PixelEncoder` is the Nature-DQN CNN (thesis 2.12.1) followed by a linear layer, a
  layer norm and tanh (the output head of DrQ-v2's and SAC-AE's encoders), so that the features
  are bounded in [-1, 1]. It takes images as stored, ``uint8`` in [0, 255], and scales them.
- :class:`FrozenEncoderExtractor` is an SB3 features extractor on ``Dict(image, vector)``
  observations: it encodes the image with a frozen :class:`PixelEncoder` (no gradient, never
  trained by RL) and concatenates the vector part. It also accepts the image's cached features
  in place of the image (what :class:`FeatureReplayBuffer` samples), told apart by rank: a
  ``(batch, C, H, W)`` image or ``(batch, features_dim)`` features.
- :class:`FeatureReplayBuffer` is SB3's ``DictReplayBuffer`` whose image entry holds the
  encoder's features (float32, ``features_dim`` per observation: 256 bytes instead of 7-21 kB).

A model built this way is an ordinary SB3 model: its zip holds the encoder's weights (in the
policy's state dict), it predicts on raw observations, and evaluation, recording and resuming
need nothing else. :func:`attach_encoder` gives a model's replay buffer the policy's encoder
(call it after building or loading a model whose buffer was not loaded from a file);
:func:`set_encoder_weights` loads pretrained weights into every extractor of a policy.

The class paths are pickled into model zips and replay buffers: never move them.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import torch as th
from gymnasium import spaces
from stable_baselines3.common.buffers import DictReplayBuffer
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from torch import nn

from sumo_rl_drive.algos.common.extractors import image_and_vector_spaces

__all__ = [
    "FeatureReplayBuffer",
    "FrozenEncoderExtractor",
    "PixelEncoder",
    "attach_encoder",
    "frozen_extractors",
    "set_encoder_weights",
]


class PixelEncoder(nn.Module):
    """Nature CNN -> linear -> layer norm -> tanh: ``(batch, C, H, W)`` images to features.

    Args:
        channels: image channels C (1 grayscale frame, 3 stacked frames).
        height: image height H [pixels].
        width: image width W [pixels].
        features_dim: size of the output [units].
    """

    def __init__(self, channels: int, height: int, width: int, features_dim: int = 64) -> None:
        super().__init__()
        self.input_shape = (channels, height, width)
        self.features_dim = features_dim
        self.cnn = nn.Sequential(
            nn.Conv2d(channels, 32, kernel_size=8, stride=4),
            nn.ReLU(),
            nn.Conv2d(32, 64, kernel_size=4, stride=2),
            nn.ReLU(),
            nn.Conv2d(64, 64, kernel_size=3, stride=1),
            nn.ReLU(),
            nn.Flatten(),
        )
        with th.no_grad():
            n_flat = int(self.cnn(th.zeros(1, channels, height, width)).shape[1])
        self.head = nn.Sequential(
            nn.Linear(n_flat, features_dim), nn.LayerNorm(features_dim), nn.Tanh()
        )

    def forward(self, images: th.Tensor) -> th.Tensor:
        """Features in [-1, 1] of images in [0, 255] (any dtype).

        :param images: ``(batch, C, H, W)``.
        :return: ``(batch, features_dim)`` float32.
        """
        return self.head(self.cnn(images.float() / 255.0))

    @th.no_grad()
    def encode(self, images: np.ndarray) -> np.ndarray:
        """Features of a numpy batch of images, without gradient (float32 numpy)."""
        device = next(iter(self.state_dict().values())).device
        return self(th.as_tensor(images, device=device)).cpu().numpy()


class FrozenEncoderExtractor(BaseFeaturesExtractor):
    """A frozen :class:`PixelEncoder` on the image, concatenated with the vector part.

    ``features_dim = encoder_dim + vector size``. The encoder's weights are buffers (see
    :func:`_as_buffers`): no optimizer trains them, no loss back-propagates into them, and a
    target network's copy stays equal to the online network's.

    Args:
        observation_space: ``Dict(image=Box(0, 255, (C, H, W), uint8), vector=Box(n,))``.
        encoder_dim: the encoder's output size [units].
        image_key: key of the image.
        vector_key: key of the vector.
    """

    def __init__(
        self,
        observation_space: spaces.Space,
        encoder_dim: int = 64,
        image_key: str = "image",
        vector_key: str = "vector",
    ) -> None:
        image_space, vector_space = image_and_vector_spaces(
            observation_space, image_key, vector_key, "FrozenEncoderExtractor"
        )
        vector_dim = int(spaces.flatdim(vector_space))
        super().__init__(observation_space, features_dim=encoder_dim + vector_dim)
        self.image_key = image_key
        self.vector_key = vector_key
        c, h, w = image_space.shape
        self.encoder = _as_buffers(PixelEncoder(c, h, w, encoder_dim))
        self.encoder.eval()

    def train(self, mode: bool = True) -> FrozenEncoderExtractor:
        """Set train mode on the module but keep the frozen encoder in eval mode."""
        super().train(mode)
        self.encoder.eval()
        return self

    def forward(self, observations: dict[str, th.Tensor]) -> th.Tensor:
        """Features of raw observations or of observations whose image is already encoded.

        :param observations: ``image`` as ``(batch, C, H, W)`` in [0, 255] or as cached
            features ``(batch, encoder_dim)``; ``vector`` as ``(batch, n)``.
        :return: ``(batch, features_dim)``.
        """
        image = observations[self.image_key]
        if image.dim() == 2:
            features = image.float()
        else:
            with th.no_grad():
                features = self.encoder(image)
        vector = observations[self.vector_key].float().flatten(1)
        return th.cat([features, vector], dim=1)


def _as_buffers(module: nn.Module) -> nn.Module:
    """``module`` with its parameters turned into buffers of the same names.

    The state dict is unchanged (buffers are saved and loaded like parameters), but
    ``parameters()`` no longer lists them: no optimizer holds them, and SB3's Polyak target
    updates (which run over ``parameters()``) leave the target networks' copies bit-identical
    to the online networks' instead of rounding them anew at every update.
    """
    for sub in module.modules():
        for name, param in list(sub._parameters.items()):
            if param is not None:
                del sub._parameters[name]
                sub.register_buffer(name, param.detach().requires_grad_(False))
    return module


def frozen_extractors(policy: nn.Module) -> list[FrozenEncoderExtractor]:
    """Every :class:`FrozenEncoderExtractor` of a policy (actor, critics, targets)."""
    return [m for m in policy.modules() if isinstance(m, FrozenEncoderExtractor)]


def set_encoder_weights(policy: nn.Module, state_dict: Mapping[str, th.Tensor]) -> int:
    """Load a :class:`PixelEncoder`'s weights into every frozen extractor of ``policy``.

    Returns:
        How many extractors were loaded.

    Raises:
        ValueError: the policy has no :class:`FrozenEncoderExtractor`.
    """
    extractors = frozen_extractors(policy)
    if not extractors:
        raise ValueError("the policy has no FrozenEncoderExtractor to load encoder weights into")
    for extractor in extractors:
        extractor.encoder.load_state_dict(state_dict)
    return len(extractors)


class FeatureReplayBuffer(DictReplayBuffer):
    """SB3's ``DictReplayBuffer`` that stores the image as the frozen encoder's features.

    Constructed like ``DictReplayBuffer`` (SB3 passes the env's observation space); the image
    entry is stored as ``Box(-1, 1, (encoder_dim,), float32)``. :meth:`set_encoder` must be
    called before the first :meth:`add` (:func:`attach_encoder` does it for a model). Each
    observation is encoded once: a transition's next obs, encoded when it is added, is reused
    as the next transition's obs when they are the same image.

    Args:
        encoder_dim: the encoder's output size [units].
        image_key: key of the image in the observation.
        **kwargs: ``DictReplayBuffer``'s arguments.
    """

    def __init__(
        self,
        buffer_size: int,
        observation_space: spaces.Dict,
        action_space: spaces.Space,
        device: th.device | str = "auto",
        n_envs: int = 1,
        optimize_memory_usage: bool = False,
        handle_timeout_termination: bool = True,
        encoder_dim: int = 64,
        image_key: str = "image",
    ) -> None:
        self.image_key = image_key
        self.encoder_dim = encoder_dim
        self.image_shape: tuple[int, ...] = tuple(observation_space.spaces[image_key].shape or ())
        stored = dict(observation_space.spaces)
        stored[image_key] = spaces.Box(-1.0, 1.0, (encoder_dim,), np.float32)
        super().__init__(
            buffer_size,
            spaces.Dict(stored),
            action_space,
            device=device,
            n_envs=n_envs,
            optimize_memory_usage=optimize_memory_usage,
            handle_timeout_termination=handle_timeout_termination,
        )
        self.encoder: nn.Module | None = None
        self._last: tuple[np.ndarray, np.ndarray] | None = None

    def set_encoder(self, encoder: nn.Module) -> None:
        """The encoder whose features are stored (frozen; kept by reference)."""
        self.encoder = encoder
        self._last = None

    def _encode(self, images: np.ndarray) -> np.ndarray:
        if self.encoder is None:
            raise RuntimeError(
                "FeatureReplayBuffer has no encoder: call set_encoder(encoder) (or "
                "sumo_rl_drive.algos.attach_encoder(model)) before adding transitions"
            )
        images = np.asarray(images).reshape((-1, *self.image_shape))
        if self._last is not None and np.array_equal(self._last[0], images):
            return self._last[1]
        assert isinstance(self.encoder, PixelEncoder)
        return self.encoder.encode(images)

    def add(  # type: ignore[override]
        self,
        obs: dict[str, np.ndarray],
        next_obs: dict[str, np.ndarray],
        action: np.ndarray,
        reward: np.ndarray,
        done: np.ndarray,
        infos: list[dict[str, Any]],
    ) -> None:
        """Add a transition, its images replaced by their features."""
        key = self.image_key
        obs_features = self._encode(obs[key])
        next_images = np.asarray(next_obs[key]).reshape((-1, *self.image_shape))
        next_features = self._encode(next_images)
        self._last = (next_images.copy(), next_features)
        super().add(
            {**obs, key: obs_features},
            {**next_obs, key: next_features},
            action,
            reward,
            done,
            infos,
        )

    def __getstate__(self) -> dict[str, Any]:
        state = self.__dict__.copy()
        state["_last"] = None
        return state


def attach_encoder(model: Any) -> bool:
    """Give ``model.replay_buffer`` (a :class:`FeatureReplayBuffer`) its policy's encoder.

    Returns:
        Whether the model has such a buffer (False: nothing to do).
    """
    buffer = getattr(model, "replay_buffer", None)
    if not isinstance(buffer, FeatureReplayBuffer):
        return False
    extractors = frozen_extractors(model.policy)
    if not extractors:
        raise ValueError(
            "the model stores encoded images (FeatureReplayBuffer) but its policy has no "
            "FrozenEncoderExtractor"
        )
    buffer.set_encoder(extractors[0].encoder)
    return True
