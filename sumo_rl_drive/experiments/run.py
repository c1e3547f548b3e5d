"""One training run (thesis 4.1): ``sumo-rl-drive train --task T --algo A --seed S``.

:func:`train_run` trains algorithm ``A`` on task ``T`` with seed ``S`` from the hyperparameter
file ``train/T/A.yaml`` (and validated overrides), evaluates every ``eval_every`` environment
steps on fixed-seed episodes with the deterministic policy, and writes everything into
``<out>/T/A/seed<S>/`` (:mod:`sumo_rl_drive.experiments.runfiles`). A discrete algorithm runs on
the task's discrete (relative-control) variant, a pixel task gets the extractor its file names.

A run that was killed resumes (``resume=True``) from its last checkpoint, model and replay buffer,
keeping every row already written; a finished run is reported and skipped.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any, Literal

import gymnasium as gym
import yaml
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    NonNegativeInt,
    PositiveInt,
    field_validator,
    model_validator,
)

from sumo_rl_drive.algos import ALGORITHMS, attach_encoder
from sumo_rl_drive.envs import ENVS, env_id
from sumo_rl_drive.envs.core import Isolation
from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.experiments.checkpoint import CheckpointState, load_buffer
from sumo_rl_drive.experiments.encoders import EncoderArtifact
from sumo_rl_drive.experiments.evaluation import (
    EvalResult,
    eval_seeds,
    evaluate_baseline,
    evaluate_model,
    make_eval_env,
)
from sumo_rl_drive.experiments.hyperparams import (
    ALGORITHM_SPECS,
    HyperparameterError,
    OffPolicyConfig,
    _merge,
    build_model,
    hyperparameter_path,
    resolve_hyperparameters,
)
from sumo_rl_drive.experiments.provenance import versions
from sumo_rl_drive.experiments.runfiles import (
    RunPaths,
    read_csv,
    read_settings,
    run_dir,
    split_rows_after,
)
from sumo_rl_drive.experiments.runfiles import write_json as _write_json
from sumo_rl_drive.multiagent import MULTIAGENT_ENVS, SINGLE_AGENT_TASK

DEFAULT_TASK = "LaneKeeping-v0"
"""Task of the main job (``make train``)."""
DEFAULT_ALGO = "sac"
"""Algorithm of the main job."""
DEFAULT_STEPS = 100_000
"""Environment steps of a run when none are given (the main job's budget: at 50,000 seed 0
ended at 0.798 reward per step on an AMD EPYC, below the job's 0.80; docs/algorithms/
hyperparameters.md)."""
DEFAULT_EVAL_EVERY = 10_000
"""Environment steps between checkpoints when none are given."""
DEFAULT_EVAL_EPISODES = 5
"""Evaluation episodes per checkpoint when none are given (seeds 1000, 1001, ...)."""

Device = Literal["auto", "cpu", "cuda"]
KeepCheckpoints = Literal["all", "last"]
"""Which checkpoint models a run keeps: every one, or the latest only."""


PRIVILEGED_OVERRIDES: dict[str, Any] = {
    "policy": "MlpPolicy",
    "policy_kwargs": {"features_extractor_class": None, "features_extractor_kwargs": None},
    "pretrained_encoder": None,
    "augmentation": "none",
    "buffer_size": 1_000_000,
}
"""What a pixel task's hyperparameter file becomes for a run on its privileged vector
(``observation="privileged"``): the same algorithm settings and hidden layers on a plain MLP
policy, SB3's default replay size (a transition is < 1 kB)."""


class RunError(SumoRlDriveError, RuntimeError):
    """A run that cannot start or resume as asked (the folder and the reason)."""


