"""``sumo-rl-drive bench vec`` (``--vec``): every configuration timed, ratios against one env."""

from __future__ import annotations

import json
from pathlib import Path

from sumo_rl_drive.bench.vec import BASELINE, bench_vec
from sumo_rl_drive.cli import main


def test_bench_vec_times_every_configuration() -> None:
    rows = bench_vec(["LaneKeeping-v0"], env_steps=80, rounds=1)
    assert rows[0].configuration == BASELINE and len({r.configuration for r in rows}) == 5
    assert {r.task for r in rows} == {"LaneKeeping-v0"}
    assert rows[0].ratio == 1.0
    for r in rows:
        assert r.steps_per_s > 0.0 and r.ratio > 0.0


def test_bench_vec_command_writes_json(tmp_path: Path) -> None:
    out = tmp_path / "vec.json"
    args = ["bench", "--vec", "--vec-tasks", "CruiseControl-v0", "--steps", "40", "--rounds", "1"]
    assert main([*args, "--json", str(out)]) == 0
    doc = json.loads(out.read_text())
    rows = doc["vec"]
    assert [r["task"] for r in rows] == ["CruiseControl-v0"] * 5
    assert rows[0]["configuration"] == BASELINE
    assert doc["benchmark"] == "vec" and doc["sections"] == ["vec"]
    assert doc["settings"] == {"tasks": ["CruiseControl-v0"], "steps": 40, "rounds": 1}
