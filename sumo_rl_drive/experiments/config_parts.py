"""The parts of the hyperparameter models: :class:`OffPolicyConfig`, the settings every
off-policy algorithm has (and :data:`META_KEYS`, its keys that are not constructor arguments),
and the models nested in a file: ``policy_kwargs`` (:class:`PolicyKwargs` and the per-algorithm
subclasses, :class:`ExtractorKwargs`), ``action_noise`` (:class:`ActionNoise`) and
``pretrained_encoder`` (:class:`EncoderSpec`). The per-algorithm models are in
:mod:`sumo_rl_drive.experiments.algo_configs`, which re-exports these.
"""

from __future__ import annotations

from typing import Any, ClassVar, Literal

import numpy as np
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    NonNegativeInt,
    PositiveFloat,
    PositiveInt,
    field_validator,
    model_validator,
)
from stable_baselines3.common.noise import NormalActionNoise
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from stable_baselines3.common.type_aliases import GymEnv

from sumo_rl_drive.algos import (
    SHARED_EXTRACTOR_POLICIES,
    FeatureReplayBuffer,
    FrozenEncoderExtractor,
    ImageVectorExtractor,
)

ActionType = Literal["discrete", "continuous"]

FEATURES_EXTRACTORS: dict[str, type[BaseFeaturesExtractor]] = {
    "ImageVectorExtractor": ImageVectorExtractor,
}
"""Features extractors a file may name, by the name used in the file."""


class _Frozen(BaseModel):
    # no NaN or infinite numbers: each would load and then break training
    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)


class ExtractorKwargs(_Frozen):
    """Keyword arguments of :class:`~sumo_rl_drive.algos.ImageVectorExtractor`."""

    cnn_output_dim: PositiveInt = Field(
        default=256, description="size e of the image embedding after the Nature CNN [units]"
    )
    vector_net_arch: tuple[PositiveInt, ...] | None = Field(
        default=None,
        description="hidden widths of a ReLU MLP on the vector part [units]; none: pass-through",
    )


class PolicyKwargs(_Frozen):
    """``policy_kwargs`` shared by every algorithm."""

    net_arch: tuple[PositiveInt, ...] = Field(
        min_length=1,
        description=(
            "hidden widths of the ReLU MLP(s) after the extractor [units per layer]: Q-network "
            "(IQN: head after the product with the cosine embedding), or actor and critics alike"
        ),
    )
    features_extractor_class: Literal["ImageVectorExtractor"] | None = Field(
        default=None,
        description=(
            "features extractor for Dict(image, vector) observations; none: the policy's own "
            "(Flatten for MlpPolicy; ImageVectorExtractor for the SharedExtractor policies)"
        ),
    )
    features_extractor_kwargs: ExtractorKwargs | None = Field(
        default=None, description="arguments of the features extractor"
    )

    def to_sb3(self) -> dict[str, Any]:
        """The ``policy_kwargs`` dict for the algorithm's constructor (classes resolved)."""
        out: dict[str, Any] = self.model_dump(
            exclude={"net_arch", "features_extractor_class", "features_extractor_kwargs"}
        )
        out["net_arch"] = list(self.net_arch)
        if self.features_extractor_class is not None:
            out["features_extractor_class"] = FEATURES_EXTRACTORS[self.features_extractor_class]
        if self.features_extractor_kwargs is not None:
            kwargs = self.features_extractor_kwargs
            out["features_extractor_kwargs"] = {
                "cnn_output_dim": kwargs.cnn_output_dim,
                "vector_net_arch": (
                    None if kwargs.vector_net_arch is None else list(kwargs.vector_net_arch)
                ),
            }
        return out


class QRDQNPolicyKwargs(PolicyKwargs):
    """``policy_kwargs`` of QR-DQN."""

    n_quantiles: PositiveInt = Field(
        default=200, description="number of fixed quantile midpoints per action"
    )


class IQNPolicyKwargs(PolicyKwargs):
    """``policy_kwargs`` of IQN."""

    state_net_arch: tuple[PositiveInt, ...] = Field(
        default=(),
        description=(
            "hidden widths of a ReLU MLP between the features extractor and the product with the "
            "cosine embedding (the state embedding psi) [units per layer]; empty: the extractor's "
            "output itself"
        ),
    )

    def to_sb3(self) -> dict[str, Any]:
        out = super().to_sb3()
        out["state_net_arch"] = list(self.state_net_arch)
        return out


