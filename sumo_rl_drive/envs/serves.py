"""Which tasks a road network serves, and why not: the report of ``sumo-rl-drive networks check``
and of ``networks import`` (``report.md``).

Each task is checked with its bundled scenario on the network, as ``gym.make(task,
network=path, vehicle_class=vclass)`` builds it: the road map of the vehicle class
(:meth:`SumoRoadMap.from_network`), the spawn points (:func:`resolve_spawns`, a lane derived
from the network) and, for the multi-agent tasks, room for their default two cars
(:func:`check_capacity`). A task refused here is refused when its env is built, with the same
message (tested): for the navigation tasks, that some start road has a route of the task's
length (300-1200 m) to another road. Which route an episode draws (SUMO's fastest, at
``reset``) is not checked.

The report also describes the network as the vehicle class sees it: its lanes, the longest
straights and roads, the junctions, the strongly connected part, the dead ends and the traffic
lights.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from sumo_rl_drive.envs.config import TaskConfig
from sumo_rl_drive.envs.scenario import load_scenario, scenario_path, scenarios_dir
from sumo_rl_drive.envs.spawn import (
    SpawnError,
    check_capacity,
    road_loop_length,
    spawn_capacity,
    straight_length,
    task_spawns,
    through_roads,
)
from sumo_rl_drive.road.sumo_map import SumoRoadMap
from sumo_rl_drive.sim.errors import NetworkFileError
from sumo_rl_drive.sim.netfile import resolve_network
from sumo_rl_drive.sim.permissions import EGO_VCLASS, check_vclass

MULTI_AGENT_CARS = 2
"""cars a multi-agent task is checked for (its envs' default ``n_agents``)"""
TOP = 3
"""longest straights and roads listed"""


@dataclass(frozen=True)
class TaskVerdict:
    """Whether ``task`` runs on the network; if not, the env's own message and a fix."""

    task: str
    serves: bool
    reason: str | None = None
    fix: str | None = None
    note: str | None = None


@dataclass(frozen=True)
class NetworkFacts:
    """The network as the vehicle class sees it (lengths [m])."""

    lanes: int
    lane_km: float
    roads: int
    junctions: int
    traffic_lights: int
    through_roads: int
    dead_ends: tuple[str, ...]
    straights: tuple[tuple[str, float], ...]
    roads_longest: tuple[tuple[str, float], ...]


@dataclass(frozen=True)
class NetworkReport:
    """What :func:`check_network` found."""

    network: Path
    vclass: str
    facts: NetworkFacts | None
    verdicts: tuple[TaskVerdict, ...]
    error: str | None = None


def bundled_tasks() -> list[str]:
    """The tasks with a bundled scenario file (the eleven and the multi-agent ones)."""
    return sorted(p.stem for p in scenarios_dir().glob("*.yaml"))


def _fix(config: TaskConfig, reason: str) -> str:
    spawn = config.spawn
    if "cars do not fit" in reason:
        return "fewer cars (n_agents), a smaller agents.min_gap, or a network with more road"
    if spawn.mode == "road_start":
        return (
            f"a straight road of at least {spawn.min_length:.0f} m ({config.name} starts at the "
            "end of one and drives along it)"
        )
    if "no start road has a route" in reason:
        return "roads shorter than the longest route, joined by junctions, so such routes exist"
    if spawn.mode == "anywhere":
        return (
            "streets a car can leave and come back to (a loop of roads, not only roads that "
            "leave the map or end): import a larger area (--bbox) or add the missing links"
        )
    return f"a road of at least {spawn.min_length:.0f} m to drive along"


def check_task(task: str, network: str | os.PathLike[str], vclass: str = EGO_VCLASS) -> TaskVerdict:
    """Whether ``task``'s env can be built on ``network`` for ``vclass`` (see the module)."""
    config = load_scenario(scenario_path(task), check_network=False)
    net = resolve_network(network)
    try:
        road = SumoRoadMap.from_network(net, vclass)
    except NetworkFileError as exc:
        return TaskVerdict(
            task, False, str(exc), "a vehicle class its lanes admit (--vclass, vehicle_class)"
        )
    try:
        spawns = task_spawns(road, config, f"network {net.name}", derive=True)
        if config.agents is not None:
            where = f"{config.name} on network {net.name}"
            check_capacity(road, spawns, MULTI_AGENT_CARS, config.agents.min_gap, where)
            fits = spawn_capacity(road, spawns, config.agents.min_gap)
            return TaskVerdict(task, True, note=f"up to {min(fits, config.agents.max_agents)} cars")
    except SpawnError as exc:
        return TaskVerdict(task, False, str(exc), _fix(config, str(exc)))
    note = None
    nav = config.navigation
    if nav is not None:
        note = (
            f"{len({road.lane(k).road for k, _ in spawns})} start roads with routes of "
            f"{nav.min_route_length:.0f}-{nav.max_route_length:.0f} m"
        )
    return TaskVerdict(task, True, note=note)


def _traffic_lights(path: Path) -> int:
    import sumolib

    return len(sumolib.net.readNet(str(path)).getTrafficLights())


def network_facts(road: SumoRoadMap, path: Path) -> NetworkFacts:
    """Lanes, straights, roads, junctions, the strongly connected part, dead ends, lights."""
    normal = {k: v for k, v in road.lanes.items() if not v.internal}
    roads = {v.road for v in normal.values()}
    through = through_roads(road)
    dead = sorted(
        r
        for r in roads
        if all(
            all(s in lane.turnarounds for s in lane.successors)
            for lane in normal.values()
            if lane.road == r
        )
    )

    def top(measure: dict[str, float]) -> tuple[tuple[str, float], ...]:
        best: dict[str, tuple[str, float]] = {}
        for k, v in measure.items():  # one lane per road
            r = normal[k].road
            if r not in best or v > best[r][1]:
                best[r] = (k, v)
        return tuple(sorted(best.values(), key=lambda kv: (-kv[1], kv[0]))[:TOP])

    return NetworkFacts(
        lanes=len(normal),
        lane_km=sum(v.length for v in normal.values()) / 1000.0,
        roads=len(roads),
        junctions=len(road.junction_polygons),
        traffic_lights=_traffic_lights(path),
        through_roads=len(through),
        dead_ends=tuple(dead),
        straights=top({k: straight_length(road, k) for k in normal}),
        roads_longest=top({k: road_loop_length(road, k) for k in normal}),
    )


def check_network(
    network: str | os.PathLike[str],
    vclass: str = EGO_VCLASS,
    tasks: Sequence[str] | None = None,
) -> NetworkReport:
    """The report on ``network`` for ``vclass``: its facts and a verdict per task (default:
    :func:`bundled_tasks`)."""
    check_vclass(vclass)
    net = resolve_network(network)
    names = list(tasks) if tasks is not None else bundled_tasks()
    verdicts = tuple(check_task(t, net, vclass) for t in names)
    try:
        road = SumoRoadMap.from_network(net, vclass)
    except NetworkFileError as exc:
        return NetworkReport(net, vclass, None, verdicts, str(exc))
    return NetworkReport(net, vclass, network_facts(road, net), verdicts)


def _listed(names: tuple[str, ...], most: int = 8) -> str:
    if not names:
        return ""
    return f" ({', '.join(names[:most])}{' ...' if len(names) > most else ''})"


def render_report(report: NetworkReport) -> str:
    """The report as Markdown."""
    out = [f"# {report.network.name} for the vehicle class `{report.vclass}`", ""]
    f = report.facts
    if f is None:
        out += [f"The network serves no task: {report.error}", ""]
    else:
        out += [
            f"- lanes the class may use: {f.lanes} on {f.roads} roads, {f.lane_km:.2f} km",
            f"- junctions: {f.junctions}; traffic lights: {f.traffic_lights}",
            f"- strongly connected part (roads a car can leave and come back to): "
            f"{f.through_roads} of {f.roads} roads",
            f"- dead ends: {len(f.dead_ends)}{_listed(f.dead_ends)}",
            "- longest straights (within 3 degrees): "
            + ", ".join(f"{v:.0f} m from `{k}`" for k, v in f.straights),
            "- longest lane-following roads (a lap where one returns): "
            + ", ".join(f"{v:.0f} m from `{k}`" for k, v in f.roads_longest),
            "",
        ]
    out += ["| task | serves | why not | what would fix it |", "|---|---|---|---|"]
    for v in report.verdicts:
        if v.serves:
            out.append(f"| {v.task} | yes{f' ({v.note})' if v.note else ''} | | |")
        else:
            same = report.error is not None and v.reason == report.error
            reason = "as above" if same else (v.reason or "").replace("|", "\\|")
            out.append(f"| {v.task} | no | {reason} | {v.fix or ''} |")
    return "\n".join(out) + "\n"


def write_report(network: str | os.PathLike[str], vclass: str, path: str | os.PathLike[str]) -> str:
    """Write :func:`render_report` of :func:`check_network` to ``path``; returns a one-line
    summary (how many tasks it serves)."""
    report = check_network(network, vclass)
    Path(path).write_text(render_report(report))
    served = sum(v.serves for v in report.verdicts)
    return f"({served} of {len(report.verdicts)} tasks served)"


__all__ = [
    "NetworkFacts",
    "NetworkReport",
    "TaskVerdict",
    "bundled_tasks",
    "check_network",
    "check_task",
    "network_facts",
    "render_report",
    "write_report",
]
