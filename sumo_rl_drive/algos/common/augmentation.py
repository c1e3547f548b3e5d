"""Random-shift image augmentation (DrQ, DrQ-v2) and a replay buffer that applies it.

DrQ (Kostrikov, Yarats and Fergus 2021, "Image Augmentation Is All You Need") and DrQ-v2
(Yarats et al. 2022, "Mastering Visual Continuous Control") make off-policy learning from
pixels data-efficient with one augmentation: pad each image by ``pad`` pixels (4 for 84 x 84
images), replicating its border, and crop it back to its size at a random offset. Both the
observations and the next observations of a sampled batch are shifted, independently.

:func:`random_shift` follows DrQ-v2's ``RandomShiftsAug`` (facebookresearch/drqv2, ``drqv2.py``,
commit c0c650b), which samples an integer shift in ``[0, 2·pad]`` per image and applies it with
``grid_sample`` on the padded batch. Here the shift is applied by integer indexing instead
(clamping the source row and column is the replicate padding), so a ``uint8`` image stays
``uint8`` and every output pixel is exactly an input pixel. :class:`AugmentedDictReplayBuffer`
is SB3's ``DictReplayBuffer`` whose ``sample()`` returns the batch with its images shifted.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch as th
from gymnasium import spaces
from stable_baselines3.common.buffers import DictReplayBuffer
from stable_baselines3.common.type_aliases import DictReplayBufferSamples
from stable_baselines3.common.vec_env import VecNormalize

from sumo_rl_drive.errors import ConfigError


def _check_pad(pad: Any) -> int:
    if isinstance(pad, bool) or not isinstance(pad, int | np.integer) or pad < 0:
        raise ConfigError(f"pad must be an int >= 0, got {pad!r}")
    return int(pad)


def shift_images(images: th.Tensor, offsets: th.Tensor, pad: int) -> th.Tensor:
    """Crop each replicate-padded image at the given offset.

    Output image ``i`` is ``F.pad(images[i], (pad,) * 4, mode="replicate")`` cropped to
    ``(H, W)`` at rows ``[dy, dy + H)`` and columns ``[dx, dx + W)``, ``(dy, dx) = offsets[i]``;
    ``(pad, pad)`` is the identity. All channels of an image get its shift.

    Args:
        images: ``(N, C, H, W)``, any dtype (``uint8`` stays exact).
        offsets: ``(N, 2)`` integers ``(dy, dx)`` in ``[0, 2·pad]``.
        pad: the padding in pixels.

    Returns:
        A new ``(N, C, H, W)`` tensor of the dtype and device of ``images``.
    """
    pad = _check_pad(pad)
    if images.dim() != 4:
        raise ConfigError(f"images must be (N, C, H, W), got shape {tuple(images.shape)}")
    n, c, h, w = images.shape
    if tuple(offsets.shape) != (n, 2):
        raise ConfigError(f"offsets must be ({n}, 2), got shape {tuple(offsets.shape)}")
    offsets = offsets.to(device=images.device, dtype=th.long)
    if n and (int(offsets.min()) < 0 or int(offsets.max()) > 2 * pad):
        raise ConfigError(f"offsets must lie in [0, {2 * pad}]")
    # Source row of output row r in image i: r + dy_i - pad, clamped (= replicate padding).
    rows = th.arange(h, device=images.device).unsqueeze(0) + (offsets[:, :1] - pad)
    cols = th.arange(w, device=images.device).unsqueeze(0) + (offsets[:, 1:] - pad)
    rows = rows.clamp_(0, h - 1)[:, None, :, None].expand(n, c, h, w)
    cols = cols.clamp_(0, w - 1)[:, None, None, :].expand(n, c, h, w)
    return images.gather(2, rows).gather(3, cols)


def random_shift(
    images: th.Tensor, pad: int = 4, generator: th.Generator | None = None
) -> th.Tensor:
    """DrQ-v2's random shift: replicate-pad by ``pad`` pixels, crop back at a random offset.

    Each image of the batch gets its own integer offset ``(dy, dx)``, uniform in
    ``[0, 2·pad]²`` (so it moves by up to ``pad`` pixels each way); the channels of one image
    move together. After DrQ-v2's ``RandomShiftsAug`` (facebookresearch/drqv2, ``drqv2.py``),
    applied by integer indexing (:func:`shift_images`) rather than ``grid_sample``, so that the
    result is exact for every dtype.

    Args:
        images: ``(N, C, H, W)`` images, ``uint8`` or floating point.
        pad: the padding in pixels (>= 0; 0 returns a copy).
        generator: the torch generator the offsets are drawn with (torch's default one if
            None). It must live on the CPU; the offsets are moved to the images' device.

    Returns:
        The shifted images: a new tensor of the same shape, dtype and device.
    """
    pad = _check_pad(pad)
    if images.dim() != 4:
        raise ConfigError(f"images must be (N, C, H, W), got shape {tuple(images.shape)}")
    offsets = th.randint(0, 2 * pad + 1, (images.shape[0], 2), generator=generator)
    return shift_images(images, offsets, pad)


class AugmentedDictReplayBuffer(DictReplayBuffer):
    """SB3's ``DictReplayBuffer`` whose samples have randomly shifted images (DrQ).

    ``sample()`` returns the batch of ``DictReplayBuffer.sample()`` with
    ``observations[image_key]`` and ``next_observations[image_key]`` each passed through the
    random shift of :func:`random_shift`, with independent offsets for the two and for every
    sample. What is stored is never changed: the augmentation is drawn anew at each sample.

    The offsets are drawn with NumPy's global generator, the one SB3 draws the sample indices
    with, so ``set_random_seed`` / an algorithm's ``seed`` makes the augmented batches
    reproducible too. The buffer pickles as SB3's (``save_replay_buffer`` /
    ``load_replay_buffer``).

    Use it through an off-policy algorithm::

        SAC(SharedExtractorSACPolicy, env, replay_buffer_class=AugmentedDictReplayBuffer,
            replay_buffer_kwargs={"pad": 4})

    Args:
        buffer_size, observation_space, action_space, device, n_envs, optimize_memory_usage,
            handle_timeout_termination: as SB3's ``DictReplayBuffer``.
        image_key: the key of the ``(C, H, W)`` image in the ``Dict`` observation space.
        pad: the padding / largest shift in pixels (4 in DrQ and DrQ-v2 for 84 x 84 images; 0
            turns the augmentation off).

    Raises:
        ConfigError: (a ValueError) if ``image_key`` is not a 3-D ``Box`` of the observation
            space, or ``pad`` is not an int >= 0.
    """

    def __init__(
        self,
        buffer_size: int,
        observation_space: spaces.Dict,
        action_space: spaces.Space[Any],
        device: th.device | str = "auto",
        n_envs: int = 1,
        optimize_memory_usage: bool = False,
        handle_timeout_termination: bool = True,
        image_key: str = "image",
        pad: int = 4,
    ) -> None:
        self.pad = _check_pad(pad)
        if (
            not isinstance(observation_space, spaces.Dict)
            or image_key not in observation_space.spaces
        ):
            raise ConfigError(
                f"AugmentedDictReplayBuffer: image_key {image_key!r} is not a key of the "
                f"observation space {observation_space}"
            )
        image_space = observation_space[image_key]
        if not isinstance(image_space, spaces.Box) or len(image_space.shape) != 3:
            raise ConfigError(
                f"AugmentedDictReplayBuffer: observation_space[{image_key!r}] must be a "
                f"(C, H, W) Box, got {image_space}"
            )
        self.image_key = image_key
        super().__init__(
            buffer_size,
            observation_space,
            action_space,
            device=device,
            n_envs=n_envs,
            optimize_memory_usage=optimize_memory_usage,
            handle_timeout_termination=handle_timeout_termination,
        )

    def _augment(self, images: th.Tensor) -> th.Tensor:
        offsets = np.random.randint(0, 2 * self.pad + 1, size=(images.shape[0], 2))
        return shift_images(images, th.as_tensor(offsets), self.pad)

    def sample(  # type: ignore[override]
        self, batch_size: int, env: VecNormalize | None = None
    ) -> DictReplayBufferSamples:
        """A batch of ``batch_size`` transitions with independently shifted images."""
        batch = super().sample(batch_size, env=env)
        key = self.image_key
        observations = dict(batch.observations)
        next_observations = dict(batch.next_observations)
        observations[key] = self._augment(observations[key])
        next_observations[key] = self._augment(next_observations[key])
        return batch._replace(observations=observations, next_observations=next_observations)
