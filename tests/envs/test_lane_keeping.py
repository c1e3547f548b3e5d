"""LaneKeeping-v0 end to end: API conformance, determinism, termination, bad input, baseline."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import sumo_rl_drive  # noqa: F401  (registers the envs)
from sumo_rl_drive.baselines.steering import StanleyController
from sumo_rl_drive.envs.actions import InvalidActionError

INFO_KEYS = {
    "offset", "heading_error", "speed", "target_speed", "front_distance", "collision",
    "lane_change", "off_road", "instruction", "distance_to_target", "is_success",
}  # fmt: skip


@pytest.mark.parametrize("action_type", ["continuous", "discrete"])
def test_gymnasium_and_sb3_checks(action_type: str) -> None:
    env = gym.make("sumo_rl_drive/LaneKeeping-v0", action_type=action_type)
    try:
        gym_check_env(env.unwrapped, skip_render_check=True)
        sb3_check_env(env.unwrapped, warn=True)
    finally:
        env.close()


def test_spaces_and_info() -> None:
    env = gym.make("sumo_rl_drive/LaneKeeping-v0")
    obs, info = env.reset(seed=0)
    assert env.observation_space.shape == (6,)
    assert env.action_space.shape == (1,)
    assert obs in env.observation_space
    assert set(info) >= INFO_KEYS
    for _ in range(50):
        obs, reward, term, _, info = env.step(env.action_space.sample())
        assert obs in env.observation_space
        assert 0.0 <= reward <= 1.0
        if term:
            break
    env.close()


def _rollout(env: gym.Env, seed: int, actions: np.ndarray) -> list[np.ndarray]:
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for a in actions:
        obs, _, term, trunc, _ = env.step(a)
        out.append(obs)
        if term or trunc:  # stepping on needs a reset
            break
    return out


def test_same_seed_same_trajectory() -> None:
    env = gym.make("sumo_rl_drive/LaneKeeping-v0")
    actions = np.random.default_rng(0).uniform(-0.05, 0.05, size=(120, 1)).astype(np.float32)
    a = _rollout(env, 3, actions)
    b = _rollout(env, 3, actions)
    c = _rollout(env, 4, actions)
    env.close()
    assert all(np.array_equal(x, y) for x, y in zip(a, b, strict=True))
    assert not all(np.array_equal(x, y) for x, y in zip(a, c, strict=True))


def test_large_offset_terminates_with_zero_reward() -> None:
    env = gym.make("sumo_rl_drive/LaneKeeping-v0")
    env.reset(seed=1)
    steps, term, trunc = 0, False, False
    while not term and steps < 500:
        _, reward, term, trunc, info = env.step(np.array([0.4], dtype=np.float32))
        steps += 1
    env.close()
    assert term and not trunc and steps > 5
    assert abs(info["offset"]) > 1.62 or info["collision"] != "none"
    assert reward == 0.0


@pytest.mark.parametrize(
    "action, match",
    [
        (np.array([np.nan], dtype=np.float32), "steer is nan"),
        (np.array([1.5], dtype=np.float32), "outside"),
        (np.array([0.1, 0.2], dtype=np.float32), "shape"),
        ("left", "not numeric"),
    ],
)
def test_bad_actions_raise_and_lose_nothing(action: object, match: str) -> None:
    env = gym.make("sumo_rl_drive/LaneKeeping-v0").unwrapped
    env.reset(seed=0)
    env.step(np.array([0.0], dtype=np.float32))
    before = env.state
    with pytest.raises(InvalidActionError, match=match):
        env.step(action)
    assert env.state is before  # nothing happened
    obs, *_ = env.step(np.array([0.0], dtype=np.float32))  # the episode goes on
    assert obs.shape == (6,)
    env.close()


def test_discrete_relative_control() -> None:
    env = gym.make("sumo_rl_drive/LaneKeeping-v0", action_type="discrete").unwrapped
    env.reset(seed=0)
    assert env.action_space.n == 5
    table = env.action_spec.table[:, 0]
    up = int(np.argmax(table))  # +0.1
    for k in range(3):
        _, _, _, _, info = env.step(up)
        assert info["steer"] == pytest.approx(0.1 * (k + 1))
    with pytest.raises(InvalidActionError, match="not in Discrete"):
        env.step(7)
    env.close()


def test_stanley_baseline_solves_the_task() -> None:
    """Proof the task is well posed: 0 terminations and reward per step >= 0.8 over 5 full
    episodes (15,000 steps)."""
    env = gym.make("sumo_rl_drive/LaneKeeping-v0").unwrapped
    ctl = StanleyController(env.road, env.ego.params)
    per_step = []
    for seed in range(5):
        env.reset(seed=seed)
        ctl.reset()
        total, steps, term, trunc = 0.0, 0, False, False
        while not (term or trunc):
            a = ctl.steer(env.ego.dynamics.state, env.ego.z)
            _, r, term, trunc, _ = env.step(np.array([a], dtype=np.float32))
            total += r
            steps += 1
        assert not term, f"seed {seed}: terminated at step {steps}"
        assert steps == 3000
        per_step.append(total / steps)
    env.close()
    print("Stanley reward per step:", np.round(per_step, 3))
    assert min(per_step) >= 0.8


@pytest.mark.parametrize("action_type", ["continuous", "discrete"])
def test_pixels_checks(action_type: str) -> None:
    env = gym.make(
        "sumo_rl_drive/LaneKeepingPixels-v0", action_type=action_type, render_mode="rgb_array"
    )
    try:
        gym_check_env(env.unwrapped, skip_render_check=True)
        sb3_check_env(env.unwrapped, warn=True)
        obs, _ = env.reset(seed=0)
        assert obs["image"].shape == (1, 84, 84) and obs["image"].dtype == np.uint8
        assert obs["vector"].shape == (3,)
        frame = env.render()
        assert frame.shape == (480, 480, 3) and frame.dtype == np.uint8
    finally:
        env.close()


def test_pixels_show_the_road_and_the_ego() -> None:
    from sumo_rl_drive.render import GRAY

    env = gym.make("sumo_rl_drive/LaneKeepingPixels-v0").unwrapped
    obs, _ = env.reset(seed=0)
    img = obs["image"][0]
    assert (img == GRAY.ego).sum() > 10  # the ego is drawn
    assert (img == GRAY.road).mean() > 0.3  # mostly road ahead
    assert (img == GRAY.marking).sum() > 20  # lane markings
    # the view turns with the car: after steering for a while the picture differs
    for _ in range(40):
        obs, _, term, trunc, _ = env.step(np.array([0.3], dtype=np.float32))
        if term or trunc:  # stepping on needs a reset
            break
    assert not np.array_equal(obs["image"][0], img)
    env.close()
