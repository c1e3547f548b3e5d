"""Entry point of a simulation worker: ``python -m sumo_rl_drive.sim.worker_main FD``.

FD is the worker's end of a socket pair inherited from the process that started it
(:class:`sumo_rl_drive.sim.worker.EngineWorker`).
"""

from __future__ import annotations

import sys
from multiprocessing.connection import Connection

from sumo_rl_drive.sim.worker import serve

if __name__ == "__main__":
    serve(Connection(int(sys.argv[1])))
