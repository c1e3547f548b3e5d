"""The renderer's cost measurement (sumo-rl-drive bench render) reports every figure."""

from __future__ import annotations

from rich.console import Console

from sumo_rl_drive.bench.common import table
from sumo_rl_drive.bench.render import COLUMNS, measure_render_cost


def test_measure_render_cost_reports_every_figure() -> None:
    cost = measure_render_cost("long_straights", vehicles=4, repeats=3, frame_repeats=1)
    for key in ("observation_us", "observation_empty_us", "warp_only_us", "frame_us"):
        assert getattr(cost, key) > 0.0
    assert cost.as_dict()["observations_per_s"] == 1e6 / cost.observation_us
    assert cost.vehicles == 4
    assert cost.frame_size == (480, 480)
    assert 0.0 < cost.layer_mb < 100.0
    assert cost.as_dict()["overhead_vs_warp"] == cost.observation_us / cost.warp_only_us
    console = Console(record=True, width=200)
    console.print(table("render", COLUMNS, [cost]))
    assert "long_straights" in console.export_text()


def test_a_map_with_lights_reports_the_stop_lines_cost() -> None:
    cost = measure_render_cost("rural_junctions_lights", vehicles=4, repeats=3, frame_repeats=1)
    assert cost.observation_lights_us > 0.0 and cost.observation_lights_off_us > 0.0
    plain = measure_render_cost("rural_junctions", vehicles=4, repeats=3, frame_repeats=1)
    assert plain.observation_lights_us == 0.0
