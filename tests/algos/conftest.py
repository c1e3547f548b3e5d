"""Fixtures of the algorithm tests: a tiny ``Dict(image, vector)`` environment (no SUMO).

The environment mimics the pixel tasks' observation layout
(``Dict(image=Box(0, 255, (C, 84, 84), uint8), vector=Box(...))``): a scalar state ``x`` in
``[-1, 1]`` drifts with the action, the image shows a bright vertical bar at a column given by
``x``, the vector holds ``x`` and the previous action. Reward ``-x**2``; episodes are truncated
after ``episode_length`` steps. Discrete (3 actions: left, stay, right) or continuous
(``Box(-1, 1, (1,))``) actions.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
import torch as th
from gymnasium import spaces

IMAGE_SIZE = 84
_HERE = Path(__file__).parent


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Skip this folder's ``slow`` tests unless the ``-m`` expression names ``slow``.

    The learning checks take many minutes on two cores; ``pytest -m slow tests/algos`` runs them.
    """
    if "slow" in (config.getoption("markexpr", default="") or ""):
        return
    skip = pytest.mark.skip(reason="slow learning check: run with -m slow")
    for item in items:
        if "slow" in item.keywords and _HERE in Path(str(item.path)).parents:
            item.add_marker(skip)


class TinyDictEnv(gym.Env[dict[str, np.ndarray], Any]):
    """A minimal image + vector environment with discrete or continuous actions."""

    metadata: dict[str, Any] = {"render_modes": []}  # noqa: RUF012

    def __init__(self, continuous: bool, n_channels: int = 1, episode_length: int = 20) -> None:
        super().__init__()
        self.continuous = continuous
        self.episode_length = episode_length
        self.observation_space = spaces.Dict(
            image=spaces.Box(0, 255, (n_channels, IMAGE_SIZE, IMAGE_SIZE), np.uint8),
            vector=spaces.Box(-1.0, 1.0, (2,), np.float32),
        )
        self.action_space: spaces.Space[Any] = (
            spaces.Box(-1.0, 1.0, (1,), np.float32) if continuous else spaces.Discrete(3)
        )
        self._x = 0.0
        self._last_action = 0.0
        self._t = 0

    def _obs(self) -> dict[str, np.ndarray]:
        n_channels = self.observation_space["image"].shape[0]
        image = np.zeros((n_channels, IMAGE_SIZE, IMAGE_SIZE), dtype=np.uint8)
        column = round((self._x + 1.0) / 2.0 * (IMAGE_SIZE - 4))
        image[:, :, column : column + 4] = 255
        vector = np.array([self._x, self._last_action], dtype=np.float32)
        return {"image": image, "vector": vector}

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        super().reset(seed=seed)
        self._x = float(self.np_random.uniform(-1.0, 1.0))
        self._last_action = 0.0
        self._t = 0
        return self._obs(), {}

    def step(self, action: Any) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        if self.continuous:
            push = float(np.clip(np.asarray(action, dtype=np.float32).reshape(-1)[0], -1.0, 1.0))
        else:
            push = float(int(action) - 1)
        self._last_action = push
        self._x = float(np.clip(self._x + 0.2 * push, -1.0, 1.0))
        self._t += 1
        reward = -(self._x**2)
        return self._obs(), reward, False, self._t >= self.episode_length, {}


@pytest.fixture
def make_dict_env() -> Callable[..., TinyDictEnv]:
    """Factory of :class:`TinyDictEnv` instances."""

    def factory(continuous: bool, n_channels: int = 1) -> TinyDictEnv:
        return TinyDictEnv(continuous=continuous, n_channels=n_channels)

    return factory


@pytest.fixture(autouse=True)
def _one_torch_thread() -> Iterator[None]:
    """The machine has two shared cores: run torch on one intra-op thread, then restore."""
    previous = th.get_num_threads()
    th.set_num_threads(1)
    yield
    th.set_num_threads(previous)