class RunSpec(BaseModel):
    """What one run trains, and how (validated; unknown keys are refused)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    task: str = Field(default=DEFAULT_TASK, description="task id, e.g. 'LaneKeeping-v0'")
    algo: str = Field(default=DEFAULT_ALGO, description="algorithm key, e.g. 'sac'")
    seed: NonNegativeInt = Field(default=0, description="seed of the model and the envs")
    steps: PositiveInt = Field(default=DEFAULT_STEPS, description="environment steps [steps]")
    n_envs: PositiveInt = Field(
        default=1,
        description="training envs (more than 1: make_vec_env, blocks here and in workers)",
    )
    eval_every: PositiveInt = Field(
        default=DEFAULT_EVAL_EVERY, description="environment steps between checkpoints [steps]"
    )
    eval_episodes: PositiveInt = Field(
        default=DEFAULT_EVAL_EPISODES, description="fixed-seed evaluation episodes per checkpoint"
    )
    overrides: dict[str, Any] = Field(
        default_factory=dict, description="hyperparameters replacing the file's (validated)"
    )
    device: Device = Field(default="auto", description="torch device")
    torch_threads: PositiveInt | None = Field(
        default=None, description="torch intra-op threads (none: torch's default)"
    )
    baseline: bool = Field(
        default=True,
        description="also evaluate the task's baseline controller on the same seeds at the end",
    )
    keep_checkpoints: KeepCheckpoints = Field(
        default="all",
        description=(
            "checkpoint models kept in checkpoints/: every one, or the latest only (each is "
            "evaluated when it is taken either way)"
        ),
    )
    hyperparameter_root: str | None = Field(
        default=None, description="folder of the hyperparameter files (none: train/)"
    )
    sim_isolation: Isolation = Field(
        default="auto",
        description=(
            "where the training envs' SUMO runs (the env's sim_isolation): 'auto' (the first "
            "env in this process), 'process' (a worker process that is replaced, and the "
            "episode replayed, if SUMO dies: a SUMO fatal error cannot stop the run) or "
            "'inprocess'"
        ),
    )

    observation: Literal["default", "privileged"] = Field(
        default="default",
        description=(
            "what the agent observes: the task's own observation, or its privileged vector "
            "(the env's observation='privileged': what the image of a pixel task shows, as "
            "numbers); a privileged run of a pixel task learns with an MLP policy on it "
            "(PRIVILEGED_OVERRIDES applied to the task's file)"
        ),
    )

    agents: PositiveInt | None = Field(
        default=None,
        description=(
            "learning cars of a multi-agent task, trained with one shared policy (required "
            "for a multi-agent task, refused for a single-agent one)"
        ),
    )

    @field_validator("task")
    @classmethod
    def _check_task(cls, value: str) -> str:
        if value not in ENVS and value not in MULTIAGENT_ENVS:
            known = ", ".join([*ENVS, *MULTIAGENT_ENVS])
            raise ValueError(f"unknown task {value!r}; known tasks: {known}")
        return value

    @model_validator(mode="after")
    def _check_agents(self) -> RunSpec:
        if self.task in MULTIAGENT_ENVS:
            if self.agents is None:
                raise ValueError(f"{self.task} is a multi-agent task: give the number of cars")
            if self.n_envs != 1:
                raise ValueError("a multi-agent task trains in one env (its cars are the slots)")
        elif self.agents is not None:
            raise ValueError(f"{self.task} is a single-agent task: it takes no number of cars")
        if self.agents is not None and self.observation != "default":
            raise ValueError("a multi-agent task has no privileged observation")
        return self

    @property
    def hyperparameter_task(self) -> str:
        """The task whose hyperparameter files the run uses (a multi-agent task: the
        single-agent task it is built from)."""
        return SINGLE_AGENT_TASK.get(self.task, self.task)

    @field_validator("algo")
    @classmethod
    def _check_algo(cls, value: str) -> str:
        if value not in ALGORITHMS:
            raise ValueError(f"unknown algorithm {value!r}; known: {', '.join(ALGORITHMS)}")
        return value

    def hyperparameters(self) -> OffPolicyConfig:
        """The file's hyperparameters with the overrides applied (validated); a privileged
        run of a pixel task's file also gets :data:`PRIVILEGED_OVERRIDES` first."""
        overrides = self.overrides
        if self.observation == "privileged":
            config = resolve_hyperparameters(
                self.hyperparameter_task, self.algo, None, self.hyperparameter_root
            )
            if config.policy != "MlpPolicy":
                overrides = _merge(PRIVILEGED_OVERRIDES, overrides)
        return resolve_hyperparameters(
            self.hyperparameter_task, self.algo, overrides, self.hyperparameter_root
        )

    def folder(self, out: str | os.PathLike[str]) -> Path:
        return run_dir(out, self.task, self.algo, self.seed)


@dataclasses.dataclass(frozen=True)
class RunResult:
    """The summary of a finished run (``result.json``)."""

    task: str
    algo: str
    seed: int
    steps: int
    wall_s: float
    train_steps_per_s: float
    folder: str
    final: dict[str, Any]
    best: dict[str, Any]
    baseline: dict[str, Any] | None
    skipped: bool = False

    @classmethod
    def read(cls, paths: RunPaths, skipped: bool = False) -> RunResult:
        import json

        data = json.loads(paths.result.read_text())
        data.pop("status", None)
        data["skipped"] = skipped
        return cls(**{f.name: data[f.name] for f in dataclasses.fields(cls)})


