"""``networks import``: OpenStreetMap and OpenDRIVE files turned into map folders by the real
netconvert (the race track that ships with SUMO, and small files the tests write)."""

from __future__ import annotations

import gzip
import math
import os
from pathlib import Path
from typing import Any
from xml.etree import ElementTree

import pytest
import sumo
import sumolib

from sumo_rl_drive.cli import main
from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.maps import build_map, normalized_net_xml
from sumo_rl_drive.maps.importer import (
    ImportResult,
    MapImportError,
    MapSourceNotFoundError,
    import_network,
    import_options,
    source_kind,
)

SPREEWALDRING = (
    Path(os.path.dirname(sumo.__file__)) / "tools" / "game" / "racing" / "spreewaldring.osm"
)


# --------------------------------------------------------------------------- files the tests write
def write_osm(path: Path) -> Path:
    """A cross of two residential streets with a signal at the crossing (node 2), and to its east
    a T junction (node 3) and a street that goes on east to a second T (node 6) at 13.008°."""
    nodes = {
        1: (52.0, 13.000),
        2: (52.0, 13.002),
        3: (52.0, 13.004),
        4: (51.998, 13.002),
        5: (52.002, 13.002),
        6: (52.0, 13.008),
        7: (52.002, 13.004),
        8: (52.0, 13.012),
        9: (52.002, 13.008),
    }
    ways = {10: (1, 2, 3), 11: (4, 2, 5), 12: (3, 7), 13: (3, 6), 14: (6, 8), 15: (6, 9)}
    out = ['<?xml version="1.0" encoding="UTF-8"?>', '<osm version="0.6" generator="test">']
    for i, (lat, lon) in nodes.items():
        tag = '<tag k="highway" v="traffic_signals"/>' if i == 2 else ""
        out.append(f'<node id="{i}" lat="{lat}" lon="{lon}" version="1">{tag}</node>')
    for wid, refs in ways.items():
        nds = "".join(f'<nd ref="{n}"/>' for n in refs)
        out.append(f'<way id="{wid}" version="1">{nds}<tag k="highway" v="residential"/></way>')
    path.write_text("\n".join([*out, "</osm>"]))
    return path


def _lanes(left: int, right: int, links: bool = False) -> str:
    def lane(i: int) -> str:
        link = f'<link><predecessor id="{i}"/><successor id="{i}"/></link>' if links else ""
        width = '<width sOffset="0" a="3.5" b="0" c="0" d="0"/>'
        return f'<lane id="{i}" type="driving" level="false">{link}{width}</lane>'

    sides = ""
    if left:
        sides += "<left>" + "".join(lane(i) for i in range(left, 0, -1)) + "</left>"
    sides += '<center><lane id="0" type="none" level="false"/></center>'
    if right:
        sides += "<right>" + "".join(lane(-i) for i in range(1, right + 1)) + "</right>"
    return f'<lanes><laneSection s="0">{sides}</laneSection></lanes>'


def _road(rid: int, x: float, y: float, hdg: float, length: float, lanes: str, **kw: str) -> str:
    shape = kw.get("shape", "<line/>")
    link = kw.get("link", "")
    return (
        f'<road name="r{rid}" length="{length}" id="{rid}" junction="{kw.get("junction", "-1")}">'
        f'<link>{link}</link><planView><geometry s="0" x="{x}" y="{y}" hdg="{hdg}" '
        f'length="{length}">{shape}</geometry></planView>{lanes}</road>'
    )


