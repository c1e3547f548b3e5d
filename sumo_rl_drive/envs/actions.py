"""Action spaces as small objects, looked up by name.

Continuous: ``Box(-1, 1)`` per controlled channel (throttle is unified: < 0 brakes).
Discrete: relative control (thesis 3.2.4): each action adds an increment to the current
absolute value, ``c = clip(c + a, -1, 1)``; one action per element of the product of the
per-channel increment sets.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from gymnasium import spaces

from sumo_rl_drive.envs.state import Controls

INCREMENTS = (-0.1, -0.01, 0.0, 0.01, 0.1)


class InvalidActionError(ValueError):
    """An action outside the action space (NaN, out of range, wrong shape)."""


@dataclass(frozen=True)
class ActionSpec:
    """Which channels the agent controls and how.

    Attributes:
        channels: controlled channels, a subset of ("throttle", "steer") in that order.
        discrete: relative control with a Discrete space, else a continuous Box.
        increments: per-channel increments of the discrete (relative) variant.
    """

    channels: tuple[str, ...]
    discrete: bool = False
    increments: tuple[float, ...] = INCREMENTS

    def __post_init__(self) -> None:
        for c in self.channels:
            if c not in ("throttle", "steer"):
                raise ValueError(f"unknown control channel {c!r} (throttle, steer)")
        if len(self.channels) == 2 and self.channels != ("throttle", "steer"):
            raise ValueError(f"channels {self.channels} must be in the order (throttle, steer)")

    @cached_property
    def table(self) -> np.ndarray:
        """The increments of each discrete action, (n_actions, n_channels) (read-only)."""
        table = np.array(
            list(itertools.product(self.increments, repeat=len(self.channels))), dtype=np.float64
        )
        table.flags.writeable = False
        return table

    @cached_property
    def _rows(self) -> list[list[float]]:
        rows: list[list[float]] = self.table.tolist()
        return rows

    def space(self) -> spaces.Space:
        if self.discrete:
            return spaces.Discrete(len(self.increments) ** len(self.channels))
        n = len(self.channels)
        return spaces.Box(-1.0, 1.0, shape=(n,), dtype=np.float32)

    def apply(self, action: object, current: Controls, where: str = "") -> Controls:
        """New absolute controls of the controlled channels (others keep their value).

        Raises:
            InvalidActionError: NaN, out of range, wrong shape or type; the message says which.
        """
        values = self._decode(action, current, where)
        if len(values) == 2:
            return Controls(values[0], values[1])  # channels ("throttle", "steer")
        if self.channels[0] == "throttle":
            return Controls(values[0], current.steer)
        return Controls(current.throttle, values[0])

    def _decode(self, action: object, current: Controls, where: str) -> list[float]:
        n = len(self.channels)
        if not self.discrete and (
            type(action) is np.ndarray and action.shape == (n,) and action.dtype.kind == "f"
        ):
            values = action.tolist()  # the common case: a float array of the right shape
            if all(-1.0 - 1e-6 <= v <= 1.0 + 1e-6 for v in values):  # False for NaN too
                return [min(max(v, -1.0), 1.0) for v in values]
        ctx = f" for {where}" if where else ""
        if self.discrete:
            n = len(self.increments) ** len(self.channels)
            try:
                index = int(np.asarray(action).item())
            except (TypeError, ValueError):
                raise InvalidActionError(
                    f"action {action!r}{ctx} must be one integer in Discrete({n})"
                ) from None
            if not 0 <= index < n or float(np.asarray(action).item()) != index:
                raise InvalidActionError(f"action {action!r}{ctx} is not in Discrete({n})")
            inc = self._rows[index]
            cur = {"throttle": current.throttle, "steer": current.steer}
            return [
                min(max(cur[c] + d, -1.0), 1.0) for c, d in zip(self.channels, inc, strict=True)
            ]
        try:
            arr = np.asarray(action, dtype=np.float64).reshape(-1)
        except (TypeError, ValueError):
            raise InvalidActionError(f"action {action!r}{ctx} is not numeric") from None
        if arr.shape != (len(self.channels),):
            raise InvalidActionError(
                f"action {action!r}{ctx} has shape {np.asarray(action).shape}, expected "
                f"({len(self.channels)},) = {self.channels}"
            )
        out = []
        for c, v in zip(self.channels, arr, strict=True):
            if not math.isfinite(v):
                raise InvalidActionError(f"action{ctx}: {c} is {v} (must be finite)")
            if not -1.0 - 1e-6 <= v <= 1.0 + 1e-6:
                raise InvalidActionError(f"action{ctx}: {c} = {v} is outside [-1, 1]")
            out.append(min(max(float(v), -1.0), 1.0))
        return out


ACTIONS: dict[str, tuple[str, ...]] = {
    "steer": ("steer",),
    "throttle": ("throttle",),
    "throttle_steer": ("throttle", "steer"),
}


def make_action(name: str, action_type: str) -> ActionSpec:
    """The action spec ``name`` (steer, throttle, throttle_steer) of ``action_type``
    ("continuous" or "discrete")."""
    if name not in ACTIONS:
        raise ValueError(f"unknown action set {name!r}; known: {', '.join(ACTIONS)}")
    if action_type not in ("continuous", "discrete"):
        raise ValueError(f"action_type must be 'continuous' or 'discrete', got {action_type!r}")
    return ActionSpec(ACTIONS[name], discrete=action_type == "discrete")
