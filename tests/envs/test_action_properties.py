"""Property tests over actions: a valid action is taken, anything else raises InvalidActionError
(no other exception), and a refused action changes nothing (the next valid step's observation
is the one an env that never saw it gives)."""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import sumo_rl_drive  # noqa: F401  (registers the envs)
from sumo_rl_drive.envs.actions import make_action
from sumo_rl_drive.envs.errors import InvalidActionError
from sumo_rl_drive.envs.state import Controls

TOL = 1e-6  # the range check's tolerance [-]
REAL_SCALARS = (int, float, np.integer, np.floating)

# --------------------------------------------------------------------------- the oracle


def _real(x: object) -> bool:
    return isinstance(x, REAL_SCALARS) and not isinstance(x, bool | np.bool_)


def _in_range(v: float) -> bool:
    return math.isfinite(v) and -1.0 - TOL <= v <= 1.0 + TOL


def valid_continuous(action: object, n: int) -> bool:
    """What docs/envs.md promises a Box(-1, 1, (n,)) task takes."""
    if _real(action):
        return n == 1 and _in_range(float(action))  # type: ignore[arg-type]
    if isinstance(action, np.ndarray):
        if action.dtype.kind not in "fiu" or action.shape not in ((n,), () if n == 1 else (n,)):
            return False
        return all(_in_range(float(v)) for v in action.reshape(-1))
    if isinstance(action, list | tuple):
        return len(action) == n and all(_real(v) and _in_range(float(v)) for v in action)
    return False


def valid_discrete(action: object, size: int) -> bool:
    """What docs/envs.md promises a Discrete(size) task takes."""
    if isinstance(action, np.ndarray):
        if action.shape != () or action.dtype.kind not in "fiu":
            return False
        action = action[()]
    if not _real(action):
        return False
    value = float(action)  # type: ignore[arg-type]
    return math.isfinite(value) and value == math.floor(value) and 0 <= value < size


# --------------------------------------------------------------------------- strategies

ODD_VALUES = st.sampled_from(
    ["0.5", "", None, b"1", 0.5 + 0j, True, False, np.bool_(True), {"a": 1}, object(), ...]
)
EDGE_VALUES = (math.nan, math.inf, -math.inf, 1.0 + 1e-3, -1.0, 1.0, 0.0, 2.0)
EDGE_FLOATS = st.sampled_from(EDGE_VALUES)
FLOATS = st.floats(allow_nan=True, allow_infinity=True, width=64) | EDGE_FLOATS
SCALARS = (
    st.floats(-1.0, 1.0)
    | FLOATS
    | st.integers(-3, 30)
    | st.integers(-(2**70), 2**70)
    | st.builds(np.float32, st.floats(-1.5, 1.5, width=32))
    | st.builds(np.int64, st.integers(-3, 30))
    | st.builds(np.uint8, st.integers(0, 30))
)
DTYPES = st.sampled_from(
    ["float32", "float64", "float16", "int64", "int8", "uint16", "bool", "complex128", "<U3", "O"]
)


def edge_floats(dtype: str) -> st.SearchStrategy[float]:
    """:data:`EDGE_VALUES` rounded to ``dtype``: an array strategy takes only elements its dtype
    holds exactly (1.001 is neither a float16 nor a float32; rounded, it stays above 1)."""
    kind = np.dtype(dtype).type
    return st.sampled_from([float(kind(value)) for value in EDGE_VALUES])


def arrays(n: int) -> st.SearchStrategy[np.ndarray]:
    shapes = st.sampled_from([(n,), (), (1, n), (n, 1), (n + 1,), (0,), (1,), (2, 2)])

    def build(dtype: str, shape: tuple[int, ...]) -> st.SearchStrategy[np.ndarray]:
        if dtype == "O":
            return hnp.arrays(object, shape, elements=st.floats(-1, 1) | ODD_VALUES)
        if dtype == "<U3":
            return hnp.arrays(dtype, shape, elements=st.text(max_size=3))
        if dtype.startswith("float"):
            width = 16 if dtype == "float16" else 32
            elements = st.floats(-1.0, 1.0, width=width) | edge_floats(dtype)
            return hnp.arrays(dtype, shape, elements=elements)
        return hnp.arrays(dtype, shape)

    return st.tuples(DTYPES, shapes).flatmap(lambda ds: build(*ds))


def actions(n: int) -> st.SearchStrategy[Any]:
    lists = st.lists(SCALARS | ODD_VALUES, min_size=0, max_size=n + 1)
    return arrays(n) | SCALARS | ODD_VALUES | lists | lists.map(tuple)


# --------------------------------------------------------------------------- the spec alone


