"""The soak benchmark's machinery on a short run (the benchmark itself is 1,000,000 steps)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from sumo_rl_drive.bench.soak import format_sample, soak, summary, tree_rss_mb
from sumo_rl_drive.cli import main
from sumo_rl_drive.envs.scenario import ScenarioError


def test_a_short_soak_run_reports_memory_and_no_error() -> None:
    seen = []
    result = soak("LaneKeeping-v0", steps=2000, sample_every=500, warmup=1000, progress=seen.append)
    assert result.error is None and result.steps == 2000
    assert result.episodes > 1  # random actions end lane-keeping episodes within ~40 steps
    assert [s.step for s in result.samples] == [0, 500, 1000, 1500, 2000]
    assert seen == result.samples[1:]
    assert result.warm_rss_mb == result.samples[2].rss_mb  # the sample at the warm-up
    assert 100.0 < result.start_rss_mb <= result.max_rss_mb
    assert abs(result.growth_mb) < 50.0
    assert "steps/s" in format_sample(result.samples[1])
    assert "PASS" in summary(result) and "goal < 50 MB" in summary(result)


def test_an_env_that_cannot_be_built_raises() -> None:
    with pytest.raises(ScenarioError, match="nonexistent"):
        soak("LaneKeeping-v0", steps=100, scenario="/nonexistent.yaml")


def test_tree_rss_counts_this_process() -> None:
    assert tree_rss_mb() > 50.0


def test_bench_soak_command(tmp_path: Path) -> None:
    out = tmp_path / "soak.json"
    code = main(
        ["bench", "--soak", "--soak-task", "CruiseControl-v0", "--soak-steps", "600",
         "--json", str(out)]
    )  # fmt: skip
    assert code == 0
    (doc,) = json.loads(out.read_text())["soak"]
    assert doc["steps"] == 600 and doc["error"] is None and doc["episodes"] >= 2
    assert doc["growth_mb"] == doc["end_rss_mb"] - doc["warm_rss_mb"]


def test_bench_soak_subcommand(tmp_path: Path) -> None:
    out = tmp_path / "soak.json"
    code = main(
        ["bench", "soak", "--task", "CruiseControl-v0", "--steps", "300", "--isolation",
         "inprocess", "--json", str(out)]
    )  # fmt: skip
    assert code == 0
    doc = json.loads(out.read_text())
    assert doc["benchmark"] == "soak" and doc["sections"] == ["soak"]
    assert doc["settings"] == {"task": "CruiseControl-v0", "steps": 300, "isolation": "inprocess"}
    (row,) = doc["soak"]
    assert row["steps"] == 300 and row["error"] is None and row["samples"][-1]["step"] == 300
