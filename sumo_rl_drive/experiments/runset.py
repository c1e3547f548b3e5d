"""The run folders under one folder, read back for a report (thesis 4.1).

:func:`discover_runs` walks ``<RUNS_DIR>/<task>/<algo>/seed<S>/`` (the layout of
:mod:`sumo_rl_drive.experiments.runfiles`), validates every run folder and loads it into a
:class:`Run`; folders and files that do not belong to the layout are listed in
:attr:`RunSet.notes`, never silently dropped. A run without ``result.json`` is partial (killed or
still running) and keeps the rows it has. Anything that cannot be read is a :class:`ReportError`
naming the folder or file (and line) and what is wrong.

The report over them (tables, figures, ``report.md``) is
:func:`sumo_rl_drive.experiments.report.write_report`.
"""

from __future__ import annotations

import csv
import json
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.experiments.runfiles import (
    EPISODE_FIELDS,
    EVALUATION_FIELDS,
    RunPaths,
    read_settings,
)


class ReportError(SumoRlDriveError, ValueError):
    """Run folders that cannot be reported: the folder or file, and what is wrong (one line)."""


@dataclass(frozen=True)
class Metric:
    """A performance metric (thesis 4.1.2) as it is read from each file."""

    key: str
    """Column of ``evaluations.csv``."""
    label: str
    baseline_key: str
    """Key of ``result.json``'s ``baseline``."""
    per_step: bool
    """Training episodes: return per step (return / length) rather than the return."""
    spec: str
    """Format of a value in the tables."""


METRICS: dict[str, Metric] = {
    "reward_per_step": Metric(
        "reward_per_step", "reward per step", "mean_reward_per_step", True, ".3f"
    ),
    "mean_return": Metric("mean_return", "return", "mean_return", False, ".1f"),
}
"""The metrics a report can be made over (``--metric``)."""

_SEED_FOLDER = re.compile(r"seed(\d+)")
_SEED_LOG = re.compile(r"seed(\d+)\.log")
"""The log a study's runner writes next to a run folder (``seed<S>.log``): known, not a note."""
STUDY_FOLDER = ".studies"
"""Where ``sumo-rl-drive study`` keeps its records inside RUNS_DIR: known, not a task."""
ARMS_FOLDER = "arms"
"""Where a study's arms keep their runs inside RUNS_DIR (``arms/<arm>/<task>/...``): known, not
a task; each arm is reported on its own (``report RUNS_DIR/arms/<arm>``)."""
_RUN_KEYS: dict[str, type] = {
    "task": str,
    "algo": str,
    "seed": int,
    "steps": int,
    "eval_every": int,
    "eval_episodes": int,
}


@dataclass(frozen=True)
class RunConfig:
    """The settings of a run that a report needs (``config.yaml``'s ``run`` section)."""

    task: str
    algo: str
    seed: int
    steps: int
    """Environment steps the run was asked for [steps]."""
    eval_every: int
    """Environment steps between checkpoints [steps]."""
    eval_episodes: int
    eval_seeds: tuple[int, ...]


@dataclass(frozen=True, eq=False)
class Evaluations:
    """``evaluations.csv``: one entry per checkpoint, ordered by environment steps."""

    env_steps: NDArray[np.float64]
    """Environment steps of the checkpoint [steps]."""
    wall_s: NDArray[np.float64]
    """Training wall-clock time at the checkpoint, evaluations excluded [s]."""
    mean_return: NDArray[np.float64]
    reward_per_step: NDArray[np.float64]
    termination_rate: NDArray[np.float64]
    """Fraction of evaluation episodes that failed [0, 1]."""
    success_rate: NDArray[np.float64]
    """Fraction of evaluation episodes that reached the target [0, 1]."""
    mean_length: NDArray[np.float64]
    """Mean evaluation episode length [steps]."""

    def __len__(self) -> int:
        return int(self.env_steps.shape[0])

    def column(self, name: str) -> NDArray[np.float64]:
        return np.asarray(getattr(self, name), dtype=np.float64)


@dataclass(frozen=True, eq=False)
class TrainingEpisodes:
    """``episodes.csv``: one entry per finished training episode, in the order written."""

    env_steps: NDArray[np.float64]
    """Environment steps of the run when the episode ended [steps]."""
    wall_s: NDArray[np.float64]
    """Training wall-clock time when it ended [s]."""
    returns: NDArray[np.float64]
    lengths: NDArray[np.float64]
    """Episode lengths [steps]."""
    terminated: NDArray[np.bool_]
    success: NDArray[np.bool_]

    def __len__(self) -> int:
        return int(self.env_steps.shape[0])

    def values(self, metric: Metric) -> NDArray[np.float64]:
        """The metric of each episode: return per step, or the return."""
        if metric.per_step:
            return np.asarray(self.returns / np.maximum(self.lengths, 1.0), dtype=np.float64)
        return np.asarray(self.returns, dtype=np.float64)


