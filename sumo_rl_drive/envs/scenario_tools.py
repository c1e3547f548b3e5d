"""Authoring scenario files: a commented template of every key (``sumo-rl-drive scenario new``)
and the checks of ``scenario check``: what the env would refuse (with file, key and reason) and
warnings about settings that load but make poor episodes.

The template is generated from :class:`~sumo_rl_drive.envs.config.TaskConfig` itself (its
fields' descriptions, units, defaults and ranges), so it cannot drift from what the loader
accepts; it holds the task's bundled settings, with the network replaced.
"""

from __future__ import annotations

import math
import os
import textwrap
import types
import typing
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal, get_args, get_origin

import annotated_types
from pydantic import BaseModel
from pydantic.fields import FieldInfo

from sumo_rl_drive.envs.config import TaskConfig
from sumo_rl_drive.envs.demand import check_flows, flow_warnings
from sumo_rl_drive.envs.scenario import ScenarioError, load_scenario, scenario_path
from sumo_rl_drive.envs.spawn import SpawnError, spawn_capacity, task_spawns
from sumo_rl_drive.road.sumo_map import SumoRoadMap
from sumo_rl_drive.sim.errors import NetworkFileError, RouteNotFoundError, UnknownIdError
from sumo_rl_drive.sim.netfile import resolve_network
from sumo_rl_drive.sim.permissions import check_vclass

STEP_LENGTH = 0.1
"""simulated time per env step [s] (the sessions' default)"""
JAM_SPACING = 7.5
"""road one standing car takes: SUMO's default car (5 m) and its gap (2.5 m) [m]"""
FREE_FLOW_SHARE = 0.3
"""traffic denser than this share of the jam density is warned about [-]"""


def _model_of(annotation: Any) -> type[BaseModel] | None:
    """The pydantic model a field holds (also inside ``X | None``), else None."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    if get_origin(annotation) in (typing.Union, types.UnionType):
        for arg in get_args(annotation):
            if isinstance(arg, type) and issubclass(arg, BaseModel):
                return arg
    return None


def _item_model(annotation: Any) -> type[BaseModel] | None:
    """The pydantic model of a tuple or list field's items, else None."""
    if get_origin(annotation) in (tuple, list):
        for arg in get_args(annotation):
            if isinstance(arg, type) and issubclass(arg, BaseModel):
                return arg
    return None


def _choices(annotation: Any) -> tuple[Any, ...] | None:
    if get_origin(annotation) is Literal:
        return get_args(annotation)
    return None


def _range(field: FieldInfo) -> str:
    parts = []
    for m in field.metadata:
        for name, sign in (("ge", ">="), ("gt", ">"), ("le", "<="), ("lt", "<")):
            value = getattr(m, name, None)
            if value is not None and isinstance(m, annotated_types.BaseMetadata):
                parts.append(f"{sign} {value:g}" if isinstance(value, int | float) else "")
    return ", ".join(p for p in parts if p)


