"""Importing a road network from OpenStreetMap (``.osm``, ``.osm.xml``, ``.osm.gz``) or OpenDRIVE
(``.xodr``) into a map folder like the bundled ones in ``networks/``.

:func:`import_network` writes ``OUT_ROOT/NAME/``:

1. netconvert turns the source into SUMO plain XML (``NAME.nod.xml``, ``.edg.xml``, ``.con.xml``,
   ``.tll.xml``, ``.typ.xml``), keeping only the roads the vehicle class may use;
2. ``NAME.netccfg`` builds the network from that plain XML (so the map can be edited like a
   bundled one, and :func:`~sumo_rl_drive.maps.build.build_map` rebuilds it);
3. ``NAME.net.xml`` is built from ``NAME.netccfg``; 4. ``NAME.png`` is its overview.

Everything is written into a temporary folder next to the target and renamed at the end, so a
failure leaves nothing behind. OpenStreetMap coordinates are projected to UTM, millions of
metres from the origin, where float32 (the road map's junction outlines) resolves only 0.5 m:
the import lets netconvert shift them to the origin (the shift and the projection stay in the
plain XML's ``<location>``), and the rebuild keeps them. OpenDRIVE keeps its own coordinates.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import time
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Literal
from xml.etree import ElementTree

from sumo_rl_drive.errors import ConfigError, SumoRlDriveError
from sumo_rl_drive.maps.corners import CORNER_RADIUS, round_corners
from sumo_rl_drive.maps.overview import render_overview
from sumo_rl_drive.sim.permissions import check_vclass
from sumo_rl_drive.sim.sumo_home import ensure_sumo_home_env, sumo_binary

TlsMode = Literal["keep", "guess", "none"]
TLS_MODES: tuple[TlsMode, ...] = ("keep", "guess", "none")
SOURCE_SUFFIXES = {".osm": "osm", ".osm.xml": "osm", ".osm.gz": "osm", ".xodr": "opendrive"}
"""The file endings :func:`import_network` reads, and the format of each."""
PLAIN_FILES = (
    ("nod", "node-files"),
    ("edg", "edge-files"),
    ("con", "connection-files"),
    ("tll", "tllogic-files"),
    ("typ", "type-files"),
)
"""The plain-XML files netconvert writes (``NAME.<kind>.xml``) and their netccfg input option."""
_NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_-]*")
_TLS_OPTIONS: dict[TlsMode, list[str]] = {
    "keep": ["--tls.guess", "false"],
    "guess": ["--tls.guess", "true"],
    # not with --tls.discard-simple: together the two discard only lights at geometry-like nodes
    "none": ["--tls.discard-loaded", "true", "--tls.guess", "false"],
}
"""netconvert's options for each traffic-light mode: the source's lights (``keep``), also guessed
ones (``guess``), none (``none``: every light loaded from OSM or OpenDRIVE is dropped)."""


class MapImportError(SumoRlDriveError, ValueError):
    """A network that cannot be imported: a bad argument, a file netconvert refuses, a result
    without roads, an existing folder (the message names the file and what is wrong)."""


class MapSourceNotFoundError(MapImportError, FileNotFoundError):
    """The source file to import does not exist."""


@dataclass(frozen=True)
class ImportResult:
    """What :func:`import_network` wrote and measured.

    Attributes:
        folder: the map folder ``OUT_ROOT/NAME``.
        net: the built network ``NAME.net.xml`` (what the simulation loads).
        netccfg: ``NAME.netccfg``, which builds ``net`` from the plain XML.
        plain_xml: the plain-XML sources (nodes, edges, connections, traffic lights, types).
        overview: the overview picture ``NAME.png``.
        source: the imported file (resolved).
        kind: ``"osm"`` or ``"opendrive"``.
        vclass: the SUMO vehicle class whose roads were kept.
        tls: which traffic lights were kept (``keep``, ``guess``, ``none``).
        bbox: (west, south, east, north) [degrees lon/lat] the OSM import was cut to, or None.
        edges: roads (one per direction; internal junction edges not counted) of ``net``.
        lanes: lanes of those edges.
        traffic_lights: traffic-light programs (``<tlLogic>``) of ``net``.
        corners_rounded: sharp corners inside OSM edges rounded into arcs
            (:mod:`sumo_rl_drive.maps.corners`).
        import_s: wall time of netconvert's import of the source [s].
        build_s: wall time of netconvert's build of ``net`` from the plain XML [s].
    """

    folder: Path
    net: Path
    netccfg: Path
    plain_xml: tuple[Path, ...]
    overview: Path
    source: Path
    kind: str
    vclass: str
    tls: TlsMode
    bbox: tuple[float, float, float, float] | None
    edges: int
    lanes: int
    traffic_lights: int
    corners_rounded: int
    import_s: float
    build_s: float

    @property
    def netconvert_s(self) -> float:
        """The wall time both netconvert runs took together [s]."""
        return self.import_s + self.build_s


def source_kind(source: Path) -> str:
    """``"osm"`` or ``"opendrive"`` by the file's ending; :class:`MapImportError` otherwise."""
    name = source.name.lower()
    for suffix, kind in sorted(SOURCE_SUFFIXES.items(), key=lambda kv: -len(kv[0])):
        if name.endswith(suffix):
            return kind
    known = ", ".join(SOURCE_SUFFIXES)
    raise MapImportError(f"{source}: unknown file type (an importable network ends in {known})")


