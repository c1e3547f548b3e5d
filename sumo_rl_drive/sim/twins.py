"""The learning vehicles' SUMO twins: insertion, per-step placement and reports, routes.

:class:`EgoTwins` is a part of :class:`~sumo_rl_drive.sim.engine.SumoEngine` (split off by
concern); it uses the engine's libsumo handle, topology, controllers and step.
"""

from __future__ import annotations

from typing import Any

from sumo_rl_drive.sim.config import (
    FrontVehicleConfig,
    ObstacleConfig,
    SessionConfig,
    TrafficConfig,
)
from sumo_rl_drive.sim.egos import EGO_TYPE, EgoMove, EgoReport, EgoStep, StepReport
from sumo_rl_drive.sim.errors import SumoSessionError
from sumo_rl_drive.sim.front_vehicle import FrontVehicle
from sumo_rl_drive.sim.junctions import JunctionLogic, JunctionWatch
from sumo_rl_drive.sim.neighbours import NO_NEIGHBOURS, NeighbourQuery
from sumo_rl_drive.sim.obstacles import Obstacles
from sumo_rl_drive.sim.signals import SignalStates
from sumo_rl_drive.sim.topology import Topology, road_ahead
from sumo_rl_drive.sim.vtypes import ensure_vtype

EGO_ROUTE_AHEAD = 400.0  # the ego twin's SUMO route reaches at least this far ahead [m]
ON_ROUTE = 2.5  # a pose this close to the twin's route is mapped onto the route [m]
FREE_MATCH = 5.0  # else onto the nearest lane within this [m]


def virtual_report(vid: str) -> EgoReport:
    """The report of a virtual ego (no SUMO twin): no neighbours, leader or SUMO collisions,
    whatever SUMO does; an env may use it without asking the simulation."""
    return EgoReport(vid, NO_NEIGHBOURS, None, 0.0, False, (), ())


class EgoTwins:
    """Ego commands of the engine (see :meth:`add_ego` and :meth:`step_egos`)."""

    api: Any
    front: dict[str, FrontVehicle]
    obstacles: dict[str, Obstacles]
    neighbours: NeighbourQuery
    counters: Any
    _egos: tuple[str, ...]
    _virtual: set[str]
    _traffic_config: TrafficConfig
    _front_config: dict[str, FrontVehicleConfig]
    _obstacle_config: dict[str, ObstacleConfig]
    _watches: dict[str, JunctionWatch]
    _signals: SignalStates | None
    config: SessionConfig | None

    @property
    def topology(self) -> Topology:
        raise NotImplementedError

    @property
    def traffic(self) -> Any:
        raise NotImplementedError

    def step(self) -> StepReport:
        raise NotImplementedError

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
        raise NotImplementedError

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
        """Place every ego (``moveToXY``: on its route, else anywhere), advance one step,
        report per ego.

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
                self._place(m)
            except self.api.TraCIException:
                if m.vid in veh.getIDList():
                    raise
                self._revive_ego(m)  # SUMO removed the twin: put it back, then move it
                veh.moveToXY(m.vid, m.edge, m.lane, m.x, m.y, m.angle, 2, FREE_MATCH)
        report = self.step()
        lights = self._signals
        states = lights.states() if lights else None
        hits: dict[str, list[tuple[str, str]]] = {}
        for collider, victim, kind in report.collisions:
            hits.setdefault(collider, []).append((victim, kind))
            hits.setdefault(victim, []).append((collider, kind))
        out = {}
        for m in moves:
            vid = m.vid
            if vid in virtual:
                out[vid] = virtual_report(vid)
                continue
            self._extend_ego_route(vid)
            leader = veh.getLeader(vid, 150.0) if vid in self._egos else None
            leader_t = (str(leader[0]), float(leader[1])) if leader and leader[0] else None
            front = self.front.get(vid)
            obstacles = self.obstacles.get(vid)
            neighbours = self.neighbours.query(vid, radius)
            out[vid] = EgoReport(
                vid=vid,
                neighbours=neighbours,
                leader=leader_t,
                leader_speed=float(veh.getSpeed(leader_t[0])) if leader_t else 0.0,
                front_present=bool(front and front.present),
                obstacles=obstacles.obstacles() if obstacles and obstacles.active else (),
                sumo_collisions=tuple(hits[vid]) if vid in hits else (),
                junction=self._watch(vid).update(self.api),
                signal=lights.next_signal(vid) if lights else None,
                signals=states,
            )
        return EgoStep(report, out)

    def _watch(self, vid: str) -> JunctionWatch:
        """The ego's junction watch (made at its first step of the episode)."""
        watch = self._watches.get(vid)
        if watch is None:
            assert self.config is not None
            watch = JunctionWatch(JunctionLogic.read(self.config.network), vid)
            self._watches[vid] = watch
        return watch

    def _place(self, m: EgoMove) -> None:
        """``moveToXY`` onto the twin's route where the pose is within ON_ROUTE of it
        (keepRoute 1: where the lanes of several connections overlap in a junction, SUMO
        then keeps the twin on the connection of its route), else onto the nearest lane
        (keepRoute 2, the route replaced; see docs/simulation.md, junctions)."""
        veh = self.api.vehicle
        try:
            veh.moveToXY(m.vid, m.edge, m.lane, m.x, m.y, m.angle, 1, ON_ROUTE)
        except self.api.TraCIException:
            if m.vid not in veh.getIDList():
                raise
            veh.moveToXY(m.vid, m.edge, m.lane, m.x, m.y, m.angle, 2, FREE_MATCH)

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

    def remove_ego(self, vid: str) -> None:
        """Take the ego ``vid`` out of the episode (its own episode ended) while the others go
        on: its SUMO twin, front vehicle and obstacles leave the simulation, and background
        traffic is no longer kept away from it. Later :meth:`step_egos` calls leave it out.

        Raises:
            SumoSessionError: ``vid`` is not an ego of this episode.
        """
        if vid in self._virtual:
            self._virtual.discard(vid)
            return
        if vid not in self._egos:
            known = ", ".join(self._egos) or "none"
            raise SumoSessionError(f"no ego {vid!r} in this episode (egos: {known})")
        front = self.front.pop(vid, None)
        if front is not None:
            front.remove()
        obstacles = self.obstacles.pop(vid, None)
        if obstacles is not None:
            obstacles.remove_all()
        self.neighbours.forget(vid)
        self._watches.pop(vid, None)
        try:
            self.api.vehicle.remove(vid)
        except self.api.TraCIException:
            pass  # SUMO had removed the twin already (a teleport)
        self._egos = tuple(e for e in self._egos if e != vid)
        self.traffic.set_egos(self._egos)
