"""Observations as small objects built from a :class:`DrivingState` (never the env).

Vector features are looked up by name in :data:`FEATURES` (unit and declared bounds each); a
:class:`VectorObservation` concatenates some, clipped to their bounds; a
:class:`PixelObservation` adds the renderer's grayscale top-down image.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
from gymnasium import spaces

from sumo_rl_drive.envs.state import DrivingState

INF = math.inf
WAYPOINT_SPACING = 2.0  # metres per navigation waypoint [m]
MAX_WAYPOINTS = 20


@dataclass(frozen=True)
class Feature:
    """One entry of an observation vector: bounds, unit and how to read it."""

    low: float
    high: float
    unit: str
    read: Callable[[DrivingState], float]


def _waypoints(s: DrivingState) -> float:
    d = s.distance_to_target
    return 0.0 if math.isnan(d) else min(math.ceil(d / WAYPOINT_SPACING), MAX_WAYPOINTS)


FEATURES: dict[str, Feature] = {
    "offset": Feature(-1.68, 1.68, "m", lambda s: s.offset),
    "heading_error": Feature(-1.0, 1.0, "deg/90", lambda s: math.degrees(s.heading_error) / 90),
    "curvature": Feature(-INF, INF, "1/m", lambda s: s.curvature),
    "steer": Feature(-1.0, 1.0, "-", lambda s: s.controls.steer),
    "throttle": Feature(-1.0, 1.0, "-", lambda s: s.controls.throttle),
    "velocity": Feature(0.0, 200.0, "km/h", lambda s: s.speed_kmh),
    "lateral_acceleration": Feature(-50.0, 50.0, "m/s^2", lambda s: s.vehicle.accel_lat),
    "target_velocity": Feature(0.0, 130.0, "km/h", lambda s: s.target_speed),
    "front_distance": Feature(0.0, 100.0, "m", lambda s: s.front_distance),
    "relative_velocity": Feature(-INF, INF, "km/h", lambda s: s.front_speed - s.speed_kmh),
    "instruction": Feature(0.0, 5.0, "code", lambda s: float(s.instruction)),
    "distance_to_target": Feature(0.0, float(MAX_WAYPOINTS), "waypoints", _waypoints),
}

# The thesis's observation vectors (section 3.4), by task family.
VECTORS: dict[str, tuple[str, ...]] = {
    "cruise_control": ("velocity", "throttle", "target_velocity"),
    "adaptive_cruise_control": (
        "velocity", "throttle", "target_velocity", "front_distance", "relative_velocity",
    ),
    "lane_keeping": (
        "offset", "heading_error", "curvature", "steer", "velocity", "lateral_acceleration",
    ),
    "lane_keeping_pixels": ("steer", "velocity", "lateral_acceleration"),
    # LK ⊕ CC and LK ⊕ CCA, the velocity given once
    "combined": (
        "offset", "heading_error", "curvature", "steer", "velocity", "lateral_acceleration",
        "throttle", "target_velocity",
    ),
    "adaptive_combined": (
        "offset", "heading_error", "curvature", "steer", "velocity", "lateral_acceleration",
        "throttle", "target_velocity", "front_distance", "relative_velocity",
    ),
    "combined_pixels": ("throttle", "steer", "velocity", "target_velocity", "lateral_acceleration"),
    "navigation_pixels": (
        "instruction", "distance_to_target", "throttle", "steer", "velocity",
        "lateral_acceleration",
    ),
}  # fmt: skip


class Observation(Protocol):
    """An observation: its space and how to build it from a state."""

    def space(self) -> spaces.Space: ...

    def observe(self, state: DrivingState) -> Any: ...


class VectorObservation:
    """A float32 vector of named features, clipped to their declared bounds."""

    def __init__(self, names: tuple[str, ...]) -> None:
        unknown = [n for n in names if n not in FEATURES]
        if unknown:
            raise ValueError(f"unknown observation features {unknown}; known: {list(FEATURES)}")
        self.names = names
        self._features = [FEATURES[n] for n in names]
        self.low = np.array([f.low for f in self._features], dtype=np.float32)
        self.high = np.array([f.high for f in self._features], dtype=np.float32)
        # (read, low, high) with the float32 bounds as Python floats: clamping in float64 to a
        # float32-exact bound and then rounding gives what rounding and then clipping gives
        self._clamped = [
            (f.read, float(lo), float(hi))
            for f, lo, hi in zip(self._features, self.low, self.high, strict=True)
        ]

    def space(self) -> spaces.Box:
        return spaces.Box(self.low, self.high, dtype=np.float32)

    def observe(self, state: DrivingState) -> np.ndarray:
        # min(max(v, lo), hi) written as comparisons (the same value, NaN kept, for less)
        values = []
        for read, lo, hi in self._clamped:
            v = read(state)
            values.append(lo if v < lo else (hi if v > hi else v))
        return np.array(values, dtype=np.float32)


class ImageSource(Protocol):
    """Draws the grayscale observation image (C, H, W) uint8 of a state's scene."""

    shape: tuple[int, int, int]

    def image(self, state: DrivingState) -> np.ndarray: ...


class PixelObservation:
    """``Dict(image=Box(0, 255, (C, H, W), uint8), vector=Box(...))``."""

    def __init__(self, names: tuple[str, ...], source: ImageSource) -> None:
        self.vector = VectorObservation(names)
        self.source = source

    def space(self) -> spaces.Dict:
        image = spaces.Box(0, 255, shape=self.source.shape, dtype=np.uint8)
        return spaces.Dict({"image": image, "vector": self.vector.space()})

    def observe(self, state: DrivingState) -> dict[str, np.ndarray]:
        return {"image": self.source.image(state), "vector": self.vector.observe(state)}
