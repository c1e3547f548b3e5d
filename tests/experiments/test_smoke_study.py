"""The shipped smoke study end to end, as a user runs it: study -> report -> record.

``train/studies/smoke.yaml`` trains a vector task (CruiseControl-v0) and a pixel task
(LaneKeepingPixels-v0) with sac and dqn over two seeds, each run its own process, and two arms
of one LaneKeepingPixels-v0 sac run each: one on the CPU profile (a tiny frozen encoder
pretrained first) and one DAgger student of the baseline controller; the report aggregates the
eight run folders of the grid, another the student's arm; a video is recorded from one run.
Every output is read back and checked for its content.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from sumo_rl_drive.cli import main
from sumo_rl_drive.experiments.runfiles import RunPaths, read_csv, read_settings
from sumo_rl_drive.experiments.runset import discover_runs
from sumo_rl_drive.experiments.study import load_study
from tests.helpers import REPO

SMOKE = REPO / "train" / "studies" / "smoke.yaml"


@pytest.mark.timeout(900)
def test_smoke_study_train_report_record(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("SUMO_RL_DRIVE_CACHE", str(tmp_path / "cache"))  # the encoder: made here
    study = load_study(SMOKE)
    runs = tmp_path / "runs"
    assert main(["study", str(SMOKE), "--workers", "2", "--out", str(runs)]) == 0
    record = json.loads((runs / ".studies" / "smoke" / "report.json").read_text())
    arms = [(o["arm"], o["status"]) for o in record["outcomes"]]
    assert arms == [(None, "finished")] * 8 + [("cpu-profile", "finished"), ("student", "finished")]

    # the arms: each run in its own runs folder, finished with what its arm asked for
    cpu, student = (r for r in study.all_runs(runs) if r.arm is not None)
    assert cpu.folder == runs / "arms" / "cpu-profile" / "LaneKeepingPixels-v0" / "sac" / "seed0"
    assert student.folder == runs / "arms" / "student" / "LaneKeepingPixels-v0" / "sac" / "seed0"
    for arm in (cpu, student):
        result = json.loads(RunPaths(arm.folder).result.read_text())
        assert result["status"] == "finished" and result["steps"] == arm.spec.steps
        assert arm.log.is_file() and RunPaths(arm.folder).model.is_file()
    encoder = json.loads((cpu.folder / "encoder.json").read_text())  # pretrained, then frozen
    assert encoder["spec"]["frames"] == 300
    assert Path(encoder["file"]).is_relative_to(tmp_path / "cache")
    config = read_settings(RunPaths(cpu.folder).config, ValueError)
    assert Path(config["hyperparameter_file"]).parts[-3:-2] == ("cpu",)
    config = read_settings(RunPaths(student.folder).config, ValueError)
    assert config["distill"]["teacher"] == "baseline" and config["labels"] == 300
    result = json.loads(RunPaths(student.folder).result.read_text())
    assert result["distill"]["teacher"]["kind"] == "baseline"
    steps = [int(r["env_steps"]) for r in read_csv(RunPaths(student.folder).evaluations)]
    assert steps == [300]  # one evaluation per DAgger iteration
    # an arm is a runs folder of its own; the main one passes over the arms without a note
    out = tmp_path / "report-student"
    assert main(["report", str(runs / "arms" / "student"), "--out", str(out), "--reps", "200"]) == 0
    assert "LaneKeepingPixels-v0" in (out / "report.md").read_text()
    main_set = discover_runs(runs)
    assert len(main_set.runs) == 8 and not main_set.notes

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
