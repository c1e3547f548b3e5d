"""What crosses between an env and the simulation each step for the learning vehicles (egos).

One :meth:`SumoEngine.step_egos` call per env step moves every ego, advances SUMO and returns
what each ego needs to see, so a simulation in a worker process costs one round trip per step.
"""

from __future__ import annotations

from dataclasses import dataclass

from sumo_rl_drive.common.frozen import fast_init
from sumo_rl_drive.sim.junctions import JunctionView
from sumo_rl_drive.sim.neighbours import Neighbours
from sumo_rl_drive.sim.obstacles import Obstacle
from sumo_rl_drive.sim.signals import NextSignal

EGO_TYPE = "srd_ego"


@fast_init
@dataclass(frozen=True)
class StepReport:
    """What happened in one simulation step."""

    time: float  # simulation time after the step [s]
    teleports: int  # vehicles that started a teleport this step
    collisions: tuple[tuple[str, str, str], ...]  # (collider, victim, type) reported by SUMO
    arrived: tuple[str, ...]  # vehicles that left the simulation


@fast_init
@dataclass(frozen=True)
class EgoMove:
    """Where to put an ego this step (SUMO's reference point: the front-bumper centre).

    Attributes:
        vid: the ego's SUMO id.
        x: front-bumper x [m].
        y: front-bumper y [m].
        angle: SUMO angle [deg] (0 = north, clockwise).
        edge: edge hint for SUMO's map matching ("" for none).
        lane: lane index hint (-1 for none).
    """

    vid: str
    x: float
    y: float
    angle: float
    edge: str = ""
    lane: int = -1


@fast_init
@dataclass(frozen=True)
class EgoReport:
    """What one ego perceives after a step.

    Attributes:
        vid: the ego's SUMO id.
        neighbours: vehicles (and obstacles) around it on its level.
        leader: (id, gap [m]) of the next vehicle ahead in its lane within 150 m, gap from the
            ego's front bumper to the leader's rear bumper; None when there is none.
        leader_speed: the leader's speed [m/s] (0 without a leader).
        front_present: whether its front-vehicle controller has a vehicle on the road.
        obstacles: its active obstacles.
        sumo_collisions: SUMO-reported collisions involving it, as (other id, type).
        junction: its current or next junction (within 50 m) and who has the right of way
            there (None: none, or a virtual ego); see :mod:`sumo_rl_drive.sim.junctions`.
        signal: the next traffic light on its route (None: none, or a network without).
        signals: every traffic light's state string this step (None: a network without);
            shared by the step's reports, read-only.
    """

    vid: str
    neighbours: Neighbours
    leader: tuple[str, float] | None
    leader_speed: float
    front_present: bool
    obstacles: tuple[Obstacle, ...]
    sumo_collisions: tuple[tuple[str, str], ...]
    junction: JunctionView | None = None
    signal: NextSignal | None = None
    signals: dict[str, str] | None = None


@fast_init
@dataclass(frozen=True)
class EgoStep:
    """The result of one :meth:`SumoEngine.step_egos` call."""

    report: StepReport
    egos: dict[str, EgoReport]