@dataclass(frozen=True)
class Baseline:
    """The task's classical baseline controller on the run's evaluation seeds (``result.json``)."""

    episodes: int
    reward_per_step: float
    mean_return: float
    termination_rate: float
    success_rate: float
    mean_length: float

    def value(self, key: str) -> float:
        return float(getattr(self, key))


@dataclass(frozen=True, eq=False)
class Run:
    """One run folder, read back."""

    folder: Path
    config: RunConfig
    evaluations: Evaluations
    episodes: TrainingEpisodes
    finished: bool
    """``result.json`` exists (else the run is partial: killed or still running)."""
    baseline: Baseline | None
    wall_s: float | None
    """Training wall-clock time of a finished run [s]."""

    @property
    def task(self) -> str:
        return self.config.task

    @property
    def algo(self) -> str:
        return self.config.algo

    @property
    def seed(self) -> int:
        return self.config.seed

    @property
    def steps_reached(self) -> int:
        """Environment steps of the last evaluation (0 without one) [steps]."""
        return int(self.evaluations.env_steps[-1]) if len(self.evaluations) else 0

    @property
    def last_step(self) -> float:
        """The last environment step the files know of (evaluation or episode) [steps]."""
        ends = [self.evaluations.env_steps[-1:], self.episodes.env_steps]
        return float(max((float(np.max(e)) for e in ends if e.size), default=0.0))


@dataclass(frozen=True)
class RunSet:
    """The runs under one folder and the notes on what was not a run."""

    root: Path
    runs: tuple[Run, ...]
    notes: tuple[str, ...]

    def tasks(self) -> list[str]:
        return sorted({run.task for run in self.runs})

    def of_task(self, task: str) -> dict[str, list[Run]]:
        """The runs of a task by algorithm (algorithms and seeds sorted)."""
        out: dict[str, list[Run]] = {}
        for run in sorted(self.runs, key=lambda r: (r.algo, r.seed)):
            if run.task == task:
                out.setdefault(run.algo, []).append(run)
        return out


def _read_table(
    path: Path, fields: Sequence[str], ints: frozenset[str]
) -> dict[str, NDArray[np.float64]]:
    """A run CSV as one float array per column; a wrong header or a bad cell is an error."""
    columns: dict[str, list[float]] = {name: [] for name in fields}
    if not path.exists() or path.stat().st_size == 0:
        return {name: np.zeros(0) for name in fields}
    with open(path, newline="") as handle:
        reader = csv.reader(handle)
        header = next(reader, [])
        if tuple(header) != tuple(fields):
            raise ReportError(
                f"{path}: line 1: header {','.join(header)}; expected {','.join(fields)}"
            )
        for row in reader:
            line = reader.line_num
            if not row:
                continue
            if len(row) != len(fields):
                raise ReportError(f"{path}: line {line}: {len(row)} cells, expected {len(fields)}")
            for name, cell in zip(fields, row, strict=True):
                try:
                    value = int(cell) if name in ints else float(cell)
                except ValueError:
                    kind = "an integer" if name in ints else "a number"
                    raise ReportError(
                        f"{path}: line {line}: column {name!r}: {cell!r} is not {kind}"
                    ) from None
                if not np.isfinite(value):
                    raise ReportError(f"{path}: line {line}: column {name!r}: {cell!r} not finite")
                columns[name].append(float(value))
    return {name: np.asarray(values, dtype=np.float64) for name, values in columns.items()}


_EPISODE_INTS = frozenset(
    {"episode", "env_steps", "env_index", "length", "terminated", "truncated", "success"}
)


def read_episodes(path: Path) -> TrainingEpisodes:
    """``episodes.csv`` (absent or empty: no episodes)."""
    t = _read_table(path, EPISODE_FIELDS, _EPISODE_INTS)
    return TrainingEpisodes(
        t["env_steps"], t["wall_s"], t["return"], t["length"],
        t["terminated"].astype(bool), t["success"].astype(bool),
    )  # fmt: skip


def read_evaluations(path: Path) -> Evaluations:
    """``evaluations.csv`` (absent or empty: no evaluations), ordered by environment steps."""
    t = _read_table(path, EVALUATION_FIELDS, frozenset({"env_steps", "episodes"}))
    order = np.argsort(t["env_steps"], kind="stable")
    names = ("env_steps", "wall_s", "mean_return", "reward_per_step", "termination_rate",
             "success_rate", "mean_length")  # fmt: skip
    return Evaluations(**{name: t[name][order] for name in names})


def read_config(path: Path) -> RunConfig:
    """``config.yaml`` of a run; anything else is a :class:`ReportError`."""
    data = read_settings(path, ReportError)
    run: dict[str, Any] = data["run"]
    for key, kind in _RUN_KEYS.items():
        value = run.get(key)
        if not isinstance(value, kind) or isinstance(value, bool):
            raise ReportError(
                f"{path}: not a run configuration (run.{key} is {value!r}, "
                f"expected {'a string' if kind is str else 'an integer'})"
            )
    seeds = data.get("eval_seeds", [])
    if not isinstance(seeds, list) or not all(isinstance(s, int) for s in seeds):
        raise ReportError(f"{path}: not a run configuration (eval_seeds is {seeds!r})")
    return RunConfig(
        run["task"], run["algo"], run["seed"], run["steps"], run["eval_every"],
        run["eval_episodes"], tuple(seeds),
    )  # fmt: skip


