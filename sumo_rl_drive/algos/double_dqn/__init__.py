"""Double DQN, laid out like an sb3-contrib algorithm package."""

from sumo_rl_drive.algos.double_dqn.double_dqn import DoubleDQN
from sumo_rl_drive.algos.double_dqn.policies import CnnPolicy, MlpPolicy, MultiInputPolicy

__all__ = ["CnnPolicy", "DoubleDQN", "MlpPolicy", "MultiInputPolicy"]
