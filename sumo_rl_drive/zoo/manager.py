"""rl-zoo3's ExperimentManager with two fixes for our files.

- The evaluation env gets the file's ``env_kwargs``: rl-zoo3 2.9.2 takes the evaluation env's
  arguments from ``--eval-env-kwargs``, else from ``--env-kwargs``, but not from the file, so a
  discrete algorithm (``env_kwargs: {action_type: discrete}``) was evaluated on the continuous
  env (seen: ``throttle = 3.0 is outside [-1, 1]``, and trials scored on the wrong env). Here
  the evaluation env takes the training env's arguments, ``--eval-env-kwargs`` on top.
- Hyperparameter search keeps the file's ``policy_kwargs``: rl-zoo3's samplers return
  ``policy_kwargs={"net_arch": ...}`` and the trial's settings replace the file's key by key,
  so a pixel task's ``features_extractor_class`` (and IQN's ``state_net_arch``) would be lost.
  Here the sampled ``policy_kwargs`` are merged into the file's.
"""

from __future__ import annotations

from typing import Any

import optuna
import rl_zoo3.exp_manager as zoo_exp_manager
from rl_zoo3.hyperparams_opt import HYPERPARAMS_SAMPLER


def merged_policy_kwargs(base: dict[str, Any] | None, sampled: dict[str, Any]) -> dict[str, Any]:
    """``sampled`` hyperparameters whose ``policy_kwargs`` are merged into ``base``'s."""
    if "policy_kwargs" not in sampled:
        return sampled
    return sampled | {"policy_kwargs": {**(base or {}), **sampled["policy_kwargs"]}}


class ExperimentManager(zoo_exp_manager.ExperimentManager):
    """rl-zoo3's experiment manager; the evaluation env takes the file's ``env_kwargs``, a
    trial's ``policy_kwargs`` extend the file's."""

    def _preprocess_hyperparams(self, hyperparams: dict[str, Any]) -> tuple[Any, ...]:
        out = super()._preprocess_hyperparams(hyperparams)
        self.eval_env_kwargs = {**self.env_kwargs, **(self._eval_env_kwargs_args or {})}
        return out

    def objective(self, trial: optuna.Trial) -> float:
        """One trial: rl-zoo3's objective, the sampled ``policy_kwargs`` merged into the file's."""
        base = self._hyperparams.get("policy_kwargs")
        sampler = HYPERPARAMS_SAMPLER[self.algo]

        def merged(
            trial: optuna.Trial, n_actions: int, n_envs: int, additional_args: dict[str, Any]
        ) -> dict[str, Any]:
            return merged_policy_kwargs(base, sampler(trial, n_actions, n_envs, additional_args))

        HYPERPARAMS_SAMPLER[self.algo] = merged
        try:
            return super().objective(trial)
        finally:
            HYPERPARAMS_SAMPLER[self.algo] = sampler
