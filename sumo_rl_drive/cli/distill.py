"""``sumo-rl-drive train --teacher ...``: distil a teacher into a pixel student by DAgger
(:mod:`sumo_rl_drive.experiments.distill`)."""

from __future__ import annotations

import argparse
from typing import Any

from rich.table import Table

from sumo_rl_drive.cli.common import console, run_spec_of, validated


def _row(table: Table, name: str, ev: dict[str, Any]) -> None:
    rps = ev.get("reward_per_step", ev.get("mean_reward_per_step"))
    table.add_row(name, f"{rps:.3f}", f"{ev['termination_rate']:.0%}", f"{ev['mean_length']:.0f}")


def cmd_distill(args: argparse.Namespace) -> int:
    """Run ``train`` with ``--teacher``: build the settings, distil, print the results."""
    import json

    from sumo_rl_drive.errors import ConfigError
    from sumo_rl_drive.experiments.distill import DistillSpec, check_pixel_task, distill_run
    from sumo_rl_drive.experiments.run import parse_overrides

    check_pixel_task(args.task)
    spec = run_spec_of(args)
    if spec.observation != "default":
        raise ConfigError(
            "train --teacher: the student observes the pixel task's own observation; "
            "--observation privileged is for a teacher's run"
        )
    spec.hyperparameters()  # a bad file or override is refused before anything is printed
    given = {"labels": args.labels, "iterations": args.iterations}
    settings = {
        "teacher": args.teacher,
        "finetune_steps": args.finetune_steps,
        **{key: value for key, value in given.items() if value is not None},
        **parse_overrides(args.distill or []),
    }
    distill = validated(DistillSpec, "distill", **settings)
    console.print(
        f"distilling {distill.teacher} into a {spec.algo} student on {spec.task}: "
        f"{distill.iterations} DAgger iterations of {distill.labels:,} labels"
        + (f", then {distill.finetune_steps:,} RL steps" if distill.finetune_steps else "")
        + f" (seed {spec.seed}); run folder: {spec.folder(args.out)}"
    )
    result = distill_run(spec, distill, args.out, resume=args.resume, log=console.print)
    data = json.loads((spec.folder(args.out) / "result.json").read_text())
    table = Table(
        title=f"{spec.task}: deterministic policy over {spec.eval_episodes} fixed-seed episodes"
    )
    for col in ("policy", "reward / step", "termination rate", "mean length"):
        table.add_column(col, justify="right")
    _row(table, f"{spec.algo} student ({result.steps:,} steps)", result.final)
    if result.best["env_steps"] != result.final["env_steps"]:
        _row(table, f"{spec.algo} student, best ({result.best['env_steps']:,})", result.best)
    info = data.get("distill") or {}
    if "teacher_eval" in info:
        _row(table, f"teacher ({distill.teacher})", info["teacher_eval"])
    if result.baseline is not None and distill.teacher != "baseline":
        _row(table, "baseline controller", result.baseline)
    console.print(table)
    console.print(f"run folder: {result.folder} (trained in {result.wall_s:.0f} s)")
    return 0


__all__ = ["cmd_distill"]
