"""A worker of :class:`~sumo_rl_drive.vec_env.BatchedVecEnv`:
``python -m sumo_rl_drive.vec_worker FD``.

It reads its spec (task, ``gym.make`` arguments, its env indices, the shared-memory layout of
the observations) from the socket FD, makes its envs and answers commands for the whole block:
``step`` (with SB3's auto-reset: the final observation in ``info["terminal_observation"]``),
``reset``, ``get_attr``, ``set_attr``, ``env_method``, ``is_wrapped`` and ``close``.
Observations go to shared memory, everything else back over the socket.
"""

from __future__ import annotations

import pickle
import sys
import traceback
from multiprocessing import resource_tracker, shared_memory
from multiprocessing.connection import Connection
from typing import Any

import numpy as np


class _Block:
    def __init__(self, spec: dict[str, Any]) -> None:
        from sumo_rl_drive.vec_env import make_one

        self.indices: list[int] = spec["indices"]
        self.envs = [make_one(spec["task"], spec["kwargs"], spec["monitor"]) for _ in self.indices]
        self.memory = []
        self.buffers: dict[Any, np.ndarray] = {}
        for key, (name, shape, dtype) in spec["layout"].items():
            mem = shared_memory.SharedMemory(name=name)
            # the creating process owns it: this one's resource tracker must not unlink it at
            # exit (Python < 3.13 registers every attached block)
            resource_tracker.unregister(mem._name, "shared_memory")  # type: ignore[attr-defined]
            self.memory.append(mem)
            full = np.ndarray(shape, dtype=np.dtype(dtype), buffer=mem.buf)
            self.buffers[key] = full[self.indices[0] : self.indices[-1] + 1]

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
        self.buffers = {}
        for mem in self.memory:
            mem.close()


def serve(conn: Connection) -> None:
    """Make the block of envs the spec on ``conn`` asks for and answer until ``close``."""
    try:
        block = _Block(conn.recv())
    except BaseException:
        conn.send_bytes(pickle.dumps(("error", traceback.format_exc())))
        return
    conn.send_bytes(pickle.dumps(("ok", None)))
    while True:
        try:
            name, args = conn.recv()
        except (EOFError, KeyboardInterrupt):
            break
        if name == "close":
            block.close()
            conn.send_bytes(pickle.dumps(("ok", None)))
            break
        try:
            answer = ("ok", getattr(block, name)(*args))
        except Exception:
            answer = ("error", traceback.format_exc())
        conn.send_bytes(pickle.dumps(answer))
    conn.close()


if __name__ == "__main__":
    serve(Connection(int(sys.argv[1])))
