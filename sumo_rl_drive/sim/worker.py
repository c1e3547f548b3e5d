"""A SumoEngine in a worker process, reached through a typed proxy of its commands.

libsumo runs one simulation per process, so a second session in a process (or any session
with ``isolation="process"``) runs here. The proxy (:class:`WorkerProxy`) has one method per
command of :class:`~sumo_rl_drive.sim.protocol.EngineCommands` and sends ``(name, args)`` over
a socket pair; the worker answers those commands and no others. Exceptions raised in the
worker are re-raised in the caller with their type when it can be pickled, otherwise as
:class:`WorkerError`. A worker that dies or does not answer within the timeout raises
:class:`WorkerLostError` (and is killed).

The worker is its own interpreter (``python -m sumo_rl_drive.sim.worker_main FD``), not a
multiprocessing child: multiprocessing's spawn and forkserver start a child by importing the
parent's main module again, so a user script without an ``if __name__ == "__main__":`` guard
would run again in every worker. This way a plain script, a notebook and a ``python -c``
one-liner can each make several envs.
"""

from __future__ import annotations

import hashlib
import os
import pickle
import signal
import socket
import subprocess
import sys
import traceback
from multiprocessing.connection import Connection
from pathlib import Path
from typing import TYPE_CHECKING, Any

from sumo_rl_drive.common.waiting import DEFAULT_SPIN, Waiter, usable_cores
from sumo_rl_drive.sim.errors import SumoCommandError, WorkerError, WorkerLostError
from sumo_rl_drive.sim.protocol import COMMANDS

if TYPE_CHECKING:
    from sumo_rl_drive.sim.config import SessionConfig, TrafficConfig
    from sumo_rl_drive.sim.egos import EgoMove, EgoStep, StepReport
    from sumo_rl_drive.sim.neighbours import Neighbours
    from sumo_rl_drive.sim.protocol import EpisodeCounters, EpisodeSpec
    from sumo_rl_drive.sim.routing import Route
    from sumo_rl_drive.sim.topology import Topology

_CLOSE = "__close__"
FATAL_ERRORS = frozenset({"FatalTraCIError"})
"""libsumo exceptions after which its simulation is unusable: the worker exits after reporting
one, and the caller sees the worker as lost."""


def _dumps(message: Any) -> bytes:
    """A message as bytes: plain pickle at its highest protocol (``Connection.send`` pickles
    through multiprocessing's ForkingPickler, several times slower for small messages)."""
    return pickle.dumps(message, pickle.HIGHEST_PROTOCOL)


def serve(conn: Connection, spin: float = 0.0) -> None:
    """Answer commands on ``conn`` with a SumoEngine of this process until told to close,
    polling for up to ``spin`` [s] for each next command before blocking."""
    from sumo_rl_drive.sim.engine import SumoEngine

    engine = SumoEngine()
    waiter = Waiter(conn, spin)
    while True:
        try:
            waiter.wait()
            name, args = pickle.loads(conn.recv_bytes())
        except (EOFError, KeyboardInterrupt):
            break
        if name == _CLOSE:
            engine.close()
            conn.send_bytes(_dumps(("ok", None)))
            break
        try:
            if name not in COMMANDS:
                raise WorkerError(f"the simulation worker has no command {name!r}")
            conn.send_bytes(_dumps(("ok", getattr(engine, name)(*args))))
        except BaseException as caught:
            tb = traceback.format_exc()
            exc: BaseException = caught
            if type(caught).__name__ == "TraCIException":  # SUMO refused the command
                exc = SumoCommandError(name, str(caught))
            status = "fatal" if type(exc).__name__ in FATAL_ERRORS else "err"
            try:
                conn.send_bytes(_dumps((status, (exc, tb))))
            except Exception:
                conn.send_bytes(_dumps((status, (WorkerError(f"{type(exc).__name__}: {exc}"), tb))))
            if status == "fatal":
                break
    conn.close()


