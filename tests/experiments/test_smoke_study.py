"""The shipped smoke study end to end, as a user runs it: study -> report -> record.

``train/studies/smoke.yaml`` trains a vector task (CruiseControl-v0) and a pixel task
(LaneKeepingPixels-v0) with sac and dqn over two seeds, each run its own process; the report
aggregates the eight run folders; a video is recorded from one of them. Every output is read
back and checked for its content.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from sumo_rl_drive.cli import main
from sumo_rl_drive.experiments.runfiles import RunPaths, read_csv
from sumo_rl_drive.experiments.study import load_study
from tests.helpers import REPO

SMOKE = REPO / "train" / "studies" / "smoke.yaml"


@pytest.mark.timeout(900)
def test_smoke_study_train_report_record(tmp_path: Path) -> None:
    study = load_study(SMOKE)
    runs = tmp_path / "runs"
    assert main(["study", str(SMOKE), "--workers", "2", "--out", str(runs)]) == 0

    # every run finished, with a checkpoint evaluation at 0, every eval_every, and the end
    finals: dict[tuple[str, str], list[float]] = {}
    for spec in study.runs():
        paths = RunPaths(spec.folder(runs))
        result = json.loads(paths.result.read_text())
        assert result["status"] == "finished" and result["steps"] == spec.steps
        steps = [int(r["env_steps"]) for r in read_csv(paths.evaluations)]
        assert steps == list(range(0, spec.steps + 1, spec.eval_every))
        assert read_csv(paths.episodes), f"{paths.root}: no training episode recorded"
        assert paths.model.is_file() and paths.checkpoint_model(spec.steps).is_file()
        finals.setdefault((spec.task, spec.algo), []).append(result["final"]["reward_per_step"])
    assert len(finals) == 4 and all(len(v) == 2 for v in finals.values())

    # the report: one final-performance row per (task, algorithm) with both seeds; with two
    # seeds the interquartile mean is their mean
    out = tmp_path / "report"
    assert main(["report", str(runs), "--out", str(out), "--reps", "200"]) == 0
    text = (out / "report.md").read_text()
    sections = {part.splitlines()[0]: part for part in text.split("\n## ")[1:]}
    for (task, algo), values in finals.items():
        row = next(line for line in sections[task].splitlines() if line.startswith(f"| {algo} "))
        assert f"{np.mean(values):.3f}" in row, row
    images = re.findall(r"!\[[^\]]*\]\(([^)]+\.png)\)", text)
    assert len(images) >= 8  # learning (steps, time), training, termination for two tasks
    import matplotlib.image as mpimg

    for rel in images:
        pixels = mpimg.imread(out / rel)
        assert pixels.shape[0] > 100 and pixels.std() > 0.01, rel  # drawn, not blank

    # a video of the pixel task's dqn run: its final model drives, with the overlay
    run = RunPaths(runs / "LaneKeepingPixels-v0" / "dqn" / "seed0")
    video = tmp_path / "dqn.mp4"
    assert main(["record", "--run", str(run.root), "--steps", "60", "--out", str(video)]) == 0
    frames = _frames(video)
    assert frames.shape[1:] == (480, 480, 3)
    assert 12 <= len(frames) <= 60 + 1 + 10  # reset frame, steps, the held ending
    assert frames[0].std() > 5.0


def _frames(path: Path) -> np.ndarray:
    import imageio.v2 as imageio

    reader: Any = imageio.get_reader(str(path))
    try:
        # not list(reader): its length is reported as infinite
        return np.stack([frame for frame in reader])
    finally:
        reader.close()
