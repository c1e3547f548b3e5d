"""Checkpoints of a run: the model, its replay buffer, and the state that commits them.

A checkpoint at step N is ``checkpoints/model_N.zip`` (SB3's ``save``), the observation
statistics ``checkpoints/vecnormalize_N.pkl`` of a run that normalises observations,
``checkpoints/replay_buffer_N.pkl`` and ``checkpoints/state.json`` naming N, written in that
order; only the state file makes a checkpoint count, so a run killed while writing one resumes
from the one before. The replay buffer is saved without its unfilled part (SB3's own
``save_replay_buffer`` writes the whole preallocated capacity: 1.3 GiB for an empty pixel-task
buffer) and only for the latest checkpoint.
"""

from __future__ import annotations

import copy
import os
import pickle
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
from stable_baselines3.common.buffers import ReplayBuffer

from sumo_rl_drive.experiments.runfiles import RunPaths, write_json

_ARRAYS = ("observations", "next_observations", "actions", "rewards", "dones", "timeouts")


def _filled(buffer: ReplayBuffer) -> int:
    return buffer.buffer_size if buffer.full else buffer.pos


def _map_arrays(value: Any, fn: Any) -> Any:
    if value is None:
        return None
    if isinstance(value, dict):
        return {key: fn(item) for key, item in value.items()}
    return fn(value)


def save_buffer(buffer: ReplayBuffer, path: Path) -> None:
    """Pickle ``buffer`` without its unfilled rows (through a temporary file and a rename)."""
    n = _filled(buffer)
    trimmed = copy.copy(buffer)
    for name in _ARRAYS:
        if hasattr(buffer, name):
            setattr(trimmed, name, _map_arrays(getattr(buffer, name), lambda a: a[:n]))
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "wb") as handle:
        pickle.dump(trimmed, handle, protocol=pickle.HIGHEST_PROTOCOL)
    os.replace(tmp, path)


def load_buffer(path: Path) -> ReplayBuffer:
    """A buffer saved by :func:`save_buffer`, with its full capacity allocated again."""
    with open(path, "rb") as handle:
        buffer: ReplayBuffer = pickle.load(handle)  # our own checkpoint file
    size = buffer.buffer_size

    def grow(array: np.ndarray) -> np.ndarray:
        full = np.zeros((size, *array.shape[1:]), dtype=array.dtype)
        full[: len(array)] = array
        return full

    for name in _ARRAYS:
        if hasattr(buffer, name):
            setattr(buffer, name, _map_arrays(getattr(buffer, name), grow))
    return buffer


@dataclass(frozen=True)
class CheckpointState:
    """What ``checkpoints/state.json`` records of the latest committed checkpoint."""

    env_steps: int
    """Environment steps of the run at the checkpoint."""
    wall_s: float
    """Training wall-clock time of the run at the checkpoint [s] (evaluations excluded)."""
    episodes: int
    """Training episodes finished before the checkpoint."""
    starts: int
    """How many processes have trained the run so far (1 + the number of resumes)."""

    @classmethod
    def read(cls, paths: RunPaths) -> CheckpointState | None:
        import json

        if not paths.state.exists():
            return None
        data = json.loads(paths.state.read_text())
        return cls(**{name: data[name] for name in cls.__dataclass_fields__})


def save_checkpoint(
    model: Any, paths: RunPaths, state: CheckpointState, keep_all: bool = True
) -> None:
    """Save the model and its replay buffer at ``state.env_steps`` and commit them; without
    ``keep_all``, the models of earlier checkpoints are removed once this one is committed."""
    paths.checkpoints.mkdir(parents=True, exist_ok=True)
    step = state.env_steps
    target = paths.checkpoint_model(step)
    tmp = target.with_name(f"tmp_{target.name}")
    model.save(tmp)
    os.replace(tmp, target)
    normalizer = model.get_vec_normalize_env()
    if normalizer is not None:
        normalizer.save(paths.checkpoint_normalizer(step))
    if getattr(model, "replay_buffer", None) is not None:
        save_buffer(model.replay_buffer, paths.checkpoint_buffer(step))
    write_json(paths.state, asdict(state))
    for old in paths.checkpoints.glob("replay_buffer_*.pkl"):
        if old != paths.checkpoint_buffer(step):
            old.unlink()
    if not keep_all:
        for earlier in paths.checkpoint_steps():
            if earlier != step:
                paths.checkpoint_model(earlier).unlink()
                paths.checkpoint_normalizer(earlier).unlink(missing_ok=True)


__all__ = ["CheckpointState", "load_buffer", "save_buffer", "save_checkpoint"]
