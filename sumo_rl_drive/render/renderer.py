"""Headless top-down renderer: grayscale observations and RGB frames around an ego vehicle.

Observation (:meth:`TopDownRenderer.observation`): one ``cv2.warpAffine`` crops the cached
static layer of the ego's level (:mod:`sumo_rl_drive.render.static_layer`) into the
heading-up ego frame (rotation, translation and down-scaling in one affine matrix), then one
``cv2.fillConvexPoly`` per vehicle draws its rotated rectangle in output pixels (corners of all
vehicles computed at once, one numpy matrix product; with more than :data:`CULL_ABOVE` boxes
those outside the image are dropped first), and the ego last.

Frame (:meth:`TopDownRenderer.frame`): RGB for people and videos. Drawn from the vector shapes
of the map each call (only those near the ego), so it is sharp at any size without a fine
raster of the whole map; antialiased lines, guard rails on raised roads, optional route and
target.

Levels at an overpass: each vehicle's level follows from its z (:func:`level_for_z`).
Vehicles of the other level are drawn *under* the ego level's road: first the other level's
road, then those vehicles, then the ego level's road and markings on top, then the ego level's
vehicles and the ego. So where the bridge crosses the underpass, an ego on the underpass does
not see the bridge traffic overhead, and an ego on the bridge does not see the traffic below
it; elsewhere vehicles of both levels show. Without a z column every vehicle counts as being on
the ego's level.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from enum import IntEnum

import cv2
import numpy as np
from numpy.typing import ArrayLike, NDArray

from sumo_rl_drive.common.jit import njit
from sumo_rl_drive.render.palette import GRAY, RGB, GrayPalette, RgbPalette
from sumo_rl_drive.render.signals import StopLines
from sumo_rl_drive.render.static_layer import (
    RAISED_MIN_Z,
    SHIFT,
    Level,
    MapGeometry,
    StaticLayer,
    level_for_z,
    map_geometry,
    map_layer,
    to_fixed_point,
)
from sumo_rl_drive.render.view import DEFAULT_VIEW, ViewConfig, world_to_pixel_matrix
from sumo_rl_drive.road.base import FloatArray, RoadMap

__all__ = ["EgoPose", "TopDownRenderer", "VehicleKind", "Vehicles", "VehiclesLike"]

UInt8Array = NDArray[np.uint8]
EgoPose = Sequence[float]
"""(x [m], y [m], yaw [rad, CCW from +x]) or (x, y, yaw, z [m]) of the ego body centre."""

_ONE = float(1 << SHIFT)
DEFAULT_EGO_SIZE = (4.72, 1.85)  # VehicleConfig's default body length, width [m]
MARKING_WIDTH_RGB = 0.15  # painted line width in frames [m] (at least 1 px)
RAIL_WIDTH_RGB = 0.4  # guard-rail line width in frames [m] (at least 2 px)
CULL_ABOVE = 16  # with more boxes than this, those outside the image are dropped first


class VehicleKind(IntEnum):
    """What a box is: drawn in different shades."""

    VEHICLE = 0
    OBSTACLE = 1
    EGO = 2  # a learning car (in frames drawn like the ego; observations never get one)


@dataclass(frozen=True, slots=True)
class Vehicles:
    """Boxes of N other road users, packed in one (N, 7) float array.

    Columns of :attr:`data`: body-centre x [m], body-centre y [m], yaw [rad, CCW from +x],
    length [m], width [m], z of the body centre [m], kind (:class:`VehicleKind` code).

    Attributes:
        data: the (N, 7) array.
        has_z: whether the z column is given; without it every box counts as being on the
            ego's level.
        has_kind: whether the kind column is given; without it every box is a vehicle.
    """

    data: FloatArray
    has_z: bool = False
    has_kind: bool = False

    def __len__(self) -> int:
        return int(self.data.shape[0])

    @property
    def x(self) -> FloatArray:
        """Body-centre x [m], (N,)."""
        return self.data[:, 0]

    @property
    def y(self) -> FloatArray:
        """Body-centre y [m], (N,)."""
        return self.data[:, 1]

    @property
    def yaw(self) -> FloatArray:
        """Heading [rad], counter-clockwise from +x, (N,)."""
        return self.data[:, 2]

    @property
    def length(self) -> FloatArray:
        """Bumper to bumper [m], (N,)."""
        return self.data[:, 3]

    @property
    def width(self) -> FloatArray:
        """Body width [m], (N,)."""
        return self.data[:, 4]

    @property
    def z(self) -> FloatArray | None:
        """Body-centre height [m], (N,), or None when not given."""
        return self.data[:, 5] if self.has_z else None

    @property
    def kind(self) -> NDArray[np.int64] | None:
        """:class:`VehicleKind` codes, (N,), or None when not given."""
        return self.data[:, 6].astype(np.int64) if self.has_kind else None

    @classmethod
    def of(
        cls,
        x: ArrayLike,
        y: ArrayLike,
        yaw: ArrayLike,
        length: ArrayLike = 4.5,
        width: ArrayLike = 1.8,
        z: ArrayLike | None = None,
        kind: ArrayLike | None = None,
    ) -> Vehicles:
        """Build from array-likes [m, m, rad, m, m, m, code]; scalars broadcast to the length
        of ``x``."""
        xs = np.atleast_1d(np.asarray(x, dtype=np.float64))
        data = np.zeros((xs.shape[0], 7), dtype=np.float64)
        data[:, 0] = xs
        data[:, 1] = y
        data[:, 2] = yaw
        data[:, 3] = length
        data[:, 4] = width
        if z is not None:
            data[:, 5] = z
        if kind is not None:
            data[:, 6] = kind
        return cls(data, has_z=z is not None, has_kind=kind is not None)

    @classmethod
    def from_array(cls, array: ArrayLike) -> Vehicles:
        """From an (N, 5 to 7) array of columns x, y, yaw, length, width[, z[, kind]]
        (an (N, 7) float64 array is used as it is, without a copy)."""
        a = np.asarray(array, dtype=np.float64)
        if a.size == 0:
            return cls.empty()
        if a.ndim != 2 or not 5 <= a.shape[1] <= 7:
            raise ValueError(
                f"vehicle array of shape {a.shape}: expected (N, 5..7) with columns "
                "x, y, yaw, length, width[, z[, kind]]"
            )
        cols = a.shape[1]
        if cols < 7:
            data = np.zeros((a.shape[0], 7), dtype=np.float64)
            data[:, :cols] = a
            a = data
        return cls(a, has_z=cols > 5, has_kind=cols > 6)

    @classmethod
    def empty(cls) -> Vehicles:
        """No vehicles."""
        return cls(np.zeros((0, 7), dtype=np.float64))


VehiclesLike = Vehicles | NDArray[np.float64] | None
"""A :class:`Vehicles`, an (N, 5..7) array (see :meth:`Vehicles.from_array`) or None."""


def _as_vehicles(vehicles: VehiclesLike) -> Vehicles | None:
    if vehicles is None:
        return None
    v = vehicles if isinstance(vehicles, Vehicles) else Vehicles.from_array(vehicles)
    return v if v.data.shape[0] else None


def _pose(ego_pose: EgoPose) -> tuple[float, float, float, float]:
    if len(ego_pose) == 4:
        x, y, yaw, z = ego_pose
        return float(x), float(y), float(yaw), float(z)
    x, y, yaw = ego_pose
    return float(x), float(y), float(yaw), 0.0


def _box_corners(
    data: FloatArray,
    a11: float,
    a12: float,
    b1: float,
    a21: float,
    a22: float,
    b2: float,
    scale: float,
) -> FloatArray:
    """Corner pixels (N, 4, 2) [px, times ``scale``] of the boxes in ``data`` (N, >= 5:
    x, y, yaw, length, width) through the world-to-pixel map ``[col, row] = A [x, y] + b``,
    corners front-right, front-left, rear-left, rear-right (as ``Box2D.corners``).

    One explicit formula per corner, the same with numba (see :mod:`sumo_rl_drive.common.jit`)
    and in Python, so both give the same pixels."""
    n = data.shape[0]
    out = np.empty((n, 4, 2), dtype=np.float64)
    for i in range(n):
        x = data[i, 0]
        y = data[i, 1]
        c = math.cos(data[i, 2])
        s = math.sin(data[i, 2])
        hl = 0.5 * data[i, 3]
        hw = 0.5 * data[i, 4]
        fx, fy = hl * c, hl * s  # half the body along its axis
        lx, ly = -hw * s, hw * c  # half the body to its left
        for k in range(4):
            f = 1.0 if k < 2 else -1.0  # front, front, rear, rear
            g = -1.0 if k == 0 or k == 3 else 1.0  # right, left, left, right
            wx = x + f * fx + g * lx
            wy = y + f * fy + g * ly
            out[i, k, 0] = (a11 * wx + a12 * wy + b1) * scale
            out[i, k, 1] = (a21 * wx + a22 * wy + b2) * scale
    return out


_BOX_CORNERS: Callable[..., FloatArray] | None = None


def _box_pixels(data: FloatArray, m: NDArray[np.float64], scale: float = 1.0) -> FloatArray:
    """Corner pixels (N, 4, 2) [px, times ``scale``] of the boxes in ``data`` (N, >= 5:
    x, y, yaw, length, width) through the world-to-pixel matrix ``m`` (2 x 3), corners
    front-right, front-left, rear-left, rear-right."""
    return _corners_px(
        data,
        float(m[0, 0]), float(m[0, 1]), float(m[0, 2]),
        float(m[1, 0]), float(m[1, 1]), float(m[1, 2]),
        float(scale),
    )  # fmt: skip


def _corners_px(
    data: FloatArray,
    a11: float,
    a12: float,
    b1: float,
    a21: float,
    a22: float,
    b2: float,
    scale: float,
) -> FloatArray:
    """:func:`_box_corners`, compiled at the first call when numba is available."""
    global _BOX_CORNERS
    if _BOX_CORNERS is None:
        _BOX_CORNERS = njit(_box_corners) or _box_corners
    corners: FloatArray = _BOX_CORNERS(
        np.ascontiguousarray(data, dtype=np.float64), a11, a12, b1, a21, a22, b2, scale
    )
    return corners


def _transform_all(items: list[FloatArray], m: NDArray[np.float64]) -> list[NDArray[np.int32]]:
    """World polylines/polygons [m] to fixed-point pixel arrays, in one numpy pass."""
    if not items:
        return []
    fixed = to_fixed_point(np.concatenate(items), m)
    ends = np.cumsum([len(a) for a in items[:-1]])
    return np.split(fixed, ends) if len(items) > 1 else [fixed]


OUTSIDE_MARGIN = 2.0
""":func:`_all_outside` calls a box outside only this far beyond the image edge [px]: far more
than the rounding of its corner pixels."""


def _all_outside(
    data: FloatArray,
    a11: float,
    a12: float,
    b1: float,
    a21: float,
    a22: float,
    b2: float,
    ppm: float,
    width: int,
    height: int,
) -> bool:
    """Whether every box of ``data`` (N, >= 5: x, y, yaw, length, width [m]) lies beyond the
    edge of a ``width`` x ``height`` px image by more than OUTSIDE_MARGIN, judged from its
    centre's pixel through ``[col, row] = A [x, y] + b`` (A: a rotation scaled by ``ppm``
    [px/m]) and its half diagonal: such boxes leave no pixel. Plain floats (a few boxes)."""
    left, top = -0.5 - OUTSIDE_MARGIN, -0.5 - OUTSIDE_MARGIN
    right, bottom = width - 0.5 + OUTSIDE_MARGIN, height - 0.5 + OUTSIDE_MARGIN
    for x, y, _, length, box_width, *_rest in data.tolist():
        col, row = a11 * x + a12 * y + b1, a21 * x + a22 * y + b2
        r = 0.5 * ppm * math.hypot(length, box_width)
        if not (col + r < left or col - r > right or row + r < top or row - r > bottom):
            return False  # (NaN too: not surely outside)
    return True


def _visible(corners: FloatArray, width: int, height: int, scale: float) -> NDArray[np.bool_]:
    """Which boxes (corners (N, 4, 2) in pixels times ``scale``) reach into a ``width`` x
    ``height`` px image (which spans -0.5 to width - 0.5, -0.5 to height - 0.5)."""
    lo = corners.min(axis=1)
    hi = corners.max(axis=1)
    edge = -0.5 * scale
    vis: NDArray[np.bool_] = (
        (hi[:, 0] >= edge)
        & (lo[:, 0] <= (width - 0.5) * scale)
        & (hi[:, 1] >= edge)
        & (lo[:, 1] <= (height - 0.5) * scale)
    )
    return vis


class TopDownRenderer:
    """Ego-centric, heading-up top-down pictures of a road map with vehicles on it.

    Args:
        road_map: the roads to draw.
        view: geometry of the observation (default 30 m ahead, 10 m behind, 20 m aside,
            84 x 84 px).
        frame_view: extent of the RGB frames (default: the same as ``view``; the frame's
            size sets only its resolution).
        ego_size: default (length, width) of the ego body [m].
        gray: grayscale values of the observation.
        rgb: colours of the frames.
    """

    def __init__(
        self,
        road_map: RoadMap,
        view: ViewConfig = DEFAULT_VIEW,
        frame_view: ViewConfig | None = None,
        ego_size: tuple[float, float] = DEFAULT_EGO_SIZE,
        gray: GrayPalette = GRAY,
        rgb: RgbPalette = RGB,
    ) -> None:
        self.road_map = road_map
        self.view = view
        self.frame_view = frame_view or view
        self.ego_size = (float(ego_size[0]), float(ego_size[1]))
        self.gray = gray
        self.rgb = rgb
        self.geometry: MapGeometry = map_geometry(road_map)
        self._layers: dict[Level, StaticLayer] = {}
        self._ppm = view.pixels_per_metre
        self._cx, self._cy = view.ego_pixel
        self._size = (view.width, view.height)
        self._multi_level = self.geometry.has_raised
        self._ego_boxes: dict[tuple[float, float], NDArray[np.int32]] = {}
        self._crop = np.empty((2, 3), dtype=np.float64)  # observation's warp matrix, per call
        self._backgrounds: dict[tuple[int, int], UInt8Array] = {}
        self._kind_rgb = (rgb.vehicle, rgb.obstacle, rgb.ego)
        self.stop_lines = StopLines(road_map) if getattr(road_map, "signals", ()) else None
        """the traffic lights' stop lines (None: a map without lights)"""
        self._gray_signals = gray.signals()
        self._rgb_signals = rgb.signals()
        self._reach = view.radius()

    # ------------------------------------------------------------------ static layers
    def layer(self, level: Level) -> StaticLayer:
        """The cached static layer with ``level`` on top (rasterised on first use)."""
        got = self._layers.get(level)
        if got is None:
            got = map_layer(
                self.road_map,
                self.view.raster_pixels_per_metre,
                level,
                oversample=self.view.oversample,
                palette=self.gray,
            )
            self._layers[level] = got
        return got

    # ------------------------------------------------------------------ observation
    def crop_matrix(self, ego_pose: EgoPose) -> NDArray[np.float64]:
        """The 2 x 3 affine matrix taking the static layer of the ego's level (raster pixels)
        to observation pixels: rotation, translation and down-scaling in one (the same matrix
        :meth:`observation` builds inline)."""
        x, y, yaw, z = _pose(ego_pose)
        layer = self.layer(self.level_of(z))
        m = world_to_pixel_matrix(x, y, yaw, self._ppm, self._cx, self._cy)
        r2w = layer.raster_to_world()
        out = np.empty((2, 3), dtype=np.float64)
        out[:, :2] = m[:, :2] @ r2w[:, :2]
        out[:, 2] = m[:, :2] @ r2w[:, 2] + m[:, 2]
        return out

    def observation(
        self,
        ego_pose: EgoPose,
        vehicles: VehiclesLike = None,
        ego_size: tuple[float, float] | None = None,
        signals: Mapping[str, str] | None = None,
    ) -> UInt8Array:
        """The grayscale observation, shape (1, height, width) uint8.

        Args:
            ego_pose: (x, y, yaw[, z]) of the ego body centre [m, m, rad, m].
            vehicles: other road users (see :class:`Vehicles`); the ego must not be among them.
            ego_size: (length, width) of the ego body [m]; default the renderer's.
            signals: traffic light id -> SUMO state string: stop lines drawn in their state
                (:mod:`sumo_rl_drive.render.signals`); None draws none.
        """
        x, y, yaw, z = _pose(ego_pose)
        level: Level = "raised" if self._multi_level and z >= RAISED_MIN_Z else "ground"
        layer = self._layers.get(level) or self.layer(level)
        w, h = self._size
        # world -> observation pixel: [col, row] = A @ [x, y] + b
        c, s = math.cos(yaw), math.sin(yaw)
        p = self._ppm
        a11, a12, a21, a22 = p * s, -p * c, -p * c, -p * s
        b1 = self._cx - a11 * x - a12 * y
        b2 = self._cy - a21 * x - a22 * y
        # raster pixel -> world -> observation pixel, folded into one matrix
        k = 1.0 / layer.pixels_per_metre
        x0, y0 = layer.x0, layer.y0
        crop = self._crop  # (reused: filling six entries costs less than a new array)
        crop[0, 0], crop[0, 1], crop[0, 2] = a11 * k, -a12 * k, a11 * x0 + a12 * y0 + b1
        crop[1, 0], crop[1, 1], crop[1, 2] = a21 * k, -a22 * k, a21 * x0 + a22 * y0 + b2
        out = np.empty((1, h, w), dtype=np.uint8)
        img = out[0]
        cv2.warpAffine(
            layer.image,
            crop,
            (w, h),
            dst=img,
            flags=cv2.INTER_LINEAR,
            borderMode=cv2.BORDER_CONSTANT,
            borderValue=self.gray.off_road,
        )
        if signals and self.stop_lines is not None:
            world = np.array([[a11, a12, b1], [a21, a22, b2]])
            self.stop_lines.draw(img, world, (x, y), self._reach, signals, self._gray_signals)
        v = _as_vehicles(vehicles)
        if v is not None and _all_outside(v.data, a11, a12, b1, a21, a22, b2, p, w, h):
            v = None  # (drawn, they would leave no pixel: OpenCV clips them)
        if v is not None:
            corners = _corners_px(v.data, a11, a12, b1, a21, a22, b2, _ONE)
            fixed = np.rint(corners).astype(np.int32)
            # culling costs more than drawing a few boxes off the image (OpenCV clips them)
            shown = _visible(corners, w, h, _ONE) if len(v) > CULL_ABOVE else None
            if v.has_z and layer.top_mask is not None:
                other = (v.data[:, 5] >= RAISED_MIN_Z) != (level == "raised")
                if shown is not None:
                    other &= shown
                if other.any():
                    clean = img.copy()
                    self._fill(img, v, fixed, other)
                    self._cover(img, clean, layer, crop)
                    shown = ~other if shown is None else shown & ~other
            self._fill(img, v, fixed, shown)
        cv2.fillConvexPoly(img, self._ego_box(ego_size), self.gray.ego, cv2.LINE_8, SHIFT)
        return out

    def _fill(
        self,
        img: UInt8Array,
        v: Vehicles,
        fixed: NDArray[np.int32],
        which: NDArray[np.bool_] | None,
    ) -> None:
        """Fill the boxes ``which`` (None: all) of ``v`` (corners ``fixed``) into ``img``."""
        polys = fixed if which is None else fixed[which]
        if v.has_kind:
            kinds = v.data[:, 6] if which is None else v.data[which, 6]
            obstacle, vehicle = self.gray.obstacle, self.gray.vehicle
            shades = [obstacle if k != 0 else vehicle for k in kinds.tolist()]
            for poly, shade in zip(polys, shades, strict=True):
                cv2.fillConvexPoly(img, poly, shade, cv2.LINE_8, SHIFT)
        else:
            shade = self.gray.vehicle
            for poly in polys:
                cv2.fillConvexPoly(img, poly, shade, cv2.LINE_8, SHIFT)

    def _cover(
        self, img: UInt8Array, clean: UInt8Array, layer: StaticLayer, crop: FloatArray
    ) -> None:
        """Put the ego level's road back over what was drawn on ``img`` (from ``clean``)."""
        assert layer.top_mask is not None
        c0, r0 = layer.mask_offset
        mm = crop.copy()
        mm[:, 2] += crop[:, 0] * c0 + crop[:, 1] * r0
        h, w = img.shape
        mask = cv2.warpAffine(layer.top_mask, mm, (w, h), flags=cv2.INTER_NEAREST, borderValue=0)
        np.copyto(img, clean, where=mask > 0)

    def _ego_box(self, ego_size: tuple[float, float] | None) -> NDArray[np.int32]:
        size = self.ego_size if ego_size is None else ego_size
        box = self._ego_boxes.get(size)
        if box is None:
            hl, hw = 0.5 * size[0] * self._ppm, 0.5 * size[1] * self._ppm
            cx, cy = self._cx, self._cy
            pts = np.array(
                [[cx + hw, cy - hl], [cx - hw, cy - hl], [cx - hw, cy + hl], [cx + hw, cy + hl]]
            )
            box = np.rint(pts * _ONE).astype(np.int32)
            self._ego_boxes[size] = box
        return box

    # ------------------------------------------------------------------ RGB frame
    def frame(
        self,
        ego_pose: EgoPose,
        vehicles: VehiclesLike = None,
        size: tuple[int, int] = (480, 480),
        ego_size: tuple[float, float] | None = None,
        route: ArrayLike | None = None,
        target: tuple[float, float] | None = None,
        draw_ego: bool = True,
        signals: Mapping[str, str] | None = None,
    ) -> UInt8Array:
        """An RGB picture of the same view, shape (height, width, 3) uint8.

        Args:
            ego_pose: (x, y, yaw[, z]) of the ego body centre [m, m, rad, m].
            vehicles: other road users (see :class:`Vehicles`).
            size: (height, width) [px]; the view extent is ``frame_view``'s, fitted and centred.
            ego_size: (length, width) of the ego body [m]; default the renderer's.
            route: optional (K, 2) polyline [m] drawn over the road (e.g. the planned route).
            target: optional (x, y) [m] marked with a ring (e.g. the navigation target).
            draw_ego: False draws no ego box at the pose (a scene view centred elsewhere,
                its learning cars given as :attr:`VehicleKind.EGO` vehicles).
            signals: traffic light id -> SUMO state string: stop lines in their colours.
        """
        x, y, yaw, z = _pose(ego_pose)
        h, w = int(size[0]), int(size[1])
        fv = self.frame_view
        ppm, cx, cy = fv.fit(h, w)
        m = world_to_pixel_matrix(x, y, yaw, ppm, cx, cy)
        pal = self.rgb
        img = self._background(h, w).copy()
        level: Level = "raised" if self._multi_level and z >= RAISED_MIN_Z else "ground"
        reach = fv.radius(h, w)
        box = (x - reach, y - reach, x + reach, y + reach)
        mark_px = max(1, round(MARKING_WIDTH_RGB * ppm))
        rail_px = max(2, round(RAIL_WIDTH_RGB * ppm))

        v = _as_vehicles(vehicles)
        fixed = None
        shown = other = np.zeros(0, dtype=bool)
        if v is not None:
            corners = _box_pixels(v.data, m, _ONE)
            fixed = np.rint(corners).astype(np.int32)
            shown = _visible(corners, w, h, _ONE)
            other = np.zeros(len(v), dtype=bool)
            if v.has_z and self._multi_level:
                other = shown & ((v.data[:, 5] >= RAISED_MIN_Z) != (level == "raised"))
        for lv in self.geometry.draw_order(level):
            shapes = self.geometry.levels[lv]
            surface = pal.raised_road if lv == "raised" else pal.road
            for poly in _transform_all(shapes.roads.select(*box), m):
                cv2.fillPoly(img, [poly], surface, cv2.LINE_8, SHIFT)
            for poly in _transform_all(shapes.junctions.select(*box), m):
                cv2.fillPoly(img, [poly], pal.junction, cv2.LINE_8, SHIFT)
            lines = _transform_all([*shapes.solid.select(*box), *shapes.dashed.select(*box)], m)
            if lines:
                cv2.polylines(img, lines, False, pal.marking, mark_px, cv2.LINE_AA, SHIFT)
            rails = _transform_all(shapes.rails.select(*box), m)
            if rails:
                cv2.polylines(img, rails, False, pal.rail, rail_px, cv2.LINE_AA, SHIFT)
            if lv != level and v is not None and fixed is not None:
                self._fill_rgb(img, v, fixed, other, ppm)
        if signals and self.stop_lines is not None:
            self.stop_lines.draw(img, m, (x, y), reach, signals, self._rgb_signals, cv2.LINE_AA)
        if route is not None:
            pts = np.asarray(route, dtype=np.float64).reshape(-1, 2)
            if len(pts) >= 2:
                thick = max(2, round(0.6 * ppm))
                cv2.polylines(
                    img, [to_fixed_point(pts, m)], False, pal.route, thick, cv2.LINE_AA, SHIFT
                )
        if target is not None:
            t = to_fixed_point(np.asarray([target], dtype=np.float64), m)[0]
            radius = round(1.5 * ppm * _ONE)
            thick = max(2, round(0.5 * ppm))
            cv2.circle(img, (int(t[0]), int(t[1])), radius, pal.target, thick, cv2.LINE_AA, SHIFT)
        if v is not None and fixed is not None:
            self._fill_rgb(img, v, fixed, shown & ~other, ppm)
        if not draw_ego:
            return img
        # the ego: body centre at the pose, heading up
        length, width = self.ego_size if ego_size is None else ego_size
        hl, hw = 0.5 * length * ppm, 0.5 * width * ppm
        ego = np.array(
            [[cx + hw, cy - hl], [cx - hw, cy - hl], [cx - hw, cy + hl], [cx + hw, cy + hl]]
        )
        self._box_rgb(img, np.rint(ego * _ONE).astype(np.int32), pal.ego, ppm)
        return img

    def _fill_rgb(
        self,
        img: UInt8Array,
        v: Vehicles,
        fixed: NDArray[np.int32],
        which: NDArray[np.bool_],
        ppm: float,
    ) -> None:
        kinds = v.data[:, 6].astype(np.int64).tolist() if v.has_kind else [0] * len(v)
        for i in np.flatnonzero(which).tolist():
            self._box_rgb(img, fixed[i], self._kind_rgb[kinds[i]], ppm)

    def _box_rgb(
        self, img: UInt8Array, corners: NDArray[np.int32], colour: tuple[int, int, int], ppm: float
    ) -> None:
        """A filled box with a dark outline and a light front edge (corners FR, FL, RL, RR)."""
        pal = self.rgb
        cv2.fillConvexPoly(img, corners, colour, cv2.LINE_AA, SHIFT)
        cv2.polylines(img, [corners], True, pal.outline, 1, cv2.LINE_AA, SHIFT)
        front = max(1, round(0.3 * ppm))
        cv2.line(
            img,
            (int(corners[0, 0]), int(corners[0, 1])),
            (int(corners[1, 0]), int(corners[1, 1])),
            pal.front,
            front,
            cv2.LINE_AA,
            SHIFT,
        )

    def _background(self, h: int, w: int) -> UInt8Array:
        """An off-road-coloured (h, w, 3) image, cached per size (filling one with a colour
        through numpy broadcasting costs a millisecond; copying it, tens of µs)."""
        key = (h, w)
        bg = self._backgrounds.get(key)
        if bg is None:
            bg = np.empty((h, w, 3), dtype=np.uint8)
            cv2.rectangle(bg, (0, 0), (w - 1, h - 1), self.rgb.off_road, -1)
            self._backgrounds[key] = bg
        return bg

    # ------------------------------------------------------------------ helpers
    def level_of(self, z: float) -> Level:
        """The level [ground / raised] whose layer an ego at height ``z`` [m] sees."""
        return level_for_z(z) if self._multi_level else "ground"

    def memory_bytes(self) -> int:
        """Memory of the static layers rasterised so far [bytes]."""
        return sum(layer.nbytes for layer in {id(v): v for v in self._layers.values()}.values())
