"""Studies: many runs described by one YAML file (``sumo-rl-drive study SPEC.yaml``).

A study file (:class:`StudySpec`) lists tasks, algorithms and seeds; :meth:`StudySpec.runs`
expands them into one :class:`~sumo_rl_drive.experiments.run.RunSpec` per (task, algo, seed),
each trained by its own ``sumo-rl-drive train ... --resume`` process (libsumo runs one
simulation per process). The runs write the usual run folders ``<out>/<task>/<algo>/seed<S>/``
and a log next to each, ``<out>/<task>/<algo>/seed<S>.log``; a study started again skips the
finished runs and resumes the killed ones from their last checkpoint.

A study may also have **arms** (:class:`ArmSpec`): named extra groups of runs, each with its own
tasks, algorithms, seeds, budgets, overrides and hyperparameter files (``hyperparameters: cpu``
or a folder), and optionally a ``teacher`` (the settings of a
:class:`~sumo_rl_drive.experiments.distill.DistillSpec`) that makes every run of the arm a DAgger
student. Arm ``A``'s runs go into ``<out>/arms/A/<task>/<algo>/seed<S>/``, a runs folder of its
own. :meth:`StudySpec.runs` is the main grid's runs, :meth:`StudySpec.all_runs` every run
(:class:`StudyRun`: its settings, folder and teacher), the grid's first.

- :func:`load_study` reads and validates a file: every (task, algo) pair's hyperparameters are
  resolved with the study's (or its arm's) overrides and files, so a bad override fails before
  anything trains;
- :func:`train_command` is a run's command line;
- :mod:`~sumo_rl_drive.experiments.local_runner` runs the commands with a local worker pool,
  :mod:`~sumo_rl_drive.experiments.ray_runner` as Ray Tune trials.

Every problem with a file is a :class:`StudyError` naming the file, the key and the reason.

The parts: :mod:`~sumo_rl_drive.experiments.study_arms` (the grid, :class:`ArmSpec`,
:class:`StudyRun`) and :mod:`~sumo_rl_drive.experiments.study_commands` (a run's command line,
label and log); this module reads a file and names them all.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path

from pydantic import Field, ValidationError, field_validator

from sumo_rl_drive.common.yaml_files import read_mapping
from sumo_rl_drive.envs.core import Isolation
from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.experiments.distill import DistillSpec
from sumo_rl_drive.experiments.hyperparams import train_dir
from sumo_rl_drive.experiments.run import Device, KeepCheckpoints, RunSpec
from sumo_rl_drive.experiments.study_arms import (
    ANY,
    NAME_PATTERN,
    ArmSpec,
    Grid,
    PerTask,
    Resources,
    StudyRun,
    unique,
)
from sumo_rl_drive.experiments.study_commands import (
    ARMS_FOLDER,
    arm_dir,
    flatten_overrides,
    is_finished,
    log_path,
    run_label,
    teacher_args,
    train_args,
    train_command,
)

STUDY_FOLDER = ".studies"
"""Folder under ``--out`` for a study's own files (the Ray runner's storage)."""


class StudyError(SumoRlDriveError, ValueError):
    """A study file that is missing, not YAML, or invalid (names the file, key and reason)."""


class StudyFileNotFoundError(StudyError, FileNotFoundError):
    """The study file does not exist."""


class StudySpec(Grid):
    """A study file: tasks × algorithms × seeds, their budgets and overrides, and its arms
    (frozen)."""

    resources: Resources = Field(default_factory=Resources, description="per run")
    device: Device = Field(default="auto", description="torch device of every run")
    baseline: bool = Field(
        default=True,
        description="evaluate the task's baseline controller at the end of every run",
    )
    keep_checkpoints: KeepCheckpoints = Field(
        default="all",
        description="checkpoint models each run keeps: every one, or the latest only",
    )
    sim_isolation: Isolation = Field(
        default="auto",
        description="where each run's training SUMO runs ('process': it survives a SUMO crash)",
    )
    arms: tuple[ArmSpec, ...] = Field(
        default=(),
        description=(
            "named extra groups of runs, each with its own tasks, algos, seeds, budgets, "
            "hyperparameters and optional teacher; runs in <out>/arms/<name>/"
        ),
    )

    @field_validator("arms")
    @classmethod
    def _check_arms(cls, value: tuple[ArmSpec, ...]) -> tuple[ArmSpec, ...]:
        unique(tuple(arm.name for arm in value), "arm name")
        return value

    def runs(self) -> tuple[RunSpec, ...]:
        """The main grid's runs: one per (task, algo, seed), in that order (tasks outermost);
        the arms' are in :meth:`all_runs`."""
        return self._run_specs(self)

    def arm(self, name: str) -> ArmSpec:
        """The arm called ``name``."""
        for arm in self.arms:
            if arm.name == name:
                return arm
        raise KeyError(name)

    def all_runs(self, out: str | os.PathLike[str]) -> tuple[StudyRun, ...]:
        """Every run of the study with ``out`` its folder of run folders: the main grid's
        (:meth:`runs`, into ``out``), then each arm's in the file's order (into
        ``<out>/arms/<name>``)."""
        root = Path(out)
        grid = tuple(StudyRun(run, root) for run in self.runs())
        arms = tuple(
            StudyRun(run, arm_dir(root, arm.name), arm.teacher, arm.name)
            for arm in self.arms
            for run in arm._run_specs(self)
        )
        return grid + arms

    def check_hyperparameters(self, source: str = "study") -> None:
        """Resolve every (task, algo) pair's file with its overrides and its hyperparameter
        files, the main grid's and every arm's.

        Raises:
            StudyError: a pair whose file is missing or whose overrides are invalid (the first
                few such pairs, each with its arm, the scopes that were applied and the
                reason).
        """
        problems = self._problems("", None)
        for arm in self.arms:
            problems += arm._problems(f"arm {arm.name}: ", arm.teacher)
        if problems:
            shown = problems[:5]
            more = len(problems) - len(shown)
            tail = f"\n(and {more} more pairs)" if more else ""
            raise StudyError(
                f"{source}: hyperparameters do not resolve:\n" + "\n".join(shown) + tail
            )


