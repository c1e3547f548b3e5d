"""A rollout's fingerprint: hashes of everything a task returns over seeded random actions.

Two runs with the same task, seed and steps must give the same fingerprint, in one process
or in two, today or after a refactoring that claims not to change behaviour. The determinism
tests (``tests/envs/test_determinism.py``) compare fingerprints of runs in separate processes
with each other and with reference fingerprints stored in ``tests/envs/fixtures/``.

The rollout: ``reset(seed=seed)``, then ``steps`` steps, and after every termination or
truncation ``reset()`` without a seed (the env derives the next episode seed itself). Two
policies choose the actions:

- ``random``: actions drawn from a numpy generator of its own (``default_rng(seed)``: uniform
  in the Box bounds, or a uniform discrete index; not ``action_space.sample()``, whose draws
  may change between gymnasium versions). The car mostly dawdles and leaves its lane within
  a few hundred steps: it covers resets, terminations and the start of episodes.
- ``baseline``: the task's reference controller (``sumo_rl_drive.baselines``) plus Gaussian
  noise (σ = 0.1 per channel, the same generator), clipped to the bounds (continuous actions
  only). The car drives: it meets traffic, front vehicles and obstacles, changes lanes, turns
  at junctions and reaches targets, so those paths are covered too. Its actions depend on
  what the env returned, so two runs take the same actions only if they agree all along.

Four SHA-256 streams are kept apart, so a difference says what differs: observation bytes
(dtype, shape and raw bytes of every array, ``Dict`` keys in sorted order), rewards (IEEE
float64 bytes), ends (terminated, truncated) and infos (canonical JSON: sorted keys, floats
by their exact ``repr``; ``BOOKKEEPING_INFO`` keys left out). Each stream is also recorded
at checkpoints, so a difference says from which step on.

``python -m sumo_rl_drive.tools.fingerprint TASK --steps N --seed S --policy P`` prints
fingerprints as JSON (the tests run it in subprocesses); ``--fixtures DIR`` writes the
reference files (``FIXTURE_RUNS`` of ``FIXTURE_STEPS`` steps per task, with the versions they
were made with).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import struct
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from gymnasium import spaces

STREAMS = ("observations", "rewards", "ends", "infos")
# Info keys that count what the platform did rather than what happened in the episode (the
# simulation restarts after a lost SUMO worker, which must not change the trajectory): kept
# out of the infos hash and reported as their largest value in ``bookkeeping``.
BOOKKEEPING_INFO = ("sim_restarts",)


def _json_default(value: object) -> object:
    """JSON form of the numpy scalars and arrays an info may hold."""
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return {"dtype": str(value.dtype), "shape": list(value.shape), "data": value.tolist()}
    raise TypeError(f"info value of type {type(value).__name__} has no canonical form")


def canonical_info(info: Mapping[str, Any]) -> bytes:
    """An info dictionary as canonical JSON bytes (sorted keys; floats as exact ``repr``),
    without the ``BOOKKEEPING_INFO`` keys."""
    kept = {k: v for k, v in info.items() if k not in BOOKKEEPING_INFO}
    return json.dumps(kept, sort_keys=True, default=_json_default, allow_nan=True).encode()


def observation_bytes(obs: Any) -> bytes:
    """Dtype, shape and raw bytes of an observation (a ``Dict``'s values in key order)."""
    if isinstance(obs, Mapping):
        return b"".join(
            k.encode() + b"=" + observation_bytes(obs[k]) for k in sorted(obs)
        )  # fmt: skip
    a = np.ascontiguousarray(obs)
    return f"{a.dtype.str}{a.shape}".encode() + a.tobytes()


class ActionSource:
    """Seeded random actions of a space (own generator: independent of gymnasium's sampling).

    Args:
        space: a ``Box`` (uniform in its bounds, cast to its dtype) or a ``Discrete``.
        seed: the generator's seed.
    """

    def __init__(self, space: spaces.Space[Any], seed: int) -> None:
        if not isinstance(space, spaces.Box | spaces.Discrete):
            raise TypeError(f"random actions of {space} are not supported")
        self.space = space
        self.rng = np.random.default_rng(seed)

    def __call__(self) -> Any:
        """The next action."""
        if isinstance(self.space, spaces.Discrete):
            return int(self.space.start + self.rng.integers(int(self.space.n)))
        low, high = self.space.low, self.space.high
        return self.rng.uniform(low, high).astype(self.space.dtype)


class NoisyBaseline:
    """The task's reference controller plus Gaussian noise, clipped to the Box bounds.

    Args:
        env: the (wrapped) env the controller reads its privileged state from.
        task: the task id.
        seed: the noise generator's seed.
        noise: standard deviation of the noise per channel (in action units).
    """

    def __init__(self, env: Any, task: str, seed: int, noise: float = 0.1) -> None:
        from sumo_rl_drive.baselines import make_baseline

        space = env.action_space
        if not isinstance(space, spaces.Box):
            raise TypeError(f"the baseline policy needs continuous actions, not {space}")
        self.env, self.space, self.noise = env, space, noise
        self.controller = make_baseline(task)
        self.rng = np.random.default_rng(seed)

    def reset(self) -> None:
        """Call after every env reset."""
        self.controller.reset(self.env)

    def __call__(self) -> Any:
        """The next action."""
        a = np.asarray(self.controller.act(self.env), dtype=np.float64)
        a = a + self.rng.normal(0.0, self.noise, size=a.shape)
        return np.clip(a, self.space.low, self.space.high).astype(self.space.dtype)


POLICIES = ("random", "baseline")


def rollout_fingerprint(
    task: str,
    steps: int,
    seed: int = 0,
    checkpoints: Sequence[int] = (),
    policy: str = "random",
    **make_kwargs: Any,
) -> dict[str, Any]:
    """Run ``task`` for ``steps`` steps of seeded actions and hash what it returns.

    Args:
        task: a task id (``LaneKeeping-v0``) or a full gymnasium id.
        steps: env steps, resets not counted.
        seed: the first reset's seed and the action generator's seed.
        checkpoints: step counts at which the four hashes are also recorded.
        policy: ``random`` or ``baseline`` (see the module docstring).
        make_kwargs: passed to ``gym.make`` (``action_type=``, ``network=``, ...).

    Returns:
        ``task``, ``steps``, ``seed``, ``policy``, ``kwargs``, ``episodes`` (resets made, the
        first included), ``reward_sum``, ``hashes`` (stream -> hex digest after the last step),
        ``checkpoints`` (step -> stream -> hex digest) and ``bookkeeping`` (the largest value
        of each ``BOOKKEEPING_INFO`` key the infos had).
    """
    import gymnasium as gym

    from sumo_rl_drive.envs import env_id

    if policy not in POLICIES:
        raise ValueError(f"unknown policy {policy!r}; known: {POLICIES}")
    env = gym.make(env_id(task), **make_kwargs)
    digests = {name: hashlib.sha256() for name in STREAMS}
    marks: dict[str, dict[str, str]] = {}
    wanted = set(checkpoints)
    reward_sum = 0.0
    bookkeeping: dict[str, Any] = {}

    def keep_books(info: Mapping[str, Any]) -> None:
        for key in BOOKKEEPING_INFO:
            if key in info:
                bookkeeping[key] = max(bookkeeping.get(key, info[key]), info[key])

    try:
        driver = (
            NoisyBaseline(env, env_id(task).split("/")[-1], seed) if policy == "baseline" else None
        )
        actions = driver if driver is not None else ActionSource(env.action_space, seed)
        obs, info = env.reset(seed=seed)
        if driver is not None:
            driver.reset()
        episodes = 1
        digests["observations"].update(observation_bytes(obs))
        digests["infos"].update(canonical_info(info))
        keep_books(info)
        for step in range(1, steps + 1):
            obs, reward, terminated, truncated, info = env.step(actions())
            digests["observations"].update(observation_bytes(obs))
            digests["rewards"].update(struct.pack("<d", float(reward)))
            digests["ends"].update(bytes([bool(terminated), bool(truncated)]))
            digests["infos"].update(canonical_info(info))
            keep_books(info)
            reward_sum += float(reward)
            if terminated or truncated:
                obs, info = env.reset()
                if driver is not None:
                    driver.reset()
                episodes += 1
                digests["observations"].update(observation_bytes(obs))
                digests["infos"].update(canonical_info(info))
            if step in wanted:
                marks[str(step)] = {k: d.hexdigest() for k, d in digests.items()}
    finally:
        env.close()
    return {
        "task": task,
        "steps": steps,
        "seed": seed,
        "policy": policy,
        "kwargs": {k: str(v) for k, v in sorted(make_kwargs.items())},
        "episodes": episodes,
        "reward_sum": reward_sum if math.isfinite(reward_sum) else str(reward_sum),
        "hashes": {k: d.hexdigest() for k, d in digests.items()},
        "checkpoints": marks,
        "bookkeeping": bookkeeping,
    }


def first_difference(a: Mapping[str, Any], b: Mapping[str, Any]) -> str | None:
    """Where two fingerprints of the same rollout first differ, in words; None if equal."""
    if a["hashes"] == b["hashes"] and a["episodes"] == b["episodes"]:
        return None
    streams = [s for s in STREAMS if a["hashes"][s] != b["hashes"][s]]
    common = sorted(set(a["checkpoints"]) & set(b["checkpoints"]), key=int)
    last_same, first_diff = 0, None
    for step in common:
        if a["checkpoints"][step] == b["checkpoints"][step]:
            last_same = int(step)
        else:
            first_diff = int(step)
            break
    where = f"same up to step {last_same}"
    if first_diff is not None:
        where += f", different by step {first_diff}"
    return (
        f"{a['task']} (seed {a['seed']}, {a['steps']} steps): {', '.join(streams) or 'episodes'}"
        f" differ ({where}; episodes {a['episodes']} vs {b['episodes']})"
    )


# What a task's fixture file holds: (policy, action_type) runs of FIXTURE_STEPS steps each.
FIXTURE_RUNS: tuple[tuple[str, str], ...] = (
    ("random", "continuous"),
    ("baseline", "continuous"),
    ("random", "discrete"),
)
FIXTURE_STEPS = 3000
FIXTURE_CHECKPOINT_EVERY = 250  # [steps]


def provenance() -> dict[str, str]:
    """The versions a fingerprint depends on (stored beside reference fingerprints)."""
    import platform
    from importlib.metadata import version

    out = {"python": platform.python_version(), "machine": platform.machine()}
    for dist in ("numpy", "libsumo", "opencv-python-headless", "gymnasium"):
        try:
            out[dist] = version(dist)
        except Exception:  # pragma: no cover - not installed
            out[dist] = "?"
    return out


def run_spec(spec: Mapping[str, Any]) -> dict[str, Any]:
    """One rollout from a JSON-able description: ``task``, ``steps`` and optionally ``seed``,
    ``policy``, ``action_type``, ``network``, ``checkpoint_every`` [steps]."""
    steps = int(spec["steps"])
    every = max(int(spec.get("checkpoint_every", FIXTURE_CHECKPOINT_EVERY)), 1)
    kwargs: dict[str, Any] = {}
    if spec.get("action_type", "continuous") != "continuous":
        kwargs["action_type"] = spec["action_type"]
    if spec.get("network") is not None:
        kwargs["network"] = spec["network"]
    return rollout_fingerprint(
        str(spec["task"]),
        steps,
        int(spec.get("seed", 0)),
        range(every, steps + 1, every),
        str(spec.get("policy", "random")),
        **kwargs,
    )


def fixture_specs(task: str) -> list[dict[str, Any]]:
    """The runs of ``task``'s fixture file."""
    return [
        {"task": task, "steps": FIXTURE_STEPS, "policy": p, "action_type": a}
        for p, a in FIXTURE_RUNS
    ]


def write_fixtures(directory: Path, tasks: Sequence[str]) -> list[Path]:
    """Write ``<directory>/<task>.json`` (provenance and the FIXTURE_RUNS fingerprints)."""
    directory.mkdir(parents=True, exist_ok=True)
    written = []
    for task in tasks:
        runs = [run_spec(spec) for spec in fixture_specs(task)]
        path = directory / f"{task}.json"
        doc = {"provenance": provenance(), "runs": runs}
        path.write_text(json.dumps(doc, indent=1, sort_keys=True) + "\n")
        written.append(path)
    return written


def main(argv: Sequence[str] | None = None) -> int:
    """Print the fingerprints of the asked rollouts as a JSON list, or write fixture files."""
    parser = argparse.ArgumentParser(
        prog="python -m sumo_rl_drive.tools.fingerprint",
        description=(
            "Fingerprints of seeded rollouts as a JSON list on stdout: one per TASK and "
            "--policy, or those of --runs; or, with --fixtures DIR, the reference files."
        ),
    )
    parser.add_argument("tasks", nargs="*", metavar="TASK", help="task ids (default: all)")
    parser.add_argument("--steps", type=int, default=FIXTURE_STEPS)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--policy", action="append", choices=POLICIES, help="repeatable")
    parser.add_argument("--action-type", default="continuous")
    parser.add_argument("--network", default=None)
    parser.add_argument("--checkpoint-every", type=int, default=FIXTURE_CHECKPOINT_EVERY)
    parser.add_argument("--runs", help="a JSON list of run descriptions (see run_spec)")
    parser.add_argument("--fixtures", type=Path, help="write <DIR>/<task>.json for each task")
    args = parser.parse_args(argv)
    from sumo_rl_drive.envs import ENVS

    tasks = args.tasks or sorted(ENVS)
    if args.fixtures is not None:
        for path in write_fixtures(args.fixtures, tasks):
            print(path)
        return 0
    if args.runs is not None:
        specs = json.loads(args.runs)
    else:
        specs = [
            {
                "task": task, "steps": args.steps, "seed": args.seed, "policy": policy,
                "action_type": args.action_type, "network": args.network,
                "checkpoint_every": args.checkpoint_every,
            }
            for task in tasks
            for policy in args.policy or ["random"]
        ]  # fmt: skip
    json.dump([run_spec(spec) for spec in specs], sys.stdout, indent=1, sort_keys=True)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
