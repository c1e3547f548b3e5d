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
from typing import TypeVar

import numpy as np

from sumo_rl_drive.bench.envs import EnvBenchRow, bench_env, warm_up
from sumo_rl_drive.errors import ConfigError
from sumo_rl_drive.sim import BUNDLED_MAPS, SumoSession, SumoSessionError, TrafficConfig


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
class ResetOptionRow:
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


@dataclass(frozen=True)
class PeerBenchRow:
    """A peer simulator measured in the same run (random actions)."""

    name: str
    steps_per_s: float
    step_seconds: float  # simulated time per step [s]

    @property
    def sim_seconds_per_s(self) -> float:
        """Simulated seconds per wall-clock second."""
        return self.steps_per_s * self.step_seconds


def bench_highway_env(steps: int = 200, seed: int = 0) -> PeerBenchRow | None:
    """highway-env's ``highway-fast-v0`` with its 84x84x4 grayscale observation, or None when
    highway-env (the ``peers`` extra) is not installed."""
    import importlib.util
    import os

    if importlib.util.find_spec("highway_env") is None:
        return None
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    import gymnasium as gym
    import highway_env  # noqa: F401  (registers its envs)

    config = {
        "observation": {
            "type": "GrayscaleObservation",
            "observation_shape": (84, 84),
            "stack_size": 4,
            "weights": [0.2989, 0.5870, 0.1140],
            "scaling": 1.75,
        },
    }
    env = gym.make("highway-fast-v0", config=config)
    try:
        env.action_space.seed(seed)
        warm_up(env, seed + 1)
        env.reset(seed=seed)
        step_time, done = 0.0, 0
        while done < steps:
            action = env.action_space.sample()
            t = time.perf_counter()
            _, _, term, trunc, _ = env.step(action)
            step_time += time.perf_counter() - t
            done += 1
            if term or trunc:
                env.reset()
        cfg = env.unwrapped.config  # type: ignore[attr-defined]
        seconds = 1.0 / float(cfg["policy_frequency"])
    finally:
        env.close()
    return PeerBenchRow(
        "highway-env highway-fast-v0 (84x84x4 grayscale)", steps / step_time, seconds
    )


@dataclass(frozen=True)
class PeerComparison:
    """Our envs against the peer, measured in interleaved rounds (peer, then every env, per
    round), so that a slow spell of the machine hits both sides alike.

    Attributes:
        envs: per task, the round with the median step time.
        peer: the peer's round with the median throughput, or None when it is not installed.
        env_rounds: per task, steps/s of every round.
        peer_rounds: the peer's steps/s of every round.
    """

    envs: list[EnvBenchRow]
    peer: PeerBenchRow | None
    env_rounds: dict[str, list[float]]
    peer_rounds: list[float]

    def ratios(self, task: str) -> list[float]:
        """Simulated seconds per second of ``task`` over the peer's, round by round."""
        if self.peer is None:
            return []
        step_s = self.peer.step_seconds
        return [
            0.1 * ours / (peer * step_s)
            for ours, peer in zip(self.env_rounds[task], self.peer_rounds, strict=True)
        ]

    def median_ratio(self, task: str) -> float:
        """The median over the rounds of :meth:`ratios` (NaN without the peer)."""
        r = self.ratios(task)
        return statistics.median(r) if r else float("nan")


def bench_against_peer(
    tasks: list[str], steps: int = 3000, rounds: int = 3, peer: bool = True
) -> PeerComparison:
    """Time every task (and highway-env's ``highway-fast-v0`` when ``peer`` and installed)
    ``rounds`` times, interleaved; round ``r`` uses seed ``r``."""
    if rounds < 1:
        raise ConfigError(f"rounds must be >= 1, got {rounds}")
    per_task: dict[str, list[EnvBenchRow]] = {t: [] for t in tasks}
    peers: list[PeerBenchRow] = []
    for r in range(rounds):
        if peer:
            got = bench_highway_env(seed=r)
            if got is not None:
                peers.append(got)
        for t in tasks:
            per_task[t].append(bench_env(t, steps=steps, seed=r))
    envs = [_median_row(per_task[t], key=lambda row: row.step_us) for t in tasks]
    return PeerComparison(
        envs=envs,
        peer=_median_row(peers, key=lambda row: row.steps_per_s) if peers else None,
        env_rounds={t: [row.steps_per_s for row in per_task[t]] for t in tasks},
        peer_rounds=[row.steps_per_s for row in peers],
    )


_Row = TypeVar("_Row")


def _median_row(rows: list[_Row], key: Callable[[_Row], float]) -> _Row:
    """The row whose ``key`` is the median (the lower middle one for an even count)."""
    ordered = sorted(rows, key=key)
    return ordered[(len(ordered) - 1) // 2]
