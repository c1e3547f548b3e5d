"""Scenario files are checked at load time: every range, name and id, with file, key and reason."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import sumo_rl_drive  # noqa: F401  (registers the envs)
from sumo_rl_drive.envs.scenario import ScenarioError, load_scenario, scenario_path
from sumo_rl_drive.envs.spawn import SpawnError
from sumo_rl_drive.errors import SumoRlDriveError

LK = scenario_path("LaneKeeping-v0").read_text()
CC = scenario_path("CruiseControl-v0").read_text()


def _write(tmp: Path, text: str | bytes, name: str = "bad.yaml") -> Path:
    p = tmp / name
    if isinstance(text, bytes):
        p.write_bytes(text)
    else:
        p.write_text(text)
    return p


@pytest.mark.parametrize(
    ("text", "key", "reason"),
    [
        # formerly loaded, then crashed mid-episode in the dynamics (operator precedence)
        (LK.replace("range: [0.1, 0.5]", "range: [0.1, 5.0]"), "throttle", "must lie in [-1, 1]"),
        (LK.replace("range: [0.1, 0.5]", "range: [-3.0, 0.5]"), "throttle", "must lie in [-1, 1]"),
        # formerly moved the spawn to another road, in the opposite direction
        (
            LK.replace("lane: bridge_1", "lane: bridge_l"),
            "spawn.lane",
            "unknown lane 'bridge_l' in highway_eight.net.xml; did you mean",
        ),
        # formerly checked only when the env was built, without the file
        (
            LK.replace("observation: lane_keeping", "observation: lane_keping"),
            "observation",
            "unknown observation 'lane_keping'; did you mean 'lane_keeping'",
        ),
        (
            LK.replace("reward: lane_keeping", "reward: lane_keepin"),
            "reward",
            "unknown reward 'lane_keepin'; did you mean 'lane_keeping'",
        ),
        (
            LK.replace("reward: lane_keeping", "reward: cruise_control"),
            "(top level)",
            "reward 'cruise_control' needs a target velocity",
        ),
        (
            LK.replace("observation: lane_keeping", "observation: cruise_control"),
            "(top level)",
            "observation 'cruise_control' holds the target velocity",
        ),
        (
            LK.replace("observation: lane_keeping", "observation: navigation_pixels"),
            "(top level)",
            "holds navigation features: add navigation",
        ),
        (LK.replace("max_offset: 1.62", "max_offset: .nan"), "max_offset", "finite number"),
        (LK.replace("speed_limit: 90.0", "speed_limit: .inf"), "throttle.speed_limit", "finite"),
        (
            LK.replace("network: highway_eight", "network: highway_eigth"),
            "network",
            "network file not found: highway_eigth (bundled maps:",
        ),
        (
            CC.replace("min_length: 1600.0", "min_length: 16000.0"),
            "spawn",
            "is straight for 2610 m only, the task needs 16000 m",
        ),
        (LK.replace("count: 6", "count: many"), "spawn.count", "valid integer"),
        (LK + "colour: red\n", "colour", "unknown key"),
    ],
)
def test_refused_at_load_with_file_key_and_reason(
    tmp_path: Path, text: str, key: str, reason: str
) -> None:
    path = _write(tmp_path, text)
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    message = str(info.value)
    assert message.startswith(f"{path}: invalid scenario:\n"), message
    assert f"\n  {key}: " in message and reason in message, message


def test_files_that_are_not_yaml_text(tmp_path: Path) -> None:
    binary = _write(tmp_path, b"\x89PNG\r\n\x1a\n\x00\x00\xff\xfe", "binary.yaml")
    with pytest.raises(ScenarioError, match=f"{binary}: not a text file"):
        load_scenario(binary)  # formerly UnicodeDecodeError
    twice = _write(tmp_path, LK + "time_limit: 7\n", "twice.yaml")
    with pytest.raises(ScenarioError, match="key 'time_limit' appears twice"):
        load_scenario(twice)


def test_inf_max_offset_is_still_none(tmp_path: Path) -> None:
    assert load_scenario(scenario_path("CruiseControl-v0")).max_offset == float("inf")


def test_a_misspelled_lane_without_a_file_is_refused_too() -> None:
    cfg = load_scenario(scenario_path("LaneKeeping-v0"))
    bad = cfg.model_copy(update={"spawn": cfg.spawn.model_copy(update={"lane": "bridge_l"})})
    with pytest.raises(SpawnError, match="unknown spawn lane 'bridge_l'.*did you mean"):
        gym.make("sumo_rl_drive/LaneKeeping-v0", config=bad)
    assert issubclass(ScenarioError, SumoRlDriveError) and issubclass(SpawnError, SumoRlDriveError)


def test_another_network_still_derives_the_spawn_lane(tmp_path: Path) -> None:
    # network= replaces the scenario's map: its lane ids are not expected there
    from sumo_rl_drive.sim.netfile import networks_dir

    other = networks_dir() / "rural_junctions" / "rural_junctions.net.xml"
    env = gym.make("sumo_rl_drive/LaneKeeping-v0", network=str(other))
    env.reset(seed=0)
    env.step(np.zeros(1, dtype=np.float32))
    env.close()
