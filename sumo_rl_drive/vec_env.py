"""A vectorised env for SB3 that scales over cores: :func:`make_vec_env`.

SB3's ``SubprocVecEnv`` sends one message per env per step and pickles every observation; at
50-100 µs per step that costs more than the step. :class:`BatchedVecEnv` instead gives each
worker process a block of envs, steps the whole block per message and has the workers write
observations into shared memory. A task without other road users (``TaskConfig.solo``) calls
no SUMO in ``step``, so several of its envs in one process cost no IPC at all; a task with a
SUMO twin runs one env per worker (its SUMO in that worker's process).

The workers are their own interpreters (``python -m sumo_rl_drive.vec_worker FD``), not
multiprocessing children, so a plain script without a main guard, a notebook or a one-liner can
make one. Results are those of the same envs stepped one by one in a ``DummyVecEnv`` (same
seeds, same auto-reset), tested.
"""

from __future__ import annotations

import os
import pickle
import socket
import subprocess
import sys
from collections.abc import Iterable, Sequence
from multiprocessing import shared_memory
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv
from stable_baselines3.common.vec_env.base_vec_env import VecEnvObs, VecEnvStepReturn
from stable_baselines3.common.vec_env.util import obs_space_info

from sumo_rl_drive.errors import ConfigError, SumoRlDriveError


class VecWorkerError(SumoRlDriveError, RuntimeError):
    """A vector env worker failed (its error and traceback in the message)."""


def env_id(task: str) -> str:
    return task if "/" in task else f"sumo_rl_drive/{task}"


def make_one(task: str, kwargs: dict[str, Any], monitor: bool) -> gym.Env[Any, Any]:
    """One env of :func:`make_vec_env` (``gym.make`` with ``kwargs``, in SB3's ``Monitor``)."""
    import sumo_rl_drive  # noqa: F401  (registers the tasks)

    env = gym.make(env_id(task), **kwargs)
    if monitor:
        from stable_baselines3.common.monitor import Monitor

        env = Monitor(env)
    return env


def _is_solo(task: str, kwargs: dict[str, Any]) -> bool:
    env = gym.make(env_id(task), **kwargs)
    try:
        config = getattr(env.unwrapped, "config", None)
        return bool(config is not None and config.solo)
    finally:
        env.close()


def make_vec_env(
    task: str,
    n_envs: int,
    n_workers: int | None = None,
    monitor: bool = True,
    **env_kwargs: Any,
) -> VecEnv:
    """``n_envs`` envs of ``task`` as one SB3 ``VecEnv``.

    Args:
        task: a task id (``"LaneKeeping-v0"``) or a full gymnasium id.
        n_envs: envs in all.
        n_workers: worker processes; 0 keeps every env in this process (a ``DummyVecEnv``: the
            cheapest for a task without other road users on one core). Default: one per core,
            at most one per env; a task with a SUMO twin gets one worker per env (libsumo runs
            one simulation per process).
        monitor: wrap each env in SB3's ``Monitor`` (episode returns in ``info["episode"]``).
        env_kwargs: passed to ``gym.make`` (``action_type=``, ``sim_isolation=``, ...).
    """
    if n_envs < 1:
        raise ConfigError(f"n_envs must be >= 1, got {n_envs}")
    if n_workers is not None and n_workers < 0:
        raise ConfigError(f"n_workers must be >= 0, got {n_workers}")
    if n_workers == 0 or n_envs == 1:
        fns = [lambda: make_one(task, env_kwargs, monitor) for _ in range(n_envs)]
        return DummyVecEnv(fns)
    if n_workers is None:
        n_workers = n_envs if not _is_solo(task, env_kwargs) else os.cpu_count() or 1
    n_workers = min(n_workers, n_envs)
    return BatchedVecEnv(task, n_envs, n_workers, env_kwargs, monitor)


