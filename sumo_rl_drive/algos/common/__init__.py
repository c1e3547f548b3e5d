"""Pieces shared by the algorithms: features extractors, losses, actor-critic policies, the
random-shift augmentation and its replay buffer, the training precision."""

from sumo_rl_drive.algos.common.augmentation import AugmentedDictReplayBuffer, random_shift
from sumo_rl_drive.algos.common.extractors import ImageVectorExtractor
from sumo_rl_drive.algos.common.losses import sampled_quantile_huber_loss
from sumo_rl_drive.algos.common.policies import (
    SharedExtractorSACPolicy,
    SharedExtractorTD3Policy,
    SharedExtractorTQCPolicy,
)
from sumo_rl_drive.algos.common.precision import bf16_supported, train_precision

__all__ = [
    "AugmentedDictReplayBuffer",
    "ImageVectorExtractor",
    "SharedExtractorSACPolicy",
    "SharedExtractorTD3Policy",
    "SharedExtractorTQCPolicy",
    "bf16_supported",
    "random_shift",
    "sampled_quantile_huber_loss",
    "train_precision",
]
