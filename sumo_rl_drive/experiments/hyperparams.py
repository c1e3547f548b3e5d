"""Hyperparameter files: one YAML file per (task, algorithm), ``train/<task>/<algo>.yaml``.

Each file is validated into a frozen pydantic model of its algorithm
(:mod:`sumo_rl_drive.experiments.algo_configs`: :class:`DQNConfig`, :class:`QRDQNConfig`,
:class:`IQNConfig`, :class:`DDPGConfig`, :class:`TD3Config`, :class:`SACConfig`,
:class:`TQCConfig`; Double DQN uses :class:`DQNConfig`). A key a file leaves
out takes the model's default, which is the default of the algorithm's constructor (SB3,
sb3-contrib, or ours); the files carry thesis table 4.1 and the project's choices
(``docs/algorithms/hyperparameters.md``).

- :func:`load_hyperparameters` reads and validates one file;
- :func:`make_model` builds the model for any (task, algorithm) pair, creating the task's env
  with the algorithm's ``action_type`` when none is given; keyword overrides are validated like
  file values.

Every problem is a :class:`HyperparameterError` naming the file (or ``override``), the key and
the reason; unknown task or algorithm names list the known ones.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, get_args

import gymnasium as gym
from pydantic import BaseModel, ValidationError
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm
from stable_baselines3.common.type_aliases import GymEnv
from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv, VecNormalize

from sumo_rl_drive.algos import ALGORITHMS, attach_encoder, set_encoder_weights
from sumo_rl_drive.common.resources import data_dir
from sumo_rl_drive.common.yaml_files import read_mapping
from sumo_rl_drive.envs import ENVS, NAMESPACE
from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.experiments.algo_configs import (
    FEATURES_EXTRACTORS,
    ActionNoise,
    ActionType,
    DDPGConfig,
    DQNConfig,
    EncoderSpec,
    ExtractorKwargs,
    IQNConfig,
    OffPolicyConfig,
    PolicyKwargs,
    QRDQNConfig,
    QRDQNPolicyKwargs,
    SACConfig,
    TD3Config,
    TQCConfig,
    TQCPolicyKwargs,
)
from sumo_rl_drive.experiments.encoders import EncoderArtifact, pretrained_encoder

TASKS: tuple[str, ...] = tuple(ENVS)
"""The task ids that have hyperparameter files (``sumo_rl_drive.envs.ENVS``)."""

TRAIN_DIR_ENV = "SUMO_RL_DRIVE_TRAIN_DIR"
"""Environment variable that replaces the default folder of the hyperparameter files."""


class HyperparameterError(SumoRlDriveError, ValueError):
    """An unknown task or algorithm, a missing or unreadable file, or an invalid value."""


class HyperparameterFileNotFoundError(HyperparameterError, FileNotFoundError):
    """The hyperparameter file of a (task, algorithm) pair does not exist."""


def train_dir() -> Path:
    """The folder of the hyperparameter files: ``$SUMO_RL_DRIVE_TRAIN_DIR`` or the installed
    package's (``train/`` in a checkout)."""
    env = os.environ.get(TRAIN_DIR_ENV)
    if env:
        return Path(env)
    return data_dir("train")


@dataclass(frozen=True)
class AlgorithmSpec:
    """An algorithm name's class and the model of its hyperparameter files."""

    cls: type[OffPolicyAlgorithm]
    config: type[OffPolicyConfig]

    @property
    def action_type(self) -> ActionType:
        """The action type of the envs this algorithm learns on."""
        return self.config.ACTION_TYPE


_CONFIGS: dict[str, type[OffPolicyConfig]] = {
    "dqn": DQNConfig,
    "double_dqn": DQNConfig,
    "qrdqn": QRDQNConfig,
    "iqn": IQNConfig,
    "ddpg": DDPGConfig,
    "td3": TD3Config,
    "sac": SACConfig,
    "tqc": TQCConfig,
}

ALGORITHM_SPECS: dict[str, AlgorithmSpec] = {
    key: AlgorithmSpec(cls, _CONFIGS[key]) for key, cls in ALGORITHMS.items()
}
"""The eight algorithms by their key (:data:`sumo_rl_drive.algos.ALGORITHMS`), which is also
the file name (``train/<task>/<key>.yaml``)."""

ALGORITHM_NAMES: tuple[str, ...] = tuple(ALGORITHM_SPECS)


def _check_names(task: str, algo: str) -> AlgorithmSpec:
    if task not in ENVS:
        raise HyperparameterError(f"unknown task {task!r}; known tasks: {', '.join(TASKS)}")
    if algo not in ALGORITHM_SPECS:
        raise HyperparameterError(
            f"unknown algorithm {algo!r}; known algorithms: {', '.join(ALGORITHM_NAMES)}"
        )
    return ALGORITHM_SPECS[algo]


PROFILES: dict[str, str] = {"thesis": "", "cpu": "cpu"}
"""Named sets of hyperparameter files, by the sub-folder of :func:`train_dir` that holds them:
``thesis`` (thesis table 4.1, ``train/<task>/<algo>.yaml``, the default) and ``cpu`` (the CPU
profile, ``train/cpu/<task>/<algo>.yaml``: pixel tasks learn on a frozen pretrained encoder's
features; docs/algorithms/pixels-on-cpu.md)."""


