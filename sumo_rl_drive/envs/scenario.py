"""Scenario files: one YAML file per task (``scenarios/<Id>.yaml``), loaded into a validated
:class:`TaskConfig`; an unknown key or a bad value is reported with the file, key and reason."""

from __future__ import annotations

import os
from pathlib import Path

from pydantic import ValidationError

from sumo_rl_drive.config_files import read_mapping
from sumo_rl_drive.envs.config import TaskConfig
from sumo_rl_drive.errors import SumoRlDriveError


class ScenarioError(SumoRlDriveError, ValueError):
    """A scenario file that is missing, not YAML, or not a valid task."""


def scenarios_dir() -> Path:
    """The folder of the bundled scenario files (``$SUMO_RL_DRIVE_SCENARIOS`` overrides it)."""
    env = os.environ.get("SUMO_RL_DRIVE_SCENARIOS")
    if env:
        return Path(env)
    return Path(__file__).resolve().parents[2] / "scenarios"


def scenario_path(task: str) -> Path:
    """The bundled scenario file of a task id such as ``"LaneKeeping-v0"``."""
    return scenarios_dir() / f"{task.split('/')[-1]}.yaml"


def load_scenario(path: str | os.PathLike[str]) -> TaskConfig:
    """Load and validate a scenario file.

    Raises:
        ScenarioError: naming the file, and for invalid content each offending key and why.
    """
    p = Path(path)
    data = read_mapping(p, ScenarioError, "scenario", "settings")
    try:
        return TaskConfig.model_validate(data)
    except ValidationError as exc:
        problems = []
        for err in exc.errors():
            key = ".".join(str(k) for k in err["loc"]) or "(top level)"
            reason = err["msg"]
            if err["type"] == "extra_forbidden":
                reason = "unknown key"
            elif "input" in err and err["type"] != "missing":
                reason = f"{reason} (got {err['input']!r})"
            problems.append(f"  {key}: {reason}")
        raise ScenarioError(f"{p}: invalid scenario:\n" + "\n".join(problems)) from None
