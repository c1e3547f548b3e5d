"""WorkerEnv: a whole env in a worker process behind gymnasium's API; the same episodes as
the env in this process, its errors with their types, and a killed worker replaced with the
episode replayed."""

from __future__ import annotations

import signal
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import sumo_rl_drive  # noqa: F401  (registers the envs)
from sumo_rl_drive.envs.errors import InvalidActionError, ResetNeededError
from sumo_rl_drive.vector.worker_env import WorkerEnv


def _bytes(obs: Any) -> bytes:
    if isinstance(obs, dict):
        return b"".join(np.asarray(obs[k]).tobytes() for k in sorted(obs))
    return np.asarray(obs).tobytes()


def _steps(env: Any, actions: list[Any], seed: int | None, kill_at: int = -1) -> list[bytes]:
    obs, _ = env.reset(seed=seed)
    out = [_bytes(obs)]
    for i, action in enumerate(actions):
        if i == kill_at:
            env._vec.workers[0].process.send_signal(signal.SIGKILL)
            env._vec.workers[0].process.wait()
        obs, reward, terminated, truncated, info = env.step(action)
        info.pop("sim_restarts", None)
        out.append(
            _bytes(obs) + repr((reward, terminated, truncated, sorted(info.items()))).encode()
        )
        if terminated or truncated:
            obs, _ = env.reset()
            out.append(_bytes(obs))
    return out


def _actions(space: Any, n: int) -> list[Any]:
    space.seed(7)
    return [space.sample() for _ in range(n)]


def _here(task: str, n: int, seed: int) -> tuple[Any, list[Any], list[bytes]]:
    """The task's env in this process: its observation space, ``n`` seeded actions and what
    they give from ``reset(seed=seed)``."""
    here = gym.make(f"sumo_rl_drive/{task}")
    actions = _actions(here.action_space, n)
    try:
        return here.observation_space, actions, _steps(here, actions, seed=seed)
    finally:
        here.close()


@pytest.mark.parametrize(
    ("task", "steps"), [("AdaptiveCruiseControl-v0", 300), ("LaneKeepingPixels-v0", 150)]
)
def test_the_same_episodes_as_the_env_in_this_process(task: str, steps: int) -> None:
    space, actions, expected = _here(task, steps, seed=3)
    remote = WorkerEnv(task)
    try:
        assert remote.observation_space == space
        assert _steps(remote, actions, seed=3) == expected
        assert remote.spec is not None and remote.spec.id == f"sumo_rl_drive/{task}"
        assert remote.get_wrapper_attr("TASK") == task
    finally:
        remote.close()


def test_a_killed_worker_is_replaced_and_the_episode_goes_on_as_if_nothing_happened() -> None:
    task = "AdaptiveCruiseControl-v0"
    _, actions, expected = _here(task, 120, seed=11)
    remote = WorkerEnv(task)
    try:
        assert _steps(remote, actions, seed=11, kill_at=70) == expected
        assert remote.restarts == 1
    finally:
        remote.close()


def test_an_unseeded_first_reset_is_replayed_from_the_seed_it_was_given() -> None:
    remote = WorkerEnv("AdaptiveCruiseControl-v0")
    try:
        actions = _actions(remote.action_space, 60)
        undisturbed = _steps(remote, actions, seed=None)
        first_seed = remote._journal[0][1][0]
        assert isinstance(first_seed, int)
        again = WorkerEnv("AdaptiveCruiseControl-v0")
        try:
            assert _steps(again, actions, seed=first_seed) == undisturbed
        finally:
            again.close()
    finally:
        remote.close()


def test_errors_keep_their_type_and_leave_the_env_as_it_was() -> None:
    remote = WorkerEnv("LaneKeeping-v0")
    try:
        remote.reset(seed=0)
        with pytest.raises(InvalidActionError) as caught:
            remote.step(np.array([np.nan], dtype=np.float32))
        assert isinstance(caught.value, gym.error.InvalidAction)
        obs, *_ = remote.step(np.array([0.1], dtype=np.float32))
    finally:
        remote.close()
    here = gym.make("sumo_rl_drive/LaneKeeping-v0")
    try:
        here.reset(seed=0)
        expected, *_ = here.step(np.array([0.1], dtype=np.float32))
    finally:
        here.close()
    assert _bytes(obs) == _bytes(expected)


def test_gymnasiums_env_checker_passes_and_a_closed_env_says_so() -> None:
    remote = WorkerEnv("CruiseControl-v0")
    try:
        check_env(remote, skip_render_check=True)
    finally:
        remote.close()
    remote.close()  # twice is fine
    with pytest.raises(ResetNeededError, match="closed"):
        remote.step(remote.action_space.sample())
    with pytest.raises(gym.error.ResetNeeded):
        remote.reset(seed=0)


def test_a_training_runs_eval_env_is_a_worker_env_only_for_a_task_with_a_twin() -> None:
    from sumo_rl_drive.experiments.evaluation import make_eval_env

    twin = make_eval_env("AdaptiveCruiseControl-v0", in_worker=None)
    solo = make_eval_env("LaneKeeping-v0", in_worker=None)
    try:
        assert isinstance(twin, WorkerEnv)
        assert not isinstance(solo, WorkerEnv)
    finally:
        twin.close()
        solo.close()