def write_xodr(path: Path) -> Path:
    """A straight road of 200 m (road 1, 2 driving lanes of 3.5 m per direction) into a T
    junction (100): straight on to road 2 (200 m), left onto road 4 (200 m north)."""
    arc = math.pi / 2 * 15  # a left turn of radius 15 m
    to_j = '<successor elementType="junction" elementId="100"/>'
    from_j = '<predecessor elementType="junction" elementId="100"/>'
    roads = [
        _road(1, 0, 0, 0, 200, _lanes(2, 2), link=to_j),
        _road(2, 230, 0, 0, 200, _lanes(2, 2), link=from_j),
        _road(4, 215, 15, math.pi / 2, 200, _lanes(2, 2), link=from_j),
        _road(
            3, 200, 0, 0, 30, _lanes(2, 2, links=True), junction="100",
            link='<predecessor elementType="road" elementId="1" contactPoint="end"/>'
            '<successor elementType="road" elementId="2" contactPoint="start"/>',
        ),
        _road(
            5, 200, 0, 0, arc, _lanes(0, 1, links=True), junction="100",
            shape='<arc curvature="0.0666666667"/>',
            link='<predecessor elementType="road" elementId="1" contactPoint="end"/>'
            '<successor elementType="road" elementId="4" contactPoint="start"/>',
        ),
    ]  # fmt: skip
    junction = (
        '<junction name="j" id="100">'
        '<connection id="0" incomingRoad="1" connectingRoad="3" contactPoint="start">'
        '<laneLink from="-1" to="-1"/><laneLink from="-2" to="-2"/></connection>'
        '<connection id="1" incomingRoad="2" connectingRoad="3" contactPoint="end">'
        '<laneLink from="1" to="1"/><laneLink from="2" to="2"/></connection>'
        '<connection id="2" incomingRoad="1" connectingRoad="5" contactPoint="start">'
        '<laneLink from="-1" to="-1"/></connection></junction>'
    )
    path.write_text(
        '<?xml version="1.0" standalone="yes"?><OpenDRIVE>'
        '<header revMajor="1" revMinor="4" name="t" version="1"/>'
        + "".join(roads)
        + junction
        + "</OpenDRIVE>"
    )
    return path


def _read(result: ImportResult) -> sumolib.net.Net:
    return sumolib.net.readNet(str(result.net), withInternal=True)


# --------------------------------------------------------------------------- the race track
@pytest.fixture(scope="module")
def track(tmp_path_factory: pytest.TempPathFactory) -> ImportResult:
    out = tmp_path_factory.mktemp("maps")
    return import_network(SPREEWALDRING, "spreewaldring", out, vclass="vip")


def test_race_track_folder(track: ImportResult) -> None:
    name = "spreewaldring"
    assert track.folder.name == name
    kinds = {p.name.removeprefix(f"{name}.") for p in track.plain_xml}
    assert kinds == {"nod.xml", "edg.xml", "con.xml", "tll.xml", "typ.xml"}
    files = {p.name for p in track.folder.iterdir()}
    assert files == {p.name for p in track.plain_xml} | {
        f"{name}.netccfg",
        f"{name}.net.xml",
        f"{name}.png",
    }
    assert track.kind == "osm" and track.vclass == "vip" and track.edges > 5 and track.lanes > 5
    assert track.import_s > 0 and track.build_s > 0 and track.netconvert_s < 30
    net = _read(track)
    lanes = [lane for e in net.getEdges() for lane in e.getLanes()]
    assert lanes and all(lane.allows("vip") for lane in lanes)
    assert not any(lane.allows("passenger") for lane in lanes)
    # UTM shifted to the origin, the shift kept: the track lies within 1 km of (0, 0)
    xmin, ymin, xmax, ymax = net.getBoundary()
    assert min(xmin, ymin) >= -1 and max(xmax, ymax) < 1000
    assert net.getLocationOffset()[1] < -5e6
    import cv2

    img = cv2.imread(str(track.overview))
    assert img is not None and min(img.shape[:2]) > 300


def test_race_track_rebuilds_from_its_netccfg(track: ImportResult, tmp_path: Path) -> None:
    cfg = ElementTree.parse(track.netccfg).getroot()
    inputs = {e.tag: e.get("value") for e in cfg.find("input") or []}
    assert inputs["node-files"] == "spreewaldring.nod.xml"  # relative to the folder
    assert set(inputs) == {"node-files", "edge-files", "connection-files"} | {
        "tllogic-files",
        "type-files",
    }
    rebuilt = build_map(track.folder, output_dir=tmp_path)  # a folder, as networks build takes
    assert normalized_net_xml(rebuilt) == normalized_net_xml(track.net)
    assert build_map(str(track.folder), output_dir=tmp_path / "s").name == "spreewaldring.net.xml"


