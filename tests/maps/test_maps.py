"""The bundled maps: they rebuild from their sources and have the specified features."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import sumolib

from sumo_rl_drive.maps import build_map, normalized_net_xml
from sumo_rl_drive.sim import BUNDLED_MAPS, resolve_network


@pytest.fixture(scope="module")
def nets() -> dict[str, sumolib.net.Net]:
    return {
        m: sumolib.net.readNet(str(resolve_network(m)), withInternal=True) for m in BUNDLED_MAPS
    }


@pytest.mark.parametrize("name", BUNDLED_MAPS)
def test_sources_rebuild_the_committed_network(name: str, tmp_path: Path) -> None:
    built = build_map(name, output_dir=tmp_path)
    assert normalized_net_xml(built) == normalized_net_xml(resolve_network(name)), (
        f"networks/{name}: the committed .net.xml is stale; run 'sumo-rl-drive networks build'"
    )


def _forward_loop(net: sumolib.net.Net, start: str) -> tuple[list[str], float]:
    """Follow the single non-U-turn successor from ``start`` until back; returns edges, length."""
    edges, length = [start], 0.0
    edge = net.getEdge(start)
    while True:
        length += edge.getLength()
        outs = [e for e in edge.getOutgoing() if e.getToNode() != edge.getFromNode()]
        assert len(outs) == 1, f"{edge.getID()} branches: {[e.getID() for e in outs]}"
        nxt = outs[0]
        conns = edge.getOutgoing()[nxt]
        length += min(
            (c.getViaLaneID() and net.getLane(c.getViaLaneID()).getLength()) or 0 for c in conns
        )
        if nxt.getID() == start:
            return edges, length
        edges.append(nxt.getID())
        edge = nxt


def _signed_curvatures(shape: list[tuple[float, float]]) -> np.ndarray:
    p = np.asarray(shape)[:, :2]
    if len(p) < 3:
        return np.zeros(0)
    a, b, c = p[:-2], p[1:-1], p[2:]
    cross = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    la = np.linalg.norm(b - a, axis=1)
    lb = np.linalg.norm(c - b, axis=1)
    lc = np.linalg.norm(c - a, axis=1)
    return 2 * cross / np.maximum(la * lb * lc, 1e-9)


def test_highway_eight_lap_lanes_curves(nets: dict[str, sumolib.net.Net]) -> None:
    net = nets["highway_eight"]
    for start in ("bridge", "-bridge"):
        edges, lap = _forward_loop(net, start)
        assert lap >= 2800.0, f"lap from {start}: {lap:.0f} m"
        # one lap at 50 km/h takes more than 2000 steps of 0.1 s
        assert lap / (50 / 3.6) / 0.1 > 2000
        radii_left, radii_right = set(), set()
        for eid in edges:
            edge = net.getEdge(eid)
            assert edge.getLaneNumber() >= 3
            for lane in edge.getLanes():
                assert 3.5 <= lane.getWidth() <= 4.0
            k = _signed_curvatures(edge.getLanes()[0].getShape())
            k = k[np.abs(k) > 1e-4]
            if len(k):
                r = round(1 / float(np.median(np.abs(k))), -1)
                (radii_left if np.median(k) > 0 else radii_right).add(r)
        assert len(radii_left) >= 2 and len(radii_right) >= 2, (radii_left, radii_right)


def _densify(shape: list[tuple[float, float, float]], step: float = 1.0) -> np.ndarray:
    p = np.asarray(shape, dtype=float)
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(p[:, :2], axis=0), axis=1))])
    t = np.arange(0.0, s[-1], step)
    return np.stack([np.interp(t, s, p[:, k]) for k in range(3)], axis=1)


def test_highway_eight_overpass_has_no_junction(nets: dict[str, sumolib.net.Net]) -> None:
    net = nets["highway_eight"]
    bridge, under = net.getEdge("bridge"), net.getEdge("underpass")
    nodes = {bridge.getFromNode(), bridge.getToNode()} & {under.getFromNode(), under.getToNode()}
    assert not nodes, "the carriageways must cross without a shared node"
    # where the two cross in plan view, the bridge is at least 5 m above the road below
    b = _densify(bridge.getLanes()[0].getShape3D())
    u = _densify(under.getLanes()[0].getShape3D())
    d = np.linalg.norm(b[:, None, :2] - u[None, :, :2], axis=2)
    i, j = np.unravel_index(np.argmin(d), d.shape)
    assert d[i, j] < 2.0
    assert b[i, 2] - u[j, 2] >= 5.0
    crossing_junctions = [n for n in net.getNodes() if math.hypot(*n.getCoord()[:2]) < 50.0]
    assert crossing_junctions == []


def test_long_straights(nets: dict[str, sumolib.net.Net]) -> None:
    net = nets["long_straights"]
    straight = [
        e
        for e in net.getEdges()
        if len(e.getShape()) == 2 and e.getLength() >= 1500.0 and e.getLaneNumber() >= 2
    ]
    assert len(straight) >= 2
    # 280 steps at a top speed of 200 km/h cover less than the straight (an upper bound)
    assert min(e.getLength() for e in straight) > 280 * 0.1 * 200 / 3.6


def test_rural_junctions(nets: dict[str, sumolib.net.Net]) -> None:
    net = nets["rural_junctions"]
    degree = {
        n.getID(): len(
            {
                e.getID().lstrip("-")
                for e in n.getIncoming() + n.getOutgoing()
                if e.getFunction() != "internal"
            }
        )
        for n in net.getNodes()
    }
    t = [n for n, d in degree.items() if d == 3]
    x = [n for n, d in degree.items() if d >= 4]
    assert len(t) + len(x) >= 12 and t and x
    # narrow two-lane roads: mostly one lane per direction, lanes at most 3.25 m wide
    edges = net.getEdges()
    single = [e for e in edges if e.getLaneNumber() == 1]
    assert len(single) > len(edges) / 2
    assert all(lane.getWidth() <= 3.25 for e in edges for lane in e.getLanes())
    unmarked = [e for e in edges if e.getParam("markings") == "none"]
    assert 2 <= len(unmarked) < len(edges)
    directions = {c.getDirection() for e in edges for cs in e.getOutgoing().values() for c in cs}
    assert {"s", "l", "r"} <= directions
    assert "t" not in directions  # no U-turns


@pytest.mark.parametrize("name", BUNDLED_MAPS)
def test_overview_renders(name: str, tmp_path: Path) -> None:
    from sumo_rl_drive.maps.overview import render_overview

    out = render_overview(name, tmp_path / f"{name}.png", dpi=40)
    import cv2

    img = cv2.imread(str(out))
    assert img is not None and min(img.shape[:2]) > 60 and max(img.shape[:2]) > 300
    # roads (dark grey) cover a visible part of the picture
    grey = np.all(np.abs(img.astype(int) - 0x4A) < 12, axis=2).mean()
    assert grey > 0.01
