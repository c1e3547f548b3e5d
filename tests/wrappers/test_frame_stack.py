"""FrameStack: declared spaces, oldest-first order, reset filling, env checkers, the real env."""

from __future__ import annotations

import warnings
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from gymnasium import spaces
from gymnasium.utils.env_checker import check_env as gym_check_env
from numpy.typing import NDArray
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import sumo_rl_drive  # noqa: F401  (registers the envs)
from sumo_rl_drive.wrappers import FrameStack

H = W = 36  # SB3's image checks warn below 36 px
VEC_LOW = np.array([-1.0, -2.0, -3.0], dtype=np.float32)
VEC_HIGH = np.array([100.0, 200.0, 300.0], dtype=np.float32)


class StepCountEnv(gym.Env[Any, np.int64]):
    """Deterministic observations that encode the step number t (0 after reset).

    ``kind="dict"``: ``image`` channel c of step t is filled with ``10·t + c`` (uint8) and
    ``vector`` is ``[t, t + 0.1, t + 0.2]``; ``kind="box"``: just that vector. The episode is
    truncated after ``max_steps`` steps. With ``reuse_buffer`` the env writes every observation
    into the same arrays, as some simulators do.
    """

    metadata: dict[str, Any] = {"render_modes": []}  # noqa: RUF012

    def __init__(
        self, kind: str = "dict", channels: int = 1, max_steps: int = 20, reuse_buffer: bool = False
    ) -> None:
        self.kind = kind
        self.channels = channels
        self.max_steps = max_steps
        self.reuse_buffer = reuse_buffer
        vector = spaces.Box(VEC_LOW, VEC_HIGH, dtype=np.float32)
        image = spaces.Box(0, 255, (channels, H, W), dtype=np.uint8)
        self.observation_space = (
            spaces.Dict({"image": image, "vector": vector}) if kind == "dict" else vector
        )
        self.action_space = spaces.Discrete(2)
        self.t = 0
        self._image = np.zeros((channels, H, W), dtype=np.uint8)
        self._vector = np.zeros(3, dtype=np.float32)

    def _obs(self) -> Any:
        image = self._image if self.reuse_buffer else np.empty_like(self._image)
        vector = self._vector if self.reuse_buffer else np.empty_like(self._vector)
        for c in range(self.channels):
            image[c] = 10 * self.t + c
        vector[:] = self.t + np.array([0.0, 0.1, 0.2], dtype=np.float32)
        return {"image": image, "vector": vector} if self.kind == "dict" else vector

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Any, dict[str, Any]]:
        super().reset(seed=seed)
        self.t = 0
        return self._obs(), {"t": self.t}

    def step(self, action: np.int64) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        self.t += 1
        return self._obs(), float(self.t), False, self.t >= self.max_steps, {"t": self.t}


def expected_steps(t: int, k: int) -> list[int]:
    """The step numbers in the stack after step t, oldest first (reset copies step 0)."""
    return [max(t - k + 1 + i, 0) for i in range(k)]


def expected_vector(steps: list[int]) -> NDArray[np.float32]:
    return np.concatenate([s + np.array([0.0, 0.1, 0.2], dtype=np.float32) for s in steps])


def expected_image(steps: list[int], channels: int) -> NDArray[np.uint8]:
    planes = [np.full((H, W), 10 * s + c, dtype=np.uint8) for s in steps for c in range(channels)]
    return np.stack(planes)


# ---------------------------------------------------------------------------- spaces


@pytest.mark.parametrize(("k", "channels"), [(1, 1), (3, 1), (3, 2), (4, 3)])
def test_dict_space_is_declared_exactly(k: int, channels: int) -> None:
    env = FrameStack(StepCountEnv("dict", channels=channels), num_stack=k)
    space = env.observation_space
    assert isinstance(space, spaces.Dict)
    assert list(space.spaces) == ["image", "vector"]
    assert space["image"] == spaces.Box(0, 255, (k * channels, H, W), dtype=np.uint8)
    assert space["vector"] == spaces.Box(
        np.tile(VEC_LOW, k), np.tile(VEC_HIGH, k), dtype=np.float32
    )
    # bounds tiled, e.g. k = 3: low = [-1, -2, -3, -1, -2, -3, -1, -2, -3]
    assert space["vector"].low.tolist() == [-1.0, -2.0, -3.0] * k
    assert space["vector"].high.tolist() == [100.0, 200.0, 300.0] * k


