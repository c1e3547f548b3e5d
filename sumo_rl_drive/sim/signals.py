"""Traffic lights: the states of a network's signals and each ego's next one, per step.

SUMO runs the lights of a network that has them (``<tlLogic>`` programmes: ``networks import
--tls keep|guess``, or nodes of type ``traffic_light``); background traffic obeys them. The
learning cars are placed, not driven by SUMO, so what they do at a signal is theirs: the
engine reports, per step, every signal's state string (for the renderer's stop lines) and per
ego its next signal on its route (:class:`NextSignal`), and the junction watch records entering
a junction on red (:attr:`~sumo_rl_drive.sim.junctions.JunctionView.ran_red`).

State characters (one per controlled link, SUMO's): ``G`` green with priority, ``g`` green
that must yield, ``y`` yellow, ``r`` red, ``u`` red-yellow, ``s`` green right turn after a
stop, ``o`` off (blinking: yield), ``O`` off (no signal).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from sumo_rl_drive.common.frozen import fast_init

RED_STATES = frozenset("ru")  # red, red-yellow: no vehicle may pass the stop line
YELLOW_STATES = frozenset("yY")  # yellow: stop if one still can
GREEN_STATES = frozenset("Gg")


def signal_colour(state: str) -> str:
    """``"red"``, ``"yellow"``, ``"green"`` or ``"off"`` for one SUMO link state character."""
    if state in RED_STATES:
        return "red"
    if state in YELLOW_STATES:
        return "yellow"
    if state in GREEN_STATES or state == "s":
        return "green"
    return "off"


@fast_init
@dataclass(frozen=True)
class NextSignal:
    """The next traffic light on an ego's route, after a step.

    Attributes:
        tls: the traffic light's id.
        link: the index of the ego's link in its state string.
        state: that link's state character (see the module docstring).
        distance: from the ego's front bumper to the stop line [m].
    """

    tls: str
    link: int
    state: str
    distance: float

    @property
    def colour(self) -> str:
        """``"red"``, ``"yellow"``, ``"green"`` or ``"off"``."""
        return signal_colour(self.state)


class SignalStates:
    """The signals of one simulation: their ids (read once) and their states per step."""

    def __init__(self, api: Any) -> None:
        self.api = api
        self.ids: tuple[str, ...] = tuple(api.trafficlight.getIDList())

    def __bool__(self) -> bool:
        return bool(self.ids)

    def states(self) -> dict[str, str]:
        """Signal id -> its state string now (one character per controlled link)."""
        get = self.api.trafficlight.getRedYellowGreenState
        return {t: get(t) for t in self.ids}

    def next_signal(self, vid: str) -> NextSignal | None:
        """The next signal on ``vid``'s route (None: none ahead)."""
        ahead = self.api.vehicle.getNextTLS(vid)
        if not ahead:
            return None
        tls, link, distance, state = ahead[0]
        return NextSignal(str(tls), int(link), str(state), float(max(distance, 0.0)))
