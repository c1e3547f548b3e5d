"""The aggregated data set of a distillation run (:mod:`sumo_rl_drive.experiments.distill`).

Every step a DAgger iteration collects is one row: the observation the student sees (the
image as ``uint8``, the vector as ``float32``), the controls the car had before the step, the
teacher's absolute action there, the student's label (the teacher's action for a continuous
student, the nearest discrete action for a discrete one), the action that was executed, the
reward, and how the step ended the episode. Consecutive rows of one episode are consecutive
transitions, so a row whose episode went on has its next observation in the row after it; that
is what lets the rows pre-fill a replay buffer for RL fine-tuning.

The set keeps at most ``cap`` rows (the oldest are dropped first) and is saved with
``numpy.savez_compressed`` through a temporary file and a rename.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from sumo_rl_drive.errors import SumoRlDriveError


class DatasetError(SumoRlDriveError, ValueError):
    """A distillation data set file that is not as the run writes it."""


OBS_PREFIX = "obs:"
"""Prefix of the observation arrays' names (``obs:image``, ``obs:vector``; ``obs:`` for a
plain array observation)."""

FIELDS: tuple[str, ...] = (
    "controls",
    "teacher",
    "label",
    "action",
    "reward",
    "terminated",
    "last",
    "student_drove",
    "iteration",
)
"""The arrays of a data set besides the observations: ``controls`` (N, C) float32, the
controls of the car before the step; ``teacher`` (N, C) float32, the teacher's absolute action;
``label`` ((N,) int64 for a discrete student, (N, C) float32 for a continuous one); ``action``,
the action executed (shaped like ``label``); ``reward`` (N,) float32; ``terminated`` (N,) bool,
the step ended the episode by termination; ``last`` (N,) bool, the episode ended or was cut
after the step (its next observation is not the next row's); ``student_drove`` (N,) bool, the
student's action was executed; ``iteration`` (N,) int32, the DAgger iteration of the row."""


def nearest_discrete(table: np.ndarray, controls: np.ndarray, target: np.ndarray) -> int:
    """The discrete (relative-control) action whose result is nearest to ``target``.

    Args:
        table: the increments of each discrete action, (n_actions, C)
            (:attr:`~sumo_rl_drive.envs.actions.ActionSpec.table`).
        controls: the current absolute controls of the controlled channels, (C,).
        target: the absolute controls wanted, (C,).

    Returns:
        The index of the action minimising the Euclidean distance between
        ``clip(controls + increment, -1, 1)`` and ``target`` (the first one on a tie, which in
        the table's order prefers the smaller step down over a step up).
    """
    result = np.clip(np.asarray(controls, np.float64) + table, -1.0, 1.0)
    distance = np.sum((result - np.asarray(target, np.float64)) ** 2, axis=1)
    return int(np.argmin(distance))


def _obs_arrays(obs: Any) -> dict[str, np.ndarray]:
    if isinstance(obs, Mapping):
        return {OBS_PREFIX + str(key): np.asarray(value) for key, value in obs.items()}
    return {OBS_PREFIX: np.asarray(obs)}


class Dataset:
    """The rows of a distillation run, aggregated over its iterations (at most ``cap``)."""

    def __init__(self, cap: int, arrays: Mapping[str, np.ndarray] | None = None) -> None:
        self.cap = cap
        self.arrays: dict[str, np.ndarray] = dict(arrays or {})

    def __len__(self) -> int:
        return 0 if not self.arrays else len(self.arrays["reward"])

    @property
    def obs_keys(self) -> list[str]:
        """The names of the observation arrays."""
        return [name for name in self.arrays if name.startswith(OBS_PREFIX)]

    def observations(self, index: np.ndarray | slice) -> Any:
        """The observations of the rows ``index``, as the env gives them (a dict of batches for
        a Dict observation)."""
        keys = self.obs_keys
        if keys == [OBS_PREFIX]:
            return self.arrays[OBS_PREFIX][index]
        return {name.removeprefix(OBS_PREFIX): self.arrays[name][index] for name in keys}

    def extend(self, rows: Sequence[Mapping[str, Any]]) -> None:
        """Append rows (each: ``obs`` and every name of :data:`FIELDS`); the oldest rows beyond
        the cap are dropped."""
        if not rows:
            return
        new: dict[str, np.ndarray] = {}
        obs = [_obs_arrays(row["obs"]) for row in rows]
        for name in obs[0]:
            new[name] = np.stack([o[name] for o in obs])
        for name in FIELDS:
            new[name] = np.asarray([row[name] for row in rows])
        new["controls"] = new["controls"].astype(np.float32)
        new["teacher"] = new["teacher"].astype(np.float32)
        new["reward"] = new["reward"].astype(np.float32)
        new["iteration"] = new["iteration"].astype(np.int32)
        for name in ("terminated", "last", "student_drove"):
            new[name] = new[name].astype(bool)
        if new["label"].dtype.kind in "iu":
            new["label"] = new["label"].astype(np.int64)
            new["action"] = new["action"].astype(np.int64).reshape(-1)
        else:
            new["label"] = new["label"].astype(np.float32)
            new["action"] = new["action"].astype(np.float32)
        if self.arrays:
            if set(new) != set(self.arrays):
                raise DatasetError(
                    f"rows with arrays {sorted(new)} do not fit the data set's "
                    f"{sorted(self.arrays)}"
                )
            merged = {name: np.concatenate([self.arrays[name], new[name]]) for name in new}
        else:
            merged = new
        self.arrays = {name: array[-self.cap :] for name, array in merged.items()}

    def batches(
        self, batch_size: int, rng: np.random.Generator, balance: float = 0.0
    ) -> Iterator[np.ndarray]:
        """The row indices of one epoch, shuffled by ``rng``, in batches of ``batch_size`` (the
        last one may be smaller); with ``balance`` > 0 drawn (as many, with replacement) with
        the weights of :meth:`label_weights`."""
        if balance > 0.0 and len(self):
            order = rng.choice(len(self), size=len(self), p=self.label_weights(balance))
        else:
            order = rng.permutation(len(self))
        for start in range(0, len(order), batch_size):
            yield order[start : start + batch_size]

    def label_weights(self, balance: float, bins: int = 10) -> np.ndarray:
        """Per row, a sampling probability that makes rare labels common: the inverse
        frequency of the row's label bin, to the power ``balance`` (0: uniform, 1: every bin
        drawn alike). Discrete labels are their own bins; continuous ones are binned per
        channel into ``bins`` equal widths over [-1, 1] (the action range), the bins of the
        channels combined. A lane change or a turn, a few rows among many of straight driving,
        is then seen as often as the straight driving is."""
        labels = self.arrays["label"]
        if labels.dtype.kind in "iu":
            keys = labels.reshape(len(labels), -1)[:, 0].astype(np.int64)
        else:
            cells = np.clip(((labels.reshape(len(labels), -1) + 1.0) / 2.0 * bins), 0, bins - 1)
            cells = cells.astype(np.int64)
            keys = np.zeros(len(labels), dtype=np.int64)
            for c in range(cells.shape[1]):
                keys = keys * bins + cells[:, c]
        _, inverse, counts = np.unique(keys, return_inverse=True, return_counts=True)
        w = counts[inverse].astype(np.float64) ** -balance
        out: np.ndarray = w / w.sum()
        return out

    def transitions(self) -> Iterator[tuple[int, int]]:
        """``(row, next_row)`` of every row whose next observation is known: the episode went
        on (the next row) or was terminated (the row itself: the target ignores it). A row cut
        or truncated after its step has no next observation and is left out."""
        n = len(self)
        last = self.arrays["last"] if self.arrays else np.zeros(0, bool)
        terminated = self.arrays["terminated"] if self.arrays else np.zeros(0, bool)
        for i in range(n):
            if terminated[i]:
                yield i, i
            elif not last[i] and i + 1 < n:
                yield i, i + 1

    def save(self, path: Path, meta: Mapping[str, Any]) -> None:
        """Write the rows and ``meta`` (JSON) to ``path`` (compressed; a temporary file and a
        rename)."""
        tmp = path.with_name(path.name + ".tmp")
        with open(tmp, "wb") as handle:
            arrays = {"__meta__": np.array(json.dumps({"cap": self.cap, **meta})), **self.arrays}
            np.savez_compressed(handle, **arrays)  # type: ignore[arg-type]
        os.replace(tmp, path)

    @classmethod
    def load(cls, path: Path) -> tuple[Dataset, dict[str, Any]]:
        """A data set saved by :meth:`save`, and its ``meta``."""
        try:
            with np.load(path, allow_pickle=False) as data:
                meta = json.loads(str(data["__meta__"]))
                arrays = {name: data[name] for name in data.files if name != "__meta__"}
        except (OSError, KeyError, ValueError) as exc:
            raise DatasetError(f"{path}: not a distillation data set ({exc})") from None
        missing = [name for name in FIELDS if arrays and name not in arrays]
        if missing:
            raise DatasetError(f"{path}: arrays {missing} missing")
        return cls(int(meta.pop("cap")), arrays), meta


__all__ = ["FIELDS", "OBS_PREFIX", "Dataset", "DatasetError", "nearest_discrete"]
