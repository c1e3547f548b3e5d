"""Entry point of a simulation worker: ``python -m sumo_rl_drive.sim.worker_main FD [SPIN]``.

FD is the worker's end of a socket pair inherited from the process that started it
(:class:`sumo_rl_drive.sim.worker.EngineWorker`); SPIN how long it polls for the next command
before it blocks [s] (:mod:`sumo_rl_drive.common.waiting`; default 0).
"""

from __future__ import annotations

import sys
from multiprocessing.connection import Connection

from sumo_rl_drive.sim.worker import serve

if __name__ == "__main__":
    serve(Connection(int(sys.argv[1])), float(sys.argv[2]) if len(sys.argv) > 2 else 0.0)
