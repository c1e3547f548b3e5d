"""The eleven tasks, one module per family (thesis chapter 3): each class reads its scenario
file (``scenarios/<Id>.yaml``) through :class:`~sumo_rl_drive.envs.tasks.base.TaskEnv`; the
table of task ids is :data:`sumo_rl_drive.envs.ENVS`."""
