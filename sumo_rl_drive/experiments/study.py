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
"""

from __future__ import annotations

import dataclasses
import math
import os
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    NonNegativeFloat,
    NonNegativeInt,
    PositiveInt,
    ValidationError,
    ValidationInfo,
    field_validator,
    model_validator,
)

from sumo_rl_drive.algos import ALGORITHMS
from sumo_rl_drive.common.yaml_files import read_mapping
from sumo_rl_drive.envs import ENVS
from sumo_rl_drive.envs.core import Isolation
from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.experiments.distill import BASELINE_TEACHER, DistillSpec, pixel_tasks
from sumo_rl_drive.experiments.hyperparams import (
    PROFILES,
    HyperparameterError,
    _merge,
    resolve_hyperparameters,
    train_dir,
)
from sumo_rl_drive.experiments.run import (
    DEFAULT_EVAL_EPISODES,
    DEFAULT_EVAL_EVERY,
    Device,
    KeepCheckpoints,
    RunSpec,
)
from sumo_rl_drive.experiments.runfiles import RunPaths, run_dir

ANY = "*"
"""The ``overrides`` key (and per-task mapping key) that applies to every task and algorithm."""

STUDY_FOLDER = ".studies"
"""Folder under ``--out`` for a study's own files (the Ray runner's storage)."""

ARMS_FOLDER = "arms"
"""Folder under ``--out`` of a study's arms: arm ``A``'s runs are in ``<out>/arms/A/``."""


class StudyError(SumoRlDriveError, ValueError):
    """A study file that is missing, not YAML, or invalid (names the file, key and reason)."""


class StudyFileNotFoundError(StudyError, FileNotFoundError):
    """The study file does not exist."""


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


class _Grid(BaseModel):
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
        return _unique(value, "task")

    @field_validator("algos")
    @classmethod
    def _check_algos(cls, value: tuple[str, ...]) -> tuple[str, ...]:
        for algo in value:
            if algo not in ALGORITHMS:
                raise ValueError(f"unknown algorithm {algo!r}; known: {', '.join(ALGORITHMS)}")
        return _unique(value, "algorithm")

    @field_validator("seeds")
    @classmethod
    def _check_seeds(cls, value: tuple[int, ...]) -> tuple[int, ...]:
        return _unique(value, "seed")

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

    def _run_specs(self, study: StudySpec) -> tuple[RunSpec, ...]:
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


class ArmSpec(_Grid):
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


class StudySpec(_Grid):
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
        _unique(tuple(arm.name for arm in value), "arm name")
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


def _unique(values: tuple[_T, ...], what: str) -> tuple[_T, ...]:
    repeated = sorted({str(v) for v in values if values.count(v) > 1})
    if repeated:
        raise ValueError(f"{what} listed more than once: {', '.join(repeated)}")
    return values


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


_NL, _END = "\n", "\n..."


def flatten_overrides(overrides: Mapping[str, Any], prefix: str = "") -> list[str]:
    """Nested overrides as ``train --set`` arguments, ``a.b=<value in YAML flow style>``.

    >>> flatten_overrides({"learning_starts": 100, "policy_kwargs": {"net_arch": [32, 32]}})
    ['learning_starts=100', 'policy_kwargs.net_arch=[32, 32]']
    """
    out = []
    for key, value in overrides.items():
        name = f"{prefix}{key}"
        if isinstance(value, Mapping) and value:
            out.extend(flatten_overrides(value, f"{name}."))
        else:
            text = yaml.safe_dump(value, default_flow_style=True, width=math.inf)
            out.append(f"{name}={text.removesuffix(_NL).removesuffix(_END)}")
    return out


def _absolute(value: str) -> str:
    return str(Path(value).absolute())


def teacher_args(teacher: DistillSpec) -> list[str]:
    """The ``train`` arguments of a DAgger student's settings: ``--teacher`` (a run folder
    made absolute), ``--labels``, ``--iterations``, ``--finetune-steps`` (when not 0) and a
    ``--distill KEY=VALUE`` for every other setting the study gave."""
    name = teacher.teacher
    args = [
        "--teacher", name if name == BASELINE_TEACHER else _absolute(name),
        "--labels", str(teacher.labels),
        "--iterations", str(teacher.iterations),
    ]  # fmt: skip
    if teacher.finetune_steps:
        args += ["--finetune-steps", str(teacher.finetune_steps)]
    given = {"teacher", "labels", "iterations", "finetune_steps"}
    others = teacher.model_dump(mode="json", include=teacher.model_fields_set - given)
    for item in flatten_overrides(others):
        args += ["--distill", item]
    return args


def train_args(
    run: RunSpec, out: str | os.PathLike[str], teacher: DistillSpec | None = None
) -> list[str]:
    """The arguments of ``sumo-rl-drive`` that train ``run`` into ``out`` (made absolute);
    with ``teacher``, as a DAgger student of it (:func:`teacher_args`)."""
    args = [
        "train",
        "--task", run.task,
        "--algo", run.algo,
        "--seed", str(run.seed),
        "--steps", str(run.steps),
        "--eval-every", str(run.eval_every),
        "--eval-episodes", str(run.eval_episodes),
        "--n-envs", str(run.n_envs),
    ]  # fmt: skip
    for item in flatten_overrides(run.overrides):
        args += ["--set", item]
    root = run.hyperparameter_root
    if root is not None:
        args += ["--hyperparameters", root if root in PROFILES else _absolute(root)]
    if teacher is not None:
        args += teacher_args(teacher)
    args += ["--out", str(Path(out).absolute()), "--device", run.device]
    if run.torch_threads is not None:
        args += ["--threads", str(run.torch_threads)]
    if not run.baseline:
        args.append("--no-baseline")
    if run.keep_checkpoints != "all":
        args += ["--keep-checkpoints", run.keep_checkpoints]
    if run.sim_isolation != "auto":
        args += ["--sim-isolation", run.sim_isolation]
    if run.observation != "default":
        args += ["--observation", run.observation]
    return [*args, "--resume", "--no-progress"]


def train_command(
    run: RunSpec,
    out: str | os.PathLike[str],
    python: str | None = None,
    teacher: DistillSpec | None = None,
) -> list[str]:
    """``python -m sumo_rl_drive.cli train ... --resume`` for ``run`` (python: this one)."""
    return [python or sys.executable, "-m", "sumo_rl_drive.cli", *train_args(run, out, teacher)]


def run_label(run: RunSpec) -> str:
    """``<task>/<algo>/seed<S>``."""
    return f"{run.task}/{run.algo}/seed{run.seed}"


def log_path(run: RunSpec, out: str | os.PathLike[str]) -> Path:
    """The log of a run's processes, next to its folder: ``<out>/<task>/<algo>/seed<S>.log``."""
    folder = run_dir(out, run.task, run.algo, run.seed)
    return folder.with_name(folder.name + ".log")


def is_finished(run: RunSpec, out: str | os.PathLike[str]) -> bool:
    """Whether the run's folder holds its summary (``result.json``)."""
    return RunPaths(run_dir(out, run.task, run.algo, run.seed)).result.is_file()


def study_dir(spec: StudySpec, out: str | os.PathLike[str]) -> Path:
    """The study's own folder, ``<out>/.studies/<name>`` (never inside a run folder)."""
    return Path(out) / STUDY_FOLDER / spec.name


def arm_dir(out: str | os.PathLike[str], arm: str) -> Path:
    """The folder of an arm's run folders, ``<out>/arms/<arm>`` (a runs folder of its own:
    ``sumo-rl-drive report <out>/arms/<arm>``)."""
    return Path(out) / ARMS_FOLDER / arm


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
