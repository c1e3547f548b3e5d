"""The road-geometry interface: a road map of lanes, independent of where the map comes from.

SUMO networks are one backend (:mod:`sumo_rl_drive.road.sumo_map`); any other map source
provides the same :class:`RoadMap` and everything above (vehicle, renderer, envs) works on it.

Conventions: x east, y north [m]; yaw counter-clockwise from +x [rad]; lane index 0 = rightmost
lane of its road; lateral offsets positive to the LEFT of the lane centre [m]; curvature
positive where the lane bends to the left [1/m].
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass
from enum import Enum

import numpy as np
from numpy.typing import NDArray

from sumo_rl_drive.common.frozen import fast_init

FloatArray = NDArray[np.float64]


class Marking(Enum):
    """The line between two lanes, or at a lane's outer edge."""

    NONE = "none"
    DASHED = "dashed"
    SOLID = "solid"


class LaneChange(Enum):
    """A lane change between two steps."""

    NONE = "none"
    LEFT = "left"
    RIGHT = "right"


@dataclass(frozen=True, eq=False)
class Lane:
    """One lane: its centre line, width and place in the road.

    Attributes:
        id: lane id (SUMO: ``<edge>_<index>``; internal junction lanes start with ``:``).
        road: id of the road (SUMO edge) the lane belongs to.
        index: 0 = rightmost lane of the road.
        shape: centre line, (N, 3) points x, y, z [m].
        width: [m].
        length: along the centre line [m].
        internal: a lane inside a junction.
        markings: whether the road carries lane markings.
        left: id of the lane to the left on the same road, or None.
        right: id of the lane to the right on the same road, or None.
        successors: lanes a vehicle can drive on to (internal lanes included).
        predecessors: lanes leading onto this one.
        next_straight: the successor a lane-following driver takes, or None at a road end.
        prev_straight: the predecessor such a driver came from, or None.
        turnarounds: the successors that turn back onto the opposite direction (U-turns).
    """

    id: str
    road: str
    index: int
    shape: FloatArray
    width: float
    length: float
    internal: bool
    markings: bool
    left: str | None
    right: str | None
    successors: tuple[str, ...]
    predecessors: tuple[str, ...]
    next_straight: str | None
    prev_straight: str | None
    turnarounds: tuple[str, ...] = ()


@fast_init
@dataclass(frozen=True)
class LanePose:
    """Where a pose is relative to a lane.

    Attributes:
        lane: the lane id.
        s: distance along the lane centre line of the nearest centre point [m].
        offset: signed lateral offset from the lane centre, positive to the left [m].
        heading_error: angle from the lane tangent to the vehicle axis [rad], wrapped to
            (-pi, pi]; positive when the vehicle points to the left of the lane direction.
        lane_yaw: direction of the lane tangent at ``s`` [rad].
        width: lane width [m].
        distance: distance from the pose to the lane centre line [m] (3-D gaps ignored).
    """

    lane: str
    s: float
    offset: float
    heading_error: float
    lane_yaw: float
    width: float
    distance: float


@dataclass(frozen=True)
class SignalLink:
    """A connection a traffic light controls: where its stop line is and which character of
    the light's state string it shows.

    Attributes:
        tls: the traffic light's id.
        index: the link's index in the light's state string.
        lane: the lane that ends at the stop line (a normal lane).
        to: the lane the connection leads to (its first junction lane, else the next road's).
        slot: this link's place among its lane's controlled links, 0 = rightmost.
        slots: how many controlled links leave its lane (the stop line is split among them).
    """

    tls: str
    index: int
    lane: str
    to: str
    slot: int = 0
    slots: int = 1


