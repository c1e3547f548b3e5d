"""Reinforcement-learning algorithms of the platform (thesis chapter 2).

SB3 ships DQN, DDPG, TD3 and SAC; sb3-contrib ships QR-DQN and TQC. This package adds, on the same
code base (policies, replay buffers, logger, callbacks, VecEnvs, save/load):

- :class:`DoubleDQN` (``sumo_rl_drive.algos.double_dqn``), SB3's DQN with the double-Q target;
- :class:`IQN` (``sumo_rl_drive.algos.iqn``), implicit quantile networks on sb3-contrib's QR-DQN;
- :class:`ImageVectorExtractor`, the Nature-CNN + vector features extractor of the pixel tasks;
- :class:`AugmentedDictReplayBuffer`, SB3's ``DictReplayBuffer`` with DrQ's random-shift image
  augmentation of the sampled observations and next observations;
- ``SharedExtractor*Policy``, actor-critic policies whose shared extractor is trained by the
  critic loss only (thesis 2.12.2; stock SB3 trains it with the actor loss).

:data:`ALGORITHMS` maps the eight algorithm keys (``dqn``, ``double_dqn``, ``qrdqn``, ``iqn``,
``ddpg``, ``td3``, ``sac``, ``tqc``) to their classes.
"""

from sb3_contrib import QRDQN, TQC
from stable_baselines3 import DDPG, DQN, SAC, TD3
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm

from sumo_rl_drive.algos.common.augmentation import AugmentedDictReplayBuffer
from sumo_rl_drive.algos.common.encoder import (
    FeatureReplayBuffer,
    FrozenEncoderExtractor,
    PixelEncoder,
    attach_encoder,
    set_encoder_weights,
)
from sumo_rl_drive.algos.common.extractors import ImageVectorExtractor
from sumo_rl_drive.algos.common.losses import sampled_quantile_huber_loss
from sumo_rl_drive.algos.common.policies import (
    SharedExtractorSACPolicy,
    SharedExtractorTD3Policy,
    SharedExtractorTQCPolicy,
)
from sumo_rl_drive.algos.double_dqn import DoubleDQN
from sumo_rl_drive.algos.iqn import IQN, IQNPolicy

ALGORITHMS: dict[str, type[OffPolicyAlgorithm]] = {
    "dqn": DQN,
    "double_dqn": DoubleDQN,
    "qrdqn": QRDQN,
    "iqn": IQN,
    "ddpg": DDPG,
    "td3": TD3,
    "sac": SAC,
    "tqc": TQC,
}
"""The eight off-policy algorithms of the thesis by their key: the one spelling used by the
hyperparameter files (``train/<task>/<key>.yaml``), the command line (``--algo``), study files
and run folders (``runs/<task>/<key>/``)."""

DISCRETE_ALGORITHMS: tuple[str, ...] = ("dqn", "double_dqn", "qrdqn", "iqn")
"""Algorithms for discrete (relative-control) action spaces."""

CONTINUOUS_ALGORITHMS: tuple[str, ...] = ("ddpg", "td3", "sac", "tqc")
"""Algorithms for continuous action spaces."""

SHARED_EXTRACTOR_POLICIES: dict[str, type] = {
    "ddpg": SharedExtractorTD3Policy,
    "td3": SharedExtractorTD3Policy,
    "sac": SharedExtractorSACPolicy,
    "tqc": SharedExtractorTQCPolicy,
}
"""Actor-critic policy whose shared extractor is trained by the critic only, per algorithm."""

__all__ = [
    "ALGORITHMS",
    "CONTINUOUS_ALGORITHMS",
    "DISCRETE_ALGORITHMS",
    "IQN",
    "SHARED_EXTRACTOR_POLICIES",
    "AugmentedDictReplayBuffer",
    "DoubleDQN",
    "FeatureReplayBuffer",
    "FrozenEncoderExtractor",
    "IQNPolicy",
    "ImageVectorExtractor",
    "PixelEncoder",
    "SharedExtractorSACPolicy",
    "SharedExtractorTD3Policy",
    "SharedExtractorTQCPolicy",
    "attach_encoder",
    "sampled_quantile_huber_loss",
    "set_encoder_weights",
]
