"""The network report (``networks check``, ``report.md``): each task it refuses is refused when
its env is built, with exactly the report's reason; each task it serves builds and steps."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import gymnasium as gym
import pytest
import sumo

from sumo_rl_drive.cli import main
from sumo_rl_drive.envs import ENVS, env_id
from sumo_rl_drive.envs.serves import bundled_tasks, check_network, render_report
from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.multiagent import MULTIAGENT_ENVS
from tests.helpers.networks import build
from tests.helpers.serving import agrees

RACE_TRACK = Path(os.path.dirname(sumo.__file__)) / "tools/game/racing/spreewaldring.net.xml"


def test_every_bundled_task_is_checked() -> None:
    assert bundled_tasks() == sorted(set(ENVS) | set(MULTIAGENT_ENVS))


def test_rural_junctions_serves_all_but_the_cruise_tasks_which_are_refused_as_reported() -> None:
    served = agrees("rural_junctions", "passenger", 20)
    assert {t for t, ok in served.items() if not ok} == {
        "CruiseControl-v0", "AdaptiveCruiseControl-v0"}  # fmt: skip
    report = check_network("rural_junctions")
    assert report.facts is not None and report.facts.junctions == 20
    assert report.facts.through_roads == report.facts.roads == 60
    assert report.facts.dead_ends == () and report.facts.traffic_lights == 0
    text = render_report(report)
    assert "| CruiseControl-v0 | no | network rural_junctions.net.xml: no straight road long " \
        "enough for this task: the longest is 301 m" in text  # fmt: skip
    assert "a straight road of at least 1600 m" in text


def test_the_race_track_serves_nothing_as_a_passenger_car_and_most_tasks_as_a_vip() -> None:
    passenger = check_network(RACE_TRACK)
    assert passenger.facts is None and "its lanes admit vip" in (passenger.error or "")
    assert not any(v.serves for v in passenger.verdicts)
    with pytest.raises(SumoRlDriveError) as refused:
        gym.make(env_id("LaneKeeping-v0"), network=RACE_TRACK)
    assert str(refused.value) == passenger.verdicts[0].reason
    served = agrees(RACE_TRACK, "vip", 20)
    assert not served["CruiseControl-v0"] and served["LaneKeeping-v0"]
    assert served["Navigation-v0"]


def test_maps_whose_roads_leave_the_area_serve_navigation_from_entries_to_exits(
    tmp_path: Path,
) -> None:
    """SUMO's fkk_in (one junction of Ingolstadt, every road leaving the map; formerly refused
    for navigation) and a 2.4 km country road with both ends leaving the map: no road comes
    back, so navigation starts on a road entering the map and ends on one leaving it."""
    fkk_in = Path(os.path.dirname(sumo.__file__)) / "tools/game/fkk_in/ingolstadt.net.xml.gz"
    for net in (fkk_in, build("osm_long_road", tmp_path)):
        report = check_network(net)
        assert report.facts is not None and report.facts.through_roads == 0
        served = agrees(net, "passenger", steps=20)
        assert served["Navigation-v0"] and served["AdaptiveNavigation-v0"], net
        assert served["MultiAgentAdaptiveNavigation-v0"]


def test_cli_check_prints_and_writes_the_report(tmp_path: Path, capsys: Any) -> None:
    out = tmp_path / "report.md"
    assert main(["networks", "check", "rural_junctions", "--output", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "| LaneKeeping-v0 | yes |" in printed
    assert out.read_text() == render_report(check_network("rural_junctions"))
    assert main(["networks", "check", "rural_junctions", "--vclass", "car"]) == 2
    assert "unknown vehicle class 'car'" in capsys.readouterr().out
