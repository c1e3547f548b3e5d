"""bench.common: the median over rounds, interleaved rounds, rows, the JSON envelope, tables."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import pytest
from rich.console import Console

from sumo_rl_drive.bench.common import (
    ENVELOPE,
    PACKAGES,
    Column,
    Report,
    Row,
    interleaved,
    machine_info,
    median,
    median_row,
    ratios,
    table,
)
from sumo_rl_drive.errors import ConfigError


@dataclass(frozen=True)
class Timing(Row):
    DERIVED = ("per_s", "vs_base")

    name: str
    us: float
    base_us: float = 100.0

    @property
    def per_s(self) -> float:
        return 1e6 / self.us

    @property
    def vs_base(self) -> float:
        return self.us / self.base_us


def test_median_over_rounds() -> None:
    assert median([3.0, 1.0, 2.0]) == 2.0
    assert median([4.0, 1.0, 3.0, 2.0]) == 2.5  # the mean of the two middle ones
    assert median(x for x in (5.0,)) == 5.0
    assert math.isnan(median([]))


def test_median_row_is_a_real_round() -> None:
    rows = [Timing("a", us) for us in (200.0, 100.0, 400.0)]
    assert median_row(rows, key=lambda r: r.us) is rows[0]
    even = [Timing("b", us) for us in (300.0, 100.0, 400.0, 200.0)]
    assert median_row(even, key=lambda r: r.us).us == 200.0  # the lower middle one
    assert median_row(even, key=lambda r: r.us, high=True).us == 300.0  # the upper one
    with pytest.raises(ConfigError):
        median_row([], key=lambda r: 0.0)


def test_ratios_are_round_by_round() -> None:
    assert ratios([10.0, 30.0], [5.0, 10.0]) == [2.0, 3.0]
    with pytest.raises(ValueError):
        ratios([1.0, 2.0], [1.0])


def test_interleaved_runs_each_configuration_once_per_round_in_plan_order() -> None:
    calls: list[tuple[str, int]] = []

    def measure(key: str, r: int) -> str:
        calls.append((key, r))
        return f"{key}{r}"

    samples = interleaved(["a", "b", "c"], 2, measure)
    assert calls == [("a", 0), ("b", 0), ("c", 0), ("a", 1), ("b", 1), ("c", 1)]
    assert samples == {"a": ["a0", "a1"], "b": ["b0", "b1"], "c": ["c0", "c1"]}
    with pytest.raises(ConfigError, match="rounds must be >= 1, got 0"):
        interleaved(["a"], 0, measure)
    assert calls[-1] == ("c", 1)  # refused before anything was measured


def test_row_as_dict_is_the_fields_then_the_derived_figures() -> None:
    d = Timing("x", 50.0).as_dict()
    assert list(d) == ["name", "us", "base_us", "per_s", "vs_base"]
    assert d == {"name": "x", "us": 50.0, "base_us": 100.0, "per_s": 20000.0, "vs_base": 0.5}


def test_the_json_envelope_reads_back(tmp_path: Path) -> None:
    report = Report("demo", {"tasks": ["T"], "steps": 10})
    report.add("timings", [Timing("x", 50.0), Timing("y", 25.0)])
    report.add("extra", [{"k": 1}])
    report.add("timings", [Timing("z", 10.0)])  # extends the section
    with pytest.raises(ConfigError, match="envelope"):
        report.add("settings", [])
    out = report.write(tmp_path / "demo.json")
    doc = json.loads(out.read_text())
    assert list(doc)[: len(ENVELOPE)] == list(ENVELOPE)
    assert doc["benchmark"] == "demo" and doc["sections"] == ["timings", "extra"]
    assert [r["name"] for r in doc["timings"]] == ["x", "y", "z"]
    assert doc["timings"][1]["per_s"] == 40000.0 and doc["extra"] == [{"k": 1}]
    assert doc["started"] <= doc["finished"]
    machine = doc["machine"]
    assert machine["cores"] >= 1 and len(machine["load_average"]) == 3
    assert machine["cpu"] and machine["python"].count(".") == 2
    assert set(machine["packages"]) == set(PACKAGES) and machine["packages"]["numpy"]
    back = Report.read(out)
    assert back.as_dict() == doc
    (tmp_path / "other.json").write_text(json.dumps({"vec": []}))
    with pytest.raises(ConfigError, match="not a benchmark file"):
        Report.read(tmp_path / "other.json")


def test_machine_info_is_json_ready() -> None:
    assert json.loads(json.dumps(machine_info()))["usable_cores"] >= 1


def test_table_from_rows_and_columns() -> None:
    columns = (
        Column("name", "name"),
        Column("per s", "per_s", ",.0f"),
        Column("×", "vs_base", ".2f"),
        Column("ms", lambda r: r.us / 1000, ".3f"),
        Column("note", lambda r: "fast" if r.us < 30 else ""),
    )
    t = table("timings [µs]", columns, [Timing("x", 50.0), Timing("[y]", 25.0)])
    assert [c.header for c in t.columns] == ["name", "per s", "×", "ms", "note"]
    assert t.row_count == 2
    console = Console(record=True, width=120)
    console.print(t)
    text = console.export_text()
    assert "timings [µs]" in text
    assert "20,000" in text and "0.50" in text and "0.050" in text
    assert "[y]" in text and "40,000" in text and "0.25" in text and "fast" in text
