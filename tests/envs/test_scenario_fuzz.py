"""Fuzzing scenario files (hypothesis): valid YAML mutated with wrong types, out-of-range
numbers, unknown keys, missing keys and sections borrowed from other tasks. Loading either
succeeds and the env then runs a few steps, or raises ScenarioError naming the file: nothing
loads and fails later."""

from __future__ import annotations

import copy
import math
import tempfile
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

import sumo_rl_drive  # noqa: F401  (registers the envs)
from sumo_rl_drive.envs.scenario import ScenarioError, load_scenario, scenario_path
from sumo_rl_drive.sim.errors import RouteNotFoundError

TASKS = (
    "LaneKeeping-v0",
    "CruiseControl-v0",
    "AdaptiveCruiseControl-v0",
    "CombinedControl-v0",
    "ObstacleAvoidance-v0",
    "Navigation-v0",
)
ALL = (*TASKS, "AdaptiveCombinedControl-v0", "AdaptiveNavigation-v0", "LaneKeepingPixels-v0")
BASE: dict[str, dict[str, Any]] = {t: yaml.safe_load(scenario_path(t).read_text()) for t in ALL}
STEPS = 5

ODD = st.sampled_from(
    [None, True, False, "", "text", [], {}, [1.0], [1, 2, 3], {"a": 1}, -1, 0, 1, 0.5, -0.5]
)
NUMBERS = st.sampled_from(
    [math.nan, math.inf, -math.inf, -1e9, -1.0, -1e-9, 0.0, 1e-9, 0.1, 1.0, 7.0, 99.0, 1e4, 1e9]
)
VALUES = (
    ODD
    | NUMBERS
    | st.integers(-(10**6), 10**6)
    | st.floats(-1e4, 1e4)
    | st.text("abcdefghij_-. ", max_size=8)
    | st.lists(NUMBERS | st.floats(-200, 200), min_size=0, max_size=3)
)
FACTORS = st.sampled_from([-1.0, 0.0, 0.5, 0.9, 1.1, 2.0, 10.0, 1000.0])
# mutation kinds, repeated by weight: mostly numbers moved (most of those still load and run),
# then wrong values and types, deleted and unknown keys, sections of other tasks
KINDS = ["scale"] * 6 + ["number"] * 3 + ["replace"] * 2 + ["delete", "add"] + ["borrow"] * 2


def _paths(node: Any, prefix: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    out = [prefix] if prefix else []
    if isinstance(node, dict):
        for k, v in node.items():
            out += _paths(v, (*prefix, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += _paths(v, (*prefix, i))
    return out


def _parent(data: Any, path: tuple[Any, ...]) -> Any:
    for part in path[:-1]:
        data = data[part]
    return data


def _mutate(data: dict[str, Any], draw: st.DataObject, task: str) -> list[str]:
    """Apply one mutation in place; returns what was done (for the failure report)."""
    kind = draw.draw(st.sampled_from(KINDS))
    paths = _paths(data)
    if kind == "borrow":  # a section of another task's file, e.g. traffic or navigation
        other = BASE[draw.draw(st.sampled_from([t for t in ALL if t != task]))]
        key = draw.draw(st.sampled_from(sorted(other)))
        data[key] = copy.deepcopy(other[key])
        return [f"borrow {key}={other[key]!r}"]
    if kind == "add":
        dicts = [()] + [p for p in paths if isinstance(_get(data, p), dict)]
        where = draw.draw(st.sampled_from(dicts))
        key = draw.draw(st.text("abcdefghijklmnopqrstuvwxyz_", min_size=1, max_size=10))
        value = draw.draw(VALUES)
        (_get(data, where) if where else data)[key] = value
        return [f"add {where}+{key}={value!r}"]
    path = draw.draw(st.sampled_from(paths))
    parent = _parent(data, path)
    if kind == "delete":
        del parent[path[-1]]
        return [f"delete {path}"]
    if kind == "number":
        value = draw.draw(NUMBERS | st.floats(-1e3, 1e3) | st.integers(-100, 10**4))
        parent[path[-1]] = value
        return [f"number {path}={value!r}"]
    if kind == "scale":
        old = parent[path[-1]]
        if isinstance(old, bool) or not isinstance(old, int | float):
            return []
        factor = draw.draw(FACTORS)
        parent[path[-1]] = type(old)(old * factor) if math.isfinite(old * factor) else old
        return [f"scale {path} x{factor}"]
    value = draw.draw(VALUES)
    parent[path[-1]] = value
    return [f"replace {path}={value!r}"]


def _get(data: Any, path: tuple[Any, ...]) -> Any:
    for part in path:
        data = data[part]
    return data


def _run(task: str, path: Path) -> None:
    env = gym.make(f"sumo_rl_drive/{task}", scenario=str(path))
    try:
        env.reset(seed=0)
        env.action_space.seed(0)
        for _ in range(STEPS):
            obs, reward, term, trunc, _ = env.step(env.action_space.sample())
            assert math.isfinite(reward), reward
            assert all(np.isfinite(v).all() for v in _arrays(obs)), obs
            if term or trunc:
                env.reset()
    finally:
        env.close()


def _arrays(obs: Any) -> list[np.ndarray]:
    return [
        np.asarray(v, dtype=np.float64) for v in (obs.values() if isinstance(obs, dict) else [obs])
    ]


@settings(max_examples=60, deadline=None, database=None)
@given(draw=st.data(), task=st.sampled_from(TASKS), n=st.integers(1, 3))
def test_a_mutated_scenario_loads_and_runs_or_is_refused_naming_the_file(
    draw: st.DataObject, task: str, n: int
) -> None:
    data = copy.deepcopy(BASE[task])
    done: list[str] = []
    for _ in range(n):
        done += _mutate(data, draw, task)
    draw.draw(st.just(done), label="mutations")
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "fuzzed.yaml"
        path.write_text(yaml.safe_dump(data, sort_keys=False))
        try:
            load_scenario(path)
        except ScenarioError as exc:
            assert str(path) in str(exc)
            return
        try:
            _run(task, path)
        except RouteNotFoundError:
            # the one thing not checked at load: whether SUMO's router finds routes of the
            # configured length (it needs the simulation); the reset says which range and edge
            base = BASE[task].get("navigation") or {}
            changed = data.get("navigation") != base
            if not changed:
                raise
