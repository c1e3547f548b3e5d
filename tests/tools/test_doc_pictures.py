"""The example pictures and the cost measurement run and produce what they promise."""

from __future__ import annotations

from pathlib import Path

import cv2

from sumo_rl_drive.bench.render import measure_render_cost
from sumo_rl_drive.tools.doc_pictures import write_examples


def test_write_examples(tmp_path: Path) -> None:
    paths = write_examples(tmp_path)
    assert len(paths) == 12
    for path in paths:
        img = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
        assert img is not None
        if path.name.endswith("_obs.png"):
            assert img.shape == (84, 84)
        elif path.name.endswith("_rgb.png"):
            assert img.shape == (480, 480, 3)


def test_measure_render_cost_reports_every_figure() -> None:
    cost = measure_render_cost("long_straights", vehicles=4, repeats=3, frame_repeats=1)
    for key in ("observation_us", "observation_empty_us", "warp_only_us", "frame_us"):
        assert getattr(cost, key) > 0.0
    assert cost.as_dict()["observations_per_s"] == 1e6 / cost.observation_us
    assert cost.vehicles == 4
    assert cost.frame_size == (480, 480)
    assert 0.0 < cost.layer_mb < 100.0
