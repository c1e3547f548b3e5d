"""The settings of a distillation run (:mod:`sumo_rl_drive.experiments.distill`): the
:class:`DistillSpec`, its error, the pixel tasks a student can be distilled for, the columns of
``distill.csv``, and the run folder's ``config.yaml`` (written at the start, checked on resume).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    NonNegativeInt,
    PositiveFloat,
    PositiveInt,
    field_validator,
)

from sumo_rl_drive.envs import ENVS
from sumo_rl_drive.envs.scenario import load_scenario, scenario_path
from sumo_rl_drive.experiments.evaluation import eval_seeds
from sumo_rl_drive.experiments.hyperparams import OffPolicyConfig, hyperparameter_path
from sumo_rl_drive.experiments.run import RunError, RunSpec
from sumo_rl_drive.experiments.runfiles import RunPaths, read_settings

BASELINE_TEACHER = "baseline"
"""The ``teacher`` that names the task's classical controller."""

DISTILL_FIELDS: tuple[str, ...] = (
    "env_steps",
    "iteration",
    "beta",
    "new_labels",
    "dataset",
    "teacher_share",
    "loss",
    "collect_s",
    "fit_s",
    "eval_s",
    "wall_s",
    "reward_per_step",
    "termination_rate",
)
"""Columns of ``distill.csv``, one row per DAgger iteration: labels so far (the ``env_steps``
of ``evaluations.csv``), the iteration (from 0), its beta, the labels it collected, the rows of
the data set after it, the share of its steps the teacher's action was executed, the training
loss (mean over the last epoch's batches: squared error of the action, or cross-entropy), the
time collecting, training and evaluating took [s], the run's training wall-clock time after it
[s] (evaluations excluded), and the evaluation's reward per step and termination rate."""


