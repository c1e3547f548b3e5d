"""Every task's reference controller reaches its documented figures (README) on a few
fixed-seed episodes: proof each task is well posed."""

from __future__ import annotations

import pytest

from sumo_rl_drive.baselines import BASELINES
from sumo_rl_drive.experiments.evaluation import evaluate_baseline

SEEDS = (0, 1, 2)

# task -> (minimum reward per step, maximum termination rate, minimum success rate)
FIGURES = {
    "CruiseControl-v0": (0.78, 0.0, 0.0),
    "AdaptiveCruiseControl-v0": (0.72, 0.0, 0.0),
    "LaneKeeping-v0": (0.85, 0.0, 0.0),
    "LaneKeepingPixels-v0": (0.85, 0.0, 0.0),
    "CombinedControl-v0": (0.85, 0.0, 0.0),
    "CombinedControlPixels-v0": (0.85, 0.0, 0.0),
    "AdaptiveCombinedControl-v0": (0.78, 0.0, 0.0),
    "AdaptiveCombinedControlPixels-v0": (0.78, 0.0, 0.0),
    "ObstacleAvoidance-v0": (0.85, 0.0, 0.0),
    "Navigation-v0": (0.65, 0.0, 1.0),
    "AdaptiveNavigation-v0": (0.58, 0.0, 1.0),
}


def test_every_task_has_a_baseline() -> None:
    assert set(FIGURES) == set(BASELINES)


@pytest.mark.parametrize("task", sorted(FIGURES))
def test_baseline_figures(task: str) -> None:
    reward, max_term, min_success = FIGURES[task]
    r = evaluate_baseline(task, SEEDS)
    print(f"{task}: {r.mean_reward_per_step:.3f} reward/step, termination {r.termination_rate:.0%}"
          f", success {r.success_rate:.0%}, lengths {r.lengths}")  # fmt: skip
    assert r.mean_reward_per_step >= reward
    assert r.termination_rate <= max_term + 1e-9
    assert r.success_rate >= min_success - 1e-9


def test_the_obstacle_baseline_limited_to_its_view_still_avoids_every_obstacle() -> None:
    """A DAgger teacher for the pixel student reacts only to what the image shows: limited to
    OA's 50 m view it changes lanes from 45 m, and no episode ends early (28 m, as a 30 m
    view would allow, ended all 10 of a measurement)."""
    import gymnasium as gym

    from sumo_rl_drive.baselines import make_baseline
    from sumo_rl_drive.baselines.tasks import ObstacleAvoidanceBaseline
    from sumo_rl_drive.envs import env_id

    env = gym.make(env_id("ObstacleAvoidance-v0"))
    try:
        baseline = make_baseline("ObstacleAvoidance-v0")
        assert isinstance(baseline, ObstacleAvoidanceBaseline)
        assert baseline.trigger == ObstacleAvoidanceBaseline.TRIGGER
        baseline.limit_to_view(env.unwrapped.config.view.ahead)
        assert baseline.trigger == env.unwrapped.config.view.ahead - baseline.VIEW_MARGIN == 45.0
        changes = 0
        for seed in SEEDS:
            env.reset(seed=seed)
            baseline.reset(env)
            for _ in range(1500):
                _, _, terminated, truncated, info = env.step(baseline.act(env))
                assert not terminated, (seed, info)
                changes += info.get("lane_change", "none") != "none"
                if truncated:
                    break
        assert changes > 0  # obstacles came, and it went round them
    finally:
        env.close()
