"""DrivingEnv: the Gymnasium env every task is built from.

``step`` is a template: apply action → simulate → observe → reward → terminated/truncated →
info. What differs between tasks (which controls the agent has, what it sees, how it is
rewarded, schedules it does not control) lives in small objects chosen by the task config.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Literal

import gymnasium as gym
import numpy as np

from sumo_rl_drive.envs.actions import ActionSpec, make_action
from sumo_rl_drive.envs.config import TaskConfig
from sumo_rl_drive.envs.errors import ResetNeededError
from sumo_rl_drive.envs.navigation import Navigator
from sumo_rl_drive.envs.observations import VECTORS, PixelObservation, VectorObservation
from sumo_rl_drive.envs.rewards import REWARDS
from sumo_rl_drive.envs.schedules import TargetSpeedScheduler, ThrottleScheduler
from sumo_rl_drive.envs.spawn import resolve_spawns, straight_length
from sumo_rl_drive.envs.state import NO_FRONT_DISTANCE, Controls, DrivingState, Scene
from sumo_rl_drive.errors import ConfigError
from sumo_rl_drive.road.base import LaneChange
from sumo_rl_drive.road.sumo_map import SumoRoadMap
from sumo_rl_drive.sim import SessionConfig, SumoSession, resolve_network
from sumo_rl_drive.sim.egos import EgoReport
from sumo_rl_drive.sim.errors import RecoveryError
from sumo_rl_drive.sim.obstacles import OBSTACLE_TYPE
from sumo_rl_drive.sim.protocol import CarSpec, EpisodeSpec
from sumo_rl_drive.sim.seeding import EpisodeSeeds
from sumo_rl_drive.vehicle.collision import CollisionKind, check_collision, neighbour_boxes
from sumo_rl_drive.vehicle.ego import EgoVehicle

EGO = "ego"
OFFSET_TOLERANCE = 0.01  # SUMO stores lane shapes to 1 cm: lane spacings vary by that [m]
RESET_OPTIONS = ("spawn",)  # the keys reset(options=...) takes


Isolation = Literal["auto", "process", "inprocess"]

_NO_FLAGS = np.zeros(0, dtype=bool)
_NO_FLAGS.flags.writeable = False


class DrivingEnv(gym.Env[Any, Any]):
    """A driving task on a SUMO network (see the task modules for each task's documentation).

    Args:
        config: the task.
        action_type: "continuous" (Box) or "discrete" (relative control).
        render_mode: None or "rgb_array" (top-down RGB view).
        network: a SUMO network replacing the task's map.
        sim_isolation: where SUMO runs: "auto" (in this process when it is free, else in a
            worker process), "process" (always a worker: a SUMO crash cannot take this
            process down, and a lost worker is replaced without the agent noticing) or
            "inprocess".
        sim_timeout: a worker that does not answer a step within this is replaced [s].
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}  # noqa: RUF012

    def __init__(
        self,
        config: TaskConfig,
        action_type: str = "continuous",
        render_mode: str | None = None,
        network: str | Path | None = None,
        sim_isolation: Isolation = "auto",
        sim_timeout: float = 10.0,
    ) -> None:
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        if network is not None:
            config = config.model_copy(update={"network": str(network)})
        self.config = config
        self.render_mode = render_mode
        self.net_path = resolve_network(config.network)
        if sim_isolation not in ("auto", "process", "inprocess"):
            raise ValueError(
                f"sim_isolation must be 'auto', 'process' or 'inprocess', got {sim_isolation!r}"
            )
        self._session_config = SessionConfig(
            network=self.net_path,
            isolation=sim_isolation,
            worker_timeout=sim_timeout,
        )
        self.road = SumoRoadMap.from_network(self.net_path)
        self.action_spec: ActionSpec = make_action(config.controls, action_type)
        if config.observation not in VECTORS:
            raise ValueError(f"unknown observation {config.observation!r}; known: {list(VECTORS)}")
        if config.reward not in REWARDS:
            raise ValueError(f"unknown reward {config.reward!r}; known: {list(REWARDS)}")
        names = VECTORS[config.observation]
        self._renderer: Any = None
        if config.pixels:
            self.observation_builder: VectorObservation | PixelObservation = PixelObservation(
                names, self._scene_renderer()
            )
        else:
            self.observation_builder = VectorObservation(names)
        self.reward_fn = REWARDS[config.reward]
        self.observation_space = self.observation_builder.space()
        self.action_space = self.action_spec.space()
        self.spawns = resolve_spawns(
            self.road, config.spawn, f"network {self.net_path.name}", derive=network is not None
        )
        self.ego = EgoVehicle(EGO, self.road)
        self.session: SumoSession | None = None
        self.state: DrivingState | None = None
        self._no_episode = "reset() was never called"  # why there is no episode (state None)
        self._ended: str | None = None  # "terminated" / "truncated": the episode is over
        self._last_obs: Any = None
        self._restarts_at_reset = 0  # the session's worker restarts when the episode began
        self.navigator: Navigator | None = None
        self._steps = 0
        self._controls = Controls()
        self._throttle: ThrottleScheduler | None = None
        self._target: TargetSpeedScheduler | None = None
        self._road_end: tuple[float, float, float, float, float] = (0.0, 0.0, 1.0, 0.0, math.inf)

    # ------------------------------------------------------------------ gymnasium API
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Any, dict[str, Any]]:
        """Start an episode. ``seed`` seeds everything (SUMO and every random choice);
        ``options={"spawn": i}`` picks spawn point i instead of a random one.

        Raises:
            ConfigError: a bad ``seed`` or ``options`` (checked first: the env is as it was).
            Any error after that leaves the env needing a reset (``step`` raises
            :class:`ResetNeededError` until a reset succeeds).
        """
        self._check_reset_arguments(seed, options)
        self.state, self._ended, self._no_episode = None, None, "the last reset() failed"
        super().reset(seed=seed)
        episode_seed = int(self.np_random.integers(2**31 - 1))
        seeds = EpisodeSeeds(episode_seed)
        session = self._session()
        session.end_episode()
        self._restarts_at_reset = session.restarts
        engine = session.engine
        rng = seeds.rng("env.spawn")
        index = int(rng.integers(len(self.spawns)))
        if options and "spawn" in options:
            index = int(options["spawn"])
            if not 0 <= index < len(self.spawns):
                raise ValueError(
                    f"{self.config.name}: options['spawn'] = {index} is not a spawn point "
                    f"index (0-{len(self.spawns) - 1})"
                )
        self.state = None  # until the episode has begun
        lane, s = self.spawns[index]
        self.ego.place(lane, s, self.config.spawn.speed / 3.6)
        self._remember_road_end(lane, s)
        cfg = self.config
        route: tuple[str, ...] = ()
        if cfg.navigation is not None:
            if self.navigator is None:
                self.navigator = Navigator(cfg.navigation, engine.get_topology(), self.road)
            start_edge = self.road.lane(lane).road
            route = self.navigator.new_route(engine, start_edge, seeds.rng("env.route")).edges
        front_lane, front_s = self.ego.front_position()
        p = self.ego.params
        car = CarSpec(
            EGO, front_lane, front_s, cfg.spawn.speed / 3.6, self.ego.sumo_move(), p.length,
            p.width, twin=not cfg.solo, front_vehicle=cfg.front_vehicle,
            obstacles=cfg.obstacles, route=route,
        )  # fmt: skip
        step = engine.begin_episode(
            EpisodeSpec(episode_seed, (car,), cfg.traffic, cfg.neighbour_radius)
        )
        self._throttle = (
            ThrottleScheduler(cfg.throttle, seeds.rng("env.throttle")) if cfg.throttle else None
        )
        self._target = (
            TargetSpeedScheduler(cfg.target_speed, seeds.rng("env.target"))
            if cfg.target_speed
            else None
        )
        self._steps = 0
        self._controls = Controls()
        self._prev_lane = self.ego.last_lane
        self.state = self._make_state(step.egos[EGO], self._controls, self._controls, reset=True)
        self._last_obs = self.observation_builder.observe(self.state)
        return self._last_obs, self._info(self.state)

    def _remember_road_end(self, lane: str, s: float) -> None:
        """Where the straight road from the spawn point ends (for "target 0 near the end")."""
        x, y, _ = self.road.point_at(lane, s)
        x2, y2, _ = self.road.point_at(lane, s + 1.0)
        yaw = math.atan2(y2 - y, x2 - x)
        left = straight_length(self.road, lane) - s
        self._road_end = (x, y, math.cos(yaw), math.sin(yaw), left)

    def road_left(self) -> float:
        """Distance from the ego to the end of the straight road it started on [m]."""
        x0, y0, c, s_, left = self._road_end
        box = self.ego.footprint()
        return left - ((box.x - x0) * c + (box.y - y0) * s_)

    def step(self, action: Any) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        """One 0.1 s step (see docs/envs.md).

        Raises:
            ResetNeededError: no episode to go on with (never reset, closed, a failed reset,
                or the episode ended); nothing is changed.
            InvalidActionError: an action outside the action space; nothing is changed.
        """
        if self.state is None:
            raise ResetNeededError(f"{self.config.name}: {self._no_episode}; call reset() first")
        if self._ended is not None:
            raise ResetNeededError(
                f"{self.config.name}: the episode has ended ({self._ended}); call reset() to "
                "start the next one"
            )
        # 1. apply the action (and what the agent does not control)
        prev = self._controls
        controls = self.action_spec.apply(action, prev, where=self.config.name)
        if self._throttle is not None:
            controls = Controls(self._throttle(self.state.speed_kmh), controls.steer)
        self._controls = controls
        # 2. simulate
        self.ego.drive(controls.throttle, controls.steer)
        self.ego.locate()
        assert self.session is not None
        try:
            step = self.session.engine.step_egos(
                [self.ego.sumo_move()], self.config.neighbour_radius
            )
            self._steps += 1
            # 3. observe, 4. reward, 5. end, 6. info
            self.state = self._make_state(step.egos[EGO], controls, prev)
        except RecoveryError as exc:
            self._no_episode = f"the simulation was lost ({exc})"
            return self._simulation_lost(exc)
        obs = self._last_obs = self.observation_builder.observe(self.state)
        reward = float(self.reward_fn(self.state))
        terminated = self.state.terminal or self.state.success
        truncated = self._steps >= self.config.time_limit and not terminated
        if terminated or truncated:
            self._ended = "terminated" if terminated else "truncated"
        return obs, reward, terminated, truncated, self._info(self.state)

    def render(self) -> np.ndarray | None:
        if self.render_mode != "rgb_array" or self.state is None:
            return None
        return self._scene_renderer().frame(self.state)

    def close(self) -> None:
        """End the simulation; ``step`` then raises ResetNeededError, ``reset`` starts anew."""
        self.state, self._no_episode = None, "the env is closed"
        if self.session is not None:
            self.session.close()
            self.session = None

    def _check_reset_arguments(self, seed: object, options: dict[str, Any] | None) -> None:
        """Refuse a bad ``seed`` or ``options`` before anything changes (ConfigError)."""
        name = self.config.name
        if seed is not None and (
            isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0
        ):
            raise ConfigError(f"{name}: reset(seed={seed!r}): a seed is an integer >= 0 or None")
        if options is None:
            return
        if not isinstance(options, dict):
            raise ConfigError(f"{name}: reset(options={options!r}) must be a dict or None")
        unknown = sorted(map(str, set(options) - set(RESET_OPTIONS)))
        if unknown:
            raise ConfigError(
                f"{name}: unknown reset option(s) {', '.join(unknown)}; known: "
                f"{', '.join(RESET_OPTIONS)}"
            )
        spawn = options.get("spawn")
        n = len(self.spawns)
        if spawn is not None and (
            isinstance(spawn, bool) or not isinstance(spawn, int | np.integer) or not 0 <= spawn < n
        ):
            raise ConfigError(
                f"{name}: options['spawn'] = {spawn!r} is not a spawn point index (0-{n - 1})"
            )

    # ------------------------------------------------------------------ internals
    def _session(self) -> SumoSession:
        if self.session is None:
            self.session = SumoSession(self._session_config).start()
        return self.session

    def _simulation_lost(self, exc: RecoveryError) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        """The simulation worker was lost and its replacement could not replay the episode:
        the episode ends here, truncated, with the last observation, reward 0 and
        ``info["sim_lost"]`` saying why; the next reset starts afresh."""
        assert self.state is not None
        info = self._info(self.state)
        info["sim_lost"] = str(exc)
        self.state = None
        return self._last_obs, 0.0, False, True, info

    def _scene_renderer(self) -> Any:
        if self._renderer is None:
            from sumo_rl_drive.envs.rendering import SceneRenderer

            self._renderer = SceneRenderer(self.road, self.config.view)
        return self._renderer

    def _make_state(
        self, report: EgoReport, controls: Controls, prev: Controls, reset: bool = False
    ) -> DrivingState:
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
        else:
            offset, heading, width, lane, curvature = math.inf, 0.0, 0.0, "", 0.0
        lane_change = LaneChange.NONE
        if not reset:
            lane_change = self.road.lane_change(self._prev_lane, ego.last_lane)
        self._prev_lane = ego.last_lane
        off_road = pose is None or collision.kind is CollisionKind.OFF_ROAD
        # offsets within OFFSET_TOLERANCE of o_m count as within: on a lane change with o_m at
        # half the lane width (obstacle avoidance) the boundary itself must not end the episode
        too_far = abs(offset) > self.config.max_offset + OFFSET_TOLERANCE
        terminal = too_far or collision.happened or off_road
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
        if self.navigator is not None:
            assert self.session is not None
            s_on_lane = pose.s if pose is not None else 0.0
            nav = self.navigator.status(
                self.session.engine, lane, s_on_lane, box.x, box.y, speed_kmh
            )
            instruction, to_target, success = (
                int(nav.instruction),
                nav.distance_to_target,
                nav.success,
            )
            target_speed = nav.target_speed
            target = self.navigator.target_xy
            success = success and not terminal
        obstacle = (
            np.array([t == OBSTACLE_TYPE for t in n.types], dtype=bool) if n.types else _NO_FLAGS
        )
        scene = Scene(box, ego.z, centres, yaws, n.length, n.width, obstacle, target)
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
            step=self._steps,
            max_offset=self.config.max_offset,
            terminal=terminal,
            scene=scene,
        )

    def _info(self, s: DrivingState) -> dict[str, Any]:
        return {
            "offset": s.offset,
            "heading_error": s.heading_error,
            "speed": s.speed_kmh,
            "target_speed": None if math.isnan(s.target_speed) else s.target_speed,
            "front_distance": s.front_distance,
            "collision": s.collision.kind.value,
            "collided_with": s.collision.other,
            "lane_change": s.lane_change.value,
            "off_road": s.off_road,
            "lane": s.lane,
            "instruction": s.instruction,
            "distance_to_target": (
                None if math.isnan(s.distance_to_target) else s.distance_to_target
            ),
            "is_success": s.success,
            "throttle": s.controls.throttle,
            "steer": s.controls.steer,
            "sim_restarts": self.session.restarts - self._restarts_at_reset if self.session else 0,
        }
