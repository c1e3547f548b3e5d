"""A run on a scenario file of its own (``train --scenario``): SUMO's race track as a vip, the
run's evaluations, baseline, reloaded policy and video on that map."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import pytest
import sumo
from pydantic import ValidationError

from sumo_rl_drive.cli import main
from sumo_rl_drive.envs.scenario_tools import scenario_template
from sumo_rl_drive.experiments.policy import load_run_policy
from sumo_rl_drive.experiments.record import run_driver
from sumo_rl_drive.experiments.run import RunSpec

RACE_TRACK = Path(os.path.dirname(sumo.__file__)) / "tools/game/racing/spreewaldring.net.xml"


def test_a_run_on_its_own_scenario(tmp_path: Path, capsys: Any) -> None:
    scenario = tmp_path / "track.yaml"
    scenario.write_text(scenario_template("LaneKeeping-v0", RACE_TRACK, "vip"))
    out = tmp_path / "runs"
    code = main(["train", "--task", "LaneKeeping-v0", "--algo", "sac", "--steps", "200",
                 "--eval-every", "200", "--eval-episodes", "1", "--scenario", str(scenario),
                 "--set", "learning_starts=100", "--set", "batch_size=32", "--threads", "1",
                 "--out", str(out), "--no-progress"])  # fmt: skip
    assert code == 0, capsys.readouterr().out
    folder = out / "LaneKeeping-v0" / "sac" / "seed0"
    assert f"scenario: {scenario.resolve()}" in (folder / "config.yaml").read_text()
    result = json.loads((folder / "result.json").read_text())
    assert result["final"]["env_steps"] == 200 and result["baseline"]["episodes"] == 1
    policy = load_run_policy(folder)
    assert policy.env_kwargs() == {"scenario": str(scenario.resolve())}
    env = run_driver(folder).make_env()
    try:
        env.reset(seed=0)
        assert env.unwrapped.config.vehicle_class == "vip"
        assert Path(env.unwrapped.net_path) == RACE_TRACK
    finally:
        env.close()
    # resuming the finished run reports it
    assert main(["train", "--task", "LaneKeeping-v0", "--algo", "sac", "--steps", "200",
                 "--scenario", str(scenario), "--out", str(out), "--resume",
                 "--no-progress"]) == 0  # fmt: skip


def test_a_missing_or_foreign_scenario_is_refused(tmp_path: Path, capsys: Any) -> None:
    with pytest.raises(ValidationError, match="scenario file not found"):
        RunSpec(task="LaneKeeping-v0", scenario=str(tmp_path / "none.yaml"))
    nav = tmp_path / "nav.yaml"
    nav.write_text(scenario_template("Navigation-v0"))
    with pytest.raises(ValidationError, match="is Navigation-v0's, not LaneKeeping-v0's"):
        RunSpec(task="LaneKeeping-v0", scenario=str(nav))
    assert main(["train", "--task", "LaneKeeping-v0", "--scenario", str(nav),
                 "--out", str(tmp_path)]) == 2  # fmt: skip
    assert "is Navigation-v0's, not LaneKeeping-v0's" in capsys.readouterr().out


def test_a_bundled_variant_is_given_by_name() -> None:
    spec = RunSpec(task="AdaptiveNavigation-v0", scenario="AdaptiveNavigation-lights")
    assert spec.scenario is not None
    assert Path(spec.scenario).parts[-2:] == ("variants", "AdaptiveNavigation-lights.yaml")
    with pytest.raises(ValidationError, match="not Navigation-v0's"):
        RunSpec(task="Navigation-v0", scenario="AdaptiveNavigation-lights")
