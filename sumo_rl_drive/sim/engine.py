"""The object that owns libsumo in the process where the simulation runs.

:class:`SumoEngine` is what :class:`~sumo_rl_drive.sim.session.SumoSession` drives, either in
this process or inside a worker process (then through a proxy with the same methods). Its
methods take and return plain, picklable values so that both work alike.
"""

from __future__ import annotations

import importlib
from pathlib import Path
from typing import Any

from sumo_rl_drive.sim.clean_state import CleanState
from sumo_rl_drive.sim.config import (
    FrontVehicleConfig,
    ObstacleConfig,
    SessionConfig,
    TrafficConfig,
)
from sumo_rl_drive.sim.egos import EgoStep, StepReport
from sumo_rl_drive.sim.errors import SumoCommandError, SumoSessionError, UnknownIdError
from sumo_rl_drive.sim.front_vehicle import FrontVehicle
from sumo_rl_drive.sim.junctions import JunctionWatch
from sumo_rl_drive.sim.neighbours import NO_NEIGHBOURS, NeighbourQuery, Neighbours
from sumo_rl_drive.sim.netfile import check_network_file, sumo_complaint
from sumo_rl_drive.sim.obstacles import Obstacles
from sumo_rl_drive.sim.permissions import EGO_VCLASS
from sumo_rl_drive.sim.protocol import EpisodeCounters, EpisodeSpec
from sumo_rl_drive.sim.routing import Route, Router
from sumo_rl_drive.sim.seeding import EpisodeSeeds
from sumo_rl_drive.sim.signals import SignalStates
from sumo_rl_drive.sim.sumo_home import ensure_sumo_home_env
from sumo_rl_drive.sim.topology import Topology
from sumo_rl_drive.sim.traffic import BackgroundTraffic
from sumo_rl_drive.sim.twins import EgoTwins
from sumo_rl_drive.sim.vtypes import vtypes_file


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
    # our background kinds' vTypes first (a user's file may define its own)
    args += ["-a", ",".join(str(p) for p in (vtypes_file(), *config.additional_files))]
    args += list(config.extra_args)
    return args


