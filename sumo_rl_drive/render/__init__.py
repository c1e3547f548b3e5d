"""Headless top-down rendering (OpenCV + numpy): grayscale observations and RGB frames.

See ``docs/render.md``. The usual entry point::

    from sumo_rl_drive.render import TopDownRenderer, Vehicles
    from sumo_rl_drive.road import SumoRoadMap

    renderer = TopDownRenderer(SumoRoadMap.from_network("highway_eight"))
    obs = renderer.observation((x, y, yaw, z), Vehicles.of(xs, ys, yaws))  # (1, 84, 84) uint8
    rgb = renderer.frame((x, y, yaw, z), vehicles)  # (480, 480, 3) uint8
"""

from sumo_rl_drive.render.palette import GRAY, RGB, GrayPalette, RgbPalette
from sumo_rl_drive.render.renderer import (
    EgoPose,
    TopDownRenderer,
    VehicleKind,
    Vehicles,
    VehiclesLike,
)
from sumo_rl_drive.render.static_layer import (
    LEVELS,
    RAISED_MIN_Z,
    Level,
    MapGeometry,
    StaticLayer,
    clear_render_cache,
    level_for_z,
    map_geometry,
    map_layer,
)
from sumo_rl_drive.render.view import (
    DEFAULT_VIEW,
    NAVIGATION_VIEW,
    ViewConfig,
    world_to_pixel_matrix,
)

__all__ = [
    "DEFAULT_VIEW",
    "GRAY",
    "LEVELS",
    "NAVIGATION_VIEW",
    "RAISED_MIN_Z",
    "RGB",
    "EgoPose",
    "GrayPalette",
    "Level",
    "MapGeometry",
    "RgbPalette",
    "StaticLayer",
    "TopDownRenderer",
    "VehicleKind",
    "Vehicles",
    "VehiclesLike",
    "ViewConfig",
    "clear_render_cache",
    "level_for_z",
    "map_geometry",
    "map_layer",
    "world_to_pixel_matrix",
]
