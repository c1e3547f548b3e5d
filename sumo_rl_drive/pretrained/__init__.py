"""The trained policies shipped with the package, one per task that has one.

>>> from sumo_rl_drive import pretrained
>>> pretrained.available()                     # the tasks with a shipped model  # doctest: +SKIP
>>> policy = pretrained.load("LaneKeepingPixels-v0")                            # doctest: +SKIP
>>> env = gym.make("sumo_rl_drive/LaneKeepingPixels-v0", **policy.env_kwargs())  # doctest: +SKIP
>>> action, _ = policy.predict(obs)            # raw observations, deterministic  # doctest: +SKIP

``policy.model`` is the SB3 model. ``pretrained.info(task)`` is its ``result.json``: its
evaluation beside the baseline's on the same seeds, the threshold it meets, and the commit,
versions and CPU that made it. docs/models.md lists what is shipped.
"""

from sumo_rl_drive.experiments.pretrained import (
    THRESHOLDS,
    PretrainedError,
    Threshold,
    available,
    info,
    load,
    model_dir,
    models_dir,
    threshold,
)

__all__ = [
    "THRESHOLDS",
    "PretrainedError",
    "Threshold",
    "available",
    "info",
    "load",
    "model_dir",
    "models_dir",
    "threshold",
]
