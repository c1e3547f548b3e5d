"""The ``sumo-rl-drive`` command: one module per command group (``networks``, ``bench``,
``train``, ``study``, ``report``, ``evaluate``, ``models``, ``zoo``, ``record``, ``demo``), each
adding its parser."""

from __future__ import annotations

import argparse
from collections.abc import Callable, Sequence

from sumo_rl_drive.cli import (
    bench,
    demo,
    evaluate,
    models,
    networks,
    record,
    report,
    scenario,
    study,
    train,
    zoo,
)
from sumo_rl_drive.cli.common import console
from sumo_rl_drive.errors import SumoRlDriveError, one_line

GROUPS = (networks, scenario, bench, train, study, report, evaluate, models, zoo, record, demo)
"""The command groups, in the order ``--help`` lists them."""


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="sumo-rl-drive", description="The ``sumo-rl-drive`` command.")
    sub = p.add_subparsers(dest="command", required=True)
    for group in GROUPS:
        group.add_parser(sub)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    func: Callable[[argparse.Namespace], int] = args.func
    try:
        return func(args)
    except SumoRlDriveError as exc:  # bad input or a failed run: one line; a bug: its traceback
        from rich.markup import escape

        # one line, as written: no wrapping, and brackets in the message are not markup
        console.print(f"[red]error:[/red] {escape(one_line(exc))}", soft_wrap=True)
        return 2


__all__ = ["build_parser", "main"]