class TQCPolicyKwargs(PolicyKwargs):
    """``policy_kwargs`` of TQC."""

    n_quantiles: PositiveInt = Field(
        default=25, description="number of quantiles m of each critic's return distribution"
    )
    n_critics: PositiveInt = Field(default=2, description="number of distributional critics n")


class ActionNoise(_Frozen):
    """Exploration noise added to the deterministic action (thesis 2.5: ε ~ N(0, σ))."""

    type: Literal["normal"] = Field(
        default="normal", description="noise process: independent Gaussian noise per step"
    )
    sigma: PositiveFloat = Field(
        description="standard deviation σ per action component [action units; actions in [-1, 1]]"
    )

    def build(self, n_actions: int) -> NormalActionNoise:
        """The SB3 noise object for an action vector of ``n_actions`` components."""
        return NormalActionNoise(
            mean=np.zeros(n_actions), sigma=np.full(n_actions, self.sigma, dtype=np.float64)
        )


class EncoderSpec(_Frozen):
    """A frozen image encoder pretrained before RL, whose features the replay buffer stores
    (the CPU profile of the pixel tasks; :mod:`sumo_rl_drive.experiments.encoders`)."""

    target: Literal["privileged", "autoencoder"] = Field(
        default="privileged",
        description=(
            "what the encoder learns to give: the privileged vector of the same step (what "
            "the image shows, as numbers) or the image itself (an autoencoder)"
        ),
    )
    features_dim: PositiveInt = Field(default=64, description="encoder output size [units]")
    frames: PositiveInt = Field(
        default=20_000, description="frames collected with the noisy baseline controller [frames]"
    )
    epochs: PositiveInt = Field(default=8, description="passes over the frames [epochs]")
    batch_size: PositiveInt = Field(default=128, description="mini-batch size [frames]")
    learning_rate: PositiveFloat = Field(default=1e-3, description="Adam step size")
    action_noise: float = Field(
        default=0.3,
        ge=0.0,
        le=2.0,
        description=(
            "largest σ of the Gaussian noise on the baseline's actions while collecting; each "
            "episode draws its σ from [0, action_noise] [action units]"
        ),
    )


META_KEYS = frozenset(
    {
        "action_type",
        "policy",
        "policy_kwargs",
        "normalize_observations",
        "pretrained_encoder",
        "augmentation",
    }
)
"""Keys of a file that are not constructor arguments of the algorithm as they stand."""


