"""Features extractors shared by every algorithm of the platform (thesis 2.12).

The pixel tasks observe ``Dict(image=Box(0, 255, (C, 84, 84), uint8), vector=Box(...))``. The
thesis (2.12.1-2.12.3) embeds the image with the Nature-DQN CNN and concatenates the embedding with
the vector part; every network head (Q-network, quantile network, actor, critic) then sits on top
of that concatenation. :class:`ImageVectorExtractor` is that embedding, written as an SB3
``BaseFeaturesExtractor`` so that it plugs into any SB3 / sb3-contrib policy through
``policy_kwargs=dict(features_extractor_class=ImageVectorExtractor)``.

Image normalisation: SB3's ``BaseModel.extract_features`` runs ``preprocess_obs`` before calling
the extractor, and ``preprocess_obs`` already divides a ``uint8`` image space with bounds
``[0, 255]`` by 255 when the policy's ``normalize_images=True`` (the default). The extractor
therefore does **not** divide again; it receives images in ``[0, 1]``. With
``normalize_images=False`` it receives the raw values (pass ``normalized_image=True`` here in
that case when the space is not ``uint8``).
"""

from __future__ import annotations

import gymnasium as gym
import torch as th
from gymnasium import spaces
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor, NatureCNN, create_mlp
from torch import nn

__all__ = ["ImageVectorExtractor", "image_and_vector_spaces"]


def image_and_vector_spaces(
    observation_space: gym.Space, image_key: str, vector_key: str, owner: str
) -> tuple[spaces.Box, spaces.Box]:
    """The image and vector parts of a ``Dict(image, vector)`` observation space, checked.

    :param observation_space: the space to check.
    :param image_key: key of the image (a channel-first ``Box`` (C, H, W)).
    :param vector_key: key of the vector (a ``Box``).
    :param owner: the class that asks, named in the errors.
    :return: ``(image_space, vector_space)``.
    :raises TypeError: not a ``Dict`` space.
    :raises KeyError: a key missing.
    :raises ValueError: a part of another kind.
    """
    if not isinstance(observation_space, spaces.Dict):
        raise TypeError(
            f"{owner} needs a gymnasium.spaces.Dict observation space, got {observation_space}"
        )
    for key in (image_key, vector_key):
        if key not in observation_space.spaces:
            raise KeyError(
                f"{owner}: key {key!r} missing from the observation space "
                f"(keys: {list(observation_space.spaces)})"
            )
    image_space = observation_space.spaces[image_key]
    vector_space = observation_space.spaces[vector_key]
    if not isinstance(image_space, spaces.Box) or len(image_space.shape) != 3:
        raise ValueError(f"image space must be a channel-first Box (C, H, W), got {image_space}")
    if not isinstance(vector_space, spaces.Box):
        raise ValueError(f"vector space must be a Box, got {vector_space}")
    return image_space, vector_space


class ImageVectorExtractor(BaseFeaturesExtractor):
    """Nature-DQN CNN on the image, concatenated with the (optionally MLP-embedded) vector part.

    The image branch is the CNN of Mnih et al. (2015): 32 filters 8x8 stride 4, 64 filters 4x4
    stride 2, 64 filters 3x3 stride 1, each followed by ReLU, flattened, then a linear layer to
    ``cnn_output_dim`` units followed by ReLU (SB3's :class:`NatureCNN` is exactly this and is
    reused). The vector branch is a plain flatten by default (``vector_net_arch=None`` or ``[]``),
    or a ReLU MLP with the given hidden widths (the last width is the branch's output size).

    The output is ``concat(cnn(image), vector_branch(vector))`` with
    ``features_dim = cnn_output_dim + vector_dim`` (``vector_dim`` = flattened vector size, or the
    last entry of ``vector_net_arch``).

    :param observation_space: a ``Dict`` space with an image key (channel-first ``Box``, ``uint8``
        in ``[0, 255]`` unless ``normalized_image``) and a vector key (``Box``).
    :param cnn_output_dim: size of the image embedding (the thesis' ``e``), default 256.
    :param vector_net_arch: hidden widths of the vector MLP; ``None``/``[]`` for a pass-through.
    :param activation_fn: activation of the vector MLP.
    :param image_key: key of the image in the ``Dict`` observation.
    :param vector_key: key of the vector in the ``Dict`` observation.
    :param normalized_image: whether the image space is already normalised (disables the
        ``uint8``/bounds check of the image space; no scaling is ever done here).
    """

    def __init__(
        self,
        observation_space: gym.Space,
        cnn_output_dim: int = 256,
        vector_net_arch: list[int] | None = None,
        activation_fn: type[nn.Module] = nn.ReLU,
        image_key: str = "image",
        vector_key: str = "vector",
        normalized_image: bool = False,
    ) -> None:
        image_space, vector_space = image_and_vector_spaces(
            observation_space, image_key, vector_key, "ImageVectorExtractor"
        )

        vector_in = int(spaces.flatdim(vector_space))
        hidden = list(vector_net_arch) if vector_net_arch else []
        vector_out = hidden[-1] if hidden else vector_in
        super().__init__(observation_space, features_dim=cnn_output_dim + vector_out)

        self.image_key = image_key
        self.vector_key = vector_key
        self.cnn_output_dim = cnn_output_dim
        self.vector_dim = vector_out
        self.image_net = NatureCNN(
            image_space, features_dim=cnn_output_dim, normalized_image=normalized_image
        )
        vector_layers: list[nn.Module] = [nn.Flatten()]
        if hidden:
            # create_mlp(in, out, hidden) ends with a Linear; the activation after it makes the
            # branch output ReLU'd like the CNN embedding.
            vector_layers += create_mlp(vector_in, hidden[-1], hidden[:-1], activation_fn)
            vector_layers.append(activation_fn())
        self.vector_net = nn.Sequential(*vector_layers)

    def forward(self, observations: dict[str, th.Tensor]) -> th.Tensor:
        """Embed ``observations[image_key]`` and concatenate ``observations[vector_key]``.

        :param observations: preprocessed observations (images already scaled to [0, 1] by SB3).
        :return: features of shape ``(batch, features_dim)``.
        """
        image_features = self.image_net(observations[self.image_key])
        vector_features = self.vector_net(observations[self.vector_key].float())
        return th.cat([image_features, vector_features], dim=1)
