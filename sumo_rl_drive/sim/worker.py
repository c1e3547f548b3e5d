"""A SumoEngine in a worker process, reached through a proxy with the same methods.

libsumo runs one simulation per process, so a second session in a process runs here. The
proxy forwards method calls by dotted path (``proxy.traffic.count()`` calls
``engine.traffic.count()`` in the worker) over a socket pair; exceptions raised in the worker
are re-raised in the caller with their type when it can be pickled, otherwise as WorkerError.

The worker is its own interpreter (``python -m sumo_rl_drive.sim.worker_main FD``), not a
multiprocessing child: multiprocessing's spawn and forkserver start a child by importing the
parent's main module again, so a user script without an ``if __name__ == "__main__":`` guard
would run again in every worker. This way a plain script, a notebook and a ``python -c``
one-liner can each make several envs.
"""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import traceback
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

from sumo_rl_drive.sim.errors import WorkerError

_CLOSE = "__close__"


def serve(conn: Connection) -> None:
    """Answer requests on ``conn`` with a SumoEngine of this process until told to close."""
    from sumo_rl_drive.sim.engine import SumoEngine

    engine = SumoEngine()
    while True:
        try:
            msg = conn.recv()
        except (EOFError, KeyboardInterrupt):
            break
        path, args, kwargs = msg
        if path == _CLOSE:
            engine.close()
            conn.send(("ok", None))
            break
        try:
            target: Any = engine
            for part in path.split("."):
                target = target[part] if isinstance(target, dict) else getattr(target, part)
            result = target(*args, **kwargs) if callable(target) else target
            conn.send(("ok", result))
        except BaseException as exc:
            tb = traceback.format_exc()
            try:
                conn.send(("err", (exc, tb)))
            except Exception:
                conn.send(("err", (WorkerError(f"{type(exc).__name__}: {exc}"), tb)))
    conn.close()


class RemotePath:
    """An attribute path on the worker's engine; calling it calls the method there."""

    def __init__(self, worker: EngineWorker, path: str) -> None:
        self._worker = worker
        self._path = path

    def __getattr__(self, name: str) -> RemotePath:
        if name.startswith("__"):
            raise AttributeError(name)
        return RemotePath(self._worker, f"{self._path}.{name}" if self._path else name)

    def __getitem__(self, key: str) -> RemotePath:
        return RemotePath(self._worker, f"{self._path}.{key}" if self._path else key)

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        return self._worker.request(self._path, args, kwargs)


class EngineWorker:
    """Starts a worker process holding a SumoEngine; ``proxy`` mimics that engine."""

    def __init__(self, timeout: float = 120.0) -> None:
        ours, theirs = socket.socketpair()
        self._conn = Connection(ours.detach())
        fd = theirs.detach()
        env = dict(os.environ)
        # the worker imports this very package, wherever it was imported from here
        package_root = str(Path(__file__).resolve().parents[2])
        env["PYTHONPATH"] = os.pathsep.join(
            p for p in (package_root, env.get("PYTHONPATH", "")) if p
        )
        try:
            self._process = subprocess.Popen(
                [sys.executable, "-m", "sumo_rl_drive.sim.worker_main", str(fd)],
                pass_fds=(fd,),
                stdin=subprocess.DEVNULL,
                env=env,
            )
        finally:
            os.close(fd)
        self.timeout = timeout
        self.closed = False

    @property
    def pid(self) -> int | None:
        return self._process.pid

    def alive(self) -> bool:
        return self._process.poll() is None

    def _exit_code(self, wait: float) -> int | None:
        try:
            return self._process.wait(timeout=wait)
        except subprocess.TimeoutExpired:
            return None

    def request(self, path: str, args: tuple[Any, ...], kwargs: dict[str, Any]) -> Any:
        if self.closed:
            raise WorkerError("the simulation worker is closed")
        try:
            self._conn.send((path, args, kwargs))
            if not self._conn.poll(self.timeout):
                self.kill()
                raise WorkerError(f"simulation worker did not answer {path!r} in {self.timeout} s")
            status, payload = self._conn.recv()
        except (EOFError, BrokenPipeError, ConnectionResetError) as exc:
            code = self._exit_code(2.0)
            self.closed = True
            raise WorkerError(f"simulation worker died during {path!r} (exit code {code})") from exc
        if status == "ok":
            return payload
        error, tb = payload
        if isinstance(error, BaseException):
            error.add_note(f"raised in the simulation worker:\n{tb}")
            raise error
        raise WorkerError(str(error))

    @property
    def proxy(self) -> RemotePath:
        return RemotePath(self, "")

    def close(self) -> None:
        if self.closed:
            return
        try:
            self._conn.send((_CLOSE, (), {}))
            if self._conn.poll(10.0):
                self._conn.recv()
        except (EOFError, BrokenPipeError, OSError):
            pass
        self.closed = True
        if self._exit_code(10.0) is None:
            self.kill()
        self._conn.close()

    def kill(self) -> None:
        self.closed = True
        if self.alive():
            self._process.kill()
            self._exit_code(5.0)
