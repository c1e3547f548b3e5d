"""The env's ``info`` keys on junctions, from the ego's last report (see
:mod:`sumo_rl_drive.sim.junctions`)."""

from __future__ import annotations

from typing import Any

from sumo_rl_drive.envs.state import DrivingState
from sumo_rl_drive.sim.egos import EgoReport
from sumo_rl_drive.sim.junctions import collision_fault
from sumo_rl_drive.vehicle.collision import CollisionKind


def junction_info(report: EgoReport | None, state: DrivingState) -> dict[str, Any]:
    """``right_of_way``: whether the ego has (approaching) or had when it entered (inside) the
    right of way at its current or next junction within 50 m, None without one (or unknown);
    ``collision_fault``: on a collision with a vehicle (another learning car too), "ego",
    "other" or "unclear" (see
    :func:`~sumo_rl_drive.sim.junctions.collision_fault`), else None."""
    view = report.junction if report is not None else None
    fault = None
    other = state.collision.other
    kind = state.collision.kind
    if (
        report is not None
        and other is not None
        and kind in (CollisionKind.VEHICLE, CollisionKind.EGO)
    ):
        n = report.neighbours
        other_speed = float(n.speed[n.ids.index(other)]) if other in n.ids else None
        fault = collision_fault(view, other, max(state.vehicle.speed, 0.0), other_speed)
    return {
        "right_of_way": view.right_of_way if view is not None else None,
        "collision_fault": fault,
    }
