"""Collisions of an ego: oriented-box overlaps with nearby vehicles and obstacles, leaving the
drivable road, and SUMO's own collision report as a second source."""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum

import numpy as np

from sumo_rl_drive.common.frozen import fast_init
from sumo_rl_drive.road.base import LanePose, RoadMap
from sumo_rl_drive.sim.egos import EGO_TYPE
from sumo_rl_drive.sim.neighbours import Neighbours
from sumo_rl_drive.sim.obstacles import OBSTACLE_TYPE
from sumo_rl_drive.vehicle.geometry import (
    Box2D,
    overlaps_any,
    yaw_from_sumo_angle,
)


class CollisionKind(Enum):
    """What the ego collided with."""

    NONE = "none"
    VEHICLE = "vehicle"
    OBSTACLE = "obstacle"
    OFF_ROAD = "off_road"
    EGO = "ego"  # another learning car of the same simulation


@fast_init
@dataclass(frozen=True)
class Collision:
    """The outcome of a collision check."""

    kind: CollisionKind
    other: str | None = None  # the vehicle or obstacle id
    source: str = ""  # "boxes", "road" or "sumo"

    @property
    def happened(self) -> bool:
        return self.kind is not CollisionKind.NONE


NO_COLLISION = Collision(CollisionKind.NONE)
_NO_CENTRES = np.zeros((0, 2))
_NO_YAWS = np.zeros(0)


def _kind_of(vtype: str) -> CollisionKind:
    """What a neighbour of SUMO type ``vtype`` is."""
    if vtype == OBSTACLE_TYPE:
        return CollisionKind.OBSTACLE
    if vtype == EGO_TYPE:
        return CollisionKind.EGO
    return CollisionKind.VEHICLE


def neighbour_boxes(n: Neighbours) -> tuple[np.ndarray, np.ndarray]:
    """Body centres (N, 2) [m] and yaws (N,) [rad] of neighbours given at SUMO's front bumper."""
    if not len(n):
        return _NO_CENTRES, _NO_YAWS
    yaw = yaw_from_sumo_angle(n.angle)
    # geometry.centre_from_front_bumper's arithmetic, written into the columns of one (N, 2) array
    h = 0.5 * n.length
    centres = np.empty((len(n), 2))
    cx, cy = centres[:, 0], centres[:, 1]
    np.subtract(n.x, np.multiply(h, np.cos(yaw), out=cx), out=cx)
    np.subtract(n.y, np.multiply(h, np.sin(yaw), out=cy), out=cy)
    return centres, yaw


NEAR_MARGIN = 0.01
"""How much wider than :func:`overlaps_any`'s first test :func:`_any_near` draws its circles
[m]: far more than the rounding of either, so it never calls apart what that test calls near."""


def _any_near(ego: Box2D, centres: np.ndarray, lengths: np.ndarray, widths: np.ndarray) -> bool:
    """Whether any of the boxes (centres (N, 2), lengths, widths (N,) [m]) comes near ``ego``:
    :func:`overlaps_any`'s circumscribed-circle test on plain floats (cheaper for a few boxes),
    widened by NEAR_MARGIN; False means no box overlaps."""
    reach_ego = math.hypot(0.5 * ego.length, 0.5 * ego.width) + NEAR_MARGIN
    ex, ey = ego.x, ego.y
    rows = zip(centres.tolist(), lengths.tolist(), widths.tolist(), strict=True)
    for (cx, cy), length, width in rows:
        reach = reach_ego + math.hypot(0.5 * length, 0.5 * width)
        dx, dy = cx - ex, cy - ey
        if dx * dx + dy * dy <= reach * reach:
            return True
    return False


def check_collision(
    ego: Box2D,
    neighbours: Neighbours,
    road: RoadMap | None = None,
    z: float | None = None,
    sumo_reported: tuple[tuple[str, str], ...] = (),
    pose: LanePose | None = None,
    boxes: tuple[np.ndarray, np.ndarray] | None = None,
) -> Collision:
    """Collision of the ego box with a neighbour (same level only), the road edge, or per SUMO
    (but for SUMO's reports of a collision with another learning car: the boxes decide).

    Off road means a corner of the ego's body lies outside the drivable area (lanes and
    junctions) of the ego's level; ``pose`` (the ego centre's lane pose) speeds that up.
    ``boxes``: the neighbours' :func:`neighbour_boxes`, when the caller has them already.
    """
    if len(neighbours):
        centres, yaws = boxes if boxes is not None else neighbour_boxes(neighbours)
        hit = (
            overlaps_any(ego, centres, yaws, neighbours.length, neighbours.width).tolist()
            if _any_near(ego, centres, neighbours.length, neighbours.width)
            else ()  # all apart: overlaps_any would find no overlap
        )
        if True in hit:
            i = hit.index(True)  # the first overlap
            return Collision(_kind_of(neighbours.types[i]), neighbours.ids[i], "boxes")
    if road is not None and not road.box_on_road(
        ego.x, ego.y, ego.yaw, ego.length, ego.width, pose, z
    ):
        return Collision(CollisionKind.OFF_ROAD, None, "road")
    for other, _sumo_type in sumo_reported:
        if other in neighbours.other_level:
            continue
        if other in neighbours.ids:
            kind = _kind_of(neighbours.types[neighbours.ids.index(other)])
            if kind is CollisionKind.EGO:
                # both bodies are ours and the box test above found no overlap: SUMO judges
                # by its lane assignment of the two twins, which can put two cars driving
                # side by side on one lane (measured on the underpass of highway_eight)
                continue
        else:
            kind = (
                CollisionKind.OBSTACLE if other.startswith("obstacle.") else CollisionKind.VEHICLE
            )
        return Collision(kind, other, "sumo")
    return NO_COLLISION
