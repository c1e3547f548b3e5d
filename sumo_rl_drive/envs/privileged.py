"""The privileged observation: what a task's top-down image shows, given as numbers.

A flat float32 vector built from the read-only :class:`DrivingState` and the road map (as the
pixel observation's renderer draws from them), never from the env. It serves three uses: RL
at vector cost on a pixel task (``observation="privileged"``), the regression target when
pretraining an image encoder, and the observation of a teacher policy for pixel students
(``env.unwrapped.privileged_observation()`` reads it in either observation mode).

The vector is a concatenation of feature groups (:data:`GROUPS`); which groups a task gets
follows from its configuration (:func:`privileged_groups`):

* ``proprioception`` (every task): steer, throttle, velocity, lateral acceleration;
* ``target`` (a target velocity: cruise, combined and navigation tasks);
* ``lane`` (every task): offset and heading error to the lane centre, curvature, the lane
  centre :data:`AHEAD` metres ahead in the ego frame (along the route on navigation tasks),
  the lanes to the left and right;
* ``front`` (a front vehicle, traffic or obstacles): distance to what is ahead in the lane
  and the relative velocity;
* ``obstacle`` (obstacles): the nearest obstacle: its distance along the road, its lane
  relative to the ego's, its place in the ego frame;
* ``neighbours`` (a front vehicle or traffic): the :data:`K` nearest vehicles in the ego
  frame, nearest first, zeros and presence 0 where fewer;
* ``junction`` (navigation): instruction, distance to the target, distance to the junction;
* ``right_of_way`` (navigation among traffic).

Every feature is named in :data:`PRIVILEGED_FEATURES` with its bounds and unit; values are
clipped to the bounds, and a value that is undefined (NaN) becomes 0. The vector describes
one step: velocities are in it, so a task that stacks frames (AdaptiveCombinedControlPixels,
AdaptiveNavigation) gets it unstacked.

Ego frame: origin at the ego's body centre, x forward along its axis, y to the left [m];
angles counter-clockwise, relative to the ego's axis, wrapped to [-pi, pi) [rad].
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from gymnasium import spaces

from sumo_rl_drive.envs.config import TaskConfig
from sumo_rl_drive.envs.observations import FEATURES
from sumo_rl_drive.envs.state import NO_FRONT_DISTANCE, DrivingState
from sumo_rl_drive.road.base import Lane, RoadMap

AHEAD = (5.0, 10.0, 20.0, 30.0)  # distances of the lane-centre points ahead [m]
K = 4  # neighbours in the vector
NEIGHBOUR_RANGE = 100.0  # ego-frame coordinates of a neighbour clipped to +- this [m]
NO_OBSTACLE_X = 100.0  # obstacle_x when there is none [m]
MAX_LANES = 8  # bound of lanes_left / lanes_right
_PI = math.pi


@dataclass(frozen=True)
class PrivilegedFeature:
    """One entry of the privileged vector: bounds, unit and meaning."""

    low: float
    high: float
    unit: str
    doc: str


def _f(low: float, high: float, unit: str, doc: str) -> PrivilegedFeature:
    return PrivilegedFeature(low, high, unit, doc)


def _ahead_features() -> dict[str, PrivilegedFeature]:
    out: dict[str, PrivilegedFeature] = {}
    for d in AHEAD:
        n = int(d)
        out[f"ahead_{n}_y"] = _f(
            -(d + 5.0), d + 5.0, "m",
            f"ego-frame lateral position of the lane-centre point {n} m ahead (left +)",
        )  # fmt: skip
        out[f"ahead_{n}_yaw"] = _f(
            -_PI, _PI, "rad", f"lane direction {n} m ahead relative to the ego's axis (left +)"
        )
    return out


def _neighbour_features() -> dict[str, PrivilegedFeature]:
    r = NEIGHBOUR_RANGE
    out: dict[str, PrivilegedFeature] = {}
    for i in range(K):
        out |= {
            f"n{i}_present": _f(0.0, 1.0, "flag", f"1 when there is a vehicle number {i}"),
            f"n{i}_x": _f(-r, r, "m", "ego-frame x of its body centre (forward +)"),
            f"n{i}_y": _f(-r, r, "m", "ego-frame y of its body centre (left +)"),
            f"n{i}_yaw": _f(-_PI, _PI, "rad", "its heading relative to the ego's axis"),
            f"n{i}_length": _f(0.0, 30.0, "m", "its length"),
            f"n{i}_width": _f(0.0, 5.0, "m", "its width"),
            f"n{i}_speed": _f(0.0, 200.0, "km/h", "its speed"),
        }  # fmt: skip
    return out


PRIVILEGED_FEATURES: dict[str, PrivilegedFeature] = {
    # proprioception
    "steer": _f(-1.0, 1.0, "-", "steering control (+ right)"),
    "throttle": _f(-1.0, 1.0, "-", "unified throttle (< 0 brakes)"),
    "velocity": _f(0.0, 200.0, "km/h", "speedometer"),
    "lateral_acceleration": _f(-50.0, 50.0, "m/s^2", "body-frame lateral acceleration (left +)"),
    "target_velocity": _f(0.0, 130.0, "km/h", "the task's target velocity"),
    # lane geometry
    "offset": _f(-5.0, 5.0, "m", "lateral offset from the lane centre (left +; 5 off the road)"),
    "heading_error": _f(-_PI, _PI, "rad", "vehicle axis minus lane tangent (left +)"),
    "curvature": _f(-1.0, 1.0, "1/m", "signed road curvature at the ego (bends left +)"),
    **_ahead_features(),
    "lanes_left": _f(0.0, MAX_LANES, "lanes", "lanes of the same direction to the left"),
    "lanes_right": _f(0.0, MAX_LANES, "lanes", "lanes to the right (= the lane index)"),
    # what is ahead
    "front_distance": _f(0.0, NO_FRONT_DISTANCE, "m", "gap to the vehicle ahead (100: none)"),
    "relative_velocity": _f(-200.0, 200.0, "km/h", "its velocity minus the ego's (0: none)"),
    "obstacle_present": _f(0.0, 1.0, "flag", "1 when an obstacle is placed"),
    "obstacle_distance": _f(
        -20.0, NO_OBSTACLE_X, "m", "along the road, ego centre to the nearest obstacle's centre"
    ),
    "obstacle_lane": _f(-4.0, 4.0, "lanes", "its lane index minus the ego's (left +)"),
    "obstacle_x": _f(-20.0, NO_OBSTACLE_X, "m", "ego-frame x of its centre"),
    "obstacle_y": _f(-50.0, 50.0, "m", "ego-frame y of its centre (left +)"),
    **_neighbour_features(),
    # navigation
    "instruction": _f(0.0, 5.0, "code", "navigation instruction (as the pixel vector)"),
    "distance_to_target": _f(0.0, 20.0, "waypoints", "along the route, 2 m waypoints"),
    "junction_distance": _f(0.0, 100.0, "m", "along the lane to its end (0 in a junction)"),
    "right_of_way": _f(-1.0, 1.0, "-", "1 has it, 0 must yield, -1 no junction within 50 m"),
}  # fmt: skip


# ---------------------------------------------------------------------- lane geometry
def _wrap(a: float) -> float:
    return (a + _PI) % (2.0 * _PI) - _PI


def _leads_to(road: RoadMap, lane_id: str, edge: str) -> bool:
    """Whether ``lane_id`` (a junction lane) leads through its junction onto road ``edge``."""
    lane = road.lanes[lane_id]
    for _ in range(8):
        if not lane.internal:
            return lane.road == edge
        nxt = lane.next_straight or (lane.successors[0] if lane.successors else None)
        if nxt is None:
            return False
        lane = road.lanes[nxt]
    return False


def _next_lane(road: RoadMap, lane: Lane, route: tuple[str, ...]) -> str | None:
    """The lane driven onto after ``lane``: along ``route`` where the lane leads on along it,
    else the lane-following successor (None where the road ends)."""
    if route and not lane.internal and lane.road in route:
        i = route.index(lane.road)
        if i + 1 < len(route):
            if lane.next_straight is not None and _leads_to(road, lane.next_straight, route[i + 1]):
                return lane.next_straight
            for succ in lane.successors:
                if _leads_to(road, succ, route[i + 1]):
                    return succ
    if lane.next_straight is None and lane.internal and lane.successors:
        return lane.successors[0]
    return lane.next_straight


def point_along(
    road: RoadMap, lane_id: str, s: float, route: tuple[str, ...] = ()
) -> tuple[float, float]:
    """The lane-centre point (x, y) [m] ``s`` metres along ``lane_id`` (s >= 0), continuing
    along ``route`` (or lane-following without one) past the lane's end; clamped where the
    road ends."""
    lane = road.lanes[lane_id]
    for _ in range(64):
        if s <= lane.length:
            break
        nxt = _next_lane(road, lane, route)
        if nxt is None:
            s = lane.length
            break
        s -= lane.length
        lane = road.lanes[nxt]
    x, y, _ = road.point_at(lane.id, min(s, lane.length))
    return x, y


def lane_points_ahead(
    road: RoadMap, state: DrivingState, distances: tuple[float, ...] = AHEAD
) -> list[tuple[float, float, float]]:
    """For each distance d [m]: the ego-frame (x, y) [m] of the lane-centre point d metres
    ahead of the ego's own lane position (along ``state.route`` on navigation tasks) and the
    lane's direction there relative to the ego's axis [rad]. (0, 0, 0) each without a lane.

    At d = 0 the point is the ego's foot on the lane centre: its y is ``-offset`` (times the
    cosine of the heading error)."""
    if not state.lane or math.isnan(state.lane_s):
        return [(0.0, 0.0, 0.0)] * len(distances)
    ego = state.scene.ego
    c, sn = math.cos(ego.yaw), math.sin(ego.yaw)
    out = []
    for d in distances:
        s = state.lane_s + d
        x, y = point_along(road, state.lane, s, state.route)
        x2, y2 = point_along(road, state.lane, s + 1.0, state.route)
        if x2 == x and y2 == y:  # the road ends: the direction of its last metre
            x0, y0 = point_along(road, state.lane, max(s - 1.0, 0.0), state.route)
            yaw = math.atan2(y - y0, x - x0)
        else:
            yaw = math.atan2(y2 - y, x2 - x)
        dx, dy = x - ego.x, y - ego.y
        out.append((c * dx + sn * dy, -sn * dx + c * dy, _wrap(yaw - ego.yaw)))
    return out


# ---------------------------------------------------------------------- the groups
Reader = Callable[[DrivingState, RoadMap], list[float]]


def _proprioception(s: DrivingState, road: RoadMap) -> list[float]:
    return [s.controls.steer, s.controls.throttle, s.speed_kmh, s.vehicle.accel_lat]


def _target(s: DrivingState, road: RoadMap) -> list[float]:
    return [s.target_speed]


def _lane(s: DrivingState, road: RoadMap) -> list[float]:
    values = [s.offset, s.heading_error, s.curvature]
    for _, y, yaw in lane_points_ahead(road, s):
        values += [y, yaw]
    left = right = 0
    if s.lane:
        lane = road.lanes[s.lane]
        while lane.left is not None and left < MAX_LANES:
            left, lane = left + 1, road.lanes[lane.left]
        lane = road.lanes[s.lane]
        while lane.right is not None and right < MAX_LANES:
            right, lane = right + 1, road.lanes[lane.right]
    return [*values, float(left), float(right)]


def _front(s: DrivingState, road: RoadMap) -> list[float]:
    return [s.front_distance, s.front_speed - s.speed_kmh]


def road_distance(
    road: RoadMap, lane_id: str, s: float, target_lane: str, target_s: float, limit: float = 150.0
) -> float:
    """Signed distance [m] along the road from ``s`` on ``lane_id`` to ``target_s`` on
    ``target_lane`` (a lane of the same road or of one ahead or behind it, lane-following);
    NaN when the target's road is not within ``limit`` metres."""
    target_road = road.lanes[target_lane].road
    lane = road.lanes[lane_id]
    travelled = -s
    while travelled <= limit:
        if lane.road == target_road:
            return travelled + target_s
        if lane.next_straight is None:
            break
        travelled += lane.length
        lane = road.lanes[lane.next_straight]
    back, prev = s, road.lanes[lane_id].prev_straight
    while prev is not None and back <= limit:
        p = road.lanes[prev]
        if p.road == target_road:
            return -(back + p.length - target_s)
        back += p.length
        prev = p.prev_straight
    return math.nan


