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
