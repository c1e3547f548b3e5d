"""Distilling a teacher into a pixel student by DAgger ("Learning by Cheating", issue 21).

``sumo-rl-drive train --task <pixel task> --algo A --teacher <run folder | baseline>``:
:func:`distill_run` trains the pixel architecture of algorithm ``A`` (its file
``train/<task>/<A>.yaml``) to imitate a teacher that sees privileged state, and writes an
ordinary run folder (:mod:`sumo_rl_drive.experiments.runfiles`), so the student loads,
evaluates, records and resumes like any run.

- The teacher (:func:`make_teacher`): ``"baseline"``, the task's classical controller, or the
  folder of a run trained on the pixel task itself or on its vector sibling
  (``LaneKeepingPixels-v0`` -> ``LaneKeeping-v0``), which then acts on the sibling's vector
  observation built from the pixel env's state.
- DAgger: iteration ``i`` drives ``labels`` steps; at each step the teacher's action is
  executed with probability ``beta[i]`` (the last value repeats; iteration 0 is the teacher's
  alone by default) and the student's otherwise, and every visited state is labelled with the
  teacher's action there. The rows are aggregated (at most ``dataset_cap``), the student is
  trained ``epochs`` passes over all of them, and evaluated on the run's fixed seeds: a row of
  ``evaluations.csv`` at ``env_steps`` = labels so far, and one of ``distill.csv``.
- The student: an actor-critic (sac, tqc, td3, ddpg) regresses its deterministic action on the
  teacher's (mean squared error; the actor's gradient reaches the shared features extractor
  here); a Q-learner (dqn, double_dqn, qrdqn, iqn) acts by relative control, so its label is
  the discrete action whose result is nearest the teacher's absolute controls, and its
  Q-values (mean over quantiles) are trained as the logits of a classifier (cross-entropy).
  Target networks get the trained weights after every iteration.
- Each iteration ends with a checkpoint (``checkpoints/model_<labels>.zip``, the data set
  ``checkpoints/dataset_<labels>.npz``, ``checkpoints/state.json``); a killed run resumes from
  the last one, a finished one is reported and skipped.
- ``finetune_steps`` > 0: the algorithm's own ``learn`` continues from the student, its replay
  buffer pre-filled with the collected transitions.
"""

from __future__ import annotations

import dataclasses
import json
import os
import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any, Protocol

import gymnasium as gym
import numpy as np
import yaml
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    NonNegativeInt,
    PositiveFloat,
    PositiveInt,
    field_validator,
)

from sumo_rl_drive.algos import DISCRETE_ALGORITHMS, attach_encoder
from sumo_rl_drive.envs import ENVS, env_id
from sumo_rl_drive.envs.actions import ActionSpec, make_action
from sumo_rl_drive.envs.observations import VECTORS, VectorObservation
from sumo_rl_drive.envs.scenario import load_scenario, scenario_path
from sumo_rl_drive.experiments.checkpoint import CheckpointState, load_buffer
from sumo_rl_drive.experiments.distill_data import Dataset, nearest_discrete
from sumo_rl_drive.experiments.evaluation import (
    EvalResult,
    eval_seeds,
    evaluate_baseline,
    evaluate_model,
    make_eval_env,
    run_episodes,
)
from sumo_rl_drive.experiments.hyperparams import (
    ALGORITHM_SPECS,
    OffPolicyConfig,
    hyperparameter_path,
    make_model,
)
from sumo_rl_drive.experiments.provenance import versions
from sumo_rl_drive.experiments.run import RunError, RunResult, RunSpec, make_train_env
from sumo_rl_drive.experiments.runfiles import (
    EVAL_EPISODE_FIELDS,
    EVALUATION_FIELDS,
    CsvLog,
    RunPaths,
    read_csv,
    read_settings,
    split_rows_after,
    write_json,
)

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


# ---------------------------------------------------------------------- teachers


class Teacher(Protocol):
    """Acts in the student's env with privileged state: the absolute continuous action."""

    def reset(self, env: Any) -> None: ...

    def act(self, env: Any, obs: Any) -> np.ndarray: ...

    def identity(self) -> dict[str, Any]: ...


def _controls(env: Any, channels: Sequence[str]) -> np.ndarray:
    current = env.unwrapped.agent.controls
    return np.array([getattr(current, c) for c in channels], np.float32)