def parse_override(text: str) -> dict[str, Any]:
    """``key=value`` (``a.b=value`` for a nested key; the value read as YAML) as a dict.

    >>> parse_override("policy_kwargs.net_arch=[64, 64]")
    {'policy_kwargs': {'net_arch': [64, 64]}}
    """
    key, sep, raw = text.partition("=")
    key = key.strip()
    if not sep or not key:
        raise HyperparameterError(f"override {text!r}: expected key=value")
    try:
        value = yaml.safe_load(raw) if raw.strip() else None
    except yaml.YAMLError as exc:
        raise HyperparameterError(f"override {text!r}: the value is not YAML: {exc}") from None
    out: dict[str, Any] = {}
    node = out
    parts = key.split(".")
    for part in parts[:-1]:
        node = node.setdefault(part, {})
    node[parts[-1]] = value
    return out


def parse_overrides(texts: Sequence[str]) -> dict[str, Any]:
    """Several ``key=value`` overrides merged into one dict (later ones win)."""
    merged: dict[str, Any] = {}
    for text in texts:
        merged = _merge(merged, parse_override(text))
    return merged


def _make_env_fn(
    task: str, action_type: str, sim_isolation: Isolation = "auto", **kwargs: Any
) -> Callable[[], gym.Env[Any, Any]]:
    def make() -> gym.Env[Any, Any]:
        from stable_baselines3.common.monitor import Monitor

        env = gym.make(env_id(task), action_type=action_type, sim_isolation=sim_isolation, **kwargs)
        return Monitor(env)

    return make


def env_kwargs(observation: str) -> dict[str, Any]:
    """The env arguments of a run's ``observation`` (none for the default)."""
    return {} if observation == "default" else {"observation": observation}


