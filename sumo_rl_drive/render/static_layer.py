"""The static part of a map picture: road surface and lane markings, per level.

Two steps, both cached:

1. :func:`map_geometry` turns a :class:`~sumo_rl_drive.road.base.RoadMap` into world-space
   shapes [m], sorted by level: lane outlines (centre line offset by +-width/2), junction
   outlines, solid and dashed marking lines, guard rails of raised roads. Each lane is cut where
   its centre line crosses :data:`RAISED_MIN_Z`; the pieces at or above it belong to the
   ``"raised"`` level, the rest (and junction areas, unless raised lanes run through them) to
   ``"ground"``.
2. :func:`map_layer` rasterises those shapes once per (map, pixels per metre, level) into a
   grayscale image of the whole map. The layer of level L draws the other level first and L on
   top, so the ego's own level is never hidden: on the underpass the underpass (road and
   markings) covers the bridge; on the bridge the bridge covers the underpass. A map without
   raised roads has one layer, shared by both levels.

Markings follow :meth:`RoadMap.marking_right` / :meth:`RoadMap.marking_left`: dashed between
lanes of one direction, solid at a road's outer edge and on the left edge of its leftmost lane
(the centre line SUMO's ``X`` and ``-X`` share), none on roads without markings and on junction
lanes. In the raster every marking is an antialiased line ``oversample`` pixels wide, so after
the ``oversample``-fold down-sampling of the crop it is about one output pixel wide, with a
near-white peak whatever its angle and sub-pixel position (without antialiasing, the staircase
of a thin diagonal line dims it to grey in places).
"""

from __future__ import annotations

import math
import threading
import time
import warnings
from collections import OrderedDict
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Literal, TypeVar

import cv2
import numpy as np
from numpy.typing import NDArray

from sumo_rl_drive.render.palette import GRAY, GrayPalette
from sumo_rl_drive.road.base import FloatArray, Marking, RoadMap
from sumo_rl_drive.road.polyline import offset_polyline

__all__ = [
    "DASH_GAP",
    "DASH_LENGTH",
    "LEVELS",
    "MAX_LAYER_PIXELS",
    "RAISED_MIN_Z",
    "Level",
    "LevelShapes",
    "MapGeometry",
    "Shapes",
    "StaticLayer",
    "clear_render_cache",
    "level_for_z",
    "map_geometry",
    "map_layer",
    "other_level",
    "to_fixed_point",
]

Level = Literal["ground", "raised"]
LEVELS: tuple[Level, Level] = ("ground", "raised")
RAISED_MIN_Z = 1.0  # a lane point this high or higher is on the raised level [m]
DASH_LENGTH = 3.0  # painted part of a dashed line [m]
DASH_GAP = 6.0  # gap between dashes [m]
MARGIN = 2.0  # empty border around the map in the raster [m]
MAX_SEGMENT = 20.0  # longer centre-line segments get intermediate vertices [m]
CHUNK = 40.0  # lane outlines are cut into pieces about this long [m]
MAX_LAYER_PIXELS = 48_000_000  # one layer's pixel budget (1 byte each); coarser beyond it
SHIFT = 4  # fractional bits of the fixed-point coordinates handed to OpenCV's drawing calls
_ONE = float(1 << SHIFT)
_CACHE_SIZE = 8


def level_for_z(z: float | None) -> Level:
    """The level [ground / raised] of a point at height ``z`` [m] (None: ground)."""
    return "raised" if z is not None and z >= RAISED_MIN_Z else "ground"


def other_level(level: Level) -> Level:
    """The level that is not ``level``."""
    return "ground" if level == "raised" else "raised"


def to_fixed_point(points: FloatArray, matrix: NDArray[np.float64]) -> NDArray[np.int32]:
    """World points (K, 2) [m] mapped by a 2 x 3 affine ``matrix`` to OpenCV fixed-point pixel
    coordinates (K, 2) with :data:`SHIFT` fractional bits."""
    px = points @ (matrix[:, :2].T * _ONE) + matrix[:, 2] * _ONE
    out: NDArray[np.int32] = np.rint(px).astype(np.int32)
    return out


