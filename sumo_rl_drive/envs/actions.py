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

from sumo_rl_drive.envs.errors import InvalidActionError
from sumo_rl_drive.envs.state import Controls
from sumo_rl_drive.errors import ConfigError

INCREMENTS = (-0.1, -0.01, 0.0, 0.01, 0.1)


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
                raise ConfigError(f"unknown control channel {c!r} (throttle, steer)")
        if len(self.channels) == 2 and self.channels != ("throttle", "steer"):
            raise ConfigError(f"channels {self.channels} must be in the order (throttle, steer)")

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

        Continuous: a real array of the space's shape ``(n,)``, or one real number where the
        space has one channel (a Python or numpy int or float); each value finite and in
        [-1, 1]. Discrete: one integer in ``Discrete(N)`` (a Python or numpy int, a 0-d
        integer array, or an integral float). Nothing else is taken: strings, bools, complex
        and object values, extra dimensions such as ``(1, n)`` or ``(n, 1)``.

        Raises:
            InvalidActionError: the message names the value, ``where`` (the task) and what is
                wrong. Nothing is changed by a refused action.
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
            # the common case: a float array of the right shape, every value within [-1, 1]
            # up to 1e-6 (False for NaN too), clamped to it
            out = []
            for v in action.tolist():
                if not -1.0 - 1e-6 <= v <= 1.0 + 1e-6:
                    break
                out.append(-1.0 if v < -1.0 else (1.0 if v > 1.0 else v))
            else:
                return out
        ctx = f" for {where}" if where else ""
        if self.discrete:
            inc = self._rows[self._index(action, ctx)]
            cur = {"throttle": current.throttle, "steer": current.steer}
            return [
                min(max(cur[c] + d, -1.0), 1.0) for c, d in zip(self.channels, inc, strict=True)
            ]
        arr = _real_array(action, ctx)
        if arr.shape != (n,) and not (n == 1 and arr.shape == ()):
            scalar = " or one number" if n == 1 else ""
            raise InvalidActionError(
                f"action {action!r}{ctx} has shape {arr.shape}, expected ({n},) = "
                f"{self.channels}{scalar}"
            )
        out = []
        for c, v in zip(self.channels, arr.reshape(n).tolist(), strict=True):
            if not math.isfinite(v):
                raise InvalidActionError(f"action{ctx}: {c} is {v} (must be finite)")
            if not -1.0 - 1e-6 <= v <= 1.0 + 1e-6:
                raise InvalidActionError(f"action{ctx}: {c} = {v} is outside [-1, 1]")
            out.append(min(max(v, -1.0), 1.0))
        return out

    def _index(self, action: object, ctx: str) -> int:
        """The index of a discrete action, checked (see :meth:`apply`)."""
        size = len(self._rows)
        if type(action) is int or isinstance(action, np.integer):  # the common cases
            index = int(action)
        elif type(action) is np.ndarray and action.shape == () and action.dtype.kind in "iu":
            index = int(action)  # what SB3's predict gives for one observation
        else:
            if isinstance(action, np.ndarray) and action.shape != ():
                raise InvalidActionError(
                    f"action {action!r}{ctx} has shape {action.shape}, expected one integer "
                    f"in Discrete({size}) (shape ())"
                )
            kind = _kind(action)
            if kind == "i":
                index = int(action)  # type: ignore[call-overload]
            elif kind == "f":
                value = float(action)  # type: ignore[arg-type]
                if not math.isfinite(value) or value != math.floor(value):
                    raise InvalidActionError(
                        f"action {action!r}{ctx} is not an integer (Discrete({size}))"
                    )
                index = int(value)
            else:
                raise InvalidActionError(
                    f"action {action!r}{ctx} must be one integer in Discrete({size}), "
                    f"not {_describe(action)}"
                )
        if not 0 <= index < size:
            raise InvalidActionError(f"action {action!r}{ctx} is not in Discrete({size})")
        return index


_NOT_REAL = {
    "b": "a bool",
    "c": "a complex number",
    "U": "a string",
    "S": "a byte string",
    "O": "an object",
    "V": "a structured value",
    "M": "a date",
    "m": "a time span",
}


def _kind(value: object) -> str:
    """ "i" (integer), "f" (real) or another numpy dtype kind / "?" for a non-number; bools
    are not numbers here (numpy and Python both count them as integers)."""
    if isinstance(value, bool | np.bool_):
        return "b"
    if isinstance(value, int | np.integer):
        return "i"
    if isinstance(value, float | np.floating):
        return "f"
    if isinstance(value, np.ndarray | np.generic):
        kind = value.dtype.kind
        return "i" if kind == "u" else kind
    return "?"


def _describe(value: object) -> str:
    """What ``value`` is, for a message: "a string", "an array of dtype <U3", "a dict"."""
    if isinstance(value, np.ndarray):
        return f"an array of dtype {value.dtype}"
    return _NOT_REAL.get(_kind(value), f"a {type(value).__name__}")


def _real_array(action: object, ctx: str) -> np.ndarray:
    """``action`` as a float64 array of its own shape, if it holds real numbers only.

    Raises:
        InvalidActionError: strings, bools, complex, object values, ragged lists, or numbers
            too large for a float.
    """
    if isinstance(action, list | tuple):
        if _holds_non_real(action):
            raise InvalidActionError(
                f"action {action!r}{ctx} is not numeric: it holds values that are not real "
                "numbers (a string, a bool, ...)"
            )
        try:
            action_array = np.asarray(action)
        except ValueError:
            raise InvalidActionError(f"action {action!r}{ctx} is not numeric: ragged") from None
    else:
        action_array = action  # type: ignore[assignment]
    kind = _kind(action_array)
    if kind not in ("i", "f"):
        raise InvalidActionError(f"action {action!r}{ctx} is not numeric: {_describe(action)}")
    try:
        return np.asarray(action_array, dtype=np.float64)
    except OverflowError:
        raise InvalidActionError(f"action {action!r}{ctx} is outside [-1, 1]") from None


def _holds_non_real(values: list[object] | tuple[object, ...]) -> bool:
    for v in values:
        if isinstance(v, list | tuple):
            if _holds_non_real(v):
                return True
        elif _kind(v) not in ("i", "f"):
            return True
    return False


ACTIONS: dict[str, tuple[str, ...]] = {
    "steer": ("steer",),
    "throttle": ("throttle",),
    "throttle_steer": ("throttle", "steer"),
}


def make_action(name: str, action_type: str) -> ActionSpec:
    """The action spec ``name`` (steer, throttle, throttle_steer) of ``action_type``
    ("continuous" or "discrete")."""
    if name not in ACTIONS:
        raise ConfigError(f"unknown action set {name!r}; known: {', '.join(ACTIONS)}")
    if action_type not in ("continuous", "discrete"):
        raise ConfigError(f"action_type must be 'continuous' or 'discrete', got {action_type!r}")
    return ActionSpec(ACTIONS[name], discrete=action_type == "discrete")


__all__ = ["ACTIONS", "INCREMENTS", "ActionSpec", "InvalidActionError", "make_action"]
