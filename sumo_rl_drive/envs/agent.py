"""EgoAgent: everything that belongs to one learning car of an episode.

An env holds one agent per learning car (:class:`~sumo_rl_drive.envs.core.DrivingEnv` one,
:class:`~sumo_rl_drive.multiagent.MultiAgentDrivingEnv` several) and drives them all through
one simulation step each env step. An agent owns its vehicle and dynamics, its controls and
the schedules it does not control, its navigator and route, its lane memory, its step count,
and the observation and reward objects bound to it; it builds its :class:`DrivingState` from
the engine's report. Its random streams are named after it (:meth:`EgoAgent.stream_name`).

It also answers what the baselines read of an env (``road``, ``ego``, ``state``,
``navigator``, ``config``, ``unwrapped``), so a baseline drives any one car.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from sumo_rl_drive.envs.actions import ActionSpec
from sumo_rl_drive.envs.config import TaskConfig
from sumo_rl_drive.envs.junction_info import junction_info
from sumo_rl_drive.envs.navigator import Navigator
from sumo_rl_drive.envs.observations import Observation
from sumo_rl_drive.envs.rewards import Reward
from sumo_rl_drive.envs.schedules import TargetSpeedScheduler, ThrottleScheduler
from sumo_rl_drive.envs.spawn import straight_length
from sumo_rl_drive.envs.state import NO_FRONT_DISTANCE, Controls, DrivingState, Scene
from sumo_rl_drive.road.base import LaneChange
from sumo_rl_drive.road.sumo_map import SumoRoadMap
from sumo_rl_drive.sim.egos import EgoMove, EgoReport
from sumo_rl_drive.sim.obstacles import OBSTACLE_TYPE
from sumo_rl_drive.sim.protocol import CarSpec, EngineCommands
from sumo_rl_drive.sim.seeding import EpisodeSeeds
from sumo_rl_drive.vehicle.collision import CollisionKind, check_collision, neighbour_boxes
from sumo_rl_drive.vehicle.ego import EgoVehicle

EGO = "ego"  # the SUMO id of the one car of a single-agent env
OFFSET_TOLERANCE = 0.01  # SUMO stores lane shapes to 1 cm: lane spacings vary by that [m]

_NO_FLAGS = np.zeros(0, dtype=bool)
_NO_FLAGS.flags.writeable = False


class EgoAgent:
    """One learning car: vehicle, controls, schedules, navigation, and its view of a step.

    Per episode: :meth:`prepare` (place the car, plan its route, draw its schedules; returns
    its :class:`CarSpec`), :meth:`begin` with the first step's report; then per step
    :meth:`act` (the action to the move that puts its SUMO twin there) and :meth:`observe`
    with the step's report, after which :attr:`state`, :meth:`observation` and :meth:`reward`
    describe the step.

    Args:
        vid: the car's SUMO id (and its name in multi-agent envs).
        config: the task.
        road: the network's road map.
        action_spec: how actions become controls.
        observation: the observation object bound to this car.
        reward: the reward function bound to this car.
        streams: prefix of its random streams (``"env"`` for the one car of a DrivingEnv:
            the names every single-agent episode has always used).
    """

    def __init__(
        self,
        vid: str,
        config: TaskConfig,
        road: SumoRoadMap,
        action_spec: ActionSpec,
        observation: Observation,
        reward: Reward,
        streams: str | None = None,
    ) -> None:
        self.vid = vid
        self.config = config
        self.road = road
        self.action_spec = action_spec
        self.observation_builder = observation
        self.reward_fn = reward
        self.streams = streams if streams is not None else f"env.{vid}"
        self.ego = EgoVehicle(vid, road)
        self.navigator: Navigator | None = None
        self.state: DrivingState | None = None
        self.report: EgoReport | None = None  # the last report from the simulation
        self.steps = 0
        self.controls = Controls()
        self._prev_lane: str | None = None
        self._throttle: ThrottleScheduler | None = None
        self._target: TargetSpeedScheduler | None = None
        self._road_end: tuple[float, float, float, float, float] = (0.0, 0.0, 1.0, 0.0, math.inf)

    @property
    def unwrapped(self) -> EgoAgent:
        """The agent itself (baselines call ``env.unwrapped``)."""
        return self

    def stream_name(self, name: str) -> str:
        """The name of this car's random stream ``name`` (e.g. ``"env.car_1.route"``)."""
        return f"{self.streams}.{name}"

    # ------------------------------------------------------------------ episode start
    def prepare(
        self, lane: str, s: float, engine: EngineCommands, seeds: EpisodeSeeds, twin: bool
    ) -> CarSpec:
        """Place the car at ``s`` [m] on ``lane``, plan its route (navigation tasks) and draw
        its schedules; returns what the engine needs to insert it."""
        cfg = self.config
        self.state = None
        self.ego.place(lane, s, cfg.spawn.speed / 3.6)
        self._remember_road_end(lane, s)
        route: tuple[str, ...] = ()
        if cfg.navigation is not None:
            if self.navigator is None:
                self.navigator = Navigator(
                    cfg.navigation, engine.get_topology(), self.road, self.vid
                )
            start_edge = self.road.lane(lane).road
            rng = seeds.rng(self.stream_name("route"))
            route = self.navigator.new_route(engine, start_edge, rng).edges
        front_lane, front_s = self.ego.front_position()
        p = self.ego.params
        self._throttle = (
            ThrottleScheduler(cfg.throttle, seeds.rng(self.stream_name("throttle")))
            if cfg.throttle
            else None
        )
        self._target = (
            TargetSpeedScheduler(cfg.target_speed, seeds.rng(self.stream_name("target")))
            if cfg.target_speed
            else None
        )
        self.steps = 0
        self.controls = Controls()
        return CarSpec(
            self.vid, front_lane, front_s, cfg.spawn.speed / 3.6, self.ego.sumo_move(),
            p.length, p.width, twin=twin, front_vehicle=cfg.front_vehicle,
            obstacles=cfg.obstacles, route=route,
        )  # fmt: skip

    def begin(self, report: EgoReport, engine: EngineCommands) -> DrivingState:
        """The episode's first state, from the report of its first step."""
        self._prev_lane = self.ego.last_lane
        self.state = self._make_state(report, engine, self.controls, self.controls, reset=True)
        return self.state

    def _remember_road_end(self, lane: str, s: float) -> None:
        """Where the straight road from the spawn point ends (for "target 0 near the end")."""
        x, y, _ = self.road.point_at(lane, s)
        x2, y2, _ = self.road.point_at(lane, s + 1.0)
        yaw = math.atan2(y2 - y, x2 - x)
        left = straight_length(self.road, lane) - s
        self._road_end = (x, y, math.cos(yaw), math.sin(yaw), left)

    def road_left(self) -> float:
        """Distance from the car to the end of the straight road it started on [m]."""
        x0, y0, c, s_, left = self._road_end
        box = self.ego.footprint()
        return left - ((box.x - x0) * c + (box.y - y0) * s_)

    # ------------------------------------------------------------------ per step
    def act(self, action: Any, where: str) -> EgoMove:
        """Apply ``action`` (and what the agent does not control), drive the dynamics one
        step and return the move of its SUMO twin; ``where`` names the env in errors.

        Raises:
            InvalidActionError: an action outside the action space; nothing is changed.
        """
        self.drive(action, where)
        return self.ego.sumo_move()

    def drive(self, action: Any, where: str) -> None:
        """:meth:`act` without the twin's move (for a car without a SUMO twin).

        Raises:
            InvalidActionError: an action outside the action space; nothing is changed.
        """
        assert self.state is not None
        prev = self.controls
        controls = self.action_spec.apply(action, prev, where=where)
        if self._throttle is not None:
            controls = Controls(self._throttle(self.state.speed_kmh), controls.steer)
        self._prev_controls, self.controls = prev, controls
        self.ego.drive(controls.throttle, controls.steer)
        self.ego.locate()

    def observe(self, report: EgoReport, engine: EngineCommands) -> DrivingState:
        """The state after the step that ``report`` describes (one more step taken)."""
        self.steps += 1
        self.state = self._make_state(report, engine, self.controls, self._prev_controls)
        return self.state

    def observation(self) -> Any:
        """The observation of the current state."""
        assert self.state is not None
        return self.observation_builder.observe(self.state)

    def reward(self) -> float:
        """The reward of the current state."""
        assert self.state is not None
        return float(self.reward_fn(self.state))

    @property
    def terminated(self) -> bool:
        """The current state ends the car's episode (a collision, off the lane, a red light
        run where the task ends episodes for it, success)."""
        assert self.state is not None
        return self.state.terminal or self.state.success

    def _make_state(
        self,
        report: EgoReport,
        engine: EngineCommands,
        controls: Controls,
        prev: Controls,
        reset: bool = False,
    ) -> DrivingState:
        self.report = report
        ego = self.ego
        vehicle = ego.dynamics.state
        pose = ego.pose
        box = ego.footprint()
        n = report.neighbours
        centres, yaws = neighbour_boxes(n)
        collision = check_collision(
            box, n, self.road, ego.z, report.sumo_collisions, pose, (centres, yaws)
        )
        if pose is not None:
            offset, heading, width, lane = pose.offset, pose.heading_error, pose.width, pose.lane
            curvature = self.road.curvature(pose.lane, pose.s)
            lane_s = pose.s
        else:
            offset, heading, width, lane, curvature = math.inf, 0.0, 0.0, "", 0.0
            lane_s = math.nan
        lane_change = LaneChange.NONE
        if not reset:
            lane_change = self.road.lane_change(self._prev_lane, ego.last_lane)
        self._prev_lane = ego.last_lane
        off_road = pose is None or collision.kind is CollisionKind.OFF_ROAD
        # offsets within OFFSET_TOLERANCE of o_m count as within: on a lane change with o_m at
        # half the lane width (obstacle avoidance) the boundary itself must not end the episode
        too_far = abs(offset) > self.config.max_offset + OFFSET_TOLERANCE
        junction = report.junction
        ran_red = junction is not None and junction.ran_red
        terminal = (
            too_far
            or collision.happened
            or off_road
            or (ran_red and self.config.terminate_on_red_light)
        )
        speed_kmh = max(vehicle.speed, 0.0) * 3.6
        front_distance = NO_FRONT_DISTANCE
        front_speed = speed_kmh  # no vehicle ahead: relative velocity 0
        if report.leader is not None and report.leader[1] < NO_FRONT_DISTANCE:
            front_distance = max(report.leader[1], 0.0)
            front_speed = report.leader_speed * 3.6
        target_speed = math.nan
        if self._target is not None:
            target_speed = self._target(self.road_left())
        instruction, to_target, success, target = 0, math.nan, False, None
        route: tuple[str, ...] = ()
        if self.navigator is not None:
            s_on_lane = pose.s if pose is not None else 0.0
            nav = self.navigator.status(engine, lane, s_on_lane, box.x, box.y, speed_kmh)
            instruction, to_target, success = (
                int(nav.instruction),
                nav.distance_to_target,
                nav.success,
            )
            target_speed = nav.target_speed
            target = self.navigator.target_xy
            success = success and not terminal
            plan = self.navigator.plan
            route = plan.route.edges if plan is not None else ()
        obstacle = (
            np.array([t == OBSTACLE_TYPE for t in n.types], dtype=bool) if n.types else _NO_FLAGS
        )
        scene = Scene(
            box, ego.z, centres, yaws, n.length, n.width, obstacle, target, n.speed,
            report.signals,
        )  # fmt: skip
        return DrivingState(
            vehicle=vehicle,
            controls=controls,
            prev_controls=prev,
            lane=lane,
            offset=offset,
            heading_error=heading,
            curvature=curvature,
            lane_width=width,
            lane_change=lane_change,
            collision=collision,
            off_road=off_road,
            target_speed=target_speed,
            front_distance=front_distance,
            front_speed=front_speed,
            instruction=instruction,
            distance_to_target=to_target,
            success=success,
            step=self.steps,
            max_offset=self.config.max_offset,
            terminal=terminal,
            scene=scene,
            lane_s=lane_s,
            obstacles=report.obstacles,
            route=route,
            right_of_way=junction.right_of_way if junction is not None else None,
            signal=report.signal,
            red_light=ran_red,
        )

    def info(self) -> dict[str, Any]:
        """The step's ``info`` entries of this car (see docs/envs.md)."""
        s = self.state
        assert s is not None
        return {
            "offset": s.offset,
            "heading_error": s.heading_error,
            "speed": s.speed_kmh,
            "target_speed": None if math.isnan(s.target_speed) else s.target_speed,
            "front_distance": s.front_distance,
            "collision": s.collision.kind._value_,  # (.value: a Python-level property)
            "collided_with": s.collision.other,
            "lane_change": s.lane_change._value_,
            "off_road": s.off_road,
            "lane": s.lane,
            "instruction": s.instruction,
            "distance_to_target": (
                None if math.isnan(s.distance_to_target) else s.distance_to_target
            ),
            "is_success": s.success,
            "throttle": s.controls.throttle,
            "steer": s.controls.steer,
            "next_signal": _signal_info(s),
            "red_light": s.red_light,
            **junction_info(self.report, s),
        }


def _signal_info(s: DrivingState) -> dict[str, Any] | None:
    """``info["next_signal"]``: the next traffic light on the route, or None."""
    sig = s.signal
    if sig is None:
        return None
    return {"id": sig.tls, "state": sig.colour, "distance": sig.distance}
