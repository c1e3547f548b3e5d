"""Throughput of the registered envs against their true SUMO floor (``sumo-rl-drive bench envs``).

Per task, in one run: random actions in one process, the step time with resets timed apart
(wall clock, and this process's CPU time: the figure to compare on a shared machine), the
throughput a learner sees with the resets included, and the floor: what SUMO itself must
cost for the same scene -- ``moveToXY`` of one vehicle and ``simulationStep`` on the same map
with as many vehicles as the env had in SUMO (its mean over the timed steps), measured right
after the env.

:func:`bench_against_peer` times the tasks in interleaved rounds, with highway-env
(:mod:`sumo_rl_drive.bench.peers`) first in every round where it is installed and wanted.
"""

from __future__ import annotations

import math
import statistics
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from sumo_rl_drive.bench.common import (
    WARMUP_STEPS,
    Column,
    Row,
    interleaved,
    median,
    median_row,
    ratios,
    warm_up,
)
from sumo_rl_drive.bench.peers import PeerBenchRow, bench_highway_env
from sumo_rl_drive.sim import SumoSession, TrafficConfig

__all__ = [
    "ENV_COLUMNS",
    "PEER",
    "SIM_SECONDS_COLUMNS",
    "WARMUP_STEPS",
    "EnvBenchRow",
    "PeerComparison",
    "SimSecondsRow",
    "bench_against_peer",
    "bench_env",
    "libsumo_floor",
]

VECTOR_MARGIN_US = 40.0
"""Target of a vector task: a step costs at most its floor plus this [µs]."""
PIXEL_FACTOR, PIXEL_MARGIN_US = 1.25, 60.0
"""Target of a pixel task: a step costs at most ``PIXEL_FACTOR`` × floor + this [µs]."""
STEP_SECONDS = 0.1
"""Simulated time of one of our env steps [s]."""


@dataclass(frozen=True)
class EnvBenchRow(Row):
    """Throughput of one registered env with random actions (one process)."""

    DERIVED = (
        "steps_per_s",
        "steps_per_s_with_resets",
        "cpu_steps_per_s_with_resets",
        "vs_floor",
        "target_step_us",
        "over_floor_us",
    )

    task: str
    steps: int
    step_us: float  # mean time of env.step (resets excluded) [µs]
    resets: int
    reset_ms: float  # median time of env.reset [ms]
    floor_step_us: float  # moveToXY + simulationStep, same map and vehicle count [µs]
    with_resets_us: float = math.nan  # (all steps + all resets) / steps [µs]
    vehicles: float = 0.0  # mean number of vehicles in SUMO during the timed steps
    pixels: bool = False  # a pixel observation (its target allows for rendering)
    cpu_with_resets_us: float = math.nan  # this process's CPU time per step, resets included
    floor_cpu_us: float = math.nan  # the floor in this process's CPU time [µs]
    floor_vehicles: float = math.nan  # mean vehicles in SUMO during the floor's steps
    cpu_step_us: float = math.nan  # this process's CPU time per env.step, resets apart [µs]

    @property
    def steps_per_s(self) -> float:
        """Steps per second, resets timed apart."""
        return 1e6 / self.step_us

    @property
    def steps_per_s_with_resets(self) -> float:
        """Steps per second a learner sees: resets included."""
        return 1e6 / self.with_resets_us

    @property
    def cpu_steps_per_s_with_resets(self) -> float:
        """Steps per second of this process's CPU time, resets included: what the env costs
        when the machine is shared (wall-clock figures then swing with the other jobs)."""
        return 1e6 / self.cpu_with_resets_us

    @property
    def target_step_us(self) -> float:
        """The step time the env should reach: floor + 40 µs (vector), 1.25 × floor + 60 µs
        (pixels) [µs]."""
        if self.pixels:
            return PIXEL_FACTOR * self.floor_step_us + PIXEL_MARGIN_US
        return self.floor_step_us + VECTOR_MARGIN_US

    @property
    def vs_floor(self) -> float:
        """The step time over the floor's."""
        return self.step_us / self.floor_step_us

    @property
    def over_floor_us(self) -> float:
        """The step time above the floor's [µs]."""
        return self.step_us - self.floor_step_us


