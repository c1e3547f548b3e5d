"""ImageVectorExtractor: architecture, normalisation, use inside SB3 policies."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest
import torch as th
from gymnasium import spaces
from stable_baselines3 import DQN
from torch import nn

from sumo_rl_drive.algos import ImageVectorExtractor


def _space(n_channels: int = 3, vector_dim: int = 5) -> spaces.Dict:
    return spaces.Dict(
        image=spaces.Box(0, 255, (n_channels, 84, 84), np.uint8),
        vector=spaces.Box(-np.inf, np.inf, (vector_dim,), np.float32),
    )


def test_nature_cnn_layers_and_features_dim() -> None:
    extractor = ImageVectorExtractor(_space(n_channels=3, vector_dim=5))
    convs = [m for m in extractor.image_net.cnn if isinstance(m, nn.Conv2d)]
    assert [(c.in_channels, c.out_channels, c.kernel_size, c.stride) for c in convs] == [
        (3, 32, (8, 8), (4, 4)),
        (32, 64, (4, 4), (2, 2)),
        (64, 64, (3, 3), (1, 1)),
    ]
    linears = [m for m in extractor.image_net.linear if isinstance(m, nn.Linear)]
    assert [(lin.in_features, lin.out_features) for lin in linears] == [(64 * 7 * 7, 256)]
    assert extractor.features_dim == 256 + 5
    features = extractor({"image": th.rand(4, 3, 84, 84), "vector": th.arange(20.0).reshape(4, 5)})
    assert features.shape == (4, 261)
    # Default vector branch is a pass-through; the image embedding is ReLU'd.
    assert th.equal(features[:, 256:], th.arange(20.0).reshape(4, 5))
    assert (features[:, :256] >= 0).all()


def test_vector_mlp_branch() -> None:
    extractor = ImageVectorExtractor(
        _space(vector_dim=5), cnn_output_dim=32, vector_net_arch=[16, 8]
    )
    assert extractor.features_dim == 32 + 8
    features = extractor({"image": th.rand(2, 3, 84, 84), "vector": th.randn(2, 5)})
    assert features.shape == (2, 40)
    assert (features[:, 32:] >= 0).all()
    assert [m.out_features for m in extractor.vector_net if isinstance(m, nn.Linear)] == [16, 8]


def test_rejects_spaces_without_image_and_vector() -> None:
    with pytest.raises(TypeError):
        ImageVectorExtractor(spaces.Box(0, 1, (4,)))
    with pytest.raises(KeyError):
        ImageVectorExtractor(spaces.Dict(image=_space()["image"]))


def test_sb3_scales_images_once(make_dict_env: Callable[..., object]) -> None:
    """SB3's preprocess_obs divides uint8 images by 255; the extractor must not divide again."""
    env = make_dict_env(continuous=False, n_channels=1)
    model = DQN(
        "MultiInputPolicy",
        env,  # type: ignore[arg-type]
        buffer_size=100,
        policy_kwargs=dict(features_extractor_class=ImageVectorExtractor),
        device="cpu",
    )
    extractor = model.q_net.features_extractor
    assert isinstance(extractor, ImageVectorExtractor)
    seen: list[th.Tensor] = []
    first_conv = extractor.image_net.cnn[0]
    handle = first_conv.register_forward_pre_hook(lambda _m, args: seen.append(args[0]))
    obs = {
        "image": np.full((1, 1, 84, 84), 255, dtype=np.uint8),
        "vector": np.array([[0.5, -0.5]], dtype=np.float32),
    }
    model.predict(obs, deterministic=True)
    handle.remove()
    assert len(seen) == 1
    assert seen[0].dtype == th.float32
    assert float(seen[0].max()) == pytest.approx(1.0)
