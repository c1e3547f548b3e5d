"""PettingZoo's own checks on both multi-agent tasks: the parallel API, the AEC API (through
``parallel_to_aec``), seeding (two envs, same seed, same episode) and rendering."""

from __future__ import annotations

import functools
import warnings
from typing import Any

import numpy as np
import pytest
from pettingzoo.test import api_test, parallel_api_test, parallel_seed_test, render_test, seed_test

from sumo_rl_drive.multiagent import env as aec_env
from sumo_rl_drive.multiagent import parallel_env

ACC = "MultiAgentAdaptiveCombinedControl-v0"
NAV = "MultiAgentAdaptiveNavigation-v0"
CASES = [(ACC, 3), (NAV, 2)]


@pytest.mark.parametrize(("task", "n"), CASES)
def test_parallel_api(task: str, n: int) -> None:
    env = parallel_env(task, n_agents=n)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # PettingZoo reports API slips as warnings
        parallel_api_test(env, num_cycles=300)
    env.close()


@pytest.mark.parametrize(("task", "n"), CASES)
def test_aec_api(task: str, n: int) -> None:
    env = aec_env(task, n_agents=n)
    api_test(env, num_cycles=100)
    env.close()


@pytest.mark.parametrize(("task", "n"), CASES)
def test_parallel_seed(task: str, n: int) -> None:
    parallel_seed_test(functools.partial(parallel_env, task, n), num_cycles=200)


@pytest.mark.parametrize(("task", "n"), CASES)
def test_aec_seed(task: str, n: int) -> None:
    seed_test(functools.partial(aec_env, task, n), num_cycles=100)


def _renderable(task: str, n: int, render_mode: str | None = None) -> Any:
    # render_test first builds an env with render_mode="human" only to read the render modes
    # of its metadata; ours has no window, so that one is built without a render mode
    return aec_env(task, n, render_mode=None if render_mode == "human" else render_mode)


@pytest.mark.parametrize(("task", "n"), CASES)
def test_render(task: str, n: int) -> None:
    render_test(functools.partial(_renderable, task, n))


def test_the_frame_shows_every_car_in_the_ego_colour() -> None:
    env = parallel_env(ACC, n_agents=4, render_mode="rgb_array")
    env.reset(seed=3, options={"spawns": [0, 1, 2, 3]})  # four neighbouring points, 3 lanes
    frame = env.render()
    assert frame is not None and frame.shape == (480, 480, 3) and frame.dtype == np.uint8
    from sumo_rl_drive.render import RGB

    ego = np.all(frame == np.array(RGB.ego, dtype=np.uint8), axis=2)
    assert ego.sum() > 4 * 4  # four cars' bodies, some pixels each
    one = parallel_env(ACC, n_agents=1, render_mode="rgb_array")
    one.reset(seed=3, options={"spawns": [0]})
    single = np.all(one.render() == np.array(RGB.ego, dtype=np.uint8), axis=2)
    assert single.sum() > 0
    env.close()
    one.close()
