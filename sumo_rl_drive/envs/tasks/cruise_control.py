"""Cruise control on the long straights (thesis tasks CC and CCA)."""

from __future__ import annotations

from sumo_rl_drive.envs.tasks.base import TaskEnv


class CruiseControlEnv(TaskEnv):
    """Reach and hold a target velocity that changes at random.

    ## Description
    The car starts at rest at the west end of the 2.6 km `south` straight of `long_straights`;
    the steering is fixed at 0. The target velocity is drawn from [20, 130] km/h every 40-120
    steps; within 300 m of the straight's end it is 0. 280 steps even at full throttle never
    reach the road's end.

    ## Action Space
    Continuous: `Box(-1, 1, (1,))`, the unified throttle (≥ 0 throttle, < 0 brake).
    Discrete: `Discrete(5)`, relative throttle increments {-0.1, -0.01, 0, +0.01, +0.1}.

    ## Observation
    `Box(3,)` float32: velocity [km/h] in [0, 200], throttle [-1, 1], target velocity [km/h]
    in [0, 130].

    ## Rewards
    r_c = 1 - min(|v - v_t| / 153, 0.85) (a further -0.15 at or above v_t + 0.5 km/h); 0 when
    standing still while the target is above 0, and on a terminal step. In [0, 1].

    ## Episode End
    Terminated: a collision (leaving the road). No lane-offset limit. Truncated: 280 steps.

    ## Arguments
    `action_type`, `render_mode`, `scenario` (default `scenarios/CruiseControl-v0.yaml`),
    `network` (any SUMO network with a straight road of at least 1.6 km).

    ## Version History
    - v0: first version.
    """


class AdaptiveCruiseControlEnv(TaskEnv):
    """Cruise control behind a front vehicle that may be there and changes its speed.

    ## Description
    As CruiseControl-v0; with probability 0.7 a front vehicle starts 15-80 m ahead in the ego's
    lane, driving at speeds drawn from [10, 110] km/h every 3-10 s (SUMO's car-following keeps
    it safe from what is ahead of it; it never changes lanes).

    ## Action Space
    As CruiseControl-v0.

    ## Observation
    `Box(5,)` float32: velocity [km/h] in [0, 200], throttle [-1, 1], target velocity [km/h] in
    [0, 130], distance to the front vehicle [m] in [0, 100] (100 when none or farther), relative
    velocity (front minus ego) [km/h] (0 when none).

    ## Rewards
    r_ac: 0.15 - (d_m - d)/(20 d_m) closer than d_m(v) = max(v/2, 2.5) m; 0 standing still with
    nothing within 5 m; otherwise r_c; 0 on a terminal step. In [0, 1].

    ## Episode End
    Terminated: a collision (with the front vehicle, or leaving the road). Truncated: 280 steps.

    ## Arguments
    As CruiseControl-v0 (scenario default `scenarios/AdaptiveCruiseControl-v0.yaml`).

    ## Version History
    - v0: first version.
    """
