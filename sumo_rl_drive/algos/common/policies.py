"""Actor-critic policies whose shared features extractor is trained by the critic loss only.

Thesis 2.12.2: actor and critic may share the features extractor; the
gradients of the *actor* loss are then kept out of it, so the extractor is learnt by the critic
(policy evaluation), and the actor reads its features as constants.

Stock SB3 / sb3-contrib do the opposite. With ``share_features_extractor=True``, SB3's
``ContinuousCritic.forward`` (SAC, TD3, DDPG) and sb3-contrib's TQC ``Critic.forward`` compute the
features under ``th.set_grad_enabled(False)`` ("Learn the features extractor using the policy loss
only"), and SAC/TQC also leave the extractor out of the critic optimizer, while the actor computes
the features with gradient and its optimizer holds the extractor. So in stock SB3 only the actor
loss trains a shared extractor (``tests/algos/test_shared_extractor.py`` pins that behaviour).

The policies here reverse the routing; with ``share_features_extractor=False`` they are exactly
SB3's policies:

- the actor runs the shared extractor under ``th.no_grad()`` (``actor.detach_features``), and the
  actor optimizer holds only the actor's own layers;
- the critic runs the extractor with gradient for the critic loss, and the critic optimizer holds
  the extractor; when the critic is evaluated at actions that require a gradient -- the policy
  improvement pass of SAC/TQC, ``Q(s, pi(s))`` -- it runs the extractor under ``th.no_grad()``, so
  the actor loss reaches neither the extractor's gradients nor its compute graph. (TD3/DDPG's
  actor loss uses ``q1_forward``, which SB3 already runs without gradient into the extractor.)

Use them as the ``policy`` argument, e.g. ``SAC(SharedExtractorSACPolicy, env)`` or
``SAC(SharedExtractorSACPolicy, env, policy_kwargs=dict(features_extractor_kwargs=...))``
(``ImageVectorExtractor`` and ``share_features_extractor=True`` are their defaults). DDPG uses
:class:`SharedExtractorTD3Policy`, like SB3's DDPG uses TD3's policies.
"""

from __future__ import annotations

from typing import Any

import torch as th
from gymnasium import spaces
from sb3_contrib.tqc.policies import Actor as TQCActor
from sb3_contrib.tqc.policies import Critic as TQCCritic
from sb3_contrib.tqc.policies import TQCPolicy
from stable_baselines3.common.policies import BaseModel, ContinuousCritic
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from stable_baselines3.common.type_aliases import PyTorchObs, Schedule
from stable_baselines3.sac.policies import Actor as SACActor
from stable_baselines3.sac.policies import SACPolicy
from stable_baselines3.td3.policies import Actor as TD3Actor
from stable_baselines3.td3.policies import TD3Policy

from sumo_rl_drive.algos.common.extractors import ImageVectorExtractor

__all__ = [
    "CriticSharedFeaturesMixin",
    "DetachedFeaturesActorMixin",
    "SharedExtractorSACPolicy",
    "SharedExtractorTD3Policy",
    "SharedExtractorTQCPolicy",
]


class DetachedFeaturesActorMixin(BaseModel):
    """Actor mixin: with ``detach_features`` the features extractor runs without gradient."""

    detach_features: bool = False

    def extract_features(
        self, obs: PyTorchObs, features_extractor: BaseFeaturesExtractor
    ) -> th.Tensor:
        """Features of ``obs``; computed under ``th.no_grad()`` when ``detach_features``.

        :param obs: observations.
        :param features_extractor: the extractor to use.
        :return: the features.
        """
        if self.detach_features:
            with th.no_grad():
                return super().extract_features(obs, features_extractor)
        return super().extract_features(obs, features_extractor)


class CriticSharedFeaturesMixin(BaseModel):
    """Critic mixin: features with gradient, except at actions that carry a gradient when shared."""

    share_features_extractor: bool
    features_extractor: BaseFeaturesExtractor

    def critic_features(self, obs: PyTorchObs, actions: th.Tensor) -> th.Tensor:
        """Features of ``obs`` for the critic.

        Gradient flows into the extractor unless it is shared with the actor and ``actions``
        requires a gradient (then the call is the actor loss's ``Q(s, pi(s))``).

        :param obs: observations.
        :param actions: the actions the critic is evaluated at.
        :return: the features.
        """
        if self.share_features_extractor and actions.requires_grad:
            with th.no_grad():
                return self.extract_features(obs, self.features_extractor)
        return self.extract_features(obs, self.features_extractor)


