"""The object that owns libsumo in the process where the simulation runs.

:class:`SumoEngine` is what :class:`~sumo_rl_drive.sim.session.SumoSession` drives, either in
this process or inside a worker process (then through a proxy with the same methods). Its
methods take and return plain, picklable values so that both work alike.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sumo_rl_drive.sim.config import (
    FrontVehicleConfig,
    ObstacleConfig,
    SessionConfig,
    TrafficConfig,
)
from sumo_rl_drive.sim.egos import EGO_TYPE, EgoMove, EgoReport, EgoStep, StepReport
from sumo_rl_drive.sim.errors import SumoSessionError, UnknownIdError
from sumo_rl_drive.sim.front_vehicle import FrontVehicle
from sumo_rl_drive.sim.neighbours import NO_NEIGHBOURS, NeighbourQuery, Neighbours
from sumo_rl_drive.sim.netfile import check_network_file, sumo_complaint
from sumo_rl_drive.sim.obstacles import Obstacles
from sumo_rl_drive.sim.protocol import EpisodeSpec
from sumo_rl_drive.sim.routing import Route, Router
from sumo_rl_drive.sim.seeding import EpisodeSeeds
from sumo_rl_drive.sim.sumo_home import ensure_sumo_home_env
from sumo_rl_drive.sim.topology import Topology, road_ahead
from sumo_rl_drive.sim.traffic import BackgroundTraffic
from sumo_rl_drive.sim.vtypes import ensure_vtype

EGO_ROUTE_AHEAD = 400.0  # the ego twin's SUMO route reaches at least this far ahead [m]


@dataclass
class EpisodeCounters:
    steps: int = 0
    teleports: int = 0
    collisions: int = 0
    extra: dict[str, int] = field(default_factory=dict)


def sumo_args(config: SessionConfig, seed: int) -> list[str]:
    """The SUMO command line (without the binary name) for a session."""
    args = [
        "-n",
        str(config.network),
        "--step-length",
        f"{config.step_length}",
        "--seed",
        str(seed),
        "--no-step-log",
        "true",
        "--no-warnings",
        "true",
        "--collision.action",
        "warn",
        "--collision.mingap-factor",
        "0",
        "--collision.check-junctions",
        "true" if config.collision_check_junctions else "false",
        "--time-to-teleport",
        f"{config.time_to_teleport}",
        "--max-depart-delay",
        "2",
        "--default.action-step-length",
        f"{config.step_length}",
    ]
    if config.lateral_resolution is not None:
        args += ["--lateral-resolution", f"{config.lateral_resolution}"]
    if config.route_files:
        args += ["-r", ",".join(str(p) for p in config.route_files)]
    if config.additional_files:
        args += ["-a", ",".join(str(p) for p in config.additional_files)]
    args += list(config.extra_args)
    return args


class SumoEngine:
    """libsumo, the network topology, and the traffic components of one simulation.

    Lifecycle: :meth:`start` once, :meth:`begin_episode` (or, for tools, :meth:`reset`) at each
    episode start, :meth:`step_egos` (or :meth:`step`) per step, :meth:`close` at the end. It
    satisfies :class:`~sumo_rl_drive.sim.protocol.EngineCommands`, the commands a worker
    answers too. Components (``traffic``, ``router``, per-ego ``front`` vehicles and
    ``obstacles``) are plain attributes, reachable in this process only
    (``session.local_engine``).
    """

    def __init__(self) -> None:
        self.api: Any = None
        self.config: SessionConfig | None = None
        self._topology: Topology | None = None
        self._traffic: BackgroundTraffic | None = None
        self._router: Router | None = None
        self.front: dict[str, FrontVehicle] = {}
        self.obstacles: dict[str, Obstacles] = {}
        self.neighbours = NeighbourQuery(None)
        self.seeds = EpisodeSeeds(0)
        self.counters = EpisodeCounters()
        self._egos: tuple[str, ...] = ()
        self._virtual: set[str] = set()  # egos without a SUMO twin, this episode
        self._traffic_config = TrafficConfig(density=0.0)  # no traffic until configured
        self._front_config: dict[str, FrontVehicleConfig] = {}
        self._obstacle_config: dict[str, ObstacleConfig] = {}

    # ------------------------------------------------------------------ components
    @property
    def topology(self) -> Topology:
        self._require()
        assert self._topology is not None
        return self._topology

    @property
    def traffic(self) -> BackgroundTraffic:
        self._require()
        assert self._traffic is not None
        return self._traffic

    @property
    def router(self) -> Router:
        self._require()
        assert self._router is not None
        return self._router

    # ------------------------------------------------------------------ lifecycle
    def start(self, config: SessionConfig, seed: int = 0) -> None:
        """Load SUMO with ``config``; ``seed`` seeds SUMO and every component."""
        check_network_file(Path(config.network))
        for f in (*config.route_files, *config.additional_files):
            if not Path(f).is_file():
                raise SumoSessionError(f"SUMO input file not found: {f}")
        ensure_sumo_home_env()
        self.api = importlib.import_module("libsumo")
        self.config = config
        self.seeds = EpisodeSeeds(seed)
        try:
            self.api.start(["sumo", *sumo_args(config, self.seeds.sumo_seed)])
        except self.api.TraCIException as exc:  # libsumo says "Process Error": ask sumo why
            why = sumo_complaint(sumo_args(config, self.seeds.sumo_seed)) or exc
            raise SumoSessionError(f"SUMO could not load {config.network}: {why}") from exc
        topology = Topology.read(self.api)
        if not topology.edges:
            self.close()
            raise SumoSessionError(f"network {config.network} has no edges")
        self._topology = topology
        self._router = Router(self.api, topology)
        self._traffic = BackgroundTraffic(self.api, topology)
        self.neighbours = NeighbourQuery(self.api)
        self._begin_episode()

    def reset(self, seed: int | None = None) -> int:
        """Reload the simulation (time 0, no vehicles, SUMO re-seeded) and restart components;
        returns the episode seed used (``None``: derived from the previous one).

        Reloading (``libsumo.load``) was measured the fastest way to a clean state that also
        re-seeds SUMO: see docs/simulation.md.
        """
        self._require()
        assert self.config is not None
        self.seeds = EpisodeSeeds(self.seeds.next_seed() if seed is None else seed)
        self.api.load(sumo_args(self.config, self.seeds.sumo_seed))
        self.neighbours = NeighbourQuery(self.api)
        self._begin_episode()
        return self.seeds.seed

    def begin_episode(self, episode: EpisodeSpec) -> EgoStep:
        """Start the episode ``episode`` describes and take its first step.

        In this order: traffic and per-car front-vehicle and obstacle settings, reload seeded
        from ``episode.seed`` (:meth:`reset`), each car inserted (:meth:`add_ego`), their
        controllers started, the traffic inserted, the cars' routes set, and one
        :meth:`step_egos` with every car at its ``move``. The settings replace earlier ones,
        so the episode depends on nothing before this call.
        """
        self._require()
        self._traffic_config = episode.traffic
        self._front_config = {c.vid: c.front_vehicle for c in episode.cars}
        self._obstacle_config = {c.vid: c.obstacles for c in episode.cars}
        self.reset(episode.seed)
        for car in episode.cars:
            self.add_ego(
                car.vid, car.lane, car.pos, car.speed, car.length, car.width, twin=car.twin
            )
        self.start_controllers()
        self.populate_traffic()
        for car in episode.cars:
            if car.route:
                self.set_ego_route(car.vid, list(car.route))
        return self.step_egos([c.move for c in episode.cars], episode.neighbour_radius)

    def _begin_episode(self) -> None:
        self.counters = EpisodeCounters()
        self.front = {}
        self.obstacles = {}
        self._egos = ()
        self._virtual = set()
        self.traffic.configure(self._traffic_config)
        self.traffic.reset(self.seeds.rng("traffic"), ())

    def close(self) -> None:
        if self.api is not None:
            try:
                self.api.close()
            except Exception:
                pass
        self.api = None

    def _require(self) -> None:
        if self.api is None:
            raise SumoSessionError("the SUMO session is not started (or already closed)")

    # ------------------------------------------------------------------ configuration
    def configure_traffic(self, config: TrafficConfig) -> None:
        """Background traffic from now on (vehicles are added or dropped over the next steps)."""
        if not config.empty:
            self._refuse_with_virtual_egos("background traffic")
        self._traffic_config = config
        self.traffic.configure(config)

    def populate_traffic(self) -> int:
        """Insert background vehicles up to the configured number now; returns the count."""
        self.traffic.set_egos(self._egos)
        self.traffic.fill()
        return self.traffic.count()

    def add_vehicle(
        self,
        vid: str,
        edges: list[str],
        lane: int = 0,
        pos: float = 0.0,
        speed: float = 0.0,
        vtype: str = "DEFAULT_VEHTYPE",
        ego: bool = False,
    ) -> None:
        """Insert a vehicle now on the first of ``edges``; ``ego=True`` makes it an ego.

        Egos get front-vehicle and obstacle controllers and keep background traffic away at
        insertion.
        """
        for e in edges:
            self.topology.edge(e)
        self._refuse_with_virtual_egos(f"vehicle {vid!r}")
        if f"{edges[0]}_{lane}" not in self.topology.lanes:  # absent, or not for cars
            raise UnknownIdError("lane", f"{edges[0]}_{lane}", self.topology.lanes, "the network")
        rid = f"route.{vid}"
        self.api.route.add(rid, edges)
        self.api.vehicle.add(
            vid,
            rid,
            typeID=vtype,
            depart="now",
            departLane=str(lane),
            departPos=f"{pos:.3f}",
            departSpeed=f"{speed:.3f}",
        )
        if ego:
            self._egos = (*self._egos, vid)
            self.traffic.set_egos(self._egos)
            front = FrontVehicle(self.api, self.topology, vid)
            front.configure(self._front_config.get(vid, FrontVehicleConfig()))
            self.front[vid] = front
            obstacles = Obstacles(self.api, self.topology, vid)
            obstacles.configure(self._obstacle_config.get(vid, ObstacleConfig()))
            self.obstacles[vid] = obstacles

    def add_ego(
        self,
        vid: str,
        lane_id: str,
        pos: float,
        speed: float = 0.0,
        length: float = 4.72,
        width: float = 1.85,
        twin: bool = True,
    ) -> None:
        """Insert a learning vehicle at ``pos`` [m] on ``lane_id``, driven by our dynamics.

        It is inserted at once (no insertion checks), with speed mode 0 and lane changes off:
        SUMO never moves it on its own; :meth:`step_egos` places it each step, and background
        traffic sees it, brakes for it and overtakes it.

        ``twin=False`` adds no SUMO vehicle (a *virtual* ego): for an episode in which nothing
        in the simulation could see the ego -- no background traffic, front vehicle, obstacles
        or other ego. :meth:`step_egos` then only advances SUMO for it and reports no
        neighbours, leader or SUMO collisions; adding vehicles, traffic, a front vehicle or
        obstacles later in the episode raises :class:`SumoSessionError`.
        """
        lane = self.topology.lane(lane_id)
        if not twin:
            self._refuse_with_virtual_egos(f"ego {vid!r}")
            front = self._front_config.get(vid, FrontVehicleConfig())
            obstacles = self._obstacle_config.get(vid, ObstacleConfig())
            if self._egos or not self._traffic_config.empty or front.active or obstacles.active:
                raise SumoSessionError(
                    f"ego {vid!r} cannot be virtual (twin=False): other egos, background "
                    "traffic, a front vehicle or obstacles would have to see it"
                )
            self._virtual.add(vid)
            return
        # minGap 0: getLeader gaps then start at the front bumper
        ensure_vtype(self.api, EGO_TYPE, length, width, (255, 255, 255, 255), min_gap=0.0)
        self.add_vehicle(vid, [lane.edge], lane.index, pos, speed, vtype=EGO_TYPE, ego=True)
        self.api.vehicle.moveTo(vid, lane_id, pos)
        self.api.vehicle.setSpeedMode(vid, 0)
        self.api.vehicle.setLaneChangeMode(vid, 0)

    def _refuse_with_virtual_egos(self, what: str) -> None:
        if self._virtual:
            names = ", ".join(repr(v) for v in sorted(self._virtual))
            raise SumoSessionError(
                f"cannot add {what} this episode: ego {names} has no SUMO twin (added with "
                "twin=False), so nothing in the simulation would see it; reset first, or add "
                "the ego with twin=True"
            )

    def step_egos(self, moves: list[EgoMove], radius: float = 60.0) -> EgoStep:
        """Place every ego (``moveToXY``, keepRoute 2), advance one step, report per ego.

        Args:
            moves: one :class:`EgoMove` per ego.
            radius: neighbours within this distance [m] are reported.
        """
        veh = self.api.vehicle
        virtual = self._virtual
        for m in moves:
            if m.vid in virtual:
                continue
            try:
                veh.moveToXY(m.vid, m.edge, m.lane, m.x, m.y, m.angle, 2, 5.0)
            except self.api.TraCIException:
                if m.vid in veh.getIDList():
                    raise
                self._revive_ego(m)  # SUMO removed the twin: put it back, then move it
                veh.moveToXY(m.vid, m.edge, m.lane, m.x, m.y, m.angle, 2, 5.0)
        report = self.step()
        hits: dict[str, list[tuple[str, str]]] = {}
        for collider, victim, kind in report.collisions:
            hits.setdefault(collider, []).append((victim, kind))
            hits.setdefault(victim, []).append((collider, kind))
        out = {}
        for m in moves:
            vid = m.vid
            if vid in virtual:
                out[vid] = EgoReport(vid, NO_NEIGHBOURS, None, 0.0, False, (), ())
                continue
            self._extend_ego_route(vid)
            leader = veh.getLeader(vid, 150.0) if vid in self._egos else None
            leader_t = (str(leader[0]), float(leader[1])) if leader and leader[0] else None
            front = self.front.get(vid)
            obstacles = self.obstacles.get(vid)
            out[vid] = EgoReport(
                vid=vid,
                neighbours=self.neighbours.query(vid, radius),
                leader=leader_t,
                leader_speed=float(veh.getSpeed(leader_t[0])) if leader_t else 0.0,
                front_present=bool(front and front.present),
                obstacles=obstacles.obstacles() if obstacles and obstacles.active else (),
                sumo_collisions=tuple(hits[vid]) if vid in hits else (),
            )
        return EgoStep(report, out)

    def _revive_ego(self, m: EgoMove) -> None:
        """Put back an ego twin SUMO removed (a jam teleport after ``time_to_teleport`` of
        standing, for instance); the following moveToXY inserts it where the ego is."""
        veh = self.api.vehicle
        edge = m.edge or next(iter(self.topology.edges))
        rid = f"route.{m.vid}.revived{self.counters.steps}"
        self.api.route.add(rid, [edge])
        veh.add(m.vid, rid, typeID=EGO_TYPE, depart="now")
        veh.setSpeedMode(m.vid, 0)
        veh.setLaneChangeMode(m.vid, 0)
        self.counters.extra["ego_revivals"] = self.counters.extra.get("ego_revivals", 0) + 1
        self.neighbours = NeighbourQuery(self.api)  # its subscription went with it

    def _extend_ego_route(self, vid: str) -> None:
        """Keep the road ahead in the ego twin's SUMO route (SUMO looks for leaders along the
        route only); a route set with :meth:`set_ego_route` is kept while the ego is on it."""
        veh = self.api.vehicle
        route = veh.getRoute(vid)
        index = veh.getRouteIndex(vid)
        if index < len(route) - 1:
            return
        lane = veh.getLaneID(vid)
        if lane in self.topology.lanes:
            ahead = road_ahead(self.topology, lane, veh.getLanePosition(vid) + EGO_ROUTE_AHEAD)
            if len(ahead) > 1:
                veh.setRoute(vid, ahead)

    def set_ego_route(self, vid: str, edges: list[str]) -> None:
        """Give the ego twin a route (e.g. the navigation route) so its leaders are found
        along it; raises for edges that do not connect."""
        for e in edges:
            self.topology.edge(e)
        if vid in self._virtual:
            return  # no twin: nothing in SUMO looks for its leaders
        veh = self.api.vehicle
        current = veh.getRoadID(vid)
        if current in edges:
            veh.setRoute(vid, edges[edges.index(current) :])

    def configure_front_vehicle(self, ego: str, config: FrontVehicleConfig) -> None:
        """Front-vehicle behaviour for ``ego`` (applies at once and after later resets)."""
        if config.active and ego in self._virtual:
            self._refuse_with_virtual_egos("a front vehicle")
        self._front_config[ego] = config
        if ego in self.front:
            self.front[ego].configure(config)

    def configure_obstacles(self, ego: str, config: ObstacleConfig) -> None:
        """Obstacle placement for ``ego`` (applies at once and after later resets)."""
        if config.active and ego in self._virtual:
            self._refuse_with_virtual_egos("obstacles")
        self._obstacle_config[ego] = config
        if ego in self.obstacles:
            self.obstacles[ego].configure(config)

    def start_controllers(self) -> None:
        """Start the front-vehicle and obstacle controllers of the egos added this episode.

        Call after the egos are in the simulation (one step after ``add_vehicle``).
        """
        for ego in self._egos:
            self.front[ego].reset(self.seeds.rng(f"front.{ego}"))
            self.obstacles[ego].reset(self.seeds.rng(f"obstacles.{ego}"))

    # ------------------------------------------------------------------ stepping
    def step(self) -> StepReport:
        """Advance one step and update traffic, front vehicles and obstacles."""
        api = self.api
        api.simulationStep()
        sim = api.simulation
        teleports = sim.getStartingTeleportNumber()
        raw = sim.getCollisions()
        collisions = tuple((c.collider, c.victim, c.type) for c in raw) if raw else ()
        arrived = tuple(sim.getArrivedIDList())
        traffic = self._traffic
        assert traffic is not None
        traffic.after_step(arrived)
        if self.front or self.obstacles:
            controllers: list[FrontVehicle | Obstacles] = [
                *self.front.values(),
                *self.obstacles.values(),
            ]
            busy = [c for c in controllers if c.busy]
            if busy:
                alive = set(api.vehicle.getIDList())  # one listing for every controller
                for controller in busy:
                    controller.after_step(alive)
        c = self.counters
        c.steps += 1
        c.teleports += teleports
        c.collisions += len(collisions)
        return StepReport(sim.getTime(), teleports, collisions, arrived)

    def run(self, steps: int) -> EpisodeCounters:
        """Advance ``steps`` steps; returns the episode counters."""
        for _ in range(steps):
            self.step()
        return self.counters

    # ------------------------------------------------------------------ queries
    def sim_time(self) -> float:
        return float(self.api.simulation.getTime())

    def vehicle_ids(self) -> list[str]:
        return list(self.api.vehicle.getIDList())

    def get_topology(self) -> Topology:
        return self.topology

    def route(self, from_edge: str, to_edge: str) -> Route:
        """SUMO's fastest route from the start of ``from_edge`` to the end of ``to_edge``
        (see :meth:`~sumo_rl_drive.sim.routing.Router.route`)."""
        return self.router.route(from_edge, to_edge)

    def nearby(self, vid: str, radius: float = 100.0) -> Neighbours:
        """Vehicles within ``radius`` [m] of ``vid`` on its level (an overpass separates)."""
        if vid in self._virtual:
            return NO_NEIGHBOURS
        return self.neighbours.query(vid, radius)

    def call(self, domain: str, function: str, *args: Any) -> Any:
        """A raw libsumo call, e.g. ``call("vehicle", "getSpeed", "ego")``."""
        self._require()
        target = getattr(self.api, domain) if domain else self.api
        result = getattr(target, function)(*args)
        if hasattr(result, "edges") and hasattr(result, "travelTime"):  # a TraCIStage
            return {"edges": list(result.edges), "length": result.length}
        return result

    def ping(self) -> str:
        return "pong"
