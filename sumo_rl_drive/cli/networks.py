"""``sumo-rl-drive networks build|render``: the bundled maps built from their plain XML, and their
overview pictures."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from sumo_rl_drive.cli.common import console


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


def add_parser(sub: Any) -> None:
    from sumo_rl_drive.sim import BUNDLED_MAPS

    maps = list(BUNDLED_MAPS)
    net = sub.add_parser("networks", help="build or render the road networks")
    net_sub = net.add_subparsers(dest="action", required=True)
    b = net_sub.add_parser("build", help="netconvert the plain-XML sources into .net.xml")
    b.add_argument("maps", nargs="*", default=maps, help="map names (default: all)")
    b.add_argument("--output", help="output folder (default: next to the sources)")
    b.set_defaults(func=_cmd_networks_build)
    r = net_sub.add_parser("render", help="whole-map overview PNGs")
    r.add_argument("maps", nargs="*", default=maps, help="map names or .net.xml paths")
    r.add_argument("--output", default="docs/maps", help="output folder")
    r.add_argument("--dpi", type=int, default=150)
    r.set_defaults(func=_cmd_networks_render)