def profile_root(root: str | os.PathLike[str] | None) -> Path:
    """The folder of a ``root`` argument: a profile name of :data:`PROFILES`, a folder, or
    ``None`` (the thesis files)."""
    if root is None:
        return train_dir()
    if isinstance(root, str) and root in PROFILES:
        return train_dir() / PROFILES[root]
    return Path(root)


def hyperparameter_path(task: str, algo: str, root: str | os.PathLike[str] | None = None) -> Path:
    """The file of a (task, algorithm) pair: ``<root>/<task>/<algo>.yaml`` (``root``: a folder
    or a profile name of :data:`PROFILES`)."""
    _check_names(task, algo)
    return profile_root(root) / task / f"{algo}.yaml"


def _known_keys(model: type[BaseModel], loc: tuple[int | str, ...]) -> list[str]:
    """The keys allowed at ``loc`` (a location inside ``model``), for error messages."""
    for part in loc:
        field = model.model_fields.get(str(part))
        if field is None:
            return []
        nested = [
            arg
            for arg in (field.annotation, *get_args(field.annotation))
            if isinstance(arg, type) and issubclass(arg, BaseModel)
        ]
        if not nested:
            return []
        model = nested[0]
    return list(model.model_fields)


def _validate(config: type[OffPolicyConfig], data: Any, source: str) -> OffPolicyConfig:
    try:
        return config.model_validate(data)
    except ValidationError as exc:
        problems = []
        for err in exc.errors():
            key = ".".join(str(k) for k in err["loc"]) or "(top level)"
            reason = err["msg"].removeprefix("Value error, ")
            if err["type"] == "extra_forbidden":
                known = _known_keys(config, tuple(err["loc"][:-1]))
                reason = f"unknown key (known keys: {', '.join(known)})"
            elif err["type"] != "missing" and "input" in err and key != "(top level)":
                reason = f"{reason} (got {err['input']!r})"
            problems.append(f"  {key}: {reason}")
        raise HyperparameterError(
            f"{source}: invalid {config.__name__}:\n" + "\n".join(problems)
        ) from None


def load_hyperparameters(
    task: str, algo: str, root: str | os.PathLike[str] | None = None
) -> OffPolicyConfig:
    """Load and validate ``<root>/<task>/<algo>.yaml`` (root: :func:`train_dir`).

    Args:
        task: a task id of ``sumo_rl_drive.envs.ENVS``, e.g. ``"LaneKeeping-v0"``.
        algo: one of :data:`ALGORITHM_NAMES`, e.g. ``"sac"``.
        root: the folder holding one sub-folder per task.

    Returns:
        The algorithm's config model (e.g. :class:`SACConfig`), frozen.

    Raises:
        HyperparameterError: an unknown task or algorithm (the known ones are listed), a file
            that is missing (:class:`HyperparameterFileNotFoundError`, with its path), not YAML or
            not a mapping, or invalid values (the file, each key and why).
    """
    spec = _check_names(task, algo)
    path = hyperparameter_path(task, algo, root)
    data = read_mapping(
        path,
        HyperparameterError,
        "hyperparameter",
        "hyperparameters",
        missing=HyperparameterFileNotFoundError,
    )
    return _validate(spec.config, data, str(path))


def _merge(current: Any, value: Any) -> Any:
    if isinstance(value, Mapping) and isinstance(current, dict):
        return {key: _merge(current.get(key), item) for key, item in value.items()} | {
            key: item for key, item in current.items() if key not in value
        }
    return value


def with_overrides(config: OffPolicyConfig, overrides: Mapping[str, Any]) -> OffPolicyConfig:
    """A copy of ``config`` with ``overrides`` applied and validated like file values.

    A dict given for a nested setting (``policy_kwargs``, ``action_noise``,
    ``policy_kwargs.features_extractor_kwargs``) is merged into the current one key by key, at
    every depth; any other value replaces the current one (``action_noise=None`` turns the
    noise off).
    """
    return _validate(type(config), _merge(config.model_dump(), overrides), "override")


def resolve_hyperparameters(
    task: str,
    algo: str,
    overrides: Mapping[str, Any] | None = None,
    root: str | os.PathLike[str] | None = None,
) -> OffPolicyConfig:
    """The file of ``(task, algo)`` with ``overrides`` applied, validated."""
    config = load_hyperparameters(task, algo, root)
    return with_overrides(config, overrides) if overrides else config


def normalized(env: GymEnv) -> VecNormalize:
    """``env`` (an env or VecEnv) with its vector observations scaled by running statistics:
    SB3's ``VecNormalize`` on the observation (on the ``vector`` key of a Dict observation; the
    image stays as it is), rewards unchanged. An env that is already normalised is kept."""
    if isinstance(env, VecNormalize):
        return env
    venv = env if isinstance(env, VecEnv) else DummyVecEnv([lambda: env])
    keys = ["vector"] if isinstance(venv.observation_space, gym.spaces.Dict) else None
    return VecNormalize(venv, norm_obs=True, norm_reward=False, norm_obs_keys=keys)