class BaselineTeacher:
    """The task's classical controller (:func:`sumo_rl_drive.baselines.make_baseline`)."""

    def __init__(self, task: str) -> None:
        from sumo_rl_drive.baselines import make_baseline

        self.task = task
        self.controller = make_baseline(task)

    def reset(self, env: Any) -> None:
        self.controller.reset(env)

    def act(self, env: Any, obs: Any) -> np.ndarray:
        return np.asarray(self.controller.act(env), np.float32)

    def identity(self) -> dict[str, Any]:
        return {"kind": BASELINE_TEACHER, "task": self.task}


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


# ---------------------------------------------------------------------- the student


def _policy_net(model: Any, algo: str) -> tuple[Any, Callable[[Any], Any]]:
    """The module the student's supervised loss trains, and ``forward(obs) -> output``: the
    deterministic action of an actor-critic, the Q-values (logits) of a Q-learner."""
    policy = model.policy
    if algo in ("sac", "tqc"):
        return policy.actor, lambda obs: policy.actor(obs, deterministic=True)
    if algo in ("td3", "ddpg"):
        return policy.actor, lambda obs: policy.actor(obs)
    if algo in ("dqn", "double_dqn"):
        return policy.q_net, lambda obs: policy.q_net(obs)
    if algo == "qrdqn":
        return policy.quantile_net, lambda obs: policy.quantile_net(obs).mean(dim=1)
    if algo == "iqn":
        net = policy.quantile_net

        def q_values(obs: Any) -> Any:
            batch = next(iter(obs.values())).shape[0] if isinstance(obs, dict) else obs.shape[0]
            return net.q_values(obs, net.midpoint_taus(batch, net.n_action_quantiles))

        return net, q_values
    raise DistillError(f"no distillation loss for algorithm {algo!r}")


def sync_targets(model: Any) -> None:
    """Copy the trained networks into their target networks."""
    policy = model.policy
    for name in ("actor", "critic", "q_net", "quantile_net"):
        target = getattr(policy, f"{name}_target", None)
        if target is not None:
            target.load_state_dict(getattr(policy, name).state_dict())


def fit_student(
    model: Any, algo: str, data: Dataset, spec: DistillSpec, rng: np.random.Generator
) -> float:
    """Train the student ``spec.epochs`` passes over ``data`` (a fresh Adam); returns the mean
    loss of the last epoch's batches. The actor's features extractor is trained too: a shared
    extractor that the actor normally reads without gradient (``detach_features``) is
    unfrozen for this."""
    import torch as th
    from torch.nn import functional

    net, forward = _policy_net(model, algo)
    policy = model.policy
    discrete = algo in DISCRETE_ALGORITHMS
    detached = getattr(net, "detach_features", None)
    if detached is not None:
        net.detach_features = False
    optimizer = th.optim.Adam(net.parameters(), lr=spec.learning_rate)
    labels = data.arrays["label"]
    losses: list[float] = []
    policy.set_training_mode(True)
    try:
        for _ in range(spec.epochs):
            losses = []
            for index in data.batches(spec.batch_size, rng):
                obs, _ = policy.obs_to_tensor(data.observations(index))
                target = th.as_tensor(labels[index], device=policy.device)
                out = forward(obs)
                loss = (functional.cross_entropy if discrete else functional.mse_loss)(out, target)
                optimizer.zero_grad()
                loss.backward()
                optimizer.step()
                losses.append(float(loss.detach()))
    finally:
        policy.set_training_mode(False)
        if detached is not None:
            net.detach_features = detached
    sync_targets(model)
    return float(np.mean(losses)) if losses else float("nan")


# ---------------------------------------------------------------------- DAgger collection


@dataclasses.dataclass
class Collection:
    """What one iteration's collection gave."""

    rows: list[dict[str, Any]]
    teacher_share: float
    episodes: int


