"""The SB3 callback that records a run: training episodes, checkpoints, evaluations, progress."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

from sumo_rl_drive.experiments.checkpoint import CheckpointState, save_checkpoint
from sumo_rl_drive.experiments.evaluation import EvalResult
from sumo_rl_drive.experiments.runfiles import (
    EPISODE_FIELDS,
    EVAL_EPISODE_FIELDS,
    EVALUATION_FIELDS,
    CsvLog,
    RunPaths,
)

Evaluator = Callable[[Any], EvalResult]
"""Evaluates a model (its deterministic policy on the run's fixed seeds)."""


class RunRecorder(BaseCallback):
    """Writes a run's episodes, checkpoints and evaluations while SB3 trains it.

    - every finished training episode of any of the run's envs: a row of ``episodes.csv``;
    - at the start of a fresh run and every ``eval_every`` environment steps: a checkpoint
      (model, replay buffer, ``state.json``) and its evaluation (``evaluations.csv``,
      ``evaluation_episodes.csv``, and ``eval/*`` in the SB3 logger, hence TensorBoard);
    - a progress bar (tqdm) with steps/s, the last training return and the latest evaluation.

    Checkpoints are taken at the start of a rollout, when every step collected so far is in the
    replay buffer and trained on (the gradient steps of the previous rollout are done): at the
    first rollout start at or past each multiple of ``eval_every``, and at the end of training.

    Args:
        paths: the run folder.
        total_steps: environment steps of the whole run.
        eval_every: environment steps between checkpoints.
        evaluate: evaluates a model.
        resume: the committed checkpoint the run continues from (none: a fresh run).
        progress: show a progress bar.
        keep_all: keep every checkpoint model (else only the latest).
    """

    def __init__(
        self,
        paths: RunPaths,
        total_steps: int,
        eval_every: int,
        evaluate: Evaluator,
        resume: CheckpointState | None = None,
        progress: bool = True,
        keep_all: bool = True,
    ) -> None:
        super().__init__()
        self.paths = paths
        self.total_steps = total_steps
        self.eval_every = eval_every
        self._evaluate = evaluate
        self._resume = resume
        self._progress = progress
        self._keep_all = keep_all
        self._wall_offset = resume.wall_s if resume else 0.0
        self._episodes = resume.episodes if resume else 0
        self._starts = (resume.starts if resume else 0) + 1
        self._next_checkpoint = (resume.env_steps // eval_every + 1) * eval_every if resume else 0
        self._eval_time = 0.0
        self._t0 = 0.0
        self._bar: Any = None
        self._last_return: float | None = None
        self._last_eval: EvalResult | None = None
        self.last_checkpoint: int | None = resume.env_steps if resume else None
        self.latest: EvalResult | None = None
        self._logs: list[CsvLog] = []

    # ------------------------------------------------------------------ SB3 hooks
    def _on_training_start(self) -> None:
        self.paths.root.mkdir(parents=True, exist_ok=True)
        self._episodes_csv = CsvLog(self.paths.episodes, EPISODE_FIELDS)
        self._evals_csv = CsvLog(self.paths.evaluations, EVALUATION_FIELDS)
        self._eval_eps_csv = CsvLog(self.paths.evaluation_episodes, EVAL_EPISODE_FIELDS)
        self._logs = [self._episodes_csv, self._evals_csv, self._eval_eps_csv]
        self._t0 = time.perf_counter()
        if self._progress:
            import sys

            from tqdm.auto import tqdm

            self._bar = tqdm(
                total=self.total_steps,
                initial=self.num_timesteps,
                unit="step",
                dynamic_ncols=True,
                smoothing=0.05,
                # a log file gets a line every 10 s, not ten a second
                mininterval=0.1 if sys.stderr.isatty() else 10.0,
            )

    def _on_step(self) -> bool:
        dones = self.locals["dones"]
        infos = self.locals["infos"]
        for index in np.flatnonzero(dones):
            info = infos[index]
            episode = info.get("episode")
            if episode is None:  # not wrapped in Monitor: nothing to record
                continue
            truncated = bool(info.get("TimeLimit.truncated", False))
            row = {
                "episode": self._episodes,
                "env_steps": self.num_timesteps,
                "env_index": int(index),
                "return": float(episode["r"]),
                "length": int(episode["l"]),
                "terminated": not truncated,
                "truncated": truncated,
                "success": bool(info.get("is_success", False)),
                "wall_s": self.wall_s(),
            }
            self._episodes_csv.append(row)
            self._episodes += 1
            self._last_return = row["return"]
        if self._bar is not None:
            self._bar.update(self.num_timesteps - self._bar.n)
        return True

    def _on_rollout_start(self) -> None:
        if self.num_timesteps >= self._next_checkpoint:
            self.checkpoint()

    def _on_training_end(self) -> None:
        if self.last_checkpoint != self.num_timesteps:
            self.checkpoint()
        if self._bar is not None:
            self._bar.close()
            self._bar = None
        for log in self._logs:
            log.close()

    # ------------------------------------------------------------------ work
    def wall_s(self) -> float:
        """Training wall-clock time of the run so far [s] (evaluations excluded)."""
        return self._wall_offset + time.perf_counter() - self._t0 - self._eval_time

    def checkpoint(self) -> None:
        """Save, evaluate and commit a checkpoint at the current step."""
        step = self.num_timesteps
        wall = self.wall_s()
        started = time.perf_counter()
        result = self._evaluate(self.model)
        eval_s = time.perf_counter() - started
        self._record_evaluation(step, wall, result, eval_s)
        state = CheckpointState(step, wall, self._episodes, self._starts)
        save_checkpoint(self.model, self.paths, state, keep_all=self._keep_all)
        self._eval_time += time.perf_counter() - started
        self.last_checkpoint = step
        self._next_checkpoint = (step // self.eval_every + 1) * self.eval_every
        self.latest = result

    def _record_evaluation(self, step: int, wall: float, result: EvalResult, eval_s: float) -> None:
        for episode in result.details:
            self._eval_eps_csv.append(
                {
                    "env_steps": step,
                    "seed": episode.seed,
                    "return": episode.episode_return,
                    "length": episode.length,
                    "terminated": episode.terminated,
                    "truncated": episode.truncated,
                    "success": episode.success,
                }
            )
        self._evals_csv.append(
            {
                "env_steps": step,
                "wall_s": wall,
                "episodes": result.episodes,
                "mean_return": result.mean_return,
                "reward_per_step": result.mean_reward_per_step,
                "termination_rate": result.termination_rate,
                "success_rate": result.success_rate,
                "mean_length": result.mean_length,
                "eval_s": eval_s,
            }
        )
        for name in ("mean_return", "mean_reward_per_step", "termination_rate", "success_rate"):
            self.logger.record(f"eval/{name}", getattr(result, name))
        self.logger.dump(step)
        if self._bar is not None:
            postfix = {"eval r/step": f"{result.mean_reward_per_step:.3f}"}
            postfix["eval term"] = f"{result.termination_rate:.0%}"
            if self._last_return is not None:
                postfix["train return"] = f"{self._last_return:.1f}"
            self._bar.set_postfix(postfix, refresh=False)


__all__ = ["Evaluator", "RunRecorder"]
