"""``sumo-rl-drive bench sim``: the simulation layer's rows, the envelope, the tables."""

from __future__ import annotations

from pathlib import Path

from rich.console import Console

from sumo_rl_drive.bench.common import Report, table
from sumo_rl_drive.bench.sim import RESET_OPTION_COLUMNS, ResetOptionRow, SimBenchRow
from sumo_rl_drive.cli import main


def test_sim_row_derived_figures() -> None:
    d = SimBenchRow("m", 1.0, 2.0, 5, 10.0, 40.0).as_dict()
    assert d["traffic_steps_per_s"] == 25000.0 and d["traffic_vs_empty"] == 4.0


def test_reset_option_table() -> None:
    rows = [ResetOptionRow("m", "load (reload with --seed)", 1.234, True, False)]
    console = Console(record=True, width=150)
    console.print(table("reset", RESET_OPTION_COLUMNS, rows))
    text = console.export_text()
    assert "load (reload with --seed)" in text and "1.23" in text and "True" in text
    assert rows[0].as_dict()["reseeds_sumo"] is False


def test_bench_sim_subcommand_writes_the_envelope(tmp_path: Path) -> None:
    out = tmp_path / "sim.json"
    argv = ["bench", "sim", "--maps", "rural_junctions", "--resets", "2", "--steps", "50"]
    assert main([*argv, "--json", str(out)]) == 0
    report = Report.read(out)
    assert report.benchmark == "sim" and list(report.sections) == ["sim"]
    assert report.settings == {"maps": ["rural_junctions"], "resets": 2, "steps": 50,
                               "density": 2.0, "reset_options": False}  # fmt: skip
    (row,) = report.sections["sim"]
    assert row["network"] == "rural_junctions" and row["reset_ms"] > 0 and row["vehicles"] == 16
    assert row["traffic_vs_empty"] == row["traffic_step_us"] / row["empty_step_us"]
    assert report.machine["cores"] >= 1
