"""The top-down renderer seen from an env: a scene snapshot in, an image or a frame out."""

from __future__ import annotations

import numpy as np

from sumo_rl_drive.envs.state import DrivingState, Scene
from sumo_rl_drive.render import DEFAULT_VIEW, TopDownRenderer, VehicleKind, Vehicles, ViewConfig
from sumo_rl_drive.road.base import RoadMap

FRAME_SIZE = (480, 480)  # [px] (height, width)
_KIND_CODES = np.array([VehicleKind.VEHICLE, VehicleKind.OBSTACLE], dtype=np.float64)
"""The renderer's kind code of a box, indexed by its obstacle flag."""


def scene_vehicles(scene: Scene) -> Vehicles | None:
    """The scene's other road users as the renderer's boxes (vehicles and obstacles), or None
    when there are none."""
    n = len(scene.yaws)
    if not n:
        return None
    data = np.empty((n, 7), dtype=np.float64)
    data[:, 0:2] = scene.centres
    data[:, 2] = scene.yaws
    data[:, 3] = scene.lengths
    data[:, 4] = scene.widths
    data[:, 5] = scene.z  # neighbours are on the ego's level already
    data[:, 6] = _KIND_CODES.take(scene.obstacle)  # (np.where with the enum costs ~10x)
    return Vehicles(data, has_z=False, has_kind=True)


class SceneRenderer:
    """Draws a :class:`DrivingState`'s scene: the grayscale observation and RGB frames.

    Args:
        road: the road map.
        view: observation view geometry (the navigation tasks use a wider one).
    """

    def __init__(self, road: RoadMap, view: ViewConfig = DEFAULT_VIEW) -> None:
        self.renderer = TopDownRenderer(road, view=view)
        self.shape = (1, view.height, view.width)

    def _pose(self, scene: Scene) -> tuple[float, float, float, float]:
        b = scene.ego
        return (b.x, b.y, b.yaw, scene.z)

    def image(self, state: DrivingState) -> np.ndarray:
        scene = state.scene
        return self.renderer.observation(
            self._pose(scene),
            scene_vehicles(scene),
            (scene.ego.length, scene.ego.width),
            scene.signals,
        )

    def frame(self, state: DrivingState, size: tuple[int, int] = FRAME_SIZE) -> np.ndarray:
        scene = state.scene
        return self.renderer.frame(
            self._pose(scene),
            scene_vehicles(scene),
            size=size,
            ego_size=(scene.ego.length, scene.ego.width),
            target=scene.target,
            signals=scene.signals,
        )
