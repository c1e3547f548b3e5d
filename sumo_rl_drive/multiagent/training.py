"""Parameter-shared training with SB3 and evaluation of the multi-agent tasks.

:class:`ParameterSharingVecEnv` makes a multi-agent env an SB3 ``VecEnv`` with one slot per
car, so one policy learns from every car's steps (parameter sharing). SuperSuit's
``pettingzoo_env_to_vec_env_v1`` is not used: it refuses envs whose agents leave, and with
``black_death`` it goes on feeding a car that left zero observations with reward 0 and no
episode end until every car is done, steps SB3 would store and learn from as if they were
real. Here, instead, when any car's episode ends, every car's does: that car ends as the env
says (terminated or truncated), the others are truncated (``TimeLimit.truncated``, their
last observation in ``terminal_observation``, so SB3 bootstraps from it), and a new
multi-agent episode starts. Every transition SB3 sees is one a car really made.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from gymnasium import spaces
from stable_baselines3.common.vec_env.base_vec_env import VecEnv

from sumo_rl_drive.experiments.evaluation import EVAL_SEEDS, EpisodeResult, EvalResult
from sumo_rl_drive.multiagent import SINGLE_AGENT_TASK
from sumo_rl_drive.multiagent.driving import MultiAgentDrivingEnv


def _stack(space: spaces.Space[Any], items: list[Any]) -> Any:
    if isinstance(space, spaces.Dict):
        return {k: np.stack([o[k] for o in items]) for k in space.spaces}
    return np.stack(items)


class ParameterSharingVecEnv(VecEnv):
    """One SB3 ``VecEnv`` slot per car of a multi-agent env (see the module docstring).

    Infos carry SB3 ``Monitor``'s ``episode`` entry (return, length, time) at each car's
    episode end, so a run records every car's episodes.

    Args:
        env: the multi-agent env (its cars must share one observation and action space).
        seed: seed of the first episode (later ones follow from it).
    """

    def __init__(self, env: MultiAgentDrivingEnv, seed: int | None = None) -> None:
        self.env = env
        self.cars = list(env.possible_agents)
        space = env.observation_space(self.cars[0])
        super().__init__(len(self.cars), space, env.action_space(self.cars[0]))
        self._seed = seed
        self._actions: np.ndarray | None = None
        self._returns = np.zeros(self.num_envs)
        self._lengths = np.zeros(self.num_envs, dtype=np.int64)
        self._t0 = time.perf_counter()

    def reset(self) -> Any:
        obs, _ = self.env.reset(seed=self._seed)
        self._seed = None
        self._returns[:] = 0.0
        self._lengths[:] = 0
        return _stack(self.observation_space, [obs[a] for a in self.cars])

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = actions

    def step_wait(self) -> tuple[Any, np.ndarray, np.ndarray, list[dict[str, Any]]]:
        assert self._actions is not None, "step_async first"
        acts = {a: self._actions[i] for i, a in enumerate(self.cars)}
        obs, rewards, terms, truncs, infos = self.env.step(acts)
        rew = np.array([rewards[a] for a in self.cars], dtype=np.float32)
        self._returns += rew
        self._lengths += 1
        ended = any(terms[a] or truncs[a] for a in self.cars)
        out_infos: list[dict[str, Any]] = []
        for i, a in enumerate(self.cars):
            info = dict(infos[a])
            if ended:
                info["terminal_observation"] = obs[a]
                info["TimeLimit.truncated"] = bool(truncs[a] or not terms[a])
                info["episode"] = {
                    "r": float(self._returns[i]),
                    "l": int(self._lengths[i]),
                    "t": round(time.perf_counter() - self._t0, 6),
                }
            out_infos.append(info)
        dones = np.full(self.num_envs, ended)
        if ended:
            next_obs = self.reset()
        else:
            next_obs = _stack(self.observation_space, [obs[a] for a in self.cars])
        return next_obs, rew, dones, out_infos

    def close(self) -> None:
        self.env.close()

    def seed(self, seed: int | None = None) -> list[int | None]:
        self._seed = seed
        return [seed] * self.num_envs

    def get_attr(self, attr_name: str, indices: Any = None) -> list[Any]:
        return [getattr(self.env, attr_name)] * len(self._indices(indices))

    def set_attr(self, attr_name: str, value: Any, indices: Any = None) -> None:
        setattr(self.env, attr_name, value)

    def env_method(
        self, method_name: str, *args: Any, indices: Any = None, **kwargs: Any
    ) -> list[Any]:
        return [getattr(self.env, method_name)(*args, **kwargs)] * len(self._indices(indices))

    def env_is_wrapped(self, wrapper_class: type, indices: Any = None) -> list[bool]:
        return [False] * len(self._indices(indices))

    def _indices(self, indices: Any) -> list[int]:
        if indices is None:
            return list(range(self.num_envs))
        return [indices] if isinstance(indices, int) else list(indices)


@dataclass(frozen=True)
class MultiAgentEval:
    """An evaluation over fixed-seed multi-agent episodes: ``result`` counts every car's
    episode (cars × seeds); ``ego_collision_episodes`` is how many of the multi-agent
    episodes saw two of our cars collide."""

    result: EvalResult
    episodes: int
    ego_collision_episodes: int


def run_multiagent_episodes(
    env: MultiAgentDrivingEnv,
    act: Callable[[dict[str, Any]], dict[str, Any]],
    seeds: Sequence[int] = EVAL_SEEDS,
    on_reset: Callable[[], None] | None = None,
) -> MultiAgentEval:
    """One multi-agent episode per seed, ``act(observations) -> actions`` for the live cars;
    each car's own episode (until it leaves or the time limit) is one :class:`EpisodeResult`."""
    results, ego = [], 0
    for seed in seeds:
        obs, _ = env.reset(seed=int(seed))
        if on_reset is not None:
            on_reset()
        returns = dict.fromkeys(env.possible_agents, 0.0)
        lengths = dict.fromkeys(env.possible_agents, 0)
        crashed = False
        while env.agents:
            obs, rewards, terms, truncs, infos = env.step(act(obs))
            for a, r in rewards.items():
                returns[a] += float(r)
                lengths[a] += 1
                if terms[a] or truncs[a]:
                    success = bool(infos[a]["is_success"])
                    crashed |= infos[a]["collision"] == "ego"
                    results.append(
                        EpisodeResult(
                            int(seed), returns[a], lengths[a], terms[a], truncs[a], success
                        )
                    )
        ego += crashed
    return MultiAgentEval(EvalResult.from_episodes(results), len(seeds), ego)


