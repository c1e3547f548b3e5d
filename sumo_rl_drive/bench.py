"""Benchmarks of the simulation layer: reset time and traffic step cost per map.

Every figure comes with a baseline measured in the same run (bare ``libsumo.simulationStep``
on the same network without vehicles), so results are read as ratios, not as absolute
timings that depend on the machine.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable, Iterator
from dataclasses import asdict, dataclass

from sumo_rl_drive.sim import BUNDLED_MAPS, SumoSession, TrafficConfig


@dataclass(frozen=True)
class SimBenchRow:
    """One map's figures."""

    network: str
    reset_ms: float  # median time of a reset without traffic [ms]
    reset_traffic_ms: float  # median time of a reset that also inserts the traffic [ms]
    vehicles: int  # background vehicles at the default density
    empty_step_us: float  # baseline: libsumo.simulationStep with no vehicles [µs]
    traffic_step_us: float  # one engine step with traffic, book-keeping included [µs]

    @property
    def traffic_steps_per_s(self) -> float:
        return 1e6 / self.traffic_step_us

    def as_dict(self) -> dict[str, float | int | str]:
        d = asdict(self)
        d["traffic_steps_per_s"] = self.traffic_steps_per_s
        d["traffic_vs_empty"] = self.traffic_step_us / self.empty_step_us
        return d


def _median_ms(fn: Callable[[], object], n: int) -> float:
    times = []
    for _ in range(n):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return 1000.0 * statistics.median(times)


def bench_sim(
    networks: tuple[str, ...] = BUNDLED_MAPS,
    resets: int = 30,
    steps: int = 3000,
    traffic: TrafficConfig | None = None,
) -> list[SimBenchRow]:
    """Measure reset time and step cost on each network (one process, sequentially)."""
    traffic = traffic or TrafficConfig()
    rows = []
    for name in networks:
        with SumoSession(name, seed=0) as s:
            e = s.engine
            e.configure_traffic(TrafficConfig(density=0.0))
            seeds = iter(range(10**6))

            def reset(s: SumoSession = s, seeds: Iterator[int] = seeds) -> None:
                s.reset(next(seeds))

            reset_ms = _median_ms(reset, resets)
            t = time.perf_counter()
            for _ in range(steps):
                s.call("", "simulationStep")
            empty_us = 1e6 * (time.perf_counter() - t) / steps
            e.configure_traffic(traffic)
            reset_traffic_ms = _median_ms(reset, resets)
            e.run(200)  # let the traffic settle
            t = time.perf_counter()
            e.run(steps)
            step_us = 1e6 * (time.perf_counter() - t) / steps
            rows.append(
                SimBenchRow(name, reset_ms, reset_traffic_ms, e.traffic.count(), empty_us, step_us)
            )
    return rows