@pytest.mark.parametrize("k", [1, 2, 3])
def test_box_space_is_declared_exactly(k: int) -> None:
    env = FrameStack(StepCountEnv("box"), num_stack=k)
    assert env.observation_space == spaces.Box(
        np.tile(VEC_LOW, k), np.tile(VEC_HIGH, k), dtype=np.float32
    )
    assert env.observation_space.shape == (3 * k,)


def test_default_stacks_three() -> None:
    env = FrameStack(StepCountEnv("dict"))
    assert env.num_stack == 3
    assert env.observation_space["image"].shape == (3, H, W)
    assert env.observation_space["vector"].shape == (9,)


def test_dict_key_order_is_kept() -> None:
    inner = StepCountEnv("dict")
    inner.observation_space = spaces.Dict(
        {"vector": inner.observation_space["vector"], "image": inner.observation_space["image"]},
        sort_keys=False,
    )
    env = FrameStack(inner)
    assert list(env.observation_space.spaces) == ["vector", "image"]
    obs, _ = env.reset(seed=0)
    assert list(obs) == ["vector", "image"]


# ----------------------------------------------------------------- order and reset


@pytest.mark.parametrize(("k", "channels"), [(3, 1), (3, 2), (2, 3), (5, 1)])
def test_dict_stack_order_oldest_first(k: int, channels: int) -> None:
    env = FrameStack(StepCountEnv("dict", channels=channels), num_stack=k)
    obs, info = env.reset(seed=0)
    assert info == {"t": 0}
    # reset: k copies of step 0
    np.testing.assert_array_equal(obs["image"], expected_image([0] * k, channels))
    np.testing.assert_array_equal(obs["vector"], expected_vector([0] * k))
    for t in range(1, 9):
        obs, reward, terminated, truncated, info = env.step(np.int64(0))
        steps = expected_steps(t, k)  # e.g. k = 3, t = 1: [0, 0, 1]; t = 5: [3, 4, 5]
        np.testing.assert_array_equal(obs["image"], expected_image(steps, channels))
        np.testing.assert_array_equal(obs["vector"], expected_vector(steps))
        assert obs in env.observation_space
        assert obs["image"].dtype == np.uint8 and obs["vector"].dtype == np.float32
        # everything else passes through
        assert (reward, terminated, truncated, info) == (float(t), False, False, {"t": t})


@pytest.mark.parametrize("k", [2, 3, 4])
def test_box_stack_order_oldest_first(k: int) -> None:
    env = FrameStack(StepCountEnv("box"), num_stack=k)
    obs, _ = env.reset(seed=0)
    np.testing.assert_array_equal(obs, expected_vector([0] * k))
    for t in range(1, 7):
        obs, *_ = env.step(np.int64(1))
        np.testing.assert_array_equal(obs, expected_vector(expected_steps(t, k)))
        # newest vector last: the final 3 elements are [t, t + 0.1, t + 0.2]
        np.testing.assert_allclose(obs[-3:], [t, t + 0.1, t + 0.2], rtol=0, atol=1e-6)
        assert obs in env.observation_space


def test_reset_refills_the_stack() -> None:
    env = FrameStack(StepCountEnv("dict"), num_stack=3)
    env.reset(seed=0)
    for _ in range(5):
        obs, *_ = env.step(np.int64(0))
    np.testing.assert_array_equal(obs["vector"][::3], [3.0, 4.0, 5.0])
    obs, _ = env.reset()
    np.testing.assert_array_equal(obs["image"], expected_image([0, 0, 0], 1))
    np.testing.assert_array_equal(obs["vector"], expected_vector([0, 0, 0]))
    obs, *_ = env.step(np.int64(0))
    np.testing.assert_array_equal(obs["vector"][::3], [0.0, 0.0, 1.0])


