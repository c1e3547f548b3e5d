"""``python -m sumo_rl_drive.tools.warmup`` fills numba's disk cache with every kernel the envs
use, and a later process (a container of the Docker image, a worker) loads them all and compiles
none."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from tests.helpers import REPO

KERNELS = ("_integrate", "_nearest_loop", "_within_loop", "_box_corners")


def _warm_up(cache: Path) -> list[str]:
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache), NUMBA_DEBUG_CACHE="1")
    env.pop("SUMO_RL_DRIVE_JIT", None)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(REPO), env.get("PYTHONPATH", "")) if p)
    done = subprocess.run(
        [sys.executable, "-m", "sumo_rl_drive.tools.warmup", "--steps", "3"],
        env=env, capture_output=True, text=True, timeout=300, check=True,
    )  # fmt: skip
    assert "LaneKeeping-v0: " in done.stdout
    return [line for line in done.stdout.splitlines() if line.startswith("[cache]")]


def _kernels(lines: list[str], what: str) -> set[str]:
    return {k for line in lines if line.startswith(f"[cache] {what}") for k in KERNELS if k in line}


def test_warm_up_compiles_every_kernel_once(tmp_path: Path) -> None:
    first = _warm_up(tmp_path / "numba")
    assert _kernels(first, "data saved") == set(KERNELS)
    again = _warm_up(tmp_path / "numba")
    assert _kernels(again, "data saved") == set()
    assert _kernels(again, "data loaded") == set(KERNELS)
