"""Lane keeping on the figure-eight highway (thesis tasks LK and LK-PIX)."""

from __future__ import annotations

from sumo_rl_drive.envs.tasks.base import TaskEnv


class LaneKeepingEnv(TaskEnv):
    """Keep the car in the centre of its lane while the throttle changes at random.

    ## Description
    The car starts at one of 6 fixed spawn points spread over one lap of `highway_eight` (all
    in the middle lane of the same direction, at rest) and drives at a throttle the agent does
    not control: a random value in [0.1, 0.5] held for 30-120 steps, cut above 90 km/h. The
    agent steers through left and right curves of 150-270 m radius and over the overpass.

    ## Action Space
    Continuous: `Box(-1, 1, (1,))`, the steering (-1 full left, +1 full right).
    Discrete (`action_type="discrete"`): `Discrete(5)`, relative steering increments
    {-0.1, -0.01, 0, +0.01, +0.1} added to the current steering (clipped to [-1, 1]).

    ## Observation
    `Box(6,)` float32: lane offset [m] in [-1.68, 1.68] (positive left), heading error
    [deg/90] in [-1, 1], road curvature through the nearest lane-centre point and the points
    20 m ahead and behind [1/m] (unbounded; positive left), steering [-1, 1], velocity [km/h]
    in [0, 200], lateral acceleration [m/s²] in [-50, 50]; values clipped to these bounds.

    ## Rewards
    r_l = (1 - sqrt(|o| / o_m)) · (1 - min(|s - s_p|, 0.9)) with o_m = 1.62 m, s and s_p this
    and the previous step's steering; 0 on a terminal step. In [0, 1].

    ## Episode End
    Terminated: |offset| > 1.62 m, or a collision (a vehicle, an obstacle, or a corner of the
    body off the road). Truncated: 3000 steps (300 s).

    ## Arguments
    `action_type` ("continuous" | "discrete"), `render_mode` (None | "rgb_array"),
    `scenario` (a scenario file, default `scenarios/LaneKeeping-v0.yaml`), `network` (any SUMO
    network; the spawn road is then the longest lane-following road found in it).

    ## Version History
    - v0: first version.
    """


class LaneKeepingPixelsEnv(LaneKeepingEnv):
    """Lane keeping from pixels: LaneKeeping-v0 with the top-down view.

    ## Description
    As LaneKeeping-v0.

    ## Action Space
    As LaneKeeping-v0.

    ## Observation
    `Dict(image=Box(0, 255, (1, 84, 84), uint8), vector=Box(3,))`: the grayscale,
    heading-up top-down view (30 m ahead, 10 m behind, 20 m to each side; ego at the lower
    middle) and steering [-1, 1], velocity [km/h] in [0, 200], lateral acceleration [m/s²] in
    [-50, 50].

    ## Rewards
    As LaneKeeping-v0.

    ## Episode End
    As LaneKeeping-v0.

    ## Arguments
    As LaneKeeping-v0 (scenario default `scenarios/LaneKeepingPixels-v0.yaml`).
    `observation="privileged"`: `Box(17,)` float32 instead, what the image shows as numbers
    (docs/envs.md, "Privileged observation").

    ## Version History
    - v0: first version.
    """