def _known_keys(loc: tuple[int | str, ...]) -> list[str]:
    if loc and loc[0] == "resources":
        return list(Resources.model_fields)
    if loc[:1] == ("arms",) and len(loc) > 3 and loc[2] == "teacher":
        return list(DistillSpec.model_fields)
    if loc[:1] == ("arms",) and len(loc) > 2:
        return list(ArmSpec.model_fields)
    return list(StudySpec.model_fields)


def _where(loc: tuple[int | str, ...], data: object) -> str:
    """An error's key, ``a.b.c``; an arm's index replaced by its name (``arms.student.x``)."""
    parts = [str(k) for k in loc]
    if len(loc) > 1 and loc[0] == "arms" and isinstance(loc[1], int):
        arms = data.get("arms") if isinstance(data, Mapping) else None
        arm = arms[loc[1]] if isinstance(arms, list) and loc[1] < len(arms) else None
        name = arm.get("name") if isinstance(arm, Mapping) else None
        if isinstance(name, str) and name:
            parts[1] = name
    return ".".join(parts) or "(top level)"


def validate_study(data: object, source: str = "study") -> StudySpec:
    """A :class:`StudySpec` from a mapping, its hyperparameters resolved (see
    :func:`load_study`); ``source`` names it in errors."""
    try:
        spec = StudySpec.model_validate(data)
    except ValidationError as exc:
        problems = []
        for err in exc.errors():
            loc = tuple(err["loc"])
            key = _where(loc, data)
            reason = err["msg"].removeprefix("Value error, ")
            if err["type"] == "extra_forbidden":
                reason = f"unknown key (known keys: {', '.join(_known_keys(loc))})"
            elif err["type"] not in ("missing", "value_error") and "input" in err and loc:
                reason = f"{reason} (got {err['input']!r})"
            problems.append(f"  {key}: {reason}")
        raise StudyError(f"{source}: invalid study:\n" + "\n".join(problems)) from None
    spec.check_hyperparameters(source)
    return spec


def bundled_studies() -> dict[str, Path]:
    """The study files the package carries (``train/studies/``), by name: smoke, cpu, ..."""
    folder = train_dir() / "studies"
    return {p.stem: p for p in sorted(folder.glob("*.yaml"))} if folder.is_dir() else {}


def study_path(path: str | os.PathLike[str]) -> Path:
    """``path`` if it exists; otherwise the bundled study it names, so that the documented
    ``train/studies/smoke.yaml`` (or ``smoke``) works in any folder and in an installed
    package. A path that names neither is returned as given (reading it reports it missing)."""
    given = Path(path)
    if given.exists():
        return given
    parts = given.parts
    bundled = bundled_studies()
    if len(parts) == 1 and given.suffix in ("", ".yaml") and given.stem in bundled:
        return bundled[given.stem]
    if parts[:2] == ("train", "studies") and len(parts) == 3 and given.stem in bundled:
        return bundled[given.stem]
    return given


def load_study(path: str | os.PathLike[str]) -> StudySpec:
    """Read and validate a study file (a path, or a bundled study's name: :func:`study_path`).

    Raises:
        StudyFileNotFoundError: the file does not exist.
        StudyError: not YAML, not a mapping, an unknown or invalid key (the known keys are
            listed), an unknown task or algorithm (the known ones are listed), or overrides that
            do not resolve for some (task, algo) pair.
    """
    file = study_path(path)
    data = read_mapping(file, StudyError, "study", "study settings", StudyFileNotFoundError)
    return validate_study(data, str(file))


def study_dir(spec: StudySpec, out: str | os.PathLike[str]) -> Path:
    """The study's own folder, ``<out>/.studies/<name>`` (never inside a run folder)."""
    return Path(out) / STUDY_FOLDER / spec.name


__all__ = [
    "ANY",
    "ARMS_FOLDER",
    "NAME_PATTERN",
    "STUDY_FOLDER",
    "ArmSpec",
    "PerTask",
    "Resources",
    "StudyError",
    "StudyFileNotFoundError",
    "StudyRun",
    "StudySpec",
    "arm_dir",
    "bundled_studies",
    "flatten_overrides",
    "is_finished",
    "load_study",
    "log_path",
    "run_label",
    "study_dir",
    "study_path",
    "teacher_args",
    "train_args",
    "train_command",
    "validate_study",
]
