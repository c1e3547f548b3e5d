"""MultiAgentDrivingEnv: N learning cars of one task in one SUMO simulation (PettingZoo).

Every car is an :class:`~sumo_rl_drive.envs.agent.EgoAgent`, the object a single-agent
:class:`~sumo_rl_drive.envs.core.DrivingEnv` drives its one car with; one ``step`` moves every
live car, takes one SUMO step for all of them (``step_egos``) and builds each car's state,
observation and reward from its own report. A car whose episode ends (a collision, off the
lane, its target reached) leaves the simulation and :attr:`agents`; the others go on; all are
truncated at the task's time limit.
"""

from __future__ import annotations

from collections import deque
from pathlib import Path
from typing import Any

import numpy as np
from gymnasium import spaces
from gymnasium.utils import seeding
from pettingzoo import ParallelEnv

from sumo_rl_drive.envs.agent import EgoAgent
from sumo_rl_drive.envs.config import AgentsConfig, TaskConfig
from sumo_rl_drive.envs.core import Isolation, TaskSim
from sumo_rl_drive.envs.errors import ResetNeededError
from sumo_rl_drive.envs.spawn import check_capacity, choose_spawns
from sumo_rl_drive.errors import ConfigError
from sumo_rl_drive.sim.errors import RecoveryError
from sumo_rl_drive.sim.protocol import EpisodeSpec
from sumo_rl_drive.sim.seeding import EpisodeSeeds
from sumo_rl_drive.wrappers.frame_stack import stacked_box

MAX_AGENTS = 16  # most cars of a task without an ``agents`` section


def agent_names(n: int) -> list[str]:
    """The names (and SUMO ids) of ``n`` cars: ``car_0`` ... ``car_{n-1}``."""
    return [f"car_{i}" for i in range(n)]


class _Stack:
    """The last ``k`` observations of one car, concatenated along their first axis (oldest
    first), as :class:`~sumo_rl_drive.wrappers.FrameStack` stacks a single-agent env's."""

    def __init__(self, space: spaces.Space[Any], k: int) -> None:
        parts = space.spaces if isinstance(space, spaces.Dict) else {"": space}
        boxes: dict[str, spaces.Space[Any]] = {
            key: stacked_box(sub, k, key or "observation") for key, sub in parts.items()
        }
        self.space: spaces.Space[Any] = (
            spaces.Dict(boxes, sort_keys=False) if isinstance(space, spaces.Dict) else boxes[""]
        )
        self.k = k
        self._frames: dict[str, deque[np.ndarray]] = {key: deque(maxlen=k) for key in boxes}

    def push(self, obs: Any, fill: bool = False) -> Any:
        for key, frames in self._frames.items():
            part = np.array(obs[key] if key else obs, copy=True)
            if fill:
                frames.clear()
                frames.extend([part] * self.k)
            else:
                frames.append(part)
        out = {key: np.concatenate(list(f), axis=0) for key, f in self._frames.items()}
        return out.get("", out)


