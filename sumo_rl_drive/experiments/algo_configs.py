"""The hyperparameter models: one frozen pydantic model per algorithm.

:class:`DQNConfig` (DQN and Double DQN), :class:`QRDQNConfig`, :class:`IQNConfig`,
:class:`DDPGConfig`, :class:`TD3Config`, :class:`SACConfig`, :class:`TQCConfig`. A key a file
leaves out takes the model's default, which is the default of the algorithm's constructor (SB3,
sb3-contrib, or ours); unknown keys are refused. Every field's description gives its meaning and
unit. Files are read by :mod:`sumo_rl_drive.experiments.hyperparams`.

The settings they share and the models nested in them are in
:mod:`~sumo_rl_drive.experiments.config_parts` (re-exported here).
"""

from __future__ import annotations

from typing import Any, ClassVar

import gymnasium as gym
from pydantic import (
    Field,
    NonNegativeInt,
    PositiveFloat,
    PositiveInt,
    field_validator,
    model_validator,
)
from stable_baselines3.common.type_aliases import GymEnv

from sumo_rl_drive.experiments.config_parts import (
    FEATURES_EXTRACTORS,
    META_KEYS,
    ActionNoise,
    ActionType,
    EncoderSpec,
    ExtractorKwargs,
    IQNPolicyKwargs,
    OffPolicyConfig,
    PolicyKwargs,
    QRDQNPolicyKwargs,
    TQCPolicyKwargs,
)

_VALUE_POLICIES = ("MlpPolicy", "MultiInputPolicy")


class _ValueBasedConfig(OffPolicyConfig):
    """The DQN family: discrete actions, ε-greedy exploration, periodic target updates."""

    ACTION_TYPE: ClassVar[ActionType] = "discrete"
    POLICIES: ClassVar[tuple[str, ...]] = _VALUE_POLICIES

    batch_size: PositiveInt = Field(default=32, description="mini-batch size [transitions]")
    tau: float = Field(
        default=1.0, gt=0.0, le=1.0, description="Polyak coefficient of target updates (1: copy)"
    )
    train_freq: PositiveInt = Field(
        default=4, description="environment steps between gradient updates"
    )
    target_update_interval: PositiveInt = Field(
        default=10_000, description="environment steps between target-network updates (C)"
    )
    exploration_initial_eps: float = Field(
        default=1.0, ge=0.0, le=1.0, description="ε of ε-greedy at the start"
    )
    exploration_fraction: float = Field(
        ge=0.0, le=1.0, description="fraction of learn()'s total_timesteps over which ε decays"
    )
    exploration_final_eps: float = Field(ge=0.0, le=1.0, description="ε after the linear decay")
    max_grad_norm: PositiveFloat | None = Field(
        description="gradient-norm clipping threshold (none: no clipping)"
    )

    @model_validator(mode="after")
    def _check_eps(self) -> _ValueBasedConfig:
        if self.exploration_final_eps > self.exploration_initial_eps:
            raise ValueError("exploration_final_eps must not exceed exploration_initial_eps")
        return self


class DQNConfig(_ValueBasedConfig):
    """DQN and Double DQN (``stable_baselines3.DQN`` defaults)."""

    learning_rate: PositiveFloat = Field(default=1e-4, description="Adam step size")
    exploration_fraction: float = Field(
        default=0.1, ge=0.0, le=1.0, description="fraction of total_timesteps over which ε decays"
    )
    exploration_final_eps: float = Field(
        default=0.05, ge=0.0, le=1.0, description="ε after the linear decay"
    )
    max_grad_norm: PositiveFloat | None = Field(
        default=10.0,
        description="gradient-norm clipping threshold (DQN and Double DQN always clip: no none)",
    )

    @field_validator("max_grad_norm")
    @classmethod
    def _check_clipping(cls, value: float | None) -> float | None:
        if value is None:  # SB3's DQN clips unconditionally: None fails at the first update
            raise ValueError(
                "DQN and Double DQN always clip gradients: give a positive number (default 10)"
            )
        return value


class _QuantileConfig(_ValueBasedConfig):
    """Defaults shared by QR-DQN and IQN (``sb3_contrib.QRDQN``)."""

    learning_rate: PositiveFloat = Field(default=5e-5, description="Adam step size")
    exploration_fraction: float = Field(
        default=0.005, ge=0.0, le=1.0, description="fraction of total_timesteps over which ε decays"
    )
    exploration_final_eps: float = Field(
        default=0.01, ge=0.0, le=1.0, description="ε after the linear decay"
    )
    max_grad_norm: PositiveFloat | None = Field(
        default=None, description="gradient-norm clipping threshold (none: no clipping)"
    )


class QRDQNConfig(_QuantileConfig):
    """QR-DQN (``sb3_contrib.QRDQN`` defaults; ``n_quantiles`` is a policy argument)."""

    policy_kwargs: QRDQNPolicyKwargs = Field(description="network, extractor, quantiles")


