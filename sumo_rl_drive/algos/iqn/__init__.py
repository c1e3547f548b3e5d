"""Implicit Quantile Networks, laid out like an sb3-contrib algorithm package."""

from sumo_rl_drive.algos.iqn.iqn import IQN
from sumo_rl_drive.algos.iqn.policies import CnnPolicy, IQNPolicy, MlpPolicy, MultiInputPolicy

__all__ = ["IQN", "CnnPolicy", "IQNPolicy", "MlpPolicy", "MultiInputPolicy"]
