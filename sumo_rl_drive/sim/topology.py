"""Static network topology read once from a running simulation: edges, lanes, links.

Everything here is plain Python data (picklable) derived from libsumo calls after the network
is loaded; it never changes during a session, so it is computed once per network file.

It holds only what a car may use (``sim/permissions.py``: vehicle class ``passenger``): lanes
that class may not use (sidewalks, cycle lanes, rail, bus lanes), edges without such a lane
(footways, cycleways, railways) and links it may not take are left out, so routes, lane
following, navigation instructions and traffic never lead onto them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from sumo_rl_drive.sim.errors import UnknownIdError
from sumo_rl_drive.sim.permissions import EGO_VCLASS, lane_allows


@dataclass(frozen=True)
class Link:
    """A connection from one lane to a lane of the next edge through a junction."""

    from_lane: str
    to_lane: str
    via: str  # internal lane id ("" when the network has no internal links)
    direction: str  # SUMO link direction: s t l r L R
    length: float  # length of the internal lane [m]


@dataclass(frozen=True)
class LaneInfo:
    """A lane of a normal (non-internal) edge."""

    id: str
    edge: str
    index: int  # SUMO's lane index, 0 = rightmost (which may be a sidewalk: not in the topology)
    length: float  # [m]
    width: float  # [m]
    links: tuple[Link, ...]


@dataclass(frozen=True)
class EdgeInfo:
    """A normal edge with the lanes a car may use, rightmost first (their SUMO index is in
    :class:`LaneInfo`; on an edge with a sidewalk the first is not ``<edge>_0``)."""

    id: str
    from_node: str
    to_node: str
    lanes: tuple[str, ...]
    length: float  # [m]
    markings: bool  # False where the edge is flagged without lane markings


@dataclass
class Topology:
    """Edges, lanes and junction links of a loaded network."""

    edges: dict[str, EdgeInfo]
    lanes: dict[str, LaneInfo]
    successors: dict[str, tuple[str, ...]] = field(default_factory=dict)
    component: dict[str, int] = field(default_factory=dict)
    lane_length_total: float = 0.0  # sum of the lengths of all lanes of normal edges [m]

    @classmethod
    def read(cls, api: Any, vclass: str = EGO_VCLASS) -> Topology:
        """Read the topology through the libsumo module ``api`` (a simulation must be loaded),
        keeping the lanes, edges and links that vehicles of ``vclass`` may use."""
        edges: dict[str, EdgeInfo] = {}
        lanes: dict[str, LaneInfo] = {}
        usable: dict[str, bool] = {}

        def ok(lane_id: str) -> bool:
            if lane_id not in usable:
                usable[lane_id] = lane_allows(api, lane_id, vclass)
            return usable[lane_id]

        for eid in api.edge.getIDList():
            if eid.startswith(":"):
                continue
            n = api.edge.getLaneNumber(eid)
            lane_ids = tuple(lid for lid in (f"{eid}_{i}" for i in range(n)) if ok(lid))
            if not lane_ids:
                continue  # a footway, cycleway, railway: nothing for a car
            for lid in lane_ids:
                links = tuple(
                    Link(lid, lk[0], lk[4], lk[6], float(lk[7]))
                    for lk in api.lane.getLinks(lid)
                    if ok(lk[0]) and (not lk[4] or ok(lk[4]))
                )
                index = int(lid.rsplit("_", 1)[1])
                lanes[lid] = LaneInfo(
                    lid, eid, index, api.lane.getLength(lid), api.lane.getWidth(lid), links
                )
            markings = api.edge.getParameter(eid, "markings").lower() not in {
                "none",
                "false",
                "0",
                "no",
            }
            edges[eid] = EdgeInfo(
                eid,
                api.edge.getFromJunction(eid),
                api.edge.getToJunction(eid),
                lane_ids,
                lanes[lane_ids[0]].length,
                markings,
            )
        topo = cls(edges, lanes)
        topo._derive()
        return topo

    def _derive(self) -> None:
        succ: dict[str, set[str]] = {e: set() for e in self.edges}
        for lane in self.lanes.values():
            for link in lane.links:
                to_edge = self.lanes[link.to_lane].edge if link.to_lane in self.lanes else None
                if to_edge is not None:
                    succ[lane.edge].add(to_edge)
        self.successors = {e: tuple(sorted(s)) for e, s in succ.items()}
        self.component = strongly_connected(self.successors)
        self.lane_length_total = sum(lane.length for lane in self.lanes.values())

    # ------------------------------------------------------------------ lookups
    def edge(self, eid: str) -> EdgeInfo:
        try:
            return self.edges[eid]
        except KeyError:
            raise UnknownIdError("edge", eid, self.edges, "the loaded network") from None

    def lane(self, lid: str) -> LaneInfo:
        try:
            return self.lanes[lid]
        except KeyError:
            raise UnknownIdError("lane", lid, self.lanes, "the loaded network") from None

    def links_between(self, from_edge: str, to_edge: str) -> list[Link]:
        """Links from any lane of ``from_edge`` to any lane of ``to_edge``."""
        return [
            link
            for lid in self.edge(from_edge).lanes
            for link in self.lanes[lid].links
            if link.to_lane in self.lanes and self.lanes[link.to_lane].edge == to_edge
        ]

    def choices(self, from_edge: str) -> tuple[str, ...]:
        """Edges reachable from ``from_edge`` through its end junction, U-turns excluded."""
        info = self.edge(from_edge)
        return tuple(
            e
            for e in self.successors[from_edge]
            if not (
                self.edges[e].to_node == info.from_node and self.edges[e].from_node == info.to_node
            )
        )

    def reachable_exits(self, from_edge: str) -> list[str]:
        """Edges that lead nowhere (roads leaving the map, or into a dead end) and can be
        reached from ``from_edge``, U-turns excluded; sorted."""
        seen = {from_edge}
        todo = [from_edge]
        exits = []
        while todo:
            e = todo.pop()
            nxt = self.choices(e)
            if not nxt and e != from_edge:
                exits.append(e)
            for n in nxt:
                if n not in seen:
                    seen.add(n)
                    todo.append(n)
        return sorted(exits)

    def same_component(self, a: str, b: str) -> bool:
        """Whether each edge can be reached from the other."""
        return self.component.get(a, -1) == self.component.get(b, -2)

    def largest_component(self) -> list[str]:
        """Edges of the largest strongly connected component (by total lane length)."""
        weight: dict[int, float] = {}
        for eid, c in self.component.items():
            info = self.edges[eid]
            weight[c] = weight.get(c, 0.0) + info.length * len(info.lanes)
        best = max(weight, key=lambda c: (weight[c], -c))
        return sorted(e for e, c in self.component.items() if c == best)

    def total_lane_length(self) -> float:
        """Sum of the lengths of all lanes of normal edges [m]."""
        return self.lane_length_total


def strongly_connected(graph: dict[str, tuple[str, ...]]) -> dict[str, int]:
    """Tarjan's algorithm, iterative; returns node -> component number."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    on_stack: set[str] = set()
    stack: list[str] = []
    comp: dict[str, int] = {}
    counter = 0
    n_comp = 0
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(graph[root]))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            node, it = work[-1]
            advanced = False
            for nxt in it:
                if nxt not in index:
                    index[nxt] = low[nxt] = counter
                    counter += 1
                    stack.append(nxt)
                    on_stack.add(nxt)
                    work.append((nxt, iter(graph[nxt])))
                    advanced = True
                    break
                if nxt in on_stack:
                    low[node] = min(low[node], index[nxt])
            if advanced:
                continue
            work.pop()
            if work:
                parent = work[-1][0]
                low[parent] = min(low[parent], low[node])
            if low[node] == index[node]:
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    comp[w] = n_comp
                    if w == node:
                        break
                n_comp += 1
    return comp


