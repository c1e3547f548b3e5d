"""The benchmarks of ``sumo-rl-drive bench``: how a benchmark's options are written
(:data:`Option`), the registry :data:`BENCHMARKS` (:class:`Benchmark`: help line, options, check,
run), and each benchmark's check of its settings and its run (tables printed, rows added to the
:class:`~sumo_rl_drive.bench.common.Report`). :mod:`sumo_rl_drive.cli.bench` resolves a command
line to one of them and adds the parsers; it re-exports these names."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Any

from sumo_rl_drive.bench.common import Report, check_rounds, table
from sumo_rl_drive.bench.soak import DEFAULT_TASK as SOAK_TASK
from sumo_rl_drive.cli.common import check_tasks, console, validated
from sumo_rl_drive.envs import ENVS
from sumo_rl_drive.errors import ConfigError
from sumo_rl_drive.multiagent import MULTIAGENT_ENVS
from sumo_rl_drive.multiagent import SINGLE_AGENT_TASK as PAIRS
from sumo_rl_drive.sim import BUNDLED_MAPS

Settings = dict[str, Any]
"""A benchmark's arguments by name, checked (what its JSON file records as ``settings``)."""
Option = tuple[tuple[str, ...], dict[str, Any]]
"""An option as ``add_argument`` takes it: the flags and the keywords."""
Run = Callable[[Settings, Report], int]


def _o(*flags: str, **kwargs: Any) -> Option:
    return flags, kwargs


def _tasks(default: Iterable[str] | None, what: str) -> Option:
    listed = None if default is None else list(default)
    return _o("--tasks", nargs="*", default=listed, metavar="TASK", help=what)


def _steps(default: int, what: str) -> Option:
    return _o("--steps", type=int, default=default, help=f"{what} (default {default:,})")


def _maps(default: Sequence[str]) -> Option:
    return _o("--maps", nargs="*", default=list(default), metavar="MAP")


ROUNDS = _o("--rounds", type=int, default=3, help="interleaved rounds; the median is shown")
DENSITY = _o("--density", type=float, default=2.0, help="traffic [veh/km/lane]")
NO_PEERS = _o("--no-peers", dest="peers", action="store_false", help="skip highway-env")
RESET_OPTIONS = _o("--reset-options", action="store_true", help="also time the reset mechanisms")
ISOLATION = ("auto", "process", "inprocess")
POLICIES = ("random", "baseline")
AGENTS = [1, 2, 4, 8, 16]
JSON = _o("--json", metavar="PATH", help="also write the results to this JSON file")


@dataclass(frozen=True)
class Benchmark:
    """A subcommand: its help line, its options, how it checks their values, what it runs."""

    help: str
    options: tuple[Option, ...]
    check: Callable[[Settings], Settings]
    run: Run


BENCHMARKS: dict[str, Benchmark] = {}
"""The subcommands of ``sumo-rl-drive bench``, in the order ``bench --help`` lists them."""


def _as_is(s: Settings) -> Settings:
    return s


def _benchmark(
    name: str, help: str, options: tuple[Option, ...], check: Callable[[Settings], Settings]
) -> Callable[[Run], Run]:
    def register(run: Run) -> Run:
        BENCHMARKS[name] = Benchmark(help, options, check, run)
        return run

    return register


# -- each benchmark: how it checks its settings, and its run (tables printed, rows added) --


def _sim_check(s: Settings, what: str = "bench sim --density") -> Settings:
    from sumo_rl_drive.sim import TrafficConfig

    validated(TrafficConfig, what, density=s["density"])
    return s


def _runs_check(s: Settings) -> Settings:
    check_tasks(s["tasks"])
    check_rounds(s["rounds"])
    return s


def _vec_check(s: Settings) -> Settings:
    from sumo_rl_drive.bench.vec import DEFAULT_TASKS

    return _runs_check({**s, "tasks": list(s["tasks"] or DEFAULT_TASKS)})


def _isolation_check(s: Settings) -> Settings:
    if s["train_steps"] < 0:
        raise ConfigError(f"bench isolation --train-steps: at least 0, got {s['train_steps']}")
    return _runs_check(s)


def _soak_check(s: Settings) -> Settings:
    check_tasks([s["task"]])
    return s


