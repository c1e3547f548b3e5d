"""Rewards: the thesis's pure reward functions (:mod:`.functions`, section 3.3) and the reward
objects that read a step's :class:`~sumo_rl_drive.envs.state.DrivingState` and call them,
looked up by name (:mod:`.objects`)."""

from sumo_rl_drive.envs.rewards.objects import REWARDS, Reward

__all__ = ["REWARDS", "Reward"]
