"""The sumo-rl-drive command: networks build/render, bench, and errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from sumo_rl_drive.cli import main


def test_networks_build_and_render(tmp_path: Path) -> None:
    assert main(["networks", "build", "rural_junctions", "--output", str(tmp_path)]) == 0
    assert (tmp_path / "rural_junctions.net.xml").is_file()
    net = tmp_path / "rural_junctions.net.xml"
    assert main(["networks", "render", str(net), "--output", str(tmp_path), "--dpi", "30"]) == 0
    assert (tmp_path / "rural_junctions.png").stat().st_size > 1000


def test_bench_writes_json(tmp_path: Path) -> None:
    out = tmp_path / "bench.json"
    rc = main(
        [
            "bench",
            "--maps",
            "rural_junctions",
            "--resets",
            "2",
            "--steps",
            "50",
            "--tasks",
            "LaneKeeping-v0",
            "--rounds",
            "2",
            "--no-peers",
            "--no-render",
            "--json",
            str(out),
        ]
    )
    assert rc == 0
    results = json.loads(out.read_text())
    (env,) = results["envs"]
    assert env["task"] == "LaneKeeping-v0" and len(env["rounds_steps_per_s"]) == 2
    assert env["steps_per_s"] in env["rounds_steps_per_s"]  # the median round's
    # CPU time per step with the resets apart: at most the CPU time with them included
    assert 0 < env["cpu_step_us"] <= env["cpu_with_resets_us"]
    rows = results["sim"]
    assert rows[0]["network"] == "rural_junctions"
    assert rows[0]["reset_ms"] > 0 and rows[0]["vehicles"] == 16


def test_unknown_map_is_a_clear_error(capsys: object) -> None:
    assert main(["networks", "render", "no_such_map", "--output", "/tmp"]) == 2
    assert "network file not found: no_such_map" in capsys.readouterr().out  # type: ignore[attr-defined]


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["networks", "build", "nosuch"], "no netconvert configuration"),
        (["networks", "render", "nosuch", "--output", "OUT"], "network file not found: nosuch"),
        (["bench", "--rounds", "0", "--tasks", "LaneKeeping-v0"], "rounds must be >= 1"),
        (["bench", "--tasks", "NoSuch-v0"], "unknown task(s) NoSuch-v0; known tasks:"),
        (["bench", "--density", "-1", "--tasks"], "bench --density: density: Input should be"),
        (["demo", "--maps", "nosuch"], "network file not found: nosuch"),
        (["demo", "--density", "-1", "--steps", "1"], "demo --density: density: Input should"),
        (["train", "--seed", "-1", "--out", "OUT"], "train: seed: Input should be greater"),
        (["study", "OUT/none.yaml"], "study file not found"),
        (["record", "--task", "NoSuch-v0", "--out", "OUT/x.mp4"], "unknown task 'NoSuch-v0'"),
        (["record", "--pretrained", "NoSuch-v0"], "unknown task 'NoSuch-v0'; known tasks:"),
        (["evaluate", "--pretrained", "NoSuch-v0"], "unknown task 'NoSuch-v0'; known tasks:"),
        (["evaluate", "--run", "OUT/none"], "run folder not found"),
        (["evaluate", "--pretrained", "LaneKeeping-v0", "--step", "5"], "--step needs --run"),
        (["models", "ship", "OUT"], "not a run folder (no config.yaml)"),
    ],
)
def test_every_error_path_is_one_line(
    argv: list[str], message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main([a.replace("OUT", str(tmp_path)) for a in argv]) == 2
    lines = capsys.readouterr().out.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and message in lines[0], lines
