"""``scenario new`` and ``scenario check`` on real scenario files and networks."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
import sumo
from pydantic import BaseModel

from sumo_rl_drive.cli import main
from sumo_rl_drive.envs import env_id
from sumo_rl_drive.envs.config import TaskConfig
from sumo_rl_drive.envs.scenario import load_scenario, scenario_path
from sumo_rl_drive.envs.scenario_tools import _model_of, check_scenario, scenario_template
from sumo_rl_drive.envs.serves import bundled_tasks

RACE_TRACK = Path(os.path.dirname(sumo.__file__)) / "tools/game/racing/spreewaldring.net.xml"


def _keys(model: type[BaseModel], prefix: str = "") -> set[str]:
    out = set()
    for name, field in model.model_fields.items():
        out.add(prefix + name)
        sub = _model_of(field.annotation)
        if sub is not None:
            out |= _keys(sub, f"{prefix}{name}.")
    return out


def _written(text: str) -> set[str]:
    """Dotted keys of a template, commented-out ones included."""
    out, stack = set(), []
    for raw in text.splitlines():
        line = (
            raw[2:]
            if raw.startswith("# ") and ":" in raw and not raw[2:].lstrip().startswith("#")
            else raw
        )
        if line.lstrip().startswith("#") or ":" not in line:
            continue
        depth = (len(line) - len(line.lstrip())) // 2
        key = line.strip().split(":")[0]
        stack = [*stack[:depth], key]
        out.add(".".join(stack))
    return out


@pytest.mark.parametrize("task", bundled_tasks())
def test_the_template_holds_every_key_and_loads_as_the_bundled_file(
    task: str, tmp_path: Path
) -> None:
    text = scenario_template(task)
    assert _keys(TaskConfig) <= _written(text)
    path = tmp_path / "s.yaml"
    path.write_text(text)
    assert load_scenario(path) == load_scenario(scenario_path(task))
    assert check_scenario(path).errors == ()
    assert max(len(line) for line in text.splitlines()) <= 100


def test_a_template_on_another_network_derives_the_lane_and_drives(tmp_path: Path) -> None:
    path = tmp_path / "track.yaml"
    assert main(["scenario", "new", "LaneKeeping-v0", "--network", str(RACE_TRACK),
                 "--vclass", "vip", "--out", str(path)]) == 0  # fmt: skip
    config = load_scenario(path)
    assert config.spawn.lane is None and config.vehicle_class == "vip"
    assert main(["scenario", "check", str(path)]) == 0
    env = gym.make(env_id("LaneKeeping-v0"), scenario=path)
    try:
        env.reset(seed=0)
        for _ in range(30):
            env.step(np.zeros(1, np.float32))
    finally:
        env.close()
    assert main(["scenario", "new", "LaneKeeping-v0", "--out", str(path)]) == 2  # exists


def test_check_reports_refusals_with_the_key_and_warns_of_poor_settings(
    tmp_path: Path, capsys: Any
) -> None:
    text = scenario_template("AdaptiveNavigation-v0")
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("  count: 6\n", "  count: many\n", 1))
    result = check_scenario(bad)
    assert (
        len(result.errors) == 1
        and "spawn.count" in result.errors[0]
        and str(bad) in result.errors[0]
    )
    assert main(["scenario", "check", str(bad)]) == 2
    assert "spawn.count" in capsys.readouterr().out
    poor = tmp_path / "poor.yaml"
    poor.write_text(text.replace("time_limit: 3000", "time_limit: 400").replace(
        "  density: 5.0", "  density: 80.0"))  # fmt: skip
    warnings = check_scenario(poor).warnings
    assert any(w.startswith("traffic: 80 vehicles per km") for w in warnings)
    assert any(w.startswith("time_limit: 400 steps") for w in warnings)
    crowded = tmp_path / "crowded.yaml"
    ma = scenario_template("MultiAgentAdaptiveNavigation-v0", RACE_TRACK, "vip")
    crowded.write_text(ma)
    assert any(w.startswith("agents: the ") for w in check_scenario(crowded).warnings)
    lost = tmp_path / "lost.yaml"
    lost.write_text(text.replace("network: rural_junctions", f"network: {RACE_TRACK}"))
    errors = check_scenario(lost).errors
    assert len(errors) == 1 and "network: " in errors[0] and "its lanes admit vip" in errors[0]


def test_unknown_tasks_are_refused(capsys: Any) -> None:
    assert main(["scenario", "new", "Nowhere-v0"]) == 2
    assert "unknown task 'Nowhere-v0'; known: AdaptiveCombinedControl-v0" in capsys.readouterr().out