def _obstacle(s: DrivingState, road: RoadMap) -> list[float]:
    if not s.obstacles:
        return [0.0, NO_OBSTACLE_X, 0.0, NO_OBSTACLE_X, 0.0]
    ego = s.scene.ego
    c, sn = math.cos(ego.yaw), math.sin(ego.yaw)
    ob = min(s.obstacles, key=lambda o: math.hypot(o.x - ego.x, o.y - ego.y))
    dx, dy = ob.x - ego.x, ob.y - ego.y
    x, y = c * dx + sn * dy, -sn * dx + c * dy
    along, lanes = x, 0.0  # without a lane: the ego-frame distance
    if s.lane and not math.isnan(s.lane_s) and ob.lane in road.lanes:
        lanes = float(road.lanes[ob.lane].index - road.lanes[s.lane].index)
        ob_s = road.project(ob.lane, ob.x, ob.y).s
        d = road_distance(road, s.lane, s.lane_s, ob.lane, ob_s)
        along = x if math.isnan(d) else d
    return [1.0, along, lanes, x, y]


def _neighbours(s: DrivingState, road: RoadMap) -> list[float]:
    scene = s.scene
    ego = scene.ego
    values = [0.0] * (7 * K)
    n = len(scene.yaws)
    if n == 0:
        return values
    c, sn = math.cos(ego.yaw), math.sin(ego.yaw)
    dx = scene.centres[:, 0] - ego.x
    dy = scene.centres[:, 1] - ego.y
    xs, ys = c * dx + sn * dy, -sn * dx + c * dy
    order = np.argsort(np.hypot(dx, dy), kind="stable")[:K]
    speeds = scene.speeds if scene.speeds is not None else np.zeros(n)
    for slot, j in enumerate(order.tolist()):
        values[7 * slot : 7 * slot + 7] = [
            1.0, float(xs[j]), float(ys[j]), _wrap(float(scene.yaws[j]) - ego.yaw),
            float(scene.lengths[j]), float(scene.widths[j]), max(float(speeds[j]), 0.0) * 3.6,
        ]  # fmt: skip
    return values


