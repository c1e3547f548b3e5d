"""Traffic demand in the simulation: flows entering at their rates along their routes, the
vehicle kinds of the mix as SUMO's own vTypes, repeatable per seed (real SUMO on
rural_junctions and long_straights)."""

from __future__ import annotations

import collections

import pytest

from sumo_rl_drive.sim import SessionConfig, SumoSession, TrafficConfig, resolve_network
from sumo_rl_drive.sim.config import FlowConfig
from sumo_rl_drive.sim.flows import PREFIX
from sumo_rl_drive.sim.vtypes import KIND_TYPES

STEPS = 1200  # 120 s


def _run(net: str, traffic: TrafficConfig, seed: int, steps: int = STEPS) -> tuple[dict, list]:
    config = SessionConfig(network=resolve_network(net), isolation="inprocess")
    session = SumoSession(config).start()
    try:
        engine = session.local_engine
        engine.configure_traffic(traffic)
        engine.reset(seed)
        entered: list[tuple[str, str, tuple[str, ...]]] = []
        api = engine.api
        for _ in range(steps):
            engine.step()
            for vid in api.simulation.getDepartedIDList():
                if vid.startswith(PREFIX):
                    entered.append((vid, api.vehicle.getTypeID(vid), api.vehicle.getRoute(vid)))
        types = collections.Counter(api.vehicle.getTypeID(v) for v in api.vehicle.getIDList())
        ids = api.vehicle.getIDList()
        lengths = {api.vehicle.getTypeID(v): api.vehicle.getLength(v) for v in ids}
        return {"types": types, "lengths": lengths, "stats": engine.traffic.flows.stats}, entered
    finally:
        session.close()


def test_flows_enter_at_their_rate_along_their_route() -> None:
    traffic = TrafficConfig(
        density=0.0,
        flows=(
            FlowConfig(edges=("J00_J10", "J30_J40"), rate=900.0),  # through J10, J20, J30
            FlowConfig(edges=("J00_J01",), rate=360.0, kind="bus", begin=30.0),
        ),
    )
    seen, entered = _run("rural_junctions", traffic, seed=3)
    first = [e for e in entered if e[0].startswith(f"{PREFIX}0.")]
    buses = [e for e in entered if e[0].startswith(f"{PREFIX}1.")]
    # Poisson means over 120 s: 30 and 9 (begin 30 s): within 3 standard deviations
    assert 30 - 3 * 30**0.5 <= len(first) <= 30 + 3 * 30**0.5
    assert 9 - 3 * 3 <= len(buses) <= 9 + 3 * 3
    for _, vtype, route in first:
        assert vtype == "srd_background"
        assert route == ("J00_J10", "J10_J20", "J20_J30", "J30_J40")
    assert {vtype for _, vtype, _ in buses} == {KIND_TYPES["bus"]}
    assert all(route[0] == "J00_J01" and len(route) > 1 for _, _, route in buses)
    assert seen["lengths"][KIND_TYPES["bus"]] == pytest.approx(12.0)  # SUMO's bus
    assert seen["stats"].entered == [len(first), len(buses)]


def test_the_mix_gives_each_kind_its_share_with_sumo_s_own_types() -> None:
    mix = {"car": 0.4, "truck": 0.3, "bus": 0.1, "motorcycle": 0.2}
    seen, _ = _run("long_straights", TrafficConfig(density=6.0, mix=mix), seed=0, steps=300)
    types = seen["types"]
    total = sum(types[t] for t in ("srd_background", *KIND_TYPES.values()))
    assert total > 150
    shares = {"car": types["srd_background"] / total}
    shares |= {k: types[v] / total for k, v in KIND_TYPES.items()}
    for kind, share in mix.items():
        assert shares[kind] == pytest.approx(share, abs=0.08), shares
    # SUMO's class defaults: truck 7.1 m, motorcycle 2.2 m; cars keep the traffic's length
    assert seen["lengths"][KIND_TYPES["truck"]] == pytest.approx(7.1)
    assert seen["lengths"][KIND_TYPES["motorcycle"]] == pytest.approx(2.2)
    assert seen["lengths"]["srd_background"] == pytest.approx(4.6)


def test_entries_repeat_with_the_seed() -> None:
    traffic = TrafficConfig(
        density=2.0,
        mix={"car": 0.5, "truck": 0.5},
        flows=(FlowConfig(edges=("J00_J10",), rate=1200.0),),
    )
    _, a = _run("rural_junctions", traffic, seed=5, steps=400)
    _, b = _run("rural_junctions", traffic, seed=5, steps=400)
    _, c = _run("rural_junctions", traffic, seed=6, steps=400)
    assert a == b and a != c and len(a) > 3
