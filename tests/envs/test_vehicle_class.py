"""The vehicle class the cars drive as (``vehicle_class``): the race track that ships with SUMO,
whose lanes admit only ``vip``, refused with the reason as a passenger car and driven as a vip;
an unknown class refused with SUMO's list."""

from __future__ import annotations

import os
from pathlib import Path

import gymnasium as gym
import pytest
import sumo
from pydantic import ValidationError

from sumo_rl_drive.baselines import make_baseline
from sumo_rl_drive.envs import env_id
from sumo_rl_drive.road.sumo_map import SumoRoadMap
from sumo_rl_drive.sim.config import SessionConfig
from sumo_rl_drive.sim.errors import NetworkFileError

RACE_TRACK = Path(os.path.dirname(sumo.__file__)) / "tools/game/racing/spreewaldring.net.xml"


def test_a_passenger_car_is_told_which_class_the_lanes_admit() -> None:
    with pytest.raises(NetworkFileError, match="no lane admits the vehicle class 'passenger'; "
                       "its lanes admit vip .*vehicle_class: vip"):  # fmt: skip
        gym.make(env_id("LaneKeeping-v0"), network=RACE_TRACK)
    road = SumoRoadMap.from_network(RACE_TRACK, "vip")
    assert road.vclass == "vip"
    assert sum(not lane.internal for lane in road.lanes.values()) > 20


@pytest.mark.parametrize("task", ["LaneKeeping-v0", "AdaptiveCombinedControl-v0"])
def test_a_vip_drives_the_race_track(task: str) -> None:
    """Every car of the session is a vip: the ego's SUMO twin and the front vehicle, which
    SUMO would not put on a vip-only lane as a passenger car."""
    env = gym.make(env_id(task), network=RACE_TRACK, vehicle_class="vip")
    try:
        assert env.unwrapped.config.vehicle_class == "vip"
        baseline = make_baseline(task)
        env.reset(seed=1)
        baseline.reset(env)
        for _ in range(60):
            _, _, terminated, truncated, info = env.step(baseline.act(env))
            assert not terminated and not truncated, info
        assert info["lane"] in env.unwrapped.road.lanes and info["speed"] > 5.0
        session = env.unwrapped.session
        if session is not None and session.local_engine is not None:
            api = session.local_engine.api
            assert api.vehicletype.getVehicleClass("DEFAULT_VEHTYPE") == "vip"
            for vid in api.vehicle.getIDList():
                assert api.vehicle.getVehicleClass(vid) == "vip"
    finally:
        env.close()


def test_unknown_classes_are_refused_with_sumos_list() -> None:
    with pytest.raises(ValueError, match="unknown vehicle class 'car'; SUMO's classes: .*vip"):
        gym.make(env_id("LaneKeeping-v0"), vehicle_class="car")
    with pytest.raises(ValidationError, match="unknown vehicle class 'lorry'"):
        SessionConfig(network=RACE_TRACK, vehicle_class="lorry")
