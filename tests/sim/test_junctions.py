"""SUMO traffic treats an ego twin at junctions as one of its own, and the junction view tells
who has the right of way: staged on rural_junctions and on a netgenerate grid (real SUMO).

Each case picks its links from the network's junction logic (so both networks stage the same
relations), moves the ego along them with ``step_egos`` as the envs do, and lets SUMO drive the
other vehicle.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from pathlib import Path

import pytest

from sumo_rl_drive.sim import SessionConfig, SumoSession, resolve_network
from sumo_rl_drive.sim.egos import EgoMove
from sumo_rl_drive.sim.engine import SumoEngine
from sumo_rl_drive.sim.junctions import JunctionLogic, collision_fault
from tests.helpers.junction_stage import LanePath, Stage, find_pair, links
from tests.helpers.networks import netgenerate_grid

GRID = ("--grid.number", "3", "--grid.length", "120", "--default.lanenumber", "1")


@pytest.fixture(scope="module", params=["rural_junctions", "grid"])
def staged(
    request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory
) -> Iterator[tuple[SumoEngine, JunctionLogic]]:
    if request.param == "grid":
        net: Path = netgenerate_grid(tmp_path_factory.mktemp("grid") / "grid.net.xml", *GRID)
    else:
        net = resolve_network(request.param)
    session = SumoSession(SessionConfig(network=net, isolation="inprocess")).start()
    try:
        yield session.local_engine, JunctionLogic.read(net)
    finally:
        session.close()


def _reverse(engine: SumoEngine, a: str, b: str) -> bool:
    """Whether edges ``a`` and ``b`` join the same two nodes in opposite directions."""
    ea, eb = engine.topology.edges[a], engine.topology.edges[b]
    return ea.from_node == eb.to_node and ea.to_node == eb.from_node


def test_logic_matches_sumo_link_states(staged: tuple[SumoEngine, JunctionLogic]) -> None:
    """A link SUMO marks major ("M") yields to nobody in the logic; a minor one ("m") that
    crosses a major one yields to it."""
    engine, logic = staged
    api = engine.api
    checked = 0
    for lane in engine.topology.lanes:
        for link in api.lane.getLinks(lane):
            via, state = str(link[4]), str(link[5])
            if not via or logic.junction(via) is None:
                continue
            others = [k for k in logic.link_of if logic.crosses(via, k)]
            if state == "M":
                assert not any(logic.yields(via, k) for k in others), via
                checked += 1
            elif state == "m" and others:
                assert any(logic.yields(via, k) for k in others), via
                checked += 1
    assert checked > 10


def test_crossing_with_priority(staged: tuple[SumoEngine, JunctionLogic]) -> None:
    """The ego goes straight on the major road; a SUMO vehicle whose link yields to the ego's,
    timed to meet it, waits: no collision, and the view shows the foe yielding."""
    engine, logic = staged
    ego, foe = find_pair(
        engine,
        logic,
        lambda a, b: a.direction == "s" and logic.yields(b.via, a.via)
        and not logic.yields(a.via, b.via),
    )  # fmt: skip
    for ego_before in (50.0, 55.0, 60.0, 65.0):
        stage = Stage.start(engine, ego, foe, ego_before, 12.0, 55.0, 12.0)
        seen_yielding = False
        for _ in range(120):
            view = stage.step(12.0).egos["ego"].junction
            if view is not None and not view.inside:
                assert view.right_of_way is True
                f = view.foe("foe")
                seen_yielding |= f is not None and f.foe_yields and not f.ego_yields
        assert stage.collisions == 0, f"{ego_before} m"
        assert seen_yielding
        assert stage.foe_min_speed < 10.0  # it slowed down for the ego


def test_standing_in_the_junction(staged: tuple[SumoEngine, JunctionLogic]) -> None:
    """The ego enters on the major road and stops inside the junction, on the crossing; the
    SUMO vehicle of the minor road waits for it to the end, then goes once the ego leaves."""
    engine, logic = staged
    ego, foe = find_pair(
        engine, logic, lambda a, b: a.direction == "s" and logic.yields(b.via, a.via)
    )
    stage = Stage.start(engine, ego, foe, 8.0, 4.0, 45.0, 12.0)
    api = engine.api
    stand_at = stage.path.stop_line + 0.5 * api.lane.getLength(ego.via)
    entered_with = None
    for _ in range(300):
        view = stage.step(4.0 if stage.s < stand_at else 0.0).egos["ego"].junction
        if view is not None and view.inside:
            entered_with = view.right_of_way
    assert stage.collisions == 0
    assert entered_with is True
    # the foe stands still before the ego's path: at its stop line or inside, not past
    assert api.vehicle.getSpeed("foe") < 0.1
    assert api.vehicle.getRoadID("foe") != foe.to_edge
    for _ in range(150):  # the ego drives on; the foe follows
        stage.step(6.0)
    assert stage.collisions == 0
    assert "foe" not in api.vehicle.getIDList() or api.vehicle.getRoadID("foe") == foe.to_edge


def test_turning_left_across_oncoming_traffic(staged: tuple[SumoEngine, JunctionLogic]) -> None:
    """The ego turns left across the oncoming major lane: the view denies it the right of way
    while the oncoming SUMO vehicle has a claim; an ego that waits at its stop line for the
    right of way and then turns meets nobody."""
    engine, logic = staged
    ego, foe = find_pair(
        engine,
        logic,
        lambda a, b: a.direction == "l" and b.direction == "s"
        and logic.yields(a.via, b.via) and _reverse(engine, a.from_edge, b.to_edge),
    )  # fmt: skip
    stage = Stage.start(engine, ego, foe, 30.0, 8.0, 60.0, 12.0)
    denied = waited = False
    speed = 8.0
    for _ in range(300):
        view = stage.step(speed).egos["ego"].junction
        to_stop = stage.path.stop_line - 1.0 - stage.s
        if view is not None and not view.inside and view.right_of_way is False:
            denied = True
            speed = max(min(speed, 2.0 * to_stop), 0.0)  # brake to the stop line
            waited |= speed < 0.5
        else:
            speed = min(speed + 0.3, 8.0)
        if stage.s > stage.path.stop_line + stage.path.passage + 10.0:
            speed = 0.0  # across: stay on the road it turned into
    assert denied and waited
    assert stage.collisions == 0
    assert engine.api.vehicle.getRoadID("ego") == ego.to_edge


def test_entering_against_priority_is_the_egos_fault(
    staged: tuple[SumoEngine, JunctionLogic],
) -> None:
    """The ego drives into its minor link without stopping while a major SUMO vehicle comes:
    the view says it had no right of way, SUMO's vehicle brakes where it can, and a collision
    that still happens is the ego's fault."""
    engine, logic = staged
    ego, foe = find_pair(
        engine,
        logic,
        lambda a, b: b.direction == "s" and logic.yields(a.via, b.via)
        and not logic.yields(b.via, a.via),
    )  # fmt: skip
    hits = 0
    for foe_before in (12.0, 16.0, 20.0, 30.0):
        stage = Stage.start(engine, ego, foe, 10.0, 8.0, foe_before, 13.0)
        entered_without = False
        for _ in range(60):
            out = stage.step(8.0)
            report = out.egos["ego"]
            view = report.junction
            if view is not None and view.inside:
                entered_without |= view.right_of_way is False
            for other, _kind in report.sumo_collisions:
                n = report.neighbours
                speed = float(n.speed[n.ids.index(other)]) if other in n.ids else None
                assert collision_fault(view, other, 8.0, speed) == "ego"
                hits += 1
            if report.sumo_collisions:
                break
        assert entered_without, f"foe {foe_before} m out"
    assert hits >= 1  # the closest one cannot stop


