"""Optuna samplers of rl-zoo3 for the algorithms it lacks (Double DQN, IQN).

Double DQN takes DQN's sampler as it is (the same hyperparameters). IQN takes DQN's too (it is
a DQN-family learner on sb3-contrib's QR-DQN) with the sampled network split as our vector-task
files split table 4.1's two layers: the first layer is the state embedding ψ
(``state_net_arch``), the rest the head after ψ ⊙ φ(τ) (``net_arch``); rl-zoo3's ``small`` is
thus ψ of 64 and a head of 64, ``big`` ψ of 400 and a head of 300. The quantile counts keep the
file's values (table 4.1).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import optuna
from rl_zoo3.hyperparams_opt import HYPERPARAMS_SAMPLER, convert_offpolicy_params, sample_dqn_params

Sampler = Callable[[optuna.Trial, int, int, dict[str, Any]], dict[str, Any]]
Converter = Callable[[dict[str, Any]], dict[str, Any]]


def split_iqn_net_arch(hyperparams: dict[str, Any]) -> dict[str, Any]:
    """``hyperparams`` with ``policy_kwargs.net_arch`` ``[a, b, ...]`` split into IQN's state
    embedding ``state_net_arch=[a]`` and head ``net_arch=[b, ...]``."""
    out = dict(hyperparams)
    kwargs = dict(out.get("policy_kwargs", {}))
    if "net_arch" in kwargs and len(kwargs["net_arch"]) > 1:
        first, *rest = kwargs["net_arch"]
        kwargs["state_net_arch"], kwargs["net_arch"] = [first], rest
    out["policy_kwargs"] = kwargs
    return out


def sample_iqn_params(
    trial: optuna.Trial, n_actions: int, n_envs: int, additional_args: dict[str, Any]
) -> dict[str, Any]:
    """IQN's hyperparameters for one trial: DQN's search space, the network split."""
    return split_iqn_net_arch(sample_dqn_params(trial, n_actions, n_envs, additional_args))


def convert_iqn_params(sampled: dict[str, Any]) -> dict[str, Any]:
    """A trial's sampled values (``study.best_trial.params``) as IQN's hyperparameters."""
    return split_iqn_net_arch(convert_offpolicy_params(sampled))


SAMPLERS: dict[str, Sampler] = {"double_dqn": sample_dqn_params, "iqn": sample_iqn_params}
"""The sampler rl-zoo3's ``--optimize`` uses, per algorithm of ours it lacks."""

ZOO_SAMPLERS: dict[str, Sampler] = {
    key: HYPERPARAMS_SAMPLER[key] for key in ("dqn", "qrdqn", "ddpg", "td3", "sac", "tqc")
}
"""rl-zoo3's own samplers of the algorithms it has, as rl-zoo3 defines them (kept here so that
:func:`~sumo_rl_drive.zoo.register` can switch between them and their CPU-sized versions)."""

CONVERTERS: dict[str, Converter] = {
    "double_dqn": convert_offpolicy_params,
    "iqn": convert_iqn_params,
}
"""Sampled values -> hyperparameters (rl-zoo3's ``--trial-id`` and report), per algorithm."""


CPU_LIMITS: dict[str, tuple[int, int]] = {"batch_size_pow": (4, 8)}
"""Integer ranges of the CPU-sized search space (``--cpu-search``): batches of 16-256
transitions instead of rl-zoo3's 4-2048 (at 2048 one IQN update took seconds on 2 cores)."""
CPU_CHOICES: dict[str, list[str]] = {"net_arch": ["small", "medium"]}
"""Categorical choices of the CPU-sized search space: 2 x 64 or 2 x 256, not 400-300."""


class CpuSizedTrial:
    """An Optuna trial whose ``batch_size_pow`` and ``net_arch`` suggestions take the ranges of
    :data:`CPU_LIMITS` and :data:`CPU_CHOICES`; everything else is the trial's own."""

    def __init__(self, trial: optuna.Trial) -> None:
        self._trial = trial

    def suggest_int(self, name: str, low: int, high: int, **kwargs: Any) -> int:
        """An integer in rl-zoo3's range, or in the CPU-sized one for the names limited here."""
        low, high = CPU_LIMITS.get(name, (low, high))
        return self._trial.suggest_int(name, low, high, **kwargs)

    def suggest_categorical(self, name: str, choices: Sequence[Any]) -> Any:
        """A choice of rl-zoo3's, or of the CPU-sized ones for the names limited here."""
        return self._trial.suggest_categorical(name, CPU_CHOICES.get(name, list(choices)))

    def __getattr__(self, name: str) -> Any:
        return getattr(self._trial, name)


def cpu_sized(sampler: Sampler) -> Sampler:
    """``sampler`` (any of rl-zoo3's off-policy samplers, or ours) on the CPU-sized space."""

    def sample(
        trial: optuna.Trial, n_actions: int, n_envs: int, additional_args: dict[str, Any]
    ) -> dict[str, Any]:
        return sampler(CpuSizedTrial(trial), n_actions, n_envs, additional_args)  # type: ignore[arg-type]

    return sample
