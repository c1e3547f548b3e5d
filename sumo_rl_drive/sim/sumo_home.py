"""Locating SUMO: SUMO_HOME and its command-line tools, looked up only when called."""

from __future__ import annotations

import os
import shutil
from functools import cache
from pathlib import Path

from sumo_rl_drive.errors import SumoRlDriveError


class SumoNotFoundError(SumoRlDriveError, RuntimeError):
    """SUMO (the eclipse-sumo package or a SUMO_HOME installation) could not be found."""


@cache
def sumo_home() -> Path:
    """The SUMO installation directory.

    ``$SUMO_HOME`` when it points at a directory with a ``bin/`` folder, otherwise the directory of
    the ``eclipse-sumo`` Python package (which is itself a SUMO_HOME).
    """
    env = os.environ.get("SUMO_HOME")
    if env and (Path(env) / "bin").is_dir():
        return Path(env)
    try:
        import sumo  # the eclipse-sumo wheel
    except ImportError as exc:  # pragma: no cover - depends on the installation
        raise SumoNotFoundError(
            "SUMO not found: install the 'eclipse-sumo' package or set SUMO_HOME to a SUMO "
            f"installation (SUMO_HOME={env!r})."
        ) from exc
    return Path(sumo.SUMO_HOME)


def sumo_binary(name: str) -> Path:
    """Path of a SUMO tool such as ``netconvert``, ``netgenerate`` or ``sumo``."""
    candidate = sumo_home() / "bin" / name
    if candidate.is_file():
        return candidate
    found = shutil.which(name)
    if found:
        return Path(found)
    raise SumoNotFoundError(f"SUMO tool {name!r} not found in {sumo_home() / 'bin'} or on PATH.")


def ensure_sumo_home_env() -> Path:
    """Set ``$SUMO_HOME`` for SUMO's own lookups (XML schemas, data files); returns it."""
    home = sumo_home()
    os.environ.setdefault("SUMO_HOME", str(home))
    return home