def build_model(
    algo: str,
    config: OffPolicyConfig,
    env: GymEnv,
    seed: int = 0,
    *,
    device: str = "auto",
    verbose: int = 0,
    tensorboard_log: str | None = None,
    task: str | None = None,
    encoder: EncoderArtifact | None = None,
) -> OffPolicyAlgorithm:
    """The model of ``algo`` with the settings of ``config`` on ``env``.

    A config with ``pretrained_encoder`` gets the encoder's weights from ``encoder``, or
    pretrains (or reads from the cache) the encoder of ``task`` with ``seed``
    (:func:`sumo_rl_drive.experiments.encoders.pretrained_encoder`).

    Raises:
        HyperparameterError: an unknown algorithm, a config of another algorithm, or an env
            whose action space does not fit the algorithm.
    """
    if algo not in ALGORITHM_SPECS:
        raise HyperparameterError(
            f"unknown algorithm {algo!r}; known algorithms: {', '.join(ALGORITHM_NAMES)}"
        )
    spec = ALGORITHM_SPECS[algo]
    if type(config) is not spec.config:
        raise HyperparameterError(
            f"{algo} takes a {spec.config.__name__}, got a {type(config).__name__}"
        )
    wants = gym.spaces.Discrete if config.action_type == "discrete" else gym.spaces.Box
    if not isinstance(env.action_space, wants):
        raise HyperparameterError(
            f"{algo} needs a {wants.__name__} action space (action_type "
            f"{config.action_type!r}), the env has {env.action_space}"
        )
    if config.pretrained_encoder is not None and encoder is None:
        if task is None:
            raise HyperparameterError(
                "pretrained_encoder: give the task (or the encoder) to build this model"
            )
        encoder = pretrained_encoder(task, config.pretrained_encoder, seed)
    if config.normalize_observations:
        env = normalized(env)
    model = spec.cls(
        config.policy_class(),
        env,
        seed=seed,
        device=device,
        verbose=verbose,
        tensorboard_log=tensorboard_log,
        **config.algorithm_kwargs(env),
    )
    if config.pretrained_encoder is not None:
        assert encoder is not None
        set_encoder_weights(model.policy, encoder.state_dict)
        attach_encoder(model)
    return model


def make_model(
    task: str,
    algo: str,
    env: GymEnv | None = None,
    seed: int = 0,
    *,
    root: str | os.PathLike[str] | None = None,
    device: str = "auto",
    verbose: int = 0,
    tensorboard_log: str | None = None,
    encoder: EncoderArtifact | None = None,
    **overrides: Any,
) -> OffPolicyAlgorithm:
    """Build the model of ``algo`` on ``task`` from its hyperparameter file.

    Args:
        task: a task id, e.g. ``"LaneKeeping-v0"``.
        algo: one of :data:`ALGORITHM_NAMES`.
        env: an env or VecEnv to learn on; ``None`` creates
            ``gymnasium.make("sumo_rl_drive/<task>", action_type=<the file's action_type>)``
            (close it with ``model.get_env().close()``).
        seed: seed of the model (networks, exploration, the env's first reset).
        root: folder of the hyperparameter files (default :func:`train_dir`).
        device: torch device of the model.
        verbose: SB3 verbosity.
        tensorboard_log: TensorBoard folder, or none.
        encoder: the pretrained encoder of a file with ``pretrained_encoder`` (none: pretrain
            it, or read it from the cache; see :func:`build_model`).
        **overrides: hyperparameters replacing the file's, validated like them (see
            :func:`with_overrides`), e.g. ``buffer_size=10_000``.

    Raises:
        HyperparameterError: as :func:`load_hyperparameters`; an invalid override (reported as
            ``override``); an env whose action space does not fit the algorithm.
    """
    config = resolve_hyperparameters(task, algo, overrides, root)
    if env is None:
        env = gym.make(f"{NAMESPACE}/{task}", action_type=config.action_type)
    return build_model(
        algo, config, env, seed, device=device, verbose=verbose,
        tensorboard_log=tensorboard_log, task=task, encoder=encoder,
    )  # fmt: skip


__all__ = [
    "ALGORITHM_NAMES",
    "ALGORITHM_SPECS",
    "FEATURES_EXTRACTORS",
    "PROFILES",
    "TASKS",
    "TRAIN_DIR_ENV",
    "ActionNoise",
    "ActionType",
    "AlgorithmSpec",
    "DDPGConfig",
    "DQNConfig",
    "EncoderSpec",
    "ExtractorKwargs",
    "HyperparameterError",
    "HyperparameterFileNotFoundError",
    "IQNConfig",
    "OffPolicyConfig",
    "PolicyKwargs",
    "QRDQNConfig",
    "QRDQNPolicyKwargs",
    "SACConfig",
    "TD3Config",
    "TQCConfig",
    "TQCPolicyKwargs",
    "build_model",
    "hyperparameter_path",
    "load_hyperparameters",
    "make_model",
    "normalized",
    "profile_root",
    "resolve_hyperparameters",
    "train_dir",
    "with_overrides",
]
