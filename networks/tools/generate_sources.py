"""Write the SUMO plain-XML sources of the three bundled maps.

The maps are authored as plain XML (``.nod.xml``, ``.edg.xml``, ``.typ.xml`` and a ``.netccfg``
netconvert configuration per map). Curved highway geometry with hundreds of shape points is
impractical to type by hand, so this script computes it and writes the XML; the XML files are
committed and are the sources that ``sumo-rl-drive networks build`` feeds to netconvert. Run it
again only when changing a map's design:

    python networks/tools/generate_sources.py

It is deterministic: the same script writes byte-identical files.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

NETWORKS = Path(__file__).resolve().parents[1]

# Shape points are written every this many metres along curves [m].
ARC_STEP = 5.0


@dataclass
class Turtle:
    """A point moving in the plane; yaw counter-clockwise from +x [rad]."""

    x: float
    y: float
    yaw: float
    points: list[tuple[float, float]] = field(default_factory=list)

    def straight(self, length: float) -> None:
        n = max(1, math.ceil(length / 50.0))
        for i in range(1, n + 1):
            s = length * i / n
            self.points.append((self.x + s * math.cos(self.yaw), self.y + s * math.sin(self.yaw)))
        self.x += length * math.cos(self.yaw)
        self.y += length * math.sin(self.yaw)

    def arc(self, radius: float, angle_deg: float) -> None:
        """Turn by ``angle_deg`` (positive = left) on a circle of ``radius`` [m]."""
        angle = math.radians(angle_deg)
        side = 1.0 if angle > 0 else -1.0
        cx = self.x - side * radius * math.sin(self.yaw)
        cy = self.y + side * radius * math.cos(self.yaw)
        n = max(2, math.ceil(abs(angle) * radius / ARC_STEP))
        start = math.atan2(self.y - cy, self.x - cx)
        for i in range(1, n + 1):
            a = start + angle * i / n
            self.points.append((cx + radius * math.cos(a), cy + radius * math.sin(a)))
        self.x, self.y = self.points[-1]
        self.yaw += angle

    def take(self) -> list[tuple[float, float]]:
        pts, self.points = self.points, []
        return pts


def fmt(v: float) -> str:
    return f"{v:.2f}"


def shape_attr(points: Sequence[tuple[float, ...]]) -> str:
    return " ".join(",".join(fmt(c) for c in p) for p in points)


@dataclass
class PlainNet:
    """Accumulates nodes and edges and writes plain XML."""

    name: str
    nodes: list[str] = field(default_factory=list)
    edges: list[str] = field(default_factory=list)
    types: list[str] = field(default_factory=list)

    def node(
        self,
        nid: str,
        x: float,
        y: float,
        z: float = 0.0,
        kind: str = "priority",
        shape_radius: float | None = None,
    ) -> None:
        extra = ""
        if shape_radius is not None:
            # a custom junction outline: a 16-gon around the node, so that the turns inside
            # have a radius a real car can drive
            pts = [
                (x + shape_radius * math.cos(2 * math.pi * k / 16),
                 y + shape_radius * math.sin(2 * math.pi * k / 16))
                for k in range(16)
            ]  # fmt: skip
            extra = f' shape="{shape_attr(pts)}"'

        self.nodes.append(
            f'    <node id="{nid}" x="{fmt(x)}" y="{fmt(y)}" z="{fmt(z)}" type="{kind}"{extra}/>'
        )

    def edge(
        self,
        eid: str,
        frm: str,
        to: str,
        etype: str,
        shape: Sequence[tuple[float, ...]] | None = None,
        name: str | None = None,
        params: dict[str, str] | None = None,
    ) -> None:
        attrs = f'id="{eid}" from="{frm}" to="{to}" type="{etype}"'
        if name:
            attrs += f" name={quoteattr(name)}"
        if shape:
            attrs += f' shape="{shape_attr(shape)}"'
        if params:
            inner = "".join(
                f'\n        <param key="{k}" value="{v}"/>' for k, v in sorted(params.items())
            )
            self.edges.append(f"    <edge {attrs}>{inner}\n    </edge>")
        else:
            self.edges.append(f"    <edge {attrs}/>")

    def two_way(
        self,
        eid: str,
        frm: str,
        to: str,
        etype: str,
        shape: Sequence[tuple[float, ...]] | None = None,
        name: str | None = None,
        params: dict[str, str] | None = None,
    ) -> None:
        """An edge ``eid`` from ``frm`` to ``to`` and its reverse ``-eid``."""
        self.edge(eid, frm, to, etype, shape=shape, name=name, params=params)
        rev = list(reversed(shape)) if shape else None
        self.edge(f"-{eid}", to, frm, etype, shape=rev, name=name, params=params)

    def write(self, options: dict[str, str], description: str) -> None:
        out = NETWORKS / self.name
        out.mkdir(parents=True, exist_ok=True)
        head = f"<!-- {description} Written by networks/tools/generate_sources.py. -->\n"
        (out / f"{self.name}.nod.xml").write_text(
            head + "<nodes>\n" + "\n".join(self.nodes) + "\n</nodes>\n"
        )
        (out / f"{self.name}.edg.xml").write_text(
            head + "<edges>\n" + "\n".join(self.edges) + "\n</edges>\n"
        )
        (out / f"{self.name}.typ.xml").write_text(
            head + "<types>\n" + "\n".join(self.types) + "\n</types>\n"
        )
        opts = "\n".join(f'        <{k} value="{v}"/>' for k, v in options.items())
        (out / f"{self.name}.netccfg").write_text(
            f"""<?xml version="1.0" encoding="UTF-8"?>
{head}<configuration>
    <input>
        <node-files value="{self.name}.nod.xml"/>
        <edge-files value="{self.name}.edg.xml"/>
        <type-files value="{self.name}.typ.xml"/>
    </input>
    <output>
        <output-file value="{self.name}.net.xml"/>
    </output>
    <processing>
{opts}
    </processing>
