"""The renderer needs only the RoadMap interface: a hand-made map with an overpass, no SUMO."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from sumo_rl_drive.render import DEFAULT_VIEW, GRAY, TopDownRenderer, map_geometry
from sumo_rl_drive.road import Lane, LanePose, RoadMap

MARKING_MIN = (GRAY.road + GRAY.marking) / 2


def _lane(road: str, points: list[tuple[float, float, float]], width: float = 3.5) -> Lane:
    shape = np.asarray(points, dtype=np.float64)
    length = float(np.linalg.norm(np.diff(shape[:, :2], axis=0), axis=1).sum())
    return Lane(
        id=f"{road}_0",
        road=road,
        index=0,
        shape=shape,
        width=width,
        length=length,
        internal=False,
        markings=True,
        left=None,
        right=None,
        successors=(),
        predecessors=(),
        next_straight=None,
        prev_straight=None,
    )


class CrossingMap(RoadMap):
    """A one-lane road along y = 0 and a one-lane bridge along x = 0, 6 m high in the middle."""

    def __init__(self) -> None:
        self.lanes = {
            "ground_0": _lane("ground", [(-60.0, 0.0, 0.0), (60.0, 0.0, 0.0)]),
            "bridge_0": _lane(
                "bridge", [(0.0, -70.0, 0.0), (0.0, -20.0, 6.0), (0.0, 20.0, 6.0), (0.0, 70.0, 0.0)]
            ),
        }
        self.junction_polygons = []

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        return (-60.0, -70.0, 60.0, 70.0)

    def locate(
        self,
        x: float,
        y: float,
        yaw: float | None = None,
        z: float | None = None,
        prefer: str | None = None,
    ) -> LanePose | None:
        return None

    def point_at(self, lane_id: str, s: float) -> tuple[float, float, float]:
        shape = self.lanes[lane_id].shape
        cum = np.concatenate(
            [[0.0], np.cumsum(np.linalg.norm(np.diff(shape[:, :2], axis=0), axis=1))]
        )
        return tuple(float(np.interp(s, cum, shape[:, k])) for k in range(3))  # type: ignore[return-value]

    def curvature(self, lane: str, s: float, span: float = 20.0) -> float:
        return 0.0

    def on_road(self, xy: NDArray[np.float64], z: float | None = None) -> NDArray[np.bool_]:
        return np.zeros(len(xy), dtype=bool)


def test_levels_from_lane_z_on_a_hand_made_map() -> None:
    road_map = CrossingMap()
    geometry = map_geometry(road_map)
    assert geometry.has_raised
    extent = geometry.levels["raised"].extent()
    assert extent is not None
    # the bridge is raised where its centre line is at 1 m or more: |y| <= 20 + 50 * 5/6
    assert abs(extent[1] + (20 + 50 * 5 / 6)) < 2.0 and abs(extent[3] - (20 + 50 * 5 / 6)) < 2.0

    renderer = TopDownRenderer(road_map)
    ppm = DEFAULT_VIEW.pixels_per_metre
    cx, cy = DEFAULT_VIEW.ego_pixel
    edge = round(cx + 1.75 * ppm)  # the lane's solid right edge
    inner = [round(cx) - 1, round(cx)]  # the lane centre columns
    crossing_rows = slice(round(cy - 12.0 * ppm), round(cy - 8.0 * ppm))  # 8..12 m ahead
    for pose in [(-10.0, 0.0, 0.0, 0.0), (0.0, -10.0, math.pi / 2, 6.0)]:
        img = renderer.observation(pose)[0]
        # the crossing 10 m ahead: own road on top, no edge lines of the other road across
        assert (img[crossing_rows, inner] == GRAY.road).all()
        assert (img[:, edge - 1 : edge + 2].max(axis=1) >= MARKING_MIN).all()
        # the other road's surface shows beside the own one at the crossing
        row = round(cy - 10.0 * ppm)
        assert img[row, round(cx - 8.0 * ppm)] == GRAY.road
        # seen from the other level, the other road's edge lines cut across
        other = renderer.observation((*pose[:3], 6.0 - pose[3]))[0]
        assert (other[crossing_rows, inner] >= MARKING_MIN).any()
