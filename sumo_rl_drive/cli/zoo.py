"""``sumo-rl-drive zoo``: rl-zoo3's train, enjoy and optimize with our algorithms; export of
run folders."""

from __future__ import annotations

import argparse
from typing import Any

from sumo_rl_drive.cli.common import console


def _cmd_zoo(args: argparse.Namespace) -> int:
    if args.command == "export":
        from sumo_rl_drive.zoo.logs import export_runs

        ex = argparse.ArgumentParser(prog="sumo-rl-drive zoo export")
        ex.add_argument("runs_dir", nargs="?", default="runs", help="folder of the run folders")
        ex.add_argument("--out", default="logs", help="rl-zoo3 log folder to write")
        opts = ex.parse_args(args.zoo_args)
        for folder in export_runs(opts.runs_dir, opts.out):
            console.print(f"wrote {folder}")
        return 0
    from sumo_rl_drive.zoo import run

    run(args.command, args.zoo_args)
    return 0


def add_parser(sub: Any) -> None:
    zoo = sub.add_parser(
        "zoo",
        help="rl-zoo3's train, enjoy and optimize with our algorithms and train/zoo/ files "
        "(the zoo extra); export: run folders in rl-zoo3's log layout for its plots",
        description="sumo-rl-drive zoo {train,enjoy,optimize} ARGS: rl-zoo3's own command "
        "with ARGS as given (see python -m rl_zoo3.train --help); Double DQN and IQN are "
        "added, a task id needs no namespace, train/zoo/<algo>.yml is the default --conf-file. "
        "sumo-rl-drive zoo export [RUNS_DIR] --out DIR: docs/experiments/zoo.md.",
    )
    zoo.add_argument("command", choices=["train", "enjoy", "optimize", "export"])
    zoo.add_argument("zoo_args", nargs=argparse.REMAINDER, help="arguments for rl-zoo3")
    zoo.set_defaults(func=_cmd_zoo)
