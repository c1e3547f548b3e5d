"""Obstacle avoidance on the highway (thesis OA)."""

from __future__ import annotations

from sumo_rl_drive.envs.tasks.base import TaskEnv


class ObstacleAvoidanceEnv(TaskEnv):
    """Steer around static obstacles that appear ahead in the ego's lane.

    ## Description
    The car starts at one of the 6 highway spawn points; the throttle is not the agent's (a
    random value in [0.1, 0.4] held 30-120 steps, cut above 70 km/h). Obstacles (stationary
    car-sized boxes) appear at 0.08 per second, 60-100 m ahead in the ego's lane, one at a
    time, and are removed once the ego is 10 m past them. Changing lane avoids them.

    ## Action Space
    Continuous: `Box(-1, 1, (1,))`, the steering. Discrete: `Discrete(5)`, relative increments.

    ## Observation
    `Dict(image=Box(0, 255, (1, 84, 84), uint8), vector=Box(3,))`: the top-down view (50 m
    ahead, 10 m behind, 30 m to each side: an obstacle is seen from 50 m, in time to change
    lanes at 70 km/h) and steering, velocity [km/h], lateral acceleration [m/s²].

    ## Rewards
    r_lc = (r'_ac + r'_l) / 2: r'_ac = 0 on a lane change, else r_ac(v, v, d) with d the
    distance to what is ahead in the lane; r'_l = -0.5 for a change to the left, -1 to the
    right, else r_l with o_m = 2 m.

    ## Episode End
    Terminated: |offset| > 2 m (half the 4 m lane, so a lane change does not end the episode)
    or a collision. Truncated: 3000 steps.

    ## Arguments
    `action_type`, `render_mode`, `scenario` (default `scenarios/ObstacleAvoidance-v0.yaml`),
    `network`, `observation` ("default"; "privileged": `Box(24,)` float32 instead, what the
    image shows as numbers, docs/envs.md "Privileged observation").

    ## Version History
    - v0: first version.
    """