def libsumo_floor(
    network: str, steps: int, lane: str, vehicles: int = 1, traffic: TrafficConfig | None = None
) -> tuple[float, float, float]:
    """µs per step of the least any env on SUMO must do for the scene: move one vehicle
    (``moveToXY``, keepRoute 2) and ``simulationStep``, with ``vehicles`` vehicles in SUMO
    (the moved one included; the others SUMO-driven background traffic with the settings
    of ``traffic``, kept at their number between timed blocks of 10 steps); returns the
    wall-clock and CPU time of this process per step [µs] and the mean vehicle count."""
    base = traffic or TrafficConfig()
    others = base.model_copy(update={"count": max(int(vehicles) - 1, 0)})
    with SumoSession(network, seed=0) as s:
        e = s.local_engine
        e.configure_traffic(others)
        s.reset(0)
        e.add_ego("floor", lane, 10.0)
        e.populate_traffic()
        e.step()
        api = e.api
        x, y = api.vehicle.getPosition("floor")
        angle = api.vehicle.getAngle("floor")
        dx = 0.1 * math.sin(math.radians(angle))  # to and fro by 0.1 m: never "waiting"
        dy = 0.1 * math.cos(math.radians(angle))
        move, step = api.vehicle.moveToXY, api.simulationStep
        while round(api.simulation.getTime() * 10) % 10:  # whole seconds: traffic upkeep
            step()
        wall = cpu = 0.0
        counts = []
        for i in range(0, steps, 10):
            t, c = time.perf_counter(), time.process_time()
            for j in range(i, min(i + 10, steps)):
                k = j % 2
                move("floor", "", -1, x + k * dx, y + k * dy, angle, 2, 5.0)
                step()
            wall += time.perf_counter() - t
            cpu += time.process_time() - c
            # untimed: the traffic keeps its number (routes extended, arrivals replaced)
            e.traffic.after_step(tuple(api.simulation.getArrivedIDList()))
            counts.append(api.vehicle.getIDCount())
        return 1e6 * wall / steps, 1e6 * cpu / steps, statistics.fmean(counts)


def _sumo_vehicles(env: Any) -> int:
    """Vehicles in the env's SUMO now (its session runs in this process in the bench)."""
    return int(env.session.local_engine.api.vehicle.getIDCount())


def _count_cost(env: Any, n: int = 200) -> float:
    """CPU time of one :func:`_sumo_vehicles` call [s] (taken out of the CPU figure)."""
    c = time.process_time()
    for _ in range(n):
        _sumo_vehicles(env)
    return (time.process_time() - c) / n


def bench_env(task: str, steps: int = 3000, seed: int = 0) -> EnvBenchRow:
    """Time ``steps`` env steps with random actions (after :data:`WARMUP_STEPS` untimed
    ones), resets timed apart, then the floor of the same scene."""
    import gymnasium as gym

    from sumo_rl_drive.envs import env_id

    env: Any = gym.make(env_id(task)).unwrapped
    try:
        env.action_space.seed(seed)
        warm_up(env, seed + 1)
        reset_times = []
        t = time.perf_counter()
        env.reset(seed=seed)
        reset_times.append(time.perf_counter() - t)
        step_time, counted, reset_cpu = 0.0, [], 0.0
        actions = [env.action_space.sample() for _ in range(steps)]  # drawn outside the timing
        cpu = time.process_time()
        for i, action in enumerate(actions):
            t = time.perf_counter()
            _, _, term, trunc, _ = env.step(action)
            step_time += time.perf_counter() - t
            if i % 10 == 0:
                counted.append(_sumo_vehicles(env))
            if term or trunc:
                c = time.process_time()
                t = time.perf_counter()
                env.reset()
                reset_times.append(time.perf_counter() - t)
                reset_cpu += time.process_time() - c
        cpu = time.process_time() - cpu - len(counted) * _count_cost(env)
        network, traffic = env.config.network, env.config.traffic
        lane, pixels = env.spawns[0][0], bool(env.config.pixels)
    finally:
        env.close()
    vehicles = statistics.fmean(counted)
    floor, floor_cpu, floor_vehicles = libsumo_floor(
        network, steps, lane, max(1, round(vehicles)), traffic
    )
    return EnvBenchRow(
        task,
        steps,
        1e6 * step_time / steps,
        len(reset_times),
        1000 * statistics.median(reset_times),
        floor,
        with_resets_us=1e6 * (step_time + sum(reset_times[1:])) / steps,
        vehicles=vehicles,
        pixels=pixels,
        cpu_with_resets_us=1e6 * cpu / steps,
        floor_cpu_us=floor_cpu,
        floor_vehicles=floor_vehicles,
        cpu_step_us=1e6 * (cpu - reset_cpu) / steps,
    )


PEER = "peer"
"""The peer's key in :func:`bench_against_peer`'s plan (task ids contain a version suffix)."""


