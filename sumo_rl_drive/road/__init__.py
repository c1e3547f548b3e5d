"""Road geometry: lanes, offsets, headings, curvature, markings, drivable area."""

from sumo_rl_drive.road.base import Lane, LaneChange, LanePose, Marking, RoadMap
from sumo_rl_drive.road.sumo_map import SumoRoadMap, circle_curvature

__all__ = [
    "Lane",
    "LaneChange",
    "LanePose",
    "Marking",
    "RoadMap",
    "SumoRoadMap",
    "circle_curvature",
]
