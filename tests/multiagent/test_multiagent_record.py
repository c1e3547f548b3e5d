"""A video of a multi-agent episode: one frame per step plus the reset frame, every car in
it."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from sumo_rl_drive.multiagent.record import record_multiagent
from sumo_rl_drive.render import RGB


def test_four_cars_on_video(tmp_path: Path) -> None:
    import imageio.v2 as imageio

    path = record_multiagent(
        "MultiAgentAdaptiveCombinedControl-v0", 4, tmp_path / "v.mp4", steps=12,
        spawns=[0, 1, 2, 3], size=320,
    )  # fmt: skip
    frames = list(imageio.get_reader(str(path)))
    assert len(frames) == 13 and frames[0].shape == (320, 320, 3)
    ego = np.array(RGB.ego, dtype=np.int16)
    reddish = np.abs(frames[-1].astype(np.int16) - ego).sum(axis=2) < 60  # after compression
    assert reddish.sum() > 4 * 3  # the four cars' bodies