def test_view_names_the_links(staged: tuple[SumoEngine, JunctionLogic]) -> None:
    """Approaching, the view gives the ego's junction, link, distance to the stop line and
    SUMO's link state; inside, it keeps the junction."""
    engine, logic = staged
    ego, foe = find_pair(engine, logic, lambda a, b: True)
    stage = Stage.start(engine, ego, foe, 30.0, 5.0, 70.0, 0.0)
    view = stage.step(5.0).egos["ego"].junction
    assert view is not None and not view.inside
    assert view.junction == logic.junction(ego.via) and view.link == ego.via
    assert view.distance == pytest.approx(29.5, abs=0.6)
    states = {str(k[4]): str(k[5]) for k in engine.api.lane.getLinks(ego.from_lane)}
    assert view.state == states[ego.via]
    for _ in range(80):
        out = stage.step(5.0)
        v = out.egos["ego"].junction
        if stage.ego_inside and stage.s < stage.path.stop_line + 2.0 and v is not None:
            assert v.inside and v.junction == logic.junction(ego.via)


def test_twin_stays_on_the_connection_it_drives(staged: tuple[SumoEngine, JunctionLogic]) -> None:
    """Through every junction passage (front bumper 0.5 m outside the lane, as in tight
    turns), SUMO maps the twin onto the lanes of its own connection and keeps its route; freely
    mapped (keepRoute 2 alone) it once jumped onto another connection ending on the same lane
    and lost the route beyond."""
    engine, logic = staged
    api = engine.api
    passages = [k for k in links(engine) if logic.junction(k.via) is not None]
    assert len(passages) > 10
    for link in passages:
        engine.reset(1)
        path = LanePath(api, link)
        s = path.stop_line - 6.0
        engine.add_ego("ego", link.from_lane, s, 5.0)
        engine.set_ego_route("ego", [link.from_edge, link.to_edge])
        own = set(path.lanes)
        outside = {"r": 0.5, "R": 0.5, "l": -0.5, "L": -0.5}.get(link.direction, 0.0)
        while s < path.stop_line + path.passage + 3.0:
            s += 0.5
            m = path.move("ego", s)
            a = math.radians(m.angle)  # left of the heading: (-cos a, sin a)
            engine.step_egos(
                [EgoMove("ego", m.x - outside * math.cos(a), m.y + outside * math.sin(a), m.angle)]
            )
            assert api.vehicle.getLaneID("ego") in own, (link, s)
            assert link.to_edge in api.vehicle.getRoute("ego"), (link, s)
        api.vehicle.remove("ego")


def test_the_logic_of_a_gzipped_network_is_the_same(tmp_path: Path) -> None:
    """A ``.net.xml.gz`` (SUMO's fkk_in ships one) is read as the plain file."""
    import gzip
    import shutil

    plain = resolve_network("rural_junctions")
    packed = tmp_path / "rural_junctions.net.xml.gz"
    with open(plain, "rb") as src, gzip.open(packed, "wb") as dst:
        shutil.copyfileobj(src, dst)
    a, b = JunctionLogic.read(plain), JunctionLogic.read(packed)
    assert a.link_of and a.link_of == b.link_of and a.response == b.response
    assert a.foes == b.foes
