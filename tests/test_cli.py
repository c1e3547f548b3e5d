"""The sumo-rl-drive command: networks build/render, bench, and errors."""

from __future__ import annotations

import json
from pathlib import Path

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
            "--json",
            str(out),
        ]
    )
    assert rc == 0
    rows = json.loads(out.read_text())
    rows = rows["sim"]
    assert rows[0]["network"] == "rural_junctions"
    assert rows[0]["reset_ms"] > 0 and rows[0]["vehicles"] == 16


def test_unknown_map_is_a_clear_error(capsys: object) -> None:
    assert main(["networks", "render", "no_such_map", "--output", "/tmp"]) == 2
    assert "network file not found: no_such_map" in capsys.readouterr().out  # type: ignore[attr-defined]
