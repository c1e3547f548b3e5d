"""The command line handed to rl-zoo3: task ids, the default hyperparameter file, ``optimize``."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

from sumo_rl_drive.envs import ENVS, NAMESPACE
from sumo_rl_drive.errors import ConfigError

COMMANDS: tuple[str, ...] = ("train", "enjoy", "optimize")
"""The commands of ``sumo-rl-drive zoo``: rl-zoo3's ``train`` and ``enjoy``, and ``optimize``
(``train --optimize-hyperparameters``)."""

_CONF_FLAGS = ("-conf", "--conf-file")
_OPTIMIZE_FLAGS = ("-optimize", "--optimize-hyperparameters")


class ZooArgumentError(ConfigError):
    """A ``sumo-rl-drive zoo`` command line that cannot be handed to rl-zoo3."""


def _value(args: Sequence[str], flags: Sequence[str]) -> str | None:
    """The value of the last of ``flags`` in ``args`` (``--flag v`` or ``--flag=v``)."""
    found = None
    for i, arg in enumerate(args):
        name, eq, inline = arg.partition("=")
        if name in flags:
            found = inline if eq else (args[i + 1] if i + 1 < len(args) else None)
    return found


def _full_env_ids(args: Sequence[str]) -> list[str]:
    """``args`` with each ``--env <task>`` of ours given its namespace."""
    out = list(args)
    for i, arg in enumerate(out):
        name, eq, inline = arg.partition("=")
        if name != "--env":
            continue
        if eq and inline in ENVS:
            out[i] = f"--env={NAMESPACE}/{inline}"
        elif not eq and i + 1 < len(out) and out[i + 1] in ENVS:
            out[i + 1] = f"{NAMESPACE}/{out[i + 1]}"
    return out


def zoo_argv(command: str, args: Sequence[str], conf_path: Callable[[str], Path]) -> list[str]:
    """The arguments for rl-zoo3's ``train`` or ``enjoy`` from ``sumo-rl-drive zoo COMMAND ARGS``.

    ``--env <task>`` of ours gets the ``sumo_rl_drive/`` namespace; ``train`` and ``optimize``
    get ``--conf-file conf_path(<algo>)`` unless one is given (when that file exists: rl-zoo3's
    own file is used for an algorithm we have none for); ``optimize`` adds
    ``--optimize-hyperparameters``. Everything else is passed as given.

    Raises:
        ZooArgumentError: ``command`` is not one of :data:`COMMANDS`.
    """
    if command not in COMMANDS:
        raise ZooArgumentError(
            f"unknown zoo command {command!r}; known commands: {', '.join(COMMANDS)}"
        )
    out = _full_env_ids(args)
    if command == "enjoy":
        return out
    algo = _value(out, ("--algo",))
    if _value(out, _CONF_FLAGS) is None and algo is not None and conf_path(algo).is_file():
        out += ["--conf-file", str(conf_path(algo))]
    if command == "optimize" and not any(arg in _OPTIMIZE_FLAGS for arg in out):
        out.append("--optimize-hyperparameters")
    return out
