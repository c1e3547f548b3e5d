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

    def _follow(self, env: Any, target_kmh: float, obstacle: float | None = None) -> float:
        """Pedal for the target speed behind whatever is ahead in the lane (IDM), and behind a
        standing obstacle ``obstacle`` metres ahead (e.g. a vehicle on the path through a
        junction)."""
        e = _env(env)
        st = e.state
        v = max(e.ego.dynamics.state.speed, 0.0)
        gap = st.front_distance if st.front_distance < NO_FRONT_DISTANCE else None
        lead_speed = st.front_speed / 3.6
        if obstacle is not None and (gap is None or obstacle < gap):
            gap, lead_speed = obstacle, 0.0
        a = self.idm.accel(v, target_kmh / 3.6, gap, lead_speed)
        if target_kmh <= 0.05 and v < 0.3:
            return -1.0
        return pedal_for(a, v, e.ego.params)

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
    VIEW_MARGIN = 5.0  # a teacher limited to a view reacts this far inside its edge [m]

    def __init__(self, trigger: float = TRIGGER) -> None:
        super().__init__()
        self.trigger = float(trigger)
        """change lanes when the obstacle is this close [m]"""

    def limit_to_view(self, ahead: float) -> None:
        """React only to what an image reaching ``ahead`` [m] shows: the trigger moves to
        ``VIEW_MARGIN`` inside the view's edge (a DAgger teacher whose labels a pixel student
        can explain from its image)."""
        self.trigger = min(self.trigger, max(ahead - self.VIEW_MARGIN, 0.0))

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
        obstacle_ahead = st.front_distance < self.trigger and st.scene.obstacle.any()
        if self.target_lane is None and lane is not None and obstacle_ahead:
            info = e.road.lane(lane)
            self.target_lane = info.left or info.right
        return np.array([self._steer(env, self.target_lane, self.CHANGE_ERROR)], np.float32)


