"""ViewConfig: the ego-centric, heading-up view geometry."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydantic import ValidationError

from sumo_rl_drive.render import DEFAULT_VIEW, NAVIGATION_VIEW, ViewConfig, world_to_pixel_matrix


def test_default_view_geometry() -> None:
    v = ViewConfig()
    assert (v.ahead, v.behind, v.side, v.width, v.height) == (30.0, 10.0, 20.0, 84, 84)
    assert v.pixels_per_metre == pytest.approx(84 / 40)
    assert v.raster_pixels_per_metre == pytest.approx(2 * 84 / 40)
    # the ego centre: between the middle columns, three quarters down (more road ahead)
    assert v.ego_pixel == pytest.approx((41.5, 62.5))
    # the view rectangle maps exactly onto the image's extent [-0.5, 83.5]
    assert v.pixel_of(30.0, 20.0) == pytest.approx((-0.5, -0.5))
    assert v.pixel_of(-10.0, -20.0) == pytest.approx((83.5, 83.5))


def test_navigation_view_is_wider_and_further_ahead() -> None:
    assert NAVIGATION_VIEW.ahead > DEFAULT_VIEW.ahead
    assert NAVIGATION_VIEW.side > DEFAULT_VIEW.side
    assert (NAVIGATION_VIEW.width, NAVIGATION_VIEW.height) == (84, 84)
    col, row = NAVIGATION_VIEW.ego_pixel
    assert col == pytest.approx(41.5)
    assert row > 0.75 * 84  # ego near the bottom: 50 m ahead vs 10 m behind


def test_view_is_frozen_and_strict() -> None:
    v = ViewConfig()
    with pytest.raises(ValidationError):
        v.ahead = 50.0
    with pytest.raises(ValidationError):
        ViewConfig(ahed=30.0)  # type: ignore[call-arg]
    with pytest.raises(ValidationError, match="non-square"):
        ViewConfig(ahead=50.0)  # 60 m tall, 40 m wide at 84 x 84
    assert ViewConfig(ahead=50.0, width=56).pixels_per_metre == pytest.approx(84 / 60)


def test_fit_keeps_the_view_centred_at_other_sizes() -> None:
    v = DEFAULT_VIEW
    assert v.fit(84, 84) == pytest.approx((v.pixels_per_metre, *v.ego_pixel))
    ppm, col, row = v.fit(480, 480)
    assert ppm == pytest.approx(12.0)
    assert (col, row) == pytest.approx((239.5, 359.5))
    ppm, col, row = v.fit(480, 640)  # wider frame: same scale, more to the sides
    assert ppm == pytest.approx(12.0)
    assert col == pytest.approx(319.5)
    assert v.radius() == pytest.approx(math.hypot(30.0, 20.0))


@pytest.mark.parametrize("yaw", [0.0, 0.7, -2.4, math.pi])
def test_world_to_pixel_matrix_heading_up(yaw: float) -> None:
    v = DEFAULT_VIEW
    ex, ey = 100.0, -50.0
    m = world_to_pixel_matrix(ex, ey, yaw, v.pixels_per_metre, *v.ego_pixel)
    fwd = np.array([math.cos(yaw), math.sin(yaw)])
    left = np.array([-math.sin(yaw), math.cos(yaw)])
    for f, lat in [(0.0, 0.0), (20.0, 0.0), (0.0, 5.0), (-7.0, -3.0)]:
        p = np.array([ex, ey]) + f * fwd + lat * left
        px = m[:, :2] @ p + m[:, 2]
        assert px == pytest.approx(v.pixel_of(f, lat))
