"""The files of a run folder, ``<out>/<task>/<algo>/seed<S>/``, and how they are written.

========================  ============================================================
file                      content
========================  ============================================================
``config.yaml``           the run settings and the resolved hyperparameters (file +
                          overrides), written when the run starts
``versions.json``         package, git commit, SUMO, torch, SB3, sb3-contrib, Python,
                          platform of every process that trained the run (one entry
                          per start or resume)
``episodes.csv``          one row per training episode (:data:`EPISODE_FIELDS`)
``evaluations.csv``       one row per checkpoint evaluation (:data:`EVALUATION_FIELDS`)
``evaluation_episodes.csv``  one row per evaluation episode (:data:`EVAL_EPISODE_FIELDS`)
``checkpoints/``          ``model_<step>.zip`` every ``eval_every`` steps (with
                          ``vecnormalize_<step>.pkl`` where observations are normalised),
                          the replay buffer of the latest one, and ``state.json`` (the
                          commit point)
``tb/``                   TensorBoard logs
``model.zip``             the final model (and ``vecnormalize.pkl``)
``result.json``           the summary, written last (:class:`RunResult`)
========================  ============================================================

CSV rows are appended and flushed one at a time, so a killed run keeps every row it wrote.
Files that are replaced (``state.json``, checkpoints, ``result.json``) are written to a
temporary name and renamed, so a reader never sees half a file.
"""

from __future__ import annotations

import csv
import json
import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from sumo_rl_drive.errors import SumoRlDriveError


class RunFileError(SumoRlDriveError, ValueError):
    """A file of a run folder that is not as the run writes it (the file and what is wrong)."""


EPISODE_FIELDS: tuple[str, ...] = (
    "episode",
    "env_steps",
    "env_index",
    "return",
    "length",
    "terminated",
    "truncated",
    "success",
    "wall_s",
)
"""Columns of ``episodes.csv``: episode number (from 0), environment steps of the run when it
ended, which of the run's envs it ran in, return, length [steps], how it ended (a navigation
success ends terminated and success), training wall-clock time of the run when it ended [s]."""

EVALUATION_FIELDS: tuple[str, ...] = (
    "env_steps",
    "wall_s",
    "episodes",
    "mean_return",
    "reward_per_step",
    "termination_rate",
    "success_rate",
    "mean_length",
    "eval_s",
)
"""Columns of ``evaluations.csv``: environment steps of the checkpoint, training wall-clock time
at the checkpoint [s] (evaluations excluded), number of episodes, mean return, reward per step
(sum of rewards / sum of lengths), termination rate (failures: terminated, not a success),
success rate, mean length [steps], time the evaluation took [s]."""

EVAL_EPISODE_FIELDS: tuple[str, ...] = (
    "env_steps",
    "seed",
    "return",
    "length",
    "terminated",
    "truncated",
    "success",
)
"""Columns of ``evaluation_episodes.csv``: the checkpoint, the episode's env seed, its
return, length [steps] and how it ended."""


@dataclass(frozen=True)
class RunPaths:
    """The paths of one run folder."""

    root: Path

    @property
    def config(self) -> Path:
        return self.root / "config.yaml"

    @property
    def versions(self) -> Path:
        return self.root / "versions.json"

    @property
    def episodes(self) -> Path:
        return self.root / "episodes.csv"

    @property
    def evaluations(self) -> Path:
        return self.root / "evaluations.csv"

    @property
    def evaluation_episodes(self) -> Path:
        return self.root / "evaluation_episodes.csv"

    @property
    def checkpoints(self) -> Path:
        return self.root / "checkpoints"

    @property
    def state(self) -> Path:
        return self.checkpoints / "state.json"

    @property
    def tensorboard(self) -> Path:
        return self.root / "tb"

    @property
    def model(self) -> Path:
        return self.root / "model.zip"

    @property
    def result(self) -> Path:
        return self.root / "result.json"

    @property
    def discarded(self) -> Path:
        """Rows written after the last checkpoint of a run that was killed and resumed."""
        return self.root / "discarded"

    def checkpoint_model(self, step: int) -> Path:
        return self.checkpoints / f"model_{step}.zip"

    def checkpoint_buffer(self, step: int) -> Path:
        return self.checkpoints / f"replay_buffer_{step}.pkl"

    def checkpoint_normalizer(self, step: int) -> Path:
        """Observation statistics of the checkpoint (runs with ``normalize_observations``)."""
        return self.checkpoints / f"vecnormalize_{step}.pkl"

    @property
    def normalizer(self) -> Path:
        """Observation statistics of the final model (runs with ``normalize_observations``)."""
        return self.root / "vecnormalize.pkl"

    def checkpoint_steps(self) -> list[int]:
        """Environment steps of the saved checkpoint models, ascending."""
        steps = []
        for path in self.checkpoints.glob("model_*.zip"):
            number = path.stem.removeprefix("model_")
            if number.isdigit():
                steps.append(int(number))
        return sorted(steps)


