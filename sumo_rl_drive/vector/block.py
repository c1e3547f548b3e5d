"""A worker of :class:`~sumo_rl_drive.vector.batched.BatchedVecEnv`:
``python -m sumo_rl_drive.vector.block FD``.

It reads its spec (task, ``gym.make`` arguments, its env indices, the shared-memory layout of
the observations) from the socket FD, makes its envs and answers commands for the whole block:
``step`` (with SB3's auto-reset: the final observation in ``info["terminal_observation"]``),
``reset``, ``get_attr``, ``set_attr``, ``env_method``, ``is_wrapped`` and ``close``.
Observations go to shared memory, everything else back over the socket. The process that made
the vector env steps a block of its own with the same :class:`Block`.

Between two commands the worker polls its socket for a short spin budget before it blocks
(:class:`~sumo_rl_drive.common.waiting.Waiter`; ``spin`` in the spec, 0 when the processes do
not fit the cores).
"""

from __future__ import annotations

import pickle
import sys
import traceback
from multiprocessing import resource_tracker, shared_memory
from multiprocessing.connection import Connection
from typing import Any

import gymnasium as gym
import numpy as np

from sumo_rl_drive.envs import env_id


def make_one(task: str, kwargs: dict[str, Any], monitor: bool) -> gym.Env[Any, Any]:
    """One env of :func:`~sumo_rl_drive.vector.batched.make_vec_env` (``gym.make`` with
    ``kwargs``, in SB3's ``Monitor``)."""
    env = gym.make(env_id(task), **kwargs)
    if monitor:
        from stable_baselines3.common.monitor import Monitor

        env = Monitor(env)
    return env


def is_solo(task: str, kwargs: dict[str, Any] | None = None) -> bool:
    """Whether ``task``'s car has no SUMO twin (the env's ``solo``: ``TaskConfig.solo`` on a
    map without traffic lights; its env calls no SUMO in ``step``); makes the env without
    starting SUMO."""
    env = gym.make(env_id(task), **(kwargs or {}))
    try:
        return bool(getattr(env.unwrapped, "solo", False))
    finally:
        env.close()


class Block:
    """A block of envs stepped together, their observations written into ``buffers``.

    Args:
        spec: ``task``, ``kwargs`` (for ``gym.make``), ``monitor`` and ``indices`` (the envs'
            indices in the vector env, contiguous).
        buffers: per observation key (None for a plain array) the vector env's whole
            observation array; this block writes its rows.
    """

    def __init__(self, spec: dict[str, Any], buffers: dict[Any, np.ndarray]) -> None:
        self.indices: list[int] = spec["indices"]
        self.buffers = {k: b[self.indices[0] : self.indices[-1] + 1] for k, b in buffers.items()}
        self.envs: list[Any] = []
        try:
            for _ in self.indices:
                self.envs.append(make_one(spec["task"], spec["kwargs"], spec["monitor"]))
        except BaseException:
            self.close()
            raise

    def _save(self, k: int, obs: Any) -> None:
        for key, buf in self.buffers.items():
            buf[k] = obs if key is None else obs[key]

    def step(self, actions: np.ndarray) -> tuple[Any, ...]:
        n = len(self.envs)
        rewards = np.zeros(n, dtype=np.float32)
        dones = np.zeros(n, dtype=bool)
        infos: list[dict[str, Any]] = []
        resets: list[dict[str, Any] | None] = []
        for k, env in enumerate(self.envs):
            obs, reward, terminated, truncated, info = env.step(actions[k])
            rewards[k] = reward
            dones[k] = terminated or truncated
            info["TimeLimit.truncated"] = truncated and not terminated
            reset_info = None
            if dones[k]:
                info["terminal_observation"] = obs
                obs, reset_info = env.reset()
            self._save(k, obs)
            infos.append(info)
            resets.append(reset_info)
        return rewards, dones, infos, resets

    def reset(self, seeds: list[int | None], options: list[dict[str, Any]]) -> list[Any]:
        out = []
        for k, env in enumerate(self.envs):
            maybe = {"options": options[k]} if options[k] else {}
            obs, info = env.reset(seed=seeds[k], **maybe)
            self._save(k, obs)
            out.append(info)
        return out

    def gym_reset(self, seed: int | None, options: dict[str, Any] | None) -> Any:
        """The first env's ``reset`` (gymnasium's API, for :class:`~sumo_rl_drive.vector.batched.
        WorkerEnv`); the observation to shared memory, the info back."""
        obs, info = self.envs[0].reset(seed=seed, options=options)
        self._save(0, obs)
        return info

    def gym_step(self, action: Any) -> tuple[Any, bool, bool, dict[str, Any]]:
        """The first env's ``step`` without auto-reset; the observation to shared memory."""
        obs, reward, terminated, truncated, info = self.envs[0].step(action)
        self._save(0, obs)
        return reward, terminated, truncated, info

    def _env(self, i: int) -> Any:
        return self.envs[self.indices.index(i)]

    def get_attr(self, indices: list[int], name: str) -> list[Any]:
        return [self._env(i).get_wrapper_attr(name) for i in indices]

    def set_attr(self, indices: list[int], name: str, value: Any) -> list[None]:
        for i in indices:
            setattr(self._env(i), name, value)
        return [None for _ in indices]

    def env_method(
        self, indices: list[int], name: str, args: tuple[Any, ...], kwargs: dict[str, Any]
    ) -> list[Any]:
        return [self._env(i).get_wrapper_attr(name)(*args, **kwargs) for i in indices]

    def is_wrapped(self, indices: list[int], wrapper: type) -> list[bool]:
        from stable_baselines3.common.env_util import is_wrapped

        return [is_wrapped(self._env(i), wrapper) for i in indices]

    def close(self) -> None:
        for env in self.envs:
            env.close()
        self.envs = []
        self.buffers = {}