def _read_result(path: Path) -> tuple[Baseline | None, float | None]:
    try:
        data = json.loads(path.read_text())
        base = data["baseline"]
        wall = float(data["wall_s"])
        baseline = None
        if base is not None:
            baseline = Baseline(
                int(base["episodes"]), float(base["mean_reward_per_step"]),
                float(base["mean_return"]), float(base["termination_rate"]),
                float(base["success_rate"]), float(base["mean_length"]),
            )  # fmt: skip
    except (ValueError, KeyError, TypeError) as exc:
        raise ReportError(f"{path}: not a run result ({type(exc).__name__}: {exc})") from None
    return baseline, wall


def read_run(folder: Path) -> Run:
    """One run folder; its ``config.yaml`` must match where it lies (``task/algo/seed<S>``)."""
    paths = RunPaths(folder)
    if not paths.config.is_file():
        raise ReportError(f"{folder}: a run folder without config.yaml")
    config = read_config(paths.config)
    where = (folder.parent.parent.name, folder.parent.name, folder.name)
    if where != (config.task, config.algo, f"seed{config.seed}"):
        raise ReportError(
            f"{paths.config}: a run of {config.task}/{config.algo}/seed{config.seed} "
            f"in the folder {'/'.join(where)}"
        )
    baseline, wall = _read_result(paths.result) if paths.result.exists() else (None, None)
    return Run(
        folder, config, read_evaluations(paths.evaluations), read_episodes(paths.episodes),
        paths.result.exists(), baseline, wall,
    )  # fmt: skip


def _entries(folder: Path) -> list[Path]:
    return sorted(folder.iterdir(), key=lambda p: p.name)


def discover_runs(root: str | Path, skip: Sequence[Path] = ()) -> RunSet:
    """Every run under ``root`` (``<task>/<algo>/seed<S>/``), validated and loaded.

    Args:
        root: the folder of all runs (``sumo-rl-drive train --out``).
        skip: folders to pass over without a note (the report's own output folder); a
            study's records (:data:`STUDY_FOLDER`), its arms (:data:`ARMS_FOLDER`) and run
            logs (``seed<S>.log``) are passed over too.

    Raises:
        ReportError: ``root`` is missing or holds no run; a run folder cannot be read.
    """
    root = Path(root)
    if not root.is_dir():
        raise ReportError(f"{root}: no such folder")
    skipped = {p.resolve() for p in skip}
    notes: list[str] = []
    runs: list[Run] = []
    for task_dir in _entries(root):
        if task_dir.resolve() in skipped or task_dir.name in (STUDY_FOLDER, ARMS_FOLDER):
            continue
        if not task_dir.is_dir():
            notes.append(f"{task_dir}: a file where task folders are expected; skipped")
            continue
        if (task_dir / "report.md").exists():
            notes.append(f"{task_dir}: a report folder, not a task; skipped")
            continue
        algo_dirs = _entries(task_dir)
        if not algo_dirs:
            notes.append(f"{task_dir}: an empty task folder")
        for algo_dir in algo_dirs:
            if not algo_dir.is_dir():
                notes.append(f"{algo_dir}: a file where algorithm folders are expected; skipped")
                continue
            seed_dirs = _entries(algo_dir)
            if not seed_dirs:
                notes.append(f"{algo_dir}: an empty algorithm folder")
            for seed_dir in seed_dirs:
                if seed_dir.is_file() and _SEED_LOG.fullmatch(seed_dir.name):
                    continue
                if not seed_dir.is_dir() or not _SEED_FOLDER.fullmatch(seed_dir.name):
                    what = "folder" if seed_dir.is_dir() else "file"
                    notes.append(f"{seed_dir}: a {what} that is not a seed<S> run folder; skipped")
                    continue
                runs.append(read_run(seed_dir))
    if not runs:
        hint = ""
        if RunPaths(root).config.exists():
            hint = "; it is a run folder itself: pass the folder three levels above it"
        elif any(_SEED_FOLDER.fullmatch(p.name) for p in root.glob("*/*") if p.is_dir()):
            hint = "; it looks like a task folder: pass the folder above it"
        raise ReportError(f"{root}: holds no run (<task>/<algo>/seed<S>/config.yaml){hint}")
    return RunSet(root, tuple(runs), tuple(notes))


__all__ = [
    "ARMS_FOLDER",
    "METRICS",
    "STUDY_FOLDER",
    "Baseline",
    "Evaluations",
    "Metric",
    "ReportError",
    "Run",
    "RunConfig",
    "RunSet",
    "TrainingEpisodes",
    "discover_runs",
    "read_config",
    "read_episodes",
    "read_evaluations",
    "read_run",
]
