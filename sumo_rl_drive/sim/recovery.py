"""Recovery from a lost simulation worker: journal the episode, restart, replay, check.

A worker session's engine (:class:`RecoveringEngine`) writes down every command that changes
the simulation since the episode began (the :class:`~sumo_rl_drive.sim.protocol.EpisodeSpec`
of ``begin_episode`` and each ``step_egos`` call after it, for an env). When the worker dies
(SIGKILL, a crash, a SUMO fatal error) or stops answering (SIGSTOP: no answer within the
timeout), it starts a new worker, replays the journal, checks that the replay reproduces the
last result the lost worker reported, and then sends the command that was lost. The simulation
is deterministic (same seed and commands, same state), so the caller gets exactly the answer an
undisturbed worker would have given. If the replay differs, or no worker can be started, it
raises :class:`~sumo_rl_drive.sim.errors.RecoveryError`; the episode is then lost and the next
``begin_episode`` or ``reset`` starts afresh.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from sumo_rl_drive.sim.config import SessionConfig
from sumo_rl_drive.sim.errors import RecoveryError, WorkerLostError
from sumo_rl_drive.sim.protocol import EPISODE_STARTS, QUERIES, SETTINGS
from sumo_rl_drive.sim.seeding import EpisodeSeeds
from sumo_rl_drive.sim.worker import EngineWorker, WorkerProxy

LOAD_COMMANDS = frozenset({"start", "reset", "begin_episode"})
"""Commands that (re)load the network: their timeout grows with the measured start time."""
LOAD_MARGIN = 5.0
"""A load command may take this many times the worker's measured start time [-]."""
MAX_JOURNAL = 200_000
"""Commands journalled per episode at most (~80 MB; replaying them takes minutes): beyond,
the episode cannot be recovered."""


@dataclass(frozen=True)
class Entry:
    """One journalled command: its name, arguments, the digest of the worker's answer and
    the type of the exception it raised (None when it returned)."""

    name: str
    args: tuple[Any, ...]
    digest: bytes
    raised: type[BaseException] | None = None


class Journal:
    """The commands that determine the simulation's state since the episode began.

    ``settings`` holds the latest of each setting command (kept over a bare ``reset``),
    ``entries`` the episode's commands in order, each with the digest of its answer (a replay
    must reproduce every one); ``check`` is the position and result of the last entry that
    returned a value (compared in full). An episode of more than ``limit`` commands is not
    kept (``overflowed``): it could not be replayed in reasonable time anyway.
    """

    def __init__(self, limit: int = MAX_JOURNAL) -> None:
        self.limit = limit
        self.settings: dict[str, Entry] = {}
        self.entries: list[Entry] = []
        self.check: tuple[int, Any] | None = None
        self.overflowed = False
        self._new_settings: dict[str, Entry] = {}  # settings sent this episode

    def new_episode(self, name: str) -> None:
        """An episode-start command ``name`` is about to run: what came before stops
        mattering but the latest settings (and those too for a ``begin_episode``, whose spec
        sets the traffic itself)."""
        if name == "begin_episode":
            self.settings = {}
        else:
            self.settings.update(self._new_settings)
        self._new_settings = {}
        self.entries = []
        self.check = None
        self.overflowed = False

    def record(self, entry: Entry, result: Any = None) -> None:
        if entry.name in SETTINGS and entry.raised is None:
            self._new_settings[entry.name] = entry
        if self.overflowed:
            return
        if len(self.entries) >= self.limit:
            self.overflowed = True
            self.entries = []
            self.check = None
            return
        self.entries.append(entry)
        if result is not None:
            self.check = (len(self.entries) - 1, result)

    def replay_list(self) -> list[Entry]:
        return [*self.settings.values(), *self.entries]


def same_result(a: Any, b: Any) -> bool:
    """Whether two command results are identical: arrays byte for byte, floats bit for bit
    (NaN equals NaN), dataclasses, mappings and sequences element by element."""
    if type(a) is not type(b):
        return False
    if isinstance(a, np.ndarray):
        return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()
    if isinstance(a, float):
        return a == b or (math.isnan(a) and math.isnan(b))
    if dataclasses.is_dataclass(a) and not isinstance(a, type):
        return all(
            same_result(getattr(a, f.name), getattr(b, f.name)) for f in dataclasses.fields(a)
        )
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(same_result(a[k], b[k]) for k in a)
    if isinstance(a, list | tuple):
        return len(a) == len(b) and all(same_result(x, y) for x, y in zip(a, b, strict=True))
    return bool(a == b)


