"""bench multiagent (--multiagent): the rows it measures and the CLI around it (no timing
asserted)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from sumo_rl_drive.bench.multiagent import bench_multiagent


def test_rows_per_task_and_number_of_cars() -> None:
    rows = bench_multiagent(["MultiAgentAdaptiveCombinedControl-v0"], (1, 3), agent_steps=120)
    assert [(r.task, r.agents) for r in rows] == [
        ("AdaptiveCombinedControl-v0", 0),
        ("MultiAgentAdaptiveCombinedControl-v0", 0),
        ("MultiAgentAdaptiveCombinedControl-v0", 1),
        ("MultiAgentAdaptiveCombinedControl-v0", 3),
    ]
    for r in rows:
        assert r.agent_steps >= 120 and r.step_seconds > 0 and r.step_cpu_seconds > 0
        assert r.resets >= 1
        assert 1.0 <= r.mean_live <= max(r.agents, 1)
    three = rows[-1]
    assert three.env_steps < three.agent_steps  # several cars per env step


def test_cli_writes_json_and_refuses_unknown_tasks(tmp_path: Path) -> None:
    out = tmp_path / "ma.json"
    cli = [sys.executable, "-m", "sumo_rl_drive.cli", "bench", "--multiagent"]
    done = subprocess.run(
        [*cli, "--agents", "2", "--steps", "60", "--rounds", "1", "--json", str(out),
         "--multiagent-tasks", "MultiAgentAdaptiveNavigation-v0"],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    rows = json.loads(out.read_text())["multiagent"]
    assert [(r["task"], r["agents"]) for r in rows] == [
        ("AdaptiveNavigation-v0", 0),
        ("MultiAgentAdaptiveNavigation-v0", 0),
        ("MultiAgentAdaptiveNavigation-v0", 2),
    ]
    assert {r["policy"] for r in rows} == {"random"}
    assert "agent-steps/s" in done.stdout and all(r["agent_step_cpu_us"] > 0 for r in rows)
    driven = subprocess.run(  # the subcommand, as the old flags above
        [*cli[:-1], "multiagent", "--agents", "3", "--steps", "90", "--rounds", "1", "--json",
         str(out), "--tasks", "MultiAgentAdaptiveCombinedControl-v0", "--policy", "baseline"],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert driven.returncode == 0, driven.stderr
    rows = json.loads(out.read_text())["multiagent"]
    assert {r["policy"] for r in rows} == {"baseline"} and "baseline controllers" in driven.stdout
    assert rows[-1]["mean_live"] == 3.0  # the controllers keep all three cars on the road
    assert json.loads(out.read_text())["settings"]["policy"] == "baseline"
    bad = subprocess.run(
        [*cli, "--multiagent-tasks", "Nope-v0"], capture_output=True, text=True, timeout=120
    )
    assert bad.returncode != 0
    assert "unknown multi-agent task(s) Nope-v0" in bad.stderr + bad.stdout
    assert "Traceback" not in bad.stderr
