r"""Policies of :class:`~sumo_rl_drive.algos.iqn.IQN` (implicit quantile networks).

Architecture (IQN paper, Dabney et al. 2018, section 3; thesis 2.12.1):

.. math:: \theta(s, \cdot, \tau) = f\big(\psi(s) \odot \phi(\tau)\big) \in \mathbb{R}^{|A|}

- :math:`\psi(s)`: the state embedding -- the output of the policy's features extractor (for pixel
  tasks :class:`~sumo_rl_drive.algos.common.extractors.ImageVectorExtractor`: CNN embedding
  concatenated with the vector part), optionally followed by a ReLU MLP ``state_net_arch``
  (default none, as in the thesis where :math:`\phi` maps to :math:`d' = d + \dim S_2`).
- :math:`\phi(\tau)_j = \mathrm{ReLU}\big(\sum_{i=0}^{n-1} \cos(\pi i \tau) w_{ij} + b_j\big)`:
  the cosine embedding with ``n_cos = 64`` cosines, ``i = 0 .. n_cos - 1`` as in the paper and the
  thesis (Dopamine's reference code uses ``i = 1 .. n``; the ``i = 0`` term is a constant that the
  bias could absorb), a linear layer to the state-embedding size, then ReLU.
- :math:`\odot`: element-wise product, broadcast over the sampled fractions.
- :math:`f`: a ReLU MLP ``net_arch`` with one output per action.

Acting: ``Q(s, a) = mean_k theta(s, a, tau_k)`` over ``n_action_quantiles = 32`` fractions
``tau_k ~ U[0, 1]`` (thesis Algorithm 2.7 lines 8-9), then argmax. With ``deterministic=True`` and
``midpoint_action_taus=True`` (default) the fractions are the midpoints ``(k + 0.5) / K`` instead,
a deterministic quadrature of the same integral, so that evaluating a saved agent with fixed
environment seeds is reproducible. Training-time acting (SB3 calls ``predict`` with
``deterministic=False``) always samples.
"""

from __future__ import annotations

import math
from typing import Any

import torch as th
from gymnasium import spaces
from stable_baselines3.common.policies import BasePolicy
from stable_baselines3.common.torch_layers import (
    BaseFeaturesExtractor,
    CombinedExtractor,
    FlattenExtractor,
    NatureCNN,
    create_mlp,
)
from stable_baselines3.common.type_aliases import PyTorchObs, Schedule
from torch import nn

__all__ = [
    "CnnPolicy",
    "CosineEmbedding",
    "IQNNetwork",
    "IQNPolicy",
    "MlpPolicy",
    "MultiInputPolicy",
]


class CosineEmbedding(nn.Module):
    r"""Cosine embedding of quantile fractions: ``ReLU(Linear(cos(pi * i * tau)))``, i = 0..n_cos-1.

    :param n_cos: number of cosines ``n``.
    :param embedding_dim: output size (the state-embedding size it is multiplied with).
    """

    frequencies: th.Tensor

    def __init__(self, n_cos: int, embedding_dim: int) -> None:
        super().__init__()
        if n_cos < 1:
            raise ValueError(f"n_cos must be >= 1, got {n_cos}")
        self.n_cos = n_cos
        self.embedding_dim = embedding_dim
        self.register_buffer(
            "frequencies", math.pi * th.arange(n_cos, dtype=th.float32), persistent=False
        )
        self.linear = nn.Linear(n_cos, embedding_dim)

    def forward(self, taus: th.Tensor) -> th.Tensor:
        """Embed fractions.

        :param taus: quantile fractions in ``[0, 1]``, shape ``(batch, n_taus)``.
        :return: embeddings of shape ``(batch, n_taus, embedding_dim)``.
        """
        cosines = th.cos(taus.unsqueeze(-1) * self.frequencies)
        return th.relu(self.linear(cosines))


