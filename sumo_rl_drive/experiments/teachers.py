"""The teachers of a distillation run (:mod:`sumo_rl_drive.experiments.distill`): they act in
the student's env with privileged state and give the absolute continuous action.

- :class:`BaselineTeacher`: ``"baseline"``, the task's classical controller;
- :class:`RunTeacher`: the folder of a run trained on the pixel task itself, on its vector
  sibling (``LaneKeepingPixels-v0`` -> ``LaneKeeping-v0``; it then acts on the sibling's vector
  observation built from the pixel env's state) or on the privileged observation;
- :func:`make_teacher` picks one by name, :func:`evaluate_teacher` runs one on the fixed seeds.
"""

from __future__ import annotations

import json
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any, Protocol

import gymnasium as gym
import numpy as np

from sumo_rl_drive.envs import env_id
from sumo_rl_drive.envs.actions import ActionSpec, make_action
from sumo_rl_drive.envs.observations import VECTORS, VectorObservation
from sumo_rl_drive.envs.scenario import load_scenario, scenario_path
from sumo_rl_drive.experiments.distill_spec import BASELINE_TEACHER, DistillError, vector_sibling
from sumo_rl_drive.experiments.evaluation import EvalResult, run_episodes
from sumo_rl_drive.experiments.runfiles import RunPaths


class Teacher(Protocol):
    """Acts in the student's env with privileged state: the absolute continuous action."""

    def reset(self, env: Any) -> None: ...

    def act(self, env: Any, obs: Any) -> np.ndarray: ...

    def identity(self) -> dict[str, Any]: ...


def current_controls(env: Any, channels: Sequence[str]) -> np.ndarray:
    """The car's current controls, as an array of the ``channels``."""
    current = env.unwrapped.agent.controls
    return np.array([getattr(current, c) for c in channels], np.float32)


class BaselineTeacher:
    """The task's classical controller (:func:`sumo_rl_drive.baselines.make_baseline`),
    limited to the student's view where the controller can be (``limit_to_view``: the
    obstacle-avoidance baseline changes lanes once the obstacle is inside the image, not at
    80 m where the student cannot see why)."""

    def __init__(self, task: str) -> None:
        from sumo_rl_drive.baselines import make_baseline

        self.task = task
        self.controller = make_baseline(task)
        self.view_ahead: float | None = None
        """the student's view ahead [m] the controller was limited to (None: not limited)"""

    def reset(self, env: Any) -> None:
        self.controller.reset(env)
        limit = getattr(self.controller, "limit_to_view", None)
        if limit is not None:
            self.view_ahead = float(env.unwrapped.config.view.ahead)
            limit(self.view_ahead)

    def act(self, env: Any, obs: Any) -> np.ndarray:
        return np.asarray(self.controller.act(env), np.float32)

    def identity(self) -> dict[str, Any]:
        out: dict[str, Any] = {"kind": BASELINE_TEACHER, "task": self.task}
        if getattr(self.controller, "limit_to_view", None) is not None:
            out["limited_to_view"] = True
        return out


