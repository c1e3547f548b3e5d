"""``sumo-rl-drive networks build|render|import|check``: the bundled maps built from plain XML,
their overview pictures, and maps imported from OpenStreetMap or OpenDRIVE."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from sumo_rl_drive.cli.common import console
from sumo_rl_drive.errors import ConfigError
from sumo_rl_drive.maps.corners import CORNER_RADIUS


def _cmd_networks_build(args: argparse.Namespace) -> int:
    from sumo_rl_drive.maps import build_map

    for name in args.maps:
        out = build_map(name, Path(args.output) if args.output else None)
        console.print(f"built {name} -> {out}")
    return 0


def _cmd_networks_render(args: argparse.Namespace) -> int:
    from sumo_rl_drive.maps.overview import render_overview

    out_dir = Path(args.output)
    for name in args.maps:
        stem = Path(name).name.removesuffix(".gz").removesuffix(".net.xml")
        out = render_overview(name, out_dir / f"{stem}.png", dpi=args.dpi)
        console.print(f"rendered {name} -> {out}")
    return 0


def parse_bbox(text: str | None) -> tuple[float, float, float, float] | None:
    """``--bbox W,S,E,N`` [degrees lon/lat] as four floats (None when not given)."""
    if text is None:
        return None
    parts = text.split(",")
    try:
        values = tuple(float(v) for v in parts)
    except ValueError:
        values = ()
    if len(values) != 4:
        raise ConfigError(f"--bbox {text!r}: give four numbers west,south,east,north (lon/lat)")
    return values[0], values[1], values[2], values[3]


def _cmd_networks_import(args: argparse.Namespace) -> int:
    from sumo_rl_drive.maps.importer import import_network

    result = import_network(
        Path(args.file),
        args.name,
        Path(args.out),
        vclass=args.vclass,
        tls=args.tls,
        bbox=parse_bbox(args.bbox),
        overwrite=args.overwrite,
        corner_radius=args.corner_radius,
    )
    console.print(f"imported {result.source} -> {result.folder}")
    for path in (*result.plain_xml, result.netccfg, result.net, result.overview):
        console.print(f"  {path.name}")
    console.print(
        f"{result.edges} edges, {result.lanes} lanes, traffic lights: {result.traffic_lights}, "
        f"for vclass {result.vclass}; netconvert took {result.netconvert_s:.2f} s "
        f"(import {result.import_s:.2f} s, build {result.build_s:.2f} s)"
    )
    if result.corners_rounded:
        console.print(
            f"  {result.corners_rounded} sharp corners inside edges rounded "
            f"(radius {args.corner_radius:g} m; --corner-radius 0 keeps them)"
        )
    from sumo_rl_drive.envs.serves import write_report

    summary = write_report(result.net, result.vclass, result.folder / "report.md")
    console.print(f"  report.md {summary}: which tasks the map serves, and why not")
    return 0


def _cmd_networks_check(args: argparse.Namespace) -> int:
    from sumo_rl_drive.envs.serves import check_network, render_report

    report = check_network(args.network, args.vclass)
    text = render_report(report)
    console.print(text, markup=False, highlight=False, soft_wrap=True)
    if args.output:
        Path(args.output).write_text(text)
        console.print(f"wrote {args.output}")
    return 0


def add_parser(sub: Any) -> None:
    from sumo_rl_drive.sim import BUNDLED_MAPS

    maps = list(BUNDLED_MAPS)
    net = sub.add_parser("networks", help="build, render, import or check road networks")
    net_sub = net.add_subparsers(dest="action", required=True)
    b = net_sub.add_parser("build", help="netconvert the plain-XML sources into .net.xml")
    b.add_argument(
        "maps", nargs="*", default=maps, help="map names or map folders (default: all bundled)"
    )
    b.add_argument("--output", help="output folder (default: next to the sources)")
    b.set_defaults(func=_cmd_networks_build)
    r = net_sub.add_parser("render", help="whole-map overview PNGs")
    r.add_argument("maps", nargs="*", default=maps, help="map names or .net.xml paths")
    r.add_argument("--output", default="docs/maps", help="output folder")
    r.add_argument("--dpi", type=int, default=150)
    r.set_defaults(func=_cmd_networks_render)
    i = net_sub.add_parser(
        "import", help="an OpenStreetMap or OpenDRIVE file as a map folder (plain XML, net, PNG)"
    )
    i.add_argument("file", help="the .osm, .osm.xml, .osm.gz or .xodr file")
    i.add_argument("--name", required=True, help="map name: letters, digits, _ and -")
    i.add_argument("--out", default="networks", help="folder that receives NAME/")
    i.add_argument("--vclass", default="passenger", help="SUMO vehicle class whose roads are kept")
    i.add_argument(
        "--tls",
        choices=("keep", "guess", "none"),
        default="keep",
        help="traffic lights: the source's, also netconvert's guesses, or none",
    )
    i.add_argument("--bbox", help="OSM only: keep roads within W,S,E,N (degrees lon/lat)")
    i.add_argument("--overwrite", action="store_true", help="replace an existing NAME folder")
    i.add_argument(
        "--corner-radius", type=float, default=CORNER_RADIUS, metavar="M",
        help="OSM only: corners inside an edge turning by over 30 degrees become arcs of this "
        "radius [m], so a car can drive them (0: kept sharp)",
    )  # fmt: skip
    i.set_defaults(func=_cmd_networks_import)
    c = net_sub.add_parser(
        "check", help="which tasks a network serves (and why not), its lanes, junctions, lights"
    )
    c.add_argument("network", help="a bundled map name or a .net.xml path")
    c.add_argument("--vclass", default="passenger", help="SUMO vehicle class the cars drive as")
    c.add_argument("--output", help="also write the report (Markdown) to this file")
    c.set_defaults(func=_cmd_networks_check)