class _TD3Actor(DetachedFeaturesActorMixin, TD3Actor):
    """SB3's TD3/DDPG actor with :class:`DetachedFeaturesActorMixin`."""


class _SACActor(DetachedFeaturesActorMixin, SACActor):
    """SB3's SAC actor with :class:`DetachedFeaturesActorMixin`."""


class _TQCActor(DetachedFeaturesActorMixin, TQCActor):
    """sb3-contrib's TQC actor with :class:`DetachedFeaturesActorMixin`."""


class _ContinuousCritic(CriticSharedFeaturesMixin, ContinuousCritic):
    """SB3's ``ContinuousCritic`` whose shared extractor is trained by the critic loss."""

    def forward(self, obs: th.Tensor, actions: th.Tensor) -> tuple[th.Tensor, ...]:
        """Q-values of every critic network.

        :param obs: observations.
        :param actions: actions.
        :return: one ``(batch, 1)`` tensor per critic.
        """
        qvalue_input = th.cat([self.critic_features(obs, actions), actions], dim=1)
        return tuple(q_net(qvalue_input) for q_net in self.q_networks)


class _TQCCritic(CriticSharedFeaturesMixin, TQCCritic):
    """sb3-contrib's TQC ``Critic`` whose shared extractor is trained by the critic loss."""

    def forward(self, obs: PyTorchObs, action: th.Tensor) -> th.Tensor:
        """Quantiles of every critic network.

        :param obs: observations.
        :param action: actions.
        :return: quantiles of shape ``(batch, n_critics, n_quantiles)``.
        """
        qvalue_input = th.cat([self.critic_features(obs, action), action], dim=1)
        return th.stack(tuple(qf(qvalue_input) for qf in self.q_networks), dim=1)


def _route_shared_extractor_to_critic(
    policy: TD3Policy | SACPolicy | TQCPolicy, lr_schedule: Schedule
) -> None:
    """Rebuild the optimizers: the critic's holds the shared extractor, the actor's does not."""
    actor_parameters = [
        param
        for name, param in policy.actor.named_parameters()
        if not name.startswith("features_extractor.")
    ]
    policy.actor.optimizer = policy.optimizer_class(  # type: ignore[call-arg]
        actor_parameters, lr=lr_schedule(1), **policy.optimizer_kwargs
    )
    policy.critic.optimizer = policy.optimizer_class(  # type: ignore[call-arg]
        policy.critic.parameters(), lr=lr_schedule(1), **policy.optimizer_kwargs
    )


class SharedExtractorTD3Policy(TD3Policy):
    """TD3/DDPG policy; a shared extractor is trained by the critic loss only (thesis 2.12.2).

    Same arguments as SB3's ``TD3Policy``; defaults
    ``features_extractor_class=ImageVectorExtractor`` and ``share_features_extractor=True``.
    """

    def __init__(
        self,
        observation_space: spaces.Space,
        action_space: spaces.Box,
        lr_schedule: Schedule,
        *,
        features_extractor_class: type[BaseFeaturesExtractor] = ImageVectorExtractor,
        share_features_extractor: bool = True,
        **kwargs: Any,
    ) -> None:
        super().__init__(
            observation_space,
            action_space,
            lr_schedule,
            features_extractor_class=features_extractor_class,
            share_features_extractor=share_features_extractor,
            **kwargs,
        )

    def _build(self, lr_schedule: Schedule) -> None:
        super()._build(lr_schedule)
        if self.share_features_extractor:
            _route_shared_extractor_to_critic(self, lr_schedule)

    def make_actor(self, features_extractor: BaseFeaturesExtractor | None = None) -> TD3Actor:
        """Build the actor (features detached when the extractor is shared)."""
        actor_kwargs = self._update_features_extractor(self.actor_kwargs, features_extractor)
        actor = _TD3Actor(**actor_kwargs).to(self.device)
        actor.detach_features = self.share_features_extractor
        return actor

    def make_critic(
        self, features_extractor: BaseFeaturesExtractor | None = None
    ) -> ContinuousCritic:
        """Build the critic (trains a shared extractor)."""
        critic_kwargs = self._update_features_extractor(self.critic_kwargs, features_extractor)
        return _ContinuousCritic(**critic_kwargs).to(self.device)


