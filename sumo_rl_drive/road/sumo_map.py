"""The SUMO-network backend of :class:`~sumo_rl_drive.road.base.RoadMap`.

Read with sumolib (pure Python, no simulation needed, so any process can build it), then
indexed for fast queries: every lane-centre segment of every lane (junction lanes included) is
stored in flat numpy arrays and bucketed in a uniform grid, so a query projects a point onto the
few segments of one grid cell at once (no Python loop over lanes).

The map is the ego's: it holds the lanes SUMO lets the ego's vehicle class (``passenger``
unless given: ``from_network(net, vclass)``, ``sim/permissions.py``) use, and the connections
between them. Sidewalks, cycle lanes, rail and bus lanes are not road to it (a car on them is
off the road), nor is a junction that joins only such lanes.
"""

from __future__ import annotations

import math
import os
from bisect import bisect_right
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Literal, cast

import numpy as np
from numpy.typing import NDArray

from sumo_rl_drive.common.jit import njit
from sumo_rl_drive.road.base import FloatArray, Lane, LanePose, RoadMap, SignalLink
from sumo_rl_drive.sim.netfile import (
    READ_ERRORS,
    NetworkFileError,
    resolve_network,
    unreadable_network,
)
from sumo_rl_drive.sim.permissions import EGO_VCLASS

CELL = 10.0  # grid cell size [m]
REACH = 8.0  # a segment is indexed in every cell within this distance [m]
LEVEL_TOLERANCE = 3.0  # lanes more than this above or below a query are another level [m]
UNMARKED = {"none", "false", "0", "no"}
# SUMO writes lane shapes to 1 cm, so neighbouring lanes can leave slivers of a few mm between
# them; points within this of a lane's edge count as on it [m]
ON_ROAD_TOLERANCE = 0.02
CURVATURE_STEP = 1.0  # sampling of the curvature profile along a lane [m]
PREFER_SLACK = 0.25  # a preferred lane wins when at most this much farther than the nearest [m]


_TWO_PI = 2 * math.pi


# a controlled link's side of its lane's stop line: right turns right, then straight, left, U
_SIDE = {"R": 0, "r": 0, "s": 1, "L": 2, "l": 2, "t": 3}


def _usable(lane: object, vclass: str) -> str | None:
    """A sumolib lane's id where the ego's vehicle class may use it, else None."""
    return str(lane.getID()) if lane.allows(vclass) else None  # type: ignore[attr-defined]


def _classes_allowed(net: object) -> list[str]:
    """The vehicle classes that some normal lane of a sumolib net admits (most lanes first)."""
    counts: dict[str, int] = {}
    for edge in net.getEdges():  # type: ignore[attr-defined]
        if edge.getFunction() not in ("", "normal"):
            continue
        for lane in edge.getLanes():
            for c in lane.getPermissions():
                counts[c] = counts.get(c, 0) + 1
    return sorted(counts, key=lambda c: (-counts[c], c))


def _serves_cars(node: object, lanes: Mapping[str, Lane]) -> bool:
    """Whether a sumolib node joins an edge with a lane the ego may use (not only footways,
    cycleways or rail)."""
    edges = [*node.getIncoming(), *node.getOutgoing()]  # type: ignore[attr-defined]
    return any(lane.getID() in lanes for e in edges for lane in e.getLanes())


@dataclass(frozen=True)
class _CellBlock:
    """The segments indexed in one grid cell, each quantity in its own contiguous array."""

    seg: NDArray[np.int64]  # segment numbers
    p0x: FloatArray  # segment start [m]
    p0y: FloatArray
    p0z: FloatArray
    dz: FloatArray  # rise from start to end [m]
    ux: FloatArray  # unit direction
    uy: FloatArray
    length: FloatArray  # [m]
    yaw: FloatArray  # direction [rad]
    lane: NDArray[np.int64]  # lane numbers
    internal: NDArray[np.bool_]  # junction-internal lane
    reach: FloatArray  # half the lane width plus ON_ROAD_TOLERANCE [m]
    flat: bool  # every segment of the cell lies at ground level


