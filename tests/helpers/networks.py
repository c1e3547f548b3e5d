"""Networks nobody tuned for the tasks, made by the tests: small OpenStreetMap files written
here and imported with ``netconvert --osm``, and ``netgenerate`` grids with sidewalks and bike
lanes. They hold what real imports hold: footways, cycleways, rail, service roads, lanes a
passenger car may not use, one-way streets, dead ends and a roundabout.

Coordinates are given in metres east/north of a reference point and written as WGS84
latitude/longitude (netconvert projects them back to UTM metres).
"""

from __future__ import annotations

import math
import subprocess
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from xml.sax.saxutils import quoteattr

from sumo_rl_drive.sim.sumo_home import sumo_binary

LAT0, LON0 = 48.2, 16.37  # reference point of the test maps [deg]
_M_PER_DEG = 111_320.0

Tags = Mapping[str, str]


def _latlon(x: float, y: float) -> tuple[float, float]:
    return LAT0 + y / _M_PER_DEG, LON0 + x / (_M_PER_DEG * math.cos(math.radians(LAT0)))


def write_osm(
    path: Path,
    nodes: Mapping[int, tuple[float, float]],
    ways: Iterable[tuple[Sequence[int], Tags]],
    node_tags: Mapping[int, Tags] | None = None,
) -> Path:
    """Write a plain OSM XML file: ``nodes`` id -> (x, y) [m], ``ways`` (node ids, tags)."""
    node_tags = node_tags or {}
    lats, lons = zip(*(_latlon(x, y) for x, y in nodes.values()), strict=True)
    out = [
        "<?xml version='1.0' encoding='UTF-8'?>",
        '<osm version="0.6" generator="sumo-rl-drive tests">',
        f'  <bounds minlat="{min(lats):.7f}" minlon="{min(lons):.7f}" '
        f'maxlat="{max(lats):.7f}" maxlon="{max(lons):.7f}"/>',
    ]
    for nid, (x, y) in nodes.items():
        lat, lon = _latlon(x, y)
        tags = node_tags.get(nid, {})
        head = f'  <node id="{nid}" version="1" visible="true" lat="{lat:.7f}" lon="{lon:.7f}"'
        if not tags:
            out.append(head + "/>")
            continue
        out.append(head + ">")
        out += [f"    <tag k={quoteattr(k)} v={quoteattr(v)}/>" for k, v in tags.items()]
        out.append("  </node>")
    for i, (refs, tags) in enumerate(ways):
        out.append(f'  <way id="{1000 + i}" version="1" visible="true">')
        out += [f'    <nd ref="{r}"/>' for r in refs]
        out += [f"    <tag k={quoteattr(k)} v={quoteattr(v)}/>" for k, v in tags.items()]
        out.append("  </way>")
    out.append("</osm>")
    path.write_text("\n".join(out) + "\n")
    return path


def _road(kind: str, **extra: str) -> dict[str, str]:
    return {"highway": kind, **extra}


