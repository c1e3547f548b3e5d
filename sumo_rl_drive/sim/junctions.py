"""Right of way at junctions, as SUMO's junction logic has it, for each ego and step.

SUMO decides who waits at a junction from the junction logic in the network file: per link
(a connection through the junction, named here by its internal lanes) the links it must yield
to (``response``) and the links it crosses or merges with (``foes``). :class:`JunctionLogic`
reads those matrices once per network; :class:`JunctionWatch` answers, after each step, which
vehicles approach or are inside the ego's current or next junction on links that cross the
ego's, who must yield to whom, and whether the ego has the right of way (:class:`JunctionView`).

A foe has a claim on the junction when it is inside it, waits at its stop line, or reaches the
stop line within :data:`CLAIM_HORIZON` at its speed. The ego has the right of way when its link
is not red or yellow and no foe whose link the ego's must yield to has a claim. Inside the
junction the view keeps what held when the ego entered (``entered_with_right_of_way``).
At a traffic light a foe whose link shows red has no claim (it waits), and the view records
whether the ego entered while its own link showed red (``ran_red``).
"""

from __future__ import annotations

import gzip
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from sumo_rl_drive.common.frozen import fast_init
from sumo_rl_drive.sim.signals import RED_STATES

JUNCTION_RANGE = 50.0  # the next junction is watched from this far before its stop line [m]
FOE_RANGE = 80.0  # foes are watched from this far before their stop line [m]
CLAIM_HORIZON = 6.0  # a foe reaching its stop line within this has a claim [s]
AT_STOP_LINE = 2.0  # a foe this close to its stop line has a claim whatever its speed [m]
STANDING = 0.1  # below this a vehicle stands [m/s]
STOP_STATES = frozenset("ryYu")  # red, yellow, red-yellow: the ego may not enter


@fast_init
@dataclass(frozen=True)
class JunctionFoe:
    """A vehicle on a link that crosses (or merges with) the ego's at the same junction.

    Attributes:
        vid: its SUMO id.
        distance: from its front bumper to its stop line [m]; 0 inside the junction.
        speed: [m/s].
        inside: whether it is inside the junction.
        ego_yields: the ego's link must yield to its link (SUMO's junction logic).
        foe_yields: its link must yield to the ego's.
        claim: it is inside, or (its link not red) at its stop line or reaching it within
            CLAIM_HORIZON.
    """

    vid: str
    distance: float
    speed: float
    inside: bool
    ego_yields: bool
    foe_yields: bool
    claim: bool


@fast_init
@dataclass(frozen=True)
class JunctionView:
    """The ego's current or next junction after a step.

    Attributes:
        junction: the junction's id.
        link: the ego's first internal lane through it.
        state: SUMO's state of the ego's link ("M" major, "m" minor, "=" equal, "s" stop,
            "G"/"g"/"r"/"y" traffic light, ...).
        distance: from the ego's front bumper to its stop line [m]; 0 inside.
        inside: whether the ego is inside the junction (until its rear has left it).
        foes: the vehicles on crossing links, approaching or inside.
        right_of_way: approaching: the ego may go first now (its link not red or yellow, no
            foe it must yield to has a claim); inside: whether that held when it entered
            (None when it was not watched entering, e.g. placed inside).
        ran_red: inside: the ego entered while its link showed red (or red-yellow) at a
            traffic light; False approaching.
    """

    junction: str
    link: str
    state: str
    distance: float
    inside: bool
    foes: tuple[JunctionFoe, ...]
    right_of_way: bool | None
    ran_red: bool = False

    def foe(self, vid: str) -> JunctionFoe | None:
        """The foe ``vid``, or None."""
        for f in self.foes:
            if f.vid == vid:
                return f
        return None