class SumoRoadMap(RoadMap):
    """Lanes of a SUMO network with a grid index over their centre-line segments.

    Build with :meth:`from_network` (cached per file). Queries never call SUMO.
    """

    def __init__(
        self,
        lanes: dict[str, Lane],
        junctions: list[FloatArray],
        source: str,
        vclass: str = EGO_VCLASS,
        signals: tuple[SignalLink, ...] = (),
    ) -> None:
        self.lanes = lanes
        self.signals = signals
        """the connections traffic lights control (their stop lines)"""
        self.vclass = vclass
        """the SUMO vehicle class whose lanes the map holds"""
        self.junction_polygons = junctions
        self.source = source
        self._lane_ids = list(lanes)
        self._lane_no = {lid: i for i, lid in enumerate(self._lane_ids)}
        self._widths = np.array([lanes[k].width for k in self._lane_ids])
        self._cum = {k: _cumulative(lanes[k].shape) for k in self._lane_ids}
        # per lane, built on first use: the cumulative lengths and the 3-D points as floats
        self._polylines: dict[str, tuple[list[float], list[tuple[float, float, float]]]] = {}
        self._keep = {  # a lane and the lanes it leads to, as lane numbers
            k: np.array([self._lane_no[k], *(self._lane_no[s] for s in lanes[k].successors)])
            for k in self._lane_ids
        }
        self._curvature: dict[str, tuple[list[float], list[float]]] = {}
        self._flat_lanes = {k for k, v in lanes.items() if np.abs(v.shape[:, 2]).max() == 0.0}
        self._build_segments()
        self._build_grid()
        self._blocks: dict[int, _CellBlock] = {}
        self._junctions_f32: list[tuple[NDArray[np.float32], float, float, float, float]] | None
        self._junctions_f32 = None

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_network(cls, network: str | os.PathLike[str], vclass: str = EGO_VCLASS) -> SumoRoadMap:
        """Read a SUMO network (bundled map name or path) as the lanes ``vclass`` (a SUMO
        vehicle class) may use; cached per resolved file and class."""
        path = resolve_network(network)
        try:
            return _cached(str(path), path.stat().st_mtime_ns, vclass)
        except NetworkFileError:
            raise
        except READ_ERRORS as exc:  # a broken file: SUMO's own reason where it has one
            raise unreadable_network(path, exc) from exc

    @classmethod
    def read(cls, path: Path, vclass: str = EGO_VCLASS) -> SumoRoadMap:
        import sumolib

        net = sumolib.net.readNet(str(path), withInternal=True)
        lanes: dict[str, Lane] = {}
        raw: dict[str, dict[str, object]] = {}
        controlled: dict[str, list[tuple[int, int, str, str]]] = {}  # lane -> its lit links
        for edge in net.getEdges(withInternal=True):
            internal = edge.getFunction() == "internal"
            if edge.getFunction() not in ("", "normal", "internal"):
                continue  # walking areas, crossings
            markings = str(edge.getParam("markings", "")).lower() not in UNMARKED
            edge_lanes = edge.getLanes()
            for lane in edge_lanes:
                if not lane.allows(vclass):
                    continue  # a sidewalk, cycle lane, track, bus lane: not for the ego
                shape = np.asarray(lane.getShape3D(), dtype=np.float64)
                if shape.shape[1] == 2:
                    shape = np.column_stack([shape, np.zeros(len(shape))])
                if len(shape) < 2:
                    continue
                succ: list[str] = []
                turns: list[str] = []
                straight: tuple[tuple[int, int], str] | None = None
                for conn in lane.getOutgoing():
                    via = conn.getViaLaneID()
                    if not conn.getToLane().allows(vclass) or (
                        via and not net.getLane(via).allows(vclass)
                    ):
                        continue
                    target = via if via else conn.getToLane().getID()
                    succ.append(target)
                    tls = conn.getTLSID()
                    if tls and not internal:
                        side = _SIDE.get(conn.getDirection(), 1)
                        controlled.setdefault(lane.getID(), []).append(
                            (side, int(conn.getTLLinkIndex()), str(tls), target)
                        )
                    if conn.getDirection() == "t":
                        turns.append(target)
                    rank = (
                        0 if conn.getDirection() == "s" else 1,
                        abs(conn.getToLane().getIndex() - lane.getIndex()),
                    )
                    if straight is None or rank < straight[0]:
                        straight = (rank, target)
                idx = lane.getIndex()
                n = len(edge_lanes)
                raw[lane.getID()] = {
                    "road": edge.getID(),
                    "index": idx,
                    "shape": shape,
                    "width": float(lane.getWidth()),
                    "internal": internal,
                    "markings": markings,
                    "left": None
                    if internal or idx + 1 >= n
                    else _usable(edge_lanes[idx + 1], vclass),
                    "right": None if internal or idx == 0 else _usable(edge_lanes[idx - 1], vclass),
                    "succ": tuple(sorted(set(succ))),
                    "next": straight[1] if straight else None,
                    "turns": tuple(sorted(set(turns))),
                }
        preds: dict[str, list[str]] = {k: [] for k in raw}
        prev_straight: dict[str, str] = {}
        for lid, r in raw.items():
            for s in r["succ"]:  # type: ignore[attr-defined]
                if s in preds:
                    preds[s].append(lid)
            nxt = r["next"]
            if isinstance(nxt, str) and nxt in raw and nxt not in prev_straight:
                prev_straight[nxt] = lid
        for lid, r in raw.items():
            shape = cast(FloatArray, r["shape"])
            nxt = r["next"]
            lanes[lid] = Lane(
                id=lid,
                road=str(r["road"]),
                index=int(r["index"]),  # type: ignore[call-overload]
                shape=shape,
                width=float(r["width"]),  # type: ignore[arg-type]
                length=float(_cumulative(shape)[-1]),
                internal=bool(r["internal"]),
                markings=bool(r["markings"]),
                left=r["left"],  # type: ignore[arg-type]
                right=r["right"],  # type: ignore[arg-type]
                successors=tuple(s for s in r["succ"] if s in raw),  # type: ignore[attr-defined]
                predecessors=tuple(sorted(preds[lid])),
                next_straight=nxt if isinstance(nxt, str) and nxt in raw else None,
                prev_straight=prev_straight.get(lid),
                turnarounds=tuple(t for t in r["turns"] if t in raw),  # type: ignore[attr-defined]
            )
        if not any(not lane.internal for lane in lanes.values()):
            allowed = _classes_allowed(net)
            if not allowed:
                raise NetworkFileError(f"{path}: the network has no lanes (no edges to drive on)")
            raise NetworkFileError(
                f"{path}: no lane admits the vehicle class {vclass!r}; its lanes admit "
                f"{', '.join(allowed[:6])}{' ...' if len(allowed) > 6 else ''} (give the "
                f"task's vehicle_class, e.g. vehicle_class: {allowed[0]})"
            )
        junctions = [
            np.asarray(node.getShape(), dtype=np.float64)[:, :2]
            for node in net.getNodes()
            if len(node.getShape()) >= 3 and _serves_cars(node, lanes)
        ]
        signals = tuple(
            SignalLink(tls, index, lid, to, slot, len(links))
            for lid, links in controlled.items()
            for slot, (_, index, tls, to) in enumerate(sorted(links))
        )
        return cls(lanes, junctions, str(path), vclass, signals)

    def _build_segments(self) -> None:
        p0, p1, lane_no, s0 = [], [], [], []
        self._lane_segments: dict[str, NDArray[np.int64]] = {}
        first = 0
        for lid in self._lane_ids:
            shape = self.lanes[lid].shape
            cum = self._cum[lid]
            keep = np.diff(cum) > 1e-9
            p0.append(shape[:-1][keep])
            p1.append(shape[1:][keep])
            s0.append(cum[:-1][keep])
            lane_no.append(np.full(int(keep.sum()), self._lane_no[lid]))
            self._lane_segments[lid] = np.arange(first, first + int(keep.sum()))
            first += int(keep.sum())
        self._p0 = np.concatenate(p0)
        self._p1 = np.concatenate(p1)
        self._seg_lane = np.concatenate(lane_no)
        self._s0 = np.concatenate(s0)
        d = self._p1[:, :2] - self._p0[:, :2]
        self._len = np.linalg.norm(d, axis=1)
        self._u = d / self._len[:, None]
        self._yaw = np.arctan2(self._u[:, 1], self._u[:, 0])
        self._seg_width = self._widths[self._seg_lane]
        self._internal = np.array([self.lanes[k].internal for k in self._lane_ids])[self._seg_lane]

    def _build_grid(self) -> None:
        lo = np.minimum(self._p0[:, :2], self._p1[:, :2]) - REACH
        hi = np.maximum(self._p0[:, :2], self._p1[:, :2]) + REACH
        self._origin = lo.min(axis=0)
        ilo = np.floor((lo - self._origin) / CELL).astype(int)
        ihi = np.floor((hi - self._origin) / CELL).astype(int)
        self._ny = int(ihi[:, 1].max()) + 1
        cells: dict[int, list[int]] = {}
        for seg, (a, b) in enumerate(zip(ilo, ihi, strict=True)):
            for ix in range(a[0], b[0] + 1):
                for iy in range(a[1], b[1] + 1):
                    cells.setdefault(ix * self._ny + iy, []).append(seg)
        self._grid = {k: np.asarray(v, dtype=np.int64) for k, v in cells.items()}
        seg_zmax = np.maximum(np.abs(self._p0[:, 2]), np.abs(self._p1[:, 2]))
        # cells where every segment lies at ground level need no level check near z = 0
        self._flat_cells = {k for k, v in self._grid.items() if seg_zmax[v].max() < 0.5}
        xs = np.concatenate([self._p0[:, 0], self._p1[:, 0]])
        ys = np.concatenate([self._p0[:, 1], self._p1[:, 1]])
        self._bounds = (float(xs.min()), float(ys.min()), float(xs.max()), float(ys.max()))

    # ------------------------------------------------------------------ queries
    @property
    def bounds(self) -> tuple[float, float, float, float]:
        return self._bounds

    def _cell(self, x: float, y: float) -> int:
        ix = math.floor((x - self._origin[0]) / CELL)
        iy = math.floor((y - self._origin[1]) / CELL)
        return -1 if iy < 0 or iy >= self._ny or ix < 0 else ix * self._ny + iy

    def _project(
        self, seg: NDArray[np.int64], x: float, y: float
    ) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Projection parameter t [m along the segment], signed lateral [m], distance [m]."""
        dx = x - self._p0[seg, 0]
        dy = y - self._p0[seg, 1]
        ux, uy = self._u[seg, 0], self._u[seg, 1]
        t = np.clip(dx * ux + dy * uy, 0.0, self._len[seg])
        fx = dx - t * ux
        fy = dy - t * uy
        dist = np.hypot(fx, fy)
        lateral = np.sign(ux * fy - uy * fx) * dist
        return t, lateral, dist

    def _level_ok(
        self, seg: NDArray[np.int64], t: FloatArray, z: float | None, cell: int = -1
    ) -> NDArray[np.bool_] | None:
        """Which candidate segments lie on the level of ``z``; None when all do."""
        if z is None or (cell in self._flat_cells and abs(z) < LEVEL_TOLERANCE - 0.5):
            return None
        frac = t / self._len[seg]
        zs = self._p0[seg, 2] + frac * (self._p1[seg, 2] - self._p0[seg, 2])
        return np.abs(zs - z) < LEVEL_TOLERANCE

    def _block(self, cell: int) -> _CellBlock | None:
        """The segments of one grid cell as contiguous arrays (built on first use)."""
        block = self._blocks.get(cell)
        if block is None:
            seg = self._grid.get(cell)
            if seg is None:
                return None
            block = self._blocks[cell] = _CellBlock(
                seg=seg,
                p0x=self._p0[seg, 0].copy(),
                p0y=self._p0[seg, 1].copy(),
                p0z=self._p0[seg, 2].copy(),
                dz=self._p1[seg, 2] - self._p0[seg, 2],
                ux=self._u[seg, 0].copy(),
                uy=self._u[seg, 1].copy(),
                length=self._len[seg].copy(),
                yaw=self._yaw[seg].copy(),
                lane=self._seg_lane[seg].copy(),
                internal=self._internal[seg].copy(),
                reach=self._seg_width[seg] / 2 + ON_ROAD_TOLERANCE,
                flat=cell in self._flat_cells,
            )
        return block

    def locate(
        self,
        x: float,
        y: float,
        yaw: float | None = None,
        z: float | None = None,
        prefer: str | None = None,
    ) -> LanePose | None:
        """See :meth:`RoadMap.locate`. ``prefer``: a lane (e.g. the previous step's) kept, with
        its successors, while the pose is within it; resolves overlapping junction lanes."""
        b = self._block(self._cell(x, y))
        if b is None:
            return None
        use_z = z is not None and not (b.flat and abs(z) < LEVEL_TOLERANCE - 0.5)
        kernel = _NEAREST if _NEAREST is not None else _nearest_kernel()
        if kernel:
            k, tk, fxk, fyk, d = kernel(
                b.p0x, b.p0y, b.p0z, b.dz, b.ux, b.uy, b.length, b.yaw,
                x, y, 0.0 if yaw is None else yaw, yaw is not None, 0.0 if z is None else z, use_z,
            )  # fmt: skip
            if k < 0:
                return None
            if prefer is None or not b.internal[k] or prefer not in self._lane_no:
                return self._pose_at(b, k, tk, fxk, fyk, d, yaw)
        # numpy: the same projection (the compiled kernel's twin), and the junction preference
        dx = x - b.p0x
        dy = y - b.p0y
        t = dx * b.ux + dy * b.uy
        np.maximum(t, 0.0, out=t)
        np.minimum(t, b.length, out=t)
        fx = dx - t * b.ux
        fy = dy - t * b.uy
        dist = np.hypot(fx, fy)
        ok: NDArray[np.bool_] | None = None
        if use_z:
            assert z is not None
            ok = np.abs(b.p0z + (t / b.length) * b.dz - z) < LEVEL_TOLERANCE
        if yaw is not None:
            ahead = np.cos(b.yaw - yaw) > 0.0
            ok = ahead if ok is None else ok & ahead
        score = dist if ok is None else np.where(ok, dist, np.inf)
        k = int(score.argmin())
        if score[k] == np.inf:
            return None
        if prefer is not None and b.internal[k] and prefer in self._lane_no:
            # inside a junction, among lanes about as near as the nearest (overlapping junction
            # lanes), keep the preferred lane or one it leads to; between the parallel lanes of
            # a road the nearest lane always wins
            keep = self._keep[prefer]
            mine = (b.lane[:, None] == keep[None, :]).any(axis=1)
            mine &= score <= score[k] + PREFER_SLACK
            if mine.any():
                k = int(np.argmin(np.where(mine, score, np.inf)))
        return self._pose_at(b, k, float(t[k]), float(fx[k]), float(fy[k]), float(dist[k]), yaw)

    def _pose_at(
        self, b: _CellBlock, k: int, t: float, fx: float, fy: float, d: float, yaw: float | None
    ) -> LanePose:
        """The LanePose of candidate ``k`` of cell block ``b``, projected at ``t`` [m along the
        segment] with foot-to-point vector (fx, fy) and distance ``d`` [m]."""
        cross = float(b.ux[k]) * fy - float(b.uy[k]) * fx
        lateral = d if cross > 0.0 else (-d if cross < 0.0 else 0.0)
        return self._lane_pose(int(b.seg[k]), t, lateral, d, yaw)

    def _lane_pose(
        self, seg: int, t: float, lateral: float, d: float, yaw: float | None
    ) -> LanePose:
        """The LanePose of a point projected onto segment ``seg`` at ``t`` [m along it], at
        signed ``lateral`` offset and distance ``d`` [m]; heading error against ``yaw`` [rad]."""
        lane_yaw = float(self._yaw[seg])
        return LanePose(
            lane=self._lane_ids[self._seg_lane[seg]],
            s=float(self._s0[seg] + t),
            offset=lateral,
            heading_error=0.0 if yaw is None else (yaw - lane_yaw + math.pi) % _TWO_PI - math.pi,
            lane_yaw=lane_yaw,
            width=float(self._seg_width[seg]),
            distance=d,
        )

    def project(self, lane_id: str, x: float, y: float, yaw: float | None = None) -> LanePose:
        """The pose relative to one given lane (not the nearest one), clamped to its ends."""
        seg = self._lane_segments[self.lane(lane_id).id]
        t, lateral, dist = self._project(seg, x, y)
        k = int(np.argmin(dist))
        return self._lane_pose(int(seg[k]), float(t[k]), float(lateral[k]), float(dist[k]), yaw)

    def point_at(self, lane_id: str, s: float) -> tuple[float, float, float]:
        """The centre-line point ``s`` [m] along ``lane_id``, continuing onto the lane-following
        successor (s > length) or predecessor (s < 0); clamped where the road ends."""
        lane = self.lanes[lane_id]
        while s > lane.length and lane.next_straight is not None:
            s -= lane.length
            lane = self.lanes[lane.next_straight]
        while s < 0.0 and lane.prev_straight is not None:
            lane = self.lanes[lane.prev_straight]
            s += lane.length
        # the numpy arithmetic (searchsorted, one interpolation of the 3-D points) on Python
        # floats: the same values for less
        polyline = self._polylines.get(lane.id)
        if polyline is None:
            polyline = self._polylines[lane.id] = (
                self._cum[lane.id].tolist(),
                [tuple(p) for p in lane.shape.tolist()],
            )
        cum, shape = polyline
        s = min(max(s, 0.0), cum[-1])
        i = bisect_right(cum, s) - 1
        i = min(max(i, 0), len(cum) - 2)
        seg = cum[i + 1] - cum[i]
        f = (s - cum[i]) / seg if seg > 0 else 0.0
        (x0, y0, z0), (x1, y1, z1) = shape[i], shape[i + 1]
        return float(x0 + f * (x1 - x0)), float(y0 + f * (y1 - y0)), float(z0 + f * (z1 - z0))

    def curvature(self, lane: str, s: float, span: float = 20.0) -> float:
        """See :meth:`RoadMap.curvature`. For the default span the curvature is sampled every
        CURVATURE_STEP metres along each lane once and interpolated linearly."""
        if span != 20.0:
            return self.exact_curvature(lane, s, span)
        profile = self._curvature.get(lane)
        if profile is None:
            grid_a, values_a = self._curvature_profile(lane, span)
            profile = self._curvature[lane] = (grid_a.tolist(), values_a.tolist())
        grid, values = profile
        # np.interp's arithmetic on Python floats (same result, without the array round trip)
        if s <= grid[0]:
            return values[0]
        if s >= grid[-1]:
            return values[-1]
        j = bisect_right(grid, s) - 1
        slope = (values[j + 1] - values[j]) / (grid[j + 1] - grid[j])
        return slope * (s - grid[j]) + values[j]

    def _curvature_profile(self, lane_id: str, span: float) -> tuple[FloatArray, FloatArray]:
        """Curvature sampled along a lane, from one polyline extended ``span`` metres onto the
        lane-following predecessors and successors (vectorised)."""
        lane = self.lanes[lane_id]
        parts = [lane.shape[:, :2]]
        before, after = 0.0, 0.0
        prev = lane.prev_straight
        while prev is not None and before < span and prev != lane_id:
            p = self.lanes[prev]
            parts.insert(0, p.shape[:, :2])
            before += p.length
            prev = p.prev_straight
        nxt = lane.next_straight
        while nxt is not None and after < span and nxt != lane_id:
            n = self.lanes[nxt]
            parts.append(n.shape[:, :2])
            after += n.length
            nxt = n.next_straight
        poly = np.concatenate(parts)
        cum = _cumulative(poly) - before
        keep = np.concatenate([[True], np.diff(cum) > 1e-9])
        poly, cum = poly[keep], cum[keep]
        n_samples = max(2, math.ceil(lane.length / CURVATURE_STEP) + 1)
        grid = np.linspace(0.0, lane.length, n_samples)

        def at(s: FloatArray) -> FloatArray:
            s = np.clip(s, cum[0], cum[-1])
            return np.stack([np.interp(s, cum, poly[:, 0]), np.interp(s, cum, poly[:, 1])], 1)

        a, b, c = at(grid - span), at(grid), at(grid + span)
        ab, ac, bc = b - a, c - a, c - b
        cross = ab[:, 0] * ac[:, 1] - ab[:, 1] * ac[:, 0]
        denom = np.linalg.norm(ab, axis=1) * np.linalg.norm(bc, axis=1) * np.linalg.norm(ac, axis=1)
        values = np.where(denom > 1e-9, 2.0 * cross / np.maximum(denom, 1e-12), 0.0)
        return grid, values

    def exact_curvature(self, lane: str, s: float, span: float = 20.0) -> float:
        """The curvature [1/m] of the circle through the centre points at ``s`` and ``span``
        metres ahead and behind along the road, computed from the geometry."""
        a = self.point_at(lane, s - span)
        b = self.point_at(lane, s)
        c = self.point_at(lane, s + span)
        return circle_curvature(a[:2], b[:2], c[:2])

    def height_at(self, lane: str, s: float) -> float:
        """Height of the lane centre at ``s`` [m]."""
        if lane in self._flat_lanes:
            return 0.0
        return self.point_at(lane, s)[2]

    def on_road(self, xy: FloatArray, z: float | None = None) -> NDArray[np.bool_]:
        pts = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        out = np.zeros(len(pts), dtype=bool)
        for i, (x, y) in enumerate(pts.tolist()):
            out[i] = self._point_on_road(x, y, z)
        return out

    def all_on_road(self, points: list[tuple[float, float]], z: float | None = None) -> bool:
        """See :meth:`RoadMap.all_on_road`; stops at the first point off the road."""
        return all(self._point_on_road(float(x), float(y), z) for x, y in points)

    def _point_on_road(self, x: float, y: float, z: float | None) -> bool:
        """Whether the point (x, y) [m] lies on the drivable area of the level at ``z``."""
        cell = self._cell(x, y)
        b = self._block(cell)
        if b is not None:
            kernel = _WITHIN if _WITHIN is not None else _within_kernel()
            if kernel:
                use_z = z is not None and not (b.flat and abs(z) < LEVEL_TOLERANCE - 0.5)
                zz = 0.0 if z is None else z
                args = (b.p0x, b.p0y, b.p0z, b.dz, b.ux, b.uy, b.length, b.reach)
                if kernel(*args, x, y, zz, use_z):
                    return True
            else:
                t, _, dist = self._project(b.seg, x, y)
                inside = dist <= b.reach
                level = self._level_ok(b.seg, t, z, cell)
                if level is not None:
                    inside &= level
                if inside.any():
                    return True
        return self._in_junction(x, y)

    def _in_junction(self, x: float, y: float) -> bool:
        import cv2

        if self._junctions_f32 is None:
            boxes = []
            for p in self.junction_polygons:
                (x0, y0), (x1, y1) = p.min(axis=0).tolist(), p.max(axis=0).tolist()
                boxes.append((p.astype(np.float32), x0, y0, x1, y1))
            self._junctions_f32 = boxes
        for poly, x0, y0, x1, y1 in self._junctions_f32:
            if x0 <= x <= x1 and y0 <= y <= y1 and cv2.pointPolygonTest(poly, (x, y), False) >= 0:
                return True
        return False


def circle_curvature(
    a: tuple[float, float], b: tuple[float, float], c: tuple[float, float]
) -> float:
    """Signed curvature [1/m] of the circle through a, b, c (positive: a→b→c turns left)."""
    abx, aby = b[0] - a[0], b[1] - a[1]
    acx, acy = c[0] - a[0], c[1] - a[1]
    cross = abx * acy - aby * acx
    la = math.hypot(abx, aby)
    lb = math.hypot(c[0] - b[0], c[1] - b[1])
    lc = math.hypot(acx, acy)
    denom = la * lb * lc
    return 0.0 if denom < 1e-9 else 2.0 * cross / denom


def _cumulative(shape: FloatArray) -> FloatArray:
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(shape[:, :2], axis=0), axis=1))])


@lru_cache(maxsize=8)
def _cached(path: str, mtime_ns: int, vclass: str) -> SumoRoadMap:
    del mtime_ns  # part of the cache key only
    return SumoRoadMap.read(Path(path), vclass)


def _nearest_loop(
    p0x: FloatArray,
    p0y: FloatArray,
    p0z: FloatArray,
    dz: FloatArray,
    ux: FloatArray,
    uy: FloatArray,
    length: FloatArray,
    seg_yaw: FloatArray,
    x: float,
    y: float,
    yaw: float,
    use_yaw: bool,
    z: float,
    use_z: bool,
) -> tuple[int, float, float, float, float]:
    """The nearest segment of a cell block that passes the level and direction tests, as
    ``SumoRoadMap.locate``'s numpy code finds it (the first of equal distances): its index
    (-1 for none), projection parameter [m], foot-to-point vector (fx, fy) and distance [m].
    Compiled with numba (see :mod:`sumo_rl_drive.common.jit`); never run as Python."""
    best = -1
    best_d = math.inf
    best_t = best_fx = best_fy = 0.0
    for i in range(p0x.shape[0]):
        dx = x - p0x[i]
        dy = y - p0y[i]
        t = dx * ux[i] + dy * uy[i]
        if t < 0.0:
            t = 0.0
        if t > length[i]:
            t = length[i]
        if use_z and not abs(p0z[i] + (t / length[i]) * dz[i] - z) < LEVEL_TOLERANCE:
            continue
        if use_yaw and not math.cos(seg_yaw[i] - yaw) > 0.0:
            continue
        fx = dx - t * ux[i]
        fy = dy - t * uy[i]
        d = math.hypot(fx, fy)
        if d < best_d:
            best, best_d, best_t, best_fx, best_fy = i, d, t, fx, fy
    return best, best_t, best_fx, best_fy, best_d


_Kernel = Callable[..., tuple[int, float, float, float, float]]
_NEAREST: _Kernel | Literal[False] | None = None


def _nearest_kernel() -> _Kernel | Literal[False]:
    """The compiled :func:`_nearest_loop`, or False without numba (then numpy runs)."""
    global _NEAREST
    if _NEAREST is not None:
        return _NEAREST
    kernel: _Kernel | Literal[False] = njit(_nearest_loop) or False
    _NEAREST = kernel
    return kernel


def _within_loop(
    p0x: FloatArray,
    p0y: FloatArray,
    p0z: FloatArray,
    dz: FloatArray,
    ux: FloatArray,
    uy: FloatArray,
    length: FloatArray,
    reach: FloatArray,
    x: float,
    y: float,
    z: float,
    use_z: bool,
) -> bool:
    """Whether (x, y) lies within ``reach`` of a segment of a cell block on the level of ``z``
    (``SumoRoadMap.on_road``'s numpy test, compiled with numba; never run as Python)."""
    for i in range(p0x.shape[0]):
        dx = x - p0x[i]
        dy = y - p0y[i]
        t = dx * ux[i] + dy * uy[i]
        if t < 0.0:
            t = 0.0
        if t > length[i]:
            t = length[i]
        if math.hypot(dx - t * ux[i], dy - t * uy[i]) <= reach[i] and (
            not use_z or abs(p0z[i] + (t / length[i]) * dz[i] - z) < LEVEL_TOLERANCE
        ):
            return True
    return False


_WITHIN: Callable[..., bool] | Literal[False] | None = None


def _within_kernel() -> Callable[..., bool] | Literal[False]:
    """The compiled :func:`_within_loop`, or False without numba (then numpy runs)."""
    global _WITHIN
    if _WITHIN is not None:
        return _WITHIN
    kernel: Callable[..., bool] | Literal[False] = njit(_within_loop) or False
    _WITHIN = kernel
    return kernel
