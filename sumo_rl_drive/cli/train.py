"""``sumo-rl-drive train``: one algorithm on one task, every checkpoint evaluated, in one run
folder."""

from __future__ import annotations

import argparse
from typing import Any, get_args

from rich.table import Table

from sumo_rl_drive.cli.common import console, run_spec_of


def _eval_row(table: Table, name: str, ev: dict[str, Any], navigation: bool) -> None:
    cells = [
        name,
        f"{ev['reward_per_step']:.3f}",
        f"{ev['termination_rate']:.0%}",
        f"{ev['mean_length']:.0f}",
    ]
    if navigation:
        cells.append(f"{ev['success_rate']:.0%}")
    table.add_row(*cells)


def _cmd_train(args: argparse.Namespace) -> int:
    from sumo_rl_drive.experiments.run import train_run

    if args.teacher is not None:  # distillation (docs/experiments/distillation.md)
        from sumo_rl_drive.cli.distill import cmd_distill

        return cmd_distill(args)

    spec = run_spec_of(args)
    spec.hyperparameters()  # a bad file or override is refused before anything is printed
    console.print(
        f"training {spec.algo} on {spec.task} for {spec.steps:,} steps (seed {spec.seed}, "
        + (
            f"{spec.agents} cars, one shared policy"
            if spec.agents
            else f"{spec.n_envs} env{'s' if spec.n_envs > 1 else ''}"
        )
        + f"); run folder: "
        f"{spec.folder(args.out)}"
    )
    result = train_run(
        spec, args.out, resume=args.resume, progress=not args.no_progress, log=console.print
    )
    navigation = "Navigation" in spec.task
    ev = result.final
    table = Table(
        title=f"{spec.task}: deterministic policy over {spec.eval_episodes} fixed-seed episodes"
    )
    for col in ("policy", "reward / step", "termination rate", "mean length"):
        table.add_column(col, justify="right")
    if navigation:
        table.add_column("success rate", justify="right")
    _eval_row(table, f"{spec.algo} ({result.steps:,} steps)", ev, navigation)
    if result.best["env_steps"] != ev["env_steps"]:
        _eval_row(table, f"{spec.algo}, best ({result.best['env_steps']:,} steps)",
                  result.best, navigation)  # fmt: skip
    if result.baseline is not None:
        base = dict(result.baseline, reward_per_step=result.baseline["mean_reward_per_step"])
        _eval_row(table, "baseline controller", base, navigation)
    console.print(table)
    console.print(
        f"run folder: {result.folder} (trained in {result.wall_s:.0f} s, "
        f"{result.train_steps_per_s:.0f} steps/s)"
    )
    return 0


def add_parser(sub: Any) -> None:
    from sumo_rl_drive.experiments import run as run_defaults

    tr = sub.add_parser(
        "train",
        help="train one algorithm on one task: checkpoints, evaluations, logs in one run folder",
    )
    tr.add_argument("--task", default=run_defaults.DEFAULT_TASK, help="task id")
    tr.add_argument(
        "--algo", default=run_defaults.DEFAULT_ALGO, help="algorithm key (dqn, ..., tqc)"
    )
    tr.add_argument("--seed", type=int, default=0, help="seed of the model and the envs")
    tr.add_argument(
        "--agents",
        type=int,
        default=None,
        help="cars of a multi-agent task, trained with one shared policy",
    )
    tr.add_argument(
        "--steps", type=int, default=run_defaults.DEFAULT_STEPS, help="environment steps"
    )
    tr.add_argument(
        "--n-envs",
        type=int,
        default=1,
        help="training envs (more than 1: make_vec_env, blocks here and in worker processes)",
    )
    tr.add_argument(
        "--set", action="append", metavar="KEY=VALUE",
        help="override a hyperparameter of the file (value in YAML; a.b=... for nested keys)",
    )  # fmt: skip
    tr.add_argument("--out", default="runs", help="folder of the run folders")
    tr.add_argument("--device", default="auto", choices=get_args(run_defaults.Device))
    tr.add_argument(
        "--eval-every", type=int, default=run_defaults.DEFAULT_EVAL_EVERY,
        help="environment steps between checkpoints (each evaluated at once)",
    )  # fmt: skip
    tr.add_argument(
        "--eval-episodes", type=int, default=run_defaults.DEFAULT_EVAL_EPISODES,
        help="fixed-seed evaluation episodes per checkpoint (seeds 1000, 1001, ...)",
    )  # fmt: skip
    tr.add_argument(
        "--resume", action="store_true",
        help="continue the run from its last checkpoint; a finished run is reported",
    )  # fmt: skip
    tr.add_argument("--threads", type=int, help="torch threads (default: torch's own)")
    tr.add_argument(
        "--sim-isolation", choices=("auto", "process", "inprocess"), default="auto",
        help="where the training envs' SUMO runs: 'process' survives a SUMO crash "
        "(see docs/simulation.md for its cost)",
    )  # fmt: skip
    tr.add_argument(
        "--keep-checkpoints", choices=get_args(run_defaults.KeepCheckpoints), default="all",
        help="keep every checkpoint model, or the latest only (all are evaluated)",
    )  # fmt: skip
    tr.add_argument(
        "--observation", choices=("default", "privileged"), default="default",
        help="the task's own observation, or its privileged vector (what a pixel task's image "
        "shows, as numbers: RL at vector cost, e.g. a teacher for a pixel student)",
    )  # fmt: skip
    tr.add_argument(
        "--scenario", metavar="FILE|VARIANT",
        help="a scenario file replacing the task's own (sumo-rl-drive scenario new, e.g. for an "
        "imported map) or a bundled variant's name (AdaptiveNavigation-lights); the run, its "
        "evaluations and its baseline use it",
    )  # fmt: skip
    tr.add_argument(
        "--hyperparameters",
        metavar="PROFILE|DIR",
        help="hyperparameter files: a profile (thesis, the default; cpu: pixel tasks on a frozen "
        "pretrained encoder, docs/algorithms/pixels-on-cpu.md) or a folder",
    )
    tr.add_argument(
        "--no-baseline", dest="baseline", action="store_false",
        help="skip the baseline controller's evaluation at the end",
    )  # fmt: skip
    tr.add_argument("--no-progress", action="store_true", help="no progress bar")
    ds = tr.add_argument_group(
        "distillation (DAgger, docs/experiments/distillation.md)",
        "with --teacher a pixel student is distilled from the teacher; --steps is not used",
    )
    ds.add_argument(
        "--teacher", metavar="RUN_FOLDER|baseline",
        help="distil this teacher into the pixel student: 'baseline' (the task's controller) "
        "or a run folder trained on the task or its vector sibling",
    )  # fmt: skip
    ds.add_argument("--labels", type=int, help="teacher labels per DAgger iteration")
    ds.add_argument("--iterations", type=int, help="DAgger iterations")
    ds.add_argument(
        "--finetune-steps", type=int, default=0,
        help="environment steps of RL fine-tuning after distillation (default 0)",
    )  # fmt: skip
    ds.add_argument(
        "--distill", action="append", metavar="KEY=VALUE",
        help="another distillation setting (epochs, batch_size, learning_rate, beta, "
        "dataset_cap, episode_steps; the value in YAML)",
    )  # fmt: skip
    tr.set_defaults(func=_cmd_train)