class IQNNetwork(BasePolicy):
    """Implicit quantile network ``theta(s, a, tau)`` for a discrete action space.

    :param observation_space: observation space.
    :param action_space: discrete action space.
    :param features_extractor: the features extractor (state embedding ``psi``).
    :param features_dim: its output size.
    :param n_cos: number of cosines of the fraction embedding.
    :param n_action_quantiles: number ``K`` of fractions averaged to act.
    :param net_arch: hidden widths of the head ``f`` after the product (default ``[64, 64]``).
    :param state_net_arch: hidden widths of an optional ReLU MLP between the features extractor and
        the product (default ``[]``: the extractor output is the state embedding).
    :param activation_fn: activation of the MLPs.
    :param normalize_images: whether SB3 divides image observations by 255.
    :param midpoint_action_taus: act on midpoint fractions when ``deterministic=True``.
    """

    action_space: spaces.Discrete

    def __init__(
        self,
        observation_space: spaces.Space,
        action_space: spaces.Discrete,
        features_extractor: BaseFeaturesExtractor,
        features_dim: int,
        n_cos: int = 64,
        n_action_quantiles: int = 32,
        net_arch: list[int] | None = None,
        state_net_arch: list[int] | None = None,
        activation_fn: type[nn.Module] = nn.ReLU,
        normalize_images: bool = True,
        midpoint_action_taus: bool = True,
    ) -> None:
        super().__init__(
            observation_space,
            action_space,
            features_extractor=features_extractor,
            normalize_images=normalize_images,
        )
        if n_action_quantiles < 1:
            raise ValueError(f"n_action_quantiles must be >= 1, got {n_action_quantiles}")
        self.net_arch = [64, 64] if net_arch is None else list(net_arch)
        self.state_net_arch = [] if state_net_arch is None else list(state_net_arch)
        self.activation_fn = activation_fn
        self.features_dim = features_dim
        self.n_cos = n_cos
        self.n_action_quantiles = n_action_quantiles
        self.midpoint_action_taus = midpoint_action_taus

        state_layers: list[nn.Module] = []
        embedding_dim = features_dim
        for width in self.state_net_arch:
            state_layers += [nn.Linear(embedding_dim, width), activation_fn()]
            embedding_dim = width
        self.state_net = nn.Sequential(*state_layers)
        self.embedding_dim = embedding_dim
        self.tau_embedding = CosineEmbedding(n_cos, embedding_dim)
        action_dim = int(self.action_space.n)
        self.head = nn.Sequential(
            *create_mlp(embedding_dim, action_dim, self.net_arch, activation_fn)
        )

    def forward(self, obs: PyTorchObs, taus: th.Tensor) -> th.Tensor:
        """Quantile values at the given fractions.

        :param obs: observations (batch first).
        :param taus: fractions, shape ``(batch, n_taus)``.
        :return: ``theta(s, a, tau)`` of shape ``(batch, n_taus, n_actions)``.
        """
        state_embedding = self.state_net(self.extract_features(obs, self.features_extractor))
        if taus.ndim != 2 or taus.shape[0] != state_embedding.shape[0]:
            raise ValueError(
                f"taus must have shape (batch={state_embedding.shape[0]}, n_taus), "
                f"got {tuple(taus.shape)}"
            )
        hidden = state_embedding.unsqueeze(1) * self.tau_embedding(taus)
        return self.head(hidden)

    def sample_taus(self, batch_size: int, n_taus: int) -> th.Tensor:
        """Draw fractions ``tau ~ U[0, 1]`` (torch's global generator, seeded by SB3).

        :param batch_size: number of observations.
        :param n_taus: fractions per observation.
        :return: a ``(batch_size, n_taus)`` tensor on the network's device.
        """
        return th.rand(batch_size, n_taus, device=self.device)

    def midpoint_taus(self, batch_size: int, n_taus: int) -> th.Tensor:
        """The midpoint fractions ``(k + 0.5) / n_taus`` for every observation.

        :param batch_size: number of observations.
        :param n_taus: fractions per observation.
        :return: a ``(batch_size, n_taus)`` tensor on the network's device.
        """
        taus = (th.arange(n_taus, device=self.device, dtype=th.float32) + 0.5) / n_taus
        return taus.unsqueeze(0).expand(batch_size, n_taus)

    def q_values(self, obs: PyTorchObs, taus: th.Tensor) -> th.Tensor:
        """Q-values as the mean quantile over the given fractions.

        :param obs: observations.
        :param taus: fractions, shape ``(batch, n_taus)``.
        :return: ``(batch, n_actions)`` Q-values.
        """
        return self(obs, taus).mean(dim=1)

    def _predict(self, observation: PyTorchObs, deterministic: bool = True) -> th.Tensor:
        batch_size = _batch_size(observation)
        if deterministic and self.midpoint_action_taus:
            taus = self.midpoint_taus(batch_size, self.n_action_quantiles)
        else:
            taus = self.sample_taus(batch_size, self.n_action_quantiles)
        return self.q_values(observation, taus).argmax(dim=1).reshape(-1)

    def _get_constructor_parameters(self) -> dict[str, Any]:
        data = super()._get_constructor_parameters()
        data.update(
            dict(
                net_arch=self.net_arch,
                state_net_arch=self.state_net_arch,
                features_dim=self.features_dim,
                n_cos=self.n_cos,
                n_action_quantiles=self.n_action_quantiles,
                activation_fn=self.activation_fn,
                features_extractor=self.features_extractor,
                midpoint_action_taus=self.midpoint_action_taus,
            )
        )
        return data