def _junction(s: DrivingState, road: RoadMap) -> list[float]:
    to_junction = 0.0
    if s.lane:
        lane = road.lanes[s.lane]
        if not lane.internal and not math.isnan(s.lane_s):
            to_junction = max(lane.length - s.lane_s, 0.0)
    return [float(s.instruction), FEATURES["distance_to_target"].read(s), to_junction]


def _right_of_way(s: DrivingState, road: RoadMap) -> list[float]:
    return [-1.0 if s.right_of_way is None else float(s.right_of_way)]


@dataclass(frozen=True)
class Group:
    """Features read together: their names (keys of :data:`PRIVILEGED_FEATURES`) and how."""

    names: tuple[str, ...]
    read: Reader


GROUPS: dict[str, Group] = {
    "proprioception": Group(
        ("steer", "throttle", "velocity", "lateral_acceleration"), _proprioception
    ),
    "target": Group(("target_velocity",), _target),
    "lane": Group(
        ("offset", "heading_error", "curvature", *_ahead_features(), "lanes_left", "lanes_right"),
        _lane,
    ),
    "front": Group(("front_distance", "relative_velocity"), _front),
    "obstacle": Group(
        ("obstacle_present", "obstacle_distance", "obstacle_lane", "obstacle_x", "obstacle_y"),
        _obstacle,
    ),
    "neighbours": Group(tuple(_neighbour_features()), _neighbours),
    "junction": Group(("instruction", "distance_to_target", "junction_distance"), _junction),
    "right_of_way": Group(("right_of_way",), _right_of_way),
}


