"""make_vec_env: envs in worker processes and this one, stepped a block per message,
observations, actions, rewards and dones in shared memory; the same results as the same envs
stepped one by one in a DummyVecEnv."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv

from sumo_rl_drive.errors import ConfigError
from sumo_rl_drive.vector.batched import BatchedVecEnv, block_sizes, make_one, make_vec_env


def _bytes(obs: Any) -> bytes:
    if isinstance(obs, dict):
        return b"".join(np.asarray(obs[k]).tobytes() for k in sorted(obs))
    return np.asarray(obs).tobytes()


def _actions(space: Any, n: int, rng: np.random.Generator, dtype: Any = None) -> np.ndarray:
    if hasattr(space, "n"):  # Discrete
        return rng.integers(0, space.n, size=n).astype(dtype or np.int64)
    return np.stack([rng.uniform(space.low, space.high) for _ in range(n)]).astype(
        dtype or space.dtype
    )


def _rollout(vec: Any, steps: int, dtype: Any = None) -> list[bytes]:
    """Seeded random actions (of ``dtype``, default the space's); what every step returns, as
    bytes (infos' episode records and final observations included)."""
    vec.seed(5)
    obs = vec.reset()
    rng = np.random.default_rng(0)
    space = vec.action_space
    out = []
    for _ in range(steps):
        actions = _actions(space, vec.num_envs, rng, dtype)
        obs, rewards, dones, infos = vec.step(actions)
        ends = [
            _bytes(info["terminal_observation"]) + repr(info["episode"]["r"]).encode()
            for info in infos
            if "terminal_observation" in info
        ]
        out.append(_bytes(obs) + rewards.tobytes() + dones.tobytes())
        out.extend(ends)
    return out


@pytest.mark.parametrize(
    ("task", "n_envs", "n_workers", "local", "kwargs", "dtype", "sizes", "steps"),
    [
        # no other road users: two envs here, one in each of two workers
        ("LaneKeeping-v0", 4, 2, True, {}, None, [2, 1, 1], 200),
        # pixels, every env in a worker, blocks of two and one
        ("LaneKeepingPixels-v0", 3, 2, False, {}, None, [2, 1], 100),
        # a SUMO twin: one env per process, the first here
        ("AdaptiveCruiseControl-v0", 3, None, True, {}, None, [1, 1, 1], 150),
        # discrete actions (ints in the shared array)
        ("CruiseControl-v0", 4, 1, True, {"action_type": "discrete"}, None, [2, 2], 150),
        # float64 actions for a float32 space: sent pickled, exactly as given
        ("LaneKeeping-v0", 2, 1, True, {}, np.float64, [1, 1], 150),
    ],
)
def test_same_results_as_the_envs_one_by_one(
    task: str,
    n_envs: int,
    n_workers: int | None,
    local: bool,
    kwargs: dict[str, Any],
    dtype: Any,
    sizes: list[int],
    steps: int,
) -> None:
    vec = make_vec_env(task, n_envs, n_workers=n_workers, local_block=local, **kwargs)
    try:
        assert isinstance(vec, BatchedVecEnv)
        assert list(block_sizes(vec)) == sizes
        batched = _rollout(vec, steps, dtype)
        assert vec.env_is_wrapped(Monitor) == [True] * n_envs
        assert vec.get_attr("spec")[0].id == f"sumo_rl_drive/{task}"
        assert vec.env_method("get_wrapper_attr", "TASK", indices=[0, n_envs - 1]) == [task] * 2
    finally:
        vec.close()
    one_by_one = DummyVecEnv([lambda: make_one(task, kwargs, True) for _ in range(n_envs)])
    try:
        assert _rollout(one_by_one, steps, dtype) == batched
    finally:
        one_by_one.close()


def test_no_workers_keeps_the_envs_here_and_bad_counts_are_refused() -> None:
    vec = make_vec_env("LaneKeeping-v0", 2, n_workers=0)
    assert isinstance(vec, DummyVecEnv)
    vec.close()
    with pytest.raises(ConfigError, match="n_envs must be >= 1"):
        make_vec_env("LaneKeeping-v0", 0)
    with pytest.raises(ConfigError, match="n_workers must be >= 0"):
        make_vec_env("LaneKeeping-v0", 2, n_workers=-1)
    with pytest.raises(ConfigError, match="spin must be >= 0"):
        make_vec_env("LaneKeeping-v0", 2, spin=float("nan"))


def test_a_plain_script_without_main_guard_trains_on_several_envs(tmp_path: Path) -> None:
    """The workers are interpreters of their own: the script's body runs once, and an SB3
    example pasted as-is trains."""
    script = tmp_path / "plain.py"
    script.write_text(
        "from stable_baselines3 import SAC\n"
        "from sumo_rl_drive.vector.batched import make_vec_env\n"
        'print("body", flush=True)\n'
        'env = make_vec_env("LaneKeeping-v0", 4)\n'
        'SAC("MlpPolicy", env, learning_starts=20, batch_size=8).learn(60)\n'
        'print("trained", env.num_envs)\n'
        "env.close()\n"
    )
    done = subprocess.run(
        [sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=600
    )
    assert done.returncode == 0, done.stderr[-3000:]
    assert done.stdout.split() == ["body", "trained", "4"]
