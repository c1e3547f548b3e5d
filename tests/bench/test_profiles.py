"""``bench profiles``: the parts of a training step under each profile, measured for real
(figures checked for consistency, never against a time)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from sumo_rl_drive.bench.profiles import LEVERS, bench_levers, bench_profiles, measure
from sumo_rl_drive.cli.__main__ import main


def test_both_profiles_of_a_pair_are_measured_with_their_own_settings() -> None:
    rows = bench_profiles(["LaneKeepingPixels-v0"], ["dqn", "sac"], updates=1)
    assert [(r.algo, r.profile) for r in rows] == [
        ("dqn", "thesis"), ("dqn", "cpu"), ("sac", "thesis"), ("sac", "cpu"),
    ]  # fmt: skip
    by = {(r.algo, r.profile): r for r in rows}
    assert by["dqn", "thesis"].updates_per_step == 0.25  # SB3's DQN: 1 update per 4 steps
    assert by["sac", "cpu"].updates_per_step == 1.0
    assert by["sac", "thesis"].batch_size == 256
    for row in rows:
        assert row.env_ms > 0 and row.act_ms > 0 and row.update_ms > 0
        step = row.env_ms + row.act_ms + row.update_ms * row.updates_per_step
        assert row.steps_per_s == pytest.approx(1000 / step)
        assert "steps_per_s" in row.as_dict()


def test_action_repeat_divides_the_agents_costs() -> None:
    cost = measure("LaneKeepingPixels-v0", "dqn", fill=60, updates=1)
    agent = cost.act_ms + cost.update_ms * cost.updates_per_step
    assert cost.per_sim_step(1) == pytest.approx(cost.env_ms + agent)
    assert cost.per_sim_step(4) == pytest.approx(cost.env_ms + agent / 4)


def test_levers_run_against_the_thesis_configuration_of_the_same_run() -> None:
    names = ["action repeat 2", "bf16 autocast", "frozen pretrained encoder (CPU profile)"]
    rows = bench_levers("LaneKeepingPixels-v0", "dqn", names, updates=1)
    assert [r.lever for r in rows] == ["thesis configuration", *names]
    assert rows[0].speedup == 1.0
    assert rows[1].updates_per_sim_step == rows[0].updates_per_sim_step / 2
    assert set(names) <= set(LEVERS)


def test_cli_writes_the_json_envelope(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "p.json"
    argv = ["bench", "profiles", "--tasks", "ObstacleAvoidance-v0", "--algos", "iqn",
            "--profiles", "cpu", "--updates", "1", "--json", str(out)]  # fmt: skip
    assert main(argv) == 0
    data = json.loads(out.read_text())
    assert data["benchmark"] == "profiles" and data["sections"] == ["profiles"]
    (row,) = data["profiles"]
    assert row["task"] == "ObstacleAvoidance-v0" and row["profile"] == "cpu"
    assert main(["bench", "profiles", "--profiles", "gpu"]) != 0
    assert "unknown profile(s) gpu; known: thesis, cpu" in capsys.readouterr().out
