"""SumoSession: the one object that owns a libsumo simulation.

libsumo runs one simulation per process and a second ``libsumo.start`` silently replaces the
first. A session therefore claims this process's libsumo slot; a second live session in the
same process (a training env and an evaluation env, say) runs its simulation in a worker
process instead (``isolation="auto"``, the default), or fails with a clear error
(``isolation="inprocess"``); ``isolation="process"`` runs even the first one in a worker, so
that nothing SUMO does can take this process down. Either way ``session.engine`` answers the
same commands (:class:`~sumo_rl_drive.sim.protocol.EngineCommands`); in a worker it also
survives the worker's death (see :mod:`sumo_rl_drive.sim.recovery`).
"""

from __future__ import annotations

import os
import threading
from pathlib import Path
from typing import Any

from sumo_rl_drive.sim.config import SessionConfig
from sumo_rl_drive.sim.engine import SumoEngine
from sumo_rl_drive.sim.errors import SumoSessionError
from sumo_rl_drive.sim.netfile import resolve_network
from sumo_rl_drive.sim.protocol import EngineCommands
from sumo_rl_drive.sim.recovery import RecoveringEngine

_slot_lock = threading.Lock()
_slot_owner: int | None = None  # id() of the session holding this process's libsumo
_slot_pid: int | None = None


def _claim(session: SumoSession) -> bool:
    global _slot_owner, _slot_pid
    with _slot_lock:
        if _slot_owner is not None and _slot_pid == os.getpid():
            return False
        _slot_owner, _slot_pid = id(session), os.getpid()
        return True


def _release(session: SumoSession) -> None:
    global _slot_owner, _slot_pid
    with _slot_lock:
        if _slot_owner == id(session):
            _slot_owner, _slot_pid = None, None


def inprocess_slot_taken() -> bool:
    """Whether a session in this process holds libsumo."""
    return _slot_owner is not None and _slot_pid == os.getpid()


class SumoSession:
    """A SUMO simulation, in this process or in a worker process.

    Example::

        with SumoSession(SessionConfig(network=resolve_network("highway_eight"))) as s:
            s.reset(seed=1)
            s.engine.step()

    Args:
        config: what to load and how (see :class:`SessionConfig`); ``network`` may also be a
            bundled map name.
        seed: seed of the first episode.
    """

    def __init__(self, config: SessionConfig | str | Path, seed: int = 0) -> None:
        if not isinstance(config, SessionConfig):
            config = SessionConfig(network=Path(config))
        network = resolve_network(config.network)
        self.config = config.model_copy(update={"network": network})
        self.seed = seed
        self._engine: SumoEngine | None = None
        self._remote: RecoveringEngine | None = None
        self._inprocess = False

    # ------------------------------------------------------------------ lifecycle
    def start(self) -> SumoSession:
        if self.started:
            return self
        mode = self.config.isolation
        if mode in ("auto", "inprocess") and _claim(self):
            self._inprocess = True
            engine = SumoEngine()
            try:
                engine.start(self.config, self.seed)
            except BaseException:
                _release(self)
                self._inprocess = False
                raise
            self._engine = engine
            return self
        if mode == "inprocess":
            raise SumoSessionError(
                "another SumoSession already holds libsumo in this process (libsumo runs one "
                "simulation per process); close it first, or use isolation='auto' or "
                "'process' to run this session in a worker process"
            )
        self._remote = RecoveringEngine(self.config, self.seed)
        return self

    def close(self) -> None:
        if self._engine is not None:
            self._engine.close()
            self._engine = None
        if self._inprocess:
            _release(self)
            self._inprocess = False
        if self._remote is not None:
            self._remote.close_worker()
            self._remote = None

    def __enter__(self) -> SumoSession:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self) -> None:  # pragma: no cover - best effort at interpreter exit
        try:
            self.close()
        except Exception:
            pass

    # ------------------------------------------------------------------ access
    @property
    def started(self) -> bool:
        return self._engine is not None or self._remote is not None

    @property
    def in_worker(self) -> bool:
        """Whether this session's simulation runs in a worker process."""
        return self._remote is not None

    @property
    def worker_pid(self) -> int | None:
        """The process id of the current worker (a new one after a recovery), or None."""
        return self._remote.worker.pid if self._remote else None

    @property
    def restarts(self) -> int:
        """Workers started to replace lost ones, over the session's life."""
        return self._remote.restarts if self._remote else 0

    @property
    def episode_restarts(self) -> int:
        """Workers started to replace lost ones since the episode began."""
        return self._remote.episode_restarts if self._remote else 0

    @property
    def engine(self) -> EngineCommands:
        """The simulation's commands, wherever it runs."""
        if self._engine is not None:
            return self._engine
        if self._remote is not None:
            return self._remote
        raise SumoSessionError("the SUMO session is not started (or already closed)")

    @property
    def local_engine(self) -> SumoEngine:
        """The in-process engine itself, components included (``traffic``, ``front``,
        ``obstacles``, ``api``): for tools and tests; a session in a worker has none."""
        if self._engine is not None:
            return self._engine
        if self._remote is not None:
            raise SumoSessionError(
                "this session's simulation runs in a worker process: only the commands of "
                "session.engine reach it"
            )
        raise SumoSessionError("the SUMO session is not started (or already closed)")

    def end_episode(self) -> None:
        """Say that the episode is over (an env's reset does, before it plans the next one):
        a worker lost before the next episode starts is then replaced without a replay."""
        if self._remote is not None:
            self._remote.end_episode()

    def reset(self, seed: int | None = None) -> int:
        """Start a new empty episode: clean simulation state, everything seeded from ``seed``;
        returns the seed used."""
        return self.engine.reset(seed)

    def call(self, domain: str, function: str, *args: Any) -> Any:
        """A raw libsumo call, wherever the simulation runs."""
        return self.engine.call(domain, function, *args)
