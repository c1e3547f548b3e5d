"""One distillation run's loop (:func:`sumo_rl_drive.experiments.distill.distill_run` checks
the settings and the folder, then hands over to :class:`Distiller`): the DAgger iterations with
their evaluations, checkpoints and ``distill.csv`` rows, the RL fine-tuning, and ``result.json``.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable, Mapping
from typing import Any

from sumo_rl_drive.algos import attach_encoder
from sumo_rl_drive.experiments.checkpoint import CheckpointState, load_buffer
from sumo_rl_drive.experiments.distill_data import Dataset
from sumo_rl_drive.experiments.distill_fit import (
    collect,
    fit_student,
    iteration_rng,
    prefill,
    student_act,
)
from sumo_rl_drive.experiments.distill_spec import (
    DISTILL_FIELDS,
    DistillError,
    DistillSpec,
    dataset_path,
    distill_path,
)
from sumo_rl_drive.experiments.evaluation import (
    EvalResult,
    eval_seeds,
    evaluate_baseline,
    evaluate_model,
    make_eval_env,
)
from sumo_rl_drive.experiments.hyperparams import ALGORITHM_SPECS, OffPolicyConfig, make_model
from sumo_rl_drive.experiments.run import RunResult, RunSpec, make_train_env
from sumo_rl_drive.experiments.runfiles import (
    EVAL_EPISODE_FIELDS,
    EVALUATION_FIELDS,
    CsvLog,
    RunPaths,
    read_csv,
    write_json,
)
from sumo_rl_drive.experiments.teachers import BaselineTeacher, Teacher, evaluate_teacher


class Distiller:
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
        env = make_train_env(
            run.task, self.config.action_type, 1, run.sim_isolation, scenario=run.scenario
        )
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
            extra = {} if run.scenario is None else {"scenario": run.scenario}
            eval_env = make_eval_env(run.task, self.config.action_type, in_worker=None, **extra)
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
        rng = iteration_rng(run.seed, i)
        model.set_random_seed(run.seed + i)  # torch, numpy, random
        beta = distill.beta_at(i)
        started = time.perf_counter()
        student = None if beta >= 1.0 else student_act(model)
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
            baseline = evaluate_baseline(run.task, self.seeds, run.scenario).summary()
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


__all__ = ["Distiller"]
