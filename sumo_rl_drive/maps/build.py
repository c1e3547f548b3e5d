"""Build the bundled maps from their SUMO plain-XML sources with netconvert."""

from __future__ import annotations

import os
import re
import subprocess
from pathlib import Path

from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.sim.netfile import BUNDLED_MAPS, networks_dir
from sumo_rl_drive.sim.sumo_home import ensure_sumo_home_env, sumo_binary


class MapBuildError(SumoRlDriveError, RuntimeError):
    """netconvert failed on a map's sources."""


def build_map(
    name: str | Path, output_dir: Path | None = None, source_dir: Path | None = None
) -> Path:
    """Run netconvert on ``<source_dir>/<name>.netccfg``; returns the written ``.net.xml``.

    Args:
        name: map name, e.g. ``"highway_eight"`` (a folder of ``networks/``), or a map folder
            (a :class:`~pathlib.Path` or a string with a ``/``: ``networks/town`` holds
            ``town.netccfg``, as ``sumo-rl-drive networks import`` writes it).
        output_dir: where to write ``<name>.net.xml`` (default: next to the sources).
        source_dir: folder holding the plain XML and the ``.netccfg`` (default: the bundled one).
    """
    if isinstance(name, Path) or "/" in name or os.sep in name:
        source_dir, name = Path(name), Path(name).name
    src = source_dir or networks_dir() / name
    cfg = src / f"{name}.netccfg"
    if not cfg.is_file():
        known = ", ".join(BUNDLED_MAPS)
        raise MapBuildError(f"no netconvert configuration {cfg} (bundled maps: {known})")
    out = (output_dir or src) / f"{name}.net.xml"
    out.parent.mkdir(parents=True, exist_ok=True)
    ensure_sumo_home_env()
    cmd = [str(sumo_binary("netconvert")), "-c", cfg.name, "--output-file", str(out.resolve())]
    proc = subprocess.run(cmd, cwd=src, capture_output=True, text=True, check=False)
    if proc.returncode != 0 or not out.is_file():
        raise MapBuildError(
            f"netconvert failed on {cfg} (exit {proc.returncode}):\n{proc.stderr.strip()}"
        )
    return out


def build_maps(names: tuple[str, ...] = BUNDLED_MAPS, output_dir: Path | None = None) -> list[Path]:
    """Build several bundled maps; returns the written network files."""
    return [build_map(n, output_dir) for n in names]


_COMMENT = re.compile(r"<!--.*?-->", re.S)


def normalized_net_xml(path: Path) -> str:
    """A network file's text without comments (netconvert's header holds a date and paths)."""
    return _COMMENT.sub("", path.read_text()).strip()