def read_settings(path: Path, error: type[Exception]) -> dict[str, Any]:
    """The mapping of a run's ``config.yaml``, checked to have its ``run`` and
    ``hyperparameters`` sections; anything else raises ``error`` naming the file."""
    import yaml

    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise error(f"{path}: not YAML ({str(exc).splitlines()[0]})") from None
    if not isinstance(data, dict) or not isinstance(data.get("run"), dict):
        raise error(f"{path}: not a run configuration (no 'run' section)")
    if not isinstance(data.get("hyperparameters"), dict):
        raise error(f"{path}: not a run configuration (no 'hyperparameters' section)")
    return data


def run_dir(out: str | os.PathLike[str], task: str, algo: str, seed: int) -> Path:
    """The folder of one run: ``<out>/<task>/<algo>/seed<seed>``."""
    return Path(out) / task / algo / f"seed{seed}"


def atomic_write_text(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file and a rename."""
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w") as handle:
        handle.write(text)
        handle.flush()
        os.fsync(handle.fileno())
    os.replace(tmp, path)


def write_json(path: Path, data: Any) -> None:
    atomic_write_text(path, json.dumps(data, indent=2, sort_keys=False) + "\n")


def _cell(value: Any) -> Any:
    if isinstance(value, bool):
        return int(value)
    if isinstance(value, float):
        return repr(value)
    return value


class CsvLog:
    """A CSV file that rows are appended to, each flushed at once.

    The header is written when the file is new (or empty); an existing file must have the same
    header.
    """

    def __init__(self, path: Path, fields: Sequence[str]) -> None:
        self.path = path
        self.fields = tuple(fields)
        fresh = not path.exists() or path.stat().st_size == 0
        if not fresh:
            with open(path, newline="") as handle:
                header = next(csv.reader(handle), [])
            if tuple(header) != self.fields:
                raise RunFileError(
                    f"{path}: unexpected header {header}; expected {list(self.fields)}"
                )
        self._handle = open(path, "a", newline="")  # noqa: SIM115 - kept open for the run
        self._writer = csv.writer(self._handle)
        if fresh:
            self._writer.writerow(self.fields)
            self._handle.flush()

    def append(self, row: Mapping[str, Any]) -> None:
        self._writer.writerow([_cell(row[name]) for name in self.fields])
        self._handle.flush()

    def close(self) -> None:
        self._handle.close()


def read_csv(path: Path) -> list[dict[str, str]]:
    """The rows of a CSV file as dicts of strings (an absent file: no rows)."""
    if not path.exists():
        return []
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


def split_rows_after(path: Path, step: int, discarded: Path) -> int:
    """Keep the rows of ``path`` whose ``env_steps`` is at most ``step``; move the others to
    ``discarded/<file name>`` (appended). Returns how many rows were moved."""
    if not path.exists():
        return 0
    with open(path, newline="") as handle:
        reader = csv.reader(handle)
        header = next(reader, None)
        rows = list(reader)
    if header is None:
        return 0
    column = header.index("env_steps")
    keep = [row for row in rows if row and int(row[column]) <= step]
    moved = [row for row in rows if row and int(row[column]) > step]
    if not moved:
        return 0
    discarded.mkdir(parents=True, exist_ok=True)
    target = discarded / path.name
    new = not target.exists()
    with open(target, "a", newline="") as handle:
        writer = csv.writer(handle)
        if new:
            writer.writerow(header)
        writer.writerows(moved)
    lines: Iterable[Sequence[str]] = [header, *keep]
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w", newline="") as handle:
        csv.writer(handle).writerows(lines)
    os.replace(tmp, path)
    return len(moved)


__all__ = [
    "EPISODE_FIELDS",
    "EVALUATION_FIELDS",
    "EVAL_EPISODE_FIELDS",
    "CsvLog",
    "RunPaths",
    "atomic_write_text",
    "read_csv",
    "read_settings",
    "run_dir",
    "split_rows_after",
    "write_json",
]
