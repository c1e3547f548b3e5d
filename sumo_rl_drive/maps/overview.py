"""Whole-map overview pictures (PNG) of a SUMO network, drawn with matplotlib.

Roads and lanes to scale, junction areas, lane markings (dashed between lanes of one direction,
solid at road edges, none on roads flagged ``markings=none``) and elevated roads drawn above the
roads they cross, with a shadow, so an overpass is visible.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from sumo_rl_drive.road.polyline import dash_segments, offset_polyline
from sumo_rl_drive.road.sumo_map import SumoRoadMap
from sumo_rl_drive.sim.netfile import read_sumolib_net, resolve_network
from sumo_rl_drive.sim.permissions import EGO_VCLASS

ROAD = "#4a4a4a"
JUNCTION = "#5a5a5a"
MARK = "#f2f2f2"
CENTRE = "#f0c419"
ELEVATED_MIN_Z = 1.0  # an edge whose shape rises above this is drawn as elevated [m]


def lane_polygon(shape: np.ndarray, width: float) -> np.ndarray:
    """The outline of a lane of ``width`` [m] around its centre line ``shape`` (N, 2) [m]."""
    left = offset_polyline(shape, width / 2.0)
    right = offset_polyline(shape, -width / 2.0)
    return np.concatenate([left, right[::-1]], axis=0)


def has_markings(edge: object) -> bool:
    """Whether an edge carries lane markings (``<param key="markings" value="none"/>`` = no)."""
    value = edge.getParam("markings", "")  # type: ignore[attr-defined]
    return str(value).lower() not in {"none", "false", "0", "no"}


def render_overview(
    network: str | Path,
    output: Path,
    title: str | None = None,
    dpi: int = 150,
    bbox: tuple[float, float, float, float] | None = None,
    vclass: str = EGO_VCLASS,
) -> Path:
    """Draw ``network`` (a bundled map name or a .net.xml path) to the PNG ``output``.

    ``bbox`` = (xmin, ymin, xmax, ymax) [m] draws a detail instead of the whole map. ``vclass``
    (a SUMO vehicle class) must be admitted by some lane (a race track's lanes admit only vip).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    path = resolve_network(network)
    SumoRoadMap.from_network(path, vclass)  # a broken file: NetworkFileError with SUMO's reason
    net = read_sumolib_net(path)
    xmin, ymin, xmax, ymax = bbox or net.getBoundary()
    span = max(xmax - xmin, ymax - ymin)
    fig, ax = plt.subplots(figsize=(10, 10 * max(0.35, (ymax - ymin) / max(xmax - xmin, 1))))
    layers = _Layers.of(net)
    _draw(ax, net, layers, span, Polygon)
    frame(ax, (xmin, ymin, xmax, ymax))
    ax.set_title(title or path.name.removesuffix(".gz").removesuffix(".net.xml"))
    top = layers.highest_point()
    if bbox is None and top is not None:
        # a detail of the highest point of the elevated roads: the overpass
        inset = ax.inset_axes((0.36, 0.62, 0.28, 0.36))
        half = 70.0
        _draw(inset, net, layers, 2 * half, Polygon, scale=0.3)
        inset.set_xlim(top[0] - half, top[0] + half)
        inset.set_ylim(top[1] - half, top[1] + half)
        inset.set_aspect("equal")
        inset.set_xticks([])
        inset.set_yticks([])
        inset.set_xlabel(f"overpass, deck {top[2]:.0f} m high", fontsize=8)
        ax.indicate_inset_zoom(inset, edgecolor="black")
    output.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(output, dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    return output


def frame(ax: Any, bounds: tuple[float, float, float, float]) -> None:
    """Fit the axes to ``bounds`` = (xmin, ymin, xmax, ymax) [m] with a margin, equal scales
    and metre labels."""
    xmin, ymin, xmax, ymax = bounds
    pad = 0.04 * max(xmax - xmin, ymax - ymin)
    ax.set_xlim(xmin - pad, xmax + pad)
    ax.set_ylim(ymin - pad, ymax + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")


def draw_network(ax: Any, net: Any, span: float) -> None:
    """Draw a sumolib ``net`` onto the matplotlib axes ``ax`` as the overview does (``span``:
    the drawn extent [m], which the line widths follow)."""
    from matplotlib.patches import Polygon

    _draw(ax, net, _Layers.of(net), span, Polygon)


class _Layers:
    """Edges split into ground level and elevated."""

    def __init__(self, ground: list[Any], elevated: list[Any]) -> None:
        self.ground = ground
        self.elevated = elevated

    @classmethod
    def of(cls, net: Any) -> _Layers:
        ground: list[Any] = []
        elevated: list[Any] = []
        for edge in net.getEdges(withInternal=True):
            zs = [p[2] for lane in edge.getLanes() for p in lane.getShape3D()]
            (elevated if zs and max(zs) >= ELEVATED_MIN_Z else ground).append(edge)
        return cls(ground, elevated)

    def highest_point(self) -> tuple[float, float, float] | None:
        best: tuple[float, float, float] | None = None
        for edge in self.elevated:
            for p in edge.getLanes()[0].getShape3D():
                if best is None or p[2] > best[2] + 1e-6:
                    best = (p[0], p[1], p[2])
        if best is None:
            return None
        # the middle of the level deck rather than its first point
        pts = [
            p for e in self.elevated for p in e.getLanes()[0].getShape3D() if p[2] >= best[2] - 1e-6
        ]
        arr = np.asarray(pts)
        return float(arr[:, 0].mean()), float(arr[:, 1].mean()), best[2]


def _draw(
    ax: Any, net: Any, layers: _Layers, span: float, polygon: Any, scale: float = 1.0
) -> None:
    ax.set_facecolor("#cfe3c0")
    lw_per_m = 72.0 * 10 * scale / span * 0.55  # line widths scale with the view size
    for node in net.getNodes():
        shp = node.getShape()
        if len(shp) >= 3:
            ax.add_patch(polygon(np.asarray(shp)[:, :2], closed=True, fc=JUNCTION, ec="none"))

    def draw(edge_list: list[Any], elevated: bool) -> None:
        for edge in edge_list:
            internal = edge.getFunction() == "internal"
            lanes = edge.getLanes()
            for lane in lanes:
                shape3 = np.asarray(lane.getShape3D())
                shape = shape3[:, :2]
                if len(shape) < 2:
                    continue
                poly = lane_polygon(shape, lane.getWidth())
                if elevated:
                    raised = shape3[:, 2] >= ELEVATED_MIN_Z
                    if raised.sum() >= 2:
                        shadow = lane_polygon(shape[raised] + [3.0, -3.0], lane.getWidth())
                        ax.add_patch(
                            polygon(shadow, closed=True, fc="#00000050", ec="none", zorder=3)
                        )
                ax.add_patch(
                    polygon(poly, closed=True, fc=ROAD, ec="none", zorder=4 if elevated else 1)
                )
            if elevated and not internal:
                lane = lanes[0]  # the guard rail on the outer side of each carriageway
                rail = offset_polyline(np.asarray(lane.getShape()), -lane.getWidth() / 2)
                ax.plot(*rail.T, color="black", lw=lw_per_m * 0.8, zorder=6)
            if internal or not has_markings(edge):
                continue
            z = 5 if elevated else 2
            for lane in lanes:
                shape = np.asarray(lane.getShape())
                if len(shape) < 2:
                    continue
                w = lane.getWidth()
                right = offset_polyline(shape, -w / 2.0 + 0.15)
                if lane.getIndex() == 0:
                    ax.plot(*right.T, color=MARK, lw=lw_per_m * 0.3, zorder=z)
                else:
                    for dash in dash_segments(right, 3.0, 6.0):
                        ax.plot(*dash.T, color=MARK, lw=lw_per_m * 0.25, zorder=z)
                if lane.getIndex() == len(lanes) - 1:
                    left = offset_polyline(shape, w / 2.0 - 0.15)
                    ax.plot(*left.T, color=CENTRE, lw=lw_per_m * 0.3, zorder=z)

    draw(layers.ground, elevated=False)
    draw(layers.elevated, elevated=True)
