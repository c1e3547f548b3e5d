"""Collisions with another learning car: the two boxes decide (SUMO's report of one is not
taken), collisions with anything else as before."""

from __future__ import annotations

import numpy as np

from sumo_rl_drive.sim.egos import EGO_TYPE
from sumo_rl_drive.sim.neighbours import Neighbours
from sumo_rl_drive.sim.traffic import BACKGROUND_TYPE
from sumo_rl_drive.vehicle.collision import CollisionKind, check_collision
from sumo_rl_drive.vehicle.geometry import Box2D

EGO = Box2D(0.0, 0.0, 0.0, 4.72, 1.85)  # body centre at the origin, heading +x


def _beside(lateral: float, vtype: str, vid: str = "car_1") -> Neighbours:
    """One vehicle of ``vtype`` level with the ego, ``lateral`` metres to its left (SUMO's
    front-bumper reference, angle 90 deg = heading +x)."""
    one = np.array
    return Neighbours(
        ids=(vid,), x=one([2.36]), y=one([lateral]), z=one([0.0]), angle=one([90.0]),
        length=one([4.72]), width=one([1.85]), speed=one([10.0]), types=(vtype,),
        other_level=(),
    )  # fmt: skip


def test_sumo_reporting_two_learning_cars_side_by_side_is_not_a_collision() -> None:
    report = (("car_1", "collision"),)
    side_by_side = check_collision(EGO, _beside(4.0, EGO_TYPE), sumo_reported=report)
    assert side_by_side.kind is CollisionKind.NONE
    touching = check_collision(EGO, _beside(1.0, EGO_TYPE), sumo_reported=report)
    assert (touching.kind, touching.other, touching.source) == (CollisionKind.EGO, "car_1", "boxes")


def test_sumo_reports_of_other_vehicles_still_count() -> None:
    report = (("bg.3", "collision"),)
    hit = check_collision(EGO, _beside(4.0, BACKGROUND_TYPE, "bg.3"), sumo_reported=report)
    assert (hit.kind, hit.other, hit.source) == (CollisionKind.VEHICLE, "bg.3", "sumo")
