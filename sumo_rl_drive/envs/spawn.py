"""Spawn points: spread along a road, at a road's start, or anywhere; derived from any network
when the scenario's lane is not in it.

Spawn points lie on lanes the ego's vehicle class may use (the road map holds no others) and
never inside a junction; ``anywhere`` spawns (navigation) also keep off dead ends and roads a
car could not come back to (:func:`through_roads`), or, on a map without such roads (a
junction whose roads all leave the map), start on the roads that enter it
(:func:`entry_exit_roads`).
"""

from __future__ import annotations

import heapq
import itertools
import math
from collections import Counter
from collections.abc import Iterable

import numpy as np

from sumo_rl_drive.envs.config import SpawnConfig, TaskConfig
from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.road.base import RoadMap
from sumo_rl_drive.sim.errors import UnknownIdError
from sumo_rl_drive.sim.topology import strongly_connected

MAX_ROAD = 20_000.0  # longest road walked to find a lap [m]
STRAIGHT_TOLERANCE = math.radians(3.0)  # a road counts as straight within this heading [rad]


class SpawnError(SumoRlDriveError, ValueError):
    """The network cannot serve the task's spawn needs (the message says why and where)."""


def road_loop_length(road: RoadMap, lane_id: str) -> float:
    """Length [m] of the lane-following path from the start of ``lane_id`` back to it (a lap),
    or to the road's end where it does not return (at most MAX_ROAD)."""
    total = 0.0
    lane = road.lane(lane_id)
    seen = {lane_id}
    while total < MAX_ROAD:
        total += lane.length
        nxt = lane.next_straight
        if nxt is None or nxt in seen:
            return total
        seen.add(nxt)
        lane = road.lane(nxt)
    return total


def straight_length(road: RoadMap, lane_id: str) -> float:
    """Length [m] of road ahead from the start of ``lane_id`` whose heading stays within 3 deg
    of the heading at the start."""
    lane = road.lane(lane_id)
    p = lane.shape
    start = math.atan2(p[1, 1] - p[0, 1], p[1, 0] - p[0, 0])
    total = 0.0
    seen = set()
    while lane.id not in seen and total < MAX_ROAD:
        seen.add(lane.id)
        pts = lane.shape[:, :2]
        for a, b in itertools.pairwise(pts):
            seg = math.hypot(b[0] - a[0], b[1] - a[1])
            if seg < 1e-9:
                continue
            yaw = math.atan2(b[1] - a[1], b[0] - a[0])
            if abs((yaw - start + math.pi) % (2 * math.pi) - math.pi) > STRAIGHT_TOLERANCE:
                return total
            total += seg
        if lane.next_straight is None:
            return total
        lane = road.lane(lane.next_straight)
    return total


def walk(road: RoadMap, lane_id: str, s: float) -> tuple[str, float]:
    """The (lane, position) ``s`` [m] along the lane-following path from ``lane_id``."""
    lane = road.lane(lane_id)
    while s > lane.length and lane.next_straight is not None:
        s -= lane.length
        lane = road.lane(lane.next_straight)
    return lane.id, min(s, lane.length)


def spawn_points(
    road: RoadMap, lane_id: str, count: int, offset: float = 5.0, all_lanes: bool = False
) -> list[tuple[str, float]]:
    """``count`` (lane, s) points evenly spaced over the road from ``lane_id`` (one lap where it
    returns), each moved off junction lanes onto the next normal lane; with ``all_lanes``
    point i goes to lane ``i mod n`` of the n lanes of its road (same position along it)."""
    length = road_loop_length(road, lane_id)
    step = length / count
    points = []
    for i in range(count):
        lane, s = walk(road, lane_id, offset + i * step)
        info = road.lane(lane)
        while info.internal and info.next_straight is not None:
            lane, s = info.next_straight, offset
            info = road.lane(lane)
        if all_lanes:
            siblings = sorted(
                (v.index, k)
                for k, v in road.lanes.items()
                if v.road == info.road and not v.internal
            )
            lane = siblings[i % len(siblings)][1]
            s = min(s, road.lane(lane).length)
        points.append((lane, s))
    return points


def _normal_lanes(road: RoadMap) -> list[str]:
    return sorted(k for k, v in road.lanes.items() if not v.internal)


def road_graph(road: RoadMap, turnarounds: bool = False) -> dict[str, set[str]]:
    """Per road, the roads a car can drive onto from it through a junction (U-turns only with
    ``turnarounds``: SUMO's router takes them where the network has them)."""
    graph: dict[str, set[str]] = {}
    for lane in road.lanes.values():
        if lane.internal:
            continue
        out = graph.setdefault(lane.road, set())
        todo = [k for k in lane.successors if turnarounds or k not in lane.turnarounds]
        seen: set[str] = set()
        while todo:  # through the junction's internal lanes to the next road
            k = todo.pop()
            if k in seen:
                continue
            seen.add(k)
            nxt = road.lane(k)
            if nxt.internal:
                todo.extend(nxt.successors)
            elif nxt.road != lane.road:
                out.add(nxt.road)
    return graph