def test_num_stack_one_is_identity() -> None:
    inner = StepCountEnv("dict", channels=2)
    env = FrameStack(inner, num_stack=1)
    assert env.observation_space == inner.observation_space
    obs, _ = env.reset(seed=0)
    for t in range(1, 4):
        obs, *_ = env.step(np.int64(0))
        np.testing.assert_array_equal(obs["image"], expected_image([t], 2))
        np.testing.assert_array_equal(obs["vector"], expected_vector([t]))


def test_env_reusing_its_buffers_does_not_corrupt_the_stack() -> None:
    env = FrameStack(StepCountEnv("dict", reuse_buffer=True), num_stack=3)
    env.reset(seed=0)
    for t in range(1, 5):
        obs, *_ = env.step(np.int64(0))
        steps = expected_steps(t, 3)
        np.testing.assert_array_equal(obs["image"], expected_image(steps, 1))
        np.testing.assert_array_equal(obs["vector"], expected_vector(steps))


def test_returned_observation_is_not_the_stack_itself() -> None:
    env = FrameStack(StepCountEnv("box"), num_stack=3)
    obs, _ = env.reset(seed=0)
    obs[:] = -1.0  # a caller scribbling on its observation
    obs, *_ = env.step(np.int64(0))
    np.testing.assert_array_equal(obs, expected_vector([0, 0, 1]))


def test_observations_are_cast_to_the_declared_dtype() -> None:
    class Float64Env(StepCountEnv):
        def _obs(self) -> Any:
            return np.asarray(super()._obs(), dtype=np.float64)

    env = FrameStack(Float64Env("box"), num_stack=2)
    obs, _ = env.reset(seed=0)
    assert obs.dtype == np.float32
    assert obs in env.observation_space


def test_step_before_reset_raises() -> None:
    env = FrameStack(StepCountEnv("box"))
    with pytest.raises(gym.error.ResetNeeded):
        env.step(np.int64(0))


# --------------------------------------------------------------------- bad input


@pytest.mark.parametrize("k", [0, -1])
def test_num_stack_below_one_rejected(k: int) -> None:
    with pytest.raises(ValueError, match="num_stack"):
        FrameStack(StepCountEnv("box"), num_stack=k)


@pytest.mark.parametrize("k", [2.0, "3", True, None])
def test_num_stack_not_int_rejected(k: Any) -> None:
    with pytest.raises(TypeError, match="num_stack"):
        FrameStack(StepCountEnv("box"), num_stack=k)


@pytest.mark.parametrize(
    "space",
    [
        spaces.Discrete(3),
        spaces.Tuple((spaces.Box(0, 1, (2,)), spaces.Box(0, 1, (2,)))),
        spaces.Dict({"vector": spaces.Box(0, 1, (2,)), "mode": spaces.Discrete(2)}),
    ],
)
def test_unsupported_spaces_rejected(space: spaces.Space[Any]) -> None:
    inner = StepCountEnv("box")
    inner.observation_space = space
    with pytest.raises(TypeError, match="Box"):
        FrameStack(inner)


def test_scalar_box_rejected() -> None:
    inner = StepCountEnv("box")
    inner.observation_space = spaces.Box(0.0, 1.0, shape=())
    with pytest.raises(ValueError, match="axis"):
        FrameStack(inner)


# ------------------------------------------------------------------- env checkers


def _check_quietly(check: Any, env: gym.Env[Any, Any], **kw: Any) -> None:
    """Run an env checker, ignoring only gymnasium's 'this is a wrapper' notice."""
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=".*different from the unwrapped version.*")
        check(env, **kw)