def _scalar(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        return repr(value)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, list | tuple):
        return "[" + ", ".join(_scalar(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {_scalar(v)}" for k, v in value.items()) + "}"
    text = str(value)
    plain = text and all(c.isalnum() or c in "-_./" for c in text) and text[0] not in "-."
    return (
        text if plain and text.lower() not in ("null", "true", "false", "yes", "no") else repr(text)
    )


def _comment(field: FieldInfo, default: Any) -> str:
    bits = [field.description or ""]
    choices = _choices(field.annotation)
    if choices:
        bits.append("one of " + ", ".join(str(c) for c in choices))
    rng = _range(field)
    if rng:
        bits.append(rng)
    if default is not None or not field.is_required():
        bits.append(f"default {_scalar(default)}" if not field.is_required() else "required")
    else:
        bits.append("required")
    return "; ".join(b for b in bits if b)


def _emit(
    model: type[BaseModel], data: dict[str, Any], indent: int, out: list[str], prefix: str = ""
) -> None:
    pad = "  " * indent
    for name, field in model.model_fields.items():
        value = data.get(name)
        default = None if field.is_required() else field.get_default(call_default_factory=True)
        sub = _model_of(field.annotation)
        if isinstance(default, BaseModel):
            default = "the settings below"
        if sub is not None and not field.description and sub.__doc__:
            field = FieldInfo.merge_field_infos(
                field, description=sub.__doc__.split("\n")[0].rstrip(".")
            )
        for line in textwrap.wrap(_comment(field, default), 98 - len(pad) - len(prefix)):
            out.append(f"{prefix}{pad}# {line}")
        if sub is not None and isinstance(value, dict):
            out.append(f"{prefix}{pad}{name}:")
            _emit(sub, value, indent + 1, out, prefix)
        elif sub is not None and value is None and not prefix:
            out.append(f"{pad}{name}: null")
            try:
                example = sub().model_dump(mode="json")
            except ValueError:
                continue  # no settings without required keys: nothing to show
            out.append(f"{pad}# to set it, replace the line above with (defaults shown):")
            out.append(f"# {pad}{name}:")
            _emit(sub, example, indent + 1, out, prefix="# ")
        else:
            out.append(f"{prefix}{pad}{name}: {_scalar(value)}")
            item = _item_model(field.annotation)
            if item is not None and not value:  # an empty list of settings: show one
                example = {
                    k: (k.upper() if f.is_required() else f.get_default())
                    for k, f in item.model_fields.items()
                }
                out.append(f"{prefix}{pad}# each item: {_scalar(example)}")


def scenario_template(
    task: str, network: str | os.PathLike[str] | None = None, vehicle_class: str | None = None
) -> str:
    """The scenario file text of ``task``'s bundled settings with every key present and
    commented (meaning, unit, range, default); ``network`` replaces the map (the spawn lane is
    then derived from it unless it has the bundled one), ``vehicle_class`` the cars' class."""
    config = load_scenario(scenario_path(task), check_network=False)
    if vehicle_class is not None:
        config = config.model_copy(update={"vehicle_class": check_vclass(vehicle_class)})
    if network is not None:
        update: dict[str, Any] = {"network": str(network)}
        road = SumoRoadMap.from_network(resolve_network(network), config.vehicle_class)
        if config.spawn.lane is not None and config.spawn.lane not in road.lanes:
            update["spawn"] = config.spawn.model_copy(update={"lane": None})
        config = config.model_copy(update=update)
    out = [
        f"# Scenario of {task},",
        "# written by `sumo-rl-drive scenario new`: every key, with its meaning, unit, range and",
        "# default. Check it with `sumo-rl-drive scenario check FILE`;",
        f"# use it with gym.make('sumo_rl_drive/{task}', scenario=FILE).",
    ]
    _emit(TaskConfig, config.model_dump(mode="json"), 0, out)
    return "\n".join(out) + "\n"


@dataclass(frozen=True)
class ScenarioCheck:
    """What ``scenario check`` found: ``errors`` (the env would refuse the file) and
    ``warnings`` (it loads, but the episodes may not be what was meant)."""

    path: Path
    errors: tuple[str, ...]
    warnings: tuple[str, ...]


def _warnings(config: TaskConfig, road: SumoRoadMap, spawns: list[tuple[str, float]]) -> list[str]:
    out = []
    jam = 1000.0 / JAM_SPACING
    lane_km = sum(v.length for v in road.lanes.values() if not v.internal) / 1000.0
    t = config.traffic
    density = t.count / max(lane_km, 1e-9) if t.count is not None else t.density
    if density > FREE_FLOW_SHARE * jam:
        out.append(
            f"traffic: {density:.0f} vehicles per km of lane is denser than the roads hold in "
            f"free flow (jammed at {jam:.0f}; over {FREE_FLOW_SHARE * jam:.0f} SUMO's cars "
            "queue): lower traffic.density or traffic.count"
        )
    out += flow_warnings(road, t)
    if config.agents is not None:
        fits = spawn_capacity(road, spawns, config.agents.min_gap)
        if fits < config.agents.max_agents:
            out.append(
                f"agents: the {len(spawns)} spawn points hold {fits} cars "
                f"{config.agents.min_gap:g} m apart, fewer than agents.max_agents = "
                f"{config.agents.max_agents}: more cars are refused when the env is built"
            )
    nav = config.navigation
    if nav is not None:
        need = nav.max_route_length / (nav.cruise_speed / 3.6) / STEP_LENGTH
        if need > config.time_limit:
            out.append(
                f"time_limit: {config.time_limit} steps ({config.time_limit * STEP_LENGTH:.0f} s) "
                f"is shorter than the longest route takes at the cruise speed "
                f"({nav.max_route_length:.0f} m at {nav.cruise_speed:g} km/h: {need:.0f} steps)"
            )
    return out


def check_scenario(path: str | os.PathLike[str]) -> ScenarioCheck:
    """Load ``path`` as the env would (every refusal, with file, key and reason) and add the
    warnings of the module's docstring."""
    p = Path(path)
    try:
        config = load_scenario(p, check_network=False)
        net = resolve_network(config.network)
        road = SumoRoadMap.from_network(net, config.vehicle_class)
        spawns = task_spawns(road, config, f"network {net.name}", derive=config.spawn.lane is None)
        check_flows(road, config.traffic, f"network {net.name}")
    except ScenarioError as exc:
        return ScenarioCheck(p, (str(exc),), ())
    except (NetworkFileError, SpawnError, UnknownIdError, RouteNotFoundError) as exc:
        key = {NetworkFileError: "network", SpawnError: "spawn"}.get(type(exc), "traffic.flows")
        return ScenarioCheck(p, (f"{p}: invalid scenario:\n  {key}: {exc}",), ())
    return ScenarioCheck(p, (), tuple(_warnings(config, road, spawns)))


__all__ = ["ScenarioCheck", "check_scenario", "scenario_template"]
