"""TaskEnv: a DrivingEnv whose configuration comes from a scenario file."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, ClassVar

from sumo_rl_drive.envs import ENVS, task_of_class
from sumo_rl_drive.envs.config import TaskConfig
from sumo_rl_drive.envs.core import DrivingEnv, Isolation
from sumo_rl_drive.envs.scenario import task_config


class TaskEnv(DrivingEnv):
    """A registered task: ``TASK`` (its id) names its bundled scenario file.

    Args:
        action_type: "continuous" (Box) or "discrete" (relative control).
        render_mode: None or "rgb_array".
        scenario: a scenario file replacing the task's own (``scenarios/<Id>.yaml``), or
            the name of a bundled variant (``scenarios/variants/``, e.g.
            ``"AdaptiveNavigation-lights"``).
        network: a SUMO network (.net.xml or .net.xml.gz) replacing the map; spawn points,
            routes and targets are then derived from it.
        config: a :class:`TaskConfig` instead of a scenario file.
        sim_isolation: "auto", "process" (SUMO always in a worker process, replaced when it
            is lost) or "inprocess" (see :class:`DrivingEnv`).
        sim_timeout: a worker that does not answer a step within this is replaced [s].
        observation: "default" (the task's observation) or "privileged" (its privileged
            vector, a float32 Box, never frame-stacked; see docs/envs.md).
        vehicle_class: the SUMO vehicle class the cars drive as, replacing the scenario's
            (default ``passenger``; e.g. ``vip`` on a race track whose lanes admit only it).
    """

    TASK: ClassVar[str] = ""
    """The task id: the key of :data:`sumo_rl_drive.envs.ENVS` whose entry names this class (a
    subclass named there by no entry keeps its base's id)."""

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        cls.TASK = task_of_class(cls, ENVS, cls.TASK)

    def __init__(
        self,
        action_type: str = "continuous",
        render_mode: str | None = None,
        scenario: str | os.PathLike[str] | None = None,
        network: str | Path | None = None,
        config: TaskConfig | None = None,
        sim_isolation: Isolation = "auto",
        sim_timeout: float = 10.0,
        observation: str = "default",
        vehicle_class: str | None = None,
        **unexpected: Any,
    ) -> None:
        config = task_config(self.TASK, scenario, network, config, unexpected, vehicle_class)
        super().__init__(
            config, action_type, render_mode, network, sim_isolation, sim_timeout, observation
        )
