"""Combined throttle and steering control on the highway (thesis CB, CB-PIX, CBA, CBA-PIX)."""

from __future__ import annotations

from sumo_rl_drive.envs.tasks.base import TaskEnv


class CombinedControlEnv(TaskEnv):
    """Cruise control and lane keeping at once.

    ## Description
    The car starts at rest at one of LaneKeeping-v0's 6 spawn points on `highway_eight`; the
    agent controls throttle and steering; the target velocity is drawn from [30, 90] km/h every
    100-400 steps.

    ## Action Space
    Continuous: `Box(-1, 1, (2,))`: unified throttle, steering. Discrete: `Discrete(25)`, the
    product of the relative increments {-0.1, -0.01, 0, +0.01, +0.1} for each channel.

    ## Observation
    `Box(8,)` float32: LaneKeeping-v0's six values followed by throttle [-1, 1] and target
    velocity [km/h] in [0, 130] (LK ⊕ CC, the velocity given once).

    ## Rewards
    r_cc = r_c - 1 + r_l in [-1, 1]; -1 on a terminal step.

    ## Episode End
    Terminated: |offset| > 1.62 m or a collision. Truncated: 3000 steps.

    ## Arguments
    `action_type`, `render_mode`, `scenario` (default `scenarios/CombinedControl-v0.yaml`),
    `network`.

    ## Version History
    - v0: first version.
    """


class CombinedControlPixelsEnv(TaskEnv):
    """Combined control from pixels.

    ## Description
    As CombinedControl-v0.

    ## Action Space
    As CombinedControl-v0.

    ## Observation
    `Dict(image=Box(0, 255, (1, 84, 84), uint8), vector=Box(5,))`: the top-down view and
    throttle, steering, velocity [km/h], target velocity [km/h], lateral acceleration [m/s²].

    ## Rewards
    As CombinedControl-v0.

    ## Episode End
    As CombinedControl-v0.

    ## Arguments
    As CombinedControl-v0 (scenario default `scenarios/CombinedControlPixels-v0.yaml`).
    `observation="privileged"`: `Box(18,)` float32 instead, what the image shows as numbers
    (docs/envs.md, "Privileged observation").

    ## Version History
    - v0: first version.
    """


class AdaptiveCombinedControlEnv(TaskEnv):
    """Combined control with a front vehicle that comes and goes.

    ## Description
    As CombinedControl-v0; a front vehicle is there at the start with probability 0.5, appears
    at 0.03 per second while absent, 15-70 m ahead in the ego's lane, stays 15-60 s and drives
    at speeds drawn from [20, 90] km/h every 3-12 s.

    ## Action Space
    As CombinedControl-v0.

    ## Observation
    `Box(10,)` float32: CombinedControl-v0's eight values followed by the distance to the front
    vehicle [m] in [0, 100] and the relative velocity [km/h] (LK ⊕ CCA).

    ## Rewards
    r_acc = r_ac - 1 + r_l in [-1, 1]; -1 on a terminal step.

    ## Episode End
    As CombinedControl-v0.

    ## Arguments
    As CombinedControl-v0 (scenario default `scenarios/AdaptiveCombinedControl-v0.yaml`).

    ## Version History
    - v0: first version.
    """


class AdaptiveCombinedControlPixelsEnv(TaskEnv):
    """Adaptive combined control from 3 stacked frames.

    ## Description
    As AdaptiveCombinedControl-v0.

    ## Action Space
    As CombinedControl-v0.

    ## Observation
    `Dict(image=Box(0, 255, (3, 84, 84), uint8), vector=Box(15,))`: the last 3 top-down
    images along the channel axis and the last 3 vectors of CombinedControlPixels-v0
    concatenated (oldest first).

    ## Rewards
    As AdaptiveCombinedControl-v0.

    ## Episode End
    As CombinedControl-v0.

    ## Arguments
    As CombinedControl-v0 (scenario default `scenarios/AdaptiveCombinedControlPixels-v0.yaml`).
    `observation="privileged"`: `Box(48,)` float32 instead, one step unstacked, what the images
    show as numbers (docs/envs.md, "Privileged observation").

    ## Version History
    - v0: first version.
    """
