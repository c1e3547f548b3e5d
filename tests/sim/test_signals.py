"""Traffic lights run by SUMO on rural_junctions_lights: every step's signal states, the ego's
next signal, the right of way at a red light and foes waiting at red (real SUMO, the NAVA
baseline driving among traffic)."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import pytest

from sumo_rl_drive.baselines import make_baseline
from sumo_rl_drive.road.sumo_map import SumoRoadMap
from sumo_rl_drive.sim.signals import RED_STATES, NextSignal, signal_colour

LIGHTS = ("J12", "J22", "J31", "J32")  # the four X junctions of rural_junctions_lights


@pytest.fixture(scope="module")
def lit_env() -> Any:
    env = gym.make(
        "sumo_rl_drive/AdaptiveNavigation-v0",
        scenario="AdaptiveNavigation-lights",
        sim_isolation="inprocess",
    )
    yield env
    env.close()


def test_the_road_map_knows_every_lit_link() -> None:
    road = SumoRoadMap.from_network("rural_junctions_lights")
    assert {s.tls for s in road.signals} == set(LIGHTS)
    assert SumoRoadMap.from_network("rural_junctions").signals == ()
    for s in road.signals:
        lane = road.lanes[s.lane]
        assert not lane.internal and s.to in lane.successors
        assert 0 <= s.slot < s.slots
    # a lane's links share its stop line: their slots are 0 .. slots-1, once each
    per_lane: dict[str, list[int]] = {}
    for s in road.signals:
        per_lane.setdefault(s.lane, []).append(s.slot)
    assert all(sorted(v) == list(range(len(v))) for v in per_lane.values())


def test_colours_of_the_state_characters() -> None:
    assert [signal_colour(c) for c in "GgsyYruoO"] == [
        "green", "green", "green", "yellow", "yellow", "red", "red", "off", "off",
    ]  # fmt: skip
    assert NextSignal("J12", 3, "r", 12.0).colour == "red"


def test_signals_next_signal_and_right_of_way_agree_with_sumo(lit_env: Any) -> None:
    core = lit_env.unwrapped
    baseline = make_baseline("AdaptiveNavigation-v0")
    road = core.road
    lit_lanes = {(s.tls, s.index): s.lane for s in road.signals}
    seen_states: set[str] = set()
    red_approaches = foes_at_red = near = 0
    for seed in (0, 1, 2):
        lit_env.reset(seed=seed)
        baseline.reset(lit_env)
        api = core.session.local_engine.api
        for _ in range(1500):
            _, _, terminated, truncated, info = lit_env.step(baseline.act(lit_env))
            report = core.report
            assert report.signals is not None and set(report.signals) == set(LIGHTS)
            for tls, state in report.signals.items():
                assert state == api.trafficlight.getRedYellowGreenState(tls)
            sig = report.signal
            if sig is not None:
                assert sig.state == report.signals[sig.tls][sig.link]
                assert info["next_signal"] == {
                    "id": sig.tls, "state": sig.colour, "distance": sig.distance,
                }  # fmt: skip
                lane = api.vehicle.getLaneID("ego")
                if lane == lit_lanes.get((sig.tls, sig.link)):
                    near += 1  # on the lane that ends at its stop line
                    left = api.lane.getLength(lane) - api.vehicle.getLanePosition("ego")
                    assert sig.distance == pytest.approx(left, abs=0.5)
                seen_states.add(sig.colour)
            view = report.junction
            if view is not None and not view.inside and view.state in RED_STATES:
                red_approaches += 1
                assert view.right_of_way is False and info["right_of_way"] is False
            if view is not None:
                for foe in view.foes:
                    if foe.inside:
                        continue
                    links = api.vehicle.getNextLinks(foe.vid)
                    if links and str(links[0][5]) in RED_STATES:
                        foes_at_red += 1
                        assert not foe.claim, foe
            assert not info["red_light"]
            if terminated or truncated:
                assert info["is_success"], info
                break
    assert {"red", "green"} <= seen_states
    assert red_approaches > 0 and near > 0 and foes_at_red > 0


def test_a_solo_task_on_a_lit_map_gets_a_twin_that_sees_its_lights() -> None:
    env = gym.make("sumo_rl_drive/LaneKeeping-v0", network="rural_junctions_lights")
    try:
        assert env.unwrapped.config.solo and not env.unwrapped.solo
        _, info = env.reset(seed=0)
        assert "red_light" in info and "next_signal" in info
        assert env.unwrapped.report.signals is not None
    finally:
        env.close()
    plain = gym.make("sumo_rl_drive/LaneKeeping-v0")
    try:
        assert plain.unwrapped.solo
        _, info = plain.reset(seed=0)
        assert info["next_signal"] is None and info["red_light"] is False
    finally:
        plain.close()
