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