def test_race_track_has_no_passenger_road(tmp_path: Path) -> None:
    with pytest.raises(MapImportError) as info:
        import_network(SPREEWALDRING, "spreewaldring", tmp_path)
    text = str(info.value)
    assert "no road the vehicle class passenger may use" in text
    assert "--vclass" in text and "spreewaldring.osm" in text
    assert list(tmp_path.iterdir()) == []


# --------------------------------------------------------------------------- written files
def test_opendrive_straight_and_junction(tmp_path: Path) -> None:
    result = import_network(write_xodr(tmp_path / "t.xodr"), "od", tmp_path / "maps")
    assert result.kind == "opendrive" and result.edges == 6 and result.lanes == 12
    net = _read(result)
    road = net.getEdge("-1")  # road 1 in its reference direction
    assert road.getLaneNumber() == 2 and road.getLength() == pytest.approx(200.0, abs=1.0)
    assert [lane.getWidth() for lane in road.getLanes()] == [3.5, 3.5]
    # OpenDRIVE keeps its coordinates: the outer lane's centre 1.5 widths right of y = 0
    assert road.getLanes()[0].getShape()[0] == pytest.approx((0.0, -5.25))
    junction = net.getNode("100")
    incoming = [e.getID() for e in junction.getIncoming() if e.getFunction() != "internal"]
    assert junction.getType() == "priority" and sorted(incoming) == ["-1", "2", "4"]
    assert {e.getID() for e in road.getOutgoing()} == {"-2", "-4"}  # straight on, left turn
    assert build_map(result.folder, output_dir=tmp_path)  # rebuilds from the plain XML


@pytest.fixture
def osm(tmp_path: Path) -> Path:
    return write_osm(tmp_path / "town.osm")


def test_osm_traffic_lights(osm: Path, tmp_path: Path) -> None:
    keep = import_network(osm, "keep", tmp_path)
    none = import_network(osm, "none", tmp_path, tls="none")
    assert keep.traffic_lights == 1 and none.traffic_lights == 0
    assert _read(keep).getNode("2").getType() == "traffic_light"
    assert _read(none).getNode("2").getType() != "traffic_light"
    assert "<tlLogic " in (tmp_path / "keep" / "keep.tll.xml").read_text()
    assert keep.edges == none.edges
    rebuilt = build_map(keep.folder, output_dir=tmp_path / "rebuilt")  # the light is in .tll.xml
    assert normalized_net_xml(rebuilt) == normalized_net_xml(keep.net)
    guess = import_network(osm, "guess", tmp_path, tls="guess")
    assert guess.traffic_lights >= 1 and guess.tls == "guess"
    assert "--tls.guess true" in " ".join(import_options("osm", "passenger", "guess", None))


def test_source_kinds() -> None:
    kinds = {n: source_kind(Path(n)) for n in ("a.osm", "a.osm.xml", "a.OSM.gz", "b.xodr")}
    assert kinds == {"a.osm": "osm", "a.osm.xml": "osm", "a.OSM.gz": "osm", "b.xodr": "opendrive"}
    with pytest.raises(MapImportError, match="a.xml: unknown file type"):
        source_kind(Path("a.xml"))


def test_osm_bbox_and_gzip(osm: Path, tmp_path: Path) -> None:
    whole = import_network(osm, "whole", tmp_path)
    part = import_network(osm, "part", tmp_path, bbox=(12.999, 51.997, 13.006, 52.003))
    assert 0 < part.edges < whole.edges
    assert not any(e.getID().startswith(("14", "-14", "15", "-15")) for e in _read(part).getEdges())
    packed = tmp_path / "town.osm.gz"
    packed.write_bytes(gzip.compress(osm.read_bytes()))
    assert import_network(packed, "packed", tmp_path).edges == whole.edges


