"""Compile the numba kernels ahead of time: every task made and stepped with random actions, and
the drivable-area test run once on its map (random steps seldom reach a road's edge), so that
numba's disk cache holds each kernel for the argument types the envs pass.

``python -m sumo_rl_drive.tools.warmup`` is what the Docker image runs while it is built (with
``NUMBA_CACHE_DIR`` set), so that no container, and no worker process of one, compiles them
again. Elsewhere the first env of a process compiles them once and the cache keeps them.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Sequence

import numpy as np


def warm_up(steps: int = 20, seed: int = 0) -> dict[str, float]:
    """Make every task, reset it with ``seed`` and take ``steps`` random actions.

    Returns:
        The wall-clock time per task [s] (the first includes compiling, or loading, the kernels).
    """
    import gymnasium as gym

    from sumo_rl_drive.envs import ENVS, NAMESPACE, register_envs

    register_envs()
    times: dict[str, float] = {}
    for task in ENVS:
        start = time.perf_counter()
        env = gym.make(f"{NAMESPACE}/{task}")
        try:
            env.reset(seed=seed)
            env.action_space.seed(seed)
            for _ in range(steps):
                _, _, terminated, truncated, _ = env.step(env.action_space.sample())
                if terminated or truncated:
                    env.reset()
            road = env.unwrapped.road  # type: ignore[attr-defined]
            lane = next(iter(road.lanes.values()))
            road.on_road(np.asarray(lane.shape[:1, :2]), float(lane.shape[0, 2]))
        finally:
            env.close()
        times[task] = time.perf_counter() - start
    return times


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m sumo_rl_drive.tools.warmup", description=__doc__
    )
    parser.add_argument("--steps", type=int, default=20, help="random actions per task")
    args = parser.parse_args(argv)
    for task, seconds in warm_up(args.steps).items():
        print(f"{task}: {seconds:.2f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
