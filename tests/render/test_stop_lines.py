"""Stop lines of traffic lights in the observation and the frame: each link's bar in its
state's colour, on rural_junctions_lights (pure geometry and OpenCV, no SUMO)."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from sumo_rl_drive.render import TopDownRenderer
from sumo_rl_drive.render.palette import GRAY, RGB
from sumo_rl_drive.render.signals import BAR_DEPTH, StopLines
from sumo_rl_drive.road.sumo_map import SumoRoadMap


@pytest.fixture(scope="module")
def road() -> SumoRoadMap:
    return SumoRoadMap.from_network("rural_junctions_lights")


def _before_a_stop_line(road: SumoRoadMap) -> tuple[tuple[float, float, float, float], str]:
    """An ego pose 12 m before the stop line of a lit lane, facing it; the light's id."""
    link = road.signals[0]
    lane = road.lanes[link.lane]
    x, y, _ = road.point_at(link.lane, lane.length - 12.0)
    x2, y2, _ = road.point_at(link.lane, lane.length - 11.0)
    return (x, y, math.atan2(y2 - y, x2 - x), 0.0), link.tls


def _all(road: SumoRoadMap, char: str) -> dict[str, str]:
    lights = {s.tls for s in road.signals}
    n = {t: 1 + max(s.index for s in road.signals if s.tls == t) for t in lights}
    return {t: char * k for t, k in n.items()}


def test_one_bar_per_lit_link_at_its_lane_end(road: SumoRoadMap) -> None:
    lines = StopLines(road)
    assert len(lines) == len(road.signals) > 0
    for i, link in enumerate(road.signals):
        lane = road.lanes[link.lane]
        end = lane.shape[-1, :2]
        # the bar lies within the lane's width of its end and BAR_DEPTH before it
        d = np.hypot(*(lines.corners[i] - end).T)
        assert d.max() <= math.hypot(lane.width / 2, BAR_DEPTH) + 1e-6


@pytest.mark.parametrize(
    ("char", "level"),
    [("r", GRAY.signal_red), ("u", GRAY.signal_red), ("y", GRAY.signal_yellow),
     ("G", GRAY.signal_green), ("g", GRAY.signal_green)],
)  # fmt: skip
def test_the_observation_shows_each_state_at_its_own_level(
    road: SumoRoadMap, char: str, level: int
) -> None:
    renderer = TopDownRenderer(road)
    pose, _ = _before_a_stop_line(road)
    plain = renderer.observation(pose)
    lit = renderer.observation(pose, signals=_all(road, char))
    changed = lit != plain
    assert changed.sum() >= 4  # the bar is visible: a few pixels at 84 x 84
    assert set(np.unique(lit[changed]).tolist()) == {level}
    assert renderer.observation(pose, signals=_all(road, "O")).tobytes() == plain.tobytes()


def test_levels_differ_from_every_class_by_25() -> None:
    classes = [GRAY.off_road, GRAY.obstacle, GRAY.road, GRAY.vehicle, GRAY.ego, GRAY.marking]
    for level in GRAY.signals().values():
        assert min(abs(level - c) for c in classes) >= 25
    levels = sorted(GRAY.signals().values())
    assert min(b - a for a, b in itertools.pairwise(levels)) >= 25


def test_the_frame_draws_them_in_colour(road: SumoRoadMap) -> None:
    renderer = TopDownRenderer(road)
    pose, _ = _before_a_stop_line(road)
    plain = renderer.frame(pose)
    red = renderer.frame(pose, signals=_all(road, "r"))
    green = renderer.frame(pose, signals=_all(road, "G"))
    colours = {tuple(c) for c in red[(red != plain).any(axis=2)].tolist()}
    assert RGB.signal_red in colours
    assert RGB.signal_green in {tuple(c) for c in green[(green != plain).any(axis=2)].tolist()}


def test_a_map_without_lights_has_none() -> None:
    renderer = TopDownRenderer(SumoRoadMap.from_network("rural_junctions"))
    assert renderer.stop_lines is None
