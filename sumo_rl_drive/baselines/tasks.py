"""Reference controllers for every task (continuous actions), using privileged state: the
env's road map, its ego and its last :class:`DrivingState`."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from sumo_rl_drive.baselines.speed import IDM, SpeedController, pedal_for
from sumo_rl_drive.baselines.steering import PathTracker, StanleyController
from sumo_rl_drive.envs.state import NO_FRONT_DISTANCE

LATERAL_COMFORT = 2.5  # curve speed limit: v^2 |kappa| <= this [m/s^2]
CURVE_PREVIEW = 40.0  # look this far ahead for the tightest curve [m]


def _env(env: Any) -> Any:
    return env.unwrapped


class _Base:
    def __init__(self) -> None:
        self.steering: StanleyController | None = None
        self.speed: SpeedController | None = None
        self.idm = IDM()

    def reset(self, env: Any) -> None:
        e = _env(env)
        self.steering = StanleyController(e.road, e.ego.params)
        self.speed = SpeedController(e.ego.params)

    def _steer(self, env: Any, lane: str | None = None, max_error: float = 1.0) -> float:
        e = _env(env)
        assert self.steering is not None, "call reset(env) first"
        return self.steering.steer(e.ego.dynamics.state, e.ego.z, lane, max_error)

    def _curve_limit(self, env: Any) -> float:
        """Highest speed [m/s] for the tightest curve within CURVE_PREVIEW ahead."""
        e = _env(env)
        pose = e.ego.pose
        if pose is None:
            return 30.0
        kappa = max(
            abs(e.road.curvature(pose.lane, pose.s + d)) for d in np.linspace(0, CURVE_PREVIEW, 5)
        )
        return math.sqrt(LATERAL_COMFORT / max(kappa, 1e-6))

    def _follow(self, env: Any, target_kmh: float, cone: bool = False) -> float:
        """Pedal for the target speed behind whatever is ahead in the lane (IDM); with
        ``cone``, also behind any vehicle in a corridor straight ahead (junction traffic)."""
        e = _env(env)
        st = e.state
        v = max(e.ego.dynamics.state.speed, 0.0)
        gap = st.front_distance if st.front_distance < NO_FRONT_DISTANCE else None
        lead_speed = st.front_speed / 3.6
        if cone:
            ahead = self._corridor_gap(e)
            if ahead is not None and (gap is None or ahead < gap):
                gap, lead_speed = ahead, 0.0
        a = self.idm.accel(v, target_kmh / 3.6, gap, lead_speed)
        if target_kmh <= 0.05 and v < 0.3:
            return -1.0
        return pedal_for(a, v, e.ego.params)

    @staticmethod
    def _corridor_gap(e: Any, length: float = 25.0, half_width: float = 2.2) -> float | None:
        """Distance [m] to the nearest vehicle body in a corridor ahead of the ego (its own
        frame), or None."""
        sc = e.state.scene
        if not len(sc.yaws):
            return None
        box = sc.ego
        c, s = math.cos(box.yaw), math.sin(box.yaw)
        dx = sc.centres[:, 0] - box.x
        dy = sc.centres[:, 1] - box.y
        fwd = c * dx + s * dy
        lat = -s * dx + c * dy
        inside = (fwd > 0) & (fwd < length) & (np.abs(lat) < half_width + sc.widths / 2)
        if not inside.any():
            return None
        gaps = fwd[inside] - sc.lengths[inside] / 2 - box.length / 2
        return float(max(gaps.min(), 0.0))

    def _track(self, env: Any, target_kmh: float) -> float:
        e = _env(env)
        assert self.speed is not None, "call reset(env) first"
        return self.speed.pedal(max(e.ego.dynamics.state.speed, 0.0), target_kmh / 3.6)


class CruiseControlBaseline(_Base):
    """Proportional speed tracking with resistance feed-forward."""

    def act(self, env: Any) -> np.ndarray:
        return np.array([self._track(env, _env(env).state.target_speed)], np.float32)


class AdaptiveCruiseControlBaseline(_Base):
    """IDM distance keeping toward the target speed."""

    def act(self, env: Any) -> np.ndarray:
        return np.array([self._follow(env, _env(env).state.target_speed)], np.float32)


class LaneKeepingBaseline(_Base):
    """Stanley steering (the throttle is not the agent's)."""

    def act(self, env: Any) -> np.ndarray:
        return np.array([self._steer(env)], np.float32)


class CombinedControlBaseline(_Base):
    """Stanley steering and speed tracking, slowed for curves ahead."""

    def act(self, env: Any) -> np.ndarray:
        target = min(_env(env).state.target_speed, 3.6 * self._curve_limit(env))
        return np.array([self._track(env, target), self._steer(env)], np.float32)


class AdaptiveCombinedControlBaseline(_Base):
    """Stanley steering and IDM distance keeping, slowed for curves ahead."""

    def act(self, env: Any) -> np.ndarray:
        target = min(_env(env).state.target_speed, 3.6 * self._curve_limit(env))
        return np.array([self._follow(env, target), self._steer(env)], np.float32)


class ObstacleAvoidanceBaseline(_Base):
    """Lane keeping; when an obstacle is ahead in the lane, change to the left lane (or the
    right one where there is none) and stay there."""

    TRIGGER = 80.0  # change lanes when the obstacle is this close [m]
    CHANGE_ERROR = 0.35  # lateral error tracked during a change: a gentle manoeuvre [m]

    def reset(self, env: Any) -> None:
        super().reset(env)
        self.target_lane: str | None = None

    def act(self, env: Any) -> np.ndarray:
        e = _env(env)
        st = e.state
        lane = e.ego.last_lane
        if self.target_lane is not None and lane is not None:
            info = e.road.lane(lane)
            target_road = e.road.lane(self.target_lane).road
            if info.road != target_road:
                # the target lane's road ended: carry the target onto the new road
                self.target_lane = f"{info.road}_{e.road.lane(self.target_lane).index}"
                if self.target_lane not in e.road.lanes:
                    self.target_lane = None
            elif lane == self.target_lane and abs(st.offset) < 0.3:
                self.target_lane = None  # arrived
        obstacle_ahead = st.front_distance < self.TRIGGER and st.scene.obstacle.any()
        if self.target_lane is None and lane is not None and obstacle_ahead:
            info = e.road.lane(lane)
            self.target_lane = info.left or info.right
        return np.array([self._steer(env, self.target_lane, self.CHANGE_ERROR)], np.float32)


class NavigationBaseline(_Base):
    """Route following with lane changes: a path tracker along the lanes of the planned route
    (at each junction the lanes that lead on), at the cruise speed, slowed for curves,
    stopping at the target; IDM behind traffic."""

    LATERAL = 1.5  # curve speed limit: v^2 |kappa| <= this [m/s^2]
    BRAKE = 1.5  # comfortable deceleration toward the target [m/s^2]
    DEADLOCK_STEPS = 30  # standing this long behind junction traffic breaks the wait [steps]
    GO_STEPS = 20  # then the corridor check is off this long [steps]

    def reset(self, env: Any) -> None:
        super().reset(env)
        self._plan: Any = None
        self.tracker: PathTracker | None = None
        self._waiting = 0
        self._go = 0

    def _build(self, env: Any) -> None:
        """One path along the route: per edge the lane that leads on (changing lanes smoothly
        along the edge where the junction delivered the car to another lane), joined by the
        junction lanes."""
        e = _env(env)
        plan = e.navigator.plan
        road = e.road
        self._plan = plan
        parts: list[np.ndarray] = []
        start = e.ego.last_lane
        arrived = start if start and road.lane(start).road == plan.steps[0].edge else None
        for i, step in enumerate(plan.steps):
            n = len(e.navigator.topo.edges[step.edge].lanes)
            allowed = sorted(step.lanes) if i + 1 < len(plan.steps) else [0]
            current = road.lane(arrived).index if arrived else allowed[0]
            idx = min(min(allowed, key=lambda k: (abs(k - current), k)), n - 1)
            lane = f"{step.edge}_{idx}"
            parts.append(self._edge_path(road, arrived or lane, lane))
            if i + 1 < len(plan.steps):
                inner, arrived = self._junction_lanes(road, lane, plan.steps[i + 1].edge)
                parts.extend(road.lane(k).shape[:, :2] for k in inner)
        # keep the body centre on the path (the env measures the lane offset there), so the
        # rear of the car does not cut the kerb in tight junction turns
        self.tracker = PathTracker(
            np.concatenate(parts), e.ego.params, reference=e.ego.params.cog_to_body_centre
        )

    @staticmethod
    def _edge_path(road: Any, from_lane: str, to_lane: str) -> np.ndarray:
        """Points along an edge from ``from_lane`` over to ``to_lane`` (smoothstep between 20 %
        and 70 % of the length), or along one lane."""
        if from_lane == to_lane:
            return np.asarray(road.lane(to_lane).shape[:, :2])
        length = min(road.lane(from_lane).length, road.lane(to_lane).length)
        s = np.linspace(0.0, length, max(3, int(length / 1.0) + 1))
        a = np.array([road.point_at(from_lane, float(v))[:2] for v in s])
        b = np.array([road.point_at(to_lane, float(v))[:2] for v in s])
        u = np.clip((s / length - 0.2) / 0.5, 0.0, 1.0)
        w = (3 * u * u - 2 * u * u * u)[:, None]
        return np.asarray((1 - w) * a + w * b)

    @staticmethod
    def _junction_lanes(road: Any, lane: str, next_edge: str) -> tuple[list[str], str | None]:
        """The internal lanes from ``lane`` onto ``next_edge`` and the lane they arrive on
        (breadth-first)."""
        frontier: list[tuple[str, list[str]]] = [(lane, [])]
        seen = {lane}
        while frontier:
            cur, path = frontier.pop(0)
            for succ in road.lane(cur).successors:
                info = road.lane(succ)
                if info.internal and succ not in seen:
                    seen.add(succ)
                    frontier.append((succ, [*path, succ]))
                elif not info.internal and info.road == next_edge:
                    return path, succ
        return [], None

    @staticmethod
    def _junction_busy(
        e: Any, approach: float = 15.0, inside: float = 12.0, coming: float = 40.0
    ) -> float | None:
        """When approaching a junction that another vehicle is in, or is heading for from
        within ``coming`` metres: the distance to the end of the lane [m] (where to wait);
        else None. (No priority rules: the ego gives way to everyone.)"""
        pose = e.ego.pose
        if pose is None or e.road.lane(pose.lane).internal:
            return None
        info = e.road.lane(pose.lane)
        left = info.length - pose.s
        if left > approach or info.next_straight is None:
            return None
        sc = e.state.scene
        if not len(sc.yaws):
            return None
        jx, jy = info.shape[-1, 0], info.shape[-1, 1]
        box = sc.ego
        c, s = math.cos(box.yaw), math.sin(box.yaw)
        rel_x = sc.centres[:, 0] - box.x
        rel_y = sc.centres[:, 1] - box.y
        behind_in_lane = (c * rel_x + s * rel_y < 0) & (np.abs(-s * rel_x + c * rel_y) < 2.5)
        to_j = np.stack([jx - sc.centres[:, 0], jy - sc.centres[:, 1]], axis=1)
        dist = np.linalg.norm(to_j, axis=1)
        facing = (np.cos(sc.yaws) * to_j[:, 0] + np.sin(sc.yaws) * to_j[:, 1]) > 0.5 * dist
        busy = ((dist < inside) | (facing & (dist < coming))) & ~behind_in_lane
        return left if bool(busy.any()) else None

    def act(self, env: Any) -> np.ndarray:
        e = _env(env)
        if e.navigator.plan is not self._plan:
            self._build(env)
        assert self.tracker is not None
        state = e.ego.dynamics.state
        st = e.state
        s = self.tracker.progress(state)
        kappa = self.tracker.max_curvature(s, 30.0)
        v_target = min(
            e.navigator.config.cruise_speed / 3.6, math.sqrt(self.LATERAL / max(kappa, 1e-6))
        )
        tx, ty = e.navigator.target_xy
        box = e.ego.footprint()
        to_go = max(min(st.distance_to_target, math.hypot(box.x - tx, box.y - ty)) - 1.0, 0.0)
        v_target = min(v_target, math.sqrt(2.0 * self.BRAKE * to_go))
        stop_line = self._junction_busy(e)
        if stop_line is not None and self._go <= 0:
            v_target = min(v_target, math.sqrt(2.0 * 3.0 * max(stop_line - 1.0, 0.0)))
        # a vehicle in the corridor ahead that waits for us (SUMO yields to the ego at
        # junctions) would wait forever: after 3 s at a standstill, go on for 2 s
        self._waiting = self._waiting + 1 if state.speed < 0.1 and to_go > 0.5 else 0
        if self._waiting > self.DEADLOCK_STEPS:
            self._go = self.GO_STEPS
            self._waiting = 0
        cone = self._go <= 0
        self._go -= 1
        pedal = self._follow(env, 3.6 * v_target, cone=cone) if to_go > 0.5 else -1.0
        return np.array([pedal, self.tracker.steer(state)], np.float32)
