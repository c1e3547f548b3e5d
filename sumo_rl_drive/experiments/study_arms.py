"""A study's grid and its arms: tasks × algorithms × seeds with their budgets, overrides and
hyperparameter files (:class:`Grid`, shared by :class:`~sumo_rl_drive.experiments.study.StudySpec`
and :class:`ArmSpec`), an arm's ``teacher``, and :class:`StudyRun`, one run of a study where it
goes. Re-exported by :mod:`sumo_rl_drive.experiments.study`."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from pathlib import Path
from typing import Any, Protocol, TypeVar

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    NonNegativeFloat,
    NonNegativeInt,
    PositiveInt,
    ValidationInfo,
    field_validator,
    model_validator,
)

from sumo_rl_drive.algos import ALGORITHMS
from sumo_rl_drive.envs import ENVS
from sumo_rl_drive.envs.core import Isolation
from sumo_rl_drive.experiments.distill import DistillSpec, pixel_tasks
from sumo_rl_drive.experiments.hyperparams import (
    PROFILES,
    HyperparameterError,
    _merge,
    resolve_hyperparameters,
)
from sumo_rl_drive.experiments.run import (
    DEFAULT_EVAL_EPISODES,
    DEFAULT_EVAL_EVERY,
    Device,
    KeepCheckpoints,
    RunSpec,
)
from sumo_rl_drive.experiments.runfiles import run_dir
from sumo_rl_drive.experiments.study_commands import (
    ARMS_FOLDER,
    is_finished,
    log_path,
    run_label,
    train_args,
    train_command,
)

ANY = "*"
"""The ``overrides`` key (and per-task mapping key) that applies to every task and algorithm."""

PerTask = int | dict[str, int]
"""One positive integer for every task, or a mapping task id -> positive integer (``"*"``:
the value of the tasks the mapping leaves out)."""


class Resources(BaseModel):
    """What one run (one process) needs."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    cpus: PositiveInt = Field(
        default=1, description="CPU cores per run [cores]; also the run's torch threads"
    )
    gpus: NonNegativeFloat = Field(
        default=0.0, description="GPUs per run [GPUs, fractions allowed] (Ray only)"
    )


NAME_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9_.-]*$"
"""The names of a study and of its arms: letters, digits, '_', '.', '-' (not first)."""


class SharedSettings(Protocol):
    """The settings a study gives every run of its grid and of its arms (a
    :class:`~sumo_rl_drive.experiments.study.StudySpec`'s)."""

    @property
    def resources(self) -> Resources: ...

    @property
    def device(self) -> Device: ...

    @property
    def baseline(self) -> bool: ...

    @property
    def keep_checkpoints(self) -> KeepCheckpoints: ...

    @property
    def sim_isolation(self) -> Isolation: ...