def _batch_size(observation: PyTorchObs) -> int:
    if isinstance(observation, dict):
        return int(next(iter(observation.values())).shape[0])
    return int(observation.shape[0])


class IQNPolicy(BasePolicy):
    """Policy with an online and a target implicit quantile network, for IQN.

    :param observation_space: observation space.
    :param action_space: discrete action space.
    :param lr_schedule: learning-rate schedule.
    :param n_cos: number of cosines of the fraction embedding (default 64).
    :param n_action_quantiles: fractions ``K`` averaged to act (default 32).
    :param net_arch: hidden widths of the head after the product (default ``[64, 64]``;
        ``[512]`` with ``NatureCNN``, the IQN paper's Atari head).
    :param state_net_arch: hidden widths between the extractor and the product (default none).
    :param activation_fn: activation function.
    :param features_extractor_class: features extractor class.
    :param features_extractor_kwargs: its keyword arguments.
    :param normalize_images: whether to divide image observations by 255.
    :param optimizer_class: optimizer class (default Adam).
    :param optimizer_kwargs: optimizer keyword arguments, excluding the learning rate.
    :param midpoint_action_taus: act on midpoint fractions when ``deterministic=True``.
    """

    quantile_net: IQNNetwork
    quantile_net_target: IQNNetwork

    def __init__(
        self,
        observation_space: spaces.Space,
        action_space: spaces.Discrete,
        lr_schedule: Schedule,
        n_cos: int = 64,
        n_action_quantiles: int = 32,
        net_arch: list[int] | None = None,
        state_net_arch: list[int] | None = None,
        activation_fn: type[nn.Module] = nn.ReLU,
        features_extractor_class: type[BaseFeaturesExtractor] = FlattenExtractor,
        features_extractor_kwargs: dict[str, Any] | None = None,
        normalize_images: bool = True,
        optimizer_class: type[th.optim.Optimizer] = th.optim.Adam,
        optimizer_kwargs: dict[str, Any] | None = None,
        midpoint_action_taus: bool = True,
    ) -> None:
        super().__init__(
            observation_space,
            action_space,
            features_extractor_class,
            features_extractor_kwargs,
            optimizer_class=optimizer_class,
            optimizer_kwargs=optimizer_kwargs,
            normalize_images=normalize_images,
        )
        if net_arch is None:
            net_arch = [512] if features_extractor_class == NatureCNN else [64, 64]
        self.net_arch = net_arch
        self.state_net_arch = [] if state_net_arch is None else list(state_net_arch)
        self.activation_fn = activation_fn
        self.n_cos = n_cos
        self.n_action_quantiles = n_action_quantiles
        self.midpoint_action_taus = midpoint_action_taus
        self.net_args = {
            "observation_space": self.observation_space,
            "action_space": self.action_space,
            "n_cos": n_cos,
            "n_action_quantiles": n_action_quantiles,
            "net_arch": self.net_arch,
            "state_net_arch": self.state_net_arch,
            "activation_fn": self.activation_fn,
            "normalize_images": normalize_images,
            "midpoint_action_taus": midpoint_action_taus,
        }
        self._build(lr_schedule)

    def _build(self, lr_schedule: Schedule) -> None:
        self.quantile_net = self.make_quantile_net()
        self.quantile_net_target = self.make_quantile_net()
        self.quantile_net_target.load_state_dict(self.quantile_net.state_dict())
        self.quantile_net_target.set_training_mode(False)
        self.optimizer = self.optimizer_class(  # type: ignore[call-arg]
            self.quantile_net.parameters(),
            lr=lr_schedule(1),
            **self.optimizer_kwargs,
        )

    def make_quantile_net(self) -> IQNNetwork:
        """Build one implicit quantile network with its own features extractor.

        :return: the network, on the policy's device.
        """
        net_args = self._update_features_extractor(self.net_args, features_extractor=None)
        return IQNNetwork(**net_args).to(self.device)

    def forward(self, obs: PyTorchObs, deterministic: bool = True) -> th.Tensor:
        """Greedy actions (see :meth:`IQNNetwork._predict`).

        :param obs: observations.
        :param deterministic: use midpoint fractions (if enabled) instead of sampled ones.
        :return: actions, shape ``(batch,)``.
        """
        return self._predict(obs, deterministic=deterministic)

    def _predict(self, obs: PyTorchObs, deterministic: bool = True) -> th.Tensor:
        return self.quantile_net._predict(obs, deterministic=deterministic)

    def _get_constructor_parameters(self) -> dict[str, Any]:
        data = super()._get_constructor_parameters()
        data.update(
            dict(
                n_cos=self.n_cos,
                n_action_quantiles=self.n_action_quantiles,
                net_arch=self.net_arch,
                state_net_arch=self.state_net_arch,
                activation_fn=self.activation_fn,
                lr_schedule=self._dummy_schedule,
                optimizer_class=self.optimizer_class,
                optimizer_kwargs=self.optimizer_kwargs,
                features_extractor_class=self.features_extractor_class,
                features_extractor_kwargs=self.features_extractor_kwargs,
                midpoint_action_taus=self.midpoint_action_taus,
            )
        )
        return data

    def set_training_mode(self, mode: bool) -> None:
        """Put the online network in training or evaluation mode (the target stays in eval).

        :param mode: True for training mode.
        """
        self.quantile_net.set_training_mode(mode)
        self.training = mode


