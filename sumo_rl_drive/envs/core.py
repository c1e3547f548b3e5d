"""DrivingEnv: the Gymnasium env every task is built from.

``step`` is a template: apply action → simulate → observe → reward → terminated/truncated →
info. What differs between tasks (which controls the agent has, what it sees, how it is
rewarded, schedules it does not control) lives in small objects chosen by the task config;
what belongs to the one learning car lives in its :class:`~sumo_rl_drive.envs.agent.EgoAgent`
(the multi-agent env drives several of those through the same code).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Literal, cast

import gymnasium as gym
import numpy as np

from sumo_rl_drive.envs.actions import ActionSpec, make_action
from sumo_rl_drive.envs.agent import EGO, EgoAgent
from sumo_rl_drive.envs.config import TaskConfig
from sumo_rl_drive.envs.demand import check_flows
from sumo_rl_drive.envs.errors import ResetNeededError
from sumo_rl_drive.envs.navigator import Navigator
from sumo_rl_drive.envs.observations import (
    VECTORS,
    Observation,
    PixelObservation,
    VectorObservation,
)
from sumo_rl_drive.envs.privileged import PrivilegedObservation
from sumo_rl_drive.envs.rewards import REWARDS
from sumo_rl_drive.envs.solo import SoloEngine
from sumo_rl_drive.envs.spawn import task_spawns
from sumo_rl_drive.envs.state import DrivingState
from sumo_rl_drive.errors import ConfigError
from sumo_rl_drive.road.sumo_map import SumoRoadMap
from sumo_rl_drive.sim import SessionConfig, SumoSession, resolve_network
from sumo_rl_drive.sim.egos import EgoReport
from sumo_rl_drive.sim.errors import RecoveryError
from sumo_rl_drive.sim.protocol import EngineCommands, EpisodeSpec
from sumo_rl_drive.sim.seeding import EpisodeSeeds
from sumo_rl_drive.sim.twins import virtual_report
from sumo_rl_drive.vehicle.ego import EgoVehicle

RESET_OPTIONS = ("spawn",)  # the keys reset(options=...) takes
OBSERVATION_MODES = ("default", "privileged")  # the values of the observation= argument


Isolation = Literal["auto", "process", "inprocess"]


class TaskSim:
    """What an env of a task holds besides its cars: the config, the network and its road
    map, the action spec, the spawn points, the renderer and the SUMO session.

    Shared by :class:`DrivingEnv` (one car) and the multi-agent env (several); it checks the
    constructor arguments both take.
    """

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
            vehicle_class=config.vehicle_class,
            route_files=tuple(Path(f).expanduser() for f in config.traffic.route_files),
        )
        self.road = SumoRoadMap.from_network(self.net_path, config.vehicle_class)
        check_flows(self.road, config.traffic, f"network {self.net_path.name}")
        self.solo = config.solo and not self.road.signals
        """the car has no SUMO twin (``TaskConfig.solo`` on a map without traffic lights: a
        map with lights runs SUMO for them, and the car's twin sees its next signal)"""
        self.action_spec: ActionSpec = make_action(config.controls, action_type)
        if config.observation not in VECTORS:
            raise ValueError(f"unknown observation {config.observation!r}; known: {list(VECTORS)}")
        if config.reward not in REWARDS:
            raise ValueError(f"unknown reward {config.reward!r}; known: {list(REWARDS)}")
        self._renderer: Any = None
        where = f"network {self.net_path.name}"
        self.spawns = task_spawns(self.road, config, where, derive=network is not None)
        self.session: SumoSession | None = None

    def new_agent(
        self, vid: str, streams: str | None = None, observation: Observation | None = None
    ) -> EgoAgent:
        """A car of this task with its own observation and reward objects (``observation``
        replaces the task's own)."""
        if observation is None:
            names = VECTORS[self.config.observation]
            if self.config.pixels:
                observation = PixelObservation(names, self._scene_renderer())
            else:
                observation = VectorObservation(names)
        reward = REWARDS[self.config.reward]
        return EgoAgent(vid, self.config, self.road, self.action_spec, observation, reward, streams)

    def _session(self) -> SumoSession:
        if self.session is None:
            self.session = SumoSession(self._session_config).start()
        return self.session

    def _close_session(self) -> None:
        if self.session is not None:
            self.session.close()
            self.session = None

    def _scene_renderer(self) -> Any:
        if self._renderer is None:
            from sumo_rl_drive.envs.rendering import SceneRenderer

            self._renderer = SceneRenderer(self.road, self.config.view)
        return self._renderer

    def _check_seed(self, seed: object) -> None:
        if seed is not None and (
            isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0
        ):
            raise ConfigError(
                f"{self.config.name}: reset(seed={seed!r}): a seed is an integer >= 0 or None"
            )


class DrivingEnv(TaskSim, gym.Env[Any, Any]):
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
        observation: "default" (the task's own observation) or "privileged" (a flat float32
            vector of what the task's image shows, given as numbers; see
            :mod:`sumo_rl_drive.envs.privileged`). Either way
            :meth:`privileged_observation` returns the privileged vector.

    Raises:
        ConfigError: an ``observation`` that is not one of :data:`OBSERVATION_MODES`.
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
        observation: str = "default",
    ) -> None:
        if not isinstance(observation, str) or observation not in OBSERVATION_MODES:
            raise ConfigError(
                f"{config.name}: observation={observation!r} is not an observation mode; "
                f"known: {', '.join(map(repr, OBSERVATION_MODES))}"
            )
        TaskSim.__init__(
            self, config, action_type, render_mode, network, sim_isolation, sim_timeout
        )
        self.observation_mode = observation
        self._privileged = PrivilegedObservation.for_task(self.config, self.road)
        self.privileged_observation_space = self._privileged.space()
        self.agent = self.new_agent(
            EGO, streams="env", observation=self._privileged if observation != "default" else None
        )
        self._virtual = virtual_report(EGO)  # SUMO's report of an ego without a twin
        self._solo = self.solo  # (computed once, read every step)
        self._solo_engine: SoloEngine | None = None  # for this session (solo tasks)
        self.observation_builder = self.agent.observation_builder
        self.reward_fn = self.agent.reward_fn
        self.observation_space = self.observation_builder.space()
        self.action_space = self.action_spec.space()
        self._no_episode = "reset() was never called"  # why there is no episode (state None)
        self._ended: str | None = None  # "terminated" / "truncated": the episode is over
        self._last_obs: Any = None
        self._restarts_at_reset = 0  # the session's worker restarts when the episode began
        self._has_state = False  # False: no episode to step (state is kept for inspection)

    # ------------------------------------------------------------------ the one car
    @property
    def ego(self) -> EgoVehicle:
        """The learning car's vehicle."""
        return self.agent.ego

    @property
    def navigator(self) -> Navigator | None:
        """The car's navigator (navigation tasks; None before the first reset)."""
        return self.agent.navigator

    @property
    def report(self) -> EgoReport | None:
        """The car's last report from the simulation (its junction view among it)."""
        return self.agent.report

    @property
    def state(self) -> DrivingState | None:
        """The last step's state (None: no episode to step)."""
        return self.agent.state if self._has_state else None

    def road_left(self) -> float:
        """Distance from the ego to the end of the straight road it started on [m]."""
        return self.agent.road_left()

    def privileged_observation(self) -> np.ndarray:
        """The privileged vector (float32, in :attr:`privileged_observation_space`) of the
        current state, whatever the observation mode: what a privileged teacher sees.

        Raises:
            ResetNeededError: no state (never reset, or the last reset failed).
        """
        state = self.agent.state
        if state is None:
            raise ResetNeededError(f"{self.config.name}: no state yet; call reset() first")
        obs: np.ndarray = self._privileged.observe(state)
        return obs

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
        self._has_state, self._ended, self._no_episode = False, None, "the last reset() failed"
        super().reset(seed=seed)
        episode_seed = int(self.np_random.integers(2**31 - 1))
        seeds = EpisodeSeeds(episode_seed)
        session = self._session()
        session.end_episode()
        self._restarts_at_reset = session.restarts
        engine = self._engine(session)
        rng = seeds.rng("env.spawn")
        index = int(rng.integers(len(self.spawns)))
        if options and "spawn" in options:
            index = int(options["spawn"])
        lane, s = self.spawns[index]
        cfg = self.config
        car = self.agent.prepare(lane, s, engine, seeds, twin=not self.solo)
        solo = self._solo_engine
        if solo is not None and solo.begun:  # nothing in SUMO to set up again
            report = self._virtual
        else:
            spec = EpisodeSpec(episode_seed, (car,), cfg.traffic, cfg.neighbour_radius)
            report = engine.begin_episode(spec).egos[EGO]
            if solo is not None:
                solo.begun = True
        state = self.agent.begin(report, engine)
        self._has_state = True
        self._last_obs = self.agent.observation()
        return self._last_obs, self._info(state)

    def step(self, action: Any) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        """One 0.1 s step (see docs/envs.md).

        Raises:
            ResetNeededError: no episode to go on with (never reset, closed, a failed reset,
                or the episode ended); nothing is changed.
            InvalidActionError: an action outside the action space; nothing is changed.
        """
        if not self._has_state:
            raise ResetNeededError(f"{self.config.name}: {self._no_episode}; call reset() first")
        if self._ended is not None:
            raise ResetNeededError(
                f"{self.config.name}: the episode has ended ({self._ended}); call reset() to "
                "start the next one"
            )
        agent = self.agent
        assert self.session is not None
        engine = self._engine(self.session)
        try:
            # 1. apply the action, 2. simulate (no SUMO twin: nothing in SUMO to move or read)
            if self._solo:
                agent.drive(action, self.config.name)
                report = self._virtual
            else:
                move = agent.act(action, self.config.name)
                report = engine.step_egos([move], self.config.neighbour_radius).egos[EGO]
            state = agent.observe(report, engine)  # 3. observe
        except RecoveryError as exc:
            self._no_episode = f"the simulation was lost ({exc})"
            return self._simulation_lost(exc)
        obs = self._last_obs = agent.observation()
        reward = agent.reward()  # 4. reward, 5. end, 6. info
        terminated = agent.terminated
        truncated = agent.steps >= self.config.time_limit and not terminated
        if terminated or truncated:
            self._ended = "terminated" if terminated else "truncated"
        return obs, reward, terminated, truncated, self._info(state)

    def render(self) -> np.ndarray | None:
        state = self.state
        if self.render_mode != "rgb_array" or state is None:
            return None
        frame: np.ndarray = self._scene_renderer().frame(state)
        return frame

    def close(self) -> None:
        """End the simulation; ``step`` then raises ResetNeededError, ``reset`` starts anew."""
        self._has_state, self._no_episode = False, "the env is closed"
        self._close_session()

    def _check_reset_arguments(self, seed: object, options: dict[str, Any] | None) -> None:
        """Refuse a bad ``seed`` or ``options`` before anything changes (ConfigError)."""
        name = self.config.name
        self._check_seed(seed)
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
    def _engine(self, session: SumoSession) -> EngineCommands:
        """The session's engine; for a car without a SUMO twin wrapped in a
        :class:`SoloEngine` (one per session)."""
        if not self._solo:
            return session.engine
        solo = self._solo_engine
        if solo is None or solo.engine is not session.engine:
            solo = self._solo_engine = SoloEngine(session.engine)
        return cast(EngineCommands, solo)

    def _simulation_lost(self, exc: RecoveryError) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        """The simulation worker was lost and its replacement could not replay the episode:
        the episode ends here, truncated, with the last observation, reward 0 and
        ``info["sim_lost"]`` saying why; the next reset starts afresh."""
        state = self.agent.state
        assert state is not None
        info = self._info(state)
        info["sim_lost"] = str(exc)
        self._has_state = False
        return self._last_obs, 0.0, False, True, info

    def _info(self, s: DrivingState) -> dict[str, Any]:
        info = self.agent.info()
        info["sim_restarts"] = (
            self.session.restarts - self._restarts_at_reset if self.session else 0
        )
        return info