# --------------------------------------------------------------------------- world-space shapes
class Shapes:
    """A list of polygons or polylines (each (K, 2) [m]) with their bounding boxes."""

    def __init__(self, items: Sequence[FloatArray]) -> None:
        self.items: tuple[FloatArray, ...] = tuple(items)
        if self.items:
            self.bbox = np.array(
                [[*it.min(axis=0), *it.max(axis=0)] for it in self.items], dtype=np.float64
            )
        else:
            self.bbox = np.zeros((0, 4), dtype=np.float64)

    def __len__(self) -> int:
        return len(self.items)

    def select(self, xmin: float, ymin: float, xmax: float, ymax: float) -> list[FloatArray]:
        """The shapes whose bounding box meets the rectangle [m]."""
        b = self.bbox
        hit = (b[:, 0] <= xmax) & (b[:, 2] >= xmin) & (b[:, 1] <= ymax) & (b[:, 3] >= ymin)
        return [self.items[i] for i in np.flatnonzero(hit)]

    def extent(self) -> tuple[float, float, float, float] | None:
        """(xmin, ymin, xmax, ymax) of all shapes [m], None when empty."""
        if not self.items:
            return None
        b = self.bbox
        return (
            float(b[:, 0].min()),
            float(b[:, 1].min()),
            float(b[:, 2].max()),
            float(b[:, 3].max()),
        )


@dataclass(frozen=True, eq=False)
class LevelShapes:
    """The static shapes of one level [m].

    Attributes:
        roads: lane outlines (closed polygons).
        junctions: junction-area outlines (closed polygons).
        solid: solid marking lines (polylines).
        dashed: the single dashes of dashed marking lines (polylines).
        rails: guard rails along the outer edge of raised roads (polylines; frames only).
    """

    roads: Shapes
    junctions: Shapes
    solid: Shapes
    dashed: Shapes
    rails: Shapes

    @property
    def empty(self) -> bool:
        return not (len(self.roads) or len(self.junctions))

    def extent(self) -> tuple[float, float, float, float] | None:
        """(xmin, ymin, xmax, ymax) of the level's road surface [m], None when empty."""
        boxes = [e for e in (self.roads.extent(), self.junctions.extent()) if e is not None]
        if not boxes:
            return None
        a = np.asarray(boxes)
        return (
            float(a[:, 0].min()),
            float(a[:, 1].min()),
            float(a[:, 2].max()),
            float(a[:, 3].max()),
        )


@dataclass(frozen=True, eq=False)
class MapGeometry:
    """A road map's static shapes split by level, and the area they cover.

    Attributes:
        bounds: (xmin, ymin, xmax, ymax) of all shapes plus a margin [m].
        levels: the shapes of each level.
        has_raised: whether any road rises to :data:`RAISED_MIN_Z` or above.
    """

    bounds: tuple[float, float, float, float]
    levels: dict[Level, LevelShapes]
    has_raised: bool

    def draw_order(self, level: Level) -> tuple[Level, ...]:
        """Levels bottom to top for an ego on ``level``: the other level first, its own last."""
        if not self.has_raised:
            return ("ground",)
        return (other_level(level), level)

    @classmethod
    def of(cls, road_map: RoadMap) -> MapGeometry:
        """Build the shapes of every lane and junction of ``road_map``."""
        acc: dict[Level, dict[str, list[FloatArray]]] = {
            lv: {"roads": [], "junctions": [], "solid": [], "dashed": [], "rails": []}
            for lv in LEVELS
        }
        raised_points: list[FloatArray] = []
        for lane in road_map.lanes.values():
            pts, runs = _split_by_level(_densify(_dedupe(lane.shape)))
            if len(pts) < 2:
                continue
            half = 0.5 * lane.width
            left = offset_polyline(pts, half)
            right = offset_polyline(pts, -half)
            cum = np.concatenate(
                [[0.0], np.cumsum(np.linalg.norm(np.diff(pts[:, :2], axis=0), axis=1))]
            )
            pieces = _chunk(runs, cum)
            for level, i0, i1 in pieces:
                outline = np.concatenate([left[i0 : i1 + 1], right[i0 : i1 + 1][::-1]])
                acc[level]["roads"].append(outline)
                if level == "raised" and lane.internal:
                    raised_points.append(pts[i0 : i1 + 1, :2])
            if not lane.internal and lane.right is None:
                acc["raised"]["rails"] += [
                    right[i0 : i1 + 1] for lv, i0, i1 in runs if lv == "raised"
                ]
            if lane.internal or not lane.markings:
                continue
            edges: list[tuple[Marking, FloatArray]] = [(road_map.marking_right(lane.id), right)]
            if lane.left is None:
                edges.append((road_map.marking_left(lane.id), left))
            for marking, line in edges:
                if marking is Marking.SOLID:  # whole runs: joins of line pieces would show
                    for level, i0, i1 in runs:
                        acc[level]["solid"].append(line[i0 : i1 + 1])
                elif marking is Marking.DASHED:
                    for level, dash in _dashes(line, cum, runs):
                        acc[level]["dashed"].append(dash)
        raised_junction_pts = np.concatenate(raised_points) if raised_points else None
        for poly in road_map.junction_polygons:
            outline = np.asarray(poly, dtype=np.float64)[:, :2]
            if len(outline) < 3:
                continue
            raised = raised_junction_pts is not None and _any_inside(outline, raised_junction_pts)
            acc["raised" if raised else "ground"]["junctions"].append(outline)
        levels = {lv: LevelShapes(**{k: Shapes(v) for k, v in acc[lv].items()}) for lv in LEVELS}
        boxes = [e for e in (levels[lv].extent() for lv in LEVELS) if e is not None]
        if not boxes:
            raise ValueError("the road map has no lanes to draw")
        a = np.asarray(boxes)
        bounds = (
            float(a[:, 0].min()) - MARGIN,
            float(a[:, 1].min()) - MARGIN,
            float(a[:, 2].max()) + MARGIN,
            float(a[:, 3].max()) + MARGIN,
        )
        return cls(bounds=bounds, levels=levels, has_raised=not levels["raised"].empty)