def _attach(layout: dict[Any, tuple[str, tuple[int, ...], str]]) -> tuple[list[Any], dict]:
    """The vector env's shared observation arrays, attached in this process."""
    memory, buffers = [], {}
    for key, (name, shape, dtype) in layout.items():
        mem = shared_memory.SharedMemory(name=name)
        # the creating process owns it: this one's resource tracker must not unlink it at
        # exit (Python < 3.13 registers every attached block)
        resource_tracker.unregister(mem._name, "shared_memory")  # type: ignore[attr-defined]
        memory.append(mem)
        buffers[key] = np.ndarray(shape, dtype=np.dtype(dtype), buffer=mem.buf)
    return memory, buffers


STEP = b"s"
"""the step command: the actions are in shared memory (a pickle never is this one byte)"""


class Control:
    """The vector env's shared actions, rewards and dones, this block's rows (a worker's block
    and the one the vector env's own process steps)."""

    def __init__(self, buffers: dict[Any, np.ndarray], indices: list[int]) -> None:
        rows = slice(indices[0], indices[-1] + 1)
        self.actions = buffers["actions"][rows]
        self.rewards = buffers["rewards"][rows]
        self.dones = buffers["dones"][rows]

    def step(self, block: Block, actions: np.ndarray) -> tuple[Any, Any]:
        """Step ``block``; rewards and dones to shared memory, infos and reset infos back."""
        rewards, dones, infos, resets = block.step(actions)
        self.rewards[:] = rewards
        self.dones[:] = dones
        return infos, resets


def serve(conn: Connection) -> None:
    """Make the block of envs the spec on ``conn`` asks for and answer until ``close``."""
    from sumo_rl_drive.common.waiting import Waiter

    memory: list[Any] = []
    try:
        spec = pickle.loads(conn.recv_bytes())
        memory, buffers = _attach(spec["layout"])
        more, control_buffers = _attach(spec["control"])
        memory += more
        control = Control(control_buffers, spec["indices"])
        block = Block(spec, buffers)
    except BaseException as exc:
        conn.send_bytes(_error(exc))
        return
    conn.send_bytes(pickle.dumps(("ok", None)))
    waiter = Waiter(conn, spec.get("spin", 0.0))
    dumps, highest = pickle.dumps, pickle.HIGHEST_PROTOCOL
    while True:
        try:
            waiter.wait()
            raw = conn.recv_bytes()
        except (EOFError, OSError, KeyboardInterrupt):
            break
        if raw == STEP:  # the hot path: no pickled command, no pickled actions
            try:
                conn.send_bytes(dumps(("ok", control.step(block, control.actions.copy())), highest))
            except Exception as exc:
                conn.send_bytes(_error(exc))
            continue
        name, args = pickle.loads(raw)
        if name == "step":  # actions of another dtype or shape than the shared array's
            try:
                conn.send_bytes(dumps(("ok", control.step(block, *args)), highest))
            except Exception as exc:
                conn.send_bytes(_error(exc))
            continue
        if name == "close":
            block.close()
            for mem in memory:
                mem.close()
            conn.send_bytes(pickle.dumps(("ok", None)))
            break
        try:
            conn.send_bytes(dumps(("ok", getattr(block, name)(*args)), highest))
        except Exception as exc:
            conn.send_bytes(_error(exc))
    conn.close()


def _error(exc: BaseException) -> bytes:
    """An error answer: the exception itself when it pickles (the caller re-raises it with
    its type, an InvalidActionError stays one), and the worker's traceback."""
    tb = traceback.format_exc()
    try:
        return pickle.dumps(("error", (exc, tb)), pickle.HIGHEST_PROTOCOL)
    except Exception:
        return pickle.dumps(("error", (None, tb)), pickle.HIGHEST_PROTOCOL)


if __name__ == "__main__":
    serve(Connection(int(sys.argv[1])))
