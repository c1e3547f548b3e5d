"""What every command group shares: the console, bad input turned into one-line errors."""

from __future__ import annotations

import sys
from collections.abc import Sequence
from typing import Any

from rich.console import Console

from sumo_rl_drive.errors import ConfigError

console = Console(width=None if sys.stdout.isatty() else 140)


def validated(model: Any, what: str, **values: Any) -> Any:
    """``model(**values)``, a validation error turned into one line per problem."""
    from pydantic import ValidationError

    try:
        return model(**values)
    except ValidationError as exc:
        problems = "; ".join(
            f"{'.'.join(str(k) for k in err['loc'])}: {err['msg'].removeprefix('Value error, ')}"
            for err in exc.errors()
        )
        raise ConfigError(f"{what}: {problems}") from None


def check_tasks(tasks: Sequence[str]) -> None:
    from sumo_rl_drive.envs import ENVS

    unknown = [t for t in tasks if t.split("/")[-1] not in ENVS]
    if unknown:
        raise ConfigError(f"unknown task(s) {', '.join(unknown)}; known tasks: {', '.join(ENVS)}")


def run_spec_of(args: Any) -> Any:
    """The :class:`~sumo_rl_drive.experiments.run.RunSpec` of ``sumo-rl-drive train``'s
    arguments (validated; a bad value exits with its message)."""
    from sumo_rl_drive.experiments.run import RunSpec, parse_overrides

    return validated(
        RunSpec,
        "train",
        task=args.task,
        algo=args.algo,
        seed=args.seed,
        steps=args.steps,
        n_envs=args.n_envs,
        eval_every=args.eval_every,
        eval_episodes=args.eval_episodes,
        overrides=parse_overrides(args.set or []),
        device=args.device,
        torch_threads=args.threads,
        baseline=args.baseline,
        hyperparameter_root=args.hyperparameters,
        keep_checkpoints=args.keep_checkpoints,
        sim_isolation=args.sim_isolation,
        agents=args.agents,
        observation=args.observation,
        scenario=getattr(args, "scenario", None),
    )
