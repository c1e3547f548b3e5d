"""Network files: locating the bundled maps and validating any SUMO network a user brings."""

from __future__ import annotations

import gzip
import os
import subprocess
import xml.sax
import zlib
from collections.abc import Sequence
from pathlib import Path
from typing import Any
from xml.etree import ElementTree

from sumo_rl_drive.common.resources import data_dir
from sumo_rl_drive.errors import SumoRlDriveError

BUNDLED_MAPS = ("highway_eight", "long_straights", "rural_junctions", "rural_junctions_lights")


class NetworkFileError(SumoRlDriveError, ValueError):
    """A network file is missing, unreadable or not a SUMO network."""


def networks_dir() -> Path:
    """The folder holding the bundled maps, in the installed package (``networks/`` in a
    checkout; ``$SUMO_RL_DRIVE_NETWORKS`` overrides it)."""
    env = os.environ.get("SUMO_RL_DRIVE_NETWORKS")
    if env:
        return Path(env)
    return data_dir("networks")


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


def check_network_file(path: Path) -> None:
    """Raise :class:`NetworkFileError` unless ``path`` is a readable SUMO network file.

    The file (gzip-compressed when it ends in ``.gz``) must be XML whose first element is
    ``<net>``, however long the comments before it; the message says which file and what is
    wrong (not found, not a file, a truncated or corrupt gzip, not XML, another root element).
    """
    if not path.exists():
        hint = ""
        if os.fspath(path) and "/" not in os.fspath(path) and not path.suffix:
            hint = f" (bundled maps: {', '.join(BUNDLED_MAPS)})"
        raise NetworkFileError(f"network file not found: {path}{hint}")
    if not path.is_file():
        raise NetworkFileError(f"network path is not a file: {path}")
    root = _first_element(path)
    if root != "net":
        raise NetworkFileError(
            f"{path} is not a SUMO network: expected a <net> root element, found <{root}>. "
            "Build one with netconvert (see networks/README.md)."
        )


def _first_element(path: Path) -> str:
    """The tag of the file's first XML element (streamed: only the head is read)."""
    try:
        opener = gzip.open if path.suffix == ".gz" else open
        with opener(path, "rb") as fh:
            for _, element in ElementTree.iterparse(fh, events=("start",)):
                return str(element.tag)
    except (EOFError, OSError, zlib.error) as exc:
        raise NetworkFileError(f"cannot read network file {path}: {_reason(exc)}") from None
    except ElementTree.ParseError as exc:
        raise NetworkFileError(f"{path} is not a SUMO network: not XML ({exc})") from None
    raise NetworkFileError(f"{path} is not a SUMO network: no XML element in it")


def _reason(exc: BaseException) -> str:
    if isinstance(exc, EOFError):
        return f"the file ends early (truncated?): {exc}"
    if isinstance(exc, gzip.BadGzipFile | zlib.error):
        return f"not a valid gzip file: {exc}"
    return str(exc)


MAX_SUMO_ERRORS = 3  # SUMO's first complaints quoted in a message


def sumo_complaint(args: Sequence[str], timeout: float = 120.0) -> str | None:
    """What SUMO itself says when it loads with ``args`` (its command line without the binary,
    e.g. ``["-n", "x.net.xml"]``): its first error lines, or None when it loads fine.

    libsumo writes SUMO's reasons to stderr only and raises "Process Error"; running the
    ``sumo`` binary on the same input captures them for the message.
    """
    from sumo_rl_drive.sim.sumo_home import sumo_binary

    extra = [] if "--no-step-log" in args else ["--no-step-log", "true"]
    extra += [] if "--end" in args else ["--end", "0"]
    try:
        done = subprocess.run(
            [str(sumo_binary("sumo")), *args, *extra],
            capture_output=True, text=True, timeout=timeout, check=False,
        )  # fmt: skip
    except (OSError, subprocess.TimeoutExpired) as exc:  # pragma: no cover - environment
        return f"(sumo could not be run to ask why: {exc})"
    errors = [
        line.strip().removeprefix("Error: ")
        for line in (done.stderr + done.stdout).splitlines()
        if line.startswith("Error:")
    ]
    if not errors:
        return None if done.returncode == 0 else f"sumo exited with code {done.returncode}"
    more = len(errors) - MAX_SUMO_ERRORS
    return "; ".join(errors[:MAX_SUMO_ERRORS]) + (f" (+{more} more)" if more > 0 else "")


# what sumolib raises on a broken network file (truncated, unknown ids, bad numbers)
READ_ERRORS: tuple[type[BaseException], ...] = (
    EOFError, OSError, ValueError, TypeError, KeyError, IndexError, AttributeError,
    zlib.error, xml.sax.SAXException,
)  # fmt: skip


def read_sumolib_net(path: Path, with_internal: bool = True) -> Any:
    """sumolib's ``Net`` of a network file checked by :func:`resolve_network`.

    Raises:
        NetworkFileError: the file cannot be read (SUMO's own reason where it has one).
    """
    import sumolib

    try:
        return sumolib.net.readNet(str(path), withInternal=with_internal)
    except READ_ERRORS as exc:
        raise unreadable_network(path, exc) from exc


def unreadable_network(path: Path, exc: BaseException) -> NetworkFileError:
    """The error for a network file that passed :func:`check_network_file` but cannot be read:
    SUMO's own reason when SUMO refuses it too, else what went wrong in reading it."""
    said = sumo_complaint(["-n", str(path)])
    reason = f"SUMO says: {said}" if said else f"{type(exc).__name__}: {exc}"
    return NetworkFileError(f"{path}: not a usable SUMO network: {reason}")
