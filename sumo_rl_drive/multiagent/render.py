"""The multi-agent env's frames: every learning car from above, north up, in one picture."""

from __future__ import annotations

import math

import numpy as np

from sumo_rl_drive.envs.state import DrivingState
from sumo_rl_drive.render import TopDownRenderer, VehicleKind, Vehicles, ViewConfig
from sumo_rl_drive.road.base import RoadMap

FRAME_SIZE = (480, 480)  # [px] (height, width)
MARGIN = 25.0  # road shown beyond the outermost cars [m]
MIN_HALF = 40.0  # the view reaches at least this far from its centre [m]


class SceneFrame:
    """Draws the cars of a step and the vehicles they see.

    The view is centred on the middle of the cars' bounding box and reaches ``MARGIN`` beyond
    it (at least ``MIN_HALF`` each way), so cars far apart make a zoomed-out picture. The
    learning cars are drawn in the ego colour, their neighbours (background traffic, front
    vehicles, obstacles) as in the single-agent frames; traffic that no car sees (beyond every
    car's neighbour radius) is not known to the env and not drawn.
    """

    def __init__(self, road: RoadMap, size: tuple[int, int] = FRAME_SIZE) -> None:
        if size[0] != size[1]:
            raise ValueError(f"a scene frame is square, got {size}")
        self.renderer = TopDownRenderer(road)
        self.size = size

    def frame(self, states: list[DrivingState | None]) -> np.ndarray:
        """The (H, W, 3) uint8 picture of ``states`` (one per live car)."""
        scenes = [s.scene for s in states if s is not None]
        if not scenes:
            raise ValueError("no car to draw")
        rows = []
        for sc in scenes:
            kind = np.where(sc.obstacle, VehicleKind.OBSTACLE, VehicleKind.VEHICLE)
            for i in range(len(sc.yaws)):
                c = sc.centres[i]
                rows.append((c[0], c[1], sc.yaws[i], sc.lengths[i], sc.widths[i], sc.z, kind[i]))
        for sc in scenes:  # last: drawn on top of their twins seen by the other cars
            b = sc.ego
            rows.append((b.x, b.y, b.yaw, b.length, b.width, sc.z, VehicleKind.EGO))
        data = np.array(rows, dtype=np.float64)
        xs = np.array([sc.ego.x for sc in scenes])
        ys = np.array([sc.ego.y for sc in scenes])
        cx, cy = 0.5 * (xs.min() + xs.max()), 0.5 * (ys.min() + ys.max())
        half = max(MIN_HALF, 0.5 * max(np.ptp(xs), np.ptp(ys)) + MARGIN)
        h, w = self.size
        self.renderer.frame_view = ViewConfig(ahead=half, behind=half, side=half, width=w, height=h)
        pose = (float(cx), float(cy), math.pi / 2, scenes[0].z)
        target = scenes[0].target if len(scenes) == 1 else None
        img: np.ndarray = self.renderer.frame(
            pose, Vehicles(data, has_z=False, has_kind=True), size=self.size, target=target,
            draw_ego=False, signals=scenes[0].signals,
        )  # fmt: skip
        return img
