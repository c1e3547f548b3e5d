"""bench.envs: the comparison with the peer as rows and tables (built from rows, no SUMO)."""

from __future__ import annotations

from rich.console import Console

from sumo_rl_drive.bench.common import median_row, table
from sumo_rl_drive.bench.envs import (
    ENV_COLUMNS,
    SIM_SECONDS_COLUMNS,
    EnvBenchRow,
    PeerComparison,
)
from sumo_rl_drive.bench.peers import PeerBenchRow


def _comparison() -> PeerComparison:
    row = EnvBenchRow("T", 10, 200.0, 1, 1.0, 100.0, with_resets_us=250.0, cpu_with_resets_us=300.0)
    return PeerComparison(
        envs=[row], peer=PeerBenchRow("peer", 50.0, 1.0), env_rounds={"T": [5000.0, 10000.0]},
        peer_rounds=[50.0, 100.0],
    )  # fmt: skip


def test_env_row_derived_figures() -> None:
    d = _comparison().envs[0].as_dict()
    assert d["steps_per_s"] == 5000.0 and d["steps_per_s_with_resets"] == 4000.0
    assert d["vs_floor"] == 2.0 and d["over_floor_us"] == 100.0
    assert d["target_step_us"] == 140.0  # a vector task: the floor + 40 µs


def test_peer_rows_carry_the_rounds_and_ratios() -> None:
    c = _comparison()
    (env,) = c.env_dicts()
    assert env["task"] == "T" and env["rounds_steps_per_s"] == [5000.0, 10000.0]
    peer, ours = c.sim_seconds_rows()
    assert peer.peer and peer.ratio_median == 1.0 and peer.rounds_steps_per_s == (50.0, 100.0)
    assert peer.as_dict()["sim_seconds_per_s"] == 50.0
    assert not ours.peer and ours.name == "T" and ours.ratio_rounds == tuple(c.ratios("T"))
    assert ours.ratio_median == c.median_ratio("T") and ours.sim_seconds_per_s == 500.0
    none = PeerComparison(envs=c.envs, peer=None, env_rounds=c.env_rounds, peer_rounds=[])
    assert none.sim_seconds_rows() == [] and none.ratios("T") == []


def test_the_tables_show_every_column() -> None:
    c = _comparison()
    console = Console(record=True, width=250)
    console.print(table("envs", ENV_COLUMNS, c.envs))
    console.print(table("peers", SIM_SECONDS_COLUMNS, c.sim_seconds_rows()))
    text = console.export_text()
    assert "5,000" in text and "× floor" in text and "2.0" in text
    assert "50.0 100.0" in text  # the peer's rounds [steps/s]
    assert "10.0 10.0" in text  # ours over the peer, round by round


def test_peer_ratios_are_per_round_and_the_median_row_is_a_real_round() -> None:
    rows = [EnvBenchRow("T", 10, us, 1, 1.0, 5.0) for us in (200.0, 100.0, 400.0)]
    assert median_row(rows, key=lambda r: r.step_us).step_us == 200.0
    peer = PeerBenchRow("peer", 50.0, 1.0)
    comparison = PeerComparison(
        envs=[rows[0]], peer=peer, env_rounds={"T": [5000.0, 10000.0, 2500.0]},
        peer_rounds=[50.0, 100.0, 25.0],
    )  # fmt: skip
    # 0.1 s steps: 500 / 50, 1000 / 100, 250 / 25 simulated seconds per second
    assert comparison.ratios("T") == [10.0, 10.0, 10.0]
    assert comparison.median_ratio("T") == 10.0
