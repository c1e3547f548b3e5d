"""What made a run: versions of the package and its engines, the code's git commit, the machine."""

from __future__ import annotations

import os
import platform
import subprocess
import sys
import time
from importlib import metadata
from pathlib import Path
from typing import Any

_DISTRIBUTIONS = {
    "sumo_rl_drive": "sumo-rl-drive",
    "libsumo": "libsumo",
    "eclipse_sumo": "eclipse-sumo",
    "torch": "torch",
    "stable_baselines3": "stable-baselines3",
    "sb3_contrib": "sb3-contrib",
    "gymnasium": "gymnasium",
    "numpy": "numpy",
}


def installed_version(distribution: str) -> str | None:
    """The installed version of ``distribution``, or None where it is not installed."""
    try:
        return metadata.version(distribution)
    except metadata.PackageNotFoundError:
        return None


def git_commit(path: Path | None = None) -> dict[str, Any] | None:
    """The commit of the checkout holding the package (and whether it has local changes), or
    ``None`` where the package is not in a git checkout (an installed wheel)."""
    here = path or Path(__file__).resolve().parents[2]
    if not (here / ".git").exists():
        return None
    try:
        commit = subprocess.run(
            ["git", "-C", str(here), "rev-parse", "HEAD"],
            capture_output=True, text=True, timeout=10, check=True,
        ).stdout.strip()  # fmt: skip
        status = subprocess.run(
            ["git", "-C", str(here), "status", "--porcelain", "--untracked-files=no"],
            capture_output=True, text=True, timeout=10, check=True,
        ).stdout  # fmt: skip
    except (OSError, subprocess.SubprocessError):
        return None
    return {"commit": commit, "dirty": bool(status.strip())}


def cpu_model() -> str:
    """The CPU's model name, with its family and model numbers where ``/proc/cpuinfo`` has
    them ("AMD EPYC (family 25, model 17)"; elsewhere what :mod:`platform` says): torch's
    kernels differ between CPU types, so a learning result names the CPU it came from."""
    fields: dict[str, str] = {}
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            key, _, value = line.partition(":")
            key = key.strip()
            if key in ("model name", "cpu family", "model") and key not in fields:
                fields[key] = value.strip()
            if not line.strip() and fields:
                break
    except OSError:
        pass
    if "model name" not in fields:
        return platform.processor() or platform.machine()
    if "cpu family" in fields and "model" in fields:
        return f"{fields['model name']} (family {fields['cpu family']}, model {fields['model']})"
    return fields["model name"]


def versions() -> dict[str, Any]:
    """Versions and machine of this process, for ``versions.json``."""
    import libsumo

    return {
        "started": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        "packages": {key: installed_version(dist) for key, dist in _DISTRIBUTIONS.items()},
        "sumo": libsumo.getVersion()[1] if hasattr(libsumo, "getVersion") else None,
        "git": git_commit(),
        "python": sys.version.split()[0],
        "platform": platform.platform(),
        "machine": platform.machine(),
        "cpu": cpu_model(),
        "processor_count": os.cpu_count(),
    }


__all__ = ["cpu_model", "git_commit", "installed_version", "versions"]