def check_import_args(
    source: Path,
    name: str,
    vclass: str,
    tls: str,
    bbox: tuple[float, float, float, float] | None,
) -> str:
    """Check the arguments of :func:`import_network` before anything runs; returns the kind."""
    if not _NAME.fullmatch(name):
        raise MapImportError(
            f"bad map name {name!r}: use only letters, digits, '_' and '-', not first (it names "
            "the folder and its files)"
        )
    try:
        check_vclass(vclass)
    except ConfigError as exc:  # the import's own error, with the same message
        raise MapImportError(str(exc)) from None
    if tls not in TLS_MODES:
        raise MapImportError(f"unknown traffic-light mode {tls!r}; use one of {TLS_MODES}")
    kind = source_kind(source)
    if not source.exists():
        raise MapSourceNotFoundError(f"{source}: no such file")
    if not source.is_file():
        raise MapImportError(f"{source}: not a file")
    if bbox is not None:
        if kind != "osm":
            raise MapImportError(f"{source}: a bounding box applies only to OpenStreetMap files")
        west, south, east, north = bbox
        if not (-180 <= west < east <= 180 and -90 <= south < north <= 90):
            raise MapImportError(
                f"bad bounding box {bbox}: need west < east in [-180, 180] and south < north "
                "in [-90, 90] (degrees lon/lat)"
            )
    return kind


def import_options(
    kind: str, vclass: str, tls: TlsMode, bbox: tuple[float, float, float, float] | None
) -> list[str]:
    """netconvert's options for importing a source of ``kind`` (without input and output).

    OpenDRIVE's plain edges list every lane (``--plain-output.lanes``): netconvert 1.28 leaves
    out lane widths that are equal across an edge, and the rebuild would take the type's 3.65 m
    instead; OSM's do not, as the lanes' computed shapes would then be fixed shapes and move
    the rebuilt junctions. Either way the network rebuilt from the plain XML has the lanes
    (widths, lengths, speeds) a direct import has (checked on the tests' files).
    """
    opts = ["--no-turnarounds", "true", "--remove-edges.isolated", "true"]
    opts += ["--keep-edges.by-vclass", vclass, "--roundabouts.guess", "true"]
    opts += _TLS_OPTIONS[tls]
    if kind == "osm":  # many shape-only nodes, clusters of junctions, ramps; UTM: shift to 0
        opts += ["--geometry.remove", "true", "--junctions.join", "true", "--ramps.guess", "true"]
        if bbox is not None:
            opts += ["--keep-edges.in-geo-boundary", ",".join(f"{v:.7f}" for v in bbox)]
    else:  # its own coordinates; lanes written out, or their widths are lost (netconvert 1.28)
        opts += ["--offset.disable-normalization", "true", "--plain-output.lanes", "true"]
    return opts


