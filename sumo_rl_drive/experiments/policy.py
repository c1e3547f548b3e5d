"""A trained policy read back from a run folder: the final model or any checkpoint."""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm

from sumo_rl_drive.algos import ALGORITHMS
from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.experiments.evaluation import (
    EvalResult,
    make_eval_env,
    policy_act,
    run_episodes,
)
from sumo_rl_drive.experiments.runfiles import RunPaths, read_settings


class RunFolderError(SumoRlDriveError, ValueError):
    """A folder that is not a run folder, or lacks the checkpoint asked for."""


@dataclass(frozen=True)
class RunPolicy:
    """The deterministic policy of a run's model, with what it needs to act in the task."""

    task: str
    algo: str
    action_type: str
    env_steps: int
    """Environment steps the model had trained for."""
    model: OffPolicyAlgorithm
    normalizer: Any | None
    """The observation statistics (``VecNormalize``) of a run that normalises observations."""
    observation: str = "default"
    """What the policy observes: the task's own observation or ``"privileged"`` (the env's
    ``observation=`` argument; :meth:`env_kwargs`)."""

    scenario: str | None = None
    """The scenario file the run trained on, where one replaced the task's own."""

    def env_kwargs(self) -> dict[str, Any]:
        """The arguments of ``gym.make`` beside the action type that the policy's env needs."""
        out: dict[str, Any] = {}
        if self.observation != "default":
            out["observation"] = self.observation
        if self.scenario is not None:
            out["scenario"] = self.scenario
        return out

    def act_fn(self) -> Callable[[Any], Any]:
        """``act(obs) -> action`` for one env of the task with :attr:`action_type`."""
        return policy_act(self.model, self.normalizer)

    def evaluate(self, seeds: Sequence[int]) -> EvalResult:
        """The deterministic policy on one episode per seed, in the env it acts in (its own
        action type, observation and scenario)."""
        env = make_eval_env(self.task, self.action_type, **self.env_kwargs())
        try:
            return run_episodes(env, self.act_fn(), seeds)
        finally:
            env.close()

    def predict(
        self,
        observation: Any,
        state: Any = None,
        episode_start: Any = None,
        deterministic: bool = True,
    ) -> tuple[Any, Any]:
        """SB3's ``model.predict`` on raw observations of the task: they are scaled by
        :attr:`normalizer` first where the run normalised them (SB3's own ``predict`` expects
        scaled ones). Deterministic unless told otherwise, as in the evaluations."""
        obs = observation if self.normalizer is None else self.normalizer.normalize_obs(observation)
        return self.model.predict(obs, state, episode_start, deterministic)


def run_settings(folder: str | os.PathLike[str]) -> dict[str, Any]:
    """The ``config.yaml`` of a run folder, checked to be one."""
    paths = RunPaths(Path(folder))
    if not paths.root.is_dir():
        raise RunFolderError(f"run folder not found: {paths.root}")
    if not paths.config.is_file():
        raise RunFolderError(f"{paths.root}: not a run folder (no config.yaml)")
    data = read_settings(paths.config, RunFolderError)
    run = data["run"]
    for key in ("task", "algo"):
        if key not in run:
            raise RunFolderError(f"{paths.config}: run.{key} missing")
    if run["algo"] not in ALGORITHMS:
        raise RunFolderError(f"{paths.config}: unknown algorithm {run['algo']!r}")
    return data


def load_run_policy(
    folder: str | os.PathLike[str], step: int | None = None, device: str = "cpu"
) -> RunPolicy:
    """The policy of a run: the checkpoint at ``step`` environment steps, or (``None``) the
    final model, or the latest checkpoint of a run that has not finished.

    Raises:
        RunFolderError: not a run folder; no such checkpoint (the saved steps are listed).
    """
    from stable_baselines3.common.vec_env import VecNormalize

    paths = RunPaths(Path(folder))
    settings = run_settings(folder)
    run = settings["run"]
    hyper = settings["hyperparameters"]
    steps = paths.checkpoint_steps()
    if step is None and paths.model.is_file():
        model_path, norm_path = paths.model, paths.normalizer
    else:
        if not steps:
            raise RunFolderError(f"{paths.root}: no model and no checkpoint saved yet")
        chosen = steps[-1] if step is None else step
        if chosen not in steps:
            raise RunFolderError(
                f"{paths.root}: no checkpoint at {chosen} steps (saved: "
                f"{', '.join(map(str, steps))})"
            )
        model_path, norm_path = paths.checkpoint_model(chosen), paths.checkpoint_normalizer(chosen)
    model = ALGORITHMS[run["algo"]].load(model_path, device=device)
    normalizer = None
    if hyper.get("normalize_observations"):
        if not norm_path.is_file():
            raise RunFolderError(f"{norm_path}: observation statistics of the model missing")
        import pickle

        with open(norm_path, "rb") as handle:
            normalizer = pickle.load(handle)  # a VecNormalize without its env
        assert isinstance(normalizer, VecNormalize)
        normalizer.training = False
    return RunPolicy(
        task=run["task"],
        algo=run["algo"],
        action_type=hyper.get("action_type", "continuous"),
        env_steps=int(model.num_timesteps),
        model=model,
        normalizer=normalizer,
        observation=run.get("observation", "default"),
        scenario=run.get("scenario"),
    )


__all__ = ["RunFolderError", "RunPolicy", "load_run_policy", "run_settings"]