</configuration>
"""
        )


COMMON_OPTIONS = {
    "offset.disable-normalization": "true",
    "no-turnarounds": "true",
    "tls.guess": "false",
    "junctions.join": "false",
    "geometry.remove": "false",
}


# --------------------------------------------------------------------------------------------
# highway_eight: a figure-eight highway, 3 lanes per direction, 4 m lanes, with an overpass at
# the centre. The forward direction drives the east lobe clockwise (right curves) and the west
# lobe counter-clockwise (left curves); the reverse direction the other way round.
# --------------------------------------------------------------------------------------------

BRIDGE_HEIGHT = 8.0  # deck height at the crossing [m]
BRIDGE_RAMP = 200.0  # ramp length on either side of the crossing [m]
BRIDGE_FLAT = 25.0  # level deck on either side of the crossing [m]


def lobe_straight(arcs_half: list[tuple[float, float]], middle: float, sign: float) -> float:
    """Length of the straight from the crossing so the lobe is mirror-symmetric about y = 0."""
    t = Turtle(0.0, 0.0, math.radians(45.0 if sign < 0 else 135.0))
    for r, a in arcs_half:
        t.arc(r, sign * a)
    # after the half arcs the heading is -90 deg (east lobe) / -90 deg (west lobe, mirrored)
    y_end = t.y - middle / 2.0
    return -y_end / math.sin(math.radians(45.0))


def smooth_z(s: float, crossing: float) -> float:
    """Deck height at ``s`` along the bridge edge [m]: BRIDGE_HEIGHT around the crossing point at
    ``crossing`` [m], falling smoothly to 0 over BRIDGE_RAMP on either side."""
    d = abs(s - crossing)
    if d <= BRIDGE_FLAT:
        return BRIDGE_HEIGHT
    u = min(1.0, (d - BRIDGE_FLAT) / BRIDGE_RAMP)
    return BRIDGE_HEIGHT * (1.0 - (3 * u * u - 2 * u * u * u))


def lobe(
    name: str,
    start: tuple[float, float],
    heading_deg: float,
    half: list[tuple[float, float]],
    middle: float,
    sign: float,
) -> tuple[list[tuple[str, list[tuple[float, float]]]], list[tuple[float, float]]]:
    """One lobe of the eight: the arcs ``half`` (radius [m], angle [deg]), a middle straight,
    the arcs again in reverse order; ``sign`` -1 turns right, +1 left. Returns the edges'
    (id, shape points) and the nodes between them; the lobe must close back to the mirror
    image of ``start``."""
    t = Turtle(*start, math.radians(heading_deg))
    parts: list[tuple[str, list[tuple[float, float]]]] = []
    nodes = [start]
    for r, a in half:
        t.arc(r, sign * a)
        parts.append((f"{name}_{len(parts) + 1}", t.take()))
        nodes.append((t.x, t.y))
    t.straight(middle)
    parts.append((f"{name}_{len(parts) + 1}", t.take()))
    nodes.append((t.x, t.y))
    for r, a in reversed(half):
        t.arc(r, sign * a)
        parts.append((f"{name}_{len(parts) + 1}", t.take()))
        nodes.append((t.x, t.y))
    assert abs(t.y + start[1]) < 0.05 and abs(t.x - start[0]) < 0.05, (t.x, t.y)
    return parts, nodes


def highway_eight() -> None:
    net = PlainNet("highway_eight")
    net.types.append(
        '    <type id="highway" priority="10" numLanes="3" speed="25.00" width="4.00"'
        ' spreadType="right" sidewalkWidth="0"/>'
    )
    # east lobe (clockwise, right curves) and west lobe (counter-clockwise, left curves)
    east_half = [(170.0, 50.0), (270.0, 85.0)]
    east_middle = 110.0
    west_half = [(230.0, 45.0), (150.0, 90.0)]
    west_middle = 200.0
    le = lobe_straight(east_half, east_middle, -1.0)
    lw = lobe_straight(west_half, west_middle, +1.0)
    assert min(le, lw) > BRIDGE_RAMP + BRIDGE_FLAT + 20, (le, lw)

    c45 = math.cos(math.radians(45.0))
    # Lobe arcs start at the end of the straights.
    e_start = (le * c45, le * c45)  # heading 45 deg
    w_start = (-lw * c45, lw * c45)  # heading 135 deg

    east_parts, nodes_e = lobe("east", e_start, 45.0, east_half, east_middle, -1.0)
    west_parts, nodes_w = lobe("west", w_start, 135.0, west_half, west_middle, +1.0)

    for i, (x, y) in enumerate(nodes_e):
        net.node(f"E{i}", x, y)
    for i, (x, y) in enumerate(nodes_w):
        net.node(f"W{i}", x, y)
    n_e, n_w = len(nodes_e) - 1, len(nodes_w) - 1

    # The bridge: from the end of the west lobe (W{n_w}, heading 45 deg) over the crossing to the
    # start of the east lobe (E0). Raised; the underpass runs from E{n_e} to W0 at ground level.
    bx0, by0 = nodes_w[-1]
    bx1, by1 = nodes_e[0]
    total = math.hypot(bx1 - bx0, by1 - by0)
    n = math.ceil(total / 10.0)
    bridge = [
        (
            bx0 + (bx1 - bx0) * i / n,
            by0 + (by1 - by0) * i / n,
            smooth_z(total * i / n, lw),
        )
        for i in range(n + 1)
    ]
    net.two_way("bridge", f"W{n_w}", "E0", "highway", shape=bridge, name="Overpass")
    ux0, uy0 = nodes_e[-1]
    ux1, uy1 = nodes_w[0]
    net.two_way(
        "underpass",
        f"E{n_e}",
        "W0",
        "highway",
        shape=[(ux0, uy0), (ux1, uy1)],
        name="Underpass",
    )
    for i, (eid, pts) in enumerate(east_parts):
        net.two_way(eid, f"E{i}", f"E{i + 1}", "highway", shape=[nodes_e[i], *pts])
    for i, (eid, pts) in enumerate(west_parts):
        net.two_way(eid, f"W{i}", f"W{i + 1}", "highway", shape=[nodes_w[i], *pts])

    net.write(
        {**COMMON_OPTIONS, "junctions.corner-detail": "0"},
        "highway_eight: figure-eight highway with an overpass at the centre.",
    )


# --------------------------------------------------------------------------------------------
# long_straights: two 2.6 km straights, 4 lanes per direction, joined by semicircular ends.
# --------------------------------------------------------------------------------------------

STRAIGHT_LENGTH = 2600.0  # [m]
LOOP_RADIUS = 160.0  # [m]


def long_straights() -> None:
    net = PlainNet("long_straights")
    net.types.append(
        '    <type id="boulevard" priority="10" numLanes="4" speed="27.78" width="3.50"'
        ' spreadType="right" sidewalkWidth="0"/>'
    )
    length, radius = STRAIGHT_LENGTH, LOOP_RADIUS
    # south straight along y = 0 (eastbound is the forward direction), north straight y = 2R.
    net.node("SW", 0.0, 0.0)
    net.node("SE", length, 0.0)
    net.node("NE", length, 2 * radius)
    net.node("NW", 0.0, 2 * radius)
    net.two_way("south", "SW", "SE", "boulevard", name="South straight")
    net.two_way("north", "NE", "NW", "boulevard", name="North straight")
    t = Turtle(length, 0.0, 0.0)
    t.arc(radius, 180.0)
    net.two_way("east_loop", "SE", "NE", "boulevard", shape=[(length, 0.0), *t.take()])
    t = Turtle(0.0, 2 * radius, math.pi)
    t.arc(radius, 180.0)
    net.two_way("west_loop", "NW", "SW", "boulevard", shape=[(0.0, 2 * radius), *t.take()])
    net.write(
        {**COMMON_OPTIONS, "junctions.corner-detail": "0"},
        "long_straights: two 2.6 km four-lane straights joined by loops.",
    )


# --------------------------------------------------------------------------------------------
# rural_junctions: a small town on an irregular 5 x 4 grid; narrow two-lane roads, a four-lane
# main street (lane changes before turns), curved outer lanes and roads without markings.
# --------------------------------------------------------------------------------------------

GRID_X = [0.0, 135.0, 275.0, 420.0, 555.0]
GRID_Y = [0.0, 125.0, 245.0, 385.0]
JITTER = {
    (1, 1): (6.0, -8.0),
    (2, 1): (-10.0, 5.0),
    (3, 1): (4.0, 9.0),
    (1, 2): (-7.0, 4.0),
    (3, 2): (8.0, -6.0),
    (2, 3): (12.0, 10.0),
    (4, 1): (10.0, 0.0),
    (0, 2): (-6.0, 0.0),
}
MAIN_ROW = 2  # the main street (two lanes per direction)
# Radius of the junction outlines [m]: with netconvert's default outlines the right turns on these
# narrow roads have kerb radii of 1.6-3 m, tighter than a real car can drive (turning circle
# 11.5 m); 10 m outlines give turn radii of about 7-14 m.
JUNCTION_RADIUS = 10.0
REMOVED = {((1, 1), (2, 1))}  # an interior gap: two more T junctions
UNMARKED = {  # outer rural lanes without lane markings
    ((0, 0), (1, 0)),
    ((1, 0), (2, 0)),
    ((0, 0), (0, 1)),
    ((0, 1), (0, 2)),
    ((4, 0), (4, 1)),
    ((3, 3), (4, 3)),
}
CURVED = {  # edge -> lateral bulge of its midpoint [m]
    ((0, 0), (1, 0)): -18.0,
    ((1, 0), (2, 0)): 10.0,
    ((0, 1), (0, 2)): -14.0,
    ((4, 0), (4, 1)): 16.0,
    ((2, 3), (3, 3)): 14.0,
    ((3, 3), (4, 3)): -12.0,
    ((2, 0), (2, 1)): 9.0,
}


LIGHTS = ((1, 2), (2, 2), (3, 1), (3, 2))  # rural_junctions_lights: its four X junctions


def rural_junctions(
    name: str = "rural_junctions", lights: tuple[tuple[int, int], ...] = ()
) -> None:
    """The rural town; ``lights``: grid positions whose junctions get traffic lights (SUMO's
    static default programme, 90 s cycle)."""
    net = PlainNet(name)
    net.types.extend(
        [
            '    <type id="rural" priority="2" numLanes="1" speed="13.89" width="3.00"'
            ' spreadType="right" sidewalkWidth="0"/>',
            '    <type id="main" priority="4" numLanes="2" speed="13.89" width="3.20"'
            ' spreadType="right" sidewalkWidth="0"/>',
        ]
    )

    def pos(i: int, j: int) -> tuple[float, float]:
        dx, dy = JITTER.get((i, j), (0.0, 0.0))
        return GRID_X[i] + dx, GRID_Y[j] + dy

    for i in range(len(GRID_X)):
        for j in range(len(GRID_Y)):
            kind = "traffic_light" if (i, j) in lights else "priority"
            net.node(f"J{i}{j}", *pos(i, j), kind=kind, shape_radius=JUNCTION_RADIUS)

    def add(a: tuple[int, int], b: tuple[int, int], etype: str) -> None:
        if (a, b) in REMOVED:
            return
        (x0, y0), (x1, y1) = pos(*a), pos(*b)
        shape = None
        bulge = CURVED.get((a, b))
        if bulge is not None:
            # a quadratic curve through the bulged midpoint, sampled every ~5 m
            length = math.hypot(x1 - x0, y1 - y0)
            nx, ny = -(y1 - y0) / length, (x1 - x0) / length
            mx, my = (x0 + x1) / 2 + bulge * nx, (y0 + y1) / 2 + bulge * ny
            n = math.ceil(length / ARC_STEP)
            shape = []
            for k in range(n + 1):
                u = k / n
                shape.append(
                    (
                        (1 - u) ** 2 * x0 + 2 * (1 - u) * u * mx + u * u * x1,
                        (1 - u) ** 2 * y0 + 2 * (1 - u) * u * my + u * u * y1,
                    )
                )
        params = {"markings": "none"} if (a, b) in UNMARKED else None
        net.two_way(
            f"J{a[0]}{a[1]}_J{b[0]}{b[1]}",
            f"J{a[0]}{a[1]}",
            f"J{b[0]}{b[1]}",
            etype,
            shape=shape,
            params=params,
        )

    for j in range(len(GRID_Y)):
        for i in range(len(GRID_X) - 1):
            add((i, j), (i + 1, j), "main" if j == MAIN_ROW else "rural")
    for i in range(len(GRID_X)):
        for j in range(len(GRID_Y) - 1):
            add((i, j), (i, j + 1), "rural")

    described = (
        f"{name}: the rural town with traffic lights at its four X junctions."
        if lights
        else f"{name}: a small rural town with T and X junctions."
    )
    net.write({**COMMON_OPTIONS, "junctions.corner-detail": "5"}, described)


def main() -> None:
    highway_eight()
    long_straights()
    rural_junctions()
    rural_junctions("rural_junctions_lights", LIGHTS)


if __name__ == "__main__":
    main()