@pytest.mark.parametrize("channels", ["steer", "throttle", "throttle_steer"])
@pytest.mark.parametrize("action_type", ["continuous", "discrete"])
@settings(max_examples=400, deadline=None, database=None)
@given(data=st.data())
def test_the_spec_takes_exactly_what_the_space_holds(
    channels: str, action_type: str, data: st.DataObject
) -> None:
    spec = make_action(channels, action_type)
    n = len(spec.channels)
    size = len(spec.table)
    action = data.draw(actions(n) if action_type == "continuous" else actions(1))
    valid = (
        valid_continuous(action, n) if action_type == "continuous" else valid_discrete(action, size)
    )
    current = Controls(0.3, -0.2)
    if valid:
        out = spec.apply(action, current, "T")
        assert -1.0 <= out.throttle <= 1.0 and -1.0 <= out.steer <= 1.0
    else:
        with pytest.raises(InvalidActionError) as info:
            spec.apply(action, current, "T")
        assert " for T" in str(info.value)  # the message says where


# --------------------------------------------------------------------------- in the env

TASKS = [
    ("LaneKeeping-v0", "continuous"),
    ("CombinedControl-v0", "continuous"),
    ("CruiseControl-v0", "discrete"),
    ("CombinedControlPixels-v0", "discrete"),
]


@pytest.fixture(scope="module", params=TASKS, ids=["-".join(t) for t in TASKS])
def env(request: pytest.FixtureRequest) -> Iterator[gym.Env[Any, Any]]:
    task, action_type = request.param
    made = gym.make(f"sumo_rl_drive/{task}", action_type=action_type).unwrapped
    yield made
    made.close()


def _valid(env: gym.Env[Any, Any], k: int) -> Any:
    if isinstance(env.action_space, gym.spaces.Discrete):
        return np.int64(k % int(env.action_space.n))
    n = env.action_space.shape[0]  # type: ignore[index]
    return np.full(n, 0.1 * (k % 3), dtype=np.float32)


def _obs_after(env: gym.Env[Any, Any], seed: int, before: int, refused: Any = None) -> Any:
    env.reset(seed=seed)
    for k in range(before):
        env.step(_valid(env, k))
    if refused is not None:
        with pytest.raises(InvalidActionError):
            env.step(refused)
    obs, *_ = env.step(_valid(env, before))
    return obs


@settings(
    max_examples=25,
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
)
@given(data=st.data(), seed=st.integers(0, 3), before=st.integers(0, 4))
def test_refused_actions_change_nothing(
    env: gym.Env[Any, Any], data: st.DataObject, seed: int, before: int
) -> None:
    discrete = isinstance(env.action_space, gym.spaces.Discrete)
    if discrete:
        size = int(env.action_space.n)  # type: ignore[attr-defined]
        action = data.draw(actions(1).filter(lambda a: not valid_discrete(a, size)))
    else:
        n = env.action_space.shape[0]  # type: ignore[index]
        action = data.draw(actions(n).filter(lambda a: not valid_continuous(a, n)))
    expected = _obs_after(env, seed, before)
    got = _obs_after(env, seed, before, refused=action)
    if isinstance(expected, dict):
        for key in expected:
            np.testing.assert_array_equal(expected[key], got[key])
    else:
        np.testing.assert_array_equal(expected, got)


def valid_actions(env: gym.Env[Any, Any]) -> st.SearchStrategy[Any]:
    """Actions the space holds, in every accepted form."""
    if isinstance(env.action_space, gym.spaces.Discrete):
        size = int(env.action_space.n)
        index = st.integers(0, size - 1)
        return (
            index
            | index.map(np.int64)
            | index.map(np.uint8)
            | index.map(np.array)
            | index.map(float)
            | index.map(np.float32)
        )
    n = env.action_space.shape[0]  # type: ignore[index]
    unit = st.floats(-1.0, 1.0, width=32)
    forms = (
        hnp.arrays(st.sampled_from(["float32", "float64"]), (n,), elements=unit)
        | hnp.arrays("int64", (n,), elements=st.integers(-1, 1))
        | st.lists(unit, min_size=n, max_size=n)
    )
    if n == 1:
        forms = forms | unit | unit.map(np.float64) | st.integers(-1, 1) | unit.map(np.array)
    return forms


@settings(
    max_examples=25,
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
)
@given(data=st.data())
def test_valid_actions_are_taken(env: gym.Env[Any, Any], data: st.DataObject) -> None:
    env.reset(seed=0)
    for _ in range(3):
        action = data.draw(valid_actions(env))
        if isinstance(env.action_space, gym.spaces.Discrete):
            assert valid_discrete(action, int(env.action_space.n))
        else:
            assert valid_continuous(action, env.action_space.shape[0])  # type: ignore[index]
        _, reward, term, trunc, _ = env.step(action)
        assert math.isfinite(reward)
        if term or trunc:
            env.reset(seed=0)
