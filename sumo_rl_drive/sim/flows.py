"""Traffic flows: vehicles entering the map at given rates (:class:`FlowConfig`), driven by SUMO.

Each step a flow active at that time releases a Poisson number of vehicles (mean ``rate`` x
step length), drawn from the episode's own random stream, so an episode's entries repeat with
its seed. A vehicle enters at the start of the flow's first edge (SUMO's ``best`` lane, at the
speed it allows) and follows the flow's route to its last edge, where it leaves; a one-edge
flow's vehicles are each bound for a random reachable edge. Insertion waits, in SUMO, while
the entry has no room; at most :data:`MAX_WAITING` of a flow's vehicles wait at once (the rest
of that step's entries are dropped and counted).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from sumo_rl_drive.sim.config import FlowConfig, VehicleKind
from sumo_rl_drive.sim.errors import SumoCommandError
from sumo_rl_drive.sim.vtypes import draw_speed_factor

PREFIX = "flow"
MAX_WAITING = 5  # a flow's vehicles waiting for insertion at most


@dataclass
class FlowStats:
    """Counters of one episode, per flow."""

    entered: list[int] = field(default_factory=list)  # vehicles handed to SUMO
    dropped: list[int] = field(default_factory=list)  # entries dropped: too many waiting


class Flows:
    """The flows of one episode (see the module docstring).

    Args:
        api: libsumo.
        type_of: the vType id of a vehicle kind (ready to use).
        draw_kind: draws a kind from the traffic mix with the given random stream.
        destinations: edges a one-edge flow's vehicles may be bound for.
    """

    def __init__(
        self,
        api: Any,
        type_of: Callable[[VehicleKind], str],
        draw_kind: Callable[[np.random.Generator], VehicleKind],
        destinations: Sequence[str],
    ) -> None:
        self.api = api
        self.type_of = type_of
        self.draw_kind = draw_kind
        self.destinations = list(destinations)
        self.flows: tuple[FlowConfig, ...] = ()
        self.rng = np.random.default_rng(0)
        self.ids: set[str] = set()
        self.stats = FlowStats()
        self._counter = 0
        self._routes: dict[tuple[int, str], list[str]] = {}  # (flow, vType) -> its route
        self.speed_factor_std = 0.1

    def reset(
        self, flows: tuple[FlowConfig, ...], rng: np.random.Generator, speed_factor_std: float
    ) -> None:
        """Start an episode with ``flows`` (the simulation was reloaded); each vehicle's speed
        factor is drawn by :func:`~sumo_rl_drive.sim.vtypes.draw_speed_factor`."""
        self.flows = flows
        self.rng = rng
        self.speed_factor_std = speed_factor_std
        self.ids = set()
        self.stats = FlowStats([0] * len(flows), [0] * len(flows))
        self._counter = 0
        self._routes = {}

    def after_step(self, now: float, step_length: float, arrived: Sequence[str]) -> int:
        """Drop arrived vehicles and release this step's entries; returns how many entered."""
        for vid in arrived:
            self.ids.discard(vid)
        entered = 0
        for i, flow in enumerate(self.flows):
            if now < flow.begin or (flow.end is not None and now > flow.end):
                continue
            n = int(self.rng.poisson(flow.rate / 3600.0 * step_length))
            for _ in range(n):
                if self._waiting(i) >= MAX_WAITING:
                    self.stats.dropped[i] += 1
                    continue
                if self._enter(i, flow):
                    entered += 1
        return entered

    def resync(self, alive: set[str]) -> None:
        """Forget vehicles SUMO dropped."""
        self.ids &= alive

    def _waiting(self, i: int) -> int:
        mine = f"{PREFIX}{i}."
        return sum(1 for v in self.api.simulation.getPendingVehicles() if v.startswith(mine))

    def _route(self, i: int, flow: FlowConfig, vtype: str) -> list[str]:
        """The route of flow ``i`` for ``vtype`` (SUMO's fastest through its edges)."""
        key = (i, vtype)
        got = self._routes.get(key)
        if got is not None:
            return got
        edges = list(flow.edges)
        if len(edges) == 1:
            return []  # a random destination per vehicle
        route = [edges[0]]
        for a, b in itertools.pairwise(edges):
            leg = self.api.simulation.findRoute(a, b, vtype).edges
            if not leg:
                raise SumoCommandError(
                    f"traffic flow {i} ({' -> '.join(flow.edges)})",
                    f"no route from {a!r} to {b!r} for vType {vtype!r}",
                )
            route.extend(list(leg)[1:])
        self._routes[key] = route
        return route

    def _enter(self, i: int, flow: FlowConfig) -> bool:
        kind = flow.kind if flow.kind is not None else self.draw_kind(self.rng)
        vtype = self.type_of(kind)
        route = self._route(i, flow, vtype)
        if not route:
            origin = flow.edges[0]
            for _ in range(5):
                dest = self.destinations[int(self.rng.integers(len(self.destinations)))]
                if dest != origin:
                    route = list(self.api.simulation.findRoute(origin, dest, vtype).edges)
                    if route:
                        break
            if not route:
                return False
        vid = f"{PREFIX}{i}.{self._counter}"
        self._counter += 1
        rid = f"{PREFIX}route.{vid}"
        try:
            self.api.route.add(rid, route)
            self.api.vehicle.add(
                vid, rid, typeID=vtype, depart="now", departLane="best", departPos="base",
                departSpeed="max",
            )  # fmt: skip
        except self.api.TraCIException:
            return False  # e.g. a kind its first lane does not admit
        self.api.vehicle.setSpeedFactor(vid, draw_speed_factor(self.rng, self.speed_factor_std))
        self.ids.add(vid)
        self.stats.entered[i] += 1
        return True
