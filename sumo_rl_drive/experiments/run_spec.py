"""What one training run is: :class:`RunSpec` (its task, algorithm, seed, budget, overrides and
how it runs), the defaults of ``sumo-rl-drive train``, :data:`PRIVILEGED_OVERRIDES`, the
``--set`` overrides (:func:`parse_override`), a run's env arguments (:func:`env_kwargs`), its
summary (:class:`RunResult`), its error (:class:`RunError`) and the settings a resumed run must
keep (:func:`check_same_run`). Re-exported by :mod:`sumo_rl_drive.experiments.run`, which
trains the run."""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, Literal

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

from sumo_rl_drive.algos import ALGORITHMS
from sumo_rl_drive.envs import ENVS
from sumo_rl_drive.envs.core import Isolation
from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.experiments.evaluation import eval_seeds
from sumo_rl_drive.experiments.hyperparams import (
    HyperparameterError,
    OffPolicyConfig,
    _merge,
    hyperparameter_path,
    resolve_hyperparameters,
)
from sumo_rl_drive.experiments.runfiles import RunPaths, read_settings, run_dir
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

    scenario: str | None = Field(
        default=None,
        description=(
            "a scenario file replacing the task's own (e.g. from `sumo-rl-drive scenario new` "
            "for an imported map) or a bundled variant's name (e.g. AdaptiveNavigation-lights):"
            " kept as the file's absolute path, checked to load as the task's scenario"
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

    @field_validator("scenario")
    @classmethod
    def _check_scenario(cls, value: str | None) -> str | None:
        if value is None:
            return None
        from sumo_rl_drive.envs.scenario import load_scenario, scenario_file

        path = scenario_file(value).resolve()
        load_scenario(path)  # a missing or invalid file: ScenarioError with file, key, reason
        return str(path)

    @model_validator(mode="after")
    def _scenario_of_the_task(self) -> RunSpec:
        if self.scenario is not None:
            from sumo_rl_drive.envs.scenario import load_scenario

            name = load_scenario(self.scenario, check_network=False).name
            if name != self.task:
                raise ValueError(f"scenario {self.scenario} is {name}'s, not {self.task}'s")
        return self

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


def env_kwargs(observation: str, scenario: str | None = None) -> dict[str, Any]:
    """The env arguments of a run's ``observation`` and ``scenario`` (none for the defaults)."""
    out: dict[str, Any] = {} if observation == "default" else {"observation": observation}
    if scenario is not None:
        out["scenario"] = scenario
    return out


MAY_CHANGE = frozenset(
    {"steps", "device", "torch_threads", "baseline", "keep_checkpoints", "sim_isolation"}
)


def check_same_run(paths: RunPaths, spec: RunSpec, config: OffPolicyConfig) -> None:
    """A resumed run must have the settings it started with (``steps`` may grow; the device,
    the torch threads, the baseline at the end and which checkpoints are kept may change)."""
    stored = read_settings(paths.config, RunError)
    now = run_settings(spec, config)
    changed = []
    models: dict[str, type[BaseModel]] = {"run": RunSpec, "hyperparameters": type(config)}
    for section in ("run", "hyperparameters"):
        before, after = stored.get(section, {}), now[section]
        fields = models[section].model_fields
        for key in sorted(set(before) | set(after)):
            if key in MAY_CHANGE and section == "run":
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


def run_settings(spec: RunSpec, config: OffPolicyConfig) -> dict[str, Any]:
    return {
        "run": spec.model_dump(mode="json"),
        "hyperparameter_file": str(
            hyperparameter_path(spec.hyperparameter_task, spec.algo, spec.hyperparameter_root)
        ),
        "hyperparameters": config.model_dump(mode="json"),
        "eval_seeds": list(eval_seeds(spec.eval_episodes)),
    }


def existing_run(
    paths: RunPaths,
    resume: bool,
    note: Callable[[str], None],
    error: type[RunError] = RunError,
) -> RunResult | bool:
    """What a run folder holds, checked against ``resume``: a finished run (its result,
    reported as skipped), an unfinished run to continue (True) or nothing yet (False).

    Raises:
        error: a finished or unfinished run without ``resume``, or a folder that holds
            something but no ``config.yaml``.
    """
    if paths.result.exists():
        if not resume:
            raise error(
                f"{paths.root} holds a finished run; use --resume to report it, or another "
                f"--out or --seed"
            )
        note(f"{paths.root}: finished run, skipped")
        return RunResult.read(paths, skipped=True)
    if not (paths.root.exists() and any(paths.root.iterdir())):
        return False
    if not resume:
        raise error(
            f"{paths.root} holds an unfinished run; use --resume to continue it, or another "
            f"--out or --seed"
        )
    if not paths.config.exists():
        raise error(f"{paths.root} is not a run folder (no {paths.config.name})")
    return True


__all__ = [
    "DEFAULT_ALGO",
    "DEFAULT_EVAL_EPISODES",
    "DEFAULT_EVAL_EVERY",
    "DEFAULT_STEPS",
    "DEFAULT_TASK",
    "MAY_CHANGE",
    "PRIVILEGED_OVERRIDES",
    "Device",
    "KeepCheckpoints",
    "RunError",
    "RunResult",
    "RunSpec",
    "check_same_run",
    "env_kwargs",
    "existing_run",
    "parse_override",
    "parse_overrides",
    "run_settings",
]
