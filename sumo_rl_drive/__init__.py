"""sumo-rl-drive: reinforcement learning for autonomous-driving control on SUMO road networks."""

__version__ = "0.1.0"