class EngineWorker:
    """A worker process holding a SumoEngine, and the socket to it.

    Args:
        spin: how long each side polls for the other's next message before it blocks [s]
            (:mod:`sumo_rl_drive.common.waiting`); default 300 µs while this process and its
            live workers fit the usable cores, else 0.
    """

    live = 0
    """workers of this process not closed yet"""

    def __init__(self, spin: float | None = None) -> None:
        if spin is None:
            spin = DEFAULT_SPIN if EngineWorker.live + 2 <= usable_cores() else 0.0
        self.spin = spin
        ours, theirs = socket.socketpair()
        self._conn = Connection(ours.detach())
        self._waiter = Waiter(self._conn, spin)
        fd = theirs.detach()
        env = dict(os.environ)
        # the worker imports this very package, wherever it was imported from here
        package_root = str(Path(__file__).resolve().parents[2])
        env["PYTHONPATH"] = os.pathsep.join(
            p for p in (package_root, env.get("PYTHONPATH", "")) if p
        )
        try:
            self._process = subprocess.Popen(
                [sys.executable, "-m", "sumo_rl_drive.sim.worker_main", str(fd), repr(spin)],
                pass_fds=(fd,),
                stdin=subprocess.DEVNULL,
                env=env,
            )
        finally:
            os.close(fd)
        self.closed = False
        EngineWorker.live += 1
        self.last_digest = b""

    def _mark_closed(self) -> None:
        if not self.closed:
            self.closed = True
            EngineWorker.live -= 1

    @property
    def pid(self) -> int:
        return self._process.pid

    def alive(self) -> bool:
        return self._process.poll() is None

    def _exit_code(self, wait: float) -> int | None:
        try:
            return self._process.wait(timeout=wait)
        except subprocess.TimeoutExpired:
            return None

    def request(self, name: str, args: tuple[Any, ...], timeout: float) -> Any:
        """Run command ``name`` in the worker; its result, or its exception re-raised.

        ``last_digest`` is then a digest of the answer as it came over the socket (a replay
        compares them).

        Raises:
            WorkerLostError: the worker died, or did not answer within ``timeout`` [s] (it is
                then killed).
        """
        if self.closed:
            raise WorkerLostError("the simulation worker is closed")
        try:
            self._conn.send_bytes(_dumps((name, args)))
            if not self._waiter.wait(timeout):
                self.kill()
                raise WorkerLostError(
                    f"the simulation worker did not answer {name!r} within {timeout:g} s"
                )
            raw = self._conn.recv_bytes()
        except (EOFError, OSError) as exc:
            self._mark_closed()
            raise WorkerLostError(
                f"the simulation worker died during {name!r} ({self._death()})"
            ) from exc
        self.last_digest = hashlib.blake2b(raw, digest_size=16).digest()
        status, payload = pickle.loads(raw)
        if status == "ok":
            return payload
        error, tb = payload
        if status == "fatal":
            self.kill()
            raise WorkerLostError(
                f"SUMO failed fatally during {name!r}: {type(error).__name__}: {error}"
            )
        if isinstance(error, BaseException):
            error.add_note(f"raised in the simulation worker:\n{tb}")
            raise error
        raise WorkerError(str(error))

    def _death(self) -> str:
        code = self._exit_code(2.0)
        if code is None:
            return "still running"
        if code < 0:
            try:
                return f"killed by {signal.Signals(-code).name}"
            except ValueError:
                return f"killed by signal {-code}"
        return f"exit code {code}"

    def close(self) -> None:
        if self.closed:
            self._conn.close()
            return
        try:
            self._conn.send((_CLOSE, ()))
            if self._conn.poll(10.0):
                self._conn.recv()
        except (EOFError, OSError):
            pass
        self._mark_closed()
        if self._exit_code(10.0) is None:
            self.kill()
        self._conn.close()

    def kill(self) -> None:
        """SIGKILL the worker (also when it is stopped), wait for it, close the socket."""
        self._mark_closed()
        if self.alive():
            self._process.kill()
            self._exit_code(5.0)
        self._conn.close()


class WorkerProxy:
    """The engine commands, each sent to a worker (:class:`EngineWorker`).

    Satisfies :class:`~sumo_rl_drive.sim.protocol.EngineCommands`; every method goes through
    :meth:`_send`, which subclasses override (the session's recovering engine journals and
    replays there).

    Args:
        worker: the worker process.
        timeout: a command not answered within this [s] counts as a hung worker.
    """

    def __init__(self, worker: EngineWorker, timeout: float = 10.0) -> None:
        self.worker = worker
        self.timeout = timeout

    def _send(self, name: str, args: tuple[Any, ...]) -> Any:
        return self.worker.request(name, args, self.timeout)

    # ------------------------------------------------------------------ the commands
    def start(self, config: SessionConfig, seed: int = 0) -> None:
        self._send("start", (config, seed))

    def close(self) -> None:
        self._send("close", ())

    def ping(self) -> str:
        result: str = self._send("ping", ())
        return result

    def begin_episode(self, episode: EpisodeSpec) -> EgoStep:
        result: EgoStep = self._send("begin_episode", (episode,))
        return result

    def step_egos(self, moves: list[EgoMove], radius: float = 60.0) -> EgoStep:
        result: EgoStep = self._send("step_egos", (moves, radius))
        return result

    def set_ego_route(self, vid: str, edges: list[str]) -> None:
        self._send("set_ego_route", (vid, edges))

    def remove_ego(self, vid: str) -> None:
        self._send("remove_ego", (vid,))

    def route(self, from_edge: str, to_edge: str) -> Route:
        result: Route = self._send("route", (from_edge, to_edge))
        return result

    def get_topology(self) -> Topology:
        result: Topology = self._send("get_topology", ())
        return result

    def nearby(self, vid: str, radius: float = 100.0) -> Neighbours:
        result: Neighbours = self._send("nearby", (vid, radius))
        return result

    def reset(self, seed: int | None = None) -> int:
        result: int = self._send("reset", (seed,))
        return result

    def configure_traffic(self, config: TrafficConfig) -> None:
        self._send("configure_traffic", (config,))

    def add_vehicle(
        self,
        vid: str,
        edges: list[str],
        lane: int = 0,
        pos: float = 0.0,
        speed: float = 0.0,
        vtype: str = "DEFAULT_VEHTYPE",
        ego: bool = False,
    ) -> None:
        self._send("add_vehicle", (vid, edges, lane, pos, speed, vtype, ego))

    def step(self) -> StepReport:
        result: StepReport = self._send("step", ())
        return result

    def run(self, steps: int) -> EpisodeCounters:
        result: EpisodeCounters = self._send("run", (steps,))
        return result

    def sim_time(self) -> float:
        result: float = self._send("sim_time", ())
        return result

    def vehicle_ids(self) -> list[str]:
        result: list[str] = self._send("vehicle_ids", ())
        return result

    def call(self, domain: str, function: str, *args: Any) -> Any:
        return self._send("call", (domain, function, *args))
