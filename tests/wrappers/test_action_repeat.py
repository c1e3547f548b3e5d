"""ActionRepeat: argument checks, the same episode as stepping each action k times on the real
env (LaneKeeping-v0 and LaneKeepingPixels-v0), early stop, the env checker, evaluation."""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from gymnasium import spaces
from gymnasium.utils.env_checker import check_env as gym_check_env

import sumo_rl_drive  # noqa: F401  (registers the envs)
from sumo_rl_drive.envs.scenario import scenario_path
from sumo_rl_drive.experiments.evaluation import run_episodes
from sumo_rl_drive.wrappers import ActionRepeat

TIME_LIMIT = 30  # simulation steps per episode in the short scenarios below


def short_env(tmp_path: Path, task: str, time_limit: int = TIME_LIMIT, **kwargs: Any) -> gym.Env:
    """``task`` with its scenario's time limit cut to ``time_limit`` simulation steps."""
    text = scenario_path(task).read_text()
    assert "time_limit: 3000" in text
    path = tmp_path / f"{task}-{time_limit}.yaml"
    path.write_text(text.replace("time_limit: 3000", f"time_limit: {time_limit}"))
    return gym.make(f"sumo_rl_drive/{task}", scenario=str(path), **kwargs)


def actions(n: int, seed: int = 0) -> list[np.ndarray]:
    """``n`` fixed steering actions in [-0.3, 0.3]."""
    rng = np.random.default_rng(seed)
    return [rng.uniform(-0.3, 0.3, size=(1,)).astype(np.float32) for _ in range(n)]


def assert_obs_equal(a: Any, b: Any) -> None:
    if isinstance(a, dict):
        assert a.keys() == b.keys()
        for key in a:
            np.testing.assert_array_equal(a[key], b[key])
    else:
        np.testing.assert_array_equal(a, b)


# ------------------------------------------------------------------ arguments


class CountEnv(gym.Env[np.ndarray, np.int64]):
    """Observation: the step count; reward: the step count; terminated at ``end``."""

    metadata: dict[str, Any] = {"render_modes": []}  # noqa: RUF012

    def __init__(self, end: int = 5, truncate: bool = False) -> None:
        self.observation_space = spaces.Box(0.0, 100.0, (1,), dtype=np.float32)
        self.action_space = spaces.Discrete(2)
        self.end = end
        self.truncate = truncate
        self.t = 0

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        self.t = 0
        return np.zeros(1, dtype=np.float32), {}

    def step(self, action: np.int64) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        if self.t >= self.end:
            raise RuntimeError("stepped after the end of the episode")
        self.t += 1
        done = self.t >= self.end
        obs = np.array([self.t], dtype=np.float32)
        return obs, float(self.t), done and not self.truncate, done and self.truncate, {"t": self.t}


@pytest.mark.parametrize("repeat", [0, -1, 1.0, 2.5, "2", None, True])
def test_bad_repeat_raises(repeat: Any) -> None:
    with pytest.raises(ValueError, match="repeat"):
        ActionRepeat(CountEnv(), repeat=repeat)


def test_numpy_int_and_constructor_args() -> None:
    env = ActionRepeat(CountEnv(), repeat=np.int64(3))  # type: ignore[arg-type]
    assert env.repeat == 3 and type(env.repeat) is int
    assert env._saved_kwargs == {"repeat": 3}


@pytest.mark.parametrize("truncate", [False, True])
def test_stops_early_at_the_end_of_the_episode(truncate: bool) -> None:
    env = ActionRepeat(CountEnv(end=5, truncate=truncate), repeat=3)
    env.reset(seed=0)
    obs, reward, term, trunc, info = env.step(np.int64(0))
    assert (obs[0], reward, term, trunc, info) == (3.0, 1.0 + 2.0 + 3.0, False, False, info)
    assert info == {"t": 3, "sim_steps": 3}
    obs, reward, term, trunc, info = env.step(np.int64(0))  # 2 steps, then the end
    assert obs[0] == 5.0 and reward == 4.0 + 5.0
    assert (term, trunc) == (not truncate, truncate)
    assert info == {"t": 5, "sim_steps": 2}


def test_nested_repeats_count_simulation_steps() -> None:
    env = ActionRepeat(ActionRepeat(CountEnv(end=20), repeat=2), repeat=3)
    env.reset(seed=0)
    obs, reward, *_, info = env.step(np.int64(0))
    assert obs[0] == 6.0 and reward == sum(range(1, 7)) and info["sim_steps"] == 6


# ------------------------------------------------------------------ the real env