def write_netccfg(path: Path, name: str, plain: list[Path], comment: str) -> Path:
    """Write the netconvert configuration that builds ``NAME.net.xml`` from the ``plain`` files
    (relative to its folder), with the options that still apply to plain XML."""
    root = ElementTree.Element("configuration")
    inputs = ElementTree.SubElement(root, "input")
    option = dict(PLAIN_FILES)
    for file in plain:
        kind = file.name.removeprefix(f"{name}.").removesuffix(".xml")
        ElementTree.SubElement(inputs, option[kind], value=file.name)
    output = ElementTree.SubElement(root, "output")
    ElementTree.SubElement(output, "output-file", value=f"{name}.net.xml")
    processing = ElementTree.SubElement(root, "processing")
    for key in ("offset.disable-normalization", "no-turnarounds"):
        ElementTree.SubElement(processing, key, value="true")
    ElementTree.SubElement(processing, "tls.guess", value="false")  # the lights are in .tll.xml
    ElementTree.indent(root, space="    ")
    body = ElementTree.tostring(root, encoding="unicode")
    path.write_text(f'<?xml version="1.0" encoding="UTF-8"?>\n<!-- {comment} -->\n{body}\n')
    return path


def netconvert(args: list[str], cwd: Path, what: Path) -> float:
    """Run netconvert with ``args`` in ``cwd``; returns its wall time [s].

    Raises:
        MapImportError: netconvert failed; names ``what`` and gives netconvert's last errors.
    """
    ensure_sumo_home_env()
    env = dict(os.environ)
    proj = Path(env["SUMO_HOME"]) / "data" / "proj"
    if (proj / "proj.db").is_file():  # eclipse-sumo's projection database (else PROJ warns)
        env.setdefault("PROJ_DATA", str(proj))
        env.setdefault("PROJ_LIB", str(proj))
    cmd = [str(sumo_binary("netconvert")), *args]
    start = time.perf_counter()
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, check=False)
    seconds = time.perf_counter() - start
    if proc.returncode != 0:
        raise MapImportError(
            f"netconvert refused {what} (exit {proc.returncode}): {last_errors(proc.stderr)}"
        )
    return seconds


def last_errors(stderr: str, count: int = 3) -> str:
    """netconvert's last ``count`` error messages (``Error: ...`` and the indented lines under
    it, such as ``In file ...``) on one line each; the last lines of ``stderr`` if none."""
    errors: list[str] = []
    for line in stderr.splitlines():
        if line.startswith("Error:"):
            errors.append(line.strip())
        elif errors and line.startswith(" ") and line.strip():
            errors[-1] += " " + line.strip()
    if not errors:
        errors = [line.strip() for line in stderr.splitlines() if line.strip()][-count:]
    return "\n".join(errors[-count:]) or "(no message)"


def count_net(net: Path) -> tuple[int, int, int]:
    """(edges, lanes, traffic-light programs) of a network file; internal edges not counted."""
    edges = lanes = tls = 0
    for _, elem in ElementTree.iterparse(net):
        if elem.tag == "edge" and elem.get("function") != "internal":
            edges += 1
            lanes += sum(1 for child in elem if child.tag == "lane")
        elif elem.tag == "tlLogic":
            tls += 1
        if elem.tag in ("edge", "tlLogic", "junction", "connection"):
            elem.clear()
    return edges, lanes, tls


def _count_plain_edges(edg: Path) -> int:
    return sum(1 for _, elem in ElementTree.iterparse(edg) if elem.tag == "edge")