def evaluate_multiagent_model(
    model: Any, env: MultiAgentDrivingEnv, seeds: Sequence[int] = EVAL_SEEDS
) -> MultiAgentEval:
    """The shared deterministic policy of an SB3 model driving every car."""
    norm = model.get_vec_normalize_env()
    space = env.observation_space(env.possible_agents[0])

    def act(obs: dict[str, Any]) -> dict[str, Any]:
        live = list(env.agents)
        batch = _stack(space, [obs[a] for a in live])
        if norm is not None:
            batch = norm.normalize_obs(batch)
        actions, _ = model.predict(batch, deterministic=True)
        return {a: actions[i] for i, a in enumerate(live)}

    return run_multiagent_episodes(env, act, seeds)


def evaluate_multiagent_baseline(
    env: MultiAgentDrivingEnv, seeds: Sequence[int] = EVAL_SEEDS
) -> MultiAgentEval:
    """The single-agent task's classical controller driving every car (one per car)."""
    from sumo_rl_drive.baselines import make_baseline

    controllers = {
        a: make_baseline(SINGLE_AGENT_TASK[env.config.name]) for a in env.possible_agents
    }

    def reset() -> None:
        for a, c in controllers.items():
            c.reset(env.cars[a])

    def act(_obs: dict[str, Any]) -> dict[str, Any]:
        return {a: controllers[a].act(env.cars[a]) for a in env.agents}

    return run_multiagent_episodes(env, act, seeds, on_reset=reset)


def train_and_eval_envs(
    spec: Any, action_type: str, seeds: Sequence[int]
) -> tuple[ParameterSharingVecEnv, MultiAgentDrivingEnv, Callable[[Any], EvalResult]]:
    """For a run of a multi-agent task (``spec``: a RunSpec with ``agents``): the training
    VecEnv (one slot per car), the evaluation env (the same task and number of cars) and the
    evaluation of a model on it (every car's episode counts)."""
    from sumo_rl_drive.multiagent import parallel_env

    kwargs = {"n_agents": spec.agents, "action_type": action_type}
    train = ParameterSharingVecEnv(
        parallel_env(spec.task, sim_isolation=spec.sim_isolation, **kwargs), seed=spec.seed
    )
    evaluation = parallel_env(spec.task, **kwargs)
    return train, evaluation, lambda m: evaluate_multiagent_model(m, evaluation, seeds).result


def baseline_of(spec: Any, seeds: Sequence[int]) -> EvalResult:
    """The baseline controllers driving every car of a run's task on its evaluation seeds."""
    from sumo_rl_drive.multiagent import parallel_env

    env = parallel_env(spec.task, n_agents=spec.agents)
    try:
        return evaluate_multiagent_baseline(env, seeds).result
    finally:
        env.close()
