"""Sharp corners inside imported OSM edges become arcs a car can drive (pure geometry, then
a real import of the tests' town, whose outer ring bends at single nodes)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from sumo_rl_drive.maps.corners import ARC_STEP, SHARP, round_shape
from sumo_rl_drive.maps.importer import import_network
from sumo_rl_drive.road.sumo_map import SumoRoadMap
from tests.helpers.networks import town_with_lights


def _turns(points: np.ndarray) -> np.ndarray:
    d = np.diff(points[:, :2], axis=0)
    heading = np.arctan2(d[:, 1], d[:, 0])
    return np.abs((np.diff(heading) + math.pi) % (2 * math.pi) - math.pi)


def test_a_right_angle_becomes_an_arc_of_the_radius() -> None:
    square = [(0.0, 0.0), (100.0, 0.0), (100.0, 100.0)]
    out, n = round_shape(square, 10.0)
    assert n == 1 and out[0] == square[0] and out[-1] == square[-1]
    arc = np.array(out[1:-1])
    # tangent points 10 m before and after the corner; every point 10 m from the centre
    assert arc[0] == pytest.approx((90.0, 0.0)) and arc[-1] == pytest.approx((100.0, 10.0))
    assert np.hypot(arc[:, 0] - 90.0, arc[:, 1] - 10.0) == pytest.approx(10.0)
    assert _turns(np.array(out)).max() <= ARC_STEP + 1e-9


def test_gentle_bends_and_short_segments() -> None:
    gentle = [(0.0, 0.0), (100.0, 0.0), (200.0, 20.0)]  # 11 degrees: kept
    assert round_shape(gentle, 10.0) == (gentle, 0)
    short = [(0.0, 0.0), (4.0, 0.0), (4.0, 4.0)]  # the arc takes 45 % of each segment
    out, n = round_shape(short, 10.0)
    assert n == 1 and out[1] == pytest.approx((4.0 - 0.45 * 4.0, 0.0))


def test_an_imported_town_has_no_sharp_corner_left_unless_asked(tmp_path: Path) -> None:
    osm = town_with_lights(tmp_path / "town.osm")
    rounded = import_network(osm, "rounded", tmp_path)
    sharp = import_network(osm, "sharp", tmp_path, corner_radius=0.0)
    assert rounded.corners_rounded > 0 and sharp.corners_rounded == 0

    def worst(net: Path) -> float:
        road = SumoRoadMap.from_network(net)
        return max(
            (_turns(v.shape).max() for v in road.lanes.values() if not v.internal
             and len(v.shape) > 2),
            default=0.0,
        )  # fmt: skip

    assert worst(sharp.net) > math.radians(60)
    assert worst(rounded.net) <= SHARP