def _multiagent_check(s: Settings) -> Settings:
    s = {**s, "tasks": [t.split("/")[-1] for t in s["tasks"]], "agents": list(s["agents"])}
    unknown = [t for t in s["tasks"] if t not in PAIRS]
    if unknown:
        known = ", ".join(PAIRS)
        raise ConfigError(f"unknown multi-agent task(s) {', '.join(unknown)}; known: {known}")
    if any(n < 1 or n > 16 for n in s["agents"]):
        raise ConfigError(f"bench --agents: numbers of cars from 1 to 16, got {s['agents']}")
    check_rounds(s["rounds"])
    return s


def _check_algos(algos: list[str]) -> None:
    from sumo_rl_drive.algos import ALGORITHMS

    unknown = [name for name in algos if name not in ALGORITHMS]
    if unknown:
        known = ", ".join(ALGORITHMS)
        raise ConfigError(f"unknown algorithm(s) {', '.join(unknown)}; known: {known}")


def _training_check(s: Settings) -> Settings:
    import gymnasium as gym

    from sumo_rl_drive.algos import ALGORITHMS

    s = {**s, "algos": list(s["algos"] or ALGORITHMS)}
    _check_algos(s["algos"])
    try:
        gym.spec(s["env"])
    except gym.error.Error as exc:
        raise ConfigError(f"bench training --env: {exc}") from None
    if s["steps"] < 1:
        raise ConfigError(f"bench training --steps: at least 1, got {s['steps']}")
    return s


@_benchmark(
    "sim", "reset time and traffic step cost per map, against an empty step",
    (_maps(BUNDLED_MAPS), _o("--resets", type=int, default=30, help="timed resets per map"),
     _steps(3000, "timed simulation steps per map"), DENSITY, RESET_OPTIONS),
    _sim_check,
)  # fmt: skip
def _sim(s: Settings, report: Report) -> int:
    from sumo_rl_drive.bench import sim
    from sumo_rl_drive.sim import TrafficConfig

    if s["reset_options"]:
        opts = sim.bench_reset_options(tuple(s["maps"]))
        title = "reset mechanisms (median, after 40 vehicles drove 50 steps)"
        console.print(table(title, sim.RESET_OPTION_COLUMNS, opts))
        report.add("reset_options", opts)
    traffic = TrafficConfig(density=s["density"])
    rows = sim.bench_sim(tuple(s["maps"]), resets=s["resets"], steps=s["steps"], traffic=traffic)
    console.print(table("simulation layer (one process)", sim.SIM_COLUMNS, rows))
    report.add("sim", rows)
    return 0


@_benchmark(
    "envs", "every task's throughput against its SUMO floor, and highway-env's",
    (_tasks(ENVS, "registered tasks"), _steps(3000, "timed env steps per task and round"),
     ROUNDS, NO_PEERS),
    _runs_check,
)  # fmt: skip
def _envs(s: Settings, report: Report) -> int:
    from sumo_rl_drive.bench import envs

    c = envs.bench_against_peer(s["tasks"], steps=s["steps"], rounds=s["rounds"], peer=s["peers"])
    title = (
        f"environments, random actions (one process; median of {s['rounds']} rounds; "
        "floor: moveToXY + simulationStep with as many vehicles in SUMO, same run)"
    )
    console.print(table(title, envs.ENV_COLUMNS, c.envs))
    report.add("envs", c.env_dicts())
    if s["peers"] and c.peer is None:
        console.print("highway-env not installed (pip extra 'peers'): no peer comparison")
    elif c.peer is not None:
        title = "simulated seconds per wall-clock second (rounds interleaved with the peer)"
        console.print(table(title, envs.SIM_SECONDS_COLUMNS, c.sim_seconds_rows()))
        report.add("peers", c.sim_seconds_rows())
    return 0


@_benchmark(
    "vec", "vectorised envs (SubprocVecEnv, make_vec_env) against one env here",
    (_tasks(None, "(default: LaneKeeping-v0 and its pixel variant)"),
     _steps(3000, "env-steps per configuration and round"), ROUNDS),
    _vec_check,
)  # fmt: skip
def _vec(s: Settings, report: Report) -> int:
    from sumo_rl_drive.bench import vec

    rows = vec.bench_vec(s["tasks"], env_steps=s["steps"], rounds=s["rounds"])
    title = (f"vectorised envs against one env in this process (random actions, resets "
             f"included, median of {s['rounds']} interleaved rounds)")  # fmt: skip
    console.print(table(title, vec.COLUMNS, rows))
    report.add("vec", rows)
    return 0


