"""One env, all of it in a worker process, behind gymnasium's API: :class:`WorkerEnv`.

A second env in a process (an evaluation env beside the training env) cannot have its SUMO
in the process (libsumo runs one simulation per process). With ``sim_isolation`` only its
SUMO goes to a worker, and every step of a task with a SUMO twin waits for a round trip in the
middle of the env's own work. A :class:`WorkerEnv` runs the whole env in a worker
(:mod:`sumo_rl_drive.vector.block`): one round trip per ``step`` carrying the action in and the
reward, ends and info out, the observation in shared memory, both sides waiting without
sleeping (:mod:`sumo_rl_drive.common.waiting`).

It survives its worker: it journals the commands since the last reset with an explicit seed
(a reset without one after a fresh start is given a seed drawn here, so every journal starts
from one); when the worker dies (killed, SUMO crashed it) a new one replays them and the
command is retried, the replayed answers compared with the ones the caller saw. A replay that
differs, or more than ``max_restarts`` losses in a row, raises :class:`VecWorkerLostError`.
"""

from __future__ import annotations

from typing import Any, SupportsFloat

import gymnasium as gym

from sumo_rl_drive.envs.errors import ResetNeededError
from sumo_rl_drive.sim.recovery import same_result
from sumo_rl_drive.vector.batched import BatchedVecEnv, VecWorkerLostError

JOURNAL_LIMIT = 200_000
"""commands kept for a replay; beyond, a lost worker cannot be replaced"""


class WorkerEnv(gym.Env[Any, Any]):
    """The env ``task`` (``gym.make(task, **env_kwargs)``) in a worker process.

    Args:
        task: a task id (``"AdaptiveCruiseControl-v0"``) or a full gymnasium id.
        max_restarts: worker losses in a row survived (each replaying the journal).
        spin: how long a wait polls before it blocks [s] (None: the default of
            :class:`~sumo_rl_drive.vector.batched.BatchedVecEnv`).
        env_kwargs: passed to ``gym.make`` in the worker (``action_type=``, ...).

    Attributes:
        restarts: workers started after the first.
    """

    def __init__(
        self, task: str, max_restarts: int = 3, spin: float | None = None, **env_kwargs: Any
    ) -> None:
        self.task = task
        self.max_restarts = max_restarts
        self._spin = spin
        self._kwargs = env_kwargs
        self._vec = self._start()
        self.observation_space = self._vec.observation_space
        self.action_space = self._vec.action_space
        self.render_mode = self._vec.render_mode
        self.spec = self._vec.get_attr("spec")[0]
        self.metadata = self._vec.get_attr("metadata")[0]
        self.restarts = 0
        self._journal: list[tuple[str, tuple[Any, ...], Any]] = []
        self._overflowed = False

    def _start(self) -> BatchedVecEnv:
        return BatchedVecEnv(self.task, 1, 1, self._kwargs, False, False, self._spin)

    # ------------------------------------------------------------------ gymnasium API
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Any, dict[str, Any]]:
        super().reset(seed=seed)
        if seed is None and not self._journal:  # every journal starts from a seeded reset
            seed = int(self.np_random.integers(2**31 - 1))
        if seed is not None:
            self._journal, self._overflowed = [], False
        info = self._request("gym_reset", (seed, options))
        return self._vec.observation(0), info

    def step(self, action: Any) -> tuple[Any, SupportsFloat, bool, bool, dict[str, Any]]:
        reward, terminated, truncated, info = self._request("gym_step", (action,))
        return self._vec.observation(0), reward, terminated, truncated, info

    def render(self) -> Any:
        return self._request("env_method", ([0], "render", (), {}), journal=False)[0]

    def close(self) -> None:
        vec = getattr(self, "_vec", None)
        if vec is not None:
            vec.close()
            self._vec = None  # type: ignore[assignment]

    def get_wrapper_attr(self, name: str) -> Any:
        """An attribute of the env in the worker (or of this proxy)."""
        if name in vars(self) or hasattr(type(self), name):
            return getattr(self, name)
        return self._vec.get_attr(name)[0]

    # ------------------------------------------------------------------ the worker
    def _request(self, name: str, args: tuple[Any, ...], journal: bool = True) -> Any:
        if self._vec is None:
            raise ResetNeededError(f"{self.task}: the env is closed; make a new one")
        for _ in range(self.max_restarts + 1):
            worker = self._vec.workers[0]
            try:
                worker.send(name, *args)
                answer = worker.receive()
            except VecWorkerLostError as exc:
                self._recover(exc)
                continue
            if journal:
                if len(self._journal) >= JOURNAL_LIMIT:
                    self._overflowed, self._journal = True, [("overflow", (), None)]
                if not self._overflowed:  # the caller may change the info dict it gets
                    self._journal.append((name, args, _snapshot(answer)))
            return answer
        raise VecWorkerLostError(
            f"{self.task}: the env's worker was lost {self.max_restarts + 1} times in a row"
        )

    def _recover(self, cause: VecWorkerLostError) -> None:
        """A new worker with the journal replayed on it; raises when the replay differs."""
        self._vec.close()
        self.restarts += 1
        if self._overflowed:
            raise VecWorkerLostError(
                f"{self.task}: {cause}; more than {JOURNAL_LIMIT:,} commands since the last "
                "seeded reset, too many to replay"
            ) from cause
        self._vec = self._start()
        worker = self._vec.workers[0]
        for i, (name, args, answer) in enumerate(self._journal):
            worker.send(name, *args)
            again = worker.receive()
            if not same_result(again, answer):
                raise VecWorkerLostError(
                    f"{self.task}: {cause}; the replay differs at command {i + 1} ({name})"
                ) from cause


def _snapshot(answer: Any) -> Any:
    """``answer`` with its dicts copied (one level: an info dict's own entries)."""
    if isinstance(answer, dict):
        return dict(answer)
    if isinstance(answer, tuple):
        return tuple(dict(a) if isinstance(a, dict) else a for a in answer)
    return answer
