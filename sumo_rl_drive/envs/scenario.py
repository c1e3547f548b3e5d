"""Scenario files: one YAML file per task (``scenarios/<Id>.yaml``), loaded into a validated
:class:`TaskConfig`; an unknown key or a bad value is reported with the file, key and reason."""

from __future__ import annotations

import math
import os
from pathlib import Path

from pydantic import ValidationError

from sumo_rl_drive.common.resources import data_dir
from sumo_rl_drive.common.yaml_files import read_mapping
from sumo_rl_drive.envs.config import TaskConfig
from sumo_rl_drive.envs.demand import check_flows, resolve_route_files
from sumo_rl_drive.envs.spawn import SpawnError, resolve_spawns
from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.road.sumo_map import SumoRoadMap
from sumo_rl_drive.sim.errors import NetworkFileError, RouteNotFoundError, UnknownIdError
from sumo_rl_drive.sim.netfile import resolve_network
from sumo_rl_drive.sim.permissions import check_vclass


class ScenarioError(SumoRlDriveError, ValueError):
    """A scenario file that is missing, not YAML text, or not a valid task (the file, each
    offending key and why)."""


def scenarios_dir() -> Path:
    """The folder of the bundled scenario files, in the installed package (``scenarios/`` in a
    checkout; ``$SUMO_RL_DRIVE_SCENARIOS`` overrides it)."""
    env = os.environ.get("SUMO_RL_DRIVE_SCENARIOS")
    if env:
        return Path(env)
    return data_dir("scenarios")


def scenario_path(task: str) -> Path:
    """The bundled scenario file of a task id such as ``"LaneKeeping-v0"``."""
    return scenarios_dir() / f"{task.split('/')[-1]}.yaml"


def variants_dir() -> Path:
    """The folder of the bundled scenario variants (``scenarios/variants/``): other setups of a
    task, given by name as ``scenario=`` (e.g. ``"AdaptiveNavigation-lights"``)."""
    return scenarios_dir() / "variants"


def variant_names() -> list[str]:
    """The names of the bundled scenario variants."""
    folder = variants_dir()
    return sorted(p.stem for p in folder.glob("*.yaml")) if folder.is_dir() else []


def scenario_file(scenario: str | os.PathLike[str]) -> Path:
    """A scenario file's path: ``scenario`` as a path where it names a file (or has a folder
    or a ``.yaml`` suffix), else the bundled variant of that name.

    Raises:
        ScenarioError: neither a file nor a variant (the variants listed).
    """
    p = Path(scenario).expanduser()
    if p.is_file() or p.suffix in (".yaml", ".yml") or len(p.parts) > 1:
        return p
    variant = variants_dir() / f"{p.name}.yaml"
    if variant.is_file():
        return variant
    known = ", ".join(variant_names()) or "none"
    raise ScenarioError(
        f"scenario {os.fspath(scenario)!r} is neither a file nor a bundled variant "
        f"(variants: {known})"
    )


def load_scenario(path: str | os.PathLike[str], check_network: bool = True) -> TaskConfig:
    """Load and validate a scenario file.

    Checked here, each with the file, the key and the reason: the file is YAML text with no
    key twice; every key known, every value of its type and range, and finite (only
    ``max_offset`` may be ``.inf``); the observation and reward names known, and what they
    read present (a target velocity, navigation). With ``check_network`` (the default; off
    when a ``network=`` replaces the scenario's own) also: the network is a readable SUMO
    network, the spawn lane is one of its lanes (a misspelled one is refused with the
    nearest names), and the spawn points the task needs exist on it.

    Raises:
        ScenarioError: naming the file, and for invalid content each offending key and why.
    """
    p = Path(path)
    data = read_mapping(p, ScenarioError, "scenario", "settings")
    problems = [f"  {key}: {reason}" for key, reason in _non_finite(data)]
    if problems:
        raise ScenarioError(f"{p}: invalid scenario:\n" + "\n".join(problems))
    try:
        config = TaskConfig.model_validate(data)
    except ValidationError as exc:
        for err in exc.errors():
            key = ".".join(str(k) for k in err["loc"]) or "(top level)"
            reason = err["msg"].removeprefix("Value error, ")
            if err["type"] == "extra_forbidden":
                reason = "unknown key"
            elif err["type"] != "missing" and not isinstance(err.get("input", {}), dict):
                reason = f"{reason} (got {_short(err['input'])})"
            problems.append(f"  {key}: {reason}")
        raise ScenarioError(f"{p}: invalid scenario:\n" + "\n".join(problems)) from None
    if config.traffic.route_files:  # relative to the scenario file's folder
        files, missing = resolve_route_files(config.traffic, p.parent)
        if missing:
            raise ScenarioError(f"{p}: invalid scenario:\n" + "\n".join(f"  {m}" for m in missing))
        traffic = config.traffic.model_copy(update={"route_files": files})
        config = config.model_copy(update={"traffic": traffic})
    if check_network:
        _check_network(config, p)
    return config


