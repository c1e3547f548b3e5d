"""Example pictures for the docs: the same moment as the 84 x 84 observation and a 480 x 480
RGB frame, on a curve of ``highway_eight``, at its overpass (ego on the underpass and on the
bridge) and at a junction of ``rural_junctions`` with the navigation view.

``python -m sumo_rl_drive.tools.doc_pictures [out_dir]`` writes them (default ``docs/render``).
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from sumo_rl_drive.render.renderer import TopDownRenderer, VehicleKind, Vehicles
from sumo_rl_drive.render.view import NAVIGATION_VIEW
from sumo_rl_drive.road.base import RoadMap

__all__ = ["Placement", "lane_pose", "scene", "write_examples"]

OBS_PREVIEW_SCALE = 4  # the observation is also saved enlarged (nearest neighbour) for reading


def lane_pose(road_map: RoadMap, lane_id: str, s: float) -> tuple[float, float, float, float]:
    """(x, y, yaw, z) [m, m, rad, m] of the centre-line point ``s`` [m] along a lane (clamped to
    the lane), heading along the lane."""
    shape = road_map.lane(lane_id).shape
    seg = np.linalg.norm(np.diff(shape[:, :2], axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    s = min(max(s, 0.0), float(cum[-1]))
    i = min(int(np.searchsorted(cum, s, side="right")) - 1, len(seg) - 1)
    f = (s - cum[i]) / seg[i] if seg[i] > 0 else 0.0
    p = shape[i] + f * (shape[i + 1] - shape[i])
    d = shape[i + 1] - shape[i]
    return float(p[0]), float(p[1]), math.atan2(float(d[1]), float(d[0])), float(p[2])


@dataclass(frozen=True)
class Placement:
    """A box on a lane: ``s`` [m] along ``lane``, with its size [m] and kind."""

    lane: str
    s: float
    length: float = 4.5
    width: float = 1.8
    kind: VehicleKind = VehicleKind.VEHICLE


def scene(road_map: RoadMap, placements: list[Placement]) -> Vehicles:
    """Boxes at lane positions (heading along their lanes)."""
    poses = [lane_pose(road_map, p.lane, p.s) for p in placements]
    return Vehicles.of(
        x=[q[0] for q in poses],
        y=[q[1] for q in poses],
        yaw=[q[2] for q in poses],
        length=[p.length for p in placements],
        width=[p.width for p in placements],
        z=[q[3] for q in poses],
        kind=[int(p.kind) for p in placements],
    )


def _save(
    out_dir: Path,
    stem: str,
    renderer: TopDownRenderer,
    ego: tuple[float, float, float, float],
    vehicles: Vehicles,
    size: int = 480,
) -> list[Path]:
    obs = renderer.observation(ego, vehicles)[0]
    rgb = renderer.frame(ego, vehicles, size=(size, size))
    big = cv2.resize(
        obs,
        (obs.shape[1] * OBS_PREVIEW_SCALE, obs.shape[0] * OBS_PREVIEW_SCALE),
        interpolation=cv2.INTER_NEAREST,
    )
    paths = [
        out_dir / f"{stem}_obs.png",
        out_dir / f"{stem}_obs_x{OBS_PREVIEW_SCALE}.png",
        out_dir / f"{stem}_rgb.png",
    ]
    cv2.imwrite(str(paths[0]), obs)
    cv2.imwrite(str(paths[1]), big)
    cv2.imwrite(str(paths[2]), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    return paths


def _crossing(road_map: RoadMap, a: str, b: str) -> tuple[float, float]:
    """Where the centre lines of lanes ``a`` and ``b`` cross (first segment pair) [m]."""
    pa, pb = road_map.lane(a).shape[:, :2], road_map.lane(b).shape[:, :2]
    for i in range(len(pa) - 1):
        for j in range(len(pb) - 1):
            p, r = pa[i], pa[i + 1] - pa[i]
            q, t = pb[j], pb[j + 1] - pb[j]
            den = r[0] * t[1] - r[1] * t[0]
            if abs(den) < 1e-12:
                continue
            u = ((q[0] - p[0]) * t[1] - (q[1] - p[1]) * t[0]) / den
            w = ((q[0] - p[0]) * r[1] - (q[1] - p[1]) * r[0]) / den
            if 0.0 <= u <= 1.0 and 0.0 <= w <= 1.0:
                x = p + u * r
                return float(x[0]), float(x[1])
    raise ValueError(f"lanes {a} and {b} do not cross")


def _s_of(road_map: RoadMap, lane_id: str, xy: tuple[float, float]) -> float:
    """Arc length [m] along a lane of the centre-line point nearest ``xy``."""
    shape = road_map.lane(lane_id).shape[:, :2]
    seg = np.diff(shape, axis=0)
    ln = np.linalg.norm(seg, axis=1)
    cum = np.concatenate([[0.0], np.cumsum(ln)])
    rel = np.asarray(xy) - shape[:-1]
    t = np.clip(np.sum(rel * seg, axis=1) / np.maximum(ln**2, 1e-12), 0.0, 1.0)
    d = np.linalg.norm(rel - t[:, None] * seg, axis=1)
    k = int(np.argmin(d))
    return float(cum[k] + t[k] * ln[k])


def write_examples(out_dir: str | Path = "docs/render") -> list[Path]:
    """Write the example PNGs to ``out_dir``; returns their paths."""
    from sumo_rl_drive.road.sumo_map import SumoRoadMap

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []

    # 1. a right-hand curve of highway_eight, traffic ahead and beside, an obstacle
    hw = SumoRoadMap.from_network("highway_eight")
    r = TopDownRenderer(hw)
    s = 150.0
    n_opp = hw.lane("-east_2_2").length
    ego = lane_pose(hw, "east_2_1", s)
    cars = scene(
        hw,
        [
            Placement("east_2_1", s + 18.0),
            Placement("east_2_2", s + 7.0, length=5.0),
            Placement("east_2_0", s - 7.0),
            Placement("east_2_0", s + 26.0, length=1.0, width=1.0, kind=VehicleKind.OBSTACLE),
            Placement("-east_2_2", n_opp - s - 20.0, length=12.0, width=2.5),
            Placement("-east_2_1", n_opp - s + 5.0),
        ],
    )
    written += _save(out, "highway_curve", r, ego, cars)

    # 2. the overpass: same place, ego on the underpass, then on the bridge
    x, y = _crossing(hw, "underpass_1", "bridge_1")
    s_under = _s_of(hw, "underpass_1", (x, y))
    s_bridge = _s_of(hw, "bridge_1", (x, y))
    bridge_cars = [
        Placement("bridge_1", s_bridge + 2.0),
        Placement("-bridge_0", hw.lane("-bridge_0").length - s_bridge - 12.0),
    ]
    under_cars = [
        Placement("underpass_1", s_under + 16.0),
        Placement("-underpass_2", hw.lane("-underpass_2").length - s_under + 6.0),
    ]
    traffic = scene(hw, bridge_cars + under_cars)
    ego_under = lane_pose(hw, "underpass_1", s_under - 6.0)
    ego_bridge = lane_pose(hw, "bridge_1", s_bridge - 6.0)
    written += _save(out, "overpass_underpass", r, ego_under, traffic)
    written += _save(out, "overpass_bridge", r, ego_bridge, traffic)

    # 3. navigation view approaching a junction of rural_junctions (unmarked road J10_J20)
    rural = SumoRoadMap.from_network("rural_junctions")
    rn = TopDownRenderer(rural, view=NAVIGATION_VIEW)
    lane = "J10_J20_0"
    length = rural.lane(lane).length
    ego_nav = lane_pose(rural, lane, length - 35.0)
    nav_cars = scene(
        rural,
        [
            Placement("-J10_J20_0", 10.0),
            Placement("J20_J21_0", 12.0),
        ],
    )
    written += _save(out, "rural_navigation", rn, ego_nav, nav_cars)
    return written


if __name__ == "__main__":
    for path in write_examples(sys.argv[1] if len(sys.argv) > 1 else "docs/render"):
        print(path)