class OffPolicyConfig(_Frozen):
    """Settings every off-policy algorithm has; the subclasses add their own.

    Meta keys (``action_type``, ``policy``, ``policy_kwargs``, ``normalize_observations``) are
    not constructor arguments as they stand; every other field is passed to the algorithm's
    constructor unchanged.
    """

    ACTION_TYPE: ClassVar[ActionType]
    POLICIES: ClassVar[tuple[str, ...]]

    action_type: ActionType = Field(
        description="the env's action_type: 'discrete' (relative control) or 'continuous'"
    )
    policy: str = Field(
        description="policy alias (MlpPolicy, MultiInputPolicy) or a SharedExtractor*Policy"
    )
    policy_kwargs: PolicyKwargs = Field(description="network architecture and extractor")
    normalize_observations: bool = Field(
        default=False,
        description=(
            "scale the vector observation (the 'vector' part of a Dict observation; images are "
            "untouched) by a running mean and standard deviation (SB3's VecNormalize, clipped at "
            "10 standard deviations; rewards unchanged); the statistics are saved with every "
            "checkpoint and used to evaluate it"
        ),
    )
    pretrained_encoder: EncoderSpec | None = Field(
        default=None,
        description=(
            "learn on the features of a frozen, pretrained image encoder, stored in the replay "
            "buffer in place of the images (policy MultiInputPolicy; none: learn the CNN by RL)"
        ),
    )
    augmentation: Literal["none", "random_shift"] = Field(
        default="none",
        description=(
            "image augmentation of every sampled mini-batch: none, or DrQ's random shift "
            "(4-pixel replicate pad and random crop, obs and next obs independently)"
        ),
    )
    learning_rate: PositiveFloat = Field(description="Adam step size (all networks)")
    buffer_size: PositiveInt = Field(
        default=1_000_000, description="replay buffer capacity [transitions]"
    )
    learning_starts: NonNegativeInt = Field(
        default=100, description="environment steps collected before the first gradient update"
    )
    batch_size: PositiveInt = Field(description="mini-batch size [transitions per update]")
    tau: float = Field(gt=0.0, le=1.0, description="Polyak coefficient of target updates (1: copy)")
    gamma: float = Field(default=0.99, ge=0.0, lt=1.0, description="discount factor γ")
    train_freq: PositiveInt = Field(description="environment steps between training phases")
    gradient_steps: int = Field(
        default=1,
        ge=-1,
        description="gradient updates per training phase (-1: as many as environment steps)",
    )
    n_steps: PositiveInt = Field(default=1, description="n of the n-step return targets")

    @field_validator("action_type")
    @classmethod
    def _check_action_type(cls, value: str) -> str:
        if value != cls.ACTION_TYPE:
            raise ValueError(f"this algorithm needs action_type {cls.ACTION_TYPE!r}")
        return value

    @field_validator("policy")
    @classmethod
    def _check_policy(cls, value: str) -> str:
        if value not in cls.POLICIES:
            raise ValueError(
                f"unknown policy for this algorithm (known: {', '.join(cls.POLICIES)})"
            )
        return value

    @field_validator("gradient_steps")
    @classmethod
    def _check_gradient_steps(cls, value: int) -> int:
        if value == 0:
            raise ValueError("must be -1 or at least 1")
        return value

    @model_validator(mode="after")
    def _check_extractor(self) -> OffPolicyConfig:
        kwargs = self.policy_kwargs
        if self.policy == "MlpPolicy" and kwargs.features_extractor_class is not None:
            raise ValueError(
                "policy_kwargs.features_extractor_class needs Dict observations: use "
                "MultiInputPolicy (or a SharedExtractor*Policy), not MlpPolicy"
            )
        shared = self.policy.startswith("SharedExtractor")
        if (
            kwargs.features_extractor_kwargs is not None
            and kwargs.features_extractor_class is None
            and not shared
        ):
            raise ValueError(
                "policy_kwargs.features_extractor_kwargs given without features_extractor_class"
            )
        if self.augmentation != "none" and self.policy == "MlpPolicy":
            raise ValueError("augmentation needs images: use it on a pixel task's Dict policy")
        if self.pretrained_encoder is not None:
            if self.policy != "MultiInputPolicy":
                raise ValueError(
                    "pretrained_encoder needs policy MultiInputPolicy (the frozen encoder "
                    "replaces the extractor that a SharedExtractor policy would train)"
                )
            if kwargs.features_extractor_class is not None or self.augmentation != "none":
                raise ValueError(
                    "pretrained_encoder sets the features extractor itself and stores features, "
                    "not images: leave out policy_kwargs.features_extractor_class and augmentation"
                )
        return self

    def algorithm_kwargs(self, env: GymEnv) -> dict[str, Any]:
        """Constructor arguments besides ``policy``, ``env``, ``seed`` and run settings."""
        kwargs = {name: getattr(self, name) for name in type(self).model_fields}
        for name in META_KEYS:
            kwargs.pop(name)
        kwargs["policy_kwargs"] = self.policy_kwargs.to_sb3()
        if self.pretrained_encoder is not None:
            dim = self.pretrained_encoder.features_dim
            kwargs["policy_kwargs"] |= {
                "features_extractor_class": FrozenEncoderExtractor,
                "features_extractor_kwargs": {"encoder_dim": dim},
                "normalize_images": False,  # the encoder scales the images itself
            }
            kwargs["replay_buffer_class"] = FeatureReplayBuffer
            kwargs["replay_buffer_kwargs"] = {"encoder_dim": dim}
        if self.augmentation == "random_shift":
            from sumo_rl_drive.algos.common.augmentation import AugmentedDictReplayBuffer

            kwargs["replay_buffer_class"] = AugmentedDictReplayBuffer
        return kwargs

    def policy_class(self) -> str | type:
        """The policy argument: an SB3 alias string or a SharedExtractor*Policy class."""
        for policy in SHARED_EXTRACTOR_POLICIES.values():
            if policy.__name__ == self.policy:
                return policy
        return self.policy


__all__ = [
    "FEATURES_EXTRACTORS",
    "META_KEYS",
    "ActionNoise",
    "ActionType",
    "EncoderSpec",
    "ExtractorKwargs",
    "IQNPolicyKwargs",
    "OffPolicyConfig",
    "PolicyKwargs",
    "QRDQNPolicyKwargs",
    "TQCPolicyKwargs",
]
