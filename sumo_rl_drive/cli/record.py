"""``sumo-rl-drive record``: a video or pictures of one episode, driven by a run's policy or a
baseline controller."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from sumo_rl_drive.cli.common import console
from sumo_rl_drive.errors import ConfigError


def _cmd_record(args: argparse.Namespace) -> int:
    from sumo_rl_drive.experiments import record

    if args.step is not None and not args.run:
        raise ConfigError("record: --step needs --run (a checkpoint of a run)")
    if args.pretrained:
        driver = record.pretrained_driver(args.pretrained)
        default_out = Path("videos") / f"{driver.task}_pretrained_seed{args.seed}.mp4"
    elif args.run:
        driver = record.run_driver(args.run, args.step)
        name = "model" if args.step is None else f"model_{args.step}"
        default_out = Path(args.run) / "videos" / f"{name}_seed{args.seed}.mp4"
    else:
        driver = record.baseline_driver(args.task or "LaneKeepingPixels-v0")
        default_out = Path("docs/render")
    out = Path(args.out) if args.out else default_out
    if out.suffix == ".mp4":
        r = record.video(driver, out, args.seed, args.steps)
        console.print(
            f"wrote {r.path} ({r.frames} frames, {r.size[1]}x{r.size[0]}, {record.FPS} fps): "
            f"{r.driver}, seed {r.seed}, {r.steps} steps, return {r.episode_return:.3f}, "
            f"{r.ending}",
            markup=False, highlight=False, soft_wrap=True,
        )  # fmt: skip
    else:
        steps = record.SNAPSHOT_STEPS if args.steps is None else args.steps
        for path in record.snapshot(driver, out, args.seed, steps):
            console.print(f"wrote {path}")
    return 0


def add_parser(sub: Any) -> None:
    rec = sub.add_parser(
        "record",
        help="a video (.mp4, with overlay) or pictures (a folder) of an episode driven by a "
        "run's policy or by the task's baseline controller",
        description="Record one episode. --run replaces the former SAC-only --model option.",
    )
    who = rec.add_mutually_exclusive_group()
    who.add_argument("--run", metavar="RUN_DIR", help="a run folder of `sumo-rl-drive train`")
    who.add_argument(
        "--task", help="record the task's baseline controller (default: LaneKeepingPixels-v0)"
    )
    who.add_argument(
        "--pretrained", metavar="TASK",
        help="record the policy shipped for TASK (`sumo-rl-drive models list`)",
    )  # fmt: skip
    rec.add_argument(
        "--step", type=int, metavar="N",
        help="with --run: the checkpoint at N env steps (default: the final model, or the "
        "latest checkpoint of an unfinished run)",
    )  # fmt: skip
    rec.add_argument(
        "--out", metavar="PATH.mp4|FOLDER",
        help="a .mp4 path for a video, else a folder for PNGs (default: "
        "RUN_DIR/videos/model[_N]_seed<S>.mp4 with --run, videos/TASK_pretrained_seed<S>.mp4 "
        "with --pretrained, docs/render with --task)",
    )  # fmt: skip
    rec.add_argument("--seed", type=int, default=0, help="env seed of the episode")
    rec.add_argument(
        "--steps", type=int,
        help="steps to drive (video default: the whole episode; pictures default: 300)",
    )  # fmt: skip
    rec.set_defaults(func=_cmd_record)