@_benchmark(
    "isolation", "the tasks with SUMO in this process, in a worker, as a WorkerEnv",
    (_tasks(ENVS, "registered tasks"), _steps(3000, "timed env steps per task, mode and round"),
     ROUNDS, _o("--train-steps", type=int, default=0, help="also time N steps of SAC and DQN")),
    _isolation_check,
)  # fmt: skip
def _isolation(s: Settings, report: Report) -> int:
    from sumo_rl_drive.bench import isolation
    from sumo_rl_drive.bench.training import bench_training

    rows = isolation.bench_isolation(s["tasks"], steps=s["steps"], rounds=s["rounds"])
    title = ("SUMO in a worker process, and the whole env in one (WorkerEnv), against in this "
             f"process (random actions, median of {s['rounds']} interleaved rounds) "
             "[µs per step]")  # fmt: skip
    console.print(table(title, isolation.COLUMNS, rows))
    report.add("isolation", rows)
    for algo in ("sac", "dqn") if s["train_steps"] else ():
        tr = bench_training(algo=algo, steps=s["train_steps"], rounds=s["rounds"])
        console.print(
            f"{algo} on {tr.task}, {tr.steps} steps: {tr.inprocess_s:.1f} s in this "
            f"process, {tr.process_s:.1f} s with a worker (× {tr.ratio:.2f})"
        )
        report.add("isolation_training", [tr])
    return 0


@_benchmark(
    "soak", "a long run of one task with resets, reporting memory growth",
    (_o("--task", default=SOAK_TASK), _steps(1_000_000, "env steps in all"),
     _o("--isolation", choices=ISOLATION, default="auto", help="the env's sim_isolation")),
    _soak_check,
)  # fmt: skip
def _soak(s: Settings, report: Report) -> int:
    from sumo_rl_drive.bench.soak import format_sample, soak, summary

    console.print(f"soak: {s['steps']:,} steps of {s['task']}, random actions")
    kwargs = {} if s["isolation"] == "auto" else {"sim_isolation": s["isolation"]}
    result = soak(s["task"], s["steps"], progress=lambda x: console.print(format_sample(x)),
                  **kwargs)  # fmt: skip
    console.print(summary(result))
    report.add("soak", [result])
    return 0 if result.error is None else 1


@_benchmark(
    "multiagent", "agent-steps/s of the multi-agent tasks beside their single tasks",
    (_tasks(MULTIAGENT_ENVS, "multi-agent tasks"),
     _o("--agents", nargs="*", type=int, default=AGENTS, help="numbers of cars (1 to 16)"),
     _o("--policy", choices=POLICIES, default="random",
        help="random actions, or each car driven by its baseline controller (not timed)"),
     _steps(3000, "agent-steps per measurement"), ROUNDS),
    _multiagent_check,
)  # fmt: skip
def _multiagent(s: Settings, report: Report) -> int:
    from sumo_rl_drive.bench import multiagent

    rows = multiagent.bench_multiagent(s["tasks"], tuple(s["agents"]), agent_steps=s["steps"],
                                       rounds=s["rounds"], policy=s["policy"])  # fmt: skip
    console.print(table(multiagent.title(s["policy"]), multiagent.columns(rows), rows))
    report.add("multiagent", rows)
    return 0


@_benchmark(
    "render", "the renderer alone: an observation, an RGB frame, the static layers",
    (_maps(["highway_eight"]),
     _o("--vehicles", type=int, default=10, help="other vehicles in view per frame")),
    _as_is,
)  # fmt: skip
def _render(s: Settings, report: Report) -> int:
    from sumo_rl_drive.bench import render

    costs = [render.measure_render_cost(m, vehicles=s["vehicles"]) for m in s["maps"]]
    title = f"renderer alone ({', '.join(s['maps'])}, {s['vehicles']} vehicles)"
    console.print(table(title, render.COLUMNS, costs))
    report.add("render", costs)
    return 0


