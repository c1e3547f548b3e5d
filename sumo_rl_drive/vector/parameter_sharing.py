"""Parameter-shared training: a multi-agent env as one SB3 ``VecEnv``.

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
from typing import Any

import numpy as np
from gymnasium import spaces
from stable_baselines3.common.vec_env.base_vec_env import VecEnv

from sumo_rl_drive.multiagent.driving import MultiAgentDrivingEnv


def stack_observations(space: spaces.Space[Any], items: list[Any]) -> Any:
    """One observation per car stacked into a batch (per key for a ``Dict`` space)."""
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
        return stack_observations(self.observation_space, [obs[a] for a in self.cars])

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
            next_obs = stack_observations(self.observation_space, [obs[a] for a in self.cars])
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
