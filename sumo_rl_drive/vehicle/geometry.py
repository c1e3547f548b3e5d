"""Oriented bounding boxes, overlap and clearance tests, and SUMO pose conversions.

Frame: x east [m], y north [m], yaw [rad] counter-clockwise from +x.

SUMO reports a vehicle's position at the **centre of its front bumper** and its angle in
**degrees, 0 = north, clockwise**: ``sumo_angle = 90 − degrees(yaw)`` (mod 360).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TypeVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "Box2D",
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

FloatOrArray = TypeVar("FloatOrArray", float, NDArray[np.float64])

_TWO_PI = 2.0 * math.pi
_FEW = 8  # up to this many angles are converted on plain floats


@dataclass(frozen=True, slots=True)
class Box2D:
    """An oriented rectangle.

    Attributes:
        x: centre x [m].
        y: centre y [m].
        yaw: orientation of the length axis [rad], counter-clockwise from +x.
        length: extent along the heading [m].
        width: extent across the heading [m].
    """

    x: float
    y: float
    yaw: float
    length: float
    width: float

    def corners(self) -> NDArray[np.float64]:
        """Corner points [m], shape (4, 2), counter-clockwise.

        Order: front-right, front-left, rear-left, rear-right.
        """
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        hl, hw = 0.5 * self.length, 0.5 * self.width
        # local corners (forward, left)
        local = ((hl, -hw), (hl, hw), (-hl, hw), (-hl, -hw))
        return np.array(
            [(self.x + c * a - s * b, self.y + s * a + c * b) for a, b in local], dtype=np.float64
        )


def wrap_angle(angle: float) -> float:
    """Wrap an angle [rad] into [−π, π)."""
    return (angle + math.pi) % _TWO_PI - math.pi


def boxes_overlap(a: Box2D, b: Box2D) -> bool:
    """Separating-axis test: True when the two boxes overlap (touching counts as overlap).

    Cost: a few dozen float operations, no allocation.
    """
    ca, sa = math.cos(a.yaw), math.sin(a.yaw)
    cb, sb = math.cos(b.yaw), math.sin(b.yaw)
    tx, ty = b.x - a.x, b.y - a.y
    hla, hwa = 0.5 * a.length, 0.5 * a.width
    hlb, hwb = 0.5 * b.length, 0.5 * b.width
    # relative rotation terms |cos|, |sin| between the axes
    cd = abs(ca * cb + sa * sb)  # |cos(yaw_b - yaw_a)|
    sd = abs(sa * cb - ca * sb)  # |sin(yaw_b - yaw_a)|
    # axes of a: (ca, sa) and (-sa, ca)
    if abs(tx * ca + ty * sa) > hla + hlb * cd + hwb * sd:
        return False
    if abs(-tx * sa + ty * ca) > hwa + hlb * sd + hwb * cd:
        return False
    # axes of b: (cb, sb) and (-sb, cb)
    if abs(tx * cb + ty * sb) > hlb + hla * cd + hwa * sd:
        return False
    return not abs(-tx * sb + ty * cb) > hwb + hla * sd + hwa * cd


def overlaps_any(
    ego: Box2D,
    centres_xy: ArrayLike,
    yaws: ArrayLike,
    lengths: ArrayLike,
    widths: ArrayLike,
) -> NDArray[np.bool_]:
    """Vectorised separating-axis test of one box against N others.

    Args:
        ego: the reference box.
        centres_xy: other boxes' centres, shape (N, 2) [m].
        yaws: other boxes' yaws, shape (N,) [rad] (scalars broadcast).
        lengths: other boxes' lengths, shape (N,) [m] (scalars broadcast).
        widths: other boxes' widths, shape (N,) [m] (scalars broadcast).

    Returns:
        Boolean array (N,): element i is True when box i overlaps ``ego``
        (``np.any`` of it answers "does anything overlap").
    """
    xy = np.asarray(centres_xy, dtype=np.float64).reshape(-1, 2)
    hlb = 0.5 * np.asarray(lengths, dtype=np.float64)
    hwb = 0.5 * np.asarray(widths, dtype=np.float64)
    tx = xy[:, 0] - ego.x
    ty = xy[:, 1] - ego.y
    hla, hwa = 0.5 * ego.length, 0.5 * ego.width
    # boxes whose circumscribed circles are apart cannot overlap (the common case: no SAT)
    reach = math.hypot(hla, hwa) + np.hypot(hlb, hwb)
    near = tx * tx + ty * ty <= reach * reach
    if True not in near.tolist():  # (ndarray.any costs more for a few entries)
        return near
    yaw_b = np.asarray(yaws, dtype=np.float64)
    ca, sa = math.cos(ego.yaw), math.sin(ego.yaw)
    cb, sb = np.cos(yaw_b), np.sin(yaw_b)
    cd = np.abs(ca * cb + sa * sb)
    sd = np.abs(sa * cb - ca * sb)
    sep = np.abs(tx * ca + ty * sa) > hla + hlb * cd + hwb * sd
    sep |= np.abs(-tx * sa + ty * ca) > hwa + hlb * sd + hwb * cd
    sep |= np.abs(tx * cb + ty * sb) > hlb + hla * cd + hwa * sd
    sep |= np.abs(-tx * sb + ty * cb) > hwb + hla * sd + hwa * cd
    out: NDArray[np.bool_] = ~sep & near
    return out


def _corners_many(
    xy: NDArray[np.float64],
    yaw: NDArray[np.float64],
    hl: NDArray[np.float64],
    hw: NDArray[np.float64],
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Corner coordinates of N boxes: x (N, 4) and y (N, 4), counter-clockwise (FR, FL, RL, RR)."""
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    a = hl[:, None] * np.array([1.0, 1.0, -1.0, -1.0])  # forward offsets
    b = hw[:, None] * np.array([-1.0, 1.0, 1.0, -1.0])  # left offsets
    return xy[:, 0:1] + c * a - s * b, xy[:, 1:2] + s * a + c * b