MlpPolicy = IQNPolicy


class CnnPolicy(IQNPolicy):
    """:class:`IQNPolicy` with SB3's ``NatureCNN`` extractor by default (image observations)."""

    def __init__(
        self,
        observation_space: spaces.Space,
        action_space: spaces.Discrete,
        lr_schedule: Schedule,
        n_cos: int = 64,
        n_action_quantiles: int = 32,
        net_arch: list[int] | None = None,
        state_net_arch: list[int] | None = None,
        activation_fn: type[nn.Module] = nn.ReLU,
        features_extractor_class: type[BaseFeaturesExtractor] = NatureCNN,
        features_extractor_kwargs: dict[str, Any] | None = None,
        normalize_images: bool = True,
        optimizer_class: type[th.optim.Optimizer] = th.optim.Adam,
        optimizer_kwargs: dict[str, Any] | None = None,
        midpoint_action_taus: bool = True,
    ) -> None:
        super().__init__(
            observation_space,
            action_space,
            lr_schedule,
            n_cos=n_cos,
            n_action_quantiles=n_action_quantiles,
            net_arch=net_arch,
            state_net_arch=state_net_arch,
            activation_fn=activation_fn,
            features_extractor_class=features_extractor_class,
            features_extractor_kwargs=features_extractor_kwargs,
            normalize_images=normalize_images,
            optimizer_class=optimizer_class,
            optimizer_kwargs=optimizer_kwargs,
            midpoint_action_taus=midpoint_action_taus,
        )


class MultiInputPolicy(IQNPolicy):
    """:class:`IQNPolicy` with SB3's ``CombinedExtractor`` by default (``Dict`` observations)."""

    def __init__(
        self,
        observation_space: spaces.Space,
        action_space: spaces.Discrete,
        lr_schedule: Schedule,
        n_cos: int = 64,
        n_action_quantiles: int = 32,
        net_arch: list[int] | None = None,
        state_net_arch: list[int] | None = None,
        activation_fn: type[nn.Module] = nn.ReLU,
        features_extractor_class: type[BaseFeaturesExtractor] = CombinedExtractor,
        features_extractor_kwargs: dict[str, Any] | None = None,
        normalize_images: bool = True,
        optimizer_class: type[th.optim.Optimizer] = th.optim.Adam,
        optimizer_kwargs: dict[str, Any] | None = None,
        midpoint_action_taus: bool = True,
    ) -> None:
        super().__init__(
            observation_space,
            action_space,
            lr_schedule,
            n_cos=n_cos,
            n_action_quantiles=n_action_quantiles,
            net_arch=net_arch,
            state_net_arch=state_net_arch,
            activation_fn=activation_fn,
            features_extractor_class=features_extractor_class,
            features_extractor_kwargs=features_extractor_kwargs,
            normalize_images=normalize_images,
            optimizer_class=optimizer_class,
            optimizer_kwargs=optimizer_kwargs,
            midpoint_action_taus=midpoint_action_taus,
        )