class JunctionLogic:
    """The junction logic of a network file: which link yields to and crosses which.

    Links are named by their internal lanes (every lane of a link's passage maps to it).
    """

    def __init__(
        self,
        link_of: dict[str, tuple[str, int]],
        response: dict[str, tuple[int, ...]],
        foes: dict[str, tuple[int, ...]],
        lanes: dict[str, tuple[str, ...]],
    ) -> None:
        self.link_of = link_of  # internal lane -> (junction, link index)
        self.lanes = lanes  # junction -> its incoming and internal lanes
        self.response = response  # junction -> per link: bit mask of the links it yields to
        self.foes = foes  # junction -> per link: bit mask of the links it crosses or merges
        self._lengths: dict[str, float] = {}  # lane -> SUMO's length of it, as asked [m]

    def lane_length(self, api: Any, lane: str) -> float:
        """SUMO's length of ``lane`` [m] (``lane.getLength``: asked once per lane, as a
        network's lanes keep their lengths)."""
        length = self._lengths.get(lane)
        if length is None:
            length = self._lengths[lane] = api.lane.getLength(lane)
        return length

    @classmethod
    def read(cls, net_file: str | Path) -> JunctionLogic:
        """Read the logic of ``net_file`` (cached per file)."""
        return _read(str(Path(net_file).resolve()))

    def junction(self, lane: str) -> str | None:
        """The junction of internal lane ``lane`` (None for other lanes)."""
        link = self.link_of.get(lane)
        return link[0] if link else None

    def yields(self, lane: str, other: str) -> bool:
        """Whether the link of internal lane ``lane`` must yield to that of ``other``."""
        a, b = self.link_of.get(lane), self.link_of.get(other)
        if a is None or b is None or a[0] != b[0]:
            return False
        return bool(self.response[a[0]][a[1]] >> b[1] & 1)

    def crosses(self, lane: str, other: str) -> bool:
        """Whether the links of internal lanes ``lane`` and ``other`` cross or merge."""
        a, b = self.link_of.get(lane), self.link_of.get(other)
        if a is None or b is None or a[0] != b[0] or a[1] == b[1]:
            return False
        masks = self.foes[a[0]]
        return bool(masks[a[1]] >> b[1] & 1 or self.foes[b[0]][b[1]] >> a[1] & 1)


@lru_cache(maxsize=8)
def _read(net_file: str) -> JunctionLogic:
    link_of: dict[str, tuple[str, int]] = {}
    response: dict[str, tuple[int, ...]] = {}
    foes: dict[str, tuple[int, ...]] = {}
    lanes: dict[str, tuple[str, ...]] = {}
    chain: dict[str, str] = {}  # internal lane -> the next internal lane of its passage
    opened = gzip.open(net_file) if net_file.endswith(".gz") else open(net_file, "rb")  # noqa: SIM115
    with opened as stream:  # a .net.xml.gz as well
        for _, el in ET.iterparse(stream):
            if el.tag == "connection":
                src, via = el.get("from", ""), el.get("via")
                if src.startswith(":") and via:
                    chain[f"{src}_{el.get('fromLane')}"] = via
            elif el.tag == "junction" and el.get("type") != "internal":
                jid = el.get("id", "")
                internal = (el.get("intLanes") or "").split()
                requests = sorted(
                    (int(r.get("index", "0")), r.get("response", ""), r.get("foes", ""))
                    for r in el.iter("request")
                )
                if requests and len(requests) == len(internal):
                    response[jid] = tuple(int(r[1] or "0", 2) for r in requests)
                    foes[jid] = tuple(int(r[2] or "0", 2) for r in requests)
                    for i, lane in enumerate(internal):
                        link_of[lane] = (jid, i)
                    lanes[jid] = (*(el.get("incLanes") or "").split(), *internal)
                el.clear()
    # the first lane of a passage with an internal junction names the same link as the lane
    # the logic lists (its continuation)
    for first, nxt in chain.items():
        if first not in link_of and nxt in link_of:
            link_of[first] = link_of[nxt]
            jid = link_of[nxt][0]
            lanes[jid] = (*lanes[jid], first)
    return JunctionLogic(link_of, response, foes, lanes)