def _dedupe(shape: FloatArray) -> FloatArray:
    """Drop repeated consecutive points (they would give zero-length normals)."""
    pts = np.asarray(shape, dtype=np.float64)
    if pts.shape[1] == 2:
        pts = np.column_stack([pts, np.zeros(len(pts))])
    keep = np.ones(len(pts), dtype=bool)
    keep[1:] = np.linalg.norm(np.diff(pts[:, :2], axis=0), axis=1) > 1e-6
    return pts[keep]


def _densify(shape: FloatArray) -> FloatArray:
    """Add vertices so that no segment is longer than :data:`MAX_SEGMENT`."""
    seg = np.linalg.norm(np.diff(shape[:, :2], axis=0), axis=1)
    if len(seg) == 0 or seg.max() <= MAX_SEGMENT:
        return shape
    out = [shape[:1]]
    for i, length in enumerate(seg):
        k = max(1, math.ceil(length / MAX_SEGMENT))
        t = np.arange(1, k + 1)[:, None] / k
        out.append(shape[i] + t * (shape[i + 1] - shape[i]))
    return np.concatenate(out)


def _chunk(runs: list[tuple[Level, int, int]], cum: FloatArray) -> list[tuple[Level, int, int]]:
    """Cut runs into pieces of about :data:`CHUNK` metres (at vertices), so that drawing a
    frame handles only the pieces near the ego."""
    out: list[tuple[Level, int, int]] = []
    for level, i0, i1 in runs:
        start = i0
        for i in range(i0 + 1, i1 + 1):
            if i == i1 or cum[i] - cum[start] >= CHUNK:
                out.append((level, start, i))
                start = i
    return out


def _split_by_level(shape: FloatArray) -> tuple[FloatArray, list[tuple[Level, int, int]]]:
    """Insert a vertex wherever the centre line crosses :data:`RAISED_MIN_Z`, then cut it into
    runs of one level. Returns the points (M, 3) and (level, first vertex, last vertex) runs
    (adjacent runs share their boundary vertex)."""
    if len(shape) < 2:
        return shape, []
    z = shape[:, 2]
    out = [shape[0]]
    for i in range(len(shape) - 1):
        z0, z1 = z[i], z[i + 1]
        if (z0 >= RAISED_MIN_Z) != (z1 >= RAISED_MIN_Z):
            t = (RAISED_MIN_Z - z0) / (z1 - z0)
            if 1e-6 < t < 1.0 - 1e-6:
                out.append(shape[i] + t * (shape[i + 1] - shape[i]))
        out.append(shape[i + 1])
    pts = np.asarray(out)
    mid_z = 0.5 * (pts[:-1, 2] + pts[1:, 2])
    raised = mid_z >= RAISED_MIN_Z
    runs: list[tuple[Level, int, int]] = []
    start = 0
    for seg in range(1, len(raised) + 1):
        if seg == len(raised) or raised[seg] != raised[start]:
            runs.append(("raised" if raised[start] else "ground", start, seg))
            start = seg
    return pts, runs