class SharedExtractorSACPolicy(SACPolicy):
    """SAC policy; a shared extractor is trained by the critic loss only (thesis 2.12.2).

    Same arguments as SB3's ``SACPolicy``; defaults
    ``features_extractor_class=ImageVectorExtractor`` and ``share_features_extractor=True``.
    """

    def __init__(
        self,
        observation_space: spaces.Space,
        action_space: spaces.Box,
        lr_schedule: Schedule,
        *,
        features_extractor_class: type[BaseFeaturesExtractor] = ImageVectorExtractor,
        share_features_extractor: bool = True,
        **kwargs: Any,
    ) -> None:
        super().__init__(
            observation_space,
            action_space,
            lr_schedule,
            features_extractor_class=features_extractor_class,
            share_features_extractor=share_features_extractor,
            **kwargs,
        )

    def _build(self, lr_schedule: Schedule) -> None:
        super()._build(lr_schedule)
        if self.share_features_extractor:
            _route_shared_extractor_to_critic(self, lr_schedule)

    def make_actor(self, features_extractor: BaseFeaturesExtractor | None = None) -> SACActor:
        """Build the actor (features detached when the extractor is shared)."""
        actor_kwargs = self._update_features_extractor(self.actor_kwargs, features_extractor)
        actor = _SACActor(**actor_kwargs).to(self.device)
        actor.detach_features = self.share_features_extractor
        return actor

    def make_critic(
        self, features_extractor: BaseFeaturesExtractor | None = None
    ) -> ContinuousCritic:
        """Build the critic (trains a shared extractor)."""
        critic_kwargs = self._update_features_extractor(self.critic_kwargs, features_extractor)
        return _ContinuousCritic(**critic_kwargs).to(self.device)


class SharedExtractorTQCPolicy(TQCPolicy):
    """TQC policy; a shared extractor is trained by the critic loss only (thesis 2.12.2).

    Same arguments as sb3-contrib's ``TQCPolicy``; defaults
    ``features_extractor_class=ImageVectorExtractor`` and ``share_features_extractor=True``.
    """

    def __init__(
        self,
        observation_space: spaces.Space,
        action_space: spaces.Box,
        lr_schedule: Schedule,
        *,
        features_extractor_class: type[BaseFeaturesExtractor] = ImageVectorExtractor,
        share_features_extractor: bool = True,
        **kwargs: Any,
    ) -> None:
        super().__init__(
            observation_space,
            action_space,
            lr_schedule,
            features_extractor_class=features_extractor_class,
            share_features_extractor=share_features_extractor,
            **kwargs,
        )

    def _build(self, lr_schedule: Schedule) -> None:
        super()._build(lr_schedule)
        if self.share_features_extractor:
            _route_shared_extractor_to_critic(self, lr_schedule)

    def _get_constructor_parameters(self) -> dict[str, Any]:
        # sb3-contrib's TQCPolicy leaves share_features_extractor out; keep it for policy loads.
        data = super()._get_constructor_parameters()
        data["share_features_extractor"] = self.share_features_extractor
        return data

    def make_actor(self, features_extractor: BaseFeaturesExtractor | None = None) -> TQCActor:
        """Build the actor (features detached when the extractor is shared)."""
        actor_kwargs = self._update_features_extractor(self.actor_kwargs, features_extractor)
        actor = _TQCActor(**actor_kwargs).to(self.device)
        actor.detach_features = self.share_features_extractor
        return actor

    def make_critic(self, features_extractor: BaseFeaturesExtractor | None = None) -> TQCCritic:
        """Build the critic (trains a shared extractor)."""
        critic_kwargs = self._update_features_extractor(self.critic_kwargs, features_extractor)
        return _TQCCritic(**critic_kwargs).to(self.device)
