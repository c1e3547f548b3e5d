"""Our run folders in rl-zoo3's log layout (``sumo-rl-drive zoo export``), read by rl-zoo3's own
plot scripts and by SB3's Monitor reader."""

from __future__ import annotations

import os
import pickle
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("rl_zoo3", reason="the zoo extra is not installed")

from stable_baselines3.common.monitor import load_results

from sumo_rl_drive.cli import main as cli_main
from sumo_rl_drive.experiments.run import RunSpec, train_run
from sumo_rl_drive.experiments.runfiles import RunPaths, read_csv
from sumo_rl_drive.zoo.logs import ZooExportError, export_run, zoo_run_name
from tests.helpers import REPO


@pytest.fixture(scope="module")
def run_folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("runs")
    spec = RunSpec(
        task="CruiseControl-v0",
        algo="dqn",
        seed=2,
        steps=400,
        eval_every=200,
        eval_episodes=2,
        baseline=False,
        torch_threads=1,
        overrides={"learning_starts": 100},
    )
    train_run(spec, out, progress=False)
    return spec.folder(out)


def test_export_holds_the_runs_numbers(run_folder: Path, tmp_path: Path) -> None:
    folder = export_run(run_folder, tmp_path)
    assert folder == tmp_path / "dqn" / zoo_run_name("CruiseControl-v0", 2)
    assert folder.name == "sumo_rl_drive-CruiseControl-v0_2"
    paths = RunPaths(run_folder)
    evaluations = read_csv(paths.evaluations)
    npz = np.load(folder / "evaluations.npz")
    assert npz["timesteps"].tolist() == [int(r["env_steps"]) for r in evaluations] == [0, 200, 400]
    assert npz["results"].shape == npz["ep_lengths"].shape == (3, 2)
    means = [float(r["mean_return"]) for r in evaluations]
    np.testing.assert_allclose(npz["results"].mean(axis=1), means, rtol=1e-9)
    lengths = [float(r["mean_length"]) for r in evaluations]
    np.testing.assert_allclose(npz["ep_lengths"].mean(axis=1), lengths)
    monitor = load_results(str(folder))  # SB3's reader, as rl-zoo3's plot_train uses it
    episodes = read_csv(paths.episodes)
    assert len(monitor) == len(episodes) >= 1
    np.testing.assert_allclose(monitor["r"], [float(e["return"]) for e in episodes])
    assert monitor["l"].tolist() == [int(e["length"]) for e in episodes]


def _zoo_plot(module: str, cwd: Path, *args: str) -> str:
    env = {**os.environ, "PYTHONPATH": str(REPO), "MPLBACKEND": "Agg"}
    proc = subprocess.run(
        [sys.executable, "-m", f"rl_zoo3.plots.{module}", *args],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    return proc.stdout


def test_rl_zoo3_plots_read_the_export(run_folder: Path, tmp_path: Path) -> None:
    assert (
        cli_main(["zoo", "export", str(run_folder.parents[2]), "--out", str(tmp_path / "zl")]) == 0
    )
    out = _zoo_plot(
        "all_plots", tmp_path, "-a", "dqn", "-e", "CruiseControl-v0", "-f", "zl",
        "--no-display", "-o", "results",
    )  # fmt: skip
    assert "Eval not found" not in out
    with (tmp_path / "results.pkl").open("rb") as handle:
        results = pickle.load(handle)
    curve = results["CruiseControl-v0"]["DQN-zl"]
    assert curve["timesteps"].tolist() == [0, 200, 400]
    means = [float(r["mean_return"]) for r in read_csv(RunPaths(run_folder).evaluations)]
    np.testing.assert_allclose(curve["mean"], means, rtol=1e-9)
    out = _zoo_plot(
        "plot_train", tmp_path, "-a", "dqn", "-e", "CruiseControl-v0", "-f", "zl", "-w", "1"
    )
    assert "No data available" not in out


def test_export_refuses_a_folder_that_is_no_run(tmp_path: Path) -> None:
    with pytest.raises(ZooExportError, match="not a run folder"):
        export_run(tmp_path, tmp_path / "out")
    assert cli_main(["zoo", "export", str(tmp_path), "--out", str(tmp_path / "out")]) == 2
