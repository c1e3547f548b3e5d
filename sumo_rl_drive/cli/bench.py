"""``sumo-rl-drive bench``: the benchmarks (speed against a baseline measured in the same run).

``sumo-rl-drive bench BENCHMARK [options]`` runs one benchmark of :data:`BENCHMARKS` (sim,
envs, vec, isolation, soak, multiagent, render, training, profiles); ``--json PATH`` writes its
rows in the envelope every benchmark shares (:class:`sumo_rl_drive.bench.common.Report`).
``sumo-rl-drive bench`` alone does what it always did: the envs with the peer comparison, the
simulation layer and the renderer. The old flags that ran a benchmark instead (``--soak``,
``--vec``, ``--isolation``, ``--multiagent``) and their prefixed options are aliases
(:data:`ALIASES`): such a command line resolves to the same :class:`Call` as its subcommand's.

The benchmarks themselves (the registry, their options, checks and runs) are in
:mod:`sumo_rl_drive.cli.bench_runs`; this module resolves a command line to one of them and adds
the parsers.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, NoReturn

from sumo_rl_drive.bench.common import Report
from sumo_rl_drive.bench.soak import DEFAULT_TASK as SOAK_TASK
from sumo_rl_drive.cli.bench_runs import (
    AGENTS,
    BENCHMARKS,
    DENSITY,
    ISOLATION,
    JSON,
    NO_PEERS,
    POLICIES,
    RESET_OPTIONS,
    ROUNDS,
    Benchmark,
    Option,
    Run,
    Settings,
    _envs,
    _maps,
    _o,
    _render,
    _sim,
    _sim_check,
    _steps,
    _tasks,
)
from sumo_rl_drive.cli.common import check_tasks, console
from sumo_rl_drive.envs import ENVS
from sumo_rl_drive.errors import ConfigError
from sumo_rl_drive.multiagent import MULTIAGENT_ENVS
from sumo_rl_drive.sim import BUNDLED_MAPS


def _default_check(s: Settings) -> Settings:
    check_tasks(s["tasks"])  # bad input is refused before anything is measured
    return _sim_check(s, "bench --density")


def _default(s: Settings, report: Report) -> int:
    """``bench`` alone: the envs (when there are tasks), the simulation layer, the renderer."""
    if s["tasks"]:
        _envs({k: s[k] for k in ("tasks", "steps", "rounds", "peers")}, report)
    _sim({k: s[k] for k in ("maps", "resets", "steps", "density", "reset_options")}, report)
    if s["render"]:
        _render({"maps": ["highway_eight"], "vehicles": 10}, report)
    return 0


DEFAULT = Benchmark(
    "bench alone: envs (with the peer comparison), sim and render",
    (_maps(BUNDLED_MAPS), _tasks(ENVS, "registered tasks to time (none: skip)"),
     _o("--resets", type=int, default=30), _steps(3000, "timed steps per task and per map"),
     ROUNDS, DENSITY, RESET_OPTIONS, NO_PEERS,
     _o("--no-render", dest="render", action="store_false", help="skip the renderer timing")),
    _default_check, _default,
)  # fmt: skip

ALIASES: dict[str, dict[str, str]] = {
    "multiagent": {"multiagent_tasks": "tasks", "agents": "agents", "multiagent_policy": "policy",
                   "steps": "steps", "rounds": "rounds"},
    "soak": {"soak_task": "task", "soak_steps": "steps", "soak_isolation": "isolation"},
    "vec": {"vec_tasks": "tasks", "steps": "steps", "rounds": "rounds"},
    "isolation": {"tasks": "tasks", "steps": "steps", "rounds": "rounds",
                  "isolation_train_steps": "train_steps"},
}  # fmt: skip
"""The old flags: ``bench --<name>`` is ``bench <name>``, each old option (by its dest, left)
standing for one of the subcommand's (right); of several, the first in this order wins."""
OLD_OPTIONS = (
    _o("--soak-task", default=SOAK_TASK),
    _o("--soak-steps", type=int, default=1_000_000),
    _o("--soak-isolation", choices=ISOLATION, default="auto"),
    _o("--vec-tasks", nargs="*", metavar="TASK"),
    _o("--isolation-train-steps", type=int, default=0),
    _o("--agents", nargs="*", type=int, default=AGENTS),
    _o("--multiagent-policy", choices=POLICIES, default="random"),
    _o("--multiagent-tasks", nargs="*", default=list(MULTIAGENT_ENVS), metavar="TASK"),
)
"""The old options of those flags (``--steps``, ``--rounds``, ``--tasks`` are bench's own)."""