class SumoEngine(EgoTwins):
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
        self._watches: dict[str, JunctionWatch] = {}  # per ego, this episode
        self._signals: SignalStates | None = None  # the network's traffic lights
        self._traffic_config = TrafficConfig(density=0.0)  # no traffic until configured
        self._front_config: dict[str, FrontVehicleConfig] = {}
        self._obstacle_config: dict[str, ObstacleConfig] = {}
        self._raw_calls = False  # a raw call or a plain vehicle since the last reload
        self.reload_every_episode = False  # True: no loadState shortcut (for comparisons)
        self._clean = CleanState()  # the state right after a reload
        self._empty = False  # no vehicle entered SUMO, and no raw call, since the last load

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
        topology = Topology.read(self.api, config.vehicle_class)
        if not topology.edges:
            self.close()
            raise SumoSessionError(
                f"network {config.network} has no edges that the vehicle class "
                f"{config.vehicle_class!r} may use"
            )
        self._topology = topology
        self._router = Router(self.api, topology)
        self._traffic = BackgroundTraffic(self.api, topology)
        self.neighbours = NeighbourQuery(self.api)
        self._signals = SignalStates(self.api)
        self._empty = True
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
        self._empty, self._raw_calls = True, False
        self._begin_episode()
        return self.seeds.seed

    def begin_episode(self, episode: EpisodeSpec) -> EgoStep:
        """Start the episode ``episode`` describes and take its first step.

        In this order: traffic and per-car front-vehicle and obstacle settings, a clean
        simulation seeded from ``episode.seed`` (a reload, :meth:`reset`, with traffic; the
        state saved after a reload without; nothing where every ego lacks a twin and SUMO
        holds nothing: see docs/simulation.md), each car inserted (:meth:`add_ego`), their
        controllers started, the traffic inserted, the cars' routes set, and one
        :meth:`step_egos` with every car at its ``move``. The settings replace earlier ones,
        so the episode depends on nothing before this call.
        """
        self._require()
        self._traffic_config = episode.traffic
        self._front_config = {c.vid: c.front_vehicle for c in episode.cars}
        self._obstacle_config = {c.vid: c.obstacles for c in episode.cars}
        had_traffic = self.traffic.stats.spawned > 0  # the episode that ends
        if had_traffic:
            self._empty = False
        if self._empty and episode.traffic.empty and not any(c.twin for c in episode.cars):
            # nothing in SUMO changed since the last load and nothing will: no reload
            self.seeds = EpisodeSeeds(episode.seed)
            self._begin_episode()
        elif episode.traffic.empty and not (
            self.reload_every_episode or self._raw_calls or had_traffic
        ):  # traffic may leave traces over loadState (docs/simulation.md): after it, reload
            self._restore_clean(episode.seed)
        else:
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

    def _restore_clean(self, seed: int) -> None:
        """A clean state for an episode without background traffic, seeded from ``seed``: the
        state saved after this engine's first such reload (:class:`CleanState`). Nothing in
        such an episode draws from SUMO's random state (the twins are placed, obstacles stand,
        the front vehicle follows set speeds with a fixed speed factor), the one thing a
        reload would set otherwise: tested to give the reloaded episodes bit for bit."""
        if self._clean.saved:
            self._clean.restore(self.api)
            self.seeds = EpisodeSeeds(seed)
            self.neighbours = NeighbourQuery(self.api)
            self._begin_episode()
        else:
            self.reset(seed)
            self._clean.save(self.api)
        self._empty = False

    def _begin_episode(self) -> None:
        assert self.config is not None
        if self.config.vehicle_class != EGO_VCLASS:
            # every car of ours copies DEFAULT_VEHTYPE (sim/vtypes.py): of the session's class
            self.api.vehicletype.setVehicleClass("DEFAULT_VEHTYPE", self.config.vehicle_class)
        self.counters = EpisodeCounters()
        self.front = {}
        self.obstacles = {}
        self._egos = ()
        self._virtual = set()
        self._watches = {}
        self.traffic.configure(self._traffic_config)
        self.traffic.reset(self.seeds.rng("traffic"), (), self.seeds.rng("traffic.flows"))

    def close(self) -> None:
        self._clean.close()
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
        self._empty = False
        self._raw_calls = self._raw_calls or not ego  # may be pending: reload next episode
        if f"{edges[0]}_{lane}" not in self.topology.lanes:  # absent, or not for cars
            raise UnknownIdError("lane", f"{edges[0]}_{lane}", self.topology.lanes, "the network")
        rid = f"route.{vid}"
        try:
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
        except self.api.TraCIException as exc:
            command = f"add_vehicle({vid!r}, {edges!r}, lane={lane})"
            raise SumoCommandError(command, str(exc)) from None
        if ego:
            self._egos = (*self._egos, vid)
            self.traffic.set_egos(self._egos)
            front = FrontVehicle(self.api, self.topology, vid)
            front.configure(self._front_config.get(vid, FrontVehicleConfig()))
            self.front[vid] = front
            obstacles = Obstacles(self.api, self.topology, vid)
            obstacles.configure(self._obstacle_config.get(vid, ObstacleConfig()))
            self.obstacles[vid] = obstacles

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
        now = sim.getTime()  # (the components' updates below leave it as it is)
        teleports = sim.getStartingTeleportNumber()
        raw = sim.getCollisions()
        collisions = tuple((c.collider, c.victim, c.type) for c in raw) if raw else ()
        arrived = tuple(sim.getArrivedIDList())
        traffic = self._traffic
        assert traffic is not None
        traffic.after_step(arrived, now)
        if self.front or self.obstacles:
            fronts = [f for f in self.front.values() if f.busy]
            obstacles = [o for o in self.obstacles.values() if o.busy]
            if fronts or obstacles:
                alive = set(api.vehicle.getIDList())  # one listing for every controller
                for front in fronts:
                    front.after_step(alive, now)
                for obstacle in obstacles:
                    obstacle.after_step(alive)
        c = self.counters
        c.steps += 1
        c.teleports += teleports
        c.collisions += len(collisions)
        return StepReport(now, teleports, collisions, arrived)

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
        self._empty, self._raw_calls = False, True  # it may change anything, even over loadState
        target = getattr(self.api, domain) if domain else self.api
        try:
            result = getattr(target, function)(*args)
        except self.api.TraCIException as exc:
            name = f"{domain}.{function}" if domain else function
            raise SumoCommandError(f"{name}{args!r}", str(exc)) from None
        if hasattr(result, "edges") and hasattr(result, "travelTime"):  # a TraCIStage
            return {"edges": list(result.edges), "length": result.length}
        return result

    def ping(self) -> str:
        return "pong"
