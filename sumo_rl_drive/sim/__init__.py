"""The SUMO simulation layer: session, traffic, front vehicle, obstacles, routing."""

from sumo_rl_drive.sim.config import (
    FrontVehicleConfig,
    ObstacleConfig,
    SessionConfig,
    TrafficConfig,
)
from sumo_rl_drive.sim.engine import StepReport, SumoEngine
from sumo_rl_drive.sim.errors import (
    NetworkFileError,
    RouteNotFoundError,
    SumoCommandError,
    SumoSessionError,
    UnknownIdError,
    WorkerError,
)
from sumo_rl_drive.sim.netfile import BUNDLED_MAPS, resolve_network
from sumo_rl_drive.sim.routing import Instruction, NavigationPlan, Route, Router
from sumo_rl_drive.sim.session import SumoSession

__all__ = [
    "BUNDLED_MAPS",
    "FrontVehicleConfig",
    "Instruction",
    "NavigationPlan",
    "NetworkFileError",
    "ObstacleConfig",
    "Route",
    "RouteNotFoundError",
    "Router",
    "SessionConfig",
    "StepReport",
    "SumoCommandError",
    "SumoEngine",
    "SumoSession",
    "SumoSessionError",
    "TrafficConfig",
    "UnknownIdError",
    "WorkerError",
    "resolve_network",
]
