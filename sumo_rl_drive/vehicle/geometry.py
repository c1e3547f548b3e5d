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
    yaw_b = np.asarray(yaws, dtype=np.float64)
    hlb = 0.5 * np.asarray(lengths, dtype=np.float64)
    hwb = 0.5 * np.asarray(widths, dtype=np.float64)
    ca, sa = math.cos(ego.yaw), math.sin(ego.yaw)
    cb, sb = np.cos(yaw_b), np.sin(yaw_b)
    tx = xy[:, 0] - ego.x
    ty = xy[:, 1] - ego.y
    hla, hwa = 0.5 * ego.length, 0.5 * ego.width
    cd = np.abs(ca * cb + sa * sb)
    sd = np.abs(sa * cb - ca * sb)
    sep = np.abs(tx * ca + ty * sa) > hla + hlb * cd + hwb * sd
    sep |= np.abs(-tx * sa + ty * ca) > hwa + hlb * sd + hwb * cd
    sep |= np.abs(tx * cb + ty * sb) > hlb + hla * cd + hwa * sd
    sep |= np.abs(-tx * sb + ty * cb) > hwb + hla * sd + hwa * cd
    out: NDArray[np.bool_] = ~sep
    return out


def _corners_many(
    xy: NDArray[np.float64],
    yaw: NDArray[np.float64],
    hl: NDArray[np.float64],
    hw: NDArray[np.float64],
) -> NDArray[np.float64]:
    """Corners of N boxes, shape (N, 4, 2), counter-clockwise (FR, FL, RL, RR)."""
    c, s = np.cos(yaw), np.sin(yaw)
    a = np.stack([hl, hl, -hl, -hl], axis=-1)  # forward offsets (N, 4)
    b = np.stack([-hw, hw, hw, -hw], axis=-1)  # left offsets (N, 4)
    px = xy[:, 0:1] + c[:, None] * a - s[:, None] * b
    py = xy[:, 1:2] + s[:, None] * a + c[:, None] * b
    return np.stack([px, py], axis=-1)


def _point_segment_dist(
    p: NDArray[np.float64], a: NDArray[np.float64], b: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Distance from points p to segments a-b (broadcast over leading axes; last axis = 2) [m]."""
    ab = b - a
    ap = p - a
    denom = np.maximum(np.sum(ab * ab, axis=-1), 1e-300)
    t = np.clip(np.sum(ap * ab, axis=-1) / denom, 0.0, 1.0)
    d = ap - t[..., None] * ab
    out: NDArray[np.float64] = np.sqrt(np.sum(d * d, axis=-1))
    return out


def box_distances(
    ego: Box2D,
    centres_xy: ArrayLike,
    yaws: ArrayLike,
    lengths: ArrayLike,
    widths: ArrayLike,
) -> NDArray[np.float64]:
    """Vectorised minimum clearance [m] between ``ego`` and N boxes (0 where they overlap).

    Arguments as for :func:`overlaps_any`. Returns shape (N,).
    """
    xy = np.asarray(centres_xy, dtype=np.float64).reshape(-1, 2)
    n = xy.shape[0]
    yaw_b = np.broadcast_to(np.asarray(yaws, dtype=np.float64), (n,))
    hlb = np.broadcast_to(0.5 * np.asarray(lengths, dtype=np.float64), (n,))
    hwb = np.broadcast_to(0.5 * np.asarray(widths, dtype=np.float64), (n,))
    if n == 0:
        return np.zeros(0, dtype=np.float64)
    others = _corners_many(xy, yaw_b, hlb, hwb)  # (N, 4, 2)
    ego_c = ego.corners()  # (4, 2)
    ego_next = np.roll(ego_c, -1, axis=0)
    oth_next = np.roll(others, -1, axis=1)
    # ego corners (4) vs other edges (4): (N, 4 pts, 4 edges)
    d1 = _point_segment_dist(
        ego_c[None, :, None, :], others[:, None, :, :], oth_next[:, None, :, :]
    )
    # other corners (4) vs ego edges (4): (N, 4 pts, 4 edges)
    d2 = _point_segment_dist(
        others[:, :, None, :], ego_c[None, None, :, :], ego_next[None, None, :, :]
    )
    dist = np.minimum(d1.min(axis=(1, 2)), d2.min(axis=(1, 2)))
    hit = overlaps_any(ego, xy, yaw_b, 2.0 * hlb, 2.0 * hwb)
    dist[hit] = 0.0
    return dist


def box_distance(a: Box2D, b: Box2D) -> float:
    """Minimum clearance between two boxes [m]; 0 when they overlap.

    For disjoint convex polygons the minimum distance is attained between a vertex of one and
    an edge of the other, so 32 point-segment distances give the exact value.
    """
    if boxes_overlap(a, b):
        return 0.0
    pa = [tuple(p) for p in a.corners().tolist()]
    pb = [tuple(p) for p in b.corners().tolist()]
    best = math.inf
    for pts, poly in ((pa, pb), (pb, pa)):
        for k in range(4):
            ax, ay = poly[k]
            bx, by = poly[(k + 1) % 4]
            ex, ey = bx - ax, by - ay
            ee = ex * ex + ey * ey
            for px, py in pts:
                t = ((px - ax) * ex + (py - ay) * ey) / ee if ee > 0.0 else 0.0
                t = 0.0 if t < 0.0 else (1.0 if t > 1.0 else t)
                dx, dy = px - ax - t * ex, py - ay - t * ey
                d = math.hypot(dx, dy)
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
