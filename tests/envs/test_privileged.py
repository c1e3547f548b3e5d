"""The privileged observation (observation="privileged", privileged_observation()) on real
libsumo envs: the checkers, the space, and its values against the scene."""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import sumo_rl_drive  # noqa: F401  (registers the envs)
from sumo_rl_drive.baselines import make_baseline
from sumo_rl_drive.envs import ENVS
from sumo_rl_drive.envs.privileged import (
    GROUPS,
    PRIVILEGED_FEATURES,
    lane_points_ahead,
    privileged_groups,
)
from sumo_rl_drive.envs.scenario import load_scenario, scenario_path
from sumo_rl_drive.errors import ConfigError

PIXEL_TASKS = [
    "LaneKeepingPixels-v0",
    "CombinedControlPixels-v0",
    "AdaptiveCombinedControlPixels-v0",
    "ObstacleAvoidance-v0",
    "Navigation-v0",
    "AdaptiveNavigation-v0",
]
SIZES = {
    "LaneKeepingPixels-v0": 17,
    "CombinedControlPixels-v0": 18,
    "AdaptiveCombinedControlPixels-v0": 48,
    "ObstacleAvoidance-v0": 24,
    "Navigation-v0": 21,
    "AdaptiveNavigation-v0": 52,
    "LaneKeeping-v0": 17,
    "CruiseControl-v0": 18,
    "CombinedControl-v0": 18,
    "AdaptiveCruiseControl-v0": 48,
    "AdaptiveCombinedControl-v0": 48,
}


def _make(task: str, **kwargs: Any) -> gym.Env[Any, Any]:
    return gym.make(f"sumo_rl_drive/{task}", **kwargs)


@pytest.fixture
def closing() -> Iterator[list[gym.Env[Any, Any]]]:
    envs: list[gym.Env[Any, Any]] = []
    yield envs
    for env in envs:
        env.close()


def _rollout(env: gym.Env[Any, Any], task: str, steps: int, seed: int) -> Iterator[Any]:
    """Drive ``env`` with the task's baseline; yields (obs, info) after each step."""
    baseline = make_baseline(task)
    obs, info = env.reset(seed=seed)
    baseline.reset(env)
    yield obs, info
    for _ in range(steps):
        obs, _, terminated, truncated, info = env.step(baseline.act(env))
        yield obs, info
        if terminated or truncated:
            return


def _feature(env: gym.Env[Any, Any], obs: np.ndarray, name: str) -> float:
    return float(obs[env.unwrapped._privileged.names.index(name)])  # type: ignore[attr-defined]


def test_every_task_has_a_size_and_the_registry_is_complete() -> None:
    assert set(SIZES) == set(ENVS)
    for task, size in SIZES.items():
        groups = privileged_groups(load_scenario(scenario_path(task), check_network=False))
        names = [n for g in groups for n in GROUPS[g].names]
        assert len(names) == size == len(set(names)), task
        assert set(names) <= set(PRIVILEGED_FEATURES)
    for f in PRIVILEGED_FEATURES.values():
        assert math.isfinite(f.low) and math.isfinite(f.high) and f.low < f.high and f.unit


@pytest.mark.filterwarnings("error::UserWarning")  # bounded: no checker warning either
@pytest.mark.parametrize("task", PIXEL_TASKS)
def test_checkers_pass_with_the_privileged_observation(task: str, closing: list[Any]) -> None:
    env = _make(task, observation="privileged")
    closing.append(env)
    space = env.observation_space
    assert isinstance(space, gym.spaces.Box) and space.dtype == np.float32
    assert space.shape == (SIZES[task],)  # one step, never frame-stacked
    assert space == env.unwrapped.privileged_observation_space  # type: ignore[attr-defined]
    gym_check_env(env.unwrapped, skip_render_check=True)
    sb3_check_env(env, warn=True)


