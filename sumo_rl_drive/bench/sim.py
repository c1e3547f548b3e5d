"""Benchmarks of the simulation layer (``sumo-rl-drive bench sim``): reset time and traffic
step cost per map, and the cost of the candidate reset mechanisms.

Every figure comes with a baseline measured in the same run (bare ``libsumo.simulationStep``
on the same network without vehicles), so results are read as ratios, not as absolute
timings that depend on the machine.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np

from sumo_rl_drive.bench.common import Column, Row
from sumo_rl_drive.sim import BUNDLED_MAPS, SumoSession, SumoSessionError, TrafficConfig

__all__ = [
    "RESET_OPTION_COLUMNS",
    "SIM_COLUMNS",
    "ResetOptionRow",
    "SimBenchRow",
    "bench_reset_options",
    "bench_sim",
]


@dataclass(frozen=True)
class SimBenchRow(Row):
    """One map's figures."""

    DERIVED = ("traffic_steps_per_s", "traffic_vs_empty")

    network: str
    reset_ms: float  # median time of a reset without traffic [ms]
    reset_traffic_ms: float  # median time of a reset that also inserts the traffic [ms]
    vehicles: int  # background vehicles at the default density
    empty_step_us: float  # baseline: libsumo.simulationStep with no vehicles [µs]
    traffic_step_us: float  # one engine step with traffic, book-keeping included [µs]

    @property
    def traffic_steps_per_s(self) -> float:
        """Engine steps with traffic per second [steps/s]."""
        return 1e6 / self.traffic_step_us

    @property
    def traffic_vs_empty(self) -> float:
        """The traffic step's time over the empty step's."""
        return self.traffic_step_us / self.empty_step_us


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
            e = s.local_engine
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


@dataclass(frozen=True)
class ResetOptionRow(Row):
    """Cost of one way of getting a clean episode state [ms] (median), and what it gives."""

    network: str
    option: str
    median_ms: float
    time_zero: bool  # simulation clock back at 0
    reseeds_sumo: bool  # SUMO's random number generator re-seeded from the episode seed


def bench_reset_options(
    networks: tuple[str, ...] = BUNDLED_MAPS, repeats: int = 20, vehicles: int = 40
) -> list[ResetOptionRow]:
    """Measure the candidate reset mechanisms on each network, each after ``vehicles`` were
    inserted and driven for 50 steps (libsumo in this process; needs a free libsumo slot)."""
    from sumo_rl_drive.sim.session import inprocess_slot_taken

    if inprocess_slot_taken():
        raise SumoSessionError("bench_reset_options needs this process's libsumo: close sessions")
    rows: list[ResetOptionRow] = []
    for name in networks:
        rows += _reset_options_on(name, repeats, vehicles)
    return rows


def _reset_options_on(name: str, repeats: int, vehicles: int) -> list[ResetOptionRow]:
    import os
    import tempfile

    from sumo_rl_drive.sim.engine import sumo_args

    rows = []
    with SumoSession(name, seed=0) as s:
        api = s.local_engine.api
        config = s.local_engine.config
        assert config is not None
        args = sumo_args(config, 1)
        edges = s.local_engine.topology.largest_component()
        rng = np.random.default_rng(0)
        counter = iter(range(10**9))

        def dirty() -> None:
            added = 0
            while added < vehicles:
                a, b = (edges[int(i)] for i in rng.integers(len(edges), size=2))
                route = api.simulation.findRoute(a, b)
                if not route.edges:
                    continue
                k = next(counter)
                api.route.add(f"bench.r{k}", route.edges)
                api.vehicle.add(f"bench.v{k}", f"bench.r{k}", departPos="random_free")
                added += 1
            for _ in range(50):
                api.simulationStep()

        def remove_all() -> None:
            for vid in api.vehicle.getIDList():
                api.vehicle.remove(vid)
            api.simulationStep()

        def restart() -> None:
            api.close()
            api.start(["sumo", *args])

        with tempfile.TemporaryDirectory() as tmp:
            state = os.path.join(tmp, "empty.xml")
            api.load(args)
            api.simulation.saveState(state)
            options: list[tuple[str, Callable[[], object], bool, bool]] = [
                ("load (reload with --seed)", lambda: api.load(args), True, True),
                ("close + start", restart, True, True),
                (
                    "loadState (empty, t=0)",
                    lambda: api.simulation.loadState(state),
                    True,
                    False,
                ),
                ("remove all vehicles", remove_all, False, False),
            ]
            for label, fn, t0, reseeds in options:
                times = []
                for _ in range(repeats):
                    dirty()
                    t = time.perf_counter()
                    fn()
                    times.append(time.perf_counter() - t)
                rows.append(
                    ResetOptionRow(name, label, 1000 * statistics.median(times), t0, reseeds)
                )
            api.load(args)
    return rows


SIM_COLUMNS = (
    Column("network", "network"),
    Column("reset [ms]", "reset_ms", ".2f"),
    Column("reset+traffic [ms]", "reset_traffic_ms", ".2f"),
    Column("vehicles", "vehicles"),
    Column("empty step [µs]", "empty_step_us", ".1f"),
    Column("traffic step [µs]", "traffic_step_us", ".1f"),
    Column("steps/s", "traffic_steps_per_s", ",.0f"),
    Column("× empty", "traffic_vs_empty", ".1f"),
)
"""The columns of the simulation-layer table (:class:`SimBenchRow`)."""

RESET_OPTION_COLUMNS = (
    Column("network", "network", justify="left"),
    Column("option", "option", justify="left"),
    Column("median [ms]", "median_ms", ".2f", justify="left"),
    Column("t = 0", "time_zero", justify="left"),
    Column("re-seeds SUMO", "reseeds_sumo", justify="left"),
)
"""The columns of the reset-mechanism table (:class:`ResetOptionRow`)."""