FINITE_EXEMPT = frozenset({"max_offset"})  # keys that may be .inf ("none")


def task_config(
    task: str,
    scenario: str | os.PathLike[str] | None,
    network: str | os.PathLike[str] | None,
    config: TaskConfig | None,
    unexpected: dict[str, object],
    vehicle_class: str | None = None,
) -> TaskConfig:
    """A task env's configuration: ``config`` as given, else the ``scenario`` file (or bundled
    variant name, :func:`scenario_file`), else the task's bundled file (the network is checked
    only where ``network`` does not replace it);
    ``vehicle_class`` (a SUMO vehicle class) replaces the file's.

    Raises:
        TypeError: ``unexpected`` holds constructor arguments the task does not take.
        ValueError: an unknown vehicle class (SUMO's classes listed).
    """
    if unexpected:
        raise TypeError(f"{task}: unexpected arguments {sorted(unexpected)}")
    if config is None:
        path = scenario_file(scenario) if scenario is not None else scenario_path(task)
        config = load_scenario(path, check_network=network is None and vehicle_class is None)
    if vehicle_class is not None:
        config = config.model_copy(update={"vehicle_class": check_vclass(vehicle_class)})
    return config


def _non_finite(data: object, key: str = "") -> list[tuple[str, str]]:
    """(key, reason) for every NaN or infinite number in the raw YAML data."""
    found: list[tuple[str, str]] = []
    if isinstance(data, dict):
        for k, v in data.items():
            found += _non_finite(v, f"{key}.{k}" if key else str(k))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            found += _non_finite(v, f"{key}.{i}")
    elif (
        isinstance(data, float)
        and not math.isfinite(data)
        and not (key in FINITE_EXEMPT and data == math.inf)
    ):
        exempt = ", ".join(sorted(FINITE_EXEMPT))
        found.append((key, f"must be a finite number, got {data} (only {exempt} may be .inf)"))
    return found


def _short(value: object) -> str:
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def _check_network(config: TaskConfig, path: Path) -> None:
    """The scenario's network, spawn lane and spawn points (see :func:`load_scenario`)."""

    def refuse(key: str, reason: str) -> ScenarioError:
        return ScenarioError(f"{path}: invalid scenario:\n  {key}: {reason}")

    try:
        net = resolve_network(config.network)
        road = SumoRoadMap.from_network(net, config.vehicle_class)
    except NetworkFileError as exc:
        raise refuse("network", str(exc)) from None
    lane = config.spawn.lane
    if lane is not None:
        known = [k for k, v in road.lanes.items() if not v.internal]
        if lane not in road.lanes:
            raise refuse("spawn.lane", str(UnknownIdError("lane", lane, known, net.name)))
        if road.lane(lane).internal:
            raise refuse("spawn.lane", f"{lane!r} is a junction lane; start on a road's lane")
    try:
        resolve_spawns(road, config.spawn, f"network {net.name}", derive=False)
    except SpawnError as exc:
        raise refuse("spawn", str(exc)) from None
    try:
        check_flows(road, config.traffic, f"network {net.name}")
    except (UnknownIdError, RouteNotFoundError) as exc:
        raise refuse("traffic.flows", str(exc)) from None