def box_distances(
    ego: Box2D,
    centres_xy: ArrayLike,
    yaws: ArrayLike,
    lengths: ArrayLike,
    widths: ArrayLike,
) -> NDArray[np.float64]:
    """Vectorised minimum clearance [m] between ``ego`` and N boxes (0 where they overlap).

    Arguments as for :func:`overlaps_any`. Returns shape (N,). Same method as
    :func:`box_distance`.
    """
    xy = np.asarray(centres_xy, dtype=np.float64).reshape(-1, 2)
    n = xy.shape[0]
    if n == 0:
        return np.zeros(0, dtype=np.float64)
    yaw_b = np.broadcast_to(np.asarray(yaws, dtype=np.float64), (n,))
    hlb = np.broadcast_to(0.5 * np.asarray(lengths, dtype=np.float64), (n,))
    hwb = np.broadcast_to(0.5 * np.asarray(widths, dtype=np.float64), (n,))
    ca, sa = math.cos(ego.yaw), math.sin(ego.yaw)
    hla, hwa = 0.5 * ego.length, 0.5 * ego.width
    # other boxes' corners in ego's frame -> distance to ego's rectangle
    px, py = _corners_many(xy, yaw_b, hlb, hwb)
    dx, dy = px - ego.x, py - ego.y
    lon = np.abs(dx * ca + dy * sa) - hla
    lat = np.abs(-dx * sa + dy * ca) - hwa
    d_a = np.hypot(np.maximum(lon, 0.0), np.maximum(lat, 0.0)).min(axis=1)
    # ego's corners in each other box's frame -> distance to that rectangle
    ec = ego.corners()
    cb, sb = np.cos(yaw_b)[:, None], np.sin(yaw_b)[:, None]
    dx = ec[None, :, 0] - xy[:, 0:1]
    dy = ec[None, :, 1] - xy[:, 1:2]
    lon = np.abs(dx * cb + dy * sb) - hlb[:, None]
    lat = np.abs(-dx * sb + dy * cb) - hwb[:, None]
    d_b = np.hypot(np.maximum(lon, 0.0), np.maximum(lat, 0.0)).min(axis=1)
    dist: NDArray[np.float64] = np.minimum(d_a, d_b)
    dist[overlaps_any(ego, xy, yaw_b, 2.0 * hlb, 2.0 * hwb)] = 0.0
    return dist


