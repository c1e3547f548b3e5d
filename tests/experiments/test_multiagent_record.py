"""A video of a multi-agent episode: one frame per step plus the reset frame, showing the
env's scene of every car."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from sumo_rl_drive.experiments.multiagent_record import record_multiagent
from sumo_rl_drive.multiagent import parallel_env
from sumo_rl_drive.multiagent.render import SceneFrame

TASK = "MultiAgentAdaptiveCombinedControl-v0"
imageio = pytest.importorskip("imageio.v2")  # the video extra


def test_four_cars_on_video(tmp_path: Path) -> None:
    spawns = [0, 1, 2, 3]
    path = record_multiagent(TASK, 4, tmp_path / "v.mp4", steps=12, spawns=spawns, size=320)
    frames = [f for f in imageio.get_reader(str(path))]  # list() would ask its len(): inf
    assert len(frames) == 13 and frames[0].shape == (320, 320, 3)
    env = parallel_env(TASK, n_agents=4, render_mode="rgb_array")
    env._scene = SceneFrame(env.road, (320, 320))
    env.reset(seed=0, options={"spawns": spawns})
    scene = env.render().astype(np.float64)
    env.close()
    below = slice(80, None)  # under the overlay box
    error = np.abs(frames[0][below].astype(np.float64) - scene[below]).mean()
    assert error < 6.0  # the reset frame is the env's scene (up to video compression)
    moved = np.abs(frames[-1][below].astype(np.float64) - frames[0][below]).mean()
    assert moved > 0.05  # and the cars drove on
