"""Which lanes the cars of this project may use: SUMO's vehicle-class permissions.

Real networks (``netconvert --osm``, grids with ``--sidewalks.guess --bikelanes.guess``) hold
lanes and whole edges that a passenger car may not use: sidewalks, cycle lanes, footways,
rail, bus-only lanes. Every car here (the egos' SUMO twins, background traffic, front
vehicles, obstacles) is a copy of SUMO's ``DEFAULT_VEHTYPE``, whose vehicle class is
``passenger``; the road map, the topology, spawn points, routes and traffic use only the lanes
that class may use.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

EGO_VCLASS = "passenger"  # SUMO's vehicle class of DEFAULT_VEHTYPE, which all our cars copy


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
