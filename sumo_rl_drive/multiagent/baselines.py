"""The classical controllers on the multi-agent tasks: reward per step, termination rate,
success rate and episodes with a crash between two learning cars, for several numbers of
cars (``python -m sumo_rl_drive.multiagent.baselines --agents 2 4 8 --json out.json``)."""

from __future__ import annotations

import argparse
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from sumo_rl_drive.experiments.evaluation import eval_seeds
from sumo_rl_drive.multiagent import MULTIAGENT_ENVS, parallel_env
from sumo_rl_drive.multiagent.training import evaluate_multiagent_baseline


@dataclass(frozen=True)
class BaselineRow:
    """One task and number of cars over fixed-seed episodes (each car's episode counted)."""

    task: str
    agents: int
    episodes: int  # multi-agent episodes
    car_episodes: int
    reward_per_step: float
    termination_rate: float
    success_rate: float
    mean_length: float
    ego_collision_episodes: int  # multi-agent episodes in which two of our cars collided


def baseline_rows(tasks: list[str], agents: list[int], episodes: int = 5) -> list[BaselineRow]:
    """The baseline controllers on ``tasks`` for each number of cars (seeds 1000, ...)."""
    rows = []
    for task in tasks:
        for n in agents:
            env = parallel_env(task, n_agents=n)
            try:
                ev = evaluate_multiagent_baseline(env, eval_seeds(episodes))
            finally:
                env.close()
            r = ev.result
            rows.append(
                BaselineRow(
                    task,
                    n,
                    ev.episodes,
                    r.episodes,
                    r.mean_reward_per_step,
                    r.termination_rate,
                    r.success_rate,
                    r.mean_length,
                    ev.ego_collision_episodes,
                )
            )
    return rows


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--tasks", nargs="*", default=list(MULTIAGENT_ENVS))
    p.add_argument("--agents", nargs="*", type=int, default=[2, 4, 8])
    p.add_argument("--episodes", type=int, default=5)
    p.add_argument("--json")
    args = p.parse_args(argv)
    rows = baseline_rows(args.tasks, args.agents, args.episodes)
    out: list[dict[str, Any]] = [r.__dict__ for r in rows]
    for r in out:
        print(r, flush=True)
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
