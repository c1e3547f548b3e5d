"""Stop lines of traffic lights, drawn in their signal's state.

Each link a traffic light controls ends its lane at a stop line; the line is split across the
lane among the lane's controlled links (right turns on the right, then straight, left, U-turn:
:class:`~sumo_rl_drive.road.base.SignalLink`), and each part is a bar :data:`BAR_DEPTH` deep
just before the line, filled with the colour of its link's state: red, yellow or green (a light
that is off is not drawn). In the grayscale observation the three levels differ from each
other and from every other class by at least 25 levels (:mod:`sumo_rl_drive.render.palette`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import cv2
import numpy as np
from numpy.typing import NDArray

from sumo_rl_drive.render.static_layer import SHIFT, to_fixed_point
from sumo_rl_drive.road.base import FloatArray, RoadMap
from sumo_rl_drive.sim.signals import signal_colour

BAR_DEPTH = 2.0  # along the lane, before the stop line [m]
BAR_MARGIN = 0.15  # left free at each side of a bar, between neighbouring links [m]

ColourMap = Mapping[str, int | tuple[int, int, int]]  # "red"/"yellow"/"green" -> colour


class StopLines:
    """The stop-line bars of a road map's traffic lights (world coordinates).

    Attributes:
        tls: per bar, its light's id.
        index: per bar, its link's index in the light's state string (an int array).
        corners: (N, 4, 2) bar corners [m].
        centres: (N, 2) bar centres [m].
    """

    def __init__(self, road: RoadMap) -> None:
        tls: list[str] = []
        index: list[int] = []
        corners: list[FloatArray] = []
        for link in road.signals:
            lane = road.lanes.get(link.lane)
            if lane is None or len(lane.shape) < 2:
                continue
            end = lane.shape[-1, :2]
            prev = lane.shape[-2, :2]
            d = end - prev
            norm = math.hypot(float(d[0]), float(d[1]))
            if norm == 0.0:
                continue
            t = d / norm
            left = np.array([-t[1], t[0]])
            w = lane.width
            part = w / max(link.slots, 1)
            a = -w / 2 + part * link.slot + min(BAR_MARGIN, part / 4)
            b = -w / 2 + part * (link.slot + 1) - min(BAR_MARGIN, part / 4)
            back = end - t * min(BAR_DEPTH, lane.length)
            corners.append(
                np.array([end + a * left, end + b * left, back + b * left, back + a * left])
            )
            tls.append(link.tls)
            index.append(link.index)
        self.tls = tls
        self.index = np.array(index, dtype=np.int64)
        names = sorted(set(tls))
        self._lights = names  # the lights' ids, numbered
        number = {t: n for n, t in enumerate(names)}
        self._light_of = np.array([number[t] for t in tls], dtype=np.int64)
        self.corners: FloatArray = (
            np.array(corners, dtype=np.float64) if corners else np.zeros((0, 4, 2))
        )
        self.centres: FloatArray = self.corners.mean(axis=1) if corners else np.zeros((0, 2))

    def __len__(self) -> int:
        return len(self.tls)

    def draw(
        self,
        img: NDArray[np.uint8],
        matrix: NDArray[np.float64],
        centre: tuple[float, float],
        reach: float,
        states: Mapping[str, str],
        colours: ColourMap,
        line_type: int = cv2.LINE_8,
    ) -> int:
        """Fill the bars within ``reach`` [m] of ``centre`` (x, y [m]) into ``img``, each in
        its link's state (``states``: light id -> state string) mapped through ``matrix``
        (2 x 3, world -> pixels); returns how many were drawn."""
        if not len(self):
            return 0
        near = np.flatnonzero(
            np.hypot(self.centres[:, 0] - centre[0], self.centres[:, 1] - centre[1]) <= reach
        )
        if not len(near):
            return 0
        # every near bar's corners in one product, each light's bars coloured at once, one
        # fill per colour (per-bar transforms, lookups and fills cost ~10, ~2 and ~1.5 µs,
        # and a junction shows a dozen bars)
        polys = to_fixed_point(self.corners[near].reshape(-1, 2), matrix).reshape(-1, 4, 2)
        lights = self._light_of[near]
        codes = np.zeros(len(near), dtype=np.uint8)
        for n in set(lights.tolist()):
            state = states.get(self._lights[n])
            if not state:
                continue
            mine = np.flatnonzero(lights == n)
            links = self.index[near[mine]]
            ok = links < len(state)
            chars = np.frombuffer(state.encode("ascii"), dtype=np.uint8)
            codes[mine[ok]] = _CODE[chars[links[ok]]]
        drawn = 0
        for code, colour in enumerate(_COLOURS, start=1):
            which = np.flatnonzero(codes == code)
            if len(which):  # the bars never overlap
                cv2.fillPoly(img, list(polys[which]), colours[colour], line_type, SHIFT)
                drawn += len(which)
        return drawn


_COLOURS = ("red", "yellow", "green")
_CODE = np.zeros(256, dtype=np.uint8)  # a state character -> 0 off, 1 red, 2 yellow, 3 green
for _c in range(256):
    _name = signal_colour(chr(_c))
    _CODE[_c] = _COLOURS.index(_name) + 1 if _name in _COLOURS else 0
