"""Gymnasium wrappers for the driving tasks (they work on any env with suitable spaces)."""

from __future__ import annotations

from sumo_rl_drive.wrappers.action_repeat import ActionRepeat
from sumo_rl_drive.wrappers.frame_stack import FrameStack

__all__ = ["ActionRepeat", "FrameStack"]