def _next_link(lane: LaneInfo, lanes: dict[str, LaneInfo]) -> Link | None:
    """The link a lane-following driver takes: straight on, keeping the lane index if possible."""
    best: tuple[int, int, str, Link] | None = None
    for link in lane.links:
        target = lanes.get(link.to_lane)
        if target is None:
            continue
        rank = (0 if link.direction == "s" else 1, abs(target.index - lane.index), link.to_lane)
        if best is None or rank < best[:3]:
            best = (*rank, link)
    return best[3] if best else None


def follow_lane(
    topo: Topology, lane_id: str, pos: float, distance: float
) -> tuple[str, float, list[str]] | None:
    """Walk ``distance`` [m] ahead from ``pos`` [m] on ``lane_id`` along the road.

    Returns the lane, the position on it [m] and the edges passed (first = the start lane's
    edge), or None where the road ends before.
    """
    lane = topo.lane(lane_id)
    edges = [lane.edge]
    remaining = distance + pos
    while remaining > lane.length:
        remaining -= lane.length
        link = _next_link(lane, topo.lanes)
        if link is None:
            return None
        remaining -= link.length
        lane = topo.lanes[link.to_lane]
        edges.append(lane.edge)
        if remaining < 0.0:  # the point lies inside the junction: take the next lane's start
            remaining = 0.0
    return lane.id, remaining, edges


def road_ahead(topo: Topology, lane_id: str, length: float) -> list[str]:
    """Edges a lane-following driver passes in ``length`` [m] from the start of ``lane_id``."""
    lane = topo.lane(lane_id)
    edges = [lane.edge]
    travelled = lane.length
    while travelled < length:
        link = _next_link(lane, topo.lanes)
        if link is None:
            break
        lane = topo.lanes[link.to_lane]
        edges.append(lane.edge)
        travelled += link.length + lane.length
    return edges