def _corner_to_box(px: float, py: float, box: Box2D, c: float, s: float) -> float:
    """Distance from point (px, py) to the rectangle ``box`` (0 inside) [m]."""
    dx, dy = px - box.x, py - box.y
    lon = abs(dx * c + dy * s) - 0.5 * box.length
    lat = abs(-dx * s + dy * c) - 0.5 * box.width
    if lon <= 0.0:
        return lat if lat > 0.0 else 0.0
    if lat <= 0.0:
        return lon
    return math.hypot(lon, lat)


def box_distance(a: Box2D, b: Box2D) -> float:
    """Minimum clearance between two boxes [m]; 0 when they overlap.

    For disjoint convex polygons the minimum distance is attained between a vertex of one and
    the boundary of the other, so the 8 corner-to-rectangle distances give the exact value.
    """
    if boxes_overlap(a, b):
        return 0.0
    ca, sa = math.cos(a.yaw), math.sin(a.yaw)
    cb, sb = math.cos(b.yaw), math.sin(b.yaw)
    best = math.inf
    for box, cos_y, sin_y, cos_o, sin_o, other in (
        (a, ca, sa, cb, sb, b),
        (b, cb, sb, ca, sa, a),
    ):
        hl, hw = 0.5 * other.length, 0.5 * other.width
        for fa, fb in ((hl, -hw), (hl, hw), (-hl, hw), (-hl, -hw)):
            px = other.x + cos_o * fa - sin_o * fb
            py = other.y + sin_o * fa + cos_o * fb
            d = _corner_to_box(px, py, box, cos_y, sin_y)
            if d < best:
                best = d
    return best


# --- SUMO conversions ---------------------------------------------------------------------------


def sumo_angle_from_yaw(yaw: FloatOrArray) -> FloatOrArray:
    """SUMO angle [deg, 0 = north, clockwise, in [0, 360)] from yaw [rad, CCW from +x (east)]."""
    if isinstance(yaw, float | int):
        return float((90.0 - math.degrees(yaw)) % 360.0)
    return np.mod(90.0 - np.degrees(yaw), 360.0)


def yaw_from_sumo_angle(angle: FloatOrArray) -> FloatOrArray:
    """Yaw [rad, CCW from +x, in [−π, π)] from a SUMO angle [deg, 0 = north, clockwise]."""
    if isinstance(angle, float | int):
        return wrap_angle(math.radians(90.0 - angle))
    if (
        type(angle) is np.ndarray
        and angle.dtype == np.float64
        and angle.ndim == 1
        and len(angle) <= _FEW
    ):
        # the same arithmetic on plain floats (cheaper for a few angles; the same values)
        return np.array([wrap_angle(math.radians(90.0 - a)) for a in angle.tolist()])
    return np.mod(np.radians(90.0 - angle) + math.pi, _TWO_PI) - math.pi


def front_bumper_from_centre(
    x: FloatOrArray, y: FloatOrArray, yaw: FloatOrArray, length: FloatOrArray
) -> tuple[FloatOrArray, FloatOrArray]:
    """Front-bumper centre (SUMO's reference point) [m] from the body centre [m] and yaw [rad]."""
    if isinstance(yaw, float | int):
        h = 0.5 * length
        return x + h * math.cos(yaw), y + h * math.sin(yaw)
    h = 0.5 * np.asarray(length)
    return x + h * np.cos(yaw), y + h * np.sin(yaw)


def centre_from_front_bumper(
    x: FloatOrArray, y: FloatOrArray, yaw: FloatOrArray, length: FloatOrArray
) -> tuple[FloatOrArray, FloatOrArray]:
    """Body centre [m] from SUMO's front-bumper centre [m] and yaw [rad].

    Convert SUMO's angle first with :func:`yaw_from_sumo_angle`.
    """
    if isinstance(yaw, float | int):
        h = 0.5 * length
        return x - h * math.cos(yaw), y - h * math.sin(yaw)
    h = 0.5 * np.asarray(length)
    return x - h * np.cos(yaw), y - h * np.sin(yaw)
