"""Pieces shared by the algorithms: features extractors, losses, actor-critic policies."""

from sumo_rl_drive.algos.common.extractors import ImageVectorExtractor
from sumo_rl_drive.algos.common.losses import sampled_quantile_huber_loss
from sumo_rl_drive.algos.common.policies import (
    SharedExtractorSACPolicy,
    SharedExtractorTD3Policy,
    SharedExtractorTQCPolicy,
)

__all__ = [
    "ImageVectorExtractor",
    "SharedExtractorSACPolicy",
    "SharedExtractorTD3Policy",
    "SharedExtractorTQCPolicy",
    "sampled_quantile_huber_loss",
]
