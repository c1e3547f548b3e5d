"""Background traffic: SUMO-driven vehicles on random routes, topped up as they leave, of the
kinds of the traffic's mix, and the flows entering at rates (:mod:`sumo_rl_drive.sim.flows`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from sumo_rl_drive.sim.config import TrafficConfig, VehicleKind
from sumo_rl_drive.sim.flows import Flows
from sumo_rl_drive.sim.topology import Topology
from sumo_rl_drive.sim.vtypes import KIND_TYPES, draw_speed_factor, ensure_vtype

BACKGROUND_TYPE = "srd_background"
PREFIX = "bg."


@dataclass
class TrafficStats:
    """Counters of one episode."""

    spawned: int = 0
    arrived: int = 0
    failed_spawns: int = 0


class BackgroundTraffic:
    """Keeps a target number of background vehicles on random routes.

    Vehicles are inserted at random positions on random edges of the largest strongly connected
    part of the network (never within ``min_spawn_distance`` of an ego), each with a route to a
    random reachable edge. Only lanes and edges a passenger car may use count (the topology
    holds no others): no vehicle departs on a sidewalk, a cycleway or rail, none on a one-way
    street it could not leave (the part is strongly connected) and none on a dead end. A vehicle
    near the end of its route gets a new random destination, so on closed maps vehicles roam;
    where they do leave the map, new ones replace them.

    Each vehicle's kind is drawn from the mix (only where it holds more than one kind, so a
    car-only mix draws what it always drew); trucks, buses and motorcycles are SUMO's own
    vTypes and route by their own permissions.
    """

    def __init__(self, api: Any, topology: Topology) -> None:
        self.api = api
        self.topo = topology
        self.config = TrafficConfig()
        self.rng = np.random.default_rng(0)
        self.ids: set[str] = set()
        self.stats = TrafficStats()
        self._counter = 0
        self._egos: tuple[str, ...] = ()
        self._edges = topology.largest_component()  # destinations
        # origins: not a dead end (an edge whose only way on is a U-turn)
        self._origins = [e for e in self._edges if topology.choices(e)] or self._edges
        weights = np.array(
            [self.topo.edges[e].length * len(self.topo.edges[e].lanes) for e in self._origins]
        )
        self._weights = weights / weights.sum()
        self._type_ready = False
        self._step_length: float | None = None  # SUMO's step [s], asked once per episode
        self._kinds: tuple[VehicleKind, ...] = ("car",)
        self._shares = np.ones(1)
        self.flows = Flows(api, self.type_of, self.draw_kind, self._edges)

    # ------------------------------------------------------------------ lifecycle
    def configure(self, config: TrafficConfig) -> None:
        """Use ``config`` from the next reset on."""
        self.config = config
        kinds, shares = config.kinds()
        self._kinds, self._shares = kinds, np.array(shares)

    def reset(
        self,
        rng: np.random.Generator,
        egos: tuple[str, ...] = (),
        flow_rng: np.random.Generator | None = None,
    ) -> None:
        """Start an episode: forget old vehicles (the simulation was reloaded) and populate;
        ``flow_rng``: the flows' own random stream (default: a child of ``rng``'s seed, which
        leaves ``rng``'s draws as they were)."""
        self.rng = rng
        if flow_rng is None:
            seq = rng.bit_generator.seed_seq
            assert isinstance(seq, np.random.SeedSequence)
            flow_rng = np.random.default_rng(seq.spawn(1)[0])
        self.flows.reset(self.config.flows, flow_rng, self.config.speed_factor_std)
        self.ids = set()
        self.stats = TrafficStats()
        self._counter = 0
        self._egos = egos
        self._type_ready = False
        self._step_length = None
        self._fill(limit=None)

    def set_egos(self, egos: tuple[str, ...]) -> None:
        """Vehicles near which no background vehicle is inserted."""
        self._egos = egos

    def fill(self) -> None:
        """Insert vehicles up to the target number now."""
        self._fill(limit=None)

    def target(self) -> int:
        return self.config.target_count(self.topo.total_lane_length())

    def count(self) -> int:
        """Background vehicles in the simulation or waiting for insertion (flows' too)."""
        return len(self.ids) + len(self.flows.ids)

    def vehicle_ids(self) -> list[str]:
        return sorted(self.ids | self.flows.ids)

    def type_of(self, kind: VehicleKind) -> str:
        """The vType id of a vehicle kind (made ready for this episode)."""
        self._ensure_type()
        return BACKGROUND_TYPE if kind == "car" else KIND_TYPES[kind]

    def draw_kind(self, rng: np.random.Generator) -> VehicleKind:
        """A kind drawn from the mix (no draw where it holds one kind)."""
        if len(self._kinds) == 1:
            return self._kinds[0]
        return self._kinds[int(rng.choice(len(self._kinds), p=self._shares))]

    # ------------------------------------------------------------------ per step
    def after_step(self, arrived: tuple[str, ...], now: float | None = None) -> None:
        """Book-keeping after a simulation step: drop arrived vehicles, extend routes, top up;
        ``now``: the simulation time [s] when the caller has it (else read here)."""
        if not self.ids and not self.flows.ids and self.config.empty:
            return  # no traffic, none to come
        for vid in arrived:
            if vid in self.ids:
                self.ids.discard(vid)
                self.stats.arrived += 1
            elif vid in self.flows.ids:
                self.stats.arrived += 1
        flows = self.flows
        if not self.ids and self.target() == 0 and not flows.flows and not flows.ids:
            return
        if self._step_length is None:
            self._step_length = self.api.simulation.getDeltaT()
        if now is None:
            now = self.api.simulation.getTime()
        if flows.flows or flows.ids:
            self.stats.spawned += flows.after_step(now, self._step_length, arrived)
        step = round(now / self._step_length)
        if step % 10 == 0:
            self._resync()
            self._extend_routes()
        if len(self.ids) < self.target():
            self._fill(limit=self.config.max_spawns_per_step)

    # ------------------------------------------------------------------ internals
    def _ensure_type(self) -> None:
        if self._type_ready:
            return
        cfg = self.config
        ensure_vtype(
            self.api, BACKGROUND_TYPE, cfg.length, cfg.width, (40, 120, 220, 255),
            imperfection=cfg.sigma,
        )  # fmt: skip
        for kind, vtype in KIND_TYPES.items():  # SUMO's own (sim/vtypes.add.xml)
            if kind in self._kinds or any(f.kind == kind for f in cfg.flows):
                self.api.vehicletype.setImperfection(vtype, cfg.sigma)
        self._type_ready = True

    def _ego_positions(self) -> np.ndarray:
        pts = []
        known = set(self.api.vehicle.getIDList())
        for ego in self._egos:
            if ego in known:
                pts.append(self.api.vehicle.getPosition(ego))
        return np.asarray(pts, dtype=float).reshape(-1, 2)

    def _fill(self, limit: int | None) -> None:
        missing = self.target() - len(self.ids)
        if limit is not None:
            missing = min(missing, limit)
        if missing <= 0:
            return
        self._ensure_type()
        egos = self._ego_positions()
        for _ in range(missing):
            for _attempt in range(10):
                if self._spawn_one(egos):
                    break
            else:
                self.stats.failed_spawns += 1

    def _random_destination(self, origin: str, vtype: str = "") -> list[str] | None:
        for _ in range(5):
            dest = self._edges[int(self.rng.integers(len(self._edges)))]
            if dest == origin:
                continue
            route = self.api.simulation.findRoute(origin, dest, vtype)
            if route.edges:
                return list(route.edges)
        return None

    def _spawn_one(self, egos: np.ndarray) -> bool:
        origin = self._origins[int(self.rng.choice(len(self._origins), p=self._weights))]
        info = self.topo.edges[origin]
        # a lane a car may use (the topology holds no others: not ``<edge>_0`` where that is a
        # sidewalk)
        lane_index = self.topo.lanes[info.lanes[int(self.rng.integers(len(info.lanes)))]].index
        pos = float(self.rng.uniform(0.0, max(info.length - 1.0, 0.1)))
        if len(egos) and self.config.min_spawn_distance > 0:
            xy = np.asarray(self.api.simulation.convert2D(origin, pos, lane_index))
            if np.min(np.linalg.norm(egos - xy, axis=1)) < self.config.min_spawn_distance:
                return False
        kind = self.draw_kind(self.rng)
        vtype = self.type_of(kind)
        edges = self._random_destination(origin, "" if kind == "car" else vtype)
        if edges is None:
            return False
        vid = f"{PREFIX}{self._counter}"
        self._counter += 1
        rid = f"{PREFIX}route.{vid}"
        self.api.route.add(rid, edges)
        speed_factor = draw_speed_factor(self.rng, self.config.speed_factor_std)
        try:
            self.api.vehicle.add(
                vid,
                rid,
                typeID=vtype,
                depart="now",
                departLane=str(lane_index),
                departPos=f"{pos:.2f}",
                departSpeed="max",
            )
        except self.api.TraCIException:
            if kind == "car":
                raise
            return False  # a lane the kind may not use
        self.api.vehicle.setSpeedFactor(vid, speed_factor)
        self.ids.add(vid)
        self.stats.spawned += 1
        return True

    def _resync(self) -> None:
        """Forget vehicles SUMO dropped (insertion gave up, teleported off the map)."""
        alive = set(self.api.vehicle.getIDList()) | set(self.api.simulation.getPendingVehicles())
        self.ids &= alive
        self.flows.resync(alive)

    def _extend_routes(self) -> None:
        veh = self.api.vehicle
        for vid in sorted(self.ids):
            try:
                index = veh.getRouteIndex(vid)
            except self.api.TraCIException:
                continue
            if index < 0:  # not inserted yet
                continue
            route = veh.getRoute(vid)
            if index >= len(route) - 2:
                vtype = veh.getTypeID(vid)
                own = "" if vtype == BACKGROUND_TYPE else vtype
                tail = self._random_destination(route[-1], own)
                if tail:
                    veh.setRoute(vid, list(route[index:]) + tail[1:])
