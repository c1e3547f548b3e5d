"""The env API used out of order: a clear error (gymnasium's ResetNeeded), never a crash inside."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest

import sumo_rl_drive  # noqa: F401  (registers the envs)
from sumo_rl_drive.envs.errors import ResetNeededError
from sumo_rl_drive.envs.scenario import scenario_path
from sumo_rl_drive.envs.spawn import SpawnError
from sumo_rl_drive.errors import ConfigError
from sumo_rl_drive.sim import RouteNotFoundError

ZERO = np.zeros(1, dtype=np.float32)


def _lk() -> gym.Env:
    return gym.make("sumo_rl_drive/LaneKeeping-v0").unwrapped


def test_step_before_reset_and_after_close() -> None:
    env = _lk()
    with pytest.raises(ResetNeededError, match="reset\\(\\) was never called"):
        env.step(ZERO)
    assert issubclass(ResetNeededError, gym.error.ResetNeeded)
    env.reset(seed=0)
    env.step(ZERO)
    env.close()
    with pytest.raises(ResetNeededError, match="the env is closed"):
        env.step(ZERO)
    obs, _ = env.reset(seed=0)  # a closed env starts anew
    assert obs.shape == (6,)
    env.step(ZERO)
    env.close()


@pytest.mark.parametrize(
    ("seed", "options", "match"),
    [
        (0, {"spawn": 99}, r"options\['spawn'\] = 99 is not a spawn point index \(0-5\)"),
        (0, {"spawn": -1}, "is not a spawn point index"),
        (0, {"spawn": 1.5}, "is not a spawn point index"),
        (0, {"spawn": True}, "is not a spawn point index"),
        (0, {"spwan": 1}, "unknown reset option.*spwan; known: spawn"),
        (0, ["spawn"], "must be a dict"),
        (-1, None, "a seed is an integer >= 0"),
        ("0", None, "a seed is an integer >= 0"),
    ],
)
def test_a_refused_reset_leaves_the_env_as_it_was(
    seed: object, options: object, match: str
) -> None:
    steer = np.array([0.05], dtype=np.float32)
    env = _lk()
    env.reset(seed=3)
    env.step(steer)
    expected = [env.step(steer)[0] for _ in range(5)]
    env.reset(seed=3)
    env.step(steer)
    with pytest.raises(ConfigError, match=match):
        env.reset(seed=seed, options=options)  # type: ignore[arg-type]
    got = [env.step(steer)[0] for _ in range(5)]  # the episode goes on as if nothing happened
    env.close()
    for a, b in zip(expected, got, strict=True):
        np.testing.assert_array_equal(a, b)


def test_step_after_a_failed_reset_needs_a_reset(tmp_path: Path) -> None:
    # routes of 3-12 km on a map whose routes are shorter: refused when the env is built
    text = (
        scenario_path("Navigation-v0")
        .read_text()
        .replace("min_route_length: 300.0", "min_route_length: 3000.0")
        .replace("max_route_length: 1200.0", "max_route_length: 12000.0")
    )
    (tmp_path / "far.yaml").write_text(text)
    with pytest.raises(SpawnError, match="no start road has a route of 3000-12000 m"):
        gym.make("sumo_rl_drive/Navigation-v0", scenario=str(tmp_path / "far.yaml"))
    # given to the car after that check, they make its reset fail once SUMO has started
    env: Any = gym.make("sumo_rl_drive/Navigation-v0").unwrapped
    nav = env.config.navigation.model_copy(
        update={"min_route_length": 3000.0, "max_route_length": 12000.0}
    )
    env.agent.config = env.config.model_copy(update={"navigation": nav})
    with pytest.raises(RouteNotFoundError, match="no route of 3000-12000 m"):
        env.reset(seed=0)
    with pytest.raises(ResetNeededError, match="the last reset\\(\\) failed"):
        env.step(np.zeros(2, dtype=np.float32))
    env.close()


def test_step_after_termination_needs_a_reset() -> None:
    env = _lk()
    env.reset(seed=1)
    for _ in range(500):
        _, _, term, trunc, _ = env.step(np.array([0.4], dtype=np.float32))
        if term or trunc:
            break
    assert term
    with pytest.raises(ResetNeededError, match="the episode has ended \\(terminated\\)"):
        env.step(ZERO)
    env.reset(seed=1)
    env.step(ZERO)  # a reset cures it
    env.close()


def test_step_after_truncation_needs_a_reset(tmp_path: Path) -> None:
    text = scenario_path("LaneKeeping-v0").read_text().replace("time_limit: 3000", "time_limit: 3")
    (tmp_path / "short.yaml").write_text(text)
    env = gym.make("sumo_rl_drive/LaneKeeping-v0", scenario=str(tmp_path / "short.yaml"))
    env.reset(seed=0)
    truncated = [env.step(ZERO)[3] for _ in range(3)]
    assert truncated == [False, False, True]
    with pytest.raises(ResetNeededError, match="truncated"):
        env.step(ZERO)
    env.close()


def test_a_terminated_navigation_episode_is_not_stepped_on() -> None:
    # formerly: OverflowError (math.ceil(inf) in the waypoints) ~170 steps later
    env: Any = gym.make("sumo_rl_drive/Navigation-v0").unwrapped
    env.reset(seed=0)
    action = np.array([1.0, 0.6], dtype=np.float32)
    for _ in range(400):
        _, _, term, trunc, _ = env.step(action)
        if term or trunc:
            break
    assert term
    for _ in range(3):
        with pytest.raises(ResetNeededError):
            env.step(action)
    env.close()
