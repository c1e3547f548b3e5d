"""``sumo-rl-drive scenario new|check|preview``: a task's scenario file with every key
commented; what the env would refuse in one (with file, key and reason) plus warnings; a
picture of it before training."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from sumo_rl_drive.cli.common import console
from sumo_rl_drive.errors import ConfigError


def _cmd_scenario_new(args: argparse.Namespace) -> int:
    from sumo_rl_drive.envs import ENVS
    from sumo_rl_drive.envs.scenario import scenario_path
    from sumo_rl_drive.envs.scenario_tools import scenario_template

    if not scenario_path(args.task).is_file():
        known = sorted(p.stem for p in scenario_path(next(iter(ENVS))).parent.glob("*.yaml"))
        raise ConfigError(f"unknown task {args.task!r}; known: {', '.join(known)}")
    text = scenario_template(args.task, args.network, args.vclass)
    if args.out is None:
        console.print(text, markup=False, highlight=False, soft_wrap=True, end="")
        return 0
    out = Path(args.out)
    if out.exists() and not args.overwrite:
        raise ConfigError(f"{out} exists: give another --out or --overwrite")
    out.write_text(text)
    console.print(f"wrote {out}: every key of {args.task}, commented")
    return 0


def _cmd_scenario_check(args: argparse.Namespace) -> int:
    from sumo_rl_drive.envs.scenario_tools import check_scenario

    result = check_scenario(args.file)
    for error in result.errors:
        console.print(f"error: {error}", markup=False, highlight=False)
    for warning in result.warnings:
        console.print(f"warning: {result.path}: {warning}", markup=False, highlight=False)
    if not result.errors:
        console.print(f"{result.path}: the env accepts it ({len(result.warnings)} warnings)")
    return 2 if result.errors else 0


def _cmd_scenario_preview(args: argparse.Namespace) -> int:
    from sumo_rl_drive.tools.scenario_preview import preview

    out = preview(args.file, args.out)
    console.print(f"wrote {out}")
    return 0


def add_parser(sub: Any) -> None:
    sc = sub.add_parser("scenario", help="write a commented scenario file, or check one")
    sc_sub = sc.add_subparsers(dest="action", required=True)
    n = sc_sub.add_parser("new", help="a task's scenario with every key present and commented")
    n.add_argument("task", help="task id, e.g. Navigation-v0")
    n.add_argument("--network", help="a bundled map name or .net.xml path replacing the map")
    n.add_argument("--vclass", help="SUMO vehicle class the cars drive as (default: the task's)")
    n.add_argument("--out", help="the file to write (default: print it)")
    n.add_argument("--overwrite", action="store_true", help="replace an existing --out")
    n.set_defaults(func=_cmd_scenario_new)
    c = sc_sub.add_parser("check", help="what the env would refuse in a scenario, and warnings")
    c.add_argument("file", help="the scenario file (.yaml)")
    c.set_defaults(func=_cmd_scenario_check)
    p = sc_sub.add_parser(
        "preview", help="draw the map, spawn points, sample routes and the first observation"
    )
    p.add_argument("file", help="the scenario file (.yaml)")
    p.add_argument("--out", required=True, help="the PNG to write")
    p.set_defaults(func=_cmd_scenario_preview)
