"""A task's baseline controller over fixed seeds, with its failures sorted out: successes,
timeouts, leaving the road, red lights run, and collisions split into "hit while standing",
"our car's fault" and "other" by SUMO's right of way at the junction
(:mod:`sumo_rl_drive.sim.junctions`).

    python -m sumo_rl_drive.baselines.evaluate AdaptiveNavigation-v0 --episodes 50 --json out.json
    python -m sumo_rl_drive.baselines.evaluate AdaptiveNavigation-v0 \
        --scenario AdaptiveNavigation-lights

Episode i runs with ``reset(seed=first_seed + i)``. The junction view is followed by this
script itself, beside the env (read-only libsumo calls on the env's own simulation, so it runs
in this process), so that builds without ``info["collision_fault"]`` are judged alike.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym

from sumo_rl_drive.sim.junctions import JunctionLogic, JunctionWatch, collision_fault

STANDING_KMH = 0.5  # the ego stands below this [km/h]
OUTCOMES = ("success", "hit while standing", "our car's fault", "other collision", "red light",
            "off road", "truncated")  # fmt: skip


@dataclass(frozen=True)
class Episode:
    """One episode's end."""

    seed: int
    steps: int
    outcome: str  # one of OUTCOMES
    reward: float
    collided_with: str | None
    speed_kmh: float  # the ego's at the end
    lane: str  # the ego's at the end
    fault: str | None  # "ego", "other", "unclear" on a collision with a vehicle
    red_lights: int = 0  # junctions entered on red


def classify(collision: str, speed_kmh: float, fault: str | None, success: bool,
             truncated: bool, red_light: bool = False) -> str:  # fmt: skip
    """The outcome of an episode from its last step."""
    if success:
        return "success"
    if red_light and collision == "none" and not truncated:
        return "red light"
    if collision == "vehicle":
        if fault == "ego":
            return "our car's fault"
        return "hit while standing" if speed_kmh < STANDING_KMH else "other collision"
    if collision != "none" or not truncated:
        return "off road"  # off the road, too far from the lane, an obstacle
    return "truncated"


def run(task: str, seeds: Sequence[int], scenario: str | None = None) -> list[Episode]:
    """The task's baseline on one episode per seed (in this process); ``scenario``: a
    scenario file or bundled variant replacing the task's own."""
    from sumo_rl_drive.baselines import make_baseline
    from sumo_rl_drive.envs import env_id

    kwargs: dict[str, Any] = {"scenario": scenario} if scenario is not None else {}
    env = gym.make(env_id(task), sim_isolation="inprocess", **kwargs)
    baseline = make_baseline(task)
    from sumo_rl_drive.envs.core import DrivingEnv

    core = env.unwrapped
    assert isinstance(core, DrivingEnv), type(core)
    out = []
    try:
        for seed in seeds:
            env.reset(seed=seed)
            baseline.reset(env)
            assert core.session is not None  # started by reset
            engine = core.session.local_engine
            watch = JunctionWatch(JunctionLogic.read(core.net_path), "ego")
            twin = "ego" in engine.api.vehicle.getIDList()
            view, steps, total, reds, red = None, 0, 0.0, 0, False
            while True:
                _, reward, terminated, truncated, info = env.step(baseline.act(env))
                steps += 1
                total += float(reward)
                reds += int(info["red_light"] and not red)
                red = bool(info["red_light"])
                if twin and "ego" in engine.api.vehicle.getIDList():
                    view = watch.update(engine.api)
                if terminated or truncated:
                    break
            other = info["collided_with"] if info["collision"] == "vehicle" else None
            fault = None
            if other is not None:
                veh = engine.api.vehicle
                other_speed = float(veh.getSpeed(other)) if other in veh.getIDList() else None
                fault = collision_fault(view, other, info["speed"] / 3.6, other_speed)
            outcome = classify(
                info["collision"], info["speed"], fault, bool(info["is_success"]), truncated, red
            )
            out.append(
                Episode(
                    seed, steps, outcome, total, other, info["speed"], info["lane"], fault, reds
                )
            )
    finally:
        env.close()
    return out


def summary(episodes: Sequence[Episode]) -> dict[str, Any]:
    """Counts and rates of the outcomes."""
    n = len(episodes)
    counts = Counter(e.outcome for e in episodes)
    steps = sum(e.steps for e in episodes)
    return {
        "episodes": n,
        "success_rate": counts["success"] / n if n else 0.0,
        "counts": {k: counts.get(k, 0) for k in OUTCOMES},
        "reward_per_step": sum(e.reward for e in episodes) / steps if steps else 0.0,
        "red_lights": sum(e.red_lights for e in episodes),
    }


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        prog="python -m sumo_rl_drive.baselines.evaluate",
        description="a task's baseline over fixed seeds, collisions sorted by right of way",
    )
    p.add_argument("task", help="e.g. AdaptiveNavigation-v0")
    p.add_argument("--episodes", type=int, default=50)
    p.add_argument("--first-seed", type=int, default=0)
    p.add_argument("--json", type=Path, help="write the episodes and the summary here")
    p.add_argument("--scenario", help="a scenario file or bundled variant replacing the task's")
    args = p.parse_args(argv)
    seeds = range(args.first_seed, args.first_seed + args.episodes)
    episodes = run(args.task, seeds, args.scenario)
    for e in episodes:
        if e.outcome != "success":
            print(f"seed {e.seed}: {e.outcome} after {e.steps} steps on {e.lane} "
                  f"({e.speed_kmh:.1f} km/h, with {e.collided_with}, fault {e.fault})")  # fmt: skip
    s = summary(episodes)
    print(f"{args.task}, seeds {seeds.start}-{seeds.stop - 1}: success {s['success_rate']:.0%}, "
          f"reward/step {s['reward_per_step']:.3f}, red lights run {s['red_lights']}")  # fmt: skip
    for k in OUTCOMES:
        print(f"  {k}: {s['counts'][k]}")
    if args.json:
        args.json.write_text(
            json.dumps({"summary": s, "episodes": [asdict(e) for e in episodes]}, indent=1)
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
