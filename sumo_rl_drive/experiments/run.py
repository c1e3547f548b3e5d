"""One training run (thesis 4.1): ``sumo-rl-drive train --task T --algo A --seed S``.

:func:`train_run` trains algorithm ``A`` on task ``T`` with seed ``S`` from the hyperparameter
file ``train/T/A.yaml`` (and validated overrides), evaluates every ``eval_every`` environment
steps on fixed-seed episodes with the deterministic policy, and writes everything into
``<out>/T/A/seed<S>/`` (:mod:`sumo_rl_drive.experiments.runfiles`). A discrete algorithm runs on
the task's discrete (relative-control) variant, a pixel task gets the extractor its file names.

A run that was killed resumes (``resume=True``) from its last checkpoint, model and replay buffer,
keeping every row already written; a finished run is reported and skipped.

What a run is (:class:`RunSpec`, its defaults, overrides, summary and error) is in
:mod:`~sumo_rl_drive.experiments.run_spec`; this module trains it and names it all.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Callable, Mapping
from typing import Any

import gymnasium as gym
import yaml

from sumo_rl_drive.algos import attach_encoder
from sumo_rl_drive.envs import env_id
from sumo_rl_drive.envs.core import Isolation
from sumo_rl_drive.experiments.checkpoint import CheckpointState, load_buffer
from sumo_rl_drive.experiments.encoders import EncoderArtifact
from sumo_rl_drive.experiments.evaluation import (
    EvalResult,
    eval_seeds,
    evaluate_baseline,
    evaluate_model,
    make_eval_env,
)
from sumo_rl_drive.experiments.hyperparams import ALGORITHM_SPECS, OffPolicyConfig, build_model
from sumo_rl_drive.experiments.provenance import versions
from sumo_rl_drive.experiments.run_spec import (
    DEFAULT_ALGO,
    DEFAULT_EVAL_EPISODES,
    DEFAULT_EVAL_EVERY,
    DEFAULT_STEPS,
    DEFAULT_TASK,
    PRIVILEGED_OVERRIDES,
    Device,
    KeepCheckpoints,
    RunError,
    RunResult,
    RunSpec,
    check_same_run,
    env_kwargs,
    existing_run,
    parse_override,
    parse_overrides,
    run_settings,
)
from sumo_rl_drive.experiments.runfiles import RunPaths, read_csv, split_rows_after
from sumo_rl_drive.experiments.runfiles import write_json as _write_json


def _make_env_fn(
    task: str, action_type: str, sim_isolation: Isolation = "auto", **kwargs: Any
) -> Callable[[], gym.Env[Any, Any]]:
    def make() -> gym.Env[Any, Any]:
        from stable_baselines3.common.monitor import Monitor

        env = gym.make(env_id(task), action_type=action_type, sim_isolation=sim_isolation, **kwargs)
        return Monitor(env)

    return make


def make_train_env(
    task: str,
    action_type: str,
    n_envs: int,
    sim_isolation: Isolation = "auto",
    observation: str = "default",
    scenario: str | None = None,
) -> Any:
    """The training VecEnv: one env in this process, or ``n_envs`` made by
    :func:`~sumo_rl_drive.vector.batched.make_vec_env` (a block of envs in this process and
    blocks in worker processes, each stepped per message, observations in shared memory), each
    wrapped in SB3's ``Monitor``;
    ``sim_isolation`` is passed to every env."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    from sumo_rl_drive.vector.batched import make_vec_env

    kwargs = env_kwargs(observation, scenario)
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
    existing = existing_run(paths, resume, note)
    if isinstance(existing, RunResult):
        return existing
    if existing:
        check_same_run(paths, spec, config)
        state = CheckpointState.read(paths)
    paths.root.mkdir(parents=True, exist_ok=True)
    if state is None:
        # a fresh run (or one killed before its first checkpoint): start from zero
        for path in (paths.episodes, paths.evaluations, paths.evaluation_episodes):
            split_rows_after(path, -1, paths.discarded)
        paths.config.write_text(yaml.safe_dump(run_settings(spec, config), sort_keys=False))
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
        spec.hyperparameter_task, config.pretrained_encoder, spec.seed, log, spec.scenario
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
            spec.task,
            config.action_type,
            spec.n_envs,
            spec.sim_isolation,
            spec.observation,
            spec.scenario,
        )
        eval_env = make_eval_env(
            spec.task,
            config.action_type,
            in_worker=None,
            **env_kwargs(spec.observation, spec.scenario),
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
        baseline = evaluate_baseline(spec.task, seeds, spec.scenario)
    return _write_result(paths, spec, wall, baseline)


__all__ = [
    "DEFAULT_ALGO",
    "DEFAULT_EVAL_EPISODES",
    "DEFAULT_EVAL_EVERY",
    "DEFAULT_STEPS",
    "DEFAULT_TASK",
    "PRIVILEGED_OVERRIDES",
    "Device",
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