class JunctionWatch:
    """Per ego: its current or next junction after each step (:meth:`update`)."""

    def __init__(self, logic: JunctionLogic, vid: str) -> None:
        self.logic = logic
        self.vid = vid
        self._approach: JunctionView | None = None  # the last view before entering
        self._inside_junction = ""
        self._inside_link = ""
        self._entered_with: bool | None = None
        self._entered_on_red = False

    def update(self, api: Any) -> JunctionView | None:
        """The view now: the ego's lane and next link, and the vehicles on the junction's
        incoming and internal lanes."""
        veh = api.vehicle
        lane = veh.getLaneID(self.vid)
        logic = self.logic
        junction = logic.junction(lane)
        if (
            junction is None
            and self._inside_junction
            and lane
            and not lane.startswith(":")
            and veh.getLanePosition(self.vid) < veh.getLength(self.vid)
        ):  # the front has left the junction; the body still occupies it
            junction, lane = self._inside_junction, self._inside_link
        if junction is not None:
            before = (
                self._approach if self._approach and self._approach.junction == junction else None
            )
            if junction != self._inside_junction:
                self._inside_junction = junction
                self._entered_with = before.right_of_way if before else None
                self._entered_on_red = before is not None and before.state in RED_STATES
            self._inside_link = lane
            link, distance, inside = lane, 0.0, True
            state = before.state if before else _state_inside(api, lane)
        else:
            self._inside_junction = ""
            self._entered_with = None
            self._entered_on_red = False
            # the distance first: beyond JUNCTION_RANGE there is no view, whatever the links
            distance = (
                max(logic.lane_length(api, lane) - veh.getLanePosition(self.vid), 0.0)
                if lane
                else math.inf
            )
            links = veh.getNextLinks(self.vid) if distance <= JUNCTION_RANGE else ()
            if not links:
                self._approach = None
                return None
            link, state = str(links[0][4]), str(links[0][5])
            junction = logic.junction(link)
            if junction is None:
                self._approach = None
                return None
            inside = False
        others: list[str] = []
        for lane_id in logic.lanes.get(junction, ()):
            others.extend(api.lane.getLastStepVehicleIDs(lane_id))
        foes = tuple(
            f
            for o in dict.fromkeys(others)
            if o != self.vid and (f := self._foe(api, o, link, junction)) is not None
        )
        if inside:
            row = self._entered_with
        else:
            row = state not in STOP_STATES and not any(f.ego_yields and f.claim for f in foes)
        ran_red = inside and self._entered_on_red
        view = JunctionView(junction, link, state, distance, inside, foes, row, ran_red)
        if not inside:
            self._approach = view
        return view

    def _foe(self, api: Any, vid: str, link: str, junction: str) -> JunctionFoe | None:
        veh = api.vehicle
        logic = self.logic
        try:
            lane = veh.getLaneID(vid)
            if not lane:
                return None
            red = False
            if logic.junction(lane) == junction:
                foe_link, distance, inside = lane, 0.0, True
            elif lane.startswith(":"):
                return None  # inside another junction
            else:
                distance = logic.lane_length(api, lane) - veh.getLanePosition(vid)
                if distance > FOE_RANGE:
                    return None
                links = veh.getNextLinks(vid)
                if not links or logic.junction(str(links[0][4])) != junction:
                    return None
                foe_link, inside = str(links[0][4]), False
                red = str(links[0][5]) in RED_STATES  # waits at its light: no claim
            if not logic.crosses(link, foe_link):
                return None
            speed = float(veh.getSpeed(vid))
        except api.TraCIException:
            return None  # it left the simulation
        claim = inside or (
            not red and (distance <= AT_STOP_LINE or distance < CLAIM_HORIZON * speed)
        )
        return JunctionFoe(
            vid=vid,
            distance=float(max(distance, 0.0)),
            speed=speed,
            inside=inside,
            ego_yields=logic.yields(link, foe_link),
            foe_yields=logic.yields(foe_link, link),
            claim=bool(claim),
        )


def _state_inside(api: Any, lane: str) -> str:
    """The state of the link an internal lane leaves by (what the vehicle on it was given)."""
    links = api.lane.getLinks(lane)
    return str(links[0][5]) if links else ""


def collision_fault(
    view: JunctionView | None, other: str, ego_speed: float, other_speed: float | None
) -> str:
    """Whose fault a collision of the ego with vehicle ``other`` is: "ego", "other" or
    "unclear".

    At a junction where the two are on crossing links: the ego's when its link must yield to
    the other's and it entered without the right of way (or had not entered yet); the other's
    when the ego entered with the right of way, or the other's link must yield to the ego's.
    Elsewhere (same lane, links that do not cross): the one that moved into a standing vehicle;
    "unclear" when both moved. Speeds in [m/s].
    """
    foe = view.foe(other) if view is not None else None
    if foe is not None:
        if foe.ego_yields and view is not None and view.right_of_way is not True:
            return "ego"
        if foe.foe_yields or (view is not None and view.inside and view.right_of_way):
            return "other"
    ego_stands = ego_speed < STANDING
    other_stands = other_speed is not None and other_speed < STANDING
    if ego_stands and not other_stands:
        return "other"
    if other_stands and not ego_stands:
        return "ego"
    return "unclear"