@pytest.mark.parametrize("task", PIXEL_TASKS)
def test_observation_in_space_and_as_the_state_says(task: str, closing: list[Any]) -> None:
    env = _make(task, observation="privileged")
    closing.append(env)
    u = env.unwrapped
    for obs, _ in _rollout(env, task, 120, seed=2):
        assert obs in env.observation_space
        np.testing.assert_array_equal(obs, u.privileged_observation())  # type: ignore[attr-defined]
        s = u.state  # type: ignore[attr-defined]
        assert _feature(env, obs, "offset") == pytest.approx(s.offset, abs=1e-6)
        assert _feature(env, obs, "heading_error") == pytest.approx(s.heading_error, abs=1e-6)
        assert _feature(env, obs, "velocity") == pytest.approx(s.speed_kmh, abs=1e-4)
        assert _feature(env, obs, "steer") == pytest.approx(s.controls.steer, abs=1e-6)
        # the lane-centre point at 0 m is the ego's foot on the lane centre
        _, y0, yaw0 = lane_points_ahead(u.road, s, (0.0,))[0]  # type: ignore[attr-defined]
        assert y0 == pytest.approx(-s.offset, abs=0.05)
        assert yaw0 == pytest.approx(-s.heading_error, abs=0.02)
        # and the points ahead drift away from it no faster than a lane bends
        assert abs(_feature(env, obs, "ahead_5_y") - y0) < 5.0 * 0.3 + 0.1
        if "front_distance" in u._privileged.names:  # type: ignore[attr-defined]
            assert _feature(env, obs, "front_distance") == pytest.approx(s.front_distance, 1e-6)
        if "target_velocity" in u._privileged.names:  # type: ignore[attr-defined]
            assert _feature(env, obs, "target_velocity") == pytest.approx(s.target_speed, 1e-6)


def test_front_gap_is_the_engines_leader_distance(closing: list[Any]) -> None:
    task = "AdaptiveCombinedControlPixels-v0"
    env = _make(task, observation="privileged")
    closing.append(env)
    u = env.unwrapped
    checked = 0
    for seed in range(6):
        for obs, _ in _rollout(env, task, 40, seed=seed):
            leader = u.report.leader  # type: ignore[attr-defined]
            if leader is not None and leader[1] < 100.0:
                assert _feature(env, obs, "front_distance") == pytest.approx(
                    max(leader[1], 0.0), abs=1e-4
                )
                rel = u.report.leader_speed * 3.6 - u.state.speed_kmh  # type: ignore[attr-defined]
                assert _feature(env, obs, "relative_velocity") == pytest.approx(rel, abs=1e-3)
                checked += 1
            else:
                assert _feature(env, obs, "front_distance") == 100.0
                assert _feature(env, obs, "relative_velocity") == 0.0
        if checked >= 20:
            break
    assert checked >= 20  # a front vehicle was there


def test_neighbours_are_the_nearest_vehicles_in_the_ego_frame(closing: list[Any]) -> None:
    task = "AdaptiveNavigation-v0"
    env = _make(task, observation="privileged")
    closing.append(env)
    u = env.unwrapped
    seen = 0
    for obs, _ in _rollout(env, task, 100, seed=0):
        scene = u.state.scene  # type: ignore[attr-defined]
        ego = scene.ego
        n = len(scene.yaws)
        present = [_feature(env, obs, f"n{i}_present") for i in range(4)]
        assert present == [1.0] * min(n, 4) + [0.0] * (4 - min(n, 4))
        if n == 0:
            continue
        seen += 1
        d = np.hypot(scene.centres[:, 0] - ego.x, scene.centres[:, 1] - ego.y)
        j = int(np.argmin(d))
        x, y = _feature(env, obs, "n0_x"), _feature(env, obs, "n0_y")
        assert math.hypot(x, y) == pytest.approx(d[j], abs=1e-3)
        # ego frame: rotate back into the world frame
        c, s = math.cos(ego.yaw), math.sin(ego.yaw)
        assert ego.x + c * x - s * y == pytest.approx(scene.centres[j, 0], abs=1e-3)
        assert ego.y + s * x + c * y == pytest.approx(scene.centres[j, 1], abs=1e-3)
        assert _feature(env, obs, "n0_length") == pytest.approx(scene.lengths[j], abs=1e-5)
        ranges = [math.hypot(_feature(env, obs, f"n{i}_x"), _feature(env, obs, f"n{i}_y"))
                  for i in range(min(n, 4))]  # fmt: skip
        assert ranges == sorted(ranges)
        assert -1.0 <= _feature(env, obs, "right_of_way") <= 1.0
    assert seen > 0


