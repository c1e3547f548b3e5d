"""``sumo-rl-drive report``: curves, tables and probabilities of improvement over a folder of
runs."""

from __future__ import annotations

import argparse
from typing import Any

from sumo_rl_drive.cli.common import console


def _cmd_report(args: argparse.Namespace) -> int:
    from sumo_rl_drive.experiments.report import write_report

    report = write_report(args.runs_dir, args.out, args.metric, reps=args.reps)
    for note in report.runs.notes:
        console.print(f"not read: {note}", markup=False, highlight=False, soft_wrap=True)
    runs = len(report.runs.runs)
    partial = sum(not run.finished for run in report.runs.runs)
    console.print(
        f"report over {runs} run{'s' * (runs != 1)} ({partial} partial) of "
        f"{len(report.tasks)} task(s): {report.markdown} ({len(report.figures)} figures)",
        markup=False, highlight=False, soft_wrap=True,
    )  # fmt: skip
    return 0


def add_parser(sub: Any) -> None:
    rp = sub.add_parser(
        "report",
        help="learning and training curves, final-performance tables (IQM, bootstrap CIs) and "
        "probabilities of improvement over the runs in a folder: report.md and PNGs",
    )
    rp.add_argument("runs_dir", metavar="RUNS_DIR", help="folder of the run folders (train --out)")
    rp.add_argument("--out", metavar="DIR", help="report folder (default: RUNS_DIR/report)")
    rp.add_argument(
        "--metric", default="reward_per_step", choices=["reward_per_step", "mean_return"],
        help="evaluation metric of the curves and tables (training curves: its per-episode twin)",
    )  # fmt: skip
    rp.add_argument(
        "--reps", type=int, default=2000, help="bootstrap resamples per estimate (seed fixed)"
    )
    rp.set_defaults(func=_cmd_report)
