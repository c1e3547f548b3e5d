"""A vectorised env for SB3 that scales over cores: :func:`make_vec_env`.

SB3's ``SubprocVecEnv`` sends one message per env per step and pickles every observation; at
50-100 µs per step that costs more than the step. :class:`BatchedVecEnv` instead gives each
worker process a block of envs, steps the whole block per message and has the workers write
observations into shared memory; this process steps a block of its own while the workers
step theirs, so on two cores one worker and this process share the envs. A task without
other road users (``TaskConfig.solo``) calls no SUMO in ``step``, so several of its envs in
one process cost no IPC at all; a task with a SUMO twin runs one env per process (its SUMO
in that process).

Waiting for an answer (and a worker waiting for its next command) polls for a short spin
budget before it blocks (:mod:`sumo_rl_drive.common.waiting`), when this process and the
workers fit the usable cores: on the virtual machines measured here a blocked process costs
50-100 µs to wake, as much as a step.

The workers are their own interpreters (``python -m sumo_rl_drive.vector.block FD``), not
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

from sumo_rl_drive.common.waiting import DEFAULT_SPIN, Waiter, usable_cores
from sumo_rl_drive.envs import env_id
from sumo_rl_drive.errors import ConfigError, SumoRlDriveError
from sumo_rl_drive.vector.block import STEP, Block, Control, is_solo, make_one


class VecWorkerError(SumoRlDriveError, RuntimeError):
    """A vector env worker failed (its error and traceback in the message)."""


class VecWorkerLostError(VecWorkerError):
    """A vector env worker died (killed, crashed) or its socket broke."""


def make_vec_env(
    task: str,
    n_envs: int,
    n_workers: int | None = None,
    monitor: bool = True,
    local_block: bool = True,
    spin: float | None = None,
    **env_kwargs: Any,
) -> VecEnv:
    """``n_envs`` envs of ``task`` as one SB3 ``VecEnv``.

    Args:
        task: a task id (``"LaneKeeping-v0"``) or a full gymnasium id.
        n_envs: envs in all.
        n_workers: worker processes besides this one; 0 keeps every env in this process (a
            ``DummyVecEnv``). Default: for a task without other road users one per usable
            core but one (this process steps a block too), at least one; for a task with a
            SUMO twin one per env but the one in this process (libsumo runs one simulation
            per process).
        monitor: wrap each env in SB3's ``Monitor`` (episode returns in ``info["episode"]``).
        local_block: this process steps a block of the envs too (while the workers step
            theirs); False puts every env in a worker.
        spin: how long a wait polls before it blocks [s]; default 300 µs when this process
            and the workers fit the usable cores, else 0.
        env_kwargs: passed to ``gym.make`` (``action_type=``, ``sim_isolation=``, ...).
    """
    if n_envs < 1:
        raise ConfigError(f"n_envs must be >= 1, got {n_envs}")
    if n_workers is not None and n_workers < 0:
        raise ConfigError(f"n_workers must be >= 0, got {n_workers}")
    if spin is not None and not spin >= 0.0:
        raise ConfigError(f"spin must be >= 0 [s], got {spin}")
    here = int(local_block)
    if n_envs > 1 and n_workers is None:  # per core but this one; a twin task: per env
        solo = is_solo(task, env_kwargs)  # (makes an env: only when the default needs it)
        n_workers = max(usable_cores() - here, 1) if solo else n_envs - here
    if n_envs > 1 and n_workers:
        n_workers = min(n_workers, n_envs - here)
    if n_envs == 1 or not n_workers:
        fns = [lambda: make_one(task, env_kwargs, monitor) for _ in range(n_envs)]
        return DummyVecEnv(fns)
    return BatchedVecEnv(task, n_envs, n_workers, env_kwargs, monitor, local_block, spin)


def _blocks(n_envs: int, n_blocks: int) -> list[list[int]]:
    """Env indices per block: contiguous blocks, sizes differing by at most one."""
    sizes = [n_envs // n_blocks + (w < n_envs % n_blocks) for w in range(n_blocks)]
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
        self.waiter = Waiter(self.conn, spec["spin"])
        fd = theirs.detach()
        env = dict(os.environ)
        root = str(Path(__file__).resolve().parents[1])  # this very package in the worker
        env["PYTHONPATH"] = os.pathsep.join(p for p in (root, env.get("PYTHONPATH", "")) if p)
        try:
            self.process = subprocess.Popen(
                [sys.executable, "-m", "sumo_rl_drive.vector.block", str(fd)],
                pass_fds=(fd,),
                stdin=subprocess.DEVNULL,
                env=env,
            )
        finally:
            os.close(fd)
        self.conn.send(spec)

    def send(self, name: str, *args: Any) -> None:
        self._send(pickle.dumps((name, args), pickle.HIGHEST_PROTOCOL))

    def send_step(self) -> None:
        """Step the block on the actions in shared memory."""
        self._send(STEP)

    def _send(self, message: bytes) -> None:
        try:
            self.conn.send_bytes(message)
        except OSError as exc:
            raise VecWorkerLostError(f"vector env worker {self.process.pid} died") from exc

    def receive(self) -> Any:
        try:
            self.waiter.wait()
            status, payload = pickle.loads(self.conn.recv_bytes())
        except (EOFError, OSError) as exc:
            raise VecWorkerLostError(f"vector env worker {self.process.pid} died") from exc
        if status != "ok":
            error, tb = payload
            if isinstance(error, BaseException):
                error.add_note(f"raised in vector env worker {self.process.pid}:\n{tb}")
                raise error
            raise VecWorkerError(f"in vector env worker {self.process.pid}:\n{tb}")
        return payload

    def close(self) -> None:
        try:
            self.send("close")
            self.conn.poll(10.0)
        except (EOFError, OSError, VecWorkerLostError):
            pass
        try:
            self.process.wait(timeout=10.0)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        self.conn.close()


class BatchedVecEnv(VecEnv):
    """Envs in blocks, one block per worker process and (``local_block``) one in this
    process, stepped per message, observations in shared memory (see the module docstring;
    made by :func:`make_vec_env`).

    Args:
        task: a task id or a full gymnasium id.
        n_envs: envs in all.
        n_workers: worker processes (at least 1).
        env_kwargs: passed to ``gym.make``.
        monitor: wrap each env in SB3's ``Monitor``.
        local_block: this process steps the first block.
        spin: how long a wait polls before it blocks [s]; None: 300 µs when this process
            and the workers fit the usable cores, else 0.
    """

    def __init__(
        self,
        task: str,
        n_envs: int,
        n_workers: int,
        env_kwargs: dict[str, Any],
        monitor: bool = True,
        local_block: bool = True,
        spin: float | None = None,
    ) -> None:
        if n_workers < 1 or n_workers + int(local_block) > n_envs:
            raise ConfigError(
                f"{n_envs} envs cannot fill {n_workers} workers"
                + (" and a block in this process" if local_block else "")
            )
        probe = gym.make(env_id(task), **env_kwargs)
        observation_space, action_space = probe.observation_space, probe.action_space
        render_mode = probe.render_mode
        probe.close()
        processes = n_workers + 1  # this process waits (spinning) even without a block
        if spin is None:
            spin = DEFAULT_SPIN if processes <= usable_cores() else 0.0
        self.spin = spin
        self.keys, shapes, dtypes = obs_space_info(observation_space)
        self._memory: list[shared_memory.SharedMemory] = []
        self.local: Block | None = None
        self.workers: list[_Worker] = []
        self._buffers, layout = self._shared(
            {key: ((n_envs, *shapes[key]), np.dtype(dtypes[key])) for key in self.keys}
        )
        action_dtype = np.dtype(action_space.dtype or np.float32)
        self._control, control_layout = self._shared(
            {
                "actions": ((n_envs, *(action_space.shape or ())), action_dtype),
                "rewards": ((n_envs,), np.dtype(np.float32)),
                "dones": ((n_envs,), np.dtype(bool)),
            }
        )
        blocks = _blocks(n_envs, n_workers + int(local_block))
        self.local_indices: list[int] = blocks.pop(0) if local_block else []
        self.blocks = blocks
        """env indices per worker"""
        spec = {
            "task": task,
            "kwargs": env_kwargs,
            "monitor": monitor,
            "spin": spin,
            "layout": layout,
            "control": control_layout,
        }
        try:
            for block in self.blocks:
                self.workers.append(_Worker({**spec, "indices": block}))
            if self.local_indices:  # made while the workers start
                self.local = Block({**spec, "indices": self.local_indices}, self._buffers)
                self._local_control = Control(self._control, self.local_indices)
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
        if self.local is not None:
            mine = self.local_indices
            infos = self.local.reset(
                [self._seeds[i] for i in mine], [self._options[i] for i in mine]
            )
            for i, info in zip(mine, infos, strict=True):
                self.reset_infos[i] = info
        for w, block in zip(self.workers, self.blocks, strict=True):
            for i, info in zip(block, w.receive(), strict=True):
                self.reset_infos[i] = info
        self._reset_seeds()
        self._reset_options()
        return self._observations()

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = actions = np.asarray(actions)
        shared = self._control["actions"]
        if actions.dtype == shared.dtype and actions.shape == shared.shape:
            shared[:] = actions  # the workers read their rows there
            for w in self.workers:
                w.send_step()
        else:  # exactly these actions, pickled (a learner's own dtype, say)
            for w, block in zip(self.workers, self.blocks, strict=True):
                w.send("step", actions[block[0] : block[-1] + 1])

    def step_wait(self) -> VecEnvStepReturn:
        assert self._actions is not None, "step_wait() without step_async()"
        rewards = self._control["rewards"]
        dones = self._control["dones"]
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        answers = []
        if self.local is not None:
            mine = self.local_indices
            rows = self._actions[mine[0] : mine[-1] + 1]
            answers.append((mine, self._local_control.step(self.local, rows)))
        for w, block in zip(self.workers, self.blocks, strict=True):
            answers.append((block, w.receive()))
        for block, (i, resets) in answers:
            for k, j in enumerate(block):
                infos[j] = i[k]
                if resets[k] is not None:
                    self.reset_infos[j] = resets[k]
        self._actions = None
        return self._observations(), rewards.copy(), dones.copy(), infos

    def close(self) -> None:
        if getattr(self, "closed", False):
            return
        for w in getattr(self, "workers", []):
            w.close()
        local = getattr(self, "local", None)
        if local is not None:
            local.close()
            self.local = None
        for mem in getattr(self, "_memory", []):
            mem.close()
            mem.unlink()
        self._memory = []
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
    def _shared(
        self, arrays: dict[Any, tuple[tuple[int, ...], np.dtype]]
    ) -> tuple[dict[Any, np.ndarray], dict[Any, tuple[str, tuple[int, ...], str]]]:
        """Shared-memory arrays of these shapes and dtypes, and their layout for a worker."""
        buffers, layout = {}, {}
        for key, (shape, dtype) in arrays.items():
            size = max(int(np.prod(shape)) * dtype.itemsize, 1)
            mem = shared_memory.SharedMemory(create=True, size=size)
            self._memory.append(mem)
            buffers[key] = np.ndarray(shape, dtype=dtype, buffer=mem.buf)
            layout[key] = (mem.name, shape, dtype.str)
        return buffers, layout

    def observation(self, i: int) -> Any:
        """A copy of env ``i``'s latest observation (as its env returned it)."""
        if self.keys == [None]:
            return np.copy(self._buffers[None][i])
        return {k: np.copy(v[i]) for k, v in self._buffers.items()}

    def _observations(self) -> VecEnvObs:
        if self.keys == [None]:
            return np.copy(self._buffers[None])
        return {k: np.copy(v) for k, v in self._buffers.items()}

    def _call(self, name: str, indices: Any, *args: Any) -> list[Any]:
        wanted = list(self._get_indices(indices))
        answers: dict[int, Any] = {}
        if self.local is not None:
            mine = [i for i in wanted if i in self.local_indices]
            if mine:
                answers.update(zip(mine, getattr(self.local, name)(mine, *args), strict=True))
        asked = []
        for w, block in zip(self.workers, self.blocks, strict=True):
            mine = [i for i in wanted if i in block]
            if mine:
                w.send(name, mine, *args)
                asked.append((w, mine))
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
    """Envs per block of ``vec``: this process's first (when it steps one), then per worker."""
    local = [len(vec.local_indices)] if vec.local_indices else []
    return local + [len(b) for b in vec.blocks]
