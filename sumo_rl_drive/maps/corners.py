"""Sharp corners inside imported edges, rounded into arcs a car can drive.

An OpenStreetMap way often bends at a single node (a block's corner), which netconvert keeps as
a sharp corner of the edge's shape. SUMO's vehicles follow such a corner as it is; a car of
ours, whose body must stay on its lane, cannot: a 4.7 m car has no way round a 90-degree corner
of a 3 m lane. :func:`round_corners` replaces every corner of an edge shape that turns by more
than :data:`SHARP` with an arc of the given radius (smaller where the segments beside it are
short), sampled every :data:`ARC_STEP`, in the plain ``.edg.xml`` that the map is built from.
"""

from __future__ import annotations

import math
from pathlib import Path
from xml.etree import ElementTree

CORNER_RADIUS = 10.0  # the importer's default radius of the arcs [m]
SHARP = math.radians(30.0)  # corners turning by more than this are rounded [rad]
ARC_STEP = math.radians(10.0)  # an arc's points are at most this far apart in heading [rad]
SHARE = 0.45  # an arc takes at most this share of each segment beside its corner [-]

Point = tuple[float, float]


def _arc(a: Point, p: Point, b: Point, radius: float) -> list[Point] | None:
    """The points replacing corner ``p`` between ``a`` and ``b`` (None: not sharp)."""
    ux, uy = p[0] - a[0], p[1] - a[1]
    vx, vy = b[0] - p[0], b[1] - p[1]
    lu, lv = math.hypot(ux, uy), math.hypot(vx, vy)
    if lu == 0.0 or lv == 0.0:
        return None
    ux, uy, vx, vy = ux / lu, uy / lu, vx / lv, vy / lv
    cross, dot = ux * vy - uy * vx, ux * vx + uy * vy
    turn = math.atan2(abs(cross), dot)  # [0, pi]
    if turn <= SHARP or turn >= math.pi - 1e-6:
        return None
    half = math.tan(turn / 2.0)
    tangent = min(radius * half, SHARE * lu, SHARE * lv)
    r = tangent / half
    side = 1.0 if cross > 0 else -1.0  # left turn: the centre lies to the left
    t1 = (p[0] - ux * tangent, p[1] - uy * tangent)
    cx, cy = t1[0] - uy * side * r, t1[1] + ux * side * r
    start = math.atan2(t1[1] - cy, t1[0] - cx)
    steps = max(2, math.ceil(turn / ARC_STEP))
    return [
        (cx + r * math.cos(start + side * turn * k / steps),
         cy + r * math.sin(start + side * turn * k / steps))
        for k in range(steps + 1)
    ]  # fmt: skip


def round_shape(points: list[Point], radius: float) -> tuple[list[Point], int]:
    """``points`` with each sharp interior corner replaced by an arc; and how many were."""
    out, rounded = [points[0]], 0
    for i in range(1, len(points) - 1):
        arc = _arc(points[i - 1], points[i], points[i + 1], radius)
        if arc is None:
            out.append(points[i])
        else:
            out.extend(arc)
            rounded += 1
    out.append(points[-1])
    return out, rounded


def round_corners(edg: Path, radius: float) -> int:
    """Round the sharp corners of every 2-D edge shape in the plain edge file ``edg`` (in
    place) with ``radius`` [m]; returns how many corners were rounded (0: the file is left as
    it is). Shapes with heights (x,y,z points) are kept as they are."""
    if radius <= 0.0:
        return 0
    tree = ElementTree.parse(edg)
    total = 0
    for edge in tree.getroot().iter("edge"):
        shape = edge.get("shape")
        if not shape:
            continue
        coords = [c.split(",") for c in shape.split()]
        if len(coords) < 3 or any(len(c) != 2 for c in coords):
            continue
        points = [(float(c[0]), float(c[1])) for c in coords]
        new, rounded = round_shape(points, radius)
        if rounded:
            edge.set("shape", " ".join(f"{x:.2f},{y:.2f}" for x, y in new))
            total += rounded
    if total:
        tree.write(edg, encoding="UTF-8", xml_declaration=True)
    return total
