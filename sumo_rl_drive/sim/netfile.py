"""Network files: locating the bundled maps and validating any SUMO network a user brings."""

from __future__ import annotations

import gzip
import os
import re
from pathlib import Path

from sumo_rl_drive.errors import SumoRlDriveError

BUNDLED_MAPS = ("highway_eight", "long_straights", "rural_junctions")


class NetworkFileError(SumoRlDriveError, ValueError):
    """A network file is missing, unreadable or not a SUMO network."""


def networks_dir() -> Path:
    """The folder holding the bundled maps (``$SUMO_RL_DRIVE_NETWORKS`` overrides it)."""
    env = os.environ.get("SUMO_RL_DRIVE_NETWORKS")
    if env:
        return Path(env)
    return Path(__file__).resolve().parents[2] / "networks"


def resolve_network(name_or_path: str | os.PathLike[str]) -> Path:
    """A bundled map name (``"highway_eight"``) or a path to a ``.net.xml[.gz]`` → a checked path.

    Raises:
        NetworkFileError: the file does not exist or is not a SUMO network (names the file).
    """
    text = os.fspath(name_or_path)
    if text in BUNDLED_MAPS:
        path = networks_dir() / text / f"{text}.net.xml"
        if not path.is_file():
            raise NetworkFileError(
                f"bundled map {text!r}: {path} is missing; run 'sumo-rl-drive networks build'."
            )
    else:
        path = Path(text).expanduser()
    check_network_file(path)
    return path.resolve()


_NET_ROOT = re.compile(rb"<net[\s>]")


def check_network_file(path: Path) -> None:
    """Raise :class:`NetworkFileError` unless ``path`` is a readable SUMO network file."""
    if not path.exists():
        hint = ""
        if os.fspath(path) and "/" not in os.fspath(path) and not path.suffix:
            hint = f" (bundled maps: {', '.join(BUNDLED_MAPS)})"
        raise NetworkFileError(f"network file not found: {path}{hint}")
    if not path.is_file():
        raise NetworkFileError(f"network path is not a file: {path}")
    try:
        opener = gzip.open if path.suffix == ".gz" else open
        with opener(path, "rb") as fh:
            head = fh.read(8192)
    except (OSError, EOFError) as exc:
        raise NetworkFileError(f"cannot read network file {path}: {exc}") from exc
    # Skip the XML declaration and comments; the first element must be <net>.
    stripped = re.sub(rb"<\?.*?\?>|<!--.*?-->", b"", head, flags=re.S).lstrip()
    if not _NET_ROOT.match(stripped):
        first = stripped[:60].decode("utf-8", "replace")
        raise NetworkFileError(
            f"{path} is not a SUMO network: expected a <net> root element, found {first!r}. "
            "Build one with netconvert (see networks/README.md)."
        )
