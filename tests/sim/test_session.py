"""SumoSession: lifecycle, the one-simulation-per-process rule, clear errors, determinism."""

from __future__ import annotations

import gzip
import shutil
from pathlib import Path

import pytest

from sumo_rl_drive.sim import (
    NetworkFileError,
    SessionConfig,
    SumoSession,
    SumoSessionError,
    TrafficConfig,
    UnknownIdError,
    resolve_network,
)
from sumo_rl_drive.sim.session import inprocess_slot_taken


def test_context_manager_starts_and_closes() -> None:
    with SumoSession("highway_eight", seed=1) as s:
        assert not s.in_worker and inprocess_slot_taken()
        s.engine.run(5)
        assert s.engine.sim_time() == pytest.approx(0.5)
    assert not inprocess_slot_taken()
    with pytest.raises(SumoSessionError, match="not started"):
        _ = s.engine


def test_second_session_runs_in_a_worker_and_leaves_the_first_intact() -> None:
    with SumoSession("highway_eight", seed=1) as a, SumoSession("rural_junctions", seed=2) as b:
        assert not a.in_worker and b.in_worker and b.worker_pid
        a.engine.add_vehicle("car", ["east_1", "east_2"], lane=1, speed=10.0)
        a.engine.run(20)
        b.engine.run(50)
        # each keeps its own network and clock
        assert a.engine.sim_time() == pytest.approx(2.0)
        assert b.engine.sim_time() == pytest.approx(5.0)
        assert "east_1" in a.engine.get_topology().edges
        assert "J00_J01" in b.engine.get_topology().edges
        assert a.engine.vehicle_ids() == ["car"]
        assert b.engine.vehicle_ids() == []
        # errors raised in the worker arrive with their type and message
        with pytest.raises(UnknownIdError, match="unknown edge 'nope'"):
            b.engine.route("J00_J01", "nope")
        b.reset(seed=3)
        assert b.engine.sim_time() == 0.0
        assert a.engine.sim_time() == pytest.approx(2.0)


def test_inprocess_isolation_refuses_a_second_session() -> None:
    with SumoSession("highway_eight") as a:
        cfg = SessionConfig(network=resolve_network("long_straights"), isolation="inprocess")
        with pytest.raises(SumoSessionError, match="already holds libsumo"):
            SumoSession(cfg).start()
        a.engine.step()
        assert a.engine.sim_time() == pytest.approx(0.1)


def test_process_isolation_even_when_free() -> None:
    cfg = SessionConfig(network=resolve_network("long_straights"), isolation="process")
    with SumoSession(cfg) as s:
        assert s.in_worker and not inprocess_slot_taken()
        s.engine.step()


def test_missing_network_file(tmp_path: Path) -> None:
    with pytest.raises(NetworkFileError, match="not found: .*nothing.net.xml"):
        SumoSession(tmp_path / "nothing.net.xml")
    with pytest.raises(NetworkFileError, match="bundled maps"):
        SumoSession("highway_nine")


def test_file_that_is_not_a_network(tmp_path: Path) -> None:
    bad = tmp_path / "routes.net.xml"
    bad.write_text('<?xml version="1.0"?>\n<routes>\n</routes>\n')
    with pytest.raises(NetworkFileError, match=r"routes.net.xml is not a SUMO network.*<routes"):
        SumoSession(bad)
    garbage = tmp_path / "garbage.net.xml.gz"
    garbage.write_bytes(b"not gzip at all")
    with pytest.raises(NetworkFileError, match="cannot read network file .*garbage"):
        SumoSession(garbage)


def test_gzipped_network_loads(tmp_path: Path) -> None:
    src = resolve_network("rural_junctions")
    gz = tmp_path / "rural.net.xml.gz"
    with open(src, "rb") as fin, gzip.open(gz, "wb") as fout:
        shutil.copyfileobj(fin, fout)
    with SumoSession(gz) as s:
        assert "J11_J12" in s.engine.get_topology().edges


def test_unknown_edge_and_lane() -> None:
    with SumoSession("highway_eight") as s:
        with pytest.raises(UnknownIdError, match="unknown edge 'east_9'.*did you mean"):
            s.engine.add_vehicle("v", ["east_9"])
        with pytest.raises(UnknownIdError, match="unknown lane 'east_1_7'"):
            s.engine.add_vehicle("v", ["east_1"], lane=7)


def _trajectory(s: SumoSession, seed: int, steps: int = 300) -> list[tuple[str, float, float]]:
    s.engine.configure_traffic(TrafficConfig(density=2.0))
    s.reset(seed)
    out = []
    for _ in range(steps):
        s.engine.step()
    for vid in s.engine.vehicle_ids():
        x, y = s.call("vehicle", "getPosition", vid)
        out.append((vid, round(x, 6), round(y, 6)))
    return out


def test_reset_is_deterministic_per_seed() -> None:
    with SumoSession("rural_junctions") as s:
        first = _trajectory(s, seed=11)
        other = _trajectory(s, seed=12)
        again = _trajectory(s, seed=11)
    assert first == again
    assert first != other
    assert len(first) > 5


def test_reset_restores_a_clean_state() -> None:
    with SumoSession("highway_eight") as s:
        s.engine.add_vehicle("car", ["east_1"], speed=5.0)
        s.engine.run(30)
        s.reset(1)
        assert s.engine.sim_time() == 0.0
        assert s.engine.vehicle_ids() == []
