"""``sumo-rl-drive evaluate``: a run's or a shipped policy's evaluation beside the baseline's."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from rich.table import Table

from sumo_rl_drive.cli.common import console
from sumo_rl_drive.errors import ConfigError


def _row(table: Table, name: str, fig: dict[str, Any]) -> None:
    table.add_row(
        name,
        f"{fig['episodes']}",
        f"{fig['mean_reward_per_step']:.3f}",
        f"{fig['termination_rate']:.0%}",
        f"{fig['success_rate']:.0%}",
        f"{fig['mean_length']:.0f}",
    )


def _cmd_evaluate(args: argparse.Namespace) -> int:
    from sumo_rl_drive.experiments.evaluation import eval_seeds, evaluate_baseline
    from sumo_rl_drive.experiments.policy import load_run_policy

    if args.step is not None and not args.run:
        raise ConfigError("evaluate: --step needs --run (a checkpoint of a run)")
    recorded: dict[str, Any] | None = None
    if args.pretrained:
        from sumo_rl_drive.experiments import pretrained

        folder = pretrained.model_dir(args.pretrained)
        recorded = pretrained.info(args.pretrained)
        policy = pretrained.load(args.pretrained)
        what = f"shipped {policy.algo} ({recorded['method']}), {policy.env_steps:,} steps"
        default_episodes = int(recorded["evaluation"]["episodes"])
    else:
        folder = Path(args.run)
        policy = load_run_policy(folder, args.step)
        what = f"{policy.algo}, {policy.env_steps:,} steps trained"
        default_episodes = 5
    episodes = args.episodes or default_episodes
    seeds = eval_seeds(episodes)
    result = policy.evaluate(seeds)
    table = Table(
        title=f"{policy.task}: {episodes} episodes, env seeds {seeds[0]}-{seeds[-1]}, "
        "deterministic policy"
    )
    for col in ("policy", "episodes", "reward/step", "terminations", "successes", "mean length"):
        table.add_column(col, justify="left" if col == "policy" else "right")
    _row(table, what, result.summary())
    out: dict[str, Any] = {"task": policy.task, "folder": str(folder), "policy": result.summary()}
    if args.baseline:
        base = evaluate_baseline(policy.task, seeds, scenario=policy.scenario).summary()
        _row(table, "baseline controller", base)
        out["baseline"] = base
    if recorded is not None:
        rec = recorded["evaluation"]
        _row(table, f"recorded when shipped ({rec['episodes']} episodes)", rec)
        out["recorded"] = {k: v for k, v in rec.items() if k not in ("per_episode", "seeds")}
    console.print(table)
    if recorded is not None:
        console.print(
            f"threshold ({recorded['threshold']['method']}): {recorded['threshold']['text']}",
            markup=False, highlight=False, soft_wrap=True,
        )  # fmt: skip
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=2) + "\n")
        console.print(f"wrote {args.json}", markup=False, highlight=False)
    return 0


def add_parser(sub: Any) -> None:
    ev = sub.add_parser(
        "evaluate",
        help="evaluate a run's policy or a shipped one on the fixed evaluation seeds, beside "
        "the baseline controller on the same seeds",
    )
    who = ev.add_mutually_exclusive_group(required=True)
    who.add_argument("--run", metavar="RUN_DIR", help="a run folder of `sumo-rl-drive train`")
    who.add_argument(
        "--pretrained", metavar="TASK",
        help="the task's shipped policy (`sumo-rl-drive models list`)",
    )  # fmt: skip
    ev.add_argument(
        "--step", type=int, metavar="N",
        help="with --run: the checkpoint at N env steps (default: the final model)",
    )  # fmt: skip
    ev.add_argument(
        "--episodes", type=int,
        help="episodes, env seeds 1000, 1001, ... (default: 5; a shipped policy: as recorded)",
    )  # fmt: skip
    ev.add_argument(
        "--no-baseline", dest="baseline", action="store_false",
        help="skip the baseline controller",
    )  # fmt: skip
    ev.add_argument("--json", metavar="PATH", help="also write the figures as JSON")
    ev.set_defaults(func=_cmd_evaluate)
