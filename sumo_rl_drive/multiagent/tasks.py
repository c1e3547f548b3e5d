"""The multi-agent tasks: several learning cars of a single-agent task in one simulation."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, ClassVar

from sumo_rl_drive.envs import task_of_class
from sumo_rl_drive.envs.config import TaskConfig
from sumo_rl_drive.envs.core import Isolation
from sumo_rl_drive.envs.scenario import task_config
from sumo_rl_drive.multiagent import MULTIAGENT_ENVS
from sumo_rl_drive.multiagent.driving import MultiAgentDrivingEnv


class MultiAgentTaskEnv(MultiAgentDrivingEnv):
    """A registered multi-agent task: ``TASK`` (its id) names its bundled scenario file.

    Args:
        n_agents: how many learning cars (1-16).
        action_type: "continuous" (Box) or "discrete" (relative control).
        render_mode: None or "rgb_array".
        scenario: a scenario file replacing the task's own (``scenarios/<Id>.yaml``).
        network: a SUMO network replacing the map; spawn points, routes and targets are then
            derived from it.
        config: a :class:`TaskConfig` instead of a scenario file.
        sim_isolation: "auto", "process" or "inprocess".
        sim_timeout: a worker that does not answer a step within this is replaced [s].
        vehicle_class: the SUMO vehicle class the cars drive as, replacing the scenario's
            (default ``passenger``; e.g. ``vip`` on a race track whose lanes admit only it).
    """

    TASK: ClassVar[str] = ""
    """The task id: the key of :data:`~sumo_rl_drive.multiagent.MULTIAGENT_ENVS` whose entry
    names this class (a subclass named by no entry keeps its base's id)."""

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        cls.TASK = task_of_class(cls, MULTIAGENT_ENVS, cls.TASK)

    def __init__(
        self,
        n_agents: int = 2,
        action_type: str = "continuous",
        render_mode: str | None = None,
        scenario: str | os.PathLike[str] | None = None,
        network: str | Path | None = None,
        config: TaskConfig | None = None,
        sim_isolation: Isolation = "auto",
        sim_timeout: float = 10.0,
        vehicle_class: str | None = None,
        **unexpected: Any,
    ) -> None:
        config = task_config(self.TASK, scenario, network, config, unexpected, vehicle_class)
        super().__init__(
            config, n_agents, action_type, render_mode, network, sim_isolation, sim_timeout
        )


class MultiAgentAdaptiveCombinedControlEnv(MultiAgentTaskEnv):
    """AdaptiveCombinedControl-v0 with N learning cars among traffic on the highway.

    ## Description
    N cars (1-16, `n_agents`) start at rest on `highway_eight`, drawn from 48 points spread
    over the 3.5 km lap of the road from `bridge_1` (point i on lane i mod 3, so the three
    lanes), their centres at least 20 m apart, among SUMO background traffic (2 vehicles per
    km of lane). Each car has its own target velocity drawn from [30, 90] km/h every 100-400
    steps; the vehicle ahead of it in its lane is traffic or another learning car.

    ## Action Space
    Per car, as AdaptiveCombinedControl-v0: continuous `Box(-1, 1, (2,))` (unified throttle,
    steering) or discrete `Discrete(25)`.

    ## Observation
    Per car, as AdaptiveCombinedControl-v0: `Box(10,)` float32.

    ## Rewards
    Per car, r_acc = r_ac - 1 + r_l in [-1, 1]; -1 on a terminal step.

    ## Episode End
    A car is terminated by |offset| > 1.62 m or a collision (`info["collision"]`: `vehicle`
    for traffic, `ego` for another learning car) and then leaves the simulation and `agents`;
    the others go on. Every car still driving is truncated at 3000 steps.

    ## Arguments
    `n_agents` (default 2), `action_type`, `render_mode` (`"rgb_array"`: all cars from
    above), `scenario` (default `scenarios/MultiAgentAdaptiveCombinedControl-v0.yaml`),
    `network`.

    ## Version History
    - v0: first version.
    """


class MultiAgentAdaptiveNavigationEnv(MultiAgentTaskEnv):
    """AdaptiveNavigation-v0 with N learning cars in the rural town, junctions shared.

    ## Description
    N cars (1-16, `n_agents`) start at rest at the starts of distinct lanes of
    `rural_junctions` (centres at least 20 m apart) among SUMO traffic (5 vehicles per km of
    lane); each gets its own random reachable target 300-1200 m away and its own route and
    instructions, as in AdaptiveNavigation-v0. The cars meet at the junctions and see each
    other in their images.

    ## Action Space
    Per car, as Navigation-v0.

    ## Observation
    Per car, as AdaptiveNavigation-v0: `Dict(image=Box(0, 255, (3, 84, 84), uint8),
    vector=Box(18,))`, the last 3 frames stacked.

    ## Rewards
    Per car, as AdaptiveNavigation-v0.

    ## Episode End
    A car is terminated by success (stopped within 5 m of its target,
    `info["is_success"]`), |offset| > 1.62 m or a collision (`info["collision"]` `ego`
    for another learning car) and leaves the simulation and `agents`; the others go on.
    Every car still driving is truncated at 3000 steps.

    ## Arguments
    `n_agents` (default 2), `action_type`, `render_mode`, `scenario` (default
    `scenarios/MultiAgentAdaptiveNavigation-v0.yaml`), `network` (any SUMO network with
    junctions).

    ## Version History
    - v0: first version.
    """
