"""The trained policies the package ships: one folder per task under ``models/``.

A shipped folder is a slim run folder (what
:func:`~sumo_rl_drive.experiments.policy.load_run_policy` reads):

* ``config.yaml``: the run's settings;
* ``model.zip``: the final model, its optimiser state emptied and without a replay buffer;
* ``vecnormalize.pkl``: the observation statistics, where the run normalised observations;
* ``result.json``: its evaluation on fixed seeds beside the baseline's (and a student's
  teacher's), the seeds, the commits and versions that trained and evaluated it, the CPU;
* ``README.md``: its model card.

``sumo_rl_drive.tools.ship_model`` writes one from a run folder.

The thresholds a shipped model must meet are those the pixel-learning work set for each task
(:data:`THRESHOLDS`, one entry per task and method); the tests evaluate every shipped model on
two of its seeds against its recorded figures and its threshold.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from sumo_rl_drive.common.resources import data_dir
from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.experiments.policy import RunPolicy, load_run_policy

Method = Literal["rl", "student"]
"""How a shipped policy was made: reinforcement learning (``train``) or a DAgger student
(``train --teacher``)."""


class PretrainedError(SumoRlDriveError, LookupError):
    """An unknown task, a task with no shipped model, or a shipped folder that is incomplete."""


@dataclass(frozen=True)
class Threshold:
    """What a learned policy of a task must reach on its evaluation seeds.

    One of ``reward_per_step`` (absolute), ``baseline_share`` (a share of the baseline
    controller's reward per step on the same seeds), ``teacher_share`` (a share of a student's
    teacher's) and ``success_rate`` is set; terminations are bounded by
    ``max_termination_rate`` or, for a student, by its teacher's plus
    ``teacher_termination_margin``."""

    reward_per_step: float | None = None
    baseline_share: float | None = None
    teacher_share: float | None = None
    success_rate: float | None = None
    max_termination_rate: float = 1.0
    """Highest share of episodes that may end early without success."""
    teacher_termination_margin: float | None = None
    """A student's terminations may exceed its teacher's by this much (then
    ``max_termination_rate`` is not used)."""

    def problems(
        self,
        figures: dict[str, Any],
        baseline: dict[str, Any] | None = None,
        teacher: dict[str, Any] | None = None,
    ) -> list[str]:
        """What the evaluation ``figures`` (an ``EvalResult.summary()``) miss, given the
        baseline's and the teacher's on the same seeds; [] when met."""
        out: list[str] = []
        rps = float(figures["mean_reward_per_step"])
        term = float(figures["termination_rate"])
        if self.reward_per_step is not None and rps < self.reward_per_step:
            out.append(f"reward per step {rps:.3f} < {self.reward_per_step}")
        for share, ref, who in (
            (self.baseline_share, baseline, "baseline"),
            (self.teacher_share, teacher, "teacher"),
        ):
            if share is None:
                continue
            if ref is None:
                out.append(f"no {who} figures to compare the reward per step with")
            elif rps < share * float(ref["mean_reward_per_step"]):
                need = share * float(ref["mean_reward_per_step"])
                out.append(f"reward per step {rps:.3f} < {share:.0%} of the {who}'s ({need:.3f})")
        success = float(figures["success_rate"])
        if self.success_rate is not None and success < self.success_rate:
            out.append(f"success rate {success:.0%} < {self.success_rate:.0%}")
        limit = self.max_termination_rate
        if self.teacher_termination_margin is not None:
            if teacher is None:
                out.append("no teacher figures to compare the terminations with")
                return out
            limit = float(teacher["termination_rate"]) + self.teacher_termination_margin
        if term > limit + 1e-9:
            out.append(f"termination rate {term:.0%} > {limit:.0%}")
        return out

    def describe(self) -> str:
        """The threshold in words (for the model cards and the docs)."""
        if self.reward_per_step is not None:
            head = f"reward per step >= {self.reward_per_step}"
        elif self.baseline_share is not None:
            head = f"reward per step >= {self.baseline_share:.0%} of the baseline's"
        elif self.teacher_share is not None:
            head = f"reward per step >= {self.teacher_share:.0%} of the teacher's"
        else:
            head = f"success rate >= {self.success_rate:.0%}"
        if self.teacher_termination_margin is not None:
            margin = round(100 * self.teacher_termination_margin)
            return f"{head}, terminations <= the teacher's + {margin} points"
        return f"{head}, terminations <= {self.max_termination_rate:.0%}"


_LANE_RL = Threshold(reward_per_step=0.80, max_termination_rate=0.0)
_LANE_STUDENT = Threshold(reward_per_step=0.85, max_termination_rate=0.0)
_ADAPTIVE_RL = Threshold(baseline_share=0.90, max_termination_rate=0.10)
_ADAPTIVE_STUDENT = Threshold(teacher_share=0.95, teacher_termination_margin=0.05)

_NAV = Threshold(success_rate=0.90)
_NAVA = Threshold(success_rate=0.80)
_BY_ENV_CLASS: dict[str, dict[Method, Threshold]] = {
    # the rows of the pixel-learning issue; a vector task takes its pixel sibling's row, and
    # the two cruise tasks the row of the adaptive tasks (none was set for them)
    "CruiseControlEnv": {"rl": _ADAPTIVE_RL},
    "AdaptiveCruiseControlEnv": {"rl": _ADAPTIVE_RL},
    "LaneKeepingEnv": {"rl": _LANE_RL, "student": _LANE_STUDENT},
    "LaneKeepingPixelsEnv": {"rl": _LANE_RL, "student": _LANE_STUDENT},
    "CombinedControlEnv": {"rl": _LANE_RL, "student": _LANE_STUDENT},
    "CombinedControlPixelsEnv": {"rl": _LANE_RL, "student": _LANE_STUDENT},
    "AdaptiveCombinedControlEnv": {"rl": _ADAPTIVE_RL, "student": _ADAPTIVE_STUDENT},
    "AdaptiveCombinedControlPixelsEnv": {"rl": _ADAPTIVE_RL, "student": _ADAPTIVE_STUDENT},
    "ObstacleAvoidanceEnv": {"rl": _ADAPTIVE_RL, "student": _ADAPTIVE_STUDENT},
    "NavigationEnv": {"rl": _NAV, "student": _NAV},
    "AdaptiveNavigationEnv": {"rl": _NAVA, "student": _NAVA},
}


def _thresholds() -> dict[str, dict[Method, Threshold]]:
    from sumo_rl_drive.envs import ENVS

    return {task: _BY_ENV_CLASS[path.rpartition(":")[2]] for task, path in ENVS.items()}


THRESHOLDS: dict[str, dict[Method, Threshold]] = _thresholds()
"""Per task and method, what its shipped policy must reach on its evaluation seeds."""


def threshold(task: str, method: Method) -> Threshold:
    """The threshold of ``task``'s policies made by ``method``.

    Raises:
        PretrainedError: an unknown task, or no threshold for that method (the cruise tasks
            have no pixel student)."""
    name = _check_task(task)
    rows = THRESHOLDS[name]
    if method not in rows:
        raise PretrainedError(
            f"{name}: no threshold for {method!r} policies (known: {', '.join(rows)})"
        )
    return rows[method]


CHECK_EPISODES = 2
"""Episodes (the first evaluation seeds) of a shipped model's quick check."""
CHECK_STEPS = 500
"""Simulation steps of each quick-check episode (the first part of an evaluation episode)."""


def check_figures(
    policy: RunPolicy, seeds: tuple[int, ...], steps: int = CHECK_STEPS
) -> list[dict[str, Any]]:
    """The first ``steps`` simulation steps of the evaluation episode of each seed: per seed
    the return, the reward per step and how far it got (``"ended"``: ``"terminated"``,
    ``"truncated"`` or ``"running"``). The shipped ``result.json`` records them (``check``, with
    the torch threads they ran on: the kernels' sums may differ with the thread count); the
    tests drive the same steps on as many threads and compare."""
    from sumo_rl_drive.experiments.evaluation import make_eval_env

    env = make_eval_env(policy.task, policy.action_type, **policy.env_kwargs())
    act = policy.act_fn()
    out = []
    try:
        for seed in seeds:
            obs, _ = env.reset(seed=int(seed))
            total, n, ended = 0.0, 0, "running"
            while n < steps:
                obs, r, term, trunc, step_info = env.step(act(obs))
                total += float(r)
                n += int(step_info.get("sim_steps", 1))
                if term or trunc:
                    ended = "terminated" if term else "truncated"
                    break
            out.append(
                {"seed": int(seed), "steps": n, "return": total,
                 "reward_per_step": total / max(n, 1), "ended": ended}
            )  # fmt: skip
    finally:
        env.close()
    return out


SHIPPED_FILES = ("config.yaml", "model.zip", "result.json", "README.md")
"""The files every shipped folder has (``vecnormalize.pkl`` besides, where observations are
normalised)."""


def models_dir() -> Path:
    """The folder of the shipped models (``models/`` of a checkout, the wheel's copy when
    installed)."""
    return data_dir("models")


def _check_task(task: str) -> str:
    from sumo_rl_drive.envs import ENVS

    name = task.split("/")[-1]
    if name not in ENVS:
        raise PretrainedError(f"unknown task {task!r}; known tasks: {', '.join(ENVS)}")
    return name


def available() -> tuple[str, ...]:
    """The tasks that have a shipped model, in the order of the task table."""
    from sumo_rl_drive.envs import ENVS

    root = models_dir()
    return tuple(t for t in ENVS if (root / t / "model.zip").is_file())


def model_dir(task: str) -> Path:
    """The shipped folder of ``task``, checked to hold every file.

    Raises:
        PretrainedError: an unknown task, none shipped for it (those shipped are listed), or a
            file of its folder missing.
    """
    name = _check_task(task)
    folder = models_dir() / name
    if not (folder / "model.zip").is_file():
        have = ", ".join(available()) or "none"
        raise PretrainedError(
            f"no trained policy is shipped for {name} (shipped: {have}); train one with "
            f"`sumo-rl-drive train --task {name}`"
        )
    missing = [f for f in SHIPPED_FILES if not (folder / f).is_file()]
    if missing:
        raise PretrainedError(f"{folder}: incomplete shipped model, missing {', '.join(missing)}")
    return folder


def info(task: str) -> dict[str, Any]:
    """The ``result.json`` of ``task``'s shipped model: its evaluation, the baseline's on the
    same seeds, the threshold, where and with what it was made."""
    path = model_dir(task) / "result.json"
    try:
        data: dict[str, Any] = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise PretrainedError(f"{path}: not readable as JSON ({exc})") from exc
    return data


def load(task: str, device: str = "cpu") -> RunPolicy:
    """The shipped trained policy of ``task``.

    The result holds the SB3 model (``.model``, of the algorithm in ``.algo``) and, where the
    run normalised its observations, their statistics (``.normalizer``); its ``predict(obs)``
    acts on the env's raw observations as SB3's ``model.predict`` does (deterministic by
    default), and ``env_kwargs()`` gives the ``gym.make`` arguments of the env it acts in.

    >>> policy = load("LaneKeeping-v0")                                  # doctest: +SKIP
    >>> action, _ = policy.predict(obs)                                  # doctest: +SKIP

    Raises:
        PretrainedError: see :func:`model_dir`.
    """
    return load_run_policy(model_dir(task), device=device)


__all__ = [
    "CHECK_EPISODES",
    "CHECK_STEPS",
    "SHIPPED_FILES",
    "THRESHOLDS",
    "Method",
    "PretrainedError",
    "Threshold",
    "available",
    "check_figures",
    "info",
    "load",
    "model_dir",
    "models_dir",
    "threshold",
]