def collect(
    env: gym.Env[Any, Any],
    teacher: Teacher,
    student: Callable[[Any], Any] | None,
    n: int,
    beta: float,
    iteration: int,
    rng: np.random.Generator,
    episode_steps: int,
) -> Collection:
    """Drive ``n`` steps of ``env`` (the student's env), labelling each state with the teacher.

    At each step the teacher's action (for a discrete env: the nearest discrete action) is
    executed with probability ``beta``, else ``student(obs)`` (none: the teacher always).
    Episodes start with seeds drawn from ``rng`` (at least 10,000: never an evaluation seed)
    and are cut after ``episode_steps`` steps.
    """
    spec: ActionSpec = env.unwrapped.action_spec  # type: ignore[attr-defined]
    channels = spec.channels
    table = spec.table if spec.discrete else None
    rows: list[dict[str, Any]] = []
    teacher_steps = 0
    episodes = 0
    obs: Any = None
    length = 0
    while len(rows) < n:
        if obs is None:
            obs, _ = env.reset(seed=int(rng.integers(10_000, 2**31 - 1)))
            teacher.reset(env)
            episodes += 1
            length = 0
        controls = _controls(env, channels)
        wanted = teacher.act(env, obs)
        label: Any = wanted if table is None else nearest_discrete(table, controls, wanted)
        teacher_drives = True
        action = label
        if student is not None and rng.random() >= beta:
            teacher_drives, action = False, student(obs)
        teacher_steps += int(teacher_drives)
        next_obs, reward, terminated, truncated, _ = env.step(action)
        length += 1
        last = bool(terminated or truncated or length >= episode_steps or len(rows) + 1 == n)
        rows.append(
            {
                "obs": {k: np.array(v) for k, v in obs.items()}
                if isinstance(obs, Mapping)
                else np.array(obs),
                "controls": controls,
                "teacher": wanted,
                "label": label,
                "action": np.asarray(action),
                "reward": float(reward),
                "terminated": bool(terminated),
                "last": last,
                "student_drove": not teacher_drives,
                "iteration": iteration,
            }
        )
        obs = None if last else next_obs
    return Collection(rows, teacher_steps / max(len(rows), 1), episodes)


def _student_act(model: Any) -> Callable[[Any], Any]:
    def act(obs: Any) -> Any:
        action = model.predict(obs, deterministic=True)[0]
        return int(action) if np.ndim(action) == 0 else np.asarray(action, np.float32)

    return act


# ---------------------------------------------------------------------- the run


def evaluate_teacher(teacher: Teacher, task: str, seeds: Sequence[int]) -> EvalResult:
    """The teacher on the fixed-seed episodes, on the task's continuous variant."""
    env = gym.make(env_id(task))
    try:
        return run_episodes(
            env, lambda obs: teacher.act(env, obs), seeds, on_reset=lambda: teacher.reset(env)
        )
    finally:
        env.close()


def _rng(seed: int, iteration: int) -> np.random.Generator:
    return np.random.default_rng([seed, iteration, 21])


_MAY_CHANGE_RUN = frozenset(
    {"steps", "device", "torch_threads", "baseline", "keep_checkpoints", "sim_isolation"}
)
_MAY_CHANGE_DISTILL = frozenset({"iterations", "finetune_steps"})


def _settings(
    run: RunSpec, distill: DistillSpec, config: OffPolicyConfig, teacher: dict[str, Any]
) -> dict[str, Any]:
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


def _check_same_run(paths: RunPaths, now: Mapping[str, Any]) -> None:
    stored = read_settings(paths.config, DistillError)
    if "distill" not in stored:
        raise DistillError(
            f"{paths.root} holds a run that is not a distillation; use another --out"
        )
    changed = []
    for section, free in (("run", _MAY_CHANGE_RUN), ("hyperparameters", frozenset()),
                          ("distill", _MAY_CHANGE_DISTILL)):  # fmt: skip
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