def town_osm(path: Path) -> Path:
    """A small town (about 800 m × 800 m) with everything a real import has.

    - a 4 × 4 grid of residential, tertiary and secondary streets, 200 m apart, some with
      sidewalks and cycle lanes tagged;
    - a one-way row and a one-way column of the grid;
    - a roundabout (``junction=roundabout``, radius 30 m) east of the grid with four arms,
      the east one a dead end;
    - a footway, a cycleway, a pedestrian street and a path across blocks;
    - a railway through the town with a level crossing, and a rail siding;
    - service roads (a dead-end driveway, a parking aisle);
    - a bus-only street (``access=no``, ``bus=yes``) and a street closed to motor vehicles.
    """
    nodes: dict[int, tuple[float, float]] = {}
    ways: list[tuple[Sequence[int], Tags]] = []
    node_tags: dict[int, Tags] = {}

    def grid(i: int, j: int) -> int:
        return 1 + i * 10 + j  # column i (x), row j (y)

    for i in range(4):
        for j in range(4):
            nodes[grid(i, j)] = (200.0 * i, 200.0 * j)
    # rows (west-east): row 0 tertiary with sidewalks and bike lanes, row 1 residential,
    # row 2 one-way eastbound, row 3 residential
    row_tags: list[Tags] = [
        _road("tertiary", sidewalk="both", **{"cycleway": "lane", "maxspeed": "50"}),
        _road("residential"),
        _road("residential", oneway="yes", sidewalk="right"),
        _road("residential", maxspeed="30"),
    ]
    nodes[601] = (300.0, 200.0)  # on row 1: a level crossing with the railway
    node_tags[601] = {"railway": "level_crossing"}
    for j, tags in enumerate(row_tags):
        refs = [grid(i, j) for i in range(4)]
        if j == 1:
            refs.insert(2, 601)
        ways.append((refs, tags))
    # columns (south-north): col 0 and 3 tertiary two-lane, col 1 residential, col 2 one-way
    # northbound
    col_tags: list[Tags] = [
        _road("tertiary", lanes="2", sidewalk="left"),
        _road("residential"),
        _road("residential", oneway="yes"),
        _road("secondary", lanes="4", sidewalk="both", **{"cycleway:right": "lane"}),
    ]
    for i, tags in enumerate(col_tags):
        ways.append(([grid(i, j) for j in range(4)], tags))
    # a roundabout east of the grid, centre (900, 300), radius 30 m, four arms
    cx, cy, r = 900.0, 300.0, 30.0
    ring = [200 + k for k in range(12)]
    for k, nid in enumerate(ring):
        a = 2 * math.pi * k / 12
        nodes[nid] = (cx + r * math.cos(a), cy + r * math.sin(a))
    ways.append(([*ring, ring[0]], _road("tertiary", junction="roundabout")))
    arms = {0: (1100.0, 300.0), 3: (900.0, 500.0), 6: (grid(3, 1),), 9: (900.0, 100.0)}
    for k, end in arms.items():
        if len(end) == 1:
            ways.append(([int(end[0]), ring[k]], _road("tertiary")))
            continue
        nid = 300 + k
        nodes[nid] = (end[0], end[1])
        ways.append(([ring[k], nid], _road("tertiary")))
    # the roundabout's north and south arms lead back into the grid's east column
    ways.append(([303, grid(3, 3)], _road("residential")))
    ways.append(([309, grid(3, 0)], _road("residential")))
    # paths for others than cars
    nodes[400] = (100.0, 100.0)
    nodes[401] = (100.0, 300.0)
    ways.append(([grid(0, 0), 400, grid(1, 1)], _road("footway")))
    ways.append(([grid(1, 2), 401, grid(0, 3)], _road("cycleway")))
    ways.append(([grid(1, 1), grid(2, 2)], _road("pedestrian")))
    ways.append(([grid(2, 0), grid(3, 1)], _road("path")))
    # a bus-only street and one closed to motor traffic
    ways.append(([grid(2, 1), grid(1, 2)], _road("residential", access="no", bus="yes")))
    ways.append(([grid(0, 1), grid(1, 0)], _road("residential", motor_vehicle="no")))
    # service roads: a dead-end driveway and a parking aisle off row 3
    nodes[500] = (300.0, 700.0)
    nodes[501] = (500.0, 680.0)
    nodes[502] = (560.0, 680.0)
    ways.append(([grid(1, 3), 500], _road("service", service="driveway")))
    ways.append(([grid(2, 3), 501, 502], _road("service", service="parking_aisle")))
    # a railway crossing row 1 at the level crossing, and a siding
    nodes[600] = (300.0, 80.0)
    nodes[602] = (300.0, 320.0)
    nodes[603] = (340.0, 380.0)
    ways.append(([600, 601, 602], {"railway": "rail"}))
    ways.append(([602, 603], {"railway": "rail", "service": "siding"}))
    return write_osm(path, nodes, ways, node_tags)


def town_with_lights(path: Path) -> Path:
    """4 x 4 crossings 150 m apart (3 x 3 blocks), two-way residential streets, traffic
    signals at the four inner crossings."""
    nodes = {10 * i + j: (150.0 * i, 150.0 * j) for i in range(4) for j in range(4)}
    ways: list[tuple[list[int], dict[str, str]]] = []
    for k in range(4):
        ways.append(([10 * i + k for i in range(4)], _road("residential")))
        ways.append(([10 * k + j for j in range(4)], _road("residential")))
    signals = {n: {"highway": "traffic_signals"} for n in (11, 12, 21, 22)}
    return write_osm(path, nodes, ways, signals)


