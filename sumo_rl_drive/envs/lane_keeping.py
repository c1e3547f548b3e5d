"""Lane keeping on the figure-eight highway (thesis task LK and LK-PIX)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from sumo_rl_drive.envs.config import SpawnConfig, TaskConfig, ThrottleSchedule
from sumo_rl_drive.envs.core import DrivingEnv


def lane_keeping_config(pixels: bool = False) -> TaskConfig:
    """The default LaneKeeping(-Pixels)-v0 task."""
    return TaskConfig(
        name="LaneKeepingPixels-v0" if pixels else "LaneKeeping-v0",
        network="highway_eight",
        controls="steer",
        observation="lane_keeping_pixels" if pixels else "lane_keeping",
        pixels=pixels,
        reward="lane_keeping",
        spawn=SpawnConfig(lane="bridge_1", count=6),
        time_limit=3000,
        max_offset=1.62,
        throttle=ThrottleSchedule(),
    )


class LaneKeepingEnv(DrivingEnv):
    """Keep the car in the centre of its lane while the throttle changes at random.

    ## Description
    The car starts at one of 6 fixed spawn points spread over the `highway_eight` map (all in
    the middle lane of the same direction) and drives at a throttle the agent does not control:
    a random value in [0.1, 0.5] held for 30-120 steps, cut above 90 km/h. The agent steers
    through left and right curves of 150-270 m radius and over the overpass.

    ## Action Space
    Continuous: `Box(-1, 1, (1,))`, the steering (-1 full left, +1 full right).
    Discrete (`action_type="discrete"`): `Discrete(5)`, relative steering increments
    {-0.1, -0.01, 0, +0.01, +0.1} added to the current steering (clipped to [-1, 1]).

    ## Observation
    LaneKeeping-v0: `Box(6,)` float32: lane offset [m] in [-1.68, 1.68] (positive left),
    heading error [deg/90] in [-1, 1], road curvature through the nearest lane-centre point
    and the points 20 m ahead and behind [1/m] (unbounded; positive left), steering [-1, 1],
    velocity [km/h] in [0, 200], lateral acceleration [m/s²] in [-50, 50]; values are clipped
    to these bounds.
    LaneKeepingPixels-v0: `Dict(image=Box(0, 255, (1, 84, 84), uint8), vector=Box(3,))` with
    the grayscale top-down view (heading-up, ego at the lower middle) and steering, velocity,
    lateral acceleration.

    ## Rewards
    r_l = (1 - sqrt(|o| / o_m)) · (1 - min(|s - s_p|, 0.9)) with o_m = 1.62 m, s and s_p this
    and the previous step's steering; 0 on a terminal step. In [0, 1].

    ## Episode End
    Terminated: |offset| > 1.62 m, or a collision (a vehicle, an obstacle, or a corner of the
    body off the road). Truncated: 3000 steps (300 s).

    ## Arguments
    `action_type` ("continuous" | "discrete"), `render_mode` (None | "rgb_array"),
    `network` (any SUMO network; the spawn lane must exist there, see issue notes),
    `config` (a :class:`TaskConfig` replacing the default).

    ## Version History
    - v0: first version.
    """

    def __init__(
        self,
        action_type: str = "continuous",
        render_mode: str | None = None,
        network: str | Path | None = None,
        config: TaskConfig | None = None,
        **kwargs: Any,
    ) -> None:
        pixels = bool(kwargs.pop("pixels", False))
        if kwargs:
            raise TypeError(f"unexpected arguments: {sorted(kwargs)}")
        super().__init__(config or lane_keeping_config(pixels), action_type, render_mode, network)


class LaneKeepingPixelsEnv(LaneKeepingEnv):
    __doc__ = LaneKeepingEnv.__doc__

    def __init__(
        self,
        action_type: str = "continuous",
        render_mode: str | None = None,
        network: str | Path | None = None,
        config: TaskConfig | None = None,
    ) -> None:
        super().__init__(
            action_type, render_mode, network, config or lane_keeping_config(pixels=True)
        )
