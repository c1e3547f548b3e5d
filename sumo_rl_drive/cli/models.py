"""``sumo-rl-drive models``: the shipped trained policies (``list``) and shipping one (``ship``)."""

from __future__ import annotations

import argparse
from typing import Any

from rich.table import Table

from sumo_rl_drive.cli.common import console


def _cmd_list(args: argparse.Namespace) -> int:
    from sumo_rl_drive.experiments import pretrained

    table = Table(title=f"shipped policies ({pretrained.models_dir()})")
    for col in ("task", "algo", "method", "profile", "reward/step", "terminations",
                "successes", "baseline", "episodes", "threshold"):  # fmt: skip
        table.add_column(
            col, justify="left" if col in ("task", "threshold") else "right", no_wrap=col == "task"
        )
    for task in pretrained.available():
        r = pretrained.info(task)
        ev, base = r["evaluation"], r["baseline"]
        table.add_row(
            task, r["algo"], r["method"], r["profile"],
            f"{ev['mean_reward_per_step']:.3f}", f"{ev['termination_rate']:.0%}",
            f"{ev['success_rate']:.0%}", f"{base['mean_reward_per_step']:.3f}",
            f"{ev['episodes']}", r["threshold"]["text"],
        )  # fmt: skip
    console.print(table)
    missing = [t for t in _tasks() if t not in pretrained.available()]
    if missing:
        console.print(f"none shipped yet for: {', '.join(missing)}", markup=False, soft_wrap=True)
    return 0


def _tasks() -> list[str]:
    from sumo_rl_drive.envs import ENVS

    return list(ENVS)


def _cmd_ship(args: argparse.Namespace) -> int:
    from sumo_rl_drive.algos.common.threads import torch_threads
    from sumo_rl_drive.tools.ship_model import ship

    with torch_threads(args.threads):
        out = ship(args.run, args.episodes, args.step, args.root, args.records)
    console.print(out.summary(), markup=False, highlight=False, soft_wrap=True)
    return 0


def add_parser(sub: Any) -> None:
    md = sub.add_parser("models", help="the shipped trained policies: list them, ship a run's")
    msub = md.add_subparsers(dest="models_command", required=True)
    ls = msub.add_parser("list", help="the shipped policies and their recorded evaluations")
    ls.set_defaults(func=_cmd_list)
    sh = msub.add_parser(
        "ship",
        help="evaluate a run's model, check its task's threshold and write models/<task>/",
    )
    sh.add_argument("run", metavar="RUN_DIR", help="the run folder")
    sh.add_argument(
        "--episodes", type=int,
        help="evaluation episodes (default: the run's, at least 5; 50 on navigation tasks)",
    )  # fmt: skip
    sh.add_argument("--step", type=int, help="ship this checkpoint instead of the final model")
    sh.add_argument("--root", help="where the task folders go (default: the package's models/)")
    sh.add_argument("--records", help="where the run's records are kept in the docs (the card)")
    sh.add_argument(
        "--threads", type=int, default=1,
        help="torch threads of the evaluation (default 1; recorded, the tests use as many)",
    )  # fmt: skip
    sh.set_defaults(func=_cmd_ship)