def _blocks(n_envs: int, n_workers: int) -> list[list[int]]:
    """Env indices per worker: contiguous blocks, sizes differing by at most one."""
    sizes = [n_envs // n_workers + (w < n_envs % n_workers) for w in range(n_workers)]
    out, start = [], 0
    for size in sizes:
        out.append(list(range(start, start + size)))
        start += size
    return out


class _Worker:
    """One worker process and the socket to it."""

    def __init__(self, spec: dict[str, Any]) -> None:
        ours, theirs = socket.socketpair()
        self.conn = Connection(ours.detach())
        fd = theirs.detach()
        env = dict(os.environ)
        root = str(Path(__file__).resolve().parents[1])  # this very package in the worker
        env["PYTHONPATH"] = os.pathsep.join(p for p in (root, env.get("PYTHONPATH", "")) if p)
        try:
            self.process = subprocess.Popen(
                [sys.executable, "-m", "sumo_rl_drive.vec_worker", str(fd)],
                pass_fds=(fd,),
                stdin=subprocess.DEVNULL,
                env=env,
            )
        finally:
            os.close(fd)
        self.conn.send(spec)

    def send(self, name: str, *args: Any) -> None:
        self.conn.send((name, args))

    def receive(self) -> Any:
        try:
            status, payload = pickle.loads(self.conn.recv_bytes())
        except (EOFError, OSError) as exc:
            raise VecWorkerError(f"vector env worker {self.process.pid} died") from exc
        if status != "ok":
            raise VecWorkerError(f"in vector env worker {self.process.pid}:\n{payload}")
        return payload

    def close(self) -> None:
        try:
            self.send("close")
            self.conn.poll(10.0)
        except (EOFError, OSError):
            pass
        try:
            self.process.wait(timeout=10.0)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        self.conn.close()


class BatchedVecEnv(VecEnv):
    """Envs in worker processes, a block per worker, stepped per message, observations in
    shared memory (see the module docstring; made by :func:`make_vec_env`)."""

    def __init__(
        self,
        task: str,
        n_envs: int,
        n_workers: int,
        env_kwargs: dict[str, Any],
        monitor: bool = True,
    ) -> None:
        probe = gym.make(env_id(task), **env_kwargs)
        observation_space, action_space = probe.observation_space, probe.action_space
        render_mode = probe.render_mode
        probe.close()
        self.keys, shapes, dtypes = obs_space_info(observation_space)
        self._memory: dict[Any, shared_memory.SharedMemory] = {}
        self._buffers: dict[Any, np.ndarray] = {}
        layout = {}
        for key in self.keys:
            shape, dtype = (n_envs, *shapes[key]), np.dtype(dtypes[key])
            size = max(int(np.prod(shape)) * dtype.itemsize, 1)
            mem = shared_memory.SharedMemory(create=True, size=size)
            self._memory[key] = mem
            self._buffers[key] = np.ndarray(shape, dtype=dtype, buffer=mem.buf)
            layout[key] = (mem.name, shape, dtype.str)
        self.blocks = _blocks(n_envs, n_workers)
        self.workers: list[_Worker] = []
        try:
            for block in self.blocks:
                spec = {"task": task, "kwargs": env_kwargs, "monitor": monitor}
                self.workers.append(_Worker({**spec, "indices": block, "layout": layout}))
            for w in self.workers:
                w.receive()  # ready
        except BaseException:
            self.close()
            raise
        super().__init__(n_envs, observation_space, action_space)
        self.render_mode = render_mode
        self._actions: np.ndarray | None = None
        self.closed = False

    # ------------------------------------------------------------------ VecEnv API
    def reset(self) -> VecEnvObs:
        for w, block in zip(self.workers, self.blocks, strict=True):
            w.send("reset", [self._seeds[i] for i in block], [self._options[i] for i in block])
        for w, block in zip(self.workers, self.blocks, strict=True):
            for i, info in zip(block, w.receive(), strict=True):
                self.reset_infos[i] = info
        self._reset_seeds()
        self._reset_options()
        return self._observations()

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions)
        for w, block in zip(self.workers, self.blocks, strict=True):
            w.send("step", self._actions[block[0] : block[-1] + 1])

    def step_wait(self) -> VecEnvStepReturn:
        rewards = np.zeros(self.num_envs, dtype=np.float32)
        dones = np.zeros(self.num_envs, dtype=bool)
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        for w, block in zip(self.workers, self.blocks, strict=True):
            r, d, i, resets = w.receive()
            rewards[block[0] : block[-1] + 1] = r
            dones[block[0] : block[-1] + 1] = d
            for k, j in enumerate(block):
                infos[j] = i[k]
                if resets[k] is not None:
                    self.reset_infos[j] = resets[k]
        return self._observations(), rewards, dones, infos

    def close(self) -> None:
        if getattr(self, "closed", False):
            return
        for w in getattr(self, "workers", []):
            w.close()
        for mem in self._memory.values():
            mem.close()
            mem.unlink()
        self._memory = {}
        self.closed = True

    def __del__(self) -> None:  # pragma: no cover - best effort when close() was forgotten
        try:
            self.close()
        except Exception:
            pass

    def get_attr(self, attr_name: str, indices: Any = None) -> list[Any]:
        return self._call("get_attr", indices, attr_name)

    def set_attr(self, attr_name: str, value: Any, indices: Any = None) -> None:
        self._call("set_attr", indices, attr_name, value)

    def env_method(
        self, method_name: str, *method_args: Any, indices: Any = None, **method_kwargs: Any
    ) -> list[Any]:
        return self._call("env_method", indices, method_name, method_args, method_kwargs)

    def env_is_wrapped(self, wrapper_class: type[gym.Wrapper], indices: Any = None) -> list[bool]:
        return self._call("is_wrapped", indices, wrapper_class)

    # ------------------------------------------------------------------ internals
    def _observations(self) -> VecEnvObs:
        if self.keys == [None]:
            return np.copy(self._buffers[None])
        return {k: np.copy(v) for k, v in self._buffers.items()}

    def _call(self, name: str, indices: Any, *args: Any) -> list[Any]:
        wanted = list(self._get_indices(indices))
        asked = []
        for w, block in zip(self.workers, self.blocks, strict=True):
            mine = [i for i in wanted if i in block]
            if mine:
                w.send(name, mine, *args)
                asked.append((w, mine))
        answers: dict[int, Any] = {}
        for w, mine in asked:
            answers.update(zip(mine, w.receive(), strict=True))
        return [answers[i] for i in wanted]

    def _get_indices(self, indices: Any) -> Iterable[int]:
        if indices is None:
            return range(self.num_envs)
        if isinstance(indices, int):
            return [indices]
        return list(indices)


def block_sizes(vec: BatchedVecEnv) -> Sequence[int]:
    """Envs per worker of ``vec``."""
    return [len(b) for b in vec.blocks]
