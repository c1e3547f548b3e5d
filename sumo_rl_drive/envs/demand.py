"""Traffic demand of a scenario checked against its map: the flows' edges exist and connect,
their rates fit their entries, and route files are found (relative to the scenario file).

The simulation side (vehicles entering at rates, the vehicle kinds) is
:mod:`sumo_rl_drive.sim.flows` and :mod:`sumo_rl_drive.sim.traffic`.
"""

from __future__ import annotations

import itertools
from collections import deque
from pathlib import Path

from sumo_rl_drive.envs.spawn import road_graph
from sumo_rl_drive.road.sumo_map import SumoRoadMap
from sumo_rl_drive.sim.config import TrafficConfig
from sumo_rl_drive.sim.errors import RouteNotFoundError, UnknownIdError

LANE_CAPACITY = 1800.0
"""vehicles per hour one lane carries at most (the usual saturation flow) [veh/h]"""


def _reaches(graph: dict[str, set[str]], a: str, b: str) -> bool:
    if a == b:
        return True
    queue, seen = deque([a]), {a}
    while queue:
        for nxt in graph.get(queue.popleft(), ()):
            if nxt == b:
                return True
            if nxt not in seen:
                seen.add(nxt)
                queue.append(nxt)
    return False


def check_flows(road: SumoRoadMap, traffic: TrafficConfig, where: str) -> None:
    """Refuse a flow whose edges are not roads of the map, or do not connect in order.

    Raises:
        UnknownIdError: an edge the map lacks (close names suggested), naming the flow.
        RouteNotFoundError: no way from one of a flow's edges to the next.
    """
    graph = road_graph(road, turnarounds=True)  # the routes SUMO may give the flows
    for i, flow in enumerate(traffic.flows):
        place = f"traffic.flows.{i} on {where}"
        for edge in flow.edges:
            if edge not in graph:
                raise UnknownIdError("edge", edge, sorted(graph), place)
        for a, b in itertools.pairwise(flow.edges):
            if not _reaches(graph, a, b):
                raise RouteNotFoundError(f"{place}: no road leads from edge {a!r} to {b!r}")


def flow_warnings(road: SumoRoadMap, traffic: TrafficConfig) -> list[str]:
    """Flows entering faster than their first edge's lanes carry (:data:`LANE_CAPACITY`)."""
    per_entry: dict[str, float] = {}
    for flow in traffic.flows:
        per_entry[flow.edges[0]] = per_entry.get(flow.edges[0], 0.0) + flow.rate
    out = []
    for edge, rate in per_entry.items():
        lanes = sum(1 for v in road.lanes.values() if v.road == edge and not v.internal)
        if rate > LANE_CAPACITY * max(lanes, 1):
            out.append(
                f"traffic.flows: {rate:.0f} vehicles per hour enter on {edge!r}, more than its "
                f"{lanes} lane(s) carry (about {LANE_CAPACITY:.0f} per lane): the rest wait, "
                "and entries beyond 5 waiting per flow are dropped"
            )
    return out


def resolve_route_files(traffic: TrafficConfig, base: Path) -> tuple[tuple[str, ...], list[str]]:
    """The route files as absolute paths (relative ones from ``base``, the scenario file's
    folder) and the problems: (index, reason) as ``"traffic.route_files.i: ..."``."""
    paths, problems = [], []
    for i, name in enumerate(traffic.route_files):
        p = Path(name).expanduser()
        p = p if p.is_absolute() else (base / p)
        if not p.is_file():
            problems.append(f"traffic.route_files.{i}: SUMO route file not found: {p}")
        paths.append(str(p.resolve()))
    return tuple(paths), problems
