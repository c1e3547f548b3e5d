"""Policies of :class:`~sumo_rl_drive.algos.double_dqn.DoubleDQN`.

Double DQN changes only the TD target, not the network, so the policies are SB3's DQN policies:
an online Q-network and a target Q-network on top of a features extractor.
"""

from stable_baselines3.dqn.policies import (
    CnnPolicy,
    DQNPolicy,
    MlpPolicy,
    MultiInputPolicy,
    QNetwork,
)

__all__ = ["CnnPolicy", "DQNPolicy", "MlpPolicy", "MultiInputPolicy", "QNetwork"]
