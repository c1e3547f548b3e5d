"""The isolation benchmark (sumo-rl-drive bench isolation) runs and reports sane figures."""

from __future__ import annotations

import pytest
from rich.console import Console

from sumo_rl_drive.bench.common import table
from sumo_rl_drive.bench.isolation import COLUMNS, bench_isolation


def test_bench_isolation_times_both_ways() -> None:
    (row,) = bench_isolation(["CruiseControl-v0"], steps=60, rounds=1)
    assert row.task == "CruiseControl-v0" and row.steps == 60
    assert row.inprocess_step_us > 0 and row.process_step_us > 0
    assert row.worker_env_step_us > 0 and row.worker_env_loop_us > 0
    assert row.step_ratio == pytest.approx(row.process_step_us / row.inprocess_step_us)
    assert row.worker_env_step_ratio == pytest.approx(
        row.worker_env_step_us / row.inprocess_step_us
    )
    assert row.as_dict()["loop_ratio"] == pytest.approx(row.loop_ratio)
    with pytest.raises(ValueError, match="rounds"):
        bench_isolation(["CruiseControl-v0"], rounds=0)
    console = Console(record=True, width=200)
    console.print(table("isolation", COLUMNS, [row]))
    assert "CruiseControl-v0" in console.export_text()
