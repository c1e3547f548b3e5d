"""SUMO refusing a command is a SumoCommandError (the command and SUMO's own message), distinct
from a lost worker, in this process and in a worker process alike."""

from __future__ import annotations

import pytest

from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.sim import SessionConfig, SumoCommandError, SumoSession, resolve_network
from sumo_rl_drive.sim.errors import WorkerError


@pytest.mark.parametrize("isolation", ["inprocess", "process"])
def test_a_refused_command_names_itself_and_sumo_s_reason(isolation: str) -> None:
    config = SessionConfig(network=resolve_network("rural_junctions"), isolation=isolation)
    with SumoSession(config, seed=0) as session:
        session.reset(seed=1)
        with pytest.raises(SumoCommandError) as info:
            session.call("vehicle", "getSpeed", "no_such_vehicle")
        error = info.value
        assert isinstance(error, SumoRlDriveError) and not isinstance(error, WorkerError)
        assert "no_such_vehicle" in error.command and "getSpeed" in str(error)
        assert "no_such_vehicle" in error.sumo_message  # SUMO's own words
        # the simulation is alive and goes on
        assert session.call("simulation", "getTime") == pytest.approx(0.0)