def make_train_env(
    task: str,
    action_type: str,
    n_envs: int,
    sim_isolation: Isolation = "auto",
    observation: str = "default",
) -> Any:
    """The training VecEnv: one env in this process, or ``n_envs`` made by
    :func:`~sumo_rl_drive.vector.batched.make_vec_env` (a block of envs in this process and
    blocks in worker processes, each stepped per message, observations in shared memory), each
    wrapped in SB3's ``Monitor``;
    ``sim_isolation`` is passed to every env."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    from sumo_rl_drive.vector.batched import make_vec_env

    kwargs = env_kwargs(observation)
    if n_envs == 1:
        return DummyVecEnv([_make_env_fn(task, action_type, sim_isolation, **kwargs)])
    return make_vec_env(
        task, n_envs, action_type=action_type, sim_isolation=sim_isolation, **kwargs
    )


def _check_device(device: str) -> None:
    if device == "cuda":
        import torch

        if not torch.cuda.is_available():
            raise RunError("--device cuda: torch sees no CUDA device on this machine")


_MAY_CHANGE = frozenset(
    {"steps", "device", "torch_threads", "baseline", "keep_checkpoints", "sim_isolation"}
)


def _check_same_run(paths: RunPaths, spec: RunSpec, config: OffPolicyConfig) -> None:
    """A resumed run must have the settings it started with (``steps`` may grow; the device,
    the torch threads, the baseline at the end and which checkpoints are kept may change)."""
    stored = read_settings(paths.config, RunError)
    now = _settings(spec, config)
    changed = []
    models: dict[str, type[BaseModel]] = {"run": RunSpec, "hyperparameters": type(config)}
    for section in ("run", "hyperparameters"):
        before, after = stored.get(section, {}), now[section]
        fields = models[section].model_fields
        for key in sorted(set(before) | set(after)):
            if key in _MAY_CHANGE and section == "run":
                continue
            # a setting added after the run started reads as its default
            default = (
                fields[key].default if key in fields and not fields[key].is_required() else None
            )
            if key not in before and key in after and after[key] == _json_default(default):
                continue
            if before.get(key) != after.get(key):
                changed.append(f"{section}.{key}: {before.get(key)!r} -> {after.get(key)!r}")
    if changed:
        raise RunError(
            f"{paths.root}: cannot resume with other settings than the run started with "
            f"({'; '.join(changed)}); use another --out or --seed"
        )


def _json_default(value: Any) -> Any:
    """A field default as ``model_dump(mode="json")`` writes it."""
    return value.model_dump(mode="json") if isinstance(value, BaseModel) else value


def _settings(spec: RunSpec, config: OffPolicyConfig) -> dict[str, Any]:
    return {
        "run": spec.model_dump(mode="json"),
        "hyperparameter_file": str(
            hyperparameter_path(spec.hyperparameter_task, spec.algo, spec.hyperparameter_root)
        ),
        "hyperparameters": config.model_dump(mode="json"),
        "eval_seeds": list(eval_seeds(spec.eval_episodes)),
    }


def _append_versions(paths: RunPaths) -> None:
    import json

    entries = json.loads(paths.versions.read_text()) if paths.versions.exists() else []
    entries.append(versions())
    _write_json(paths.versions, entries)


def _write_result(
    paths: RunPaths, spec: RunSpec, wall_s: float, baseline: EvalResult | None
) -> RunResult:
    rows = read_csv(paths.evaluations)
    if not rows:
        raise RunError(f"{paths.evaluations}: the run finished without an evaluation")

    def summary(row: Mapping[str, str]) -> dict[str, Any]:
        return {
            "env_steps": int(row["env_steps"]),
            "wall_s": float(row["wall_s"]),
            "mean_return": float(row["mean_return"]),
            "reward_per_step": float(row["reward_per_step"]),
            "termination_rate": float(row["termination_rate"]),
            "success_rate": float(row["success_rate"]),
            "mean_length": float(row["mean_length"]),
        }

    final = summary(rows[-1])
    best = summary(max(rows, key=lambda r: float(r["reward_per_step"])))
    result = RunResult(
        task=spec.task,
        algo=spec.algo,
        seed=spec.seed,
        steps=final["env_steps"],
        wall_s=wall_s,
        train_steps_per_s=final["env_steps"] / wall_s if wall_s > 0 else 0.0,
        folder=str(paths.root),
        final=final,
        best=best,
        baseline=None if baseline is None else baseline.summary(),
    )
    extra: dict[str, Any] = {}
    encoder = paths.root / "encoder.json"
    if encoder.is_file():  # the pretraining's time is not in wall_s: it is cached across runs
        import json

        meta = json.loads(encoder.read_text())
        extra["encoder_pretraining_s"] = 0.0 if meta.get("cached") else meta.get("wall_s")
    _write_json(paths.result, {"status": "finished", **dataclasses.asdict(result), **extra})
    return result


def train_run(
    spec: RunSpec,
    out: str | os.PathLike[str] = "runs",
    *,
    resume: bool = False,
    progress: bool = True,
    log: Callable[[str], None] | None = None,
) -> RunResult:
    """Train, checkpoint, evaluate and summarise one run; see the module docstring.

    Args:
        spec: the run.
        out: the folder of all runs; this run's is ``<out>/<task>/<algo>/seed<seed>``.
        resume: continue the run in its folder from its last checkpoint (a finished run is
            returned as it is, with ``skipped=True``); without it, a folder that already holds
            a run is refused.
        progress: show a progress bar.
        log: where to write one-line notes (resuming, skipping); none: nowhere.

    Raises:
        HyperparameterError: an invalid file or override.
        RunError: the folder holds another run, or a run that cannot be resumed as asked.
    """
    note = log or (lambda _msg: None)
    config = spec.hyperparameters()
    _check_device(spec.device)
    paths = RunPaths(spec.folder(out))
    state: CheckpointState | None = None
    if paths.result.exists():
        if not resume:
            raise RunError(
                f"{paths.root} holds a finished run; use --resume to report it, or another "
                f"--out or --seed"
            )
        note(f"{paths.root}: finished run, skipped")
        return RunResult.read(paths, skipped=True)
    if paths.root.exists() and any(paths.root.iterdir()):
        if not resume:
            raise RunError(
                f"{paths.root} holds an unfinished run; use --resume to continue it, or another "
                f"--out or --seed"
            )
        if not paths.config.exists():
            raise RunError(f"{paths.root} is not a run folder (no {paths.config.name})")
        _check_same_run(paths, spec, config)
        state = CheckpointState.read(paths)
    paths.root.mkdir(parents=True, exist_ok=True)
    if state is None:
        # a fresh run (or one killed before its first checkpoint): start from zero
        for path in (paths.episodes, paths.evaluations, paths.evaluation_episodes):
            split_rows_after(path, -1, paths.discarded)
        paths.config.write_text(yaml.safe_dump(_settings(spec, config), sort_keys=False))
    else:
        moved = sum(
            split_rows_after(path, state.env_steps, paths.discarded)
            for path in (paths.episodes, paths.evaluations, paths.evaluation_episodes)
        )
        note(
            f"{paths.root}: resuming from the checkpoint at {state.env_steps:,} steps"
            + (f" ({moved} rows written after it moved to discarded/)" if moved else "")
        )
    _append_versions(paths)

    if spec.torch_threads is not None:
        import torch

        torch.set_num_threads(spec.torch_threads)
    return _train(spec, config, paths, state, progress)


def _pretrained_encoder(
    spec: RunSpec, config: OffPolicyConfig, paths: RunPaths, progress: bool
) -> EncoderArtifact | None:
    """The run's pretrained encoder (cached or trained now), recorded in ``encoder.json``."""
    if config.pretrained_encoder is None:
        return None
    from sumo_rl_drive.experiments.encoders import pretrained_encoder

    log = print if progress else None
    artifact = pretrained_encoder(
        spec.hyperparameter_task, config.pretrained_encoder, spec.seed, log
    )
    _write_json(paths.root / "encoder.json", {**artifact.meta, "file": str(artifact.path)})
    return artifact