def _dashes(
    line: FloatArray, cum: FloatArray, runs: list[tuple[Level, int, int]]
) -> list[tuple[Level, FloatArray]]:
    """The dashes of a dashed ``line`` (vertex-aligned with the centre line whose arc length is
    ``cum`` [m]), each cut at level boundaries: (level, polyline) pairs."""
    out: list[tuple[Level, FloatArray]] = []
    total = float(cum[-1])
    period = DASH_LENGTH + DASH_GAP
    starts = np.arange(0.5 * DASH_GAP, total, period)
    for level, i0, i1 in runs:
        sa, sb = float(cum[i0]), float(cum[i1])
        for a in starts[(starts < sb) & (starts + DASH_LENGTH > sa)]:
            lo, hi = max(float(a), sa), min(float(a) + DASH_LENGTH, sb, total)
            if hi - lo < 1e-3:
                continue
            s = np.concatenate([[lo], cum[(cum > lo) & (cum < hi)], [hi]])
            xy = np.column_stack([np.interp(s, cum, line[:, 0]), np.interp(s, cum, line[:, 1])])
            out.append((level, xy))
    return out


def _any_inside(outline: FloatArray, points: FloatArray) -> bool:
    lo, hi = outline.min(axis=0), outline.max(axis=0)
    near = points[np.all((points >= lo) & (points <= hi), axis=1)]
    contour = outline.astype(np.float32)
    return any(cv2.pointPolygonTest(contour, (float(px), float(py)), False) >= 0 for px, py in near)


# --------------------------------------------------------------------------- raster layers
@dataclass(frozen=True, eq=False)
class StaticLayer:
    """A level's static picture of a whole map, grayscale.

    Attributes:
        level: the level drawn on top.
        image: (H, W) uint8 raster; pixel (col, row) has its centre at world
            ``x = x0 + col / pixels_per_metre``, ``y = y0 - row / pixels_per_metre`` [m].
        pixels_per_metre: resolution [px/m].
        x0: world x of column 0's pixel centre [m].
        y0: world y of row 0's pixel centre [m] (the top row; rows run south).
        top_mask: (h, w) uint8, 255 where this level's own road surface or markings are drawn,
            over the area of the other level only (None when the map has a single level); used
            to put vehicles of the other level underneath.
        mask_offset: (col, row) of ``top_mask``'s pixel (0, 0) in ``image`` [px].
        build_seconds: time the rasterisation took [s].
    """

    level: Level
    image: NDArray[np.uint8]
    pixels_per_metre: float
    x0: float
    y0: float
    top_mask: NDArray[np.uint8] | None
    mask_offset: tuple[int, int]
    build_seconds: float

    @property
    def nbytes(self) -> int:
        """Memory of the raster and mask [bytes]."""
        return self.image.nbytes + (0 if self.top_mask is None else self.top_mask.nbytes)

    def world_to_raster(self) -> NDArray[np.float64]:
        """2 x 3 affine matrix from world [m] to raster pixels [px]."""
        r = self.pixels_per_metre
        return np.array([[r, 0.0, -r * self.x0], [0.0, -r, r * self.y0]], dtype=np.float64)

    def raster_to_world(self) -> NDArray[np.float64]:
        """2 x 3 affine matrix from raster pixels [px] to world [m]."""
        k = 1.0 / self.pixels_per_metre
        return np.array([[k, 0.0, self.x0], [0.0, -k, self.y0]], dtype=np.float64)


def paint_level(
    image: NDArray[np.uint8],
    shapes: LevelShapes,
    matrix: NDArray[np.float64],
    road: int,
    marking: int,
    marking_thickness: int,
) -> None:
    """Draw one level's road surface (value ``road``) and markings (value ``marking``,
    ``marking_thickness`` px wide) into a grayscale ``image`` through the world-to-pixel affine
    ``matrix``."""
    for poly in (*shapes.roads.items, *shapes.junctions.items):
        cv2.fillPoly(image, [to_fixed_point(poly, matrix)], road, cv2.LINE_8, SHIFT)
    lines = [to_fixed_point(p, matrix) for p in (*shapes.solid.items, *shapes.dashed.items)]
    if lines:
        cv2.polylines(image, lines, False, marking, marking_thickness, cv2.LINE_AA, SHIFT)


