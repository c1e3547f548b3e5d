"""Throughput of the registered envs against their true SUMO floor (``sumo-rl-drive bench``).

Per task, in one run: random actions in one process, the step time with resets timed apart
(wall clock, and this process's CPU time: the figure to compare on a shared machine), the
throughput a learner sees with the resets included, and the floor: what SUMO itself must
cost for the same scene -- ``moveToXY`` of one vehicle and ``simulationStep`` on the same map
with as many vehicles as the env had in SUMO (its mean over the timed steps), measured right
after the env.
"""

from __future__ import annotations

import math
import statistics
import time
from dataclasses import asdict, dataclass
from typing import Any

from sumo_rl_drive.sim import SumoSession, TrafficConfig

WARMUP_STEPS = 50
"""Untimed steps before every throughput measurement (ours and the peers'): first-call costs
such as loading the compiled dynamics from numba's cache or rasterising a map stay out."""

VECTOR_MARGIN_US = 40.0
"""Target of a vector task: a step costs at most its floor plus this [µs]."""
PIXEL_FACTOR, PIXEL_MARGIN_US = 1.25, 60.0
"""Target of a pixel task: a step costs at most ``PIXEL_FACTOR`` × floor + this [µs]."""


@dataclass(frozen=True)
class EnvBenchRow:
    """Throughput of one registered env with random actions (one process)."""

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

    def as_dict(self) -> dict[str, float | int | str | bool]:
        d = asdict(self)
        d["steps_per_s"] = self.steps_per_s
        d["steps_per_s_with_resets"] = self.steps_per_s_with_resets
        d["cpu_steps_per_s_with_resets"] = self.cpu_steps_per_s_with_resets
        d["vs_floor"] = self.step_us / self.floor_step_us
        d["target_step_us"] = self.target_step_us
        d["over_floor_us"] = self.step_us - self.floor_step_us
        return d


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


def warm_up(env: Any, seed: int) -> None:
    """:data:`WARMUP_STEPS` untimed random steps (resetting as episodes end)."""
    env.reset(seed=seed)
    for _ in range(WARMUP_STEPS):
        _, _, term, trunc, _ = env.step(env.action_space.sample())
        if term or trunc:
            env.reset()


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
