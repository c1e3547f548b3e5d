"""Navigation in the rural town (thesis NAV and NAVA)."""

from __future__ import annotations

from sumo_rl_drive.envs.tasks.base import TaskEnv


class NavigationEnv(TaskEnv):
    """Drive to a random target following navigation instructions, and stop there.

    ## Description
    The car starts at rest at the start of a lane of `rural_junctions` drawn uniformly; a
    random reachable target 300-1200 m away along SUMO's fastest route is set. The agent is not
    told the route: approaching a junction (within 50 m) it is told what to do there. The
    target velocity is 50 km/h, 0 within 25 m of the target. If the car leaves the route, the
    route is planned anew from where it is (as a satnav would).

    ## Action Space
    Continuous: `Box(-1, 1, (2,))`: unified throttle, steering. Discrete: `Discrete(25)`.

    ## Observation
    `Dict(image=Box(0, 255, (1, 84, 84), uint8), vector=Box(6,))`: a wider top-down view
    (50 m ahead, 10 m behind, 30 m to each side) and the instruction code (0 follow lane,
    1 left, 2 right, 3 straight, 4 change lane left, 5 change lane right), the distance to the
    target in waypoints of 2 m clipped to [0, 20], throttle, steering, velocity [km/h],
    lateral acceleration [m/s²].

    ## Rewards
    r_cc = r_c - 1 + r_l in [-1, 1]; -1 on a terminal step.

    ## Episode End
    Terminated: success (stopped, below 0.5 km/h, within 5 m of the target; `info["is_success"]`),
    |offset| > 1.62 m, or a collision. Truncated: 3000 steps.

    ## Arguments
    `action_type`, `render_mode`, `scenario` (default `scenarios/Navigation-v0.yaml`),
    `network` (any SUMO network with junctions, e.g. one made from OpenStreetMap),
    `observation` ("default"; "privileged": `Box(21,)` float32 instead, what the image shows as
    numbers, docs/envs.md "Privileged observation").

    ## Version History
    - v0: first version.
    """


class AdaptiveNavigationEnv(TaskEnv):
    """Navigation among SUMO traffic on the whole map, from 3 stacked frames.

    ## Description
    As Navigation-v0, with background traffic (5 vehicles per km of lane, about 40 on
    `rural_junctions`) on random routes, driven by SUMO's car-following and lane-change models.

    ## Action Space
    As Navigation-v0.

    ## Observation
    `Dict(image=Box(0, 255, (3, 84, 84), uint8), vector=Box(18,))`: the last 3 images and
    vectors of Navigation-v0 stacked (oldest first).

    ## Rewards
    r_acc = r_ac - 1 + r_l in [-1, 1] with d the distance to the vehicle ahead; -1 on a
    terminal step.

    ## Episode End
    As Navigation-v0.

    ## Info
    As every task (docs/envs.md), and here at the junctions: `info["right_of_way"]` whether the
    car has (approaching) or had when it entered (inside) the right of way at its current or
    next junction within 50 m, by SUMO's junction logic and the vehicles approaching or inside
    on links that cross its own (None without a junction in range); `info["collision_fault"]`
    on a collision with a vehicle: "ego" (it entered without the right of way where it had to
    yield to that vehicle, or drove into a standing one), "other" (it had the right of way, or
    stood and was hit) or "unclear" (both moved on links that do not cross); None otherwise.

    ## Arguments
    As Navigation-v0 (scenario default `scenarios/AdaptiveNavigation-v0.yaml`).
    `observation="privileged"`: `Box(52,)` float32 instead, one step unstacked, what the images
    show as numbers (docs/envs.md, "Privileged observation").

    ## Version History
    - v0: first version.
    """