class NavigationBaseline(_Base):
    """Route following with lane changes: a path tracker along the lanes of the planned route
    (at each junction the lanes that lead on), at the cruise speed, slowed for curves,
    stopping at the target; IDM behind traffic and behind vehicles standing on its path.

    At junctions it drives by SUMO's right of way (``env.report.junction``, see
    :mod:`sumo_rl_drive.sim.junctions`): without it, it stops at the stop line until no vehicle
    whose link has priority over its own has a claim on the junction, and it does not enter
    while the road beyond has no room for it; once it cannot stop before the line any more
    (over 5 m/s² needed) it goes on.

    At a traffic light (``state.signal``) it stops at a red line as behind a standing vehicle
    there. On yellow it decides once per signal: it stops where it can within 5 m/s², else it
    goes on (it is then less than ``v / 10 s`` from the line: through before a 3 s yellow ends).
    """

    LATERAL = 1.5  # curve speed limit: v^2 |kappa| <= this [m/s^2]
    BRAKE = 1.5  # comfortable deceleration toward the target [m/s^2]
    STOP_BRAKE = 3.0  # deceleration toward a stop line [m/s^2]
    COMMIT_BRAKE = 5.0  # needing more than this to stop at the line, it goes on [m/s^2]
    PATH_AHEAD = 25.0  # vehicles on its path are looked for this far ahead (more when fast) [m]
    PATH_MARGIN = 0.4  # lateral clearance kept to vehicles beside its path [m]
    ROOM = 3.0  # room wanted beyond the junction, besides its length [m]
    TRAFFIC_REFERENCE = 0.8  # among traffic the path carries a point this far ahead [m]
    SIGNAL_RANGE = 80.0  # a traffic light is heeded from this far before its line [m]
    SIGNAL_MARGIN = 1.0  # it stops this far before the stop line, besides IDM's gap [m]

    def reset(self, env: Any) -> None:
        super().reset(env)
        self._plan: Any = None
        self.tracker: PathTracker | None = None
        self._shift = 0.0  # the tracked point ahead of the body centre [m]
        self._through: tuple[str, int] | None = None  # the signal it decided to pass on yellow

    def _signal_stop(self, e: Any, speed: float) -> float | None:
        """Distance [m] from the front bumper to where it stops for a traffic light, or None
        (no light within SIGNAL_RANGE, green or off, or passed on yellow: see the class)."""
        sig = e.state.signal
        if sig is None or sig.distance > self.SIGNAL_RANGE:
            return None
        key = (sig.tls, sig.link)
        colour = sig.colour
        if colour in ("green", "off"):
            self._through = None
            return None
        if self._through == key:
            return None
        if colour == "yellow":
            room = max(sig.distance - self.SIGNAL_MARGIN, 0.05)
            if speed * speed / (2.0 * room) > self.COMMIT_BRAKE:
                self._through = key
                return None
        return max(sig.distance - self.SIGNAL_MARGIN, 0.0)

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
            # the car lanes' indexes (a sidewalk or bus lane may be lane 0 of a real street)
            car = sorted(road.lane(k).index for k in e.navigator.topo.edges[step.edge].lanes)
            last = i + 1 == len(plan.steps)
            allowed = [k for k in step.lanes if k in car] if not last else []
            allowed = sorted(allowed) or car[:1]  # the target: the rightmost car lane
            current = road.lane(arrived).index if arrived else allowed[0]
            idx = min(allowed, key=lambda k: (abs(k - current), k))
            lane = f"{step.edge}_{idx}"
            parts.append(self._edge_path(road, arrived or lane, lane))
            if i + 1 < len(plan.steps):
                inner, arrived = self._junction_lanes(road, lane, plan.steps[i + 1].edge)
                parts.extend(road.lane(k).shape[:, :2] for k in inner)
        # keep the body centre on the path (the env measures the lane offset there), so the
        # rear of the car does not cut the kerb in tight junction turns; among traffic a point
        # TRAFFIC_REFERENCE further ahead, so that in tight turns the front does not sweep
        # into the lane beside (the body centre alone let it, 3 collisions in 50 episodes)
        shift = self._shift = 0.0 if e.config.solo else self.TRAFFIC_REFERENCE
        self.tracker = PathTracker(
            np.concatenate(parts), e.ego.params, reference=e.ego.params.cog_to_body_centre + shift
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

    def _stop_line(self, e: Any, speed: float) -> float | None:
        """Approaching a junction where it must wait: the distance to the stop line [m]."""
        report = getattr(e, "report", None)
        view = report.junction if report is not None else None
        if view is None or view.inside:
            return None
        wait = view.right_of_way is False
        if not wait:
            st = e.state
            passage = e.road.lane(view.link).length if view.link in e.road.lanes else 15.0
            room = st.front_distance - view.distance - passage
            wait = (
                st.front_distance < NO_FRONT_DISTANCE
                and st.front_speed < 5.0
                and room < e.ego.params.length + self.ROOM
            )
        if not wait:
            return None
        if speed * speed / (2.0 * max(view.distance - 0.5, 0.05)) > self.COMMIT_BRAKE:
            return None  # too late to stop before the line
        return float(view.distance)

    def _path_gap(self, e: Any, s: float, speed: float) -> float | None:
        """Distance [m] from the front bumper to the nearest vehicle body on its path ahead
        (the path's width: both half widths and PATH_MARGIN), or None."""
        sc = e.state.scene
        if not len(sc.yaws):
            return None
        assert self.tracker is not None
        ahead = max(self.PATH_AHEAD, 2.5 * speed)
        samples = np.arange(0.0, ahead, 1.0)
        pts = np.array([self.tracker.point(s + d) for d in samples])
        c, sn = np.cos(sc.yaws), np.sin(sc.yaws)
        # each vehicle's axis at its front, centre and rear
        offsets = np.array([-0.5, 0.0, 0.5])[None, :] * sc.lengths[:, None]
        vx = sc.centres[:, 0:1] + offsets * c[:, None]
        vy = sc.centres[:, 1:2] + offsets * sn[:, None]
        d = np.hypot(vx[:, :, None] - pts[None, None, :, 0], vy[:, :, None] - pts[None, None, :, 1])
        reach = (e.ego.params.width + sc.widths) / 2.0 + self.PATH_MARGIN
        hit = (d < reach[:, None, None]).any(axis=1)  # vehicle x sample
        if not hit.any():
            return None
        first = int(np.argmax(hit.any(axis=0)))
        half = e.ego.params.length / 2.0 - self._shift  # the tracked point to the front
        return float(max(samples[first] - half, 0.0))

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
        speed = max(state.speed, 0.0)
        stop_line = self._stop_line(e, speed)
        if stop_line is not None:
            v_target = min(v_target, math.sqrt(2.0 * self.STOP_BRAKE * max(stop_line - 1.0, 0.0)))
        if to_go <= 0.5:
            return np.array([-1.0, self.tracker.steer(state)], np.float32)
        gap = self._path_gap(e, s, speed)
        signal = self._signal_stop(e, speed)
        if signal is not None:
            gap = signal if gap is None else min(gap, signal)
        pedal = self._follow(env, 3.6 * v_target, gap)
        return np.array([pedal, self.tracker.steer(state)], np.float32)
