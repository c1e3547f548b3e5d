"""Ego-vehicle dynamics (pure numpy / Python, no SUMO) and box geometry.

* :class:`VehicleParams` - typed, validated parameters (defaults: mid-size electric sedan).
* :class:`VehicleDynamics` / :class:`VehicleState` - dynamic bicycle model with saturating tyres,
  blended to a kinematic bicycle at low speed.
* :mod:`sumo_rl_drive.vehicle.geometry` - oriented boxes, SAT overlap, clearance, SUMO pose
  conversions.
"""

from sumo_rl_drive.vehicle.config import VehicleParams
from sumo_rl_drive.vehicle.dynamics import VehicleDynamics, VehicleState
from sumo_rl_drive.vehicle.geometry import (
    Box2D,
    box_distance,
    box_distances,
    boxes_overlap,
    centre_from_front_bumper,
    front_bumper_from_centre,
    overlaps_any,
    sumo_angle_from_yaw,
    wrap_angle,
    yaw_from_sumo_angle,
)

__all__ = [
    "Box2D",
    "VehicleDynamics",
    "VehicleParams",
    "VehicleState",
    "box_distance",
    "box_distances",
    "boxes_overlap",
    "centre_from_front_bumper",
    "front_bumper_from_centre",
    "overlaps_any",
    "sumo_angle_from_yaw",
    "wrap_angle",
    "yaw_from_sumo_angle",
]