@dataclass(frozen=True)
class Call:
    """What a ``bench`` command line runs: the benchmark ("default": ``bench`` alone), its
    function, its checked settings and the JSON file to write (or None)."""

    benchmark: str
    run: Run
    settings: Settings
    json: str | None


def dests(options: Sequence[Option]) -> list[str]:
    """The names the options' values have in the parsed arguments."""
    parser = argparse.ArgumentParser(add_help=False)
    return [parser.add_argument(*flags, **kw).dest for flags, kw in options]


def resolve(args: argparse.Namespace) -> Call:
    """The :class:`Call` of parsed ``bench`` arguments: the subcommand's, the old flag's
    (through :data:`ALIASES`) or ``bench`` alone's; bad values raise a ConfigError."""
    old = [name for name in ALIASES if name in (args.instead or ())]
    if args.benchmark is not None and old:
        raise ConfigError(f"bench {args.benchmark}: --{old[0]} names a benchmark too; give one")
    if args.json is not None and not Path(args.json).parent.is_dir():
        raise ConfigError(f"bench --json: no folder {Path(args.json).parent}")
    if args.benchmark is not None:
        name, b = args.benchmark, BENCHMARKS[args.benchmark]
        settings = {d: getattr(args, d) for d in dests(b.options)}
    elif old:
        name, b = old[0], BENCHMARKS[old[0]]
        settings = {new: getattr(args, dest) for dest, new in ALIASES[name].items()}
    else:
        name, b = "default", DEFAULT
        settings = {d: getattr(args, d) for d in dests(b.options)}
    return Call(name, b.run, b.check(settings), args.json)


def _cmd_bench(args: argparse.Namespace) -> int:
    call = resolve(args)
    report = Report(call.benchmark, call.settings)  # the machine's state before the run
    code = call.run(call.settings, report)
    if call.json:
        report.write(call.json)
        console.print(f"wrote {call.json}")
    return code


class _Parser(argparse.ArgumentParser):
    """``bench``'s parsers: a parse error (a misspelt benchmark, a bad value) is one line, as the
    command's other errors are, instead of the usage and then the message."""

    def error(self, message: str) -> NoReturn:
        from rich.markup import escape

        prog = escape(self.prog)
        console.print(f"[red]error:[/red] {prog}: {escape(message)} (see {prog} --help)",
                      soft_wrap=True)  # fmt: skip
        self.exit(2)


def _add(parser: Any, options: Sequence[Option]) -> None:
    for flags, kw in options:
        parser.add_argument(*flags, **kw)


def add_parser(sub: Any) -> None:
    bench = sub.add_parser(
        "bench", help="the benchmarks: " + ", ".join(BENCHMARKS),
        description="Benchmarks, each against a baseline measured in the same run. `bench "
        "BENCHMARK --help` lists a benchmark's options; `bench` alone times the envs (with the "
        "peer comparison), the simulation layer and the renderer, with the options below.",
    )  # fmt: skip
    bench.__class__ = _Parser  # add_parser cannot choose the class; only error() differs
    _add(bench, (*DEFAULT.options, JSON))
    old = bench.add_argument_group(
        "old flags", "aliases of the subcommands: `bench --vec --vec-tasks T` is `bench vec "
        "--tasks T`, `bench --soak --soak-steps N` is `bench soak --steps N`, and so on",
    )  # fmt: skip
    for name in ALIASES:
        old.add_argument(f"--{name}", dest="instead", action="append_const", const=name,
                         help=f"bench {name}")  # fmt: skip
    _add(old, OLD_OPTIONS)
    bench.set_defaults(func=_cmd_bench, instead=None)
    benchmarks = bench.add_subparsers(
        dest="benchmark", metavar="BENCHMARK", title="benchmarks", parser_class=_Parser
    )
    for name, b in BENCHMARKS.items():
        p = benchmarks.add_parser(name, help=b.help, description=b.help[:1].upper() + b.help[1:])
        _add(p, (*b.options, JSON))


__all__ = [
    "AGENTS",
    "ALIASES",
    "BENCHMARKS",
    "DEFAULT",
    "DENSITY",
    "ISOLATION",
    "JSON",
    "NO_PEERS",
    "OLD_OPTIONS",
    "POLICIES",
    "RESET_OPTIONS",
    "ROUNDS",
    "Benchmark",
    "Call",
    "Option",
    "Run",
    "Settings",
    "add_parser",
    "dests",
    "resolve",
]