def _rasterise(
    geometry: MapGeometry,
    pixels_per_metre: float,
    level: Level,
    marking_px: int,
    palette: GrayPalette,
) -> StaticLayer:
    t0 = time.perf_counter()
    xmin, ymin, xmax, ymax = geometry.bounds
    r = pixels_per_metre
    w = math.ceil((xmax - xmin) * r) + 1
    h = math.ceil((ymax - ymin) * r) + 1
    if w * h > MAX_LAYER_PIXELS:
        r_fit = r * math.sqrt(MAX_LAYER_PIXELS / (w * h)) * 0.999
        warnings.warn(
            f"the map ({xmax - xmin:.0f} m x {ymax - ymin:.0f} m) at {r:.3g} px/m exceeds "
            f"{MAX_LAYER_PIXELS / 1e6:.0f} M pixels per layer; rasterising at {r_fit:.3g} px/m",
            stacklevel=3,
        )
        r = r_fit
        w = math.ceil((xmax - xmin) * r) + 1
        h = math.ceil((ymax - ymin) * r) + 1
    x0, y0 = xmin, ymax
    matrix = np.array([[r, 0.0, -r * x0], [0.0, -r, r * y0]], dtype=np.float64)
    thickness = max(1, round(marking_px * r / pixels_per_metre))
    image = np.full((h, w), palette.off_road, dtype=np.uint8)
    for lv in geometry.draw_order(level):
        paint_level(image, geometry.levels[lv], matrix, palette.road, palette.marking, thickness)
    top_mask: NDArray[np.uint8] | None = None
    offset = (0, 0)
    other = geometry.levels[other_level(level)].extent() if geometry.has_raised else None
    if other is not None:
        c0 = max(0, math.floor((other[0] - x0) * r) - 2)
        c1 = min(w - 1, math.ceil((other[2] - x0) * r) + 2)
        r0 = max(0, math.floor((y0 - other[3]) * r) - 2)
        r1 = min(h - 1, math.ceil((y0 - other[1]) * r) + 2)
        top_mask = np.zeros((r1 - r0 + 1, c1 - c0 + 1), dtype=np.uint8)
        shifted = matrix.copy()
        shifted[:, 2] -= (c0, r0)
        paint_level(top_mask, geometry.levels[level], shifted, 255, 255, thickness)
        offset = (c0, r0)
    return StaticLayer(
        level=level,
        image=image,
        pixels_per_metre=r,
        x0=x0,
        y0=y0,
        top_mask=top_mask,
        mask_offset=offset,
        build_seconds=time.perf_counter() - t0,
    )


# --------------------------------------------------------------------------- caches
_T = TypeVar("_T")
_K = TypeVar("_K")
_LOCK = threading.RLock()
_GEOMETRY: OrderedDict[int, tuple[RoadMap, MapGeometry]] = OrderedDict()
_LAYERS: OrderedDict[tuple[int, float, int, Level], tuple[RoadMap, StaticLayer]] = OrderedDict()


def _lru_get(
    cache: OrderedDict[_K, tuple[RoadMap, _T]], key: _K, road_map: RoadMap, build: Callable[[], _T]
) -> _T:
    with _LOCK:
        hit = cache.get(key)
        if hit is not None and hit[0] is road_map:
            cache.move_to_end(key)
            return hit[1]
        value = build()
        cache[key] = (road_map, value)  # the reference keeps id(road_map) unique while cached
        while len(cache) > _CACHE_SIZE:
            cache.popitem(last=False)
        return value


def map_geometry(road_map: RoadMap) -> MapGeometry:
    """The static shapes of ``road_map``, built once per road-map object and cached
    (:meth:`SumoRoadMap.from_network` hands out one object per network file)."""
    return _lru_get(_GEOMETRY, id(road_map), road_map, lambda: MapGeometry.of(road_map))


def map_layer(
    road_map: RoadMap,
    pixels_per_metre: float,
    level: Level = "ground",
    oversample: int = 1,
    palette: GrayPalette = GRAY,
) -> StaticLayer:
    """The grayscale raster of ``road_map`` at ``pixels_per_metre`` [px/m] with ``level`` on top.

    Rasterised once per (map, resolution, level, oversample) and cached in memory (LRU of
    8 layers). ``oversample`` is the factor the crop will down-sample by; markings are drawn
    ``oversample`` px wide, one output pixel after it. Maps without raised roads share one layer
    for both levels. Beyond :data:`MAX_LAYER_PIXELS` the resolution is lowered (with a warning).
    """
    geometry = map_geometry(road_map)
    if not geometry.has_raised:
        level = "ground"
    ppm = round(float(pixels_per_metre), 6)
    key = (id(road_map), ppm, int(oversample), level)

    def build() -> StaticLayer:
        return _rasterise(geometry, ppm, level, int(oversample), palette)

    if palette != GRAY:
        return build()  # uncommon palettes are not cached
    return _lru_get(_LAYERS, key, road_map, build)


def clear_render_cache() -> None:
    """Forget all cached shapes and layers (frees their memory)."""
    with _LOCK:
        _GEOMETRY.clear()
        _LAYERS.clear()
