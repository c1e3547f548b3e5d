"""Waiter: poll a socket for a spin budget before blocking, stop spinning when spins keep
running out, probe now and then; real sockets, a real thread as the other side."""

from __future__ import annotations

import socket
import threading
import time
from multiprocessing.connection import Connection

import pytest

from sumo_rl_drive.common.waiting import MAX_SPIN, MISSES, PROBE, Waiter, usable_cores

# whether a spin catches a message depends on this process getting its core: not beside
# another test process (make test runs these after the parallel part, alone)
pytestmark = pytest.mark.serial


def _pair() -> tuple[Connection, Connection]:
    a, b = socket.socketpair()
    return Connection(a.detach()), Connection(b.detach())


def _send_later(conn: Connection, delay: float) -> threading.Thread:
    thread = threading.Thread(target=lambda: (time.sleep(delay), conn.send_bytes(b"x")))
    thread.start()
    return thread


def test_a_message_already_there_is_seen_at_once_and_counts_no_miss() -> None:
    ours, theirs = _pair()
    waiter = Waiter(ours, spin=0.01)
    theirs.send_bytes(b"x")
    assert waiter.wait(timeout=1.0)
    assert ours.recv_bytes() == b"x"
    assert waiter.misses == 0


def test_a_timeout_without_message_returns_false() -> None:
    ours, _theirs = _pair()
    assert not Waiter(ours, spin=0.001).wait(timeout=0.02)
    assert not Waiter(ours, spin=0.0).wait(timeout=0.02)


def test_spins_that_run_out_stop_the_spinning_and_a_caught_message_resets_the_count() -> None:
    ours, theirs = _pair()
    waiter = Waiter(ours, spin=0.002)
    for _ in range(MISSES):  # each message comes after the spin ran out
        thread = _send_later(theirs, 0.01)
        assert waiter.wait(timeout=5.0)
        ours.recv_bytes()
        thread.join()
    assert waiter.misses == MISSES
    # no spin now (the probe comes every PROBE-th wait): the count stays, the wait still works
    thread = _send_later(theirs, 0.01)
    assert waiter.wait(timeout=5.0)
    ours.recv_bytes()
    thread.join()
    assert waiter.misses in (MISSES, MISSES + 1)
    # a probe that catches its message: spinning again (three probes' time: a probe on a
    # busy machine may be descheduled, which counts as a failed spin)
    for _ in range(3 * PROBE):
        theirs.send_bytes(b"x")
        assert waiter.wait(timeout=5.0)
        ours.recv_bytes()
        if waiter.misses == 0:
            break
    assert waiter.misses == 0


def test_the_spin_grows_to_twice_the_recent_waits() -> None:
    """Another process answers each request after 1.5 ms of work: the waits it measures are at
    least that long, so the budget grows from 0.3 ms to at least 2 ms (twice their average),
    and never past MAX_SPIN. (Whether a given spin then catches its message depends on the
    cores the machine gives both processes: asserted only for a message already there.)"""
    import subprocess
    import sys

    ours, theirs = _pair()
    fd = theirs.fileno()
    code = (
        "import time\n"
        "from multiprocessing.connection import Connection\n"
        f"c = Connection({fd})\n"
        "while c.recv_bytes() == b'go':\n"
        "    end = time.perf_counter() + 0.0015\n"
        "    while time.perf_counter() < end: pass\n"
        "    c.send_bytes(b'x')\n"
    )
    sender = subprocess.Popen([sys.executable, "-c", code], pass_fds=(fd,))
    try:
        waiter = Waiter(ours, spin=0.0003)
        assert waiter.budget == pytest.approx(0.0003)
        budgets = []
        for _ in range(40):
            ours.send_bytes(b"go")
            assert waiter.wait(timeout=5.0)
            assert ours.recv_bytes() == b"x"
            budgets.append(waiter.budget)
        # every wait lasted at least the sender's 1.5 ms: the average of 40 (factor 1/8 each)
        # is within 0.5 % of that floor or above it
        assert waiter.mean_wait > 0.0015 * (1 - 0.875**40) - 1e-9
        assert budgets[-1] >= 2 * 0.0015 * (1 - 0.875**40) - 1e-9
        assert all(b <= MAX_SPIN for b in budgets)
    finally:
        ours.send_bytes(b"stop")
        sender.wait(timeout=10)


def test_a_grown_budget_catches_a_message_that_is_there_and_counts_no_miss() -> None:
    ours, theirs = _pair()
    waiter = Waiter(ours, spin=0.0003)
    waiter.mean_wait = 0.0015  # as after waits of 1.5 ms
    assert waiter.budget == pytest.approx(0.003)
    waiter.misses = 3
    theirs.send_bytes(b"x")
    assert waiter.wait(timeout=1.0)
    assert ours.recv_bytes() == b"x"
    assert waiter.misses == 0


def test_a_closed_other_end_wakes_the_waiter() -> None:
    ours, theirs = _pair()
    theirs.close()
    assert Waiter(ours, spin=0.001).wait(timeout=1.0)


def test_usable_cores_is_at_least_one() -> None:
    assert usable_cores() >= 1


def test_a_spin_that_other_work_on_the_core_starves_counts_as_failed() -> None:
    """Three busy processes share this process's one core: a spin gets about a quarter of it,
    far under MIN_CPU_SHARE, so it counts as failed even though the message came within the
    budget."""
    import os
    import subprocess
    import sys

    before = os.sched_getaffinity(0)
    core = min(before)
    hog = f"import os; os.sched_setaffinity(0, {{{core}}})\nwhile True: pass"
    hogs = [subprocess.Popen([sys.executable, "-c", hog]) for _ in range(3)]
    try:
        time.sleep(0.3)  # the hogs are running
        os.sched_setaffinity(0, {core})
        ours, theirs = _pair()
        waiter = Waiter(ours, spin=0.2)
        thread = _send_later(theirs, 0.08)
        assert waiter.wait(timeout=5.0)  # the message comes within the budget...
        ours.recv_bytes()
        thread.join()
        assert waiter.misses == 1  # ...but the spinner got too little of the core
    finally:
        os.sched_setaffinity(0, before)
        for h in hogs:
            h.kill()
            h.wait()
    # with the core to itself the same wait succeeds (a few tries: other work on this machine
    # may take the core now and then)
    results = []
    for _ in range(3):
        alone = Waiter(ours, spin=0.2)
        thread = _send_later(theirs, 0.02)
        assert alone.wait(timeout=5.0)
        ours.recv_bytes()
        thread.join()
        results.append(alone.misses)
    assert 0 in results
