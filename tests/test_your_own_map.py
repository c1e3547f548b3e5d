"""docs/your-own-map.md, followed as written: an OpenStreetMap or OpenDRIVE file imported,
checked, given a scenario, previewed and trained on; every task a map's report says it serves
runs on it, and every other one is refused with exactly the report's reason.

Maps: SUMO's own race track (``spreewaldring.osm``, lanes for ``vip`` only) and ``fkk_in``
junction (a network, not imported), and small maps written here: a town of 3 x 3 blocks with
traffic lights, a grid of one-way streets, a motorway junction with ramps (OpenStreetMap) and a
T junction of OpenDRIVE roads.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest
import sumo

from sumo_rl_drive.cli import main
from sumo_rl_drive.envs.scenario import load_scenario
from tests.helpers.networks import town_with_lights, write_osm
from tests.helpers.serving import agrees
from tests.maps.test_importer import write_xodr

GAME = Path(os.path.dirname(sumo.__file__)) / "tools" / "game"
STREET = {"highway": "residential"}


def one_way_grid(path: Path) -> Path:
    """4 x 4 crossings 120 m apart; rows one-way east and west by turns, columns north and
    south by turns (every crossing reachable from every other)."""
    nodes = {10 * i + j: (120.0 * i, 120.0 * j) for i in range(4) for j in range(4)}
    one_way = {**STREET, "oneway": "yes"}
    ways = []
    for k in range(4):
        row = [10 * i + k for i in range(4)]
        col = [10 * k + j for j in range(4)]
        ways.append((row if k % 2 == 0 else row[::-1], one_way))
        ways.append((col if k % 2 == 1 else col[::-1], one_way))
    return write_osm(path, nodes, ways)


def motorway_junction(path: Path) -> Path:
    """A 2 km motorway (one carriageway per direction) with an exit ramp to a country road and
    an entry ramp from it back onto the motorway."""
    nodes = {
        1: (0.0, 0.0), 2: (800.0, 0.0), 3: (1200.0, 0.0), 4: (2000.0, 0.0),
        11: (2000.0, 30.0), 12: (1200.0, 30.0), 13: (800.0, 30.0), 14: (0.0, 30.0),
        21: (900.0, -80.0), 22: (1000.0, -120.0), 23: (1100.0, -80.0), 24: (1000.0, -400.0),
    }  # fmt: skip
    motorway = {"highway": "motorway", "oneway": "yes", "lanes": "2"}
    ramp = {"highway": "motorway_link", "oneway": "yes"}
    ways = [
        ([1, 2, 3, 4], motorway),
        ([11, 12, 13, 14], motorway),
        ([2, 21, 22], ramp),
        ([22, 23, 3], ramp),
        ([22, 24], {"highway": "secondary"}),
    ]
    return write_osm(path, nodes, ways)


def _import(source: Path, name: str, out: Path, *options: str) -> Path:
    assert main(["networks", "import", str(source), "--name", name, "--out", str(out),
                 *options]) == 0  # fmt: skip
    folder = out / name
    assert (folder / "report.md").read_text().startswith(f"# {name}.net.xml")
    return folder / f"{name}.net.xml"


def _scenario(task: str, net: Path, vclass: str, out: Path) -> Path:
    path = out / f"{task}.yaml"
    assert main(["scenario", "new", task, "--network", str(net), "--vclass", vclass,
                 "--out", str(path)]) == 0  # fmt: skip
    assert main(["scenario", "check", str(path)]) == 0
    assert main(["scenario", "preview", str(path), "--out", str(out / f"{task}.png")]) == 0
    assert load_scenario(path).network == str(net)
    return path


@pytest.mark.slow
def test_the_three_commands_train_a_navigation_policy_on_an_imported_town(
    tmp_path: Path,
) -> None:
    """The tutorial's commands on the town with lights: import, scenario, train (a few
    hundred steps here); the run folder is an ordinary one on the town's map."""
    net = _import(town_with_lights(tmp_path / "town.osm"), "town", tmp_path / "networks")
    scenario = _scenario("AdaptiveNavigation-v0", net, "passenger", tmp_path)
    runs = tmp_path / "runs"
    assert main(["train", "--task", "AdaptiveNavigation-v0", "--scenario", str(scenario),
                 "--algo", "dqn", "--steps", "300", "--eval-every", "300", "--eval-episodes", "1",
                 "--set", "learning_starts=100", "--set", "buffer_size=1000", "--threads", "1",
                 "--out", str(runs), "--no-progress"]) == 0  # fmt: skip
    folder = runs / "AdaptiveNavigation-v0" / "dqn" / "seed0"
    assert (folder / "model.zip").is_file() and (folder / "result.json").is_file()
    assert str(scenario.resolve()) in (folder / "config.yaml").read_text()


SLOW_MAPS = ("spreewaldring", "town_with_lights", "one_way_grid", "motorway_junction",
             "opendrive_t", "fkk_in")  # fmt: skip


@pytest.mark.slow
@pytest.mark.parametrize("name", SLOW_MAPS)
def test_every_map_serves_what_its_report_says(name: str, tmp_path: Path) -> None:
    """Each map imported (fkk_in: a network already), checked, given a navigation scenario
    where it serves navigation, previewed, and driven 1,000 steps by every task it serves."""
    vclass = "vip" if name == "spreewaldring" else "passenger"
    out = tmp_path / "networks"
    if name == "spreewaldring":
        net = _import(GAME / "racing" / "spreewaldring.osm", name, out, "--vclass", "vip")
    elif name == "fkk_in":
        net = GAME / "fkk_in" / "ingolstadt.net.xml.gz"
        assert main(["networks", "check", str(net)]) == 0
    elif name == "opendrive_t":
        net = _import(write_xodr(tmp_path / "t.xodr"), name, out)
    else:
        writer = {"town_with_lights": town_with_lights, "one_way_grid": one_way_grid,
                  "motorway_junction": motorway_junction}[name]  # fmt: skip
        net = _import(writer(tmp_path / f"{name}.osm"), name, out)
    served = agrees(net, vclass, 1000)
    assert served["LaneKeeping-v0"], name
    if served["AdaptiveNavigation-v0"]:
        _scenario("AdaptiveNavigation-v0", net, vclass, tmp_path)