def distill_run(
    run: RunSpec,
    distill: DistillSpec,
    out: str | os.PathLike[str] = "runs",
    *,
    resume: bool = False,
    log: Callable[[str], None] | None = None,
    teacher: Teacher | None = None,
    on_iteration: Callable[[int], None] | None = None,
) -> RunResult:
    """Distil ``distill.teacher`` into a ``run.algo`` pixel student; see the module docstring.

    ``run`` gives the task, algorithm, seed, evaluation episodes, hyperparameter overrides,
    device and threads; its ``steps`` is replaced by the labels plus the fine-tuning steps
    (``eval_every`` spaces the fine-tuning's checkpoints).

    Args:
        run: the run's settings.
        distill: the distillation's.
        out: the folder of all runs; this run's is ``<out>/<task>/<algo>/seed<seed>``.
        resume: continue the run in its folder from its last checkpoint (a finished run is
            returned as it is, with ``skipped=True``).
        log: where to write one line per iteration and the notes.
        teacher: a teacher object to use instead of the one ``distill.teacher`` names (its
            identity is recorded; tests).
        on_iteration: called with each iteration's number once its checkpoint is committed.

    Raises:
        DistillError: not a pixel task, a multi-agent or multi-env run, a bad teacher, a folder
            holding another run, a resume with other settings.
    """
    note = log or (lambda _msg: None)
    check_pixel_task(run.task)
    if run.agents is not None or run.n_envs != 1:
        raise DistillError("distillation trains one single-agent env (n_envs 1)")
    run = run.model_copy(update={"steps": distill.total_labels + distill.finetune_steps})
    config = run.hyperparameters()
    if config.normalize_observations:
        raise DistillError(
            f"{hyperparameter_path(run.task, run.algo, run.hyperparameter_root)}: "
            "normalize_observations is not supported by distillation"
        )
    if teacher is None:
        teacher = make_teacher(distill.teacher, run.task)
    paths = RunPaths(run.folder(out))
    if paths.result.exists():
        if not resume:
            raise DistillError(
                f"{paths.root} holds a finished run; use --resume to report it, or another "
                f"--out or --seed"
            )
        note(f"{paths.root}: finished run, skipped")
        return RunResult.read(paths, skipped=True)
    settings = _settings(run, distill, config, teacher.identity())
    state: CheckpointState | None = None
    if paths.root.exists() and any(paths.root.iterdir()):
        if not resume:
            raise DistillError(
                f"{paths.root} holds an unfinished run; use --resume to continue it, or another "
                f"--out or --seed"
            )
        if not paths.config.exists():
            raise DistillError(f"{paths.root} is not a run folder (no {paths.config.name})")
        _check_same_run(paths, settings)
        state = CheckpointState.read(paths)
    paths.root.mkdir(parents=True, exist_ok=True)
    files = (paths.episodes, paths.evaluations, paths.evaluation_episodes, distill_path(paths))
    if state is None:
        for path in files:
            split_rows_after(path, -1, paths.discarded)
        paths.config.write_text(yaml.safe_dump(settings, sort_keys=False))
    else:
        moved = sum(split_rows_after(path, state.env_steps, paths.discarded) for path in files)
        note(
            f"{paths.root}: resuming from the checkpoint at {state.env_steps:,} labels"
            + (f" ({moved} rows written after it moved to discarded/)" if moved else "")
        )
    entries = json.loads(paths.versions.read_text()) if paths.versions.exists() else []
    write_json(paths.versions, [*entries, versions()])
    if run.torch_threads is not None:
        import torch

        torch.set_num_threads(run.torch_threads)
    return _Distiller(run, distill, config, paths, teacher, note, on_iteration).go(state)