def privileged_groups(config: TaskConfig) -> tuple[str, ...]:
    """The groups of a task's privileged vector, in order, from what the task has."""
    groups = ["proprioception"]
    if config.target_speed is not None or config.navigation is not None:
        groups.append("target")
    groups.append("lane")
    traffic = not config.traffic.empty
    if config.front_vehicle.active or traffic or config.obstacles.active:
        groups.append("front")
    if config.obstacles.active:
        groups.append("obstacle")
    if config.front_vehicle.active or traffic:
        groups.append("neighbours")
    if config.navigation is not None:
        groups.append("junction")
        if traffic:
            groups.append("right_of_way")
    return tuple(groups)


class PrivilegedObservation:
    """The privileged float32 vector of a task (see the module docstring).

    Args:
        groups: keys of :data:`GROUPS`, in order.
        road: the road map the lane geometry is read from.
    """

    def __init__(self, groups: tuple[str, ...], road: RoadMap) -> None:
        unknown = [g for g in groups if g not in GROUPS]
        if unknown:
            raise ValueError(f"unknown privileged groups {unknown}; known: {list(GROUPS)}")
        self.groups = groups
        self.road = road
        self._readers = [GROUPS[g].read for g in groups]
        self.names: tuple[str, ...] = tuple(n for g in groups for n in GROUPS[g].names)
        features = [PRIVILEGED_FEATURES[n] for n in self.names]
        self.low = np.array([f.low for f in features], dtype=np.float32)
        self.high = np.array([f.high for f in features], dtype=np.float32)
        # float32-exact bounds in float64: clipping there and then rounding stays inside
        self._low64 = self.low.astype(np.float64)
        self._high64 = self.high.astype(np.float64)

    @classmethod
    def for_task(cls, config: TaskConfig, road: RoadMap) -> PrivilegedObservation:
        """The privileged observation of the task ``config``."""
        return cls(privileged_groups(config), road)

    def space(self) -> spaces.Box:
        return spaces.Box(self.low, self.high, dtype=np.float32)

    def observe(self, state: DrivingState) -> np.ndarray:
        values: list[float] = []
        for read in self._readers:
            values += read(state, self.road)
        v = np.nan_to_num(np.array(values, dtype=np.float64), nan=0.0)
        return np.clip(v, self._low64, self._high64).astype(np.float32)
