"""The lock file read as pins: ``requirements.lock``'s ``name==version`` lines."""

from __future__ import annotations

from pathlib import Path

from packaging.utils import canonicalize_name

from tests.helpers import REPO

LOCK = REPO / "requirements.lock"
PROJECT = "sumo-rl-drive"


def locked_versions(lock: Path = LOCK) -> dict[str, str]:
    """The lock's ``name==version`` lines, by canonical name (comments and ``# via`` skipped)."""
    pins: dict[str, str] = {}
    for number, line in enumerate(lock.read_text().splitlines(), 1):
        text = line.split("#", 1)[0].strip()
        if not text:
            continue
        name, sep, version = text.partition("==")
        assert sep and version and ";" not in version, f"{lock.name}:{number}: not a pin: {line}"
        pins[canonicalize_name(name)] = version.strip()
    return pins