def long_road_osm(path: Path) -> Path:
    """A 2.4 km straight country road (four lanes, sidewalks, cycle lanes) and what lies
    beside it: a footway and a railway alongside, a footway across it, a cycleway off it, a
    dead-end side road and a service road. The road ends in dead ends at both ends, so no
    route ever comes back: no navigation, but a long straight for cruise control.
    """
    nodes: dict[int, tuple[float, float]] = {}
    ways: list[tuple[Sequence[int], Tags]] = []
    main = [1, 2, 3, 4, 5]
    for k, x in zip(main, (0.0, 800.0, 1200.0, 1600.0, 2400.0), strict=True):
        nodes[k] = (x, 0.0)
    ways.append(
        (main, _road("primary", lanes="4", sidewalk="both", maxspeed="100", cycleway="lane"))
    )
    nodes.update({10: (0.0, 20.0), 11: (2400.0, 20.0), 12: (0.0, -30.0), 13: (2400.0, -30.0)})
    ways.append(([10, 11], _road("footway")))
    ways.append(([12, 13], {"railway": "rail"}))
    nodes.update({20: (1200.0, 60.0), 21: (1200.0, -60.0), 22: (1600.0, 60.0)})
    ways.append(([20, 3, 21], _road("footway")))  # across the road at a shared node
    ways.append(([4, 22], _road("cycleway")))
    nodes.update({30: (800.0, 250.0), 31: (850.0, 300.0), 32: (2000.0, -200.0)})
    ways.append(([2, 30, 31], _road("residential")))  # a dead-end side road
    nodes[33] = (2000.0, 0.0)
    ways[0] = ([1, 2, 3, 4, 33, 5], ways[0][1])
    ways.append(([33, 32], _road("service")))
    return write_osm(path, nodes, ways)


def netconvert_osm(osm: Path, out: Path, *options: str) -> Path:
    """``netconvert --osm-files osm -o out`` with ``options``; returns ``out``."""
    subprocess.run(
        [str(sumo_binary("netconvert")), "--osm-files", str(osm), "-o", str(out), *options],
        check=True,
        capture_output=True,
    )
    return out


def netgenerate_grid(out: Path, *options: str) -> Path:
    """``netgenerate --grid`` with ``options``; returns ``out``."""
    subprocess.run(
        [str(sumo_binary("netgenerate")), "--grid", "-o", str(out), *options],
        check=True,
        capture_output=True,
    )
    return out


# name -> how it is made (all small: each builds in well under a second)
OSM_DEFAULT: tuple[str, ...] = ()  # plain `netconvert --osm-files x.osm` as most users run it
OSM_WALK_BIKE = ("--osm.sidewalks", "--osm.bike-access", "--osm.crossings")
OSM_GUESS = (  # the options SUMO's OSM web wizard passes
    "--sidewalks.guess", "--bikelanes.guess", "--crossings.guess", "--geometry.remove",
    "--roundabouts.guess", "--ramps.guess", "--junctions.join", "--tls.guess-signals",
    "--tls.discard-simple", "--tls.join",
)  # fmt: skip
GRID_WALK_BIKE = (
    "--grid.number", "5", "--grid.length", "200", "--default.lanenumber", "2",
    "--sidewalks.guess", "--bikelanes.guess", "--tls.guess",
)  # fmt: skip
NETWORKS = ("osm_town", "osm_town_walk_bike", "osm_town_guess", "osm_long_road", "grid_walk_bike")


def build(name: str, folder: Path) -> Path:
    """Make the network ``name`` (one of NETWORKS) in ``folder`` (once; later calls reuse it)."""
    out = folder / f"{name}.net.xml"
    if out.exists():
        return out
    folder.mkdir(parents=True, exist_ok=True)
    if name == "grid_walk_bike":
        return netgenerate_grid(out, *GRID_WALK_BIKE)
    if name == "osm_long_road":
        return netconvert_osm(long_road_osm(folder / "long_road.osm"), out, *OSM_WALK_BIKE)
    options = {
        "osm_town": OSM_DEFAULT,
        "osm_town_walk_bike": OSM_WALK_BIKE,
        "osm_town_guess": OSM_GUESS,
    }[name]
    return netconvert_osm(town_osm(folder / "town.osm"), out, *options)