def _train(
    spec: RunSpec,
    config: OffPolicyConfig,
    paths: RunPaths,
    state: CheckpointState | None,
    progress: bool,
) -> RunResult:
    from sumo_rl_drive.experiments.callbacks import RunRecorder

    seeds = eval_seeds(spec.eval_episodes)
    evaluate: Callable[[Any], EvalResult]
    env: Any
    eval_env: Any
    if spec.agents is not None:
        from sumo_rl_drive.experiments import multiagent_eval as ma

        env, eval_env, evaluate = ma.train_and_eval_envs(spec, config.action_type, seeds)
    else:
        env = make_train_env(
            spec.task, config.action_type, spec.n_envs, spec.sim_isolation, spec.observation
        )
        eval_env = make_eval_env(
            spec.task, config.action_type, in_worker=None, **env_kwargs(spec.observation)
        )

        def evaluate(m: Any) -> EvalResult:
            return evaluate_model(m, spec.task, seeds, env=eval_env)

    try:
        if state is None:
            encoder = _pretrained_encoder(spec, config, paths, progress)
            model = build_model(
                spec.algo, config, env, spec.seed, device=spec.device,
                tensorboard_log=str(paths.tensorboard), task=spec.hyperparameter_task,
                encoder=encoder,
            )  # fmt: skip
        else:
            if config.normalize_observations:
                from stable_baselines3.common.vec_env import VecNormalize

                env = VecNormalize.load(str(paths.checkpoint_normalizer(state.env_steps)), env)
            cls = ALGORITHM_SPECS[spec.algo].cls
            model = cls.load(
                paths.checkpoint_model(state.env_steps), env=env, device=spec.device,
                tensorboard_log=str(paths.tensorboard),
            )  # fmt: skip
            buffer = paths.checkpoint_buffer(state.env_steps)
            if buffer.exists():
                model.replay_buffer = load_buffer(buffer)
            attach_encoder(model)  # a buffer of encoded images encodes with the policy's encoder
            model._last_obs = None  # the env starts afresh
            model.set_random_seed(spec.seed + state.env_steps)
        recorder = RunRecorder(
            paths,
            total_steps=spec.steps,
            eval_every=spec.eval_every,
            evaluate=evaluate,
            resume=state,
            progress=progress,
            keep_all=spec.keep_checkpoints == "all",
        )
        # SB3 resets the training env before the recorder's first evaluation, so the training
        # env holds this process's libsumo and the evaluation env runs in a worker process.
        remaining = spec.steps - model.num_timesteps
        if remaining > 0:
            model.learn(
                remaining, callback=recorder, reset_num_timesteps=False, tb_log_name=spec.algo
            )
        # else: killed after its last checkpoint, only the summary is missing
        model.save(paths.model)
        normalizer = model.get_vec_normalize_env()
        if normalizer is not None:
            normalizer.save(str(paths.normalizer))
        wall = recorder.wall_s() if remaining > 0 else (state.wall_s if state else 0.0)
    finally:
        env.close()
        eval_env.close()
    baseline = None
    if spec.baseline and spec.agents is not None:
        from sumo_rl_drive.experiments import multiagent_eval as ma

        baseline = ma.baseline_of(spec, seeds)
    elif spec.baseline:
        baseline = evaluate_baseline(spec.task, seeds)
    return _write_result(paths, spec, wall, baseline)


__all__ = [
    "DEFAULT_ALGO",
    "DEFAULT_EVAL_EPISODES",
    "DEFAULT_EVAL_EVERY",
    "DEFAULT_STEPS",
    "DEFAULT_TASK",
    "PRIVILEGED_OVERRIDES",
    "KeepCheckpoints",
    "RunError",
    "RunResult",
    "RunSpec",
    "env_kwargs",
    "make_train_env",
    "parse_override",
    "parse_overrides",
    "train_run",
]