class DistillSpec(BaseModel):
    """How a student is distilled from its teacher (validated; unknown keys are refused)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    teacher: str = Field(
        description="'baseline' (the task's controller) or the folder of a trained run"
    )
    labels: PositiveInt = Field(
        default=2000, description="teacher labels (environment steps) per DAgger iteration [steps]"
    )
    iterations: PositiveInt = Field(default=4, description="DAgger iterations")
    epochs: PositiveInt = Field(
        default=4, description="passes over the whole data set after each collection"
    )
    batch_size: PositiveInt = Field(default=64, description="rows per gradient step")
    learning_rate: PositiveFloat = Field(
        default=3e-4, description="Adam step size of the supervised training (a fresh Adam per "
        "iteration)"
    )  # fmt: skip
    beta: tuple[float, ...] = Field(
        default=(1.0, 0.5, 0.25, 0.0),
        description=(
            "probability that the teacher's action is executed at a step, per iteration (the "
            "last value repeats); the student's deterministic action otherwise"
        ),
    )
    balance: float = Field(
        default=0.0,
        ge=0.0,
        le=1.0,
        description=(
            "rows drawn by the inverse frequency of their label's bin to this power (0: "
            "uniform; 1: a rare label, e.g. a lane change, as often as straight driving) [-]"
        ),
    )
    dataset_cap: PositiveInt = Field(
        default=50_000, description="rows kept in the aggregated data set (oldest dropped) [rows]"
    )
    episode_steps: PositiveInt = Field(
        default=1000,
        description="collection episodes are cut after this many steps (more starts) [steps]",
    )
    finetune_steps: NonNegativeInt = Field(
        default=0,
        description="environment steps of RL fine-tuning after distillation (0: none) [steps]",
    )

    @field_validator("beta")
    @classmethod
    def _check_beta(cls, value: tuple[float, ...]) -> tuple[float, ...]:
        if not value:
            raise ValueError("give at least one beta")
        bad = [b for b in value if not 0.0 <= b <= 1.0]
        if bad:
            raise ValueError(f"every beta is a probability in [0, 1], got {bad}")
        return value

    def beta_at(self, iteration: int) -> float:
        """The beta of iteration ``iteration`` (from 0)."""
        return self.beta[min(iteration, len(self.beta) - 1)]

    @property
    def total_labels(self) -> int:
        return self.labels * self.iterations


class DistillError(RunError):
    """A distillation that cannot start as asked: the task, the teacher, the settings."""


# ---------------------------------------------------------------------- tasks


def pixel_tasks() -> list[str]:
    """The tasks that observe pixels (the ones a student can be distilled for)."""
    return [task for task in ENVS if load_scenario(scenario_path(task), False).pixels]


def vector_sibling(task: str) -> str | None:
    """The vector task of a pixel task (``LaneKeepingPixels-v0`` -> ``LaneKeeping-v0``)."""
    sibling = task.replace("Pixels", "")
    return sibling if sibling != task and sibling in ENVS else None


def check_pixel_task(task: str) -> None:
    if task not in ENVS:
        raise DistillError(f"unknown task {task!r}; known tasks: {', '.join(ENVS)}")
    if task not in pixel_tasks():
        raise DistillError(
            f"distillation trains a pixel student: {task} is not a pixel task (pixel tasks: "
            f"{', '.join(pixel_tasks())})"
        )


# ---------------------------------------------------------------------- the run folder's settings


MAY_CHANGE_RUN = frozenset(
    {"steps", "device", "torch_threads", "baseline", "keep_checkpoints", "sim_isolation"}
)
MAY_CHANGE_DISTILL = frozenset({"iterations", "finetune_steps"})


def distill_settings(
    run: RunSpec, distill: DistillSpec, config: OffPolicyConfig, teacher: dict[str, Any]
) -> dict[str, Any]:
    """The ``config.yaml`` of a distillation run."""
    return {
        "run": run.model_dump(mode="json"),
        "hyperparameter_file": str(
            hyperparameter_path(run.task, run.algo, run.hyperparameter_root)
        ),
        "hyperparameters": config.model_dump(mode="json"),
        "eval_seeds": list(eval_seeds(run.eval_episodes)),
        "distill": distill.model_dump(mode="json"),
        "teacher": teacher,
        "labels": distill.total_labels,
    }


def check_same_run(paths: RunPaths, now: Mapping[str, Any]) -> None:
    """Refuse to resume a run folder whose stored settings differ from ``now`` (beyond the
    keys that may change)."""
    stored = read_settings(paths.config, DistillError)
    if "distill" not in stored:
        raise DistillError(
            f"{paths.root} holds a run that is not a distillation; use another --out"
        )
    changed = []
    for section, free in (("run", MAY_CHANGE_RUN), ("hyperparameters", frozenset()),
                          ("distill", MAY_CHANGE_DISTILL)):  # fmt: skip
        before, after = stored.get(section, {}), now[section]
        for key in sorted(set(before) | set(after)):
            if key not in free and before.get(key) != after.get(key):
                changed.append(f"{section}.{key}: {before.get(key)!r} -> {after.get(key)!r}")
    if changed:
        raise DistillError(
            f"{paths.root}: cannot resume with other settings than the run started with "
            f"({'; '.join(changed)}); use another --out or --seed"
        )


def dataset_path(paths: RunPaths, labels: int) -> Path:
    """The data set saved with the checkpoint at ``labels``."""
    return paths.checkpoints / f"dataset_{labels}.npz"


def distill_path(paths: RunPaths) -> Path:
    """``distill.csv`` of a run folder (:data:`DISTILL_FIELDS`)."""
    return paths.root / "distill.csv"


__all__ = [
    "BASELINE_TEACHER",
    "DISTILL_FIELDS",
    "MAY_CHANGE_DISTILL",
    "MAY_CHANGE_RUN",
    "DistillError",
    "DistillSpec",
    "check_pixel_task",
    "check_same_run",
    "dataset_path",
    "distill_path",
    "distill_settings",
    "pixel_tasks",
    "vector_sibling",
]