def run_wrapped(env: gym.Env, acts: list[np.ndarray], seed: int) -> tuple[Any, ...]:
    """One episode of ``env`` with the actions in turn: (return, sim steps, agent steps, flags,
    last obs, the per-step sim_steps)."""
    env.reset(seed=seed)
    total, sim, per_step = 0.0, 0, []
    term = trunc = False
    obs = None
    for action in acts:
        obs, reward, term, trunc, info = env.step(action)
        total += float(reward)
        per_step.append(info["sim_steps"])
        sim += info["sim_steps"]
        if term or trunc:
            break
    return total, sim, len(per_step), (term, trunc), obs, per_step


def run_repeated(env: gym.Env, acts: list[np.ndarray], k: int, seed: int) -> tuple[Any, ...]:
    """The same episode on the unwrapped env, stepping each action ``k`` times."""
    env.reset(seed=seed)
    total, sim, agent_steps = 0.0, 0, 0
    term = trunc = False
    obs = None
    for action in acts:
        agent_steps += 1
        for _ in range(k):
            obs, reward, term, trunc, _ = env.step(action)
            total += float(reward)
            sim += 1
            if term or trunc:
                break
        if term or trunc:
            break
    return total, sim, agent_steps, (term, trunc), obs


@pytest.mark.parametrize("task", ["LaneKeeping-v0", "LaneKeepingPixels-v0"])
def test_same_episode_as_repeating_each_action(tmp_path: Path, task: str) -> None:
    k = 4  # 30 = 7·4 + 2: the last agent step is cut short by the truncation
    plain = short_env(tmp_path, task)
    wrapped = ActionRepeat(short_env(tmp_path, task), repeat=k)
    try:
        acts = actions(20)
        total, sim, agent_steps, flags, obs, per_step = run_wrapped(wrapped, acts, seed=3)
        ref_total, ref_sim, ref_agent_steps, ref_flags, ref_obs = run_repeated(plain, acts, k, 3)
        assert flags == ref_flags == (False, True)
        assert sim == ref_sim == TIME_LIMIT
        assert agent_steps == ref_agent_steps == 8
        assert per_step == [4] * 7 + [2]
        assert total == pytest.approx(ref_total, rel=1e-12, abs=1e-12)
        assert total > 0.0
        assert_obs_equal(obs, ref_obs)
    finally:
        plain.close()
        wrapped.close()


def test_stops_at_termination_on_the_real_env(tmp_path: Path) -> None:
    k = 7
    hard_left = [np.array([-1.0], dtype=np.float32)] * 200
    plain = short_env(tmp_path, "LaneKeeping-v0", time_limit=3000)
    wrapped = ActionRepeat(short_env(tmp_path, "LaneKeeping-v0", time_limit=3000), repeat=k)
    try:
        total, sim, agent_steps, flags, obs, per_step = run_wrapped(wrapped, hard_left, seed=1)
        ref_total, ref_sim, ref_agent_steps, ref_flags, ref_obs = run_repeated(
            plain, hard_left, k, 1
        )
        assert flags == ref_flags == (True, False)
        assert sim == ref_sim < 200 * k
        assert agent_steps == ref_agent_steps
        assert per_step[:-1] == [k] * (agent_steps - 1)
        assert per_step[-1] == ref_sim - k * (agent_steps - 1)
        assert total == pytest.approx(ref_total, rel=1e-12, abs=1e-12)
        assert_obs_equal(obs, ref_obs)
    finally:
        plain.close()
        wrapped.close()


def test_passes_gymnasium_env_checker(tmp_path: Path) -> None:
    env = ActionRepeat(short_env(tmp_path, "LaneKeepingPixels-v0"), repeat=3)
    try:
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", message=".*different from the unwrapped version.*")
            gym_check_env(env, skip_render_check=True)
    finally:
        env.close()


def test_run_episodes_counts_simulation_steps(tmp_path: Path) -> None:
    def act(_: Any) -> np.ndarray:
        return np.array([0.05], dtype=np.float32)

    seeds = (1000, 1001)
    plain = short_env(tmp_path, "LaneKeeping-v0")
    once = ActionRepeat(short_env(tmp_path, "LaneKeeping-v0"), repeat=1)
    four = ActionRepeat(short_env(tmp_path, "LaneKeeping-v0"), repeat=4)
    try:
        ref = run_episodes(plain, act, seeds)
        same = run_episodes(once, act, seeds)
        repeated = run_episodes(four, act, seeds)
        assert same.mean_reward_per_step == ref.mean_reward_per_step
        assert same.lengths == ref.lengths == [TIME_LIMIT] * 2
        # a constant action: the same episodes, the lengths still in simulation steps
        assert repeated.lengths == [TIME_LIMIT] * 2
        assert repeated.mean_reward_per_step == pytest.approx(ref.mean_reward_per_step, rel=1e-12)
    finally:
        plain.close()
        once.close()
        four.close()
