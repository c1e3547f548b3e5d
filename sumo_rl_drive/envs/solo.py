"""The engine as a car without a SUMO twin sees it (a task with ``TaskConfig.solo``).

Such a car puts nothing into SUMO and SUMO holds nothing else: the network stays empty, so
what the car asks of it never changes. :class:`SoloEngine` answers those questions without
asking SUMO again: routes are kept by (from edge, to edge) (the fastest route in an empty
network is fixed), a route given to the car's twin is a no-op (there is no twin), and an
episode after the first needs no ``begin_episode`` (:attr:`SoloEngine.begun`). With SUMO in a
worker process a reset or a reroute then costs no round trip; in this process it saves
SUMO's router. Everything else goes to the engine. Tested to give the same episodes, bit for
bit (tests/envs/fixtures/determinism).
"""

from __future__ import annotations

from typing import Any

from sumo_rl_drive.sim.errors import RouteNotFoundError
from sumo_rl_drive.sim.protocol import EngineCommands
from sumo_rl_drive.sim.routing import Route


class SoloEngine:
    """Wraps ``engine`` for a car without a SUMO twin (see the module docstring).

    Args:
        engine: the session's engine (in this process or a worker's proxy).
    """

    def __init__(self, engine: EngineCommands) -> None:
        self.engine = engine
        self.begun = False
        """whether an episode began on this engine (the car's SUMO side is then set up)"""
        self._routes: dict[tuple[str, str], Route | Exception] = {}

    def route(self, from_edge: str, to_edge: str) -> Route:
        """SUMO's fastest route (see :meth:`EngineCommands.route`), asked once per pair (a
        pair SUMO refused raises the same error again)."""
        key = (from_edge, to_edge)
        known = self._routes.get(key)
        if known is None:
            try:
                known = self.engine.route(from_edge, to_edge)
            except (RouteNotFoundError, KeyError, ValueError) as exc:
                known = exc
            self._routes[key] = known
        if isinstance(known, Exception):
            raise known
        return known

    def set_ego_route(self, vid: str, edges: list[str]) -> None:
        """Nothing: a car without a twin has nothing in SUMO to route."""

    def __getattr__(self, name: str) -> Any:
        return getattr(self.engine, name)