def through_roads(road: RoadMap) -> set[str]:
    """Roads a car can leave and come back to without turning round: those of a strongly
    connected part (more than one road) of the road graph without U-turns.

    Dead ends (and the street leading into one), one-way spurs and roads only leading in or
    out are left out; the road map holds only lanes a car may use, so footways, cycleways and
    rail never link roads.
    """
    graph = road_graph(road)
    component = strongly_connected({k: tuple(sorted(v)) for k, v in graph.items()})
    sizes = Counter(component.values())
    return {k for k, c in component.items() if sizes[c] > 1}


def entry_exit_roads(road: RoadMap) -> tuple[set[str], set[str]]:
    """Roads onto which no road leads (they enter the map, or leave a dead end) and roads
    that lead onto none (they leave the map, or end in a dead end)."""
    graph = road_graph(road)
    reached = {n for outs in graph.values() for n in outs}
    return {r for r in graph if r not in reached}, {r for r, outs in graph.items() if not outs}


def routable_roads(road: RoadMap, min_length: float, max_length: float) -> set[str]:
    """Roads from whose start a route of ``min_length``-``max_length`` [m] (the start road and
    the target road counted whole, as navigation's routes are) leads to a target, by the
    shortest path over the road graph (junctions' own length left out). Targets are, as the
    navigator draws them: from a through road (:func:`through_roads`) another through road,
    from an entry road a road that leaves the map (:func:`entry_exit_roads`)."""
    graph = road_graph(road)
    through = through_roads(road)
    _, exits = entry_exit_roads(road)
    length: dict[str, float] = {}
    for lane in road.lanes.values():
        if not lane.internal:
            length[lane.road] = max(length.get(lane.road, 0.0), lane.length)
    out = set()
    for start in graph:
        best = {start: length[start]}
        heap = [(length[start], start)]
        while heap:
            cost, r = heapq.heappop(heap)
            if cost > max_length:
                break
            if cost > best.get(r, math.inf):
                continue
            if r != start and cost >= min_length and r in (through if start in through else exits):
                out.add(start)
                break
            for nxt in graph.get(r, ()):
                c = cost + length[nxt]
                if c < best.get(nxt, math.inf) and nxt != start:
                    best[nxt] = c
                    heapq.heappush(heap, (c, nxt))
    return out


def navigation_spawns(
    road: RoadMap,
    spawns: list[tuple[str, float]],
    min_route: float,
    max_route: float,
    where: str,
) -> list[tuple[str, float]]:
    """The spawn points from whose road a navigation route of ``min_route``-``max_route`` [m]
    exists (:func:`routable_roads`); SpawnError naming the range where none does."""
    ok = routable_roads(road, min_route, max_route)
    kept = [(lane, s) for lane, s in spawns if road.lane(lane).road in ok]
    if not kept:
        starts = sorted({road.lane(lane).road for lane, _ in spawns})
        raise SpawnError(
            f"{where}: no start road has a route of {min_route:.0f}-{max_route:.0f} m to "
            f"another road (navigation's routes count the start and target roads whole; "
            f"{len(starts)} start roads tried)"
        )
    return kept


def task_spawns(
    road: RoadMap, config: TaskConfig, where: str, derive: bool = True
) -> list[tuple[str, float]]:
    """The spawn points a task's env starts on: :func:`resolve_spawns`, and for a navigation
    task those with a route of its length (:func:`navigation_spawns`)."""
    spawns = resolve_spawns(road, config.spawn, where, derive)
    nav = config.navigation
    if nav is not None:
        spawns = navigation_spawns(road, spawns, nav.min_route_length, nav.max_route_length, where)
    return spawns


def _rank(road: RoadMap, lane_id: str) -> tuple[int, str]:
    # middle lanes first (index 1), then by id, for a deterministic choice among equals
    return (abs(road.lane(lane_id).index - 1), lane_id)


def derive_lane(road: RoadMap, config: SpawnConfig, where: str) -> str:
    """A lane of ``road`` that serves ``config``: the longest lane-following road (``road``
    mode) or the longest straight (``road_start``)."""
    lanes = _normal_lanes(road)
    if not lanes:
        raise SpawnError(f"{where}: the network has no lanes to start on")
    measure = straight_length if config.mode == "road_start" else road_loop_length
    lengths = {k: measure(road, k) for k in lanes}
    longest = max(round(v, 1) for v in lengths.values())
    best = min((k for k in lanes if round(lengths[k], 1) == longest), key=lambda k: _rank(road, k))
    if lengths[best] < config.min_length:
        kind = "straight road" if config.mode == "road_start" else "road"
        raise SpawnError(
            f"{where}: no {kind} long enough for this task: the longest is "
            f"{lengths[best]:.0f} m (from lane {best!r}), the task needs {config.min_length:.0f} m"
        )
    return best


