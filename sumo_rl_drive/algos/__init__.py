"""Reinforcement-learning algorithms of the platform (SPEC section 3, thesis chapter 2).

SB3 ships DQN, DDPG, TD3 and SAC; sb3-contrib ships QR-DQN and TQC. This package adds, on the same
code base (policies, replay buffers, logger, callbacks, VecEnvs, save/load):

- :class:`DoubleDQN` (``sumo_rl_drive.algos.double_dqn``), SB3's DQN with the double-Q target;
- :class:`IQN` (``sumo_rl_drive.algos.iqn``), implicit quantile networks on sb3-contrib's QR-DQN;
- :class:`ImageVectorExtractor`, the Nature-CNN + vector features extractor of the pixel tasks;
- ``SharedExtractor*Policy``, actor-critic policies whose shared extractor is trained by the
  critic loss only (thesis 2.12.2; stock SB3 trains it with the actor loss).

:data:`ALGORITHMS` maps the eight algorithm names of the thesis to their classes.
"""

from sb3_contrib import QRDQN, TQC
from stable_baselines3 import DDPG, DQN, SAC, TD3
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm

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
    "DQN": DQN,
    "DoubleDQN": DoubleDQN,
    "QRDQN": QRDQN,
    "IQN": IQN,
    "DDPG": DDPG,
    "TD3": TD3,
    "SAC": SAC,
    "TQC": TQC,
}
"""The eight off-policy algorithms of the thesis, by name."""

DISCRETE_ALGORITHMS: tuple[str, ...] = ("DQN", "DoubleDQN", "QRDQN", "IQN")
"""Algorithms for discrete (relative-control) action spaces."""

CONTINUOUS_ALGORITHMS: tuple[str, ...] = ("DDPG", "TD3", "SAC", "TQC")
"""Algorithms for continuous action spaces."""

SHARED_EXTRACTOR_POLICIES: dict[str, type] = {
    "DDPG": SharedExtractorTD3Policy,
    "TD3": SharedExtractorTD3Policy,
    "SAC": SharedExtractorSACPolicy,
    "TQC": SharedExtractorTQCPolicy,
}
"""Actor-critic policy whose shared extractor is trained by the critic only, per algorithm."""

__all__ = [
    "ALGORITHMS",
    "CONTINUOUS_ALGORITHMS",
    "DISCRETE_ALGORITHMS",
    "IQN",
    "SHARED_EXTRACTOR_POLICIES",
    "DoubleDQN",
    "IQNPolicy",
    "ImageVectorExtractor",
    "SharedExtractorSACPolicy",
    "SharedExtractorTD3Policy",
    "SharedExtractorTQCPolicy",
    "sampled_quantile_huber_loss",
]
