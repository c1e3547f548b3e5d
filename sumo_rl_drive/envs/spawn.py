"""Spawn points spread evenly along a road."""

from __future__ import annotations

from sumo_rl_drive.road.base import RoadMap

MAX_ROAD = 20_000.0  # longest road walked to find a lap [m]


def road_loop_length(road: RoadMap, lane_id: str) -> float:
    """Length [m] of the lane-following path from the start of ``lane_id`` back to it (a lap),
    or to the road's end where it does not return (at most MAX_ROAD)."""
    total = 0.0
    lane = road.lane(lane_id)
    while total < MAX_ROAD:
        total += lane.length
        nxt = lane.next_straight
        if nxt is None or nxt == lane_id:
            return total
        lane = road.lane(nxt)
    return total


def walk(road: RoadMap, lane_id: str, s: float) -> tuple[str, float]:
    """The (lane, position) ``s`` [m] along the lane-following path from ``lane_id``."""
    lane = road.lane(lane_id)
    while s > lane.length and lane.next_straight is not None:
        s -= lane.length
        lane = road.lane(lane.next_straight)
    return lane.id, min(s, lane.length)


def spawn_points(
    road: RoadMap, lane_id: str, count: int, spacing: float | None = None
) -> list[tuple[str, float]]:
    """``count`` (lane, s) points along the road from ``lane_id``, evenly spaced over a lap
    (or ``spacing`` [m] apart), each moved off junction lanes onto the next normal lane."""
    length = road_loop_length(road, lane_id)
    step = spacing if spacing is not None else length / count
    points = []
    for i in range(count):
        lane, s = walk(road, lane_id, 5.0 + i * step)
        while road.lane(lane).internal and road.lane(lane).next_straight is not None:
            lane, s = road.lane(lane).next_straight or lane, 5.0
        points.append((lane, s))
    return points
