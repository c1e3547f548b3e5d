"""``scenario preview``: the scenario drawn before training (real envs, a real PNG)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from sumo_rl_drive.cli import main
from sumo_rl_drive.envs.scenario import scenario_path


def test_preview_draws_the_scenario(tmp_path: Path) -> None:
    """A vector task (its RGB frame beside the map; a navigation scenario with routes,
    targets and traffic is previewed in tests/test_your_own_map.py)."""
    import imageio.v3 as iio

    for task in ("LaneKeeping-v0",):
        out = tmp_path / f"{task}.png"
        assert main(["scenario", "preview", str(scenario_path(task)), "--out", str(out)]) == 0
        picture = iio.imread(out)
        assert picture.ndim == 3 and picture.shape[0] > 400 and picture.shape[1] > 800
        assert len(np.unique(picture.reshape(-1, picture.shape[2]), axis=0)) > 50


def test_preview_marks_flow_entries_and_traffic_lights(tmp_path: Path) -> None:
    import imageio.v3 as iio

    from sumo_rl_drive.envs.scenario import scenario_file

    text = scenario_file("AdaptiveNavigation-lights").read_text()
    text = text.replace("traffic:\n", "traffic:\n  flows: [{edges: [J00_J10], rate: 600}]\n", 1)
    scenario = tmp_path / "lights_flows.yaml"
    scenario.write_text(text)
    out = tmp_path / "lights.png"
    assert main(["scenario", "preview", str(scenario), "--out", str(out)]) == 0
    colours = {tuple(c) for c in iio.imread(out)[..., :3].reshape(-1, 3).tolist()}
    assert (0, 184, 200) in colours  # the flow's entry
    assert (255, 0, 255) in colours  # the lights' stop lines
