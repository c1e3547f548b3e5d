"""Shared fixtures: real libsumo sessions on the bundled maps."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from sumo_rl_drive.sim import SumoSession


@pytest.fixture
def session_factory() -> Iterator[object]:
    """Open sessions by map name; all are closed after the test."""
    opened: list[SumoSession] = []

    def make(network: str, seed: int = 0, **kw: object) -> SumoSession:
        from sumo_rl_drive.sim import SessionConfig, resolve_network

        cfg = SessionConfig(network=resolve_network(network), **kw)  # type: ignore[arg-type]
        s = SumoSession(cfg, seed=seed).start()
        opened.append(s)
        return s

    yield make
    for s in reversed(opened):
        s.close()
