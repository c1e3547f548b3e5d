"""Static map layers: levels, markings in the raster, caching, memory."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_rl_drive.render import (
    DEFAULT_VIEW,
    GRAY,
    RAISED_MIN_Z,
    StaticLayer,
    clear_render_cache,
    level_for_z,
    map_geometry,
    map_layer,
)
from sumo_rl_drive.road import SumoRoadMap

PPM = DEFAULT_VIEW.raster_pixels_per_metre
OVERSAMPLE = DEFAULT_VIEW.oversample


def raster_value(layer: StaticLayer, x: float, y: float) -> int:
    col, row = layer.world_to_raster() @ np.array([x, y, 1.0])
    return int(layer.image[round(row), round(col)])


@pytest.mark.parametrize(
    ("z", "level"),
    [
        (None, "ground"),
        (-2.0, "ground"),
        (0.0, "ground"),
        (0.99, "ground"),
        (1.0, "raised"),
        (8.0, "raised"),
    ],
)
def test_level_for_z(z: float | None, level: str) -> None:
    assert RAISED_MIN_Z == 1.0
    assert level_for_z(z) == level


def test_highway_has_a_raised_level_only_at_the_bridge(highway: SumoRoadMap) -> None:
    geometry = map_geometry(highway)
    assert geometry.has_raised
    raised = geometry.levels["raised"]
    extent = raised.extent()
    assert extent is not None
    # the raised part of the bridge: the middle of the eight, not its ends at +-(175..280) m
    assert max(abs(v) for v in extent) < 160
    assert raised.roads.select(-1.0, -1.0, 1.0, 1.0)  # the deck over the crossing
    assert len(raised.solid) and len(raised.dashed) and len(raised.rails)
    ground = geometry.levels["ground"]
    assert ground.roads.select(-1.0, -1.0, 1.0, 1.0)  # the underpass below it
    assert not ground.rails.items  # guard rails only on raised roads
    assert geometry.draw_order("ground") == ("raised", "ground")
    assert geometry.draw_order("raised") == ("ground", "raised")


def test_the_two_layers_differ_only_at_the_crossing(highway: SumoRoadMap) -> None:
    ground = map_layer(highway, PPM, "ground", OVERSAMPLE)
    raised = map_layer(highway, PPM, "raised", OVERSAMPLE)
    assert ground.image.shape == raised.image.shape
    rows, cols = np.nonzero(ground.image != raised.image)
    assert len(rows) > 1000
    xy = (raised.raster_to_world() @ np.stack([cols, rows, np.ones_like(rows)])).T
    # two 24 m wide carriageway pairs crossing at right angles around (0, 0) ...
    far = xy[np.abs(xy).max(axis=1) >= 20.0]
    # ... and, elsewhere, only antialiasing seams where the bridge ramps pass 1 m
    seams = []
    for lane in highway.lanes.values():
        z = lane.shape[:, 2]
        for i in np.flatnonzero((z[:-1] >= RAISED_MIN_Z) != (z[1:] >= RAISED_MIN_Z)):
            t = (RAISED_MIN_Z - z[i]) / (z[i + 1] - z[i])
            seams.append(lane.shape[i, :2] + t * (lane.shape[i + 1, :2] - lane.shape[i, :2]))
    assert len(seams) >= 4
    if len(far):
        dist = np.linalg.norm(far[:, None, :] - np.asarray(seams)[None], axis=2).min(axis=1)
        assert dist.max() < 3.0
        assert len(far) < 0.2 * len(xy)
    assert ground.top_mask is not None and raised.top_mask is not None


def test_map_without_raised_roads_has_one_layer(straights: SumoRoadMap) -> None:
    assert not map_geometry(straights).has_raised
    ground = map_layer(straights, PPM, "ground", OVERSAMPLE)
    assert map_layer(straights, PPM, "raised", OVERSAMPLE) is ground
    assert ground.top_mask is None


def test_raster_values_on_a_straight(straights: SumoRoadMap) -> None:
    layer = map_layer(straights, PPM, "ground", OVERSAMPLE)
    y0 = float(straights.lane("south_0").shape[0, 1])  # lane 0 centre, 3.5 m wide
    assert raster_value(layer, 1000.0, y0) == GRAY.road
    assert raster_value(layer, 1000.0, y0 - 1.75) >= 200  # solid outer edge
    assert raster_value(layer, 1000.0, y0 - 3.0) == GRAY.off_road
    # the centre line between south and -south (y = 0) is solid along its whole length
    xs = np.arange(100.0, 2500.0, 0.7)
    assert min(raster_value(layer, float(x), 0.0) for x in xs) >= 200
    # the dashed line between lanes 0 and 1: painted about a third of the way
    painted = np.array([raster_value(layer, float(x), y0 + 1.75) >= 200 for x in xs])
    assert 0.25 < painted.mean() < 0.5


def test_unmarked_roads_have_no_marking_shapes(rural: SumoRoadMap) -> None:
    ground = map_geometry(rural).levels["ground"]
    # J00_J01 (x = +-1.5, y = 2..118) and its opposite lane: no markings
    box = (-3.5, 20.0, 3.5, 100.0)
    assert not ground.solid.select(*box)
    assert not ground.dashed.select(*box)
    assert ground.roads.select(*box)
    # J01_J11 is marked
    assert ground.solid.select(60.0, 115.0, 70.0, 125.0)


def test_layers_are_cached_and_small(highway: SumoRoadMap) -> None:
    a = map_layer(highway, PPM, "ground", OVERSAMPLE)
    assert map_layer(highway, PPM, "ground", OVERSAMPLE) is a
    raised = map_layer(highway, PPM, "raised", OVERSAMPLE)
    assert a.nbytes + raised.nbytes < 100e6  # the whole eight, both levels
    xmin, ymin, xmax, ymax = map_geometry(highway).bounds
    assert a.image.shape == pytest.approx(((ymax - ymin) * PPM, (xmax - xmin) * PPM), abs=2)
    clear_render_cache()
    b = map_layer(highway, PPM, "ground", OVERSAMPLE)
    assert b is not a
    assert np.array_equal(a.image, b.image)
