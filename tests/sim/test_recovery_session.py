"""SumoSession in a worker: the typed command surface, the journal and its replay (settings,
derived seeds, commands that raised), and the limits of recovery. Real SUMO workers."""

from __future__ import annotations

import os
import shutil
import signal
from pathlib import Path

import pytest

from sumo_rl_drive.sim import (
    SessionConfig,
    SumoSession,
    TrafficConfig,
    UnknownIdError,
    WorkerError,
    resolve_network,
)
from sumo_rl_drive.sim.errors import RecoveryError
from sumo_rl_drive.sim.protocol import COMMANDS, EngineCommands


def _session(network: str | Path = "rural_junctions", **kw: object) -> SumoSession:
    path = resolve_network(str(network)) if isinstance(network, str) else network
    cfg = SessionConfig(network=path, isolation="process", worker_timeout=2.0, **kw)  # type: ignore[arg-type]
    return SumoSession(cfg, seed=4).start()


def _script(s: SumoSession, kill_at: set[int]) -> list[tuple[str, float, float]]:
    """Tool-style commands: settings, derived seeds, a refused command, raw calls."""
    e = s.engine
    e.configure_traffic(TrafficConfig(density=3.0))
    s.reset(None)  # the seed derived from the session's
    e.run(20)
    with pytest.raises(UnknownIdError):
        e.add_vehicle("v", ["no_such_edge"])  # refused: journalled as raised
    e.add_vehicle("car", ["J12_J22"], speed=5.0)
    for i in range(60):
        if i in kill_at:
            os.kill(s.worker_pid or 0, signal.SIGKILL)
        if i == 30:
            e.configure_traffic(TrafficConfig(density=6.0))  # mid-episode
        if i % 2:
            e.step()
        else:
            e.call("vehicle", "setSpeed", "car", 4.0 + 0.1 * i)
            e.run(1)
    out = []
    for vid in sorted(e.vehicle_ids()):
        x, y = s.call("vehicle", "getPosition", vid)
        out.append((vid, x, y))
    return out


def test_replay_reproduces_settings_derived_seeds_and_refused_commands() -> None:
    with _session() as ref:
        expected = _script(ref, set())
        assert ref.restarts == 0
    with _session() as s:
        got = _script(s, {5, 31, 32})
        assert s.restarts == 3
    assert got == expected and len(expected) > 10


def test_the_worker_answers_only_the_commands() -> None:
    with _session() as s:
        engine = s.engine
        assert not hasattr(engine, "traffic") and not hasattr(engine, "router")
        with pytest.raises(WorkerError, match="no command 'traffic'"):
            s._remote.worker.request("traffic", (), 5.0)  # type: ignore[union-attr]
        assert engine.ping() == "pong"
        with pytest.raises(Exception, match="runs in a worker process"):
            _ = s.local_engine
    assert {"begin_episode", "step_egos", "set_ego_route", "route"} <= COMMANDS
    assert not hasattr(EngineCommands, "traffic")


def test_no_recovery_with_max_restarts_zero() -> None:
    with _session(max_restarts=0) as s:
        s.reset(1)
        s.engine.run(5)
        os.kill(s.worker_pid or 0, signal.SIGKILL)
        with pytest.raises(RecoveryError, match="died during 'run'.*recovery is off"):
            s.engine.run(1)
        with pytest.raises(RecoveryError, match="lost"):
            s.engine.step()  # the episode stays lost
        assert s.restarts == 0


def test_a_worker_that_cannot_start_is_reported(tmp_path: Path) -> None:
    net = tmp_path / "rural.net.xml"
    shutil.copy(resolve_network("rural_junctions"), net)
    with _session(net) as s:
        s.reset(1)
        net.unlink()
        os.kill(s.worker_pid or 0, signal.SIGKILL)
        with pytest.raises(RecoveryError, match="could not start.*rural.net.xml"):
            s.engine.step()


def test_load_commands_get_time_for_big_networks() -> None:
    with _session() as s:
        remote = s._remote
        assert remote is not None and remote.start_seconds > 0
        remote.start_seconds = 7.0  # as if the network took 7 s to load
        assert remote._timeout("begin_episode", ()) == pytest.approx(35.0)
        assert remote._timeout("step_egos", ()) == 2.0


def test_a_sumo_fatal_error_that_recurs_on_replay_loses_the_episode() -> None:
    with _session(max_restarts=1) as s:
        s.reset(1)
        s.engine.run(3)
        s.call("", "close")  # SUMO has no network now: the next step is a fatal error
        with pytest.raises(RecoveryError, match="FatalTraCIError"):
            s.call("", "simulationStep")
        assert s.restarts == 2  # one per try; the replay brings the error back each time
        assert s.reset(2) == 2  # the next episode works
        assert s.engine.run(2).steps == 2


def test_an_episode_too_long_to_journal_is_not_replayed() -> None:
    with _session() as s:
        assert s._remote is not None
        s._remote.journal.limit = 50  # instead of 200,000 commands
        s.engine.configure_traffic(TrafficConfig(density=2.0))
        s.reset(1)
        for _ in range(60):
            s.engine.step()
        os.kill(s.worker_pid or 0, signal.SIGKILL)
        with pytest.raises(RecoveryError, match="longer than 50 commands"):
            s.engine.step()
        s.reset(2)  # a new episode is journalled (and recovered) again
        s.engine.run(5)
        os.kill(s.worker_pid or 0, signal.SIGKILL)
        assert s.engine.run(1).steps == 6
        assert len(s.engine.vehicle_ids()) > 10  # the traffic setting outlived the overflow