def test_obstacle_as_placed(closing: list[Any]) -> None:
    task = "ObstacleAvoidance-v0"
    env = _make(task, observation="privileged")
    closing.append(env)
    u = env.unwrapped
    seen = 0
    for obs, _ in _rollout(env, task, 300, seed=1):
        s = u.state  # type: ignore[attr-defined]
        if not s.obstacles:
            assert _feature(env, obs, "obstacle_present") == 0.0
            assert _feature(env, obs, "obstacle_x") == 100.0
            continue
        seen += 1
        (ob,) = s.obstacles  # one at a time
        ego = s.scene.ego
        x, y = _feature(env, obs, "obstacle_x"), _feature(env, obs, "obstacle_y")
        assert _feature(env, obs, "obstacle_present") == 1.0
        c, sn = math.cos(ego.yaw), math.sin(ego.yaw)
        dx, dy = ob.x - ego.x, ob.y - ego.y
        assert x == pytest.approx(min(c * dx + sn * dy, 100.0), abs=1e-3)  # capped at 100 m
        assert y == pytest.approx(-sn * dx + c * dy, abs=1e-3)
        # the obstacle is a vehicle of the scene at that very place
        k = [i for i, flag in enumerate(s.scene.obstacle) if flag]
        if k:
            assert s.scene.centres[k[0]] == pytest.approx([ob.x, ob.y], abs=0.05)
        assert -20.0 <= x <= 100.0
        lanes = u.road.lanes  # type: ignore[attr-defined]
        assert _feature(env, obs, "obstacle_lane") == lanes[ob.lane].index - lanes[s.lane].index
        # along the road: an arc a little longer than the chord (the curves are wide), and
        # the obstacle's position on its lane minus the ego's when both are on one road
        along = _feature(env, obs, "obstacle_distance")
        straight = math.hypot(dx, dy)
        assert abs(x) - 1.0 <= abs(along) <= straight * 1.05 + 0.5
        if lanes[ob.lane].road == lanes[s.lane].road:
            ob_s = u.road.project(ob.lane, ob.x, ob.y).s  # type: ignore[attr-defined]
            assert along == pytest.approx(min(ob_s - s.lane_s, 100.0), abs=1e-3)
    assert seen > 0, "no obstacle appeared"


def test_lane_ahead_follows_the_route(closing: list[Any]) -> None:
    """The route point 10 m ahead is where the baseline (which follows the route) drives."""
    task = "Navigation-v0"
    env = _make(task, observation="privileged")
    closing.append(env)
    u = env.unwrapped
    predicted, path = [], []
    for _step in _rollout(env, task, 250, seed=1):  # seed 1 turns where lanes go straight on
        box = u.state.scene.ego  # type: ignore[attr-defined]
        c, s = math.cos(box.yaw), math.sin(box.yaw)
        ((x, y, _),) = lane_points_ahead(u.road, u.state, (10.0,))  # type: ignore[attr-defined]
        predicted.append((box.x + c * x - s * y, box.y + s * x + c * y))
        path.append((box.x, box.y))
    travelled = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(np.array(path), axis=0).T))])
    errors = []
    for i, p in enumerate(predicted):
        j = int(np.searchsorted(travelled, travelled[i] + 10.0))
        if j < len(path):
            errors.append(math.dist(p, path[j]))
    assert len(errors) > 50
    assert np.median(errors) < 1.0 and max(errors) < 2.0  # lane-following: 9 m off at the turn


@pytest.mark.parametrize("task", ["LaneKeepingPixels-v0", "AdaptiveNavigation-v0"])
def test_teacher_view_equals_the_privileged_env(task: str, closing: list[Any]) -> None:
    pixels, vector = _make(task), _make(task, observation="privileged")
    closing += [pixels, vector]
    assert isinstance(pixels.observation_space, gym.spaces.Dict)
    baseline = make_baseline(task)
    obs_p, _ = pixels.reset(seed=4)
    obs_v, _ = vector.reset(seed=4)
    baseline.reset(pixels)
    for _ in range(60):
        teacher = pixels.unwrapped.privileged_observation()  # type: ignore[attr-defined]
        np.testing.assert_array_equal(teacher, obs_v)
        action = baseline.act(pixels)
        obs_p, _, term_p, trunc_p, _ = pixels.step(action)
        assert set(obs_p) == {"image", "vector"}  # the pixel env's own observation kept
        obs_v, _, term_v, trunc_v, _ = vector.step(action)
        assert (term_p, trunc_p) == (term_v, trunc_v)
        if term_p or trunc_p:
            break


def test_bad_observation_value_is_refused() -> None:
    with pytest.raises(ConfigError, match="'default', 'privileged'"):
        _make("LaneKeepingPixels-v0", observation="pixels")
    with pytest.raises(ConfigError):
        _make("Navigation-v0", observation=None)


def test_privileged_observation_needs_a_reset(closing: list[Any]) -> None:
    from sumo_rl_drive.envs.errors import ResetNeededError

    env = _make("LaneKeepingPixels-v0")
    closing.append(env)
    with pytest.raises(ResetNeededError):
        env.unwrapped.privileged_observation()  # type: ignore[attr-defined]
