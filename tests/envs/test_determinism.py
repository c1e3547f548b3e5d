"""Determinism across processes: same seed and actions give the same bytes, in any process.

Fingerprints (hashes of observation bytes, rewards, ends and infos over seeded rollouts with
resets: ``sumo_rl_drive/tools/fingerprint.py``) are made in fresh interpreters, two at a time
with different ``PYTHONHASHSEED`` (nothing may depend on the order of sets or str-keyed
hashing), and compared with the reference fingerprints in
``tests/envs/fixtures/determinism/<task>.json``, which were made in yet another process. A
change of behaviour therefore fails here until the fixtures are regenerated on purpose::

    .venv/bin/python -m sumo_rl_drive.tools.fingerprint --fixtures tests/envs/fixtures/determinism

Fast test (the normal suite): 3,000 steps of the vector tasks and 1,000 of the pixel, traffic
and navigation tasks (random and noisy-baseline policies; 1,000 / 250 steps of discrete
random actions), compared with the fixtures' checkpoints at those steps; the runs are shared
out between the two interpreters, each matched against the fixture process. Slow test: every
fixture run in full (3,000 steps) in both interpreters, compared with each other and with
the fixtures.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from sumo_rl_drive.envs import ENVS
from sumo_rl_drive.envs.scenario import load_scenario, scenario_path
from sumo_rl_drive.tools.fingerprint import (
    FIXTURE_RUNS,
    FIXTURE_STEPS,
    first_difference,
    fixture_specs,
    provenance,
)

FIXTURES = Path(__file__).parent / "fixtures" / "determinism"
TASKS = sorted(ENVS)
UPDATE = (
    ".venv/bin/python -m sumo_rl_drive.tools.fingerprint --fixtures tests/envs/fixtures/determinism"
)


def _heavy(task: str) -> bool:
    """Pixel observations, background traffic or navigation: the costlier steps."""
    cfg = load_scenario(scenario_path(task))
    return cfg.pixels or not cfg.traffic.empty or cfg.navigation is not None


def _fast_specs() -> list[dict[str, Any]]:
    specs = []
    for task in TASKS:
        steps = 1000 if _heavy(task) else FIXTURE_STEPS
        for spec in fixture_specs(task):
            spec["steps"] = steps if spec["action_type"] == "continuous" else steps // 3
            spec["steps"] -= spec["steps"] % 250  # a fixture checkpoint
            specs.append(spec)
    return specs


def _run_in_two_processes(
    first: list[dict[str, Any]], second: list[dict[str, Any]]
) -> list[list[dict[str, Any]]]:
    """The fingerprints of two lists of runs from two interpreters started side by side."""
    module = [sys.executable, "-m", "sumo_rl_drive.tools.fingerprint", "--runs"]
    procs = [
        subprocess.Popen(
            [*module, json.dumps(specs)],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env={**os.environ, "PYTHONHASHSEED": str(hash_seed)},
        )
        for hash_seed, specs in ((1, first), (2, second))
    ]
    outs = []
    for p in procs:
        out, err = p.communicate(timeout=900)
        assert p.returncode == 0, err[-3000:]
        outs.append(json.loads(out))
    return outs


def _reference(task: str) -> dict[str, Any]:
    path = FIXTURES / f"{task}.json"
    assert path.exists(), f"{path} missing: make it with {UPDATE}"
    doc: dict[str, Any] = json.loads(path.read_text())
    return doc


def _action_type(fp: dict[str, Any]) -> str:
    return str(fp["kwargs"].get("action_type", "continuous"))


def _against_fixture(fp: dict[str, Any]) -> str | None:
    """How ``fp`` differs from the fixture run of the same task, policy and action type."""
    doc = _reference(fp["task"])
    action_type = _action_type(fp)
    ref = next(
        r for r in doc["runs"] if r["policy"] == fp["policy"] and _action_type(r) == action_type
    )
    steps = fp["steps"]
    ref_cut = {
        "task": ref["task"],
        "seed": ref["seed"],
        "steps": steps,
        "episodes": fp["episodes"],  # the fixture records episodes at the end only
        "hashes": ref["checkpoints"][str(steps)] if steps < ref["steps"] else ref["hashes"],
        "checkpoints": {k: v for k, v in ref["checkpoints"].items() if int(k) <= steps},
    }
    if steps == ref["steps"]:
        ref_cut["episodes"] = ref["episodes"]
    diff = first_difference(fp, ref_cut)
    if diff is None:
        return None
    return (
        f"{diff} [{fp['policy']}, {action_type}]; fixture made with {doc['provenance']}, "
        f"this run with {provenance()}. If the change of behaviour is meant, run {UPDATE}"
    )


def _check(first: list[dict[str, Any]], second: list[dict[str, Any]]) -> None:
    """Run both lists side by side; runs asked of both must agree; all must match fixtures."""
    a_runs, b_runs = _run_in_two_processes(first, second)
    problems = []
    if first == second:
        for a, b in zip(a_runs, b_runs, strict=True):
            diff = first_difference(a, b)
            if diff is not None:
                problems.append(f"two processes disagree: {diff} [{a['policy']}, {a['kwargs']}]")
    for fp in a_runs + b_runs:
        if any(fp["bookkeeping"].values()):
            problems.append(f"{fp['task']}: an undisturbed run counted {fp['bookkeeping']}")
        diff = _against_fixture(fp)
        if diff is not None:
            problems.append(diff)
    assert not problems, "\n".join(problems)


def test_every_task_has_a_fixture_of_every_run() -> None:
    for task in TASKS:
        doc = _reference(task)
        runs = {(r["policy"], _action_type(r)) for r in doc["runs"]}
        assert runs == set(FIXTURE_RUNS), task
        for r in doc["runs"]:
            assert r["steps"] == FIXTURE_STEPS and r["episodes"] > 1, (task, r["policy"])


def test_two_processes_and_the_fixtures_agree() -> None:
    """Fast: 3,000 steps of the vector tasks, 1,000 of the heavy ones (see the docstring)."""
    specs = _fast_specs()
    _check(specs[0::2], specs[1::2])


@pytest.mark.slow
def test_two_processes_and_the_fixtures_agree_over_3000_steps() -> None:
    specs = [spec for task in TASKS for spec in fixture_specs(task)]
    _check(specs, specs)


def test_a_difference_is_found_and_located() -> None:
    ref = _reference("LaneKeeping-v0")["runs"][0]
    changed = json.loads(json.dumps(ref))
    changed["hashes"]["rewards"] = "0" * 64
    for step in ("2750", "3000"):
        changed["checkpoints"][step]["rewards"] = "0" * 64
    diff = first_difference(changed, ref)
    assert diff is not None and "rewards differ" in diff and "same up to step 2500" in diff
    assert first_difference(ref, json.loads(json.dumps(ref))) is None