def import_network(
    source: Path,
    name: str,
    out_root: Path,
    vclass: str = "passenger",
    tls: TlsMode = "keep",
    bbox: tuple[float, float, float, float] | None = None,
    overwrite: bool = False,
    corner_radius: float = CORNER_RADIUS,
) -> ImportResult:
    """Import ``source`` (OpenStreetMap or OpenDRIVE) into the map folder ``out_root/name``.

    Args:
        source: an ``.osm``, ``.osm.xml``, ``.osm.gz`` or ``.xodr`` file.
        name: the map's name (letters, digits, ``_``, ``-``): its folder and file names.
        out_root: the folder that receives ``name/`` (e.g. ``networks``).
        vclass: the SUMO vehicle class of the ego; only roads it may use are kept.
        tls: ``keep`` the source's traffic lights, also ``guess`` lights at junctions
            netconvert finds fit, or ``none`` at all.
        bbox: (west, south, east, north) [degrees lon/lat]: keep only OSM roads within it.
        overwrite: replace an existing ``out_root/name`` (otherwise refused).
        corner_radius: OSM only: corners inside an edge that turn by more than 30 degrees
            become arcs of this radius [m] (smaller between short segments), so a car can
            drive them; 0 keeps them sharp.

    Raises:
        MapImportError: a bad argument, a file netconvert refuses, no road the vehicle class
            may use, or an existing folder (:class:`MapSourceNotFoundError`: no such file).
    """
    source = Path(source).expanduser()
    kind = check_import_args(source, name, vclass, tls, bbox)
    source = source.resolve()
    out_root = Path(out_root)
    folder = out_root / name
    if folder.exists() and not overwrite:
        raise MapImportError(f"{folder} exists; choose another name or overwrite it (--overwrite)")
    if out_root.exists() and not out_root.is_dir():
        raise MapImportError(f"{out_root}: not a folder (the map goes into {folder})")
    out_root.mkdir(parents=True, exist_ok=True)
    tmp = out_root / f".{name}.{uuid.uuid4().hex[:8]}.importing"  # renamed to folder at the end
    tmp.mkdir()
    try:
        flag = "--osm-files" if kind == "osm" else "--opendrive-files"
        opts = [flag, str(source), *import_options(kind, vclass, tls, bbox)]
        import_s = netconvert([*opts, "--plain-output-prefix", name], tmp, source)
        (tmp / f"{name}.netccfg").unlink(missing_ok=True)  # netconvert's, naming the source
        plain = [
            tmp / f"{name}.{k}.xml" for k, _ in PLAIN_FILES if (tmp / f"{name}.{k}.xml").exists()
        ]
        edg = tmp / f"{name}.edg.xml"
        if not edg.is_file() or _count_plain_edges(edg) == 0:
            raise MapImportError(
                f"{source}: no road the vehicle class {vclass} may use"
                + (f" within {bbox}" if bbox else "")
                + "; choose the class its roads admit with --vclass (e.g. vip on a race track)"
            )
        corners = round_corners(edg, corner_radius) if kind == "osm" else 0
        note = (
            f"{name}: imported from {source.name} by sumo-rl-drive networks import "
            f"(vclass {vclass}, traffic lights {tls}); builds {name}.net.xml from the plain XML"
        )
        cfg = write_netccfg(tmp / f"{name}.netccfg", name, plain, note)
        build_s = netconvert(["-c", cfg.name], tmp, cfg)
        net = tmp / f"{name}.net.xml"
        edges, lanes, lights = count_net(net)
        if lanes == 0:
            raise MapImportError(f"{source}: the built network has no lanes")
        render_overview(
            net, tmp / f"{name}.png", title=f"{name} (from {source.name})", vclass=vclass
        )
        _move_into_place(tmp, folder, overwrite)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return ImportResult(
        folder=folder,
        net=folder / net.name,
        netccfg=folder / cfg.name,
        plain_xml=tuple(folder / p.name for p in plain),
        overview=folder / f"{name}.png",
        source=source,
        kind=kind,
        vclass=vclass,
        tls=tls,
        bbox=bbox,
        edges=edges,
        lanes=lanes,
        traffic_lights=lights,
        corners_rounded=corners,
        import_s=import_s,
        build_s=build_s,
    )


def _move_into_place(tmp: Path, folder: Path, overwrite: bool) -> None:
    """Rename the finished ``tmp`` to ``folder`` (an existing one only with ``overwrite``)."""
    if not folder.exists():
        tmp.rename(folder)
        return
    if not overwrite:  # appeared while importing
        raise MapImportError(f"{folder} exists; choose another name or overwrite it (--overwrite)")
    old = folder.with_name(f".{folder.name}.{os.getpid()}.replaced")
    folder.rename(old)
    tmp.rename(folder)
    shutil.rmtree(old, ignore_errors=True)


__all__ = [
    "SOURCE_SUFFIXES",
    "TLS_MODES",
    "ImportResult",
    "MapImportError",
    "MapSourceNotFoundError",
    "TlsMode",
    "import_network",
]