class MultiAgentDrivingEnv(TaskSim, ParallelEnv[str, Any, Any]):
    """A driving task with ``n_agents`` learning cars sharing one simulation.

    Each car has the single-agent task's observation, action and reward spaces (frames
    stacked as the task's scenario says); it sees the others (they are among its neighbours
    and drawn in its image) and SUMO's traffic reacts to all of them. ``info["collision"]``
    is ``"ego"`` when a car hit another learning car.

    Args:
        config: the task (its ``agents`` section: most cars, least spawn gap).
        n_agents: how many cars (1 to the task's ``agents.max_agents``, 16 by default).
        action_type: "continuous" or "discrete", as in the single-agent tasks.
        render_mode: None or "rgb_array" (every car and what they see, from above).
        network: a SUMO network replacing the task's map.
        sim_isolation: "auto", "process" or "inprocess" (see
            :class:`~sumo_rl_drive.envs.core.DrivingEnv`).
        sim_timeout: a worker that does not answer a step within this is replaced [s].

    Raises:
        ConfigError: ``n_agents`` not an integer in range.
        SpawnError: the network's spawn points cannot hold ``n_agents`` cars apart.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10, "name": "sumo_rl_drive"}  # noqa: RUF012

    def __init__(
        self,
        config: TaskConfig,
        n_agents: int = 2,
        action_type: str = "continuous",
        render_mode: str | None = None,
        network: str | Path | None = None,
        sim_isolation: Isolation = "auto",
        sim_timeout: float = 10.0,
    ) -> None:
        TaskSim.__init__(
            self, config, action_type, render_mode, network, sim_isolation, sim_timeout
        )
        settings = self.config.agents or AgentsConfig(max_agents=MAX_AGENTS)
        if (
            isinstance(n_agents, bool)
            or not isinstance(n_agents, int | np.integer)
            or not 1 <= n_agents <= settings.max_agents
        ):
            raise ConfigError(
                f"{self.config.name}: n_agents={n_agents!r}: an integer from 1 to "
                f"{settings.max_agents}"
            )
        self.min_gap = settings.min_gap
        check_capacity(
            self.road, self.spawns, int(n_agents), self.min_gap,
            f"{self.config.name} on network {self.net_path.name}",
        )  # fmt: skip
        self.metadata = {**self.metadata, "name": self.config.name}
        self.possible_agents: list[str] = agent_names(int(n_agents))
        self.agents: list[str] = []
        self.cars: dict[str, EgoAgent] = {a: self.new_agent(a) for a in self.possible_agents}
        k = self.config.frame_stack
        self._stacks: dict[str, _Stack] = {}
        self._observation_spaces: dict[str, spaces.Space[Any]] = {}
        self._action_spaces: dict[str, spaces.Space[Any]] = {}
        for a, car in self.cars.items():
            space = car.observation_builder.space()
            if k > 1:
                self._stacks[a] = _Stack(space, k)
                space = self._stacks[a].space
            self._observation_spaces[a] = space
            self._action_spaces[a] = self.action_spec.space()
        self.steps = 0
        self._np_random: np.random.Generator | None = None
        self._restarts_at_reset = 0
        self._last_obs: dict[str, Any] = {}
        self._scene: Any = None

    # ------------------------------------------------------------------ spaces
    def observation_space(self, agent: str) -> spaces.Space[Any]:
        """The observation space of car ``agent`` (the same object on every call)."""
        return self._observation_spaces[agent]

    def action_space(self, agent: str) -> spaces.Space[Any]:
        """The action space of car ``agent`` (the same object on every call)."""
        return self._action_spaces[agent]

    @property
    def live_cars(self) -> list[EgoAgent]:
        """The cars still in the episode, in :attr:`agents` order."""
        return [self.cars[a] for a in self.agents]

    # ------------------------------------------------------------------ PettingZoo API
    def reset(
        self, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, Any], dict[str, dict[str, Any]]]:
        """Start an episode with every car. ``seed`` seeds everything; ``options={"spawns":
        [i, ...]}`` puts car k on spawn point i_k (distinct indices, one per car) instead of a
        random choice at least ``agents.min_gap`` apart; other option keys are ignored.

        Raises:
            ConfigError: a bad ``seed`` or ``spawns`` (checked first: the env is as it was).
        """
        self._check_seed(seed)
        chosen = self._check_spawns(options)
        self.agents = []
        if seed is not None or self._np_random is None:
            self._np_random, _ = seeding.np_random(seed)
        episode_seed = int(self._np_random.integers(2**31 - 1))
        seeds = EpisodeSeeds(episode_seed)
        session = self._session()
        session.end_episode()
        self._restarts_at_reset = session.restarts
        engine = session.engine
        n = len(self.possible_agents)
        rng = seeds.rng("env.spawn")
        if chosen is None:
            chosen = choose_spawns(self.road, self.spawns, n, rng, self.min_gap)
        cfg = self.config
        twin = n > 1 or not self.solo
        cars = tuple(
            self.cars[a].prepare(*self.spawns[i], engine, seeds, twin)
            for a, i in zip(self.possible_agents, chosen, strict=True)
        )
        step = engine.begin_episode(
            EpisodeSpec(episode_seed, cars, cfg.traffic, cfg.neighbour_radius)
        )
        self.steps = 0
        obs, infos = {}, {}
        for a in self.possible_agents:
            car = self.cars[a]
            car.begin(step.egos[a], engine)
            first = car.observation()
            obs[a] = self._stacks[a].push(first, fill=True) if a in self._stacks else first
            infos[a] = self._info(car)
        self.agents = list(self.possible_agents)
        self._last_obs = obs
        return obs, infos

    def step(
        self, actions: dict[str, Any]
    ) -> tuple[
        dict[str, Any],
        dict[str, float],
        dict[str, bool],
        dict[str, bool],
        dict[str, dict[str, Any]],
    ]:
        """One 0.1 s step of every live car; ``actions`` holds one action per live car.

        Raises:
            ResetNeededError: no live car (never reset, closed, or every car's episode ended).
            InvalidActionError: an action outside its space; ConfigError: an action missing
                for a live car or given for one that is not (nothing is changed either way).
        """
        if not self.agents:
            raise ResetNeededError(
                f"{self.config.name}: no car is in an episode; call reset() first"
            )
        name = self.config.name
        missing = [a for a in self.agents if a not in actions]
        extra = sorted(str(a) for a in actions if a not in self.agents)
        if missing or extra:
            raise ConfigError(
                f"{name}: step() takes one action per live car ({', '.join(self.agents)}); "
                + (f"missing {', '.join(missing)}" if missing else f"not live: {', '.join(extra)}")
            )
        for a in self.agents:  # refuse a bad action before any car moves
            self.action_spec.apply(actions[a], self.cars[a].controls, where=f"{name} {a}")
        moves = [self.cars[a].act(actions[a], f"{name} {a}") for a in self.agents]
        assert self.session is not None
        engine = self.session.engine
        try:
            step = engine.step_egos(moves, self.config.neighbour_radius)
            for a in self.agents:
                self.cars[a].observe(step.egos[a], engine)
        except RecoveryError as exc:
            return self._simulation_lost(exc)
        self.steps += 1
        obs, rewards, terms, truncs, infos = {}, {}, {}, {}, {}
        for a in self.agents:
            car = self.cars[a]
            o = car.observation()
            obs[a] = self._stacks[a].push(o) if a in self._stacks else o
            rewards[a] = car.reward()
            terms[a] = car.terminated
            truncs[a] = self.steps >= self.config.time_limit and not terms[a]
            infos[a] = self._info(car)
        self._last_obs = obs
        done = [a for a in self.agents if terms[a] or truncs[a]]
        if done and len(done) < len(self.agents):
            for a in done:
                engine.remove_ego(a)
        self.agents = [a for a in self.agents if a not in done]
        return obs, rewards, terms, truncs, infos

    def render(self) -> np.ndarray | None:
        """With ``render_mode="rgb_array"``: every live car (the ego colour) and what the cars
        see around them, from above, north up (None otherwise or with no car left)."""
        if self.render_mode != "rgb_array" or not self.agents:
            return None
        if self._scene is None:
            from sumo_rl_drive.multiagent.render import SceneFrame

            self._scene = SceneFrame(self.road)
        frame: np.ndarray = self._scene.frame([c.state for c in self.live_cars])
        return frame

    def close(self) -> None:
        """End the simulation; ``reset`` starts anew."""
        self.agents = []
        self._close_session()

    # ------------------------------------------------------------------ internals
    def _check_spawns(self, options: dict[str, Any] | None) -> list[int] | None:
        name = self.config.name
        if options is None:
            return None
        if not isinstance(options, dict):
            raise ConfigError(f"{name}: reset(options={options!r}) must be a dict or None")
        chosen = options.get("spawns")
        if chosen is None:
            return None
        n, m = len(self.possible_agents), len(self.spawns)
        ok = (
            isinstance(chosen, list | tuple)
            and len(chosen) == n
            and all(
                isinstance(i, int | np.integer) and not isinstance(i, bool) and 0 <= i < m
                for i in chosen
            )
            and len(set(chosen)) == n
        )
        if not ok:
            raise ConfigError(
                f"{name}: options['spawns'] = {chosen!r}: {n} distinct spawn point indices "
                f"(0-{m - 1}), one per car"
            )
        return [int(i) for i in chosen]

    def _info(self, car: EgoAgent) -> dict[str, Any]:
        info = car.info()
        info["sim_restarts"] = (
            self.session.restarts - self._restarts_at_reset if self.session else 0
        )
        return info

    def _simulation_lost(
        self, exc: RecoveryError
    ) -> tuple[
        dict[str, Any],
        dict[str, float],
        dict[str, bool],
        dict[str, bool],
        dict[str, dict[str, Any]],
    ]:
        """The worker was lost and could not be rebuilt: every live car's episode ends here,
        truncated, with its last observation, reward 0 and ``info["sim_lost"]``."""
        live = list(self.agents)
        infos = {}
        for a in live:
            infos[a] = self._info(self.cars[a])
            infos[a]["sim_lost"] = str(exc)
        self.agents = []
        return (
            {a: self._last_obs[a] for a in live},
            dict.fromkeys(live, 0.0),
            dict.fromkeys(live, False),
            dict.fromkeys(live, True),
            infos,
        )
