"""Oriented boxes: SAT overlap, clearance, vectorised versions, SUMO pose conversions."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_rl_drive.vehicle import (
    Box2D,
    box_distance,
    box_distances,
    boxes_overlap,
    centre_from_front_bumper,
    front_bumper_from_centre,
    overlaps_any,
    sumo_angle_from_yaw,
    wrap_angle,
    yaw_from_sumo_angle,
)

L, W = 4.72, 1.85


def _car(x: float, y: float, yaw: float = 0.0) -> Box2D:
    return Box2D(x, y, yaw, L, W)


def _perimeter_points(box: Box2D, n: int = 400) -> np.ndarray:
    c = box.corners()
    nxt = np.roll(c, -1, axis=0)
    t = np.linspace(0.0, 1.0, n, endpoint=False)[:, None, None]
    return (c[None] + t * (nxt - c)[None]).reshape(-1, 2)


def _random_boxes(rng: np.random.Generator, n: int) -> list[Box2D]:
    return [
        Box2D(
            float(rng.uniform(-6, 6)),
            float(rng.uniform(-6, 6)),
            float(rng.uniform(-math.pi, math.pi)),
            float(rng.uniform(0.5, 12.0)),
            float(rng.uniform(0.3, 3.0)),
        )
        for _ in range(n)
    ]


# --- corners --------------------------------------------------------------------------------


def test_corners_axis_aligned_and_rotated() -> None:
    c = Box2D(1.0, 2.0, 0.0, 4.0, 2.0).corners()
    np.testing.assert_allclose(c, [[3, 1], [3, 3], [-1, 3], [-1, 1]])
    c = Box2D(0.0, 0.0, math.pi / 2, 4.0, 2.0).corners()  # heading north
    np.testing.assert_allclose(c, [[1, 2], [-1, 2], [-1, -2], [1, -2]], atol=1e-12)
    # counter-clockwise: positive signed area = length·width
    x, y = c[:, 0], c[:, 1]
    area = 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)
    assert area == pytest.approx(8.0)


# --- overlap --------------------------------------------------------------------------------


def test_rear_end() -> None:
    ego = _car(0.0, 0.0)
    assert boxes_overlap(ego, _car(L - 0.05, 0.0))  # 5 cm into the rear bumper ahead
    assert not boxes_overlap(ego, _car(L + 0.05, 0.0))
    assert box_distance(ego, _car(L + 0.5, 0.0)) == pytest.approx(0.5)
    assert boxes_overlap(ego, _car(L, 0.0))  # touching counts


def test_side_swipe() -> None:
    ego = _car(0.0, 0.0)
    assert boxes_overlap(ego, _car(1.0, W - 0.05))  # neighbour in the left lane, scraping
    assert boxes_overlap(ego, _car(-2.0, -(W - 0.02)))
    assert not boxes_overlap(ego, _car(1.0, W + 0.05))
    assert box_distance(ego, _car(1.0, W + 0.25)) == pytest.approx(0.25)


def test_rotated_corner_penetration() -> None:
    ego = _car(0.0, 0.0)
    half_diag = math.hypot(L, W) / 2.0
    angle_diag = math.atan2(W, L)
    # other box turned so that one corner points straight at ego's front face
    yaw = math.pi - angle_diag  # its front-left... corner points along −x
    other_far = Box2D(L / 2 + half_diag + 0.1, 0.0, yaw, L, W)
    other_in = Box2D(L / 2 + half_diag - 0.1, 0.0, yaw, L, W)
    assert not boxes_overlap(ego, other_far)
    assert boxes_overlap(ego, other_in)
    assert box_distance(ego, other_far) == pytest.approx(0.1, abs=1e-9)


def test_aabb_overlap_but_obb_separated() -> None:
    # two long thin boxes crossed diagonally: axis-aligned bounds overlap, the boxes do not
    a = Box2D(0.0, 0.0, math.pi / 4, 10.0, 0.5)
    b = Box2D(3.0, -3.0, math.pi / 4, 10.0, 0.5)
    ax = a.corners()
    bx = b.corners()
    aabb_overlap = (
        ax[:, 0].min() <= bx[:, 0].max()
        and bx[:, 0].min() <= ax[:, 0].max()
        and ax[:, 1].min() <= bx[:, 1].max()
        and bx[:, 1].min() <= ax[:, 1].max()
    )
    assert aabb_overlap
    assert not boxes_overlap(a, b)
    assert box_distance(a, b) == pytest.approx(3.0 * math.sqrt(2.0) - 0.5)


def test_rotated_cross_overlap() -> None:
    # a car crossing a junction at right angles, its nose in the ego's flank
    ego = _car(0.0, 0.0)
    other = Box2D(0.5, W / 2 + L / 2 - 0.2, -math.pi / 2, L, W)
    assert boxes_overlap(ego, other)
    other_clear = Box2D(0.5, W / 2 + L / 2 + 0.2, -math.pi / 2, L, W)
    assert not boxes_overlap(ego, other_clear)
    assert box_distance(ego, other_clear) == pytest.approx(0.2)


def test_near_miss_at_30_cm_is_not_an_overlap() -> None:
    yaw = 0.7
    ego = _car(5.0, -3.0, yaw)
    # a neighbour alongside, 0.3 m clearance, slightly ahead, same heading
    gap = W + 0.3
    nx, ny = -math.sin(yaw), math.cos(yaw)  # ego's left normal
    fx, fy = math.cos(yaw), math.sin(yaw)
    other = _car(5.0 + gap * nx + 1.2 * fx, -3.0 + gap * ny + 1.2 * fy, yaw)
    assert not boxes_overlap(ego, other)
    assert box_distance(ego, other) == pytest.approx(0.3, abs=1e-9)
    assert box_distance(other, ego) == pytest.approx(0.3, abs=1e-9)
    assert not overlaps_any(ego, [[other.x, other.y]], [yaw], [L], [W])[0]


def test_overlapping_distance_is_zero() -> None:
    ego = _car(0.0, 0.0)
    assert box_distance(ego, _car(0.3, 0.2, 0.4)) == 0.0
    assert box_distance(ego, ego) == 0.0


def test_box_distance_matches_dense_sampling() -> None:
    rng = np.random.default_rng(11)
    checked = 0
    for a, b in zip(_random_boxes(rng, 60), _random_boxes(rng, 60), strict=True):
        if boxes_overlap(a, b):
            continue
        n = 200
        pa, pb = _perimeter_points(a, n), _perimeter_points(b, n)
        d2 = np.min(np.sum((pa[:, None, :] - pb[None, :, :]) ** 2, axis=-1))
        sampled = math.sqrt(float(d2))
        d = box_distance(a, b)
        # sampling can only overestimate, by at most one sample spacing per box
        spacing = max(a.length, b.length, a.width, b.width) / n
        assert d <= sampled + 1e-9
        assert sampled - d <= 2.0 * spacing
        checked += 1
    assert checked > 10


def test_overlap_matches_polygon_sampling() -> None:
    """Independent check of SAT: overlap iff a point of one lies in the other or edges cross."""
    rng = np.random.default_rng(5)
    for a, b in zip(_random_boxes(rng, 200), _random_boxes(rng, 200), strict=True):
        if boxes_overlap(a, b):
            continue
        # separated: no perimeter sample of b lies strictly inside a (and vice versa)
        for box, other in ((a, b), (b, a)):
            pts = _perimeter_points(other, 50) - np.array([box.x, box.y])
            c, s = math.cos(box.yaw), math.sin(box.yaw)
            lon = pts[:, 0] * c + pts[:, 1] * s
            lat = -pts[:, 0] * s + pts[:, 1] * c
            inside = (np.abs(lon) < box.length / 2 - 1e-9) & (np.abs(lat) < box.width / 2 - 1e-9)
            assert not inside.any()


# --- vectorised ---------------------------------------------------------------------------------


def test_vectorised_equals_scalar_on_random_boxes() -> None:
    rng = np.random.default_rng(42)
    egos = _random_boxes(rng, 20)
    others = _random_boxes(rng, 300)
    xy = np.array([[b.x, b.y] for b in others])
    yaws = np.array([b.yaw for b in others])
    lengths = np.array([b.length for b in others])
    widths = np.array([b.width for b in others])
    n_hits = 0
    for ego in egos:
        vec = overlaps_any(ego, xy, yaws, lengths, widths)
        scal = np.array([boxes_overlap(ego, b) for b in others])
        assert vec.dtype == np.bool_ and vec.shape == (300,)
        np.testing.assert_array_equal(vec, scal)
        n_hits += int(scal.sum())
        dvec = box_distances(ego, xy, yaws, lengths, widths)
        dscal = np.array([box_distance(ego, b) for b in others])
        np.testing.assert_allclose(dvec, dscal, atol=1e-9)
    assert 0 < n_hits < 20 * 300  # both outcomes exercised


def test_vectorised_broadcasts_scalars_and_handles_empty() -> None:
    ego = _car(0.0, 0.0)
    xy = np.array([[L + 1.0, 0.0], [2.0, 0.5], [0.0, -W - 0.3]])
    hit = overlaps_any(ego, xy, 0.0, L, W)
    np.testing.assert_array_equal(hit, [False, True, False])
    np.testing.assert_allclose(box_distances(ego, xy, 0.0, L, W), [1.0, 0.0, 0.3])
    assert overlaps_any(ego, np.zeros((0, 2)), [], [], []).shape == (0,)
    assert box_distances(ego, np.zeros((0, 2)), [], [], []).shape == (0,)


# --- SUMO conversions -----------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("yaw", "sumo"),
    [(0.0, 90.0), (math.pi / 2, 0.0), (-math.pi / 2, 180.0), (math.pi, 270.0), (math.pi / 4, 45.0)],
)
def test_sumo_angle_cardinal_directions(yaw: float, sumo: float) -> None:
    assert sumo_angle_from_yaw(yaw) == pytest.approx(sumo)
    assert wrap_angle(yaw_from_sumo_angle(sumo) - yaw) == pytest.approx(0.0, abs=1e-12)


def test_sumo_angle_round_trip_random() -> None:
    rng = np.random.default_rng(0)
    yaws = rng.uniform(-math.pi, math.pi, 500)
    angles = sumo_angle_from_yaw(yaws)
    assert np.all((angles >= 0.0) & (angles < 360.0))
    back = yaw_from_sumo_angle(angles)
    np.testing.assert_allclose(np.mod(back - yaws + math.pi, 2 * math.pi) - math.pi, 0, atol=1e-12)
    # scalar and array versions agree
    for yaw, ang in zip(yaws[:20], angles[:20], strict=True):
        assert sumo_angle_from_yaw(float(yaw)) == pytest.approx(float(ang))
        assert isinstance(yaw_from_sumo_angle(float(ang)), float)
    sumo = rng.uniform(0.0, 360.0, 200)
    np.testing.assert_allclose(np.mod(sumo_angle_from_yaw(yaw_from_sumo_angle(sumo)), 360.0), sumo)


def test_bumper_centre_round_trip() -> None:
    # heading north (yaw π/2): the front bumper is half a length further north
    fx, fy = front_bumper_from_centre(10.0, 20.0, math.pi / 2, 4.0)
    assert (fx, fy) == pytest.approx((10.0, 22.0))
    cx, cy = centre_from_front_bumper(fx, fy, math.pi / 2, 4.0)
    assert (cx, cy) == pytest.approx((10.0, 20.0))
    # a SUMO vehicle at angle 90 (east), front bumper at (100, 5): centre 2.36 m west of it
    yaw = yaw_from_sumo_angle(90.0)
    assert centre_from_front_bumper(100.0, 5.0, yaw, L) == pytest.approx((100.0 - L / 2, 5.0))
    rng = np.random.default_rng(1)
    x, y = rng.uniform(-1e3, 1e3, 100), rng.uniform(-1e3, 1e3, 100)
    yaws = rng.uniform(-math.pi, math.pi, 100)
    lengths = rng.uniform(3.0, 18.0, 100)
    bx, by = front_bumper_from_centre(x, y, yaws, lengths)
    np.testing.assert_allclose(np.hypot(bx - x, by - y), lengths / 2)
    rx, ry = centre_from_front_bumper(bx, by, yaws, lengths)
    np.testing.assert_allclose(rx, x, atol=1e-9)
    np.testing.assert_allclose(ry, y, atol=1e-9)
    # the bumper point is the middle of the box's front edge
    box = Box2D(float(x[0]), float(y[0]), float(yaws[0]), float(lengths[0]), 2.0)
    c = box.corners()
    np.testing.assert_allclose((c[0] + c[1]) / 2, [bx[0], by[0]], atol=1e-9)


def test_wrap_angle() -> None:
    assert wrap_angle(3 * math.pi) == pytest.approx(-math.pi)
    assert wrap_angle(-0.5) == pytest.approx(-0.5)
    assert -math.pi <= wrap_angle(7.0) < math.pi
