"""The example pictures are written as promised (bench.render: tests/bench/test_render.py)."""

from __future__ import annotations

from pathlib import Path

import cv2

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
