"""Waiting for a message from another process without paying the sleep.

On the virtual machines this project is measured on, a process that blocks in ``recv`` lets
its virtual CPU halt, and waking it again costs 50-100 µs: more than a whole step of a task
without other road users (~50 µs). A waiter that expects its message soon therefore first
polls the socket without blocking (each poll a cheap system call, no sleep) for up to a
short spin budget, and only then blocks.

Spinning pays only while the spinning process has a core to itself: a spinner on a core
that another busy process needs steals that process's time. The callers enable it only when
the processes taking part fit the usable cores (:func:`usable_cores`), and :class:`Waiter`
adapts: after ``MISSES`` spins in a row that failed it blocks at once, spinning only every
``PROBE``-th wait to see whether spinning pays again. A spin fails when it runs out (a
learner's gradient steps between env steps, an evaluation env left idle) or when the spinner
got less than ``MIN_CPU_SHARE`` of the CPU while it spun (other work on the cores: the
process it waits for may need that core).
"""

from __future__ import annotations

import os
import select
import time
from multiprocessing.connection import Connection

DEFAULT_SPIN = 300e-6
"""how long a waiter polls before it blocks [s]"""
MISSES = 8
"""spins in a row that ran out before a waiter stops spinning"""
PROBE = 16
"""a waiter that stopped spinning still spins every this many waits"""
MIN_CPU_SHARE = 0.5
"""a spin in which this process ran less than this share of the wall time failed"""
MAX_SPIN = 3e-3
"""the longest a waiter spins, however long its recent waits were [s]"""


def usable_cores() -> int:
    """Cores this process may run on (its CPU affinity), at least 1."""
    try:
        return max(len(os.sched_getaffinity(0)), 1)
    except (AttributeError, OSError):  # pragma: no cover - platforms without affinity
        return max(os.cpu_count() or 1, 1)


class Waiter:
    """Waits for ``conn`` to become readable, polling first for ``spin`` [s] or, when its
    recent waits were longer (a slow env's step), for twice their average (up to
    ``MAX_SPIN``).

    Args:
        conn: the connection to wait on.
        spin: the least spin budget [s]; 0 always blocks at once.
    """

    def __init__(self, conn: Connection, spin: float = DEFAULT_SPIN) -> None:
        self.conn = conn
        self.spin = max(float(spin), 0.0)
        self.misses = 0
        """spins in a row that failed"""
        self.mean_wait = 0.0
        """the recent waits' moving average [s] (each counted up to ``MAX_SPIN``)"""
        self._waits = 0
        # one poll object for the connection's lifetime: Connection.poll builds a selector
        # per call (~3 µs), a registered poll object answers in ~0.3 µs
        self._poller = select.poll()
        self._poller.register(conn.fileno(), select.POLLIN | select.POLLHUP | select.POLLERR)

    @property
    def budget(self) -> float:
        """How long the next spin polls [s]: ``spin``, or twice the recent waits' average
        when that is longer, up to ``MAX_SPIN``."""
        return max(self.spin, min(2.0 * self.mean_wait, MAX_SPIN))

    def wait(self, timeout: float | None = None) -> bool:
        """Wait until a message (or the end of the connection) is there; False if
        ``timeout`` [s] passed first (None: no limit)."""
        start = time.perf_counter()
        poll = self._poller.poll
        self._waits += 1
        if self.spin > 0.0 and (self.misses < MISSES or self._waits % PROBE == 0):
            end = start + self.budget
            clock = time.perf_counter
            cpu = time.thread_time()
            now = start
            while now < end:
                if poll(0):
                    wall = clock() - start
                    # (a catch within 50 µs says nothing about sharing the core)
                    if wall < 50e-6 or time.thread_time() - cpu >= MIN_CPU_SHARE * wall:
                        self.misses = 0
                    else:  # descheduled while spinning: the cores are wanted elsewhere
                        self.misses += 1
                    self._remember(wall)
                    return True
                now = clock()
            self.misses += 1
        left = None if timeout is None else max(timeout - (time.perf_counter() - start), 0.0)
        ready = bool(poll(None if left is None else int(left * 1000.0 + 0.999)))
        if self.spin > 0.0:
            self._remember(time.perf_counter() - start)
        return ready

    def _remember(self, wall: float) -> None:
        self.mean_wait += 0.125 * (min(wall, MAX_SPIN) - self.mean_wait)
