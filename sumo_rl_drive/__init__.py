"""sumo-rl-drive: reinforcement learning for autonomous-driving control on SUMO road networks.

Importing the package registers the driving tasks with Gymnasium as ``sumo_rl_drive/<Id>``
(nothing else happens at import: no SUMO is started, no file is read).
"""

from sumo_rl_drive.envs import register_envs

__version__ = "0.1.0"

register_envs()

__all__ = ["__version__", "register_envs"]