@_benchmark(
    "training", "training throughput of the algorithms (steps/s of learn())",
    (_o("--env", default="CartPole-v1", help="a registered Gymnasium id"),
     _steps(3000, "environment steps of learn() per algorithm"),
     _o("--algos", nargs="+", default=None, metavar="ALGO", help="(default: all)"),
     _o("--threads", type=int, default=None, help="torch intra-op threads"),
     _o("--seed", type=int, default=0)),
    _training_check,
)  # fmt: skip
def _training(s: Settings, report: Report) -> int:
    from sumo_rl_drive.bench import training

    rows = training.bench_algorithms(
        s["env"], s["steps"], s["algos"], threads=s["threads"], seed=s["seed"],
        progress=lambda r: console.print(f"{r.algo}: {r.steps_per_s:,.1f} steps/s"),
    )  # fmt: skip
    title = f"training throughput on {s['env']} ({s['steps']:,} steps each, learning included)"
    console.print(table(title, training.RATE_COLUMNS, rows))
    report.add("training", rows)
    return 0


def _profiles_check(s: Settings) -> Settings:
    from sumo_rl_drive.algos import ALGORITHMS
    from sumo_rl_drive.bench.profiles import pixel_tasks
    from sumo_rl_drive.experiments.hyperparams import PROFILES

    s = {**s, "tasks": list(s["tasks"] or pixel_tasks()), "algos": list(s["algos"] or ALGORITHMS)}
    check_tasks(s["tasks"])
    _check_algos(s["algos"])
    bad = [p for p in s["profiles"] if p not in PROFILES]
    if bad:
        raise ConfigError(f"unknown profile(s) {', '.join(bad)}; known: {', '.join(PROFILES)}")
    if s["updates"] < 1:
        raise ConfigError(f"bench profiles --updates: at least 1, got {s['updates']}")
    if s["levers"]:  # one (task, algorithm): the first task, SAC unless the algorithms omit it
        s = {
            **s,
            "tasks": s["tasks"][:1],
            "algos": ["sac" if "sac" in s["algos"] else s["algos"][0]],
        }
    return s


@_benchmark(
    "profiles", "cost of a training step of the thesis and CPU profiles (pixel tasks)",
    (_tasks(None, "tasks (default: the six pixel tasks)"),
     _o("--algos", nargs="+", default=None, metavar="ALGO", help="(default: all)"),
     _o("--profiles", nargs="+", default=["thesis", "cpu"], metavar="PROFILE"),
     _o("--updates", type=int, default=10, help="timed gradient updates per measurement"),
     _o("--threads", type=int, default=1, help="torch intra-op threads"),
     _o("--levers", action="store_true",
        help="instead: every lever of docs/algorithms/pixels-on-cpu.md on the first task and "
        "algorithm (default LaneKeepingPixels-v0, sac)")),
    _profiles_check,
)  # fmt: skip
def _profiles(s: Settings, report: Report) -> int:
    from sumo_rl_drive.bench import profiles

    if s["levers"]:
        task, algo = s["tasks"][0], s["algos"][0]
        levers = profiles.bench_levers(
            task, algo, updates=s["updates"],
            progress=lambda r: console.print(f"{r.lever}: {r.ms_per_sim_step:,.1f} ms/sim step"),
        )  # fmt: skip
        title = f"levers on {task}, {algo} (cost per simulation step of training)"
        console.print(table(title, profiles.LEVER_COLUMNS, levers))
        report.add("levers", levers)
        return 0
    rows = profiles.bench_profiles(
        s["tasks"], s["algos"], s["profiles"], updates=s["updates"], threads=s["threads"],
        progress=lambda r: console.print(
            f"{r.task} {r.algo} {r.profile}: {r.steps_per_s:,.1f} steps/s"
        ),
    )  # fmt: skip
    title = f"a training step per profile ({s['threads']} torch thread(s), no evaluations)"
    console.print(table(title, profiles.PROFILE_COLUMNS, rows))
    report.add("profiles", rows)
    return 0


__all__ = [
    "AGENTS",
    "BENCHMARKS",
    "DENSITY",
    "ISOLATION",
    "JSON",
    "NO_PEERS",
    "POLICIES",
    "RESET_OPTIONS",
    "ROUNDS",
    "Benchmark",
    "Option",
    "Run",
    "Settings",
]
