"""Running a red light on rural_junctions_lights: the episode ends as a failure (or, with
``terminate_on_red_light: false``, only ``info`` says so); the navigation baseline obeys the
lights; the bundled variant loads by name (real SUMO)."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
import pytest

from sumo_rl_drive.baselines.evaluate import run, summary
from sumo_rl_drive.baselines.tasks import NavigationBaseline
from sumo_rl_drive.envs.scenario import ScenarioError, load_scenario, scenario_file, variant_names
from sumo_rl_drive.render.palette import GRAY

TASK = "sumo_rl_drive/AdaptiveNavigation-v0"
VARIANT = "AdaptiveNavigation-lights"
RUNS_RED = 6  # a seed whose route meets a red light early (found by driving through it)


class _Reckless(NavigationBaseline):
    """The navigation baseline blind to junctions and lights: it drives through red."""

    def _stop_line(self, e: Any, speed: float) -> float | None:
        return None

    def _signal_stop(self, e: Any, speed: float) -> float | None:
        return None


def _drive(env: Any, seed: int) -> tuple[int, bool, dict[str, Any], list[np.ndarray]]:
    """Drive recklessly until the first red light or the end: (steps, terminated, info, the
    observations before it)."""
    obs, _ = env.reset(seed=seed)
    driver = _Reckless()
    driver.reset(env)
    seen = [obs["image"] if isinstance(obs, dict) else obs]
    for step in range(1, 3001):
        obs, _, terminated, truncated, info = env.step(driver.act(env))
        seen.append(obs["image"] if isinstance(obs, dict) else obs)
        if info["red_light"] or terminated or truncated:
            return step, terminated, info, seen
    raise AssertionError("no end")


def test_the_variant_loads_by_name_and_a_wrong_name_lists_the_variants() -> None:
    assert VARIANT in variant_names()
    config = load_scenario(scenario_file(VARIANT))
    assert config.network == "rural_junctions_lights" and config.terminate_on_red_light
    with pytest.raises(ScenarioError, match="AdaptiveNavigation-lights"):
        scenario_file("AdaptiveNavigation-light")


def test_running_a_red_light_ends_the_episode_as_a_failure() -> None:
    env = gym.make(TASK, scenario=VARIANT)
    try:
        steps, terminated, info, seen = _drive(env, RUNS_RED)
        assert info["red_light"] and terminated and not info["is_success"]
        assert info["collision"] == "none" and steps < 3000
        # the red bar was in the image before it crossed
        assert any((frame == GRAY.signal_red).any() for frame in seen[-30:])
    finally:
        env.close()


def test_with_termination_off_only_info_says_so() -> None:
    config = load_scenario(scenario_file(VARIANT))
    config = config.model_copy(update={"terminate_on_red_light": False})
    env = gym.make(TASK, config=config)
    try:
        _, terminated, info, _ = _drive(env, RUNS_RED)
        assert info["red_light"] and not terminated
    finally:
        env.close()


def test_the_navigation_baseline_obeys_the_lights() -> None:
    episodes = run("AdaptiveNavigation-v0", [0, 1, 2], scenario=VARIANT)
    assert [e.outcome for e in episodes] == ["success"] * 3
    assert summary(episodes)["red_lights"] == 0


@pytest.mark.slow
def test_the_navigation_baseline_over_50_seeds_with_lights() -> None:
    """The issue's bar: success >= 90 % over 50 seeds, no red light run (measured: 98 %, 0)."""
    s = summary(run("AdaptiveNavigation-v0", range(50), scenario=VARIANT))
    assert s["success_rate"] >= 0.9 and s["red_lights"] == 0, s
