"""The engine's command surface: what an env (or a tool) may ask of a simulation.

:class:`EngineCommands` is the one typed interface to a simulation, wherever it runs: the
in-process :class:`~sumo_rl_drive.sim.engine.SumoEngine`, the worker proxy
(:class:`~sumo_rl_drive.sim.worker.WorkerProxy`) and the recovering engine of a session in a
worker (:class:`~sumo_rl_drive.sim.recovery.RecoveringEngine`) all satisfy it, and mypy checks
that they do. A worker answers exactly these commands (:data:`COMMANDS`) and nothing else.

An episode starts with one :meth:`EngineCommands.begin_episode` call holding an
:class:`EpisodeSpec`: the seed, the background traffic and every learning car
(:class:`CarSpec`). That spec and the per-step commands after it are all that determine the
simulation's state, which is what lets a session rebuild a lost worker by replaying them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

from sumo_rl_drive.sim.config import (
    FrontVehicleConfig,
    ObstacleConfig,
    SessionConfig,
    TrafficConfig,
)
from sumo_rl_drive.sim.egos import EgoMove, EgoStep, StepReport

if TYPE_CHECKING:
    from sumo_rl_drive.sim.neighbours import Neighbours
    from sumo_rl_drive.sim.routing import Route
    from sumo_rl_drive.sim.topology import Topology


@dataclass
class EpisodeCounters:
    """What :meth:`EngineCommands.run` counted: steps, teleports, collisions, and per-cause
    extras."""

    steps: int = 0
    teleports: int = 0
    collisions: int = 0
    extra: dict[str, int] = field(default_factory=dict)


@dataclass(frozen=True)
class CarSpec:
    """One learning car (an ego) at the start of an episode.

    Attributes:
        vid: its SUMO id.
        lane: the lane its front bumper starts on (SUMO lane id).
        pos: front-bumper position along ``lane`` [m].
        speed: initial speed [m/s].
        move: where it is put for the episode's first step (from our own dynamics).
        length: body length [m].
        width: body width [m].
        twin: whether it gets a SUMO vehicle (False: a *virtual* ego, see
            :meth:`~sumo_rl_drive.sim.engine.SumoEngine.add_ego`).
        front_vehicle: its front-vehicle behaviour.
        obstacles: its obstacle placement.
        route: edges its SUMO twin follows (the navigation route); empty: the road ahead.
    """

    vid: str
    lane: str
    pos: float
    speed: float
    move: EgoMove
    length: float = 4.72
    width: float = 1.85
    twin: bool = True
    front_vehicle: FrontVehicleConfig = field(default_factory=FrontVehicleConfig)
    obstacles: ObstacleConfig = field(default_factory=ObstacleConfig)
    route: tuple[str, ...] = ()


@dataclass(frozen=True)
class EpisodeSpec:
    """Everything that sets up an episode's simulation.

    Attributes:
        seed: the episode seed (SUMO's ``--seed`` and every random stream derive from it).
        cars: the learning cars, inserted in this order.
        traffic: background traffic of the episode.
        neighbour_radius: neighbours within this distance of a car are reported [m].
    """

    seed: int
    cars: tuple[CarSpec, ...]
    traffic: TrafficConfig = field(default_factory=lambda: TrafficConfig(density=0.0))
    neighbour_radius: float = 60.0


class EngineCommands(Protocol):
    """The commands a simulation answers (each takes and returns plain, picklable values).

    Used by the envs: :meth:`begin_episode`, :meth:`step_egos`, :meth:`set_ego_route`,
    :meth:`remove_ego` (multi-agent),
    :meth:`route`, :meth:`get_topology`. The others serve tools, benchmarks and tests.
    """

    def start(self, config: SessionConfig, seed: int = 0) -> None:
        """Load SUMO with ``config``; ``seed`` seeds the first (empty) episode."""
        ...

    def close(self) -> None:
        """Close SUMO."""
        ...

    def ping(self) -> str:
        """``"pong"``: the simulation answers."""
        ...

    def begin_episode(self, episode: EpisodeSpec) -> EgoStep:
        """Reload SUMO seeded from ``episode.seed``, insert the traffic and the cars, take the
        first step with every car at its ``move``; returns that step's report."""
        ...

    def step_egos(self, moves: list[EgoMove], radius: float = 60.0) -> EgoStep:
        """Put every ego at its move, advance one step, report neighbours within ``radius``
        [m], leader and collisions per ego."""
        ...

    def set_ego_route(self, vid: str, edges: list[str]) -> None:
        """Give the ego's SUMO twin a route (edges that connect)."""
        ...

    def remove_ego(self, vid: str) -> None:
        """Take the ego ``vid`` (its twin, front vehicle and obstacles) out of the episode
        while the other egos go on."""
        ...

    def route(self, from_edge: str, to_edge: str) -> Route:
        """SUMO's fastest route from the start of ``from_edge`` to the end of ``to_edge``."""
        ...

    def get_topology(self) -> Topology:
        """The network's edges and lanes."""
        ...

    def nearby(self, vid: str, radius: float = 100.0) -> Neighbours:
        """Vehicles within ``radius`` [m] of ``vid`` on its level."""
        ...

    def reset(self, seed: int | None = None) -> int:
        """An empty episode (no cars): reload SUMO seeded from ``seed`` (None: derived from
        the previous seed); returns the seed used."""
        ...

    def configure_traffic(self, config: TrafficConfig) -> None:
        """Background traffic from now on, kept over later :meth:`reset` calls."""
        ...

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
        """Insert a vehicle now on the first of ``edges`` at ``pos`` [m], ``speed`` [m/s]."""
        ...

    def step(self) -> StepReport:
        """Advance one step (traffic, front vehicles and obstacles included)."""
        ...

    def run(self, steps: int) -> EpisodeCounters:
        """Advance ``steps`` steps; returns the episode counters."""
        ...

    def sim_time(self) -> float:
        """Simulation time [s]."""
        ...

    def vehicle_ids(self) -> list[str]:
        """Ids of the vehicles in the simulation."""
        ...

    def call(self, domain: str, function: str, *args: Any) -> Any:
        """A raw libsumo call, e.g. ``call("vehicle", "getSpeed", "ego")``."""
        ...


COMMANDS: frozenset[str] = frozenset(
    name for name in EngineCommands.__dict__ if not name.startswith("_")
)
"""The names of the commands; a worker answers these and no other."""

EPISODE_STARTS: frozenset[str] = frozenset({"begin_episode", "reset"})
"""Commands after which the simulation's state no longer depends on earlier ones (but for
:data:`SETTINGS`)."""

SETTINGS: frozenset[str] = frozenset({"configure_traffic"})
"""Commands whose effect outlives :meth:`EngineCommands.reset` (not ``begin_episode``, whose
spec sets the traffic itself)."""

QUERIES: frozenset[str] = frozenset(
    {"start", "close", "ping", "route", "get_topology", "sim_time", "vehicle_ids"}
)
"""Commands that leave the simulation's state as it was (not journalled for a replay)."""

__all__ = [
    "COMMANDS",
    "EPISODE_STARTS",
    "QUERIES",
    "SETTINGS",
    "CarSpec",
    "EngineCommands",
    "EpisodeSpec",
]
