"""Both task base classes refuse constructor arguments they do not take, naming them."""

from __future__ import annotations

import gymnasium as gym
import pytest

import sumo_rl_drive  # noqa: F401
from sumo_rl_drive.multiagent import parallel_env


def test_unknown_arguments_are_refused_with_their_names() -> None:
    with pytest.raises(TypeError, match=r"LaneKeeping-v0: unexpected arguments \['bogus'\]"):
        gym.make("sumo_rl_drive/LaneKeeping-v0", bogus=1)
    task = "MultiAgentAdaptiveCombinedControl-v0"
    with pytest.raises(TypeError, match=rf"{task}: unexpected arguments \['bogus'\]"):
        parallel_env(task, bogus=1)