@dataclass(frozen=True)
class SimSecondsRow(Row):
    """One line of the comparison with the peer: an env's (or the peer's) simulated seconds
    per wall-clock second, and its ratio to the peer's, round by round and the median."""

    name: str
    steps_per_s: float  # of the median round [steps/s]
    step_seconds: float  # simulated time per step [s]
    sim_seconds_per_s: float  # simulated seconds per wall-clock second
    rounds_steps_per_s: tuple[float, ...]  # every round's [steps/s]
    ratio_median: float  # sim seconds per second over the peer's, median of the rounds
    ratio_rounds: tuple[float, ...]  # the same, round by round
    peer: bool = False  # the peer's own line (its ratio 1)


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
        return ratios(
            [STEP_SECONDS * ours for ours in self.env_rounds[task]],
            [peer * step_s for peer in self.peer_rounds],
        )

    def median_ratio(self, task: str) -> float:
        """The median over the rounds of :meth:`ratios` (NaN without the peer)."""
        return median(self.ratios(task))

    def env_dicts(self) -> list[dict[str, Any]]:
        """The env rows as dicts, each with its rounds' steps/s (``rounds_steps_per_s``)."""
        return [{**r.as_dict(), "rounds_steps_per_s": self.env_rounds[r.task]} for r in self.envs]

    def sim_seconds_rows(self) -> list[SimSecondsRow]:
        """The peer's line, then every env's (none without the peer)."""
        peer = self.peer
        if peer is None:
            return []
        rounds = tuple(self.peer_rounds)
        lines = [
            SimSecondsRow(
                peer.name, peer.steps_per_s, peer.step_seconds, peer.sim_seconds_per_s, rounds,
                1.0, tuple(1.0 for _ in rounds), peer=True,
            )
        ]  # fmt: skip
        for r in self.envs:
            lines.append(
                SimSecondsRow(
                    r.task, r.steps_per_s, STEP_SECONDS, r.steps_per_s * STEP_SECONDS,
                    tuple(self.env_rounds[r.task]), self.median_ratio(r.task),
                    tuple(self.ratios(r.task)),
                )
            )  # fmt: skip
        return lines


def bench_against_peer(
    tasks: Sequence[str], steps: int = 3000, rounds: int = 3, peer: bool = True
) -> PeerComparison:
    """Time every task (and highway-env's ``highway-fast-v0`` when ``peer`` and installed)
    ``rounds`` times, interleaved; round ``r`` uses seed ``r``."""

    def measure(key: str, r: int) -> EnvBenchRow | PeerBenchRow | None:
        return bench_highway_env(seed=r) if key == PEER else bench_env(key, steps=steps, seed=r)

    samples = interleaved([*([PEER] if peer else []), *tasks], rounds, measure)
    per_task = {t: [x for x in samples[t] if isinstance(x, EnvBenchRow)] for t in tasks}
    peers = [x for x in samples.get(PEER, []) if isinstance(x, PeerBenchRow)]
    return PeerComparison(
        envs=[median_row(per_task[t], key=lambda row: row.step_us) for t in tasks],
        peer=median_row(peers, key=lambda row: row.steps_per_s) if peers else None,
        env_rounds={t: [row.steps_per_s for row in per_task[t]] for t in tasks},
        peer_rounds=[row.steps_per_s for row in peers],
    )


ENV_COLUMNS = (
    Column("task", "task"),
    Column("steps/s", "steps_per_s", ",.0f"),
    Column("with resets", "steps_per_s_with_resets", ",.0f"),
    Column("with resets (CPU)", "cpu_steps_per_s_with_resets", ",.0f"),
    Column("step [µs]", "step_us", ".0f"),
    Column("step CPU [µs]", "cpu_step_us", ".0f"),
    Column("reset [ms]", "reset_ms", ".2f"),
    Column("vehicles", "vehicles", ".1f"),
    Column("floor [µs]", "floor_step_us", ".0f"),
    Column("floor CPU [µs]", "floor_cpu_us", ".0f"),
    Column("target [µs]", "target_step_us", ".0f"),
    Column("× floor", "vs_floor", ".1f"),
)
"""The columns of the env table (:class:`EnvBenchRow`)."""


def _joined(values: Sequence[float]) -> str:
    return " ".join(f"{v:.1f}" for v in values)


SIM_SECONDS_COLUMNS = (
    Column("env", "name"),
    Column("steps/s", lambda r: format(r.steps_per_s, ".1f" if r.peer else ",.0f")),
    Column("s per step", "step_seconds", "g"),
    Column("sim s / s", lambda r: format(r.sim_seconds_per_s, ".1f" if r.peer else ".0f")),
    Column("ours ÷ peer", "ratio_median", ".1f"),
    Column("per round", lambda r: _joined(r.rounds_steps_per_s if r.peer else r.ratio_rounds)),
)
"""The columns of the comparison with the peer (:class:`SimSecondsRow`)."""
