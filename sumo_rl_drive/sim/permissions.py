"""Which lanes the cars of this project may use: SUMO's vehicle-class permissions.

Real networks (``netconvert --osm``, grids with ``--sidewalks.guess --bikelanes.guess``) hold
lanes and whole edges that a passenger car may not use: sidewalks, cycle lanes, footways,
rail, bus-only lanes. Every car here (the egos' SUMO twins, background traffic, front
vehicles, obstacles) is a copy of SUMO's ``DEFAULT_VEHTYPE``, whose vehicle class is the
session's (``SessionConfig.vehicle_class``, a task's ``vehicle_class``: ``passenger`` unless
given, e.g. ``vip`` on a race track whose lanes admit only that class, ``bus`` or ``truck``);
the road map, the topology, spawn points, routes and traffic use only the lanes that class
may use.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from sumo_rl_drive.errors import ConfigError

EGO_VCLASS = "passenger"  # SUMO's vehicle class of DEFAULT_VEHTYPE, which all our cars copy

VEHICLE_CLASSES = (
    "private", "emergency", "authority", "army", "vip", "pedestrian", "passenger", "hov",
    "taxi", "bus", "coach", "delivery", "truck", "trailer", "tram", "rail_urban", "rail",
    "rail_electric", "rail_fast", "motorcycle", "moped", "bicycle", "evehicle", "ship",
    "container", "cable_car", "subway", "aircraft", "wheelchair", "scooter", "drone",
    "custom1", "custom2",
)  # fmt: skip
"""SUMO's vehicle classes (its documentation's "Abstract Vehicle Class" list)."""


def check_vclass(vclass: str) -> str:
    """``vclass`` if SUMO knows it, else a ConfigError (a ValueError) listing the classes."""
    if vclass not in VEHICLE_CLASSES:
        raise ConfigError(
            f"unknown vehicle class {vclass!r}; SUMO's classes: {', '.join(VEHICLE_CLASSES)}"
        )
    return vclass


def allows(allowed: Iterable[str], vclass: str = EGO_VCLASS) -> bool:
    """Whether a lane whose allowed classes (libsumo's ``lane.getAllowed``) are ``allowed``
    admits ``vclass``; libsumo lists every permitted class, and an empty list means all."""
    names = tuple(allowed)
    return not names or vclass in names or "all" in names


def lane_allows(api: Any, lane_id: str, vclass: str = EGO_VCLASS) -> bool:
    """Whether the lane ``lane_id`` of the loaded simulation admits ``vclass``."""
    if vclass in api.lane.getDisallowed(lane_id):
        return False
    return allows(api.lane.getAllowed(lane_id), vclass)
