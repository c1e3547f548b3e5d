"""Our run folders in rl-zoo3's log layout, for its plot scripts.

rl-zoo3's ``plots.plot_train`` reads SB3 Monitor files (``*monitor.csv``) and
``plots.all_plots`` reads ``evaluations.npz`` (EvalCallback's), both from
``<log folder>/<algo>/<env name>_<id>/``, where the env name is the env id with ``/`` as ``-``
(``sumo_rl_drive-LaneKeeping-v0``). Our runner writes ``<runs>/<task>/<algo>/seed<S>/`` with
``episodes.csv`` and ``evaluation_episodes.csv`` (:mod:`sumo_rl_drive.experiments.runfiles`),
which hold the same numbers: :func:`export_run` writes them as
``<out>/<algo>/sumo_rl_drive-<task>_<S>/0.monitor.csv`` and ``evaluations.npz``
(``timesteps``, ``results`` and ``ep_lengths``, one row per checkpoint, one column per
evaluation episode), and nothing else of the run is copied.
"""

from __future__ import annotations

import json
import os
from collections import defaultdict
from pathlib import Path

import numpy as np

from sumo_rl_drive.envs import NAMESPACE
from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.experiments.runfiles import RunPaths, read_csv, read_settings


class ZooExportError(SumoRlDriveError, ValueError):
    """A folder that is not a run folder of ``sumo-rl-drive train`` (the folder and why)."""


def zoo_run_name(task: str, seed: int) -> str:
    """rl-zoo3's folder name of a run: ``sumo_rl_drive-<task>_<seed>``."""
    return f"{NAMESPACE}-{task}_{seed}"


def _write_monitor(paths: RunPaths, folder: Path, env_id: str) -> int:
    rows = read_csv(paths.episodes)
    lines = [json.dumps({"t_start": 0.0, "env_id": env_id}), "r,l,t"]
    lines += [f"{float(r['return'])!r},{int(r['length'])},{float(r['wall_s'])!r}" for r in rows]
    (folder / "0.monitor.csv").write_text("#" + "\n".join(lines) + "\n")
    return len(rows)


def _write_evaluations(paths: RunPaths, folder: Path) -> int:
    by_step: dict[int, list[tuple[int, float, int]]] = defaultdict(list)
    for row in read_csv(paths.evaluation_episodes):
        by_step[int(row["env_steps"])].append(
            (int(row["seed"]), float(row["return"]), int(row["length"]))
        )
    steps = sorted(by_step)
    if steps and len({len(by_step[s]) for s in steps}) != 1:
        raise ZooExportError(f"{paths.root}: checkpoints with different numbers of episodes")
    episodes = [sorted(by_step[s]) for s in steps]  # by seed: the same episode in each column
    np.savez(
        folder / "evaluations.npz",
        timesteps=np.array(steps, dtype=np.int64),
        results=np.array([[e[1] for e in row] for row in episodes], dtype=np.float64),
        ep_lengths=np.array([[e[2] for e in row] for row in episodes], dtype=np.int64),
    )
    return len(steps)


def export_run(run: str | os.PathLike[str], out: str | os.PathLike[str]) -> Path:
    """Write one run folder's episodes and evaluations in rl-zoo3's layout under ``out``.

    Returns:
        The folder written, ``<out>/<algo>/sumo_rl_drive-<task>_<seed>/``.

    Raises:
        ZooExportError: ``run`` holds no ``config.yaml`` of a run.
    """
    paths = RunPaths(Path(run))
    if not paths.config.is_file():
        raise ZooExportError(f"{paths.root}: not a run folder (no config.yaml)")
    spec = read_settings(paths.config, ZooExportError)["run"]
    task, algo, seed = spec["task"], spec["algo"], int(spec["seed"])
    folder = Path(out) / algo / zoo_run_name(task, seed)
    folder.mkdir(parents=True, exist_ok=True)
    _write_monitor(paths, folder, f"{NAMESPACE}/{task}")
    _write_evaluations(paths, folder)
    return folder


def export_runs(runs: str | os.PathLike[str], out: str | os.PathLike[str]) -> list[Path]:
    """:func:`export_run` for every run folder under ``runs`` (any depth); the folders written.

    Raises:
        ZooExportError: no run folder under ``runs``.
    """
    found = sorted(
        p.parent for p in Path(runs).rglob("config.yaml") if (p.parent / "episodes.csv").exists()
    )
    if not found:
        raise ZooExportError(f"{runs}: no run folder (config.yaml with episodes.csv) below it")
    return [export_run(run, out) for run in found]