class RecoveringEngine(WorkerProxy):
    """The engine of a session in a worker: the commands, journalled, surviving the worker.

    Args:
        config: the session's configuration (``worker_timeout``, ``worker_start_timeout``,
            ``max_restarts``).
        seed: the seed the session started with.
    """

    def __init__(self, config: SessionConfig, seed: int) -> None:
        self.config = config
        self.seed = seed
        self.journal = Journal()
        self.restarts = 0  # workers started after the first
        self.episode_restarts = 0  # of them, since the episode began
        self.lost: str | None = None  # why the episode's simulation is lost (None: it is not)
        self.start_seconds = 0.0  # how long the last worker took to start [s]
        self._seed = seed  # the current episode's seed
        super().__init__(self._start_worker(), config.worker_timeout)

    # ------------------------------------------------------------------ workers
    def _start_worker(self) -> EngineWorker:
        worker = EngineWorker()
        t = time.perf_counter()
        try:
            worker.request("start", (self.config, self.seed), self.config.worker_start_timeout)
        except BaseException:
            worker.kill()
            worker.close()
            raise
        self.start_seconds = time.perf_counter() - t
        return worker

    def _timeout(self, name: str, args: tuple[Any, ...]) -> float:
        timeout = self.config.worker_timeout
        if name in LOAD_COMMANDS:
            return max(timeout, LOAD_MARGIN * self.start_seconds)
        if name == "run":
            return timeout + 0.1 * float(args[0])
        return timeout

    def close_worker(self) -> None:
        self.worker.close()

    def end_episode(self) -> None:
        """The episode is over: until the next episode starts, a lost worker is replaced
        without replaying it (queries such as ``route`` do not depend on it)."""
        self.journal.new_episode("begin_episode")
        self.lost = None

    # ------------------------------------------------------------------ commands
    def _send(self, name: str, args: tuple[Any, ...]) -> Any:
        journalled = name not in QUERIES
        if name == "reset":
            # resolve a derived seed here, so that a replay on a new worker uses the same one
            seed = args[0] if args[0] is not None else EpisodeSeeds(self._seed).next_seed()
            args = (seed,)
        if name in EPISODE_STARTS:
            self._seed = args[0] if name == "reset" else args[0].seed
            self.journal.new_episode(name)
            self.episode_restarts = 0
            self.lost = None
        elif journalled and self.lost is not None:
            raise RecoveryError(f"the episode's simulation is lost ({self.lost}); reset first")
        cause: WorkerLostError | None = None
        for _ in range(self.config.max_restarts + 1):
            try:
                result = self.worker.request(name, args, self._timeout(name, args))
            except WorkerLostError as exc:
                cause = exc
                self._recover(exc)
                continue
            except BaseException as exc:
                if journalled:
                    self.journal.record(Entry(name, args, self.worker.last_digest, type(exc)))
                raise
            if journalled:
                self.journal.record(Entry(name, args, self.worker.last_digest), result)
            return result
        self.lost = f"the worker was lost at every try of {name!r}: {cause}"
        raise RecoveryError(self.lost)

    def _recover(self, cause: WorkerLostError) -> None:
        """Start a new worker and replay the journal on it; raises RecoveryError when the
        replay does not reproduce what was reported or no worker starts."""
        self.worker.kill()
        self.worker.close()
        if self.journal.overflowed:
            self.lost = (
                f"{cause}; the episode is longer than {self.journal.limit:,} commands, too long "
                "to replay"
            )
            raise RecoveryError(self.lost)
        if self.config.max_restarts == 0:
            self.lost = f"{cause}; recovery is off (max_restarts 0)"
            raise RecoveryError(self.lost)
        for _ in range(self.config.max_restarts):
            self.restarts += 1
            self.episode_restarts += 1
            try:
                self.worker = self._start_worker()
                mismatch = self._replay()
            except WorkerLostError as exc:
                cause = exc
                self.worker.kill()
                continue
            except Exception as exc:  # e.g. the network file is gone
                self.lost = f"a new simulation worker could not start: {exc}"
                raise RecoveryError(self.lost) from exc
            if mismatch is not None:
                self.lost = f"the replay after a worker loss ({cause}) differs: {mismatch}"
                raise RecoveryError(self.lost)
            return
        self.lost = f"no new simulation worker could replay the episode: {cause}"
        raise RecoveryError(self.lost)

    def _replay(self) -> str | None:
        """Replay the journal on the current worker; what differs, or None."""
        check = self.journal.check
        offset = len(self.journal.settings)
        for i, entry in enumerate(self.journal.replay_list()):
            try:
                result = self.worker.request(
                    entry.name, entry.args, self._timeout(entry.name, entry.args)
                )
            except WorkerLostError:
                raise
            except BaseException as exc:
                if entry.raised is not type(exc):
                    return f"{entry.name!r} raised {type(exc).__name__} on replay: {exc}"
                continue
            where = f"{entry.name!r} (command {i - offset + 1} of the episode)"
            if entry.raised is not None:
                return f"{where} raised {entry.raised.__name__} first, not on replay"
            if check is not None and i - offset == check[0] and not same_result(result, check[1]):
                return f"the result of {where}"
            if self.worker.last_digest != entry.digest:
                return f"the answer to {where}"
        return None