class IQNConfig(_QuantileConfig):
    """IQN (:class:`sumo_rl_drive.algos.IQN` defaults; thesis m, m', m̃ are N, N', K)."""

    n_quantiles: PositiveInt = Field(
        default=64, description="fractions τ sampled for the current quantiles (thesis m)"
    )
    n_target_quantiles: PositiveInt = Field(
        default=64, description="fractions τ' sampled for the target quantiles (thesis m')"
    )
    n_action_quantiles: PositiveInt = Field(
        default=32, description="fractions averaged to act and pick the target action (m̃)"
    )
    policy_kwargs: IQNPolicyKwargs = Field(description="network, extractor, state embedding")
    n_cos: PositiveInt = Field(default=64, description="cosines of the fraction embedding")
    double_q: bool = Field(
        default=True, description="pick the target action with the online network"
    )


class _ActorCriticConfig(OffPolicyConfig):
    """DDPG, TD3, SAC, TQC: continuous actions, Polyak-averaged targets every update."""

    ACTION_TYPE: ClassVar[ActionType] = "continuous"

    batch_size: PositiveInt = Field(default=256, description="mini-batch size [transitions]")
    tau: float = Field(
        default=0.005, gt=0.0, le=1.0, description="Polyak coefficient of target updates"
    )
    train_freq: PositiveInt = Field(
        default=1, description="environment steps between training phases"
    )


class DDPGConfig(_ActorCriticConfig):
    """DDPG (``stable_baselines3.DDPG`` defaults, except that no noise means none)."""

    POLICIES: ClassVar[tuple[str, ...]] = (*_VALUE_POLICIES, "SharedExtractorTD3Policy")

    learning_rate: PositiveFloat = Field(default=1e-3, description="Adam step size")
    action_noise: ActionNoise | None = Field(
        default=None, description="exploration noise on the actor's action (none: no noise)"
    )

    def algorithm_kwargs(self, env: GymEnv) -> dict[str, Any]:
        """Constructor arguments; the noise is sized to the env's action space."""
        kwargs = super().algorithm_kwargs(env)
        if self.action_noise is not None:
            kwargs["action_noise"] = self.action_noise.build(gym.spaces.flatdim(env.action_space))
        return kwargs


class TD3Config(DDPGConfig):
    """TD3 (``stable_baselines3.TD3`` defaults)."""

    policy_delay: PositiveInt = Field(
        default=2, description="critic updates per actor and target update"
    )
    target_policy_noise: float = Field(
        default=0.2, ge=0.0, description="σ of the target-policy smoothing noise [action units]"
    )
    target_noise_clip: float = Field(
        default=0.5, ge=0.0, description="clip c of the smoothing noise [action units]"
    )


class SACConfig(_ActorCriticConfig):
    """SAC (``stable_baselines3.SAC`` defaults)."""

    POLICIES: ClassVar[tuple[str, ...]] = (*_VALUE_POLICIES, "SharedExtractorSACPolicy")

    learning_rate: PositiveFloat = Field(default=3e-4, description="Adam step size")
    ent_coef: str | float = Field(
        default="auto",
        description="entropy temperature α: a number, 'auto' (learnt) or 'auto_<initial α>'",
    )
    target_update_interval: PositiveInt = Field(
        default=1, description="gradient updates between target updates (thesis C)"
    )
    target_entropy: str | float = Field(
        default="auto", description="target entropy of the learnt α: a number or 'auto' = -dim A"
    )

    @field_validator("ent_coef")
    @classmethod
    def _check_ent_coef(cls, value: str | float) -> str | float:
        if isinstance(value, str):
            initial = value.removeprefix("auto_")
            valid = value == "auto" or (initial != value and _is_positive_float(initial))
        else:
            valid = value > 0.0
        if not valid:
            raise ValueError("must be a positive number, 'auto' or 'auto_<positive number>'")
        return value

    @field_validator("target_entropy")
    @classmethod
    def _check_target_entropy(cls, value: str | float) -> str | float:
        if isinstance(value, str) and value != "auto":
            raise ValueError("must be a number or 'auto'")
        return value


class TQCConfig(SACConfig):
    """TQC (``sb3_contrib.TQC`` defaults; quantiles and critics are policy arguments)."""

    POLICIES: ClassVar[tuple[str, ...]] = (*_VALUE_POLICIES, "SharedExtractorTQCPolicy")

    policy_kwargs: TQCPolicyKwargs = Field(description="networks, extractor, quantiles, critics")
    top_quantiles_to_drop_per_net: NonNegativeInt = Field(
        default=2, description="largest target atoms dropped per critic (thesis d)"
    )

    @model_validator(mode="after")
    def _check_drop(self) -> TQCConfig:
        if self.top_quantiles_to_drop_per_net >= self.policy_kwargs.n_quantiles:
            raise ValueError(
                "top_quantiles_to_drop_per_net must be smaller than policy_kwargs.n_quantiles"
            )
        return self


def _is_positive_float(text: str) -> bool:
    try:
        return float(text) > 0.0
    except ValueError:
        return False


__all__ = [
    "FEATURES_EXTRACTORS",
    "META_KEYS",
    "ActionNoise",
    "ActionType",
    "DDPGConfig",
    "DQNConfig",
    "EncoderSpec",
    "ExtractorKwargs",
    "IQNConfig",
    "IQNPolicyKwargs",
    "OffPolicyConfig",
    "PolicyKwargs",
    "QRDQNConfig",
    "QRDQNPolicyKwargs",
    "SACConfig",
    "TD3Config",
    "TQCConfig",
    "TQCPolicyKwargs",
]
