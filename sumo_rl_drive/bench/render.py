"""Cost of rendering (``sumo-rl-drive bench render``): per observation, per RGB frame, and of
building the static layers.

The figures are machine-dependent; a bare ``cv2.warpAffine`` of the same 84 x 84 crop is
measured in the same run as the baseline, so the Python overhead on top of OpenCV can be read
as a ratio.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import cv2
import numpy as np

from sumo_rl_drive.bench.common import Column, Row
from sumo_rl_drive.render.renderer import TopDownRenderer, Vehicles
from sumo_rl_drive.render.static_layer import clear_render_cache
from sumo_rl_drive.render.view import DEFAULT_VIEW, ViewConfig

__all__ = ["COLUMNS", "RenderCost", "measure_render_cost"]


@dataclass(frozen=True)
class RenderCost(Row):
    """Measured rendering costs on one map (medians over batches)."""

    DERIVED = ("observations_per_s", "overhead_vs_warp")

    network: str
    vehicles: int  # other vehicles in view per frame
    observation_us: float  # one (1, H, W) grayscale observation with ``vehicles`` boxes [µs]
    observation_empty_us: float  # the same without other vehicles [µs]
    observation_overpass_us: float  # at the overpass, half the vehicles on the other level [µs]
    warp_only_us: float  # baseline: the bare cv2.warpAffine of the same crops [µs]
    frame_us: float  # one RGB frame of ``frame_size`` with ``vehicles`` boxes [µs]
    frame_size: tuple[int, int]  # (height, width) [px]
    layer_build_ms: float  # rasterising both static layers from scratch [ms]
    layer_mb: float  # memory of both static layers [MB]
    observation_lights_us: float = 0.0  # 12 m before a stop line, the lights drawn [µs]
    observation_lights_off_us: float = 0.0  # the same poses, no lights drawn [µs]

    @property
    def observations_per_s(self) -> float:
        """Observations (with ``vehicles`` boxes) per second [1/s]."""
        return 1e6 / self.observation_us

    @property
    def overhead_vs_warp(self) -> float:
        """An observation's time over the bare ``cv2.warpAffine``'s."""
        return self.observation_us / self.warp_only_us


def _median_us(fn: Callable[[int], object], n: int, batches: int = 7) -> float:
    """Median over ``batches`` of the mean time of ``n`` calls ``fn(i)`` [µs]."""
    times = []
    for _ in range(batches):
        t = time.perf_counter()
        for i in range(n):
            fn(i)
        times.append((time.perf_counter() - t) / n)
    return 1e6 * statistics.median(times)


def _poses_along(
    renderer: TopDownRenderer, lane_id: str, count: int
) -> list[tuple[float, float, float, float]]:
    shape = renderer.road_map.lane(lane_id).shape
    idx = np.linspace(0, len(shape) - 2, count).astype(int)
    out = []
    for i in idx:
        d = shape[i + 1] - shape[i]
        out.append(
            (
                float(shape[i, 0]),
                float(shape[i, 1]),
                float(np.arctan2(d[1], d[0])),
                float(shape[i, 2]),
            )
        )
    return out


def _traffic_around(
    pose: tuple[float, float, float, float], n: int, rng: np.random.Generator, z: float
) -> Vehicles:
    x, y, yaw, _ = pose
    fwd = rng.uniform(-8.0, 28.0, n)
    left = rng.uniform(-10.0, 10.0, n)
    c, s = np.cos(yaw), np.sin(yaw)
    return Vehicles.of(
        x=x + c * fwd - s * left,
        y=y + s * fwd + c * left,
        yaw=yaw + rng.normal(0.0, 0.1, n),
        length=rng.uniform(4.0, 5.0, n),
        width=rng.uniform(1.7, 2.0, n),
        z=np.full(n, z),
        kind=(rng.random(n) < 0.2).astype(np.int64),
    )


def _before_stop_lines(road_map: Any, count: int) -> list[tuple[float, float, float, float]]:
    """Ego poses 12 m before the stop lines of up to ``count`` lit lanes, facing them."""
    lanes = sorted({s.lane for s in road_map.signals})[:count]
    out = []
    for lane in lanes:
        end = road_map.lanes[lane].length
        x, y, z = road_map.point_at(lane, max(end - 12.0, 0.0))
        x2, y2, _ = road_map.point_at(lane, max(end - 11.0, 0.5))
        out.append((x, y, float(np.arctan2(y2 - y, x2 - x)), z))
    return out


def measure_render_cost(
    network: str = "highway_eight",
    vehicles: int = 10,
    repeats: int = 500,
    frame_repeats: int = 50,
    frame_size: tuple[int, int] = (480, 480),
    view: ViewConfig = DEFAULT_VIEW,
    seed: int = 0,
) -> RenderCost:
    """Measure observation and frame costs with ``vehicles`` boxes around the ego.

    The ego is placed at 20 poses along one lane (the first of the map's longest road);
    ``repeats`` observations and ``frame_repeats`` frames per batch, 7 batches, median.
    """
    from sumo_rl_drive.road.sumo_map import SumoRoadMap

    road_map = SumoRoadMap.from_network(network)
    clear_render_cache()
    t = time.perf_counter()
    renderer = TopDownRenderer(road_map, view=view)
    for level in ("ground", "raised"):
        renderer.layer(level)
    build_ms = 1e3 * (time.perf_counter() - t)

    normal = [lane for lane in road_map.lanes.values() if not lane.internal]
    lane = max(normal, key=lambda la: la.length)
    poses = _poses_along(renderer, lane.id, 20)
    rng = np.random.default_rng(seed)
    traffic = [_traffic_around(p, vehicles, rng, p[3]) for p in poses]
    k = len(poses)

    obs_us = _median_us(lambda i: renderer.observation(poses[i % k], traffic[i % k]), repeats)
    empty_us = _median_us(lambda i: renderer.observation(poses[i % k]), repeats)

    crops = [
        (renderer.layer(renderer.level_of(p[3])).image, renderer.crop_matrix(p)) for p in poses
    ]
    dst = np.empty((view.height, view.width), np.uint8)
    size = (view.width, view.height)
    warp_us = _median_us(
        lambda i: cv2.warpAffine(crops[i % k][0], crops[i % k][1], size, dst=dst), repeats
    )

    # the overpass case: ego on the lowest raised point's road, half the boxes on the other level
    over_us = obs_us
    if renderer.geometry.has_raised:
        raised = [la for la in normal if la.shape[:, 2].max() >= 1.0]
        top = max(raised, key=lambda la: la.shape[:, 2].max())
        i = int(np.argmax(top.shape[:, 2]))
        d = top.shape[min(i + 1, len(top.shape) - 1)] - top.shape[max(i - 1, 0)]
        p0 = (float(top.shape[i, 0]), float(top.shape[i, 1]), float(np.arctan2(d[1], d[0])), 0.0)
        mixed = _traffic_around(p0, vehicles, rng, 0.0)
        zs = np.where(np.arange(vehicles) % 2 == 0, 0.0, float(top.shape[i, 2]))
        mixed = Vehicles.of(mixed.x, mixed.y, mixed.yaw, mixed.length, mixed.width, zs, mixed.kind)
        over_us = _median_us(lambda i: renderer.observation(p0, mixed), repeats)

    lights_us = lights_off_us = 0.0
    if renderer.stop_lines is not None:  # a map with traffic lights: before its stop lines
        lit = _before_stop_lines(road_map, 20)
        traffic_lit = [_traffic_around(p, vehicles, rng, p[3]) for p in lit]
        states = {t: "r" * 64 for t in set(renderer.stop_lines.tls)}
        n = len(lit)
        lights_us = _median_us(
            lambda i: renderer.observation(lit[i % n], traffic_lit[i % n], signals=states),
            repeats,
        )
        lights_off_us = _median_us(
            lambda i: renderer.observation(lit[i % n], traffic_lit[i % n]), repeats
        )
    frame_us = _median_us(
        lambda i: renderer.frame(poses[i % k], traffic[i % k], size=frame_size), frame_repeats
    )
    return RenderCost(
        network=network,
        vehicles=vehicles,
        observation_us=obs_us,
        observation_empty_us=empty_us,
        observation_overpass_us=over_us,
        warp_only_us=warp_us,
        frame_us=frame_us,
        frame_size=frame_size,
        layer_build_ms=build_ms,
        layer_mb=renderer.memory_bytes() / 1e6,
        observation_lights_us=lights_us,
        observation_lights_off_us=lights_off_us,
    )


COLUMNS = (
    Column("network", "network"),
    Column("observation 84x84 [µs]", "observation_us", ".0f"),
    Column("RGB frame 480x480 [ms]", lambda c: c.frame_us / 1000, ".2f"),
    Column("warpAffine alone [µs]", "warp_only_us", ".0f"),
    Column(
        "at a light, drawn / not [µs]",
        lambda c: (
            f"{c.observation_lights_us:.0f} / {c.observation_lights_off_us:.0f}"
            if c.observation_lights_us
            else "-"
        ),
    ),
)
"""The columns of the table (:class:`RenderCost`)."""


if __name__ == "__main__":
    import json

    for name in ("highway_eight", "long_straights", "rural_junctions", "rural_junctions_lights"):
        print(json.dumps(measure_render_cost(name).as_dict()))