@pytest.mark.parametrize(("kind", "channels"), [("dict", 1), ("dict", 2), ("box", 1)])
def test_gymnasium_and_sb3_env_checkers(kind: str, channels: int) -> None:
    _check_quietly(
        gym_check_env, FrameStack(StepCountEnv(kind, channels=channels)), skip_render_check=True
    )
    _check_quietly(sb3_check_env, FrameStack(StepCountEnv(kind, channels=channels)), warn=True)


def test_wraps_a_made_env_with_time_limit() -> None:
    gym.register("StepCount-v0", entry_point=StepCountEnv, max_episode_steps=4)
    try:
        env = FrameStack(gym.make("StepCount-v0", kind="box"), num_stack=3)
        env.reset(seed=0)
        truncated = False
        steps = 0
        while not truncated:
            obs, _, _, truncated, _ = env.step(np.int64(0))
            steps += 1
        assert steps == 4
        np.testing.assert_array_equal(obs, expected_vector([2, 3, 4]))
        env.close()
    finally:
        gym.registry.pop("StepCount-v0")


# ---------------------------------------------------------------- the real env


class LastObservation(gym.Wrapper[Any, Any, Any, Any]):
    """Remembers the raw observation the inner env returned last."""

    def __init__(self, env: gym.Env[Any, Any]) -> None:
        super().__init__(env)
        self.last: Any = None

    def reset(self, **kwargs: Any) -> tuple[Any, dict[str, Any]]:
        obs, info = self.env.reset(**kwargs)
        self.last = obs
        return obs, info

    def step(self, action: Any) -> tuple[Any, Any, bool, bool, dict[str, Any]]:
        obs, *rest = self.env.step(action)
        self.last = obs
        return (obs, *rest)  # type: ignore[return-value]


def test_lane_keeping_pixels() -> None:
    raw = LastObservation(gym.make("sumo_rl_drive/LaneKeepingPixels-v0"))
    env = FrameStack(raw, num_stack=3)
    try:
        inner_vec = raw.observation_space["vector"]
        assert env.observation_space["image"] == spaces.Box(0, 255, (3, 84, 84), dtype=np.uint8)
        assert env.observation_space["vector"].shape == (9,)
        np.testing.assert_array_equal(
            env.observation_space["vector"].low, np.tile(inner_vec.low, 3)
        )
        np.testing.assert_array_equal(
            env.observation_space["vector"].high, np.tile(inner_vec.high, 3)
        )

        obs, _ = env.reset(seed=0)
        assert obs["image"].shape == (3, 84, 84) and obs["vector"].shape == (9,)
        assert obs in env.observation_space
        for c in range(3):  # reset: three copies of the first view
            np.testing.assert_array_equal(obs["image"][c], raw.last["image"][0])
        np.testing.assert_array_equal(obs["vector"], np.tile(raw.last["vector"], 3))

        action = np.array([0.02], dtype=np.float32)
        for _ in range(4):
            prev = obs
            obs, _, terminated, truncated, _ = env.step(action)
            assert not (terminated or truncated)
            assert obs in env.observation_space
            np.testing.assert_array_equal(obs["image"][2], raw.last["image"][0])
            # the view changes every step, so the checks below do tell the frames apart
            assert not np.array_equal(obs["image"][2], prev["image"][2])
            np.testing.assert_array_equal(obs["image"][:2], prev["image"][1:])
            np.testing.assert_array_equal(obs["vector"][6:], raw.last["vector"])
            np.testing.assert_array_equal(obs["vector"][:6], prev["vector"][3:])
        # the car is moving, so the views and the vectors differ along the stack
        assert not np.array_equal(obs["vector"][:3], obs["vector"][6:])
    finally:
        env.close()


def test_lane_keeping_pixels_env_checkers() -> None:
    env = FrameStack(gym.make("sumo_rl_drive/LaneKeepingPixels-v0"))
    try:
        _check_quietly(gym_check_env, env, skip_render_check=True)
        _check_quietly(sb3_check_env, env, warn=True)
    finally:
        env.close()
