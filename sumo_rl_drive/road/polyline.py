"""Polyline helpers on numpy arrays of points (N, 2) [m]."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


def vertex_normals(points: FloatArray) -> FloatArray:
    """Unit left normals at each vertex of a polyline (N, 2), averaged over adjacent segments."""
    pts = np.asarray(points, dtype=np.float64)[:, :2]
    seg = np.diff(pts, axis=0)
    lengths = np.linalg.norm(seg, axis=1, keepdims=True)
    seg = seg / np.maximum(lengths, 1e-12)
    seg_normals = np.stack([-seg[:, 1], seg[:, 0]], axis=1)
    normals = np.empty_like(pts)
    normals[0] = seg_normals[0]
    normals[-1] = seg_normals[-1]
    if len(pts) > 2:
        mid = seg_normals[:-1] + seg_normals[1:]
        # miter scaling keeps the offset distance right at corners
        dots = np.sum(mid * seg_normals[1:], axis=1, keepdims=True)
        normals[1:-1] = mid / np.maximum(dots, 0.2)
    return normals


def offset_polyline(points: FloatArray, distance: float) -> FloatArray:
    """The polyline shifted sideways by ``distance`` [m] (positive = to the left)."""
    pts = np.asarray(points, dtype=np.float64)[:, :2]
    return pts + distance * vertex_normals(pts)


def polyline_length(points: FloatArray) -> float:
    """Length of a polyline [m] (2-D)."""
    pts = np.asarray(points, dtype=np.float64)[:, :2]
    return float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum())


def dash_segments(points: FloatArray, dash: float, gap: float) -> list[FloatArray]:
    """Split a polyline into dashes of ``dash`` [m] separated by ``gap`` [m]."""
    pts = np.asarray(points, dtype=np.float64)[:, :2]
    seg = np.diff(pts, axis=0)
    seg_len = np.linalg.norm(seg, axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg_len)])
    total = cum[-1]
    out: list[FloatArray] = []
    start = gap / 2.0
    while start < total:
        end = min(start + dash, total)
        s = np.concatenate([[start], cum[(cum > start) & (cum < end)], [end]])
        x = np.interp(s, cum, pts[:, 0])
        y = np.interp(s, cum, pts[:, 1])
        out.append(np.stack([x, y], axis=1))
        start = end + gap
    return out