def resolve_spawns(
    road: RoadMap, config: SpawnConfig, where: str, derive: bool = True
) -> list[tuple[str, float]]:
    """The spawn points of ``config`` on ``road`` (``where`` names the network in errors).

    Without ``config.lane`` a lane is derived from the network. A ``config.lane`` the network
    does not have is derived too when ``derive`` (another network replaces the scenario's);
    otherwise it is refused with the nearest lane ids (a misspelled lane must not move the
    spawn to another road).
    """
    if config.mode == "anywhere":
        least = max(config.min_length, config.offset + 10.0)
        through = through_roads(road)
        long_lanes = [k for k in _normal_lanes(road) if road.lane(k).length >= least]
        lanes = [k for k in long_lanes if road.lane(k).road in through]
        if not lanes:  # no loop of roads: start where roads enter the map
            entries, _ = entry_exit_roads(road)
            lanes = [k for k in long_lanes if road.lane(k).road in entries]
        if not lanes:
            raise SpawnError(
                f"{where}: no lane is at least {least:.0f} m long to start on, on a road a car "
                "can drive on from and come back to, or on a road that enters the map (not a "
                "footway, cycleway or rail)"
            )
        return [(k, config.offset) for k in lanes]
    lane = config.lane
    if lane is not None and lane not in road.lanes and not derive:
        known = [k for k, v in road.lanes.items() if not v.internal]
        raise SpawnError(str(UnknownIdError("spawn lane", lane, known, where)))
    if lane is None or lane not in road.lanes:
        lane = derive_lane(road, config, where)
    if config.mode == "road_start":
        length = straight_length(road, lane)
        if length < config.min_length:
            raise SpawnError(
                f"{where}: the road from lane {lane!r} is straight for {length:.0f} m only, the "
                f"task needs {config.min_length:.0f} m"
            )
        return [(lane, config.offset)]
    return spawn_points(road, lane, config.count, config.offset, config.lanes == "all")


def _centres(road: RoadMap, spawns: list[tuple[str, float]]) -> np.ndarray:
    return np.array([road.point_at(lane, s)[:2] for lane, s in spawns], dtype=float)


def _greedy(centres: np.ndarray, order: Iterable[int], n: int, min_gap: float) -> list[int]:
    chosen: list[int] = []
    for i in order:
        if all(math.dist(centres[i], centres[j]) >= min_gap for j in chosen):
            chosen.append(int(i))
            if len(chosen) == n:
                break
    return chosen


def spawn_capacity(road: RoadMap, spawns: list[tuple[str, float]], min_gap: float) -> int:
    """How many cars the spawn points hold at least ``min_gap`` [m] apart (body centres), taken
    in order: a lower bound that :func:`choose_spawns` can always reach."""
    return len(_greedy(_centres(road, spawns), range(len(spawns)), len(spawns), min_gap))


def check_capacity(
    road: RoadMap, spawns: list[tuple[str, float]], n: int, min_gap: float, where: str
) -> None:
    """Refuse ``n`` cars where the spawn points cannot hold them ``min_gap`` apart (SpawnError
    naming the network, how many fit and what to change)."""
    fits = spawn_capacity(road, spawns, min_gap)
    if fits < n:
        raise SpawnError(
            f"{where}: {n} cars do not fit: the task's {len(spawns)} spawn points hold "
            f"{fits} cars at least {min_gap:g} m apart; use at most {fits} agents, a smaller "
            "agents.min_gap or more spawn points (spawn.count, spawn.lanes: all)"
        )


def choose_spawns(
    road: RoadMap,
    spawns: list[tuple[str, float]],
    n: int,
    rng: np.random.Generator,
    min_gap: float,
) -> list[int]:
    """``n`` distinct spawn point indices drawn at random, the cars' body centres at least
    ``min_gap`` [m] apart (one car: one uniform draw, as single-agent envs do). Where random
    draws keep failing, the points in order (which :func:`check_capacity` guarantees)."""
    if n == 1:
        return [int(rng.integers(len(spawns)))]
    centres = _centres(road, spawns)
    for _ in range(20):
        chosen = _greedy(centres, rng.permutation(len(spawns)), n, min_gap)
        if len(chosen) == n:
            return chosen
    chosen = _greedy(centres, range(len(spawns)), n, min_gap)
    if len(chosen) < n:
        raise SpawnError(f"{n} cars do not fit {min_gap:g} m apart on the spawn points")
    return chosen
