"""A study's runs as command lines and files: the ``sumo-rl-drive train`` arguments of a run
(:func:`train_args`, :func:`train_command`, a DAgger student's :func:`teacher_args`), its label,
its log and whether it finished, and the folder of an arm's runs. Re-exported by
:mod:`sumo_rl_drive.experiments.study`."""

from __future__ import annotations

import math
import os
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from sumo_rl_drive.experiments.distill import BASELINE_TEACHER, DistillSpec
from sumo_rl_drive.experiments.hyperparams import PROFILES
from sumo_rl_drive.experiments.run import RunSpec
from sumo_rl_drive.experiments.runfiles import RunPaths, run_dir

ARMS_FOLDER = "arms"
"""Folder under ``--out`` of a study's arms: arm ``A``'s runs are in ``<out>/arms/A/``."""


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
    if run.scenario is not None:
        args += ["--scenario", run.scenario]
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


def arm_dir(out: str | os.PathLike[str], arm: str) -> Path:
    """The folder of an arm's run folders, ``<out>/arms/<arm>`` (a runs folder of its own:
    ``sumo-rl-drive report <out>/arms/<arm>``)."""
    return Path(out) / ARMS_FOLDER / arm


__all__ = [
    "ARMS_FOLDER",
    "arm_dir",
    "flatten_overrides",
    "is_finished",
    "log_path",
    "run_label",
    "teacher_args",
    "train_args",
    "train_command",
]