class _Distiller:
    """One distillation run's loop (see :func:`distill_run`)."""

    def __init__(
        self,
        run: RunSpec,
        distill: DistillSpec,
        config: OffPolicyConfig,
        paths: RunPaths,
        teacher: Teacher,
        note: Callable[[str], None],
        on_iteration: Callable[[int], None] | None,
    ) -> None:
        self.run, self.distill, self.config, self.paths = run, distill, config, paths
        self.teacher, self.note, self.on_iteration = teacher, note, on_iteration
        self.seeds = eval_seeds(run.eval_episodes)
        self.wall = 0.0
        self.starts = 1

    def go(self, state: CheckpointState | None) -> RunResult:
        import torch as th

        run, distill, paths = self.run, self.distill, self.paths
        env = make_train_env(run.task, self.config.action_type, 1, run.sim_isolation)
        eval_env: Any = None
        try:
            if state is None:
                th.manual_seed(run.seed)
                model = make_model(
                    run.task, run.algo, env=env, seed=run.seed, root=run.hyperparameter_root,
                    device=run.device, tensorboard_log=str(paths.tensorboard), **run.overrides,
                )  # fmt: skip
                data = Dataset(distill.dataset_cap)
                iteration = 0
            else:
                model = ALGORITHM_SPECS[run.algo].cls.load(
                    paths.checkpoint_model(state.env_steps), env=env, device=run.device,
                    tensorboard_log=str(paths.tensorboard),
                )  # fmt: skip
                attach_encoder(model)
                self.wall, self.starts = state.wall_s, state.starts + 1
                iteration = distill.iterations  # past the distillation: fine-tuning
                if state.env_steps <= distill.total_labels:
                    data, meta = Dataset.load(dataset_path(paths, state.env_steps))
                    iteration = int(meta["iteration"]) + 1
                else:
                    data = Dataset(distill.dataset_cap)
            # the training env holds this process's SUMO, the evaluation env goes elsewhere
            collect_env = env.envs[0]
            collect_env.reset(seed=run.seed)
            eval_env = make_eval_env(run.task, self.config.action_type, in_worker=None)
            labels = iteration * distill.labels
            if iteration < distill.iterations:
                self._log_open()
                try:
                    for i in range(iteration, distill.iterations):
                        labels = self._iteration(i, model, data, collect_env, eval_env)
                finally:
                    self._log_close()
            if distill.finetune_steps > 0:
                self._finetune(model, data, state, eval_env)
            model.num_timesteps = max(model.num_timesteps, labels)
            model.save(paths.model)
        finally:
            env.close()
            if eval_env is not None:
                eval_env.close()
        return self._write_result()

    # ------------------------------------------------------------------ one iteration
    def _log_open(self) -> None:
        self._evals = CsvLog(self.paths.evaluations, EVALUATION_FIELDS)
        self._eval_eps = CsvLog(self.paths.evaluation_episodes, EVAL_EPISODE_FIELDS)
        self._distill_csv = CsvLog(distill_path(self.paths), DISTILL_FIELDS)

    def _log_close(self) -> None:
        for log in (self._evals, self._eval_eps, self._distill_csv):
            log.close()

    def _iteration(self, i: int, model: Any, data: Dataset, env: Any, eval_env: Any) -> int:
        from sumo_rl_drive.experiments.checkpoint import save_checkpoint

        run, distill, paths = self.run, self.distill, self.paths
        rng = _rng(run.seed, i)
        model.set_random_seed(run.seed + i)  # torch, numpy, random
        beta = distill.beta_at(i)
        started = time.perf_counter()
        student = None if beta >= 1.0 else _student_act(model)
        got = collect(env, self.teacher, student, distill.labels, beta, i, rng,
                      distill.episode_steps)  # fmt: skip
        data.extend(got.rows)
        collected = time.perf_counter()
        loss = fit_student(model, run.algo, data, distill, rng)
        fitted = time.perf_counter()
        self.wall += fitted - started
        labels = (i + 1) * distill.labels
        model.num_timesteps = labels
        result = evaluate_model(model, run.task, self.seeds, env=eval_env)
        eval_s = time.perf_counter() - fitted
        self._record(labels, result, eval_s)
        self._distill_csv.append(
            {
                "env_steps": labels, "iteration": i, "beta": beta,
                "new_labels": len(got.rows), "dataset": len(data),
                "teacher_share": got.teacher_share, "loss": loss,
                "collect_s": collected - started, "fit_s": fitted - collected,
                "eval_s": eval_s, "wall_s": self.wall,
                "reward_per_step": result.mean_reward_per_step,
                "termination_rate": result.termination_rate,
            }
        )  # fmt: skip
        paths.checkpoints.mkdir(parents=True, exist_ok=True)
        data.save(dataset_path(paths, labels), {"iteration": i, "labels": labels})
        save_checkpoint(model, paths, CheckpointState(labels, self.wall, 0, self.starts),
                        keep_all=run.keep_checkpoints == "all")  # fmt: skip
        for old in paths.checkpoints.glob("dataset_*.npz"):
            if old != dataset_path(paths, labels):
                old.unlink()
        self.note(
            f"iteration {i}: beta {beta:g}, {labels:,} labels ({len(data):,} rows), loss "
            f"{loss:.4g}, eval reward/step {result.mean_reward_per_step:.3f}, "
            f"terminations {result.termination_rate:.0%} ({self.wall:.0f} s)"
        )
        if self.on_iteration is not None:
            self.on_iteration(i)
        return labels

    def _record(self, step: int, result: EvalResult, eval_s: float) -> None:
        for episode in result.details:
            self._eval_eps.append(
                {
                    "env_steps": step, "seed": episode.seed, "return": episode.episode_return,
                    "length": episode.length, "terminated": episode.terminated,
                    "truncated": episode.truncated, "success": episode.success,
                }
            )  # fmt: skip
        self._evals.append(
            {
                "env_steps": step, "wall_s": self.wall, "episodes": result.episodes,
                "mean_return": result.mean_return,
                "reward_per_step": result.mean_reward_per_step,
                "termination_rate": result.termination_rate,
                "success_rate": result.success_rate, "mean_length": result.mean_length,
                "eval_s": eval_s,
            }
        )  # fmt: skip

    # ------------------------------------------------------------------ fine-tuning
    def _finetune(
        self, model: Any, data: Dataset, state: CheckpointState | None, eval_env: Any
    ) -> None:
        from sumo_rl_drive.experiments.callbacks import RunRecorder

        run, distill, paths = self.run, self.distill, self.paths
        start = distill.total_labels
        if state is not None and state.env_steps > start:
            buffer = paths.checkpoint_buffer(state.env_steps)
            if buffer.exists():
                model.replay_buffer = load_buffer(buffer)
                attach_encoder(model)  # a buffer of encoded images encodes with the policy's
            model.set_random_seed(run.seed + state.env_steps)
            resume_at = state
        else:
            prefill(model, data)
            model.num_timesteps = start
            model.set_random_seed(run.seed + start)
            resume_at = CheckpointState(start, self.wall, 0, self.starts)
        model._last_obs = None  # the env starts afresh
        recorder = RunRecorder(
            paths,
            total_steps=run.steps,
            eval_every=run.eval_every,
            evaluate=lambda m: evaluate_model(m, run.task, self.seeds, env=eval_env),
            resume=resume_at,
            progress=False,
            keep_all=run.keep_checkpoints == "all",
        )
        remaining = run.steps - model.num_timesteps
        if remaining > 0:
            model.learn(remaining, callback=recorder, reset_num_timesteps=False,
                        tb_log_name=f"{run.algo}_finetune")  # fmt: skip
            self.wall = recorder.wall_s()
        else:
            self.wall = resume_at.wall_s

    # ------------------------------------------------------------------ the summary
    def _write_result(self) -> RunResult:
        run, paths = self.run, self.paths
        rows = read_csv(paths.evaluations)
        if not rows:
            raise DistillError(f"{paths.evaluations}: the run finished without an evaluation")

        def summary(row: Mapping[str, str]) -> dict[str, Any]:
            out: dict[str, Any] = {"env_steps": int(row["env_steps"])}
            for key in ("wall_s", "mean_return", "reward_per_step", "termination_rate",
                        "success_rate", "mean_length"):  # fmt: skip
                out[key] = float(row[key])
            return out

        final = summary(rows[-1])
        best = summary(max(rows, key=lambda r: float(r["reward_per_step"])))
        teacher_eval = evaluate_teacher(self.teacher, run.task, self.seeds)
        baseline: dict[str, Any] | None = None
        if isinstance(self.teacher, BaselineTeacher):
            baseline = teacher_eval.summary()
        elif run.baseline:
            baseline = evaluate_baseline(run.task, self.seeds).summary()
        result = RunResult(
            task=run.task,
            algo=run.algo,
            seed=run.seed,
            steps=final["env_steps"],
            wall_s=self.wall,
            train_steps_per_s=final["env_steps"] / self.wall if self.wall > 0 else 0.0,
            folder=str(paths.root),
            final=final,
            best=best,
            baseline=baseline,
        )
        distill = {
            "teacher": self.teacher.identity(),
            "teacher_eval": teacher_eval.summary(),
            "labels": self.distill.total_labels,
            "iterations": self.distill.iterations,
            "finetune_steps": self.distill.finetune_steps,
        }
        write_json(
            paths.result, {"status": "finished", **dataclasses.asdict(result), "distill": distill}
        )
        return result


def prefill(model: Any, data: Dataset) -> int:
    """Add the data set's transitions (executed action, reward, next observation) to the
    model's replay buffer; returns how many were added."""
    buffer = model.replay_buffer
    added = 0
    for row, after in data.transitions():
        obs = data.observations(np.array([row]))
        next_obs = data.observations(np.array([after]))
        action = data.arrays["action"][row : row + 1]
        done = np.array([bool(data.arrays["terminated"][row])])
        reward = data.arrays["reward"][row : row + 1]
        buffer.add(obs, next_obs, action, reward, done, [{"TimeLimit.truncated": False}])
        added += 1
    return added


__all__ = [
    "BASELINE_TEACHER",
    "DISTILL_FIELDS",
    "BaselineTeacher",
    "DistillError",
    "DistillSpec",
    "RunTeacher",
    "Teacher",
    "check_pixel_task",
    "collect",
    "distill_path",
    "distill_run",
    "evaluate_teacher",
    "fit_student",
    "make_teacher",
    "nearest_discrete",
    "pixel_tasks",
    "prefill",
    "sync_targets",
    "vector_sibling",
]