def test_overwrite_replaces_the_folder(osm: Path, tmp_path: Path) -> None:
    (tmp_path / "town").mkdir()
    (tmp_path / "town" / "old.txt").write_text("old")
    result = import_network(osm, "town", tmp_path, overwrite=True)
    assert not (result.folder / "old.txt").exists() and result.net.is_file()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["town", "town.osm"]


# --------------------------------------------------------------------------- errors
@pytest.mark.parametrize(
    ("case", "message"),
    [
        ("missing", "no_such.osm: no such file"),
        ("suffix", "town.txt: unknown file type (an importable network ends in .osm"),
        ("name", "bad map name 'my town': use only letters, digits"),
        ("dash", "bad map name '-town': use only letters, digits"),
        ("vclass", "unknown vehicle class 'car'; SUMO's classes: private, emergency"),
        ("exists", "exists; choose another name or overwrite it"),
        ("garbage", "netconvert refused"),
        ("bbox", "a bounding box applies only to OpenStreetMap files"),
        ("bad_bbox", "bad bounding box"),
    ],
)
def test_errors(case: str, message: str, osm: Path, tmp_path: Path) -> None:
    out = tmp_path / "maps"
    out.mkdir()
    source, kwargs = osm, dict[str, Any]()
    name = "town"
    if case == "missing":
        source = tmp_path / "no_such.osm"
    elif case == "suffix":
        source = tmp_path / "town.txt"
        source.write_text(osm.read_text())
    elif case == "name":
        name = "my town"
    elif case == "dash":
        name = "-town"
    elif case == "vclass":
        kwargs = {"vclass": "car"}
    elif case == "exists":
        (out / "town").mkdir()
    elif case == "garbage":
        source = tmp_path / "garbage.osm"
        source.write_text("this is not XML")
    elif case == "bbox":
        source = write_xodr(tmp_path / "t.xodr")
        kwargs = {"bbox": (13.0, 52.0, 13.01, 52.01)}
    elif case == "bad_bbox":
        kwargs = {"bbox": (13.01, 52.0, 13.0, 52.01)}
    with pytest.raises(MapImportError) as info:
        import_network(source, name, out, **kwargs)
    assert isinstance(info.value, SumoRlDriveError) and isinstance(info.value, ValueError)
    assert message in str(info.value)
    if case == "missing":
        assert isinstance(info.value, MapSourceNotFoundError)
        assert isinstance(info.value, FileNotFoundError)
    if case == "garbage":  # netconvert's own error and the file
        assert "garbage.osm" in str(info.value) and "Error:" in str(info.value)
    if case == "vclass":
        assert "passenger" in str(info.value) and "vip" in str(info.value)
    left = [p.name for p in out.iterdir()]
    assert left == (["town"] if case == "exists" else [])


# --------------------------------------------------------------------------- the command
def test_cli_import(osm: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "maps"
    argv = ["networks", "import", str(osm), "--name", "town", "--out", str(out)]
    assert main([*argv, "--tls", "none", "--bbox=12.999,51.997,13.006,52.003"]) == 0
    text = capsys.readouterr().out
    assert "town.net.xml" in text and "netconvert took" in text and "traffic lights: 0," in text
    assert (out / "town" / "town.net.xml").is_file() and (out / "town" / "town.png").is_file()
    assert main(argv) == 2  # the folder exists now
    assert "exists; choose another name" in capsys.readouterr().out
    assert main([*argv, "--overwrite"]) == 0
    assert "traffic lights: 1," in capsys.readouterr().out
    assert main([*argv, "--overwrite", "--bbox", "1,2,3"]) == 2
    assert "--bbox '1,2,3': give four numbers" in capsys.readouterr().out


def test_cli_bad_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    source = tmp_path / "town.osm"
    source.write_text("<osm><node id='1'/></osm>")
    argv = ["networks", "import", str(source), "--name", "town", "--out", str(tmp_path / "m")]
    assert main(argv) == 2
    text = capsys.readouterr().out
    assert text.startswith("error: netconvert refused") and "town.osm" in text
    assert not (tmp_path / "m" / "town").exists()