class RunTeacher:
    """The deterministic policy of a trained run (its final model, or latest checkpoint).

    ``source``: what it acts on: ``"same"`` (the student's own observation), ``"vector"``
    (its vector sibling's observation, built from the env's state) or ``"privileged"``
    (``env.unwrapped.privileged_observation()``).
    """

    def __init__(self, folder: str | os.PathLike[str], task: str, device: str = "cpu") -> None:
        from sumo_rl_drive.experiments.policy import load_run_policy, run_settings

        self.folder = Path(folder)
        settings = run_settings(self.folder)
        run = settings["run"]
        teacher_task = str(run["task"])
        sibling = vector_sibling(task)
        observation = run.get("observation", settings.get("observation"))
        if observation == "privileged":
            self.source = "privileged"
        elif teacher_task == task:
            self.source = "same"
        elif teacher_task == sibling:
            self.source = "vector"
        else:
            allowed = " or ".join(t for t in (task, sibling) if t)
            raise DistillError(
                f"teacher {self.folder} was trained on {teacher_task}: not supported for a "
                f"{task} student (a teacher trained on {allowed}, or 'baseline')"
            )
        if teacher_task not in (task, sibling):
            raise DistillError(
                f"teacher {self.folder} was trained on {teacher_task}: not supported for a "
                f"{task} student"
            )
        config = load_scenario(scenario_path(teacher_task), False)
        student_config = load_scenario(scenario_path(task), False)
        if config.controls != student_config.controls:
            raise DistillError(
                f"teacher {self.folder} controls {config.controls!r}, a {task} student "
                f"{student_config.controls!r}"
            )
        if self.source == "vector" and config.frame_stack > 1:
            raise DistillError(
                f"teacher {self.folder} was trained on {teacher_task} with {config.frame_stack} "
                "stacked frames: not supported"
            )
        self.task = teacher_task
        self.policy = load_run_policy(self.folder, device=device)
        self._act = self.policy.act_fn()
        self._vector = VectorObservation(VECTORS[config.observation])
        self._spec: ActionSpec = make_action(config.controls, self.policy.action_type)
        self.result = _read_json(RunPaths(self.folder).result)

    def reset(self, env: Any) -> None:
        pass

    def _observe(self, env: Any, obs: Any) -> Any:
        if self.source == "same":
            return obs
        if self.source == "vector":
            return self._vector.observe(env.unwrapped.state)
        privileged = getattr(env.unwrapped, "privileged_observation", None)
        if privileged is None:
            raise DistillError(
                f"teacher {self.folder} trained on the privileged observation: not supported "
                f"(the {self.task} env has no privileged_observation())"
            )
        vector = privileged()
        wanted = self.policy.model.observation_space.shape
        if np.shape(vector) != wanted:
            raise DistillError(
                f"teacher {self.folder} acts on privileged vectors of shape {wanted}, the "
                f"{env.unwrapped.config.name} env gives {np.shape(vector)}: not supported"
            )
        return vector

    def act(self, env: Any, obs: Any) -> np.ndarray:
        action = self._act(self._observe(env, obs))
        if self._spec.discrete:  # relative control: its result is the absolute action
            current = env.unwrapped.agent.controls
            new = self._spec.apply(int(np.asarray(action).reshape(-1)[0]), current)
            return np.array([getattr(new, c) for c in self._spec.channels], np.float32)
        return np.clip(np.asarray(action, np.float32).reshape(-1), -1.0, 1.0)

    def identity(self) -> dict[str, Any]:
        final = (self.result or {}).get("final")
        return {
            "kind": "run",
            "folder": str(self.folder.resolve()),
            "task": self.task,
            "algo": self.policy.algo,
            "observation": self.source,
            "env_steps": self.policy.env_steps,
            "result": final,
        }


def make_teacher(teacher: str, task: str, device: str = "cpu") -> Teacher:
    """The teacher ``teacher`` names for a ``task`` student (see :class:`DistillSpec`).

    Raises:
        DistillError: a folder that does not exist or is not a run folder, or whose run was
            trained on a task the student's observation cannot be turned into.
    """
    if teacher == BASELINE_TEACHER:
        return BaselineTeacher(task)
    from sumo_rl_drive.experiments.policy import RunFolderError

    if not Path(teacher).is_dir():
        raise DistillError(
            f"teacher {teacher!r}: no such run folder (give a run folder or 'baseline')"
        )
    try:
        return RunTeacher(teacher, task, device)
    except RunFolderError as exc:
        raise DistillError(f"teacher {teacher!r}: {exc}") from None


def _read_json(path: Path) -> dict[str, Any] | None:
    if not path.is_file():
        return None
    data: dict[str, Any] = json.loads(path.read_text())
    return data


def evaluate_teacher(teacher: Teacher, task: str, seeds: Sequence[int]) -> EvalResult:
    """The teacher on the fixed-seed episodes, on the task's continuous variant."""
    env = gym.make(env_id(task))
    try:
        return run_episodes(
            env, lambda obs: teacher.act(env, obs), seeds, on_reset=lambda: teacher.reset(env)
        )
    finally:
        env.close()


__all__ = [
    "BaselineTeacher",
    "RunTeacher",
    "Teacher",
    "current_controls",
    "evaluate_teacher",
    "make_teacher",
]
