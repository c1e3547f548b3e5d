"""Errors of the env API: an action outside the action space, a step that needs a reset first.

Both are also Gymnasium's own types (``gymnasium.error.InvalidAction``, ``ResetNeeded``), so
code written against Gymnasium catches them, and ``SumoRlDriveError`` (the project's root).
"""

from __future__ import annotations

from gymnasium import error as gym_error

from sumo_rl_drive.errors import SumoRlDriveError


class InvalidActionError(SumoRlDriveError, gym_error.InvalidAction, ValueError):
    """An action outside the action space: wrong type (a string, bool, complex or object
    value), wrong shape, NaN or infinite, out of range, or not an integer of the Discrete
    space. The message names the value, the task and what is wrong; the env is unchanged."""


class ResetNeededError(SumoRlDriveError, gym_error.ResetNeeded, RuntimeError):
    """``step`` on an env that has no episode to go on with: never reset, closed, after a
    failed reset, or after the episode ended (terminated or truncated). ``reset()`` cures it."""


__all__ = ["InvalidActionError", "ResetNeededError"]
