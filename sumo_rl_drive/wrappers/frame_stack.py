"""Frame stacking as in the thesis (section 3.4.3): the last ``k`` observations in one.

An image ``Box(0, 255, (C, H, W), uint8)`` becomes ``(k·C, H, W)``: the ``k`` frames are
concatenated along the (first, channel) axis. A vector ``Box((n,))`` becomes ``(k·n,)``: the
``k`` vectors are concatenated. ``Dict`` observations are stacked key by key. The order is
**oldest first, newest last**: in ``(k·C, H, W)`` channels ``[(k-1)·C, k·C)`` are the newest
frame, in ``(k·n,)`` elements ``[(k-1)·n, k·n)`` the newest vector. At reset the stack is
filled with ``k`` copies of the first observation.

Unlike :class:`gymnasium.wrappers.FrameStackObservation`, which adds a new leading axis
(``(k, C, H, W)``), this wrapper keeps the rank of every observation, which is the layout
that the CNN policies (channel-first images) and MLP policies (flat vectors) expect.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Mapping
from typing import Any, SupportsFloat, TypeAlias

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

Observation: TypeAlias = NDArray[Any] | dict[str, NDArray[Any]]


def stacked_box(space: spaces.Space[Any], num_stack: int, name: str) -> spaces.Box:
    """The ``Box`` of ``num_stack`` copies of ``space`` concatenated along axis 0."""
    if not isinstance(space, spaces.Box):
        raise TypeError(f"FrameStack stacks Box spaces, {name} is {space}")
    if len(space.shape) == 0:
        raise ValueError(f"FrameStack needs at least one axis to stack along, {name} is {space}")
    return spaces.Box(
        low=np.concatenate([space.low] * num_stack, axis=0),
        high=np.concatenate([space.high] * num_stack, axis=0),
        dtype=space.dtype,
    )


class FrameStack(
    gym.Wrapper[Observation, Any, Observation, Any],
    gym.utils.RecordConstructorArgs,
):
    """Stack the last ``num_stack`` observations by concatenation along their first axis.

    Supported observation spaces: a ``Box`` with at least one axis (a vector ``(n,)`` or a
    channel-first image ``(C, H, W)``), or a ``Dict`` whose values are such ``Box`` spaces
    (for example ``Dict(image=Box(0, 255, (C, H, W), uint8), vector=Box((n,)))``).
    Stacked shapes: ``(n,) -> (k·n,)`` and ``(C, H, W) -> (k·C, H, W)``, with the bounds
    tiled ``k`` times and the dtype kept. Order: oldest first, newest last. Images must be
    channel-first; a channel-last ``(H, W, C)`` image would be stacked along its height.

    ``step`` before the first ``reset`` raises :class:`gymnasium.error.ResetNeeded`.
    Rewards, ``terminated``, ``truncated`` and ``info`` pass through unchanged. Observations
    are copied into the stack, so an env that reuses its output buffers does not corrupt it.

    Args:
        env: the environment to wrap.
        num_stack: how many observations ``k`` to stack (>= 1; 1 leaves them unchanged).

    Example:
        >>> import gymnasium as gym
        >>> import sumo_rl_drive
        >>> from sumo_rl_drive.wrappers import FrameStack
        >>> env = FrameStack(gym.make("sumo_rl_drive/LaneKeepingPixels-v0"), num_stack=3)
        >>> env.observation_space["image"].shape, env.observation_space["vector"].shape
        ((3, 84, 84), (9,))
    """

    def __init__(self, env: gym.Env[Any, Any], num_stack: int = 3) -> None:
        if isinstance(num_stack, bool) or not isinstance(num_stack, int | np.integer):
            raise TypeError(f"num_stack must be an int, got {num_stack!r}")
        if num_stack < 1:
            raise ValueError(f"num_stack must be >= 1, got {num_stack}")
        gym.utils.RecordConstructorArgs.__init__(self, num_stack=int(num_stack))
        gym.Wrapper.__init__(self, env)

        self.num_stack: int = int(num_stack)
        inner = env.observation_space
        self._is_dict = isinstance(inner, spaces.Dict)
        # Every stacked part by key ("" for a plain Box): its stacked space, its frames.
        parts = inner.spaces if isinstance(inner, spaces.Dict) else {"": inner}
        self._boxes: dict[str, spaces.Box] = {
            key: stacked_box(
                sub, self.num_stack, f"observation_space[{key!r}]" if key else "observation_space"
            )
            for key, sub in parts.items()
        }
        self._frames: dict[str, deque[NDArray[Any]]] = {
            key: deque(maxlen=self.num_stack) for key in self._boxes
        }
        stacked_space: spaces.Space[Any] = (
            spaces.Dict(dict(self._boxes), sort_keys=False) if self._is_dict else self._boxes[""]
        )
        self.observation_space = stacked_space

    def _push(self, obs: Observation, fill: bool = False) -> None:
        """Append a private copy of ``obs`` (cast to the declared dtypes), dropping the oldest;
        with ``fill``, replace the whole stack by ``num_stack`` copies of it."""
        for key, box in self._boxes.items():
            part = obs[key] if isinstance(obs, Mapping) else obs
            frame = np.array(part, dtype=box.dtype, copy=True)
            if fill:
                self._frames[key].clear()
                self._frames[key].extend([frame] * self.num_stack)
            else:
                self._frames[key].append(frame)

    def _stacked(self) -> Observation:
        """The current stack, oldest frame first."""
        arrays = {key: np.concatenate(list(f), axis=0) for key, f in self._frames.items()}
        return arrays if self._is_dict else arrays[""]

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Observation, dict[str, Any]]:
        """Reset the env and fill the stack with ``num_stack`` copies of its first observation."""
        obs, info = self.env.reset(seed=seed, options=options)
        self._push(obs, fill=True)
        return self._stacked(), info

    def step(self, action: Any) -> tuple[Observation, SupportsFloat, bool, bool, dict[str, Any]]:
        """Step the env, push its observation (dropping the oldest) and return the stack.

        Raises:
            gymnasium.error.ResetNeeded: if the wrapper has not been reset yet.
        """
        if any(len(f) < self.num_stack for f in self._frames.values()):
            raise gym.error.ResetNeeded("FrameStack: call reset() before step()")
        obs, reward, terminated, truncated, info = self.env.step(action)
        self._push(obs)
        return self._stacked(), reward, terminated, truncated, info