class RoadMap(ABC):
    """A road network as lanes with geometry; answers where a pose is on it."""

    lanes: dict[str, Lane]
    junction_polygons: list[FloatArray]  # (K, 2) outlines of junction areas [m]
    signals: tuple[SignalLink, ...] = ()  # the links traffic lights control

    @property
    @abstractmethod
    def bounds(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) of all lanes [m]."""

    @abstractmethod
    def locate(
        self,
        x: float,
        y: float,
        yaw: float | None = None,
        z: float | None = None,
        prefer: str | None = None,
    ) -> LanePose | None:
        """The lane a pose is on (right level at an overpass, right direction of travel).

        ``yaw`` [rad] picks the lane whose direction is within 90 deg of it; ``z`` [m] drops
        lanes on another level; ``prefer`` (e.g. the previous step's lane) wins, with the lanes
        it leads to, over lanes about as near (overlapping junction lanes). None when no lane
        is within reach.
        """

    @abstractmethod
    def point_at(self, lane_id: str, s: float) -> tuple[float, float, float]:
        """The centre-line point (x, y, z) [m] ``s`` metres along ``lane_id``, continuing onto
        the lane-following successor or predecessor beyond its ends."""

    @abstractmethod
    def curvature(self, lane: str, s: float, span: float = 20.0) -> float:
        """Signed curvature [1/m] of the circle through the centre points at ``s`` and
        ``span`` metres ahead and behind along the road."""

    def project(self, lane_id: str, x: float, y: float, yaw: float | None = None) -> LanePose:
        """The pose relative to one given lane (not the nearest one), clamped to its ends.

        This generic version samples the centre line every 0.5 m; backends override it.
        """
        lane = self.lane(lane_id)
        s = np.linspace(0.0, lane.length, max(2, int(lane.length / 0.5) + 1))
        pts = np.array([self.point_at(lane_id, float(v))[:2] for v in s])
        d = np.hypot(pts[:, 0] - x, pts[:, 1] - y)
        k = int(np.argmin(d))
        a, b = pts[max(k - 1, 0)], pts[min(k + 1, len(pts) - 1)]
        lane_yaw = math.atan2(b[1] - a[1], b[0] - a[0])
        lateral = -math.sin(lane_yaw) * (x - pts[k, 0]) + math.cos(lane_yaw) * (y - pts[k, 1])
        heading = 0.0 if yaw is None else (yaw - lane_yaw + math.pi) % (2 * math.pi) - math.pi
        return LanePose(lane_id, float(s[k]), lateral, heading, lane_yaw, lane.width, float(d[k]))

    def exact_curvature(self, lane: str, s: float, span: float = 20.0) -> float:
        """The curvature [1/m] of the circle through the centre points at ``s`` and ``span``
        metres ahead and behind (computed from the geometry, never sampled)."""
        return self.curvature(lane, s, span)

    def height_at(self, lane: str, s: float) -> float:
        """Height of the lane centre at ``s`` [m] (0 for flat maps)."""
        return 0.0

    def cross_section(self, lane_id: str) -> tuple[float, float] | None:
        """Lateral extent of the whole road at ``lane_id``, relative to that lane's centre line
        (positive to the left): (right edge, left edge) [m], from the widths of the lanes side
        by side; None for a lane inside a junction. Cached per lane."""
        cache: dict[str, tuple[float, float] | None] | None = getattr(self, "_sections", None)
        if cache is None:
            cache = {}
            self._sections = cache
        if lane_id in cache:
            return cache[lane_id]
        lane = self.lane(lane_id)
        section: tuple[float, float] | None = None
        if not lane.internal:
            right, left = -0.5 * lane.width, 0.5 * lane.width
            other = lane.right
            while other is not None:
                o = self.lane(other)
                right -= o.width
                other = o.right
            other = lane.left
            while other is not None:
                o = self.lane(other)
                left += o.width
                other = o.left
            section = (right, left)
        cache[lane_id] = section
        return section

    @abstractmethod
    def on_road(self, xy: FloatArray, z: float | None = None) -> NDArray[np.bool_]:
        """For (N, 2) points [m]: whether each lies on the drivable area (lanes, junctions)."""

    def box_on_road(
        self,
        x: float,
        y: float,
        yaw: float,
        length: float,
        width: float,
        pose: LanePose | None = None,
        z: float | None = None,
    ) -> bool:
        """Whether a body (centre x, y [m], yaw [rad], length, width [m]) lies entirely on the
        drivable area.

        With the centre's lane ``pose``, a body that lies within that lane is accepted without a
        map query (the common case); otherwise each corner is checked with :meth:`on_road`.
        """
        hl, hw = 0.5 * length, 0.5 * width
        if pose is not None:
            rel = yaw - pose.lane_yaw
            sr, cr = abs(math.sin(rel)), abs(math.cos(rel))
            extent = hl * sr + hw * cr  # lateral half-extent of the body [m]
            if abs(pose.offset) + extent <= pose.width / 2:
                return True
            # within the road's cross-section (all lanes of the road, side by side), away from
            # the lane's ends; on a curve the lane edge deviates from the body's straight sides
            # by about reach^2 * curvature / 2, kept as a margin twice that
            section = self.cross_section(pose.lane)
            if section is not None:
                reach = hl * cr + hw * sr  # longitudinal half-extent [m]
                if reach <= pose.s <= self.lane(pose.lane).length - reach:
                    margin = reach * reach * abs(self.curvature(pose.lane, pose.s))
                    right, left = section
                    if right + margin <= pose.offset - extent and (
                        pose.offset + extent <= left - margin
                    ):
                        return True
        c, s = math.cos(yaw), math.sin(yaw)
        corners = [
            (x + c * a - s * b, y + s * a + c * b)
            for a, b in ((hl, -hw), (hl, hw), (-hl, hw), (-hl, -hw))
        ]
        return self.all_on_road(corners, z)

    def all_on_road(self, points: list[tuple[float, float]], z: float | None = None) -> bool:
        """Whether every point (x, y) [m] lies on the drivable area: :meth:`on_road` of them
        all (a map may stop at the first point off it)."""
        return bool(self.on_road(np.array(points, dtype=np.float64), z).all())

    def lane(self, lane_id: str) -> Lane:
        try:
            return self.lanes[lane_id]
        except KeyError:
            from sumo_rl_drive.sim.errors import UnknownIdError

            raise UnknownIdError("lane", lane_id, self.lanes, "the road map") from None

    def marking_left(self, lane_id: str) -> Marking:
        """The line on the left edge of a lane."""
        lane = self.lane(lane_id)
        if lane.internal or not lane.markings:
            return Marking.NONE
        return Marking.DASHED if lane.left is not None else Marking.SOLID

    def marking_right(self, lane_id: str) -> Marking:
        """The line on the right edge of a lane."""
        lane = self.lane(lane_id)
        if lane.internal or not lane.markings:
            return Marking.NONE
        return Marking.DASHED if lane.right is not None else Marking.SOLID

    def marking_between(self, a: str, b: str) -> Marking:
        """The line between two lanes side by side on one road (SOLID across directions or
        road edges, DASHED between lanes of one direction, NONE on unmarked roads)."""
        la, lb = self.lane(a), self.lane(b)
        if la.left == b:
            return self.marking_left(a)
        if la.right == b:
            return self.marking_right(a)
        if la.internal or lb.internal or not (la.markings and lb.markings):
            return Marking.NONE
        return Marking.SOLID

    def lane_change(self, before: str | None, after: str | None) -> LaneChange:
        """The lane change, if any, from lane ``before`` (previous step) to ``after``.

        Across a road boundary the previous lane is first carried to the next road along the
        lane-following successor, so driving on is no lane change; internal junction lanes
        never count as a lane change.
        """
        if before is None or after is None or before == after:
            return LaneChange.NONE
        a, b = self.lane(before), self.lane(after)
        if a.internal or b.internal:
            return LaneChange.NONE
        if a.road != b.road:
            carried = a.next_straight
            while carried is not None and self.lanes[carried].internal:
                carried = self.lanes[carried].next_straight
            if carried is None or self.lanes[carried].road != b.road:
                return LaneChange.NONE
            a = self.lanes[carried]
        if b.index > a.index:
            return LaneChange.LEFT
        if b.index < a.index:
            return LaneChange.RIGHT
        return LaneChange.NONE