class Grid(BaseModel):
    """Tasks × algorithms × seeds with their budgets, overrides and hyperparameter files: the
    part a study's main grid and each of its arms have in common (frozen)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    name: str = Field(
        pattern=NAME_PATTERN,
        description="name (letters, digits, '_', '.', '-'); names the study's or arm's folder",
    )
    tasks: tuple[str, ...] = Field(min_length=1, description="task ids, e.g. 'LaneKeeping-v0'")
    algos: tuple[str, ...] = Field(min_length=1, description="algorithm keys, e.g. 'sac'")
    seeds: tuple[NonNegativeInt, ...] = Field(min_length=1, description="seeds of the runs")
    steps: PerTask = Field(
        description="environment steps per run [steps]: one number, or a mapping task -> steps"
    )
    eval_every: PerTask = Field(
        default=DEFAULT_EVAL_EVERY,
        description="environment steps between checkpoints [steps] (number or task mapping)",
    )
    eval_episodes: PerTask = Field(
        default=DEFAULT_EVAL_EPISODES,
        description="fixed-seed evaluation episodes per checkpoint (number or task mapping)",
    )
    n_envs: PositiveInt = Field(
        default=1,
        description="training envs per run (more than 1: make_vec_env, blocks here and in workers)",
    )
    overrides: dict[str, dict[str, Any]] = Field(
        default_factory=dict,
        description=(
            "hyperparameter overrides by scope: '*', an algo key, a task id or '<task>/<algo>', "
            "applied in that order (the more specific wins)"
        ),
    )
    hyperparameters: str | None = Field(
        default=None,
        description=(
            "hyperparameter files: a profile of PROFILES ('thesis', 'cpu') or a folder holding "
            "<task>/<algo>.yaml (none: the thesis files, train/)"
        ),
    )

    @field_validator("tasks")
    @classmethod
    def _check_tasks(cls, value: tuple[str, ...]) -> tuple[str, ...]:
        for task in value:
            if task not in ENVS:
                raise ValueError(f"unknown task {task!r}; known tasks: {', '.join(ENVS)}")
        return unique(value, "task")

    @field_validator("algos")
    @classmethod
    def _check_algos(cls, value: tuple[str, ...]) -> tuple[str, ...]:
        for algo in value:
            if algo not in ALGORITHMS:
                raise ValueError(f"unknown algorithm {algo!r}; known: {', '.join(ALGORITHMS)}")
        return unique(value, "algorithm")

    @field_validator("seeds")
    @classmethod
    def _check_seeds(cls, value: tuple[int, ...]) -> tuple[int, ...]:
        return unique(value, "seed")

    @field_validator("steps", "eval_every", "eval_episodes", mode="before")
    @classmethod
    def _check_per_task(cls, value: object, info: ValidationInfo) -> object:
        def positive(item: object, where: str) -> None:
            if isinstance(item, bool) or not isinstance(item, int) or item < 1:
                raise ValueError(f"{where}expected a positive integer, got {item!r}")

        if value is None and info.field_name == "steps":
            return value  # an arm's, with a teacher (ArmSpec); the study's: refused by its type
        if isinstance(value, Mapping):
            tasks = info.data.get("tasks", ())
            for key, item in value.items():
                if key != ANY and key not in tasks:
                    raise ValueError(
                        f"key {key!r} is not a task of this study (tasks: {', '.join(tasks)}; "
                        f"'{ANY}' for the others)"
                    )
                positive(item, f"{key}: ")
            missing = [t for t in tasks if t not in value]
            if missing and ANY not in value:
                raise ValueError(f"no value for {', '.join(missing)} (add them or a '{ANY}' key)")
        else:
            positive(value, "")
        return value

    @field_validator("overrides")
    @classmethod
    def _check_scopes(
        cls, value: dict[str, dict[str, Any]], info: ValidationInfo
    ) -> dict[str, dict[str, Any]]:
        tasks, algos = info.data.get("tasks", ()), info.data.get("algos", ())
        for key in value:
            task, sep, algo = key.partition("/")
            if key == ANY or (not sep and (key in tasks or key in algos)):
                continue
            if sep and task in tasks and algo in algos:
                continue
            raise ValueError(
                f"key {key!r} is not '{ANY}', an algorithm of this study ({', '.join(algos)}), "
                f"a task of this study ({', '.join(tasks)}) or '<task>/<algo>' of both"
            )
        return value

    @field_validator("hyperparameters")
    @classmethod
    def _check_profile(cls, value: str | None) -> str | None:
        if value is None or value in PROFILES or Path(value).is_dir():
            return value
        raise ValueError(
            f"{value!r} is neither a profile ({', '.join(PROFILES)}) nor a folder of "
            "hyperparameter files"
        )

    def per_task(self, field: str, task: str) -> int:
        """The value of ``steps``, ``eval_every`` or ``eval_episodes`` for ``task``."""
        value: PerTask = getattr(self, field)
        if isinstance(value, int):
            return value
        return value.get(task, value.get(ANY, 0))

    def override_scopes(self, task: str, algo: str) -> tuple[str, ...]:
        """The ``overrides`` keys that apply to ``(task, algo)``, least specific first."""
        scopes = (ANY, algo, task, f"{task}/{algo}")
        return tuple(key for key in scopes if key in self.overrides)

    def overrides_for(self, task: str, algo: str) -> dict[str, Any]:
        """The overrides of ``(task, algo)``: its scopes merged key by key, at every depth."""
        merged: dict[str, Any] = {}
        for key in self.override_scopes(task, algo):
            merged = _merge(merged, self.overrides[key])
        return merged

    def _steps(self, task: str) -> int:
        return self.per_task("steps", task)

    def _run_specs(self, study: SharedSettings) -> tuple[RunSpec, ...]:
        """One run per (task, algo, seed), tasks outermost; ``study``: the shared settings."""
        return tuple(
            RunSpec(
                task=task,
                algo=algo,
                seed=seed,
                steps=self._steps(task),
                eval_every=self.per_task("eval_every", task),
                eval_episodes=self.per_task("eval_episodes", task),
                n_envs=self.n_envs,
                overrides=self.overrides_for(task, algo),
                device=study.device,
                torch_threads=study.resources.cpus,
                baseline=study.baseline,
                keep_checkpoints=study.keep_checkpoints,
                hyperparameter_root=self.hyperparameters,
                sim_isolation=study.sim_isolation,
            )
            for task in self.tasks
            for algo in self.algos
            for seed in self.seeds
        )

    def _problems(self, where: str, teacher: DistillSpec | None) -> list[str]:
        problems = []
        for task in self.tasks:
            for algo in self.algos:
                try:
                    config = resolve_hyperparameters(
                        task, algo, self.overrides_for(task, algo), self.hyperparameters
                    )
                except HyperparameterError as exc:
                    scopes = ", ".join(repr(s) for s in self.override_scopes(task, algo))
                    applied = f" with overrides {scopes}" if scopes else ""
                    problems.append(f"{where}{task}/{algo}{applied}: {exc}")
                    continue
                if teacher is not None and config.normalize_observations:
                    problems.append(
                        f"{where}{task}/{algo}: normalize_observations is not supported by "
                        "distillation (a teacher arm's files must leave it off)"
                    )
        return problems


class ArmSpec(Grid):
    """An arm of a study: a named extra group of runs with its own tasks, algorithms, seeds,
    budgets, overrides and hyperparameter files, and optionally a ``teacher`` that makes every
    run a DAgger student (:class:`~sumo_rl_drive.experiments.distill.DistillSpec`). Its runs
    go into ``<out>/arms/<name>/``; the study's resources, device, baseline, keep_checkpoints
    and sim_isolation apply to them too (frozen)."""

    steps: PerTask | None = Field(  # type: ignore[assignment]
        default=None,
        description=(
            "environment steps per run [steps] (number or task mapping); required without a "
            "teacher, refused with one (a student's budget is labels x iterations + "
            "finetune_steps)"
        ),
    )
    teacher: DistillSpec | None = Field(
        default=None,
        description=(
            "distillation settings (teacher, labels, iterations, ...): every run of the arm is "
            "a pixel student distilled from the teacher (train --teacher)"
        ),
    )

    @model_validator(mode="after")
    def _check_teacher(self) -> ArmSpec:
        if self.teacher is None:
            if self.steps is None:
                raise ValueError(f"arm {self.name!r}: give steps (or a teacher)")
            return self
        if self.steps is not None:
            raise ValueError(
                f"arm {self.name!r} has a teacher: its budget is teacher.labels x "
                "teacher.iterations + teacher.finetune_steps; leave steps out"
            )
        if self.n_envs != 1:
            raise ValueError(f"arm {self.name!r} has a teacher: a student trains in one env")
        pixels = pixel_tasks()
        other = [task for task in self.tasks if task not in pixels]
        if other:
            raise ValueError(
                f"arm {self.name!r} has a teacher, which trains a pixel student: "
                f"{', '.join(other)} {'is' if len(other) == 1 else 'are'} not a pixel task "
                f"(pixel tasks: {', '.join(pixels)})"
            )
        return self

    def _steps(self, task: str) -> int:
        if self.teacher is not None:
            return self.teacher.total_labels + self.teacher.finetune_steps
        return self.per_task("steps", task)


@dataclasses.dataclass(frozen=True)
class StudyRun:
    """One run of a study where it goes: its settings, the folder of its run folder (the
    study's ``out``, or ``<out>/arms/<arm>``), its teacher (a DAgger student) and its arm
    (none: the main grid)."""

    spec: RunSpec
    out: Path
    teacher: DistillSpec | None = None
    arm: str | None = None

    @property
    def label(self) -> str:
        """``<task>/<algo>/seed<S>``, an arm's ``arms/<arm>/<task>/<algo>/seed<S>``."""
        prefix = f"{ARMS_FOLDER}/{self.arm}/" if self.arm is not None else ""
        return prefix + run_label(self.spec)

    @property
    def folder(self) -> Path:
        """Its run folder, ``<out>/<task>/<algo>/seed<S>``."""
        return run_dir(self.out, self.spec.task, self.spec.algo, self.spec.seed)

    @property
    def log(self) -> Path:
        """Its log, next to its folder (:func:`log_path`)."""
        return log_path(self.spec, self.out)

    def finished(self) -> bool:
        """Whether its folder holds its summary (``result.json``)."""
        return is_finished(self.spec, self.out)

    def args(self) -> list[str]:
        """Its ``sumo-rl-drive`` arguments (:func:`train_args`)."""
        return train_args(self.spec, self.out, self.teacher)

    def command(self, python: str | None = None) -> list[str]:
        """Its command line (:func:`train_command`)."""
        return train_command(self.spec, self.out, python, self.teacher)


_T = TypeVar("_T")


def unique(values: tuple[_T, ...], what: str) -> tuple[_T, ...]:
    repeated = sorted({str(v) for v in values if values.count(v) > 1})
    if repeated:
        raise ValueError(f"{what} listed more than once: {', '.join(repeated)}")
    return values


__all__ = [
    "ANY",
    "NAME_PATTERN",
    "ArmSpec",
    "Grid",
    "PerTask",
    "Resources",
    "SharedSettings",
    "StudyRun",
    "unique",
]
