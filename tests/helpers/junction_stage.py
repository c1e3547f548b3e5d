"""Staging helpers for junction tests: an ego twin moved along lanes by ``step_egos`` (as the
envs move it) and SUMO vehicles on links chosen by their relation in the junction logic."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np

from sumo_rl_drive.sim.egos import EgoMove, EgoStep
from sumo_rl_drive.sim.engine import SumoEngine
from sumo_rl_drive.sim.junctions import JunctionLogic

STAGE_ROOM = 70.0  # staged lanes are at least this long [m]


@dataclass(frozen=True)
class StagedLink:
    """A link through a junction: from a lane via internal lanes to a lane."""

    from_lane: str
    via: str
    to_lane: str
    direction: str

    @property
    def from_edge(self) -> str:
        return self.from_lane.rsplit("_", 1)[0]

    @property
    def to_edge(self) -> str:
        return self.to_lane.rsplit("_", 1)[0]


def links(engine: SumoEngine) -> Iterator[StagedLink]:
    """Every car link of the network (U-turns left out) whose lanes leave room to stage."""
    topo = engine.topology
    for info in topo.lanes.values():
        for link in info.links:
            if not link.via or link.to_lane not in topo.lanes or link.direction in "tT":
                continue
            if min(info.length, topo.lanes[link.to_lane].length) < STAGE_ROOM:
                continue
            yield StagedLink(link.from_lane, link.via, link.to_lane, link.direction)


def find_pair(
    engine: SumoEngine, logic: JunctionLogic, want: Callable[[StagedLink, StagedLink], bool]
) -> tuple[StagedLink, StagedLink]:
    """The first (ego link, foe link) pair from different edges whose links cross and that
    ``want`` accepts."""
    all_links = sorted(links(engine), key=lambda k: (k.from_lane, k.to_lane))
    for a in all_links:
        for b in all_links:
            if a.from_edge != b.from_edge and logic.crosses(a.via, b.via) and want(a, b):
                return a, b
    raise AssertionError("the network has no such pair of links")


class LanePath:
    """A polyline along lanes, for placing the ego's front bumper at a distance along it."""

    def __init__(self, api: Any, link: StagedLink) -> None:
        lanes = [link.from_lane, link.via]
        while lanes[-1].startswith(":"):
            nxt = api.lane.getLinks(lanes[-1])[0]
            lanes.append(str(nxt[4]) if nxt[4] else str(nxt[0]))
        self.lanes = tuple(lanes)
        self.passage = float(sum(api.lane.getLength(k) for k in lanes[1:-1]))  # [m]
        parts = []
        for lane in lanes:
            shape = np.array(api.lane.getShape(lane))
            if parts and np.allclose(parts[-1][-1], shape[0], atol=0.05):
                shape = shape[1:]
            parts.append(shape)
        self.xy = np.concatenate(parts)
        self.d = np.r_[0.0, np.cumsum(np.hypot(*np.diff(self.xy, axis=0).T))]
        self.stop_line = float(api.lane.getLength(link.from_lane))  # distance along [m]

    def move(self, vid: str, s: float) -> EgoMove:
        """The move putting ``vid``'s front bumper at ``s`` [m] along the path."""
        s = float(np.clip(s, 0.0, self.d[-1]))
        i = int(np.clip(np.searchsorted(self.d, s) - 1, 0, len(self.d) - 2))
        u = (s - self.d[i]) / max(self.d[i + 1] - self.d[i], 1e-9)
        p = self.xy[i] + u * (self.xy[i + 1] - self.xy[i])
        dx, dy = self.xy[i + 1] - self.xy[i]
        angle = (90.0 - math.degrees(math.atan2(dy, dx))) % 360.0
        return EgoMove(vid, float(p[0]), float(p[1]), angle)


@dataclass
class Stage:
    """An ego on ``ego_link`` and a SUMO vehicle ``foe`` on ``foe_link``."""

    engine: SumoEngine
    ego_link: StagedLink
    foe_link: StagedLink
    path: LanePath
    s: float  # the ego's front bumper along the path [m]
    collisions: int = 0
    foe_min_speed: float = math.inf  # while the foe was before its stop line [m/s]

    @classmethod
    def start(
        cls,
        engine: SumoEngine,
        ego_link: StagedLink,
        foe_link: StagedLink,
        ego_before: float,
        ego_speed: float,
        foe_before: float,
        foe_speed: float,
        seed: int = 1,
    ) -> Stage:
        """Ego ``ego_before`` [m] and the foe ``foe_before`` [m] before their stop lines."""
        engine.reset(seed)
        api = engine.api
        path = LanePath(api, ego_link)
        s = path.stop_line - ego_before
        engine.add_ego("ego", ego_link.from_lane, s, ego_speed)
        engine.set_ego_route("ego", [ego_link.from_edge, ego_link.to_edge])
        foe_lane = foe_link.from_lane
        foe_pos = api.lane.getLength(foe_lane) - foe_before
        index = int(foe_lane.rsplit("_", 1)[1])
        engine.add_vehicle("foe", [foe_link.from_edge, foe_link.to_edge], index, foe_pos, foe_speed)
        return cls(engine, ego_link, foe_link, path, s)

    def step(self, speed: float) -> EgoStep:
        """Move the ego ``speed`` [m/s] x 0.1 s along its path and step."""
        self.s += speed * 0.1
        out = self.engine.step_egos([self.path.move("ego", self.s)])
        self.collisions += len(out.egos["ego"].sumo_collisions)
        veh = self.engine.api.vehicle
        if "foe" in veh.getIDList() and veh.getLaneID("foe") == self.foe_link.from_lane:
            self.foe_min_speed = min(self.foe_min_speed, float(veh.getSpeed("foe")))
        return out

    @property
    def ego_inside(self) -> bool:
        return self.s > self.path.stop_line
