"""Bad network files, each built here: the error names the file and the problem (SUMO's own
reason where SUMO refuses it), never a bare EOFError, TypeError or "Process Error"."""

from __future__ import annotations

import gzip
import re
import subprocess
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import sumo_rl_drive  # noqa: F401  (registers the envs)
from sumo_rl_drive.cli import main
from sumo_rl_drive.road.sumo_map import SumoRoadMap
from sumo_rl_drive.sim import NetworkFileError, SumoSession, SumoSessionError
from sumo_rl_drive.sim.netfile import check_network_file
from sumo_rl_drive.sim.sumo_home import sumo_binary


@pytest.fixture(scope="module")
def grid(tmp_path_factory: pytest.TempPathFactory) -> str:
    out = tmp_path_factory.mktemp("grid") / "grid.net.xml"
    subprocess.run(
        [
            str(sumo_binary("netgenerate")), "--grid", "--grid.number", "3",
            "--grid.length", "200", "--no-turnarounds", "--offset.disable-normalization",
            "-o", str(out),
        ],
        check=True, capture_output=True,
    )  # fmt: skip
    return out.read_text()


def _edge(net: str) -> re.Match[str]:
    found = re.search(r'(<edge id="(?!:)([^"]+)" from="([^"]+)".*?</edge>)', net, re.S)
    assert found is not None
    return found


def _broken(tmp: Path, grid: str, case: str) -> Path:
    if case == "truncated gzip":
        data = gzip.compress(grid.encode())
        path = tmp / "cut.net.xml.gz"
        path.write_bytes(data[: len(data) // 2])
    elif case == "no edges":
        path = tmp / "empty.net.xml"
        path.write_text(
            '<?xml version="1.0"?>\n<net version="1.20">\n<location netOffset="0.00,0.00" '
            'convBoundary="0,0,1,1" origBoundary="0,0,1,1" projParameter="!"/>\n</net>\n'
        )
    elif case == "unknown junction":
        path = tmp / "orphan.net.xml"
        path.write_text(grid.replace(f'from="{_edge(grid).group(3)}"', 'from="nowhere"', 1))
    elif case == "not XML":
        path = tmp / "noise.net.xml"
        path.write_bytes(bytes(range(256)) * 8)
    else:
        raise AssertionError(case)
    return path


@pytest.mark.parametrize(
    ("case", "problem"),
    [
        ("truncated gzip", "the file ends early (truncated?)"),  # formerly EOFError
        ("no edges", "the network has no lanes"),  # formerly "need at least one array ..."
        ("unknown junction", "SUMO says: Unknown from-node 'nowhere' for edge"),  # TypeError
        ("not XML", "is not a SUMO network: not XML"),
    ],
)
def test_broken_networks_are_refused_with_file_and_problem(
    tmp_path: Path, grid: str, case: str, problem: str
) -> None:
    path = _broken(tmp_path, grid, case)
    with pytest.raises(NetworkFileError) as info:
        SumoRoadMap.from_network(path)
    assert str(path) in str(info.value) and problem in str(info.value), str(info.value)
    with pytest.raises(NetworkFileError, match=re.escape(problem)):
        gym.make("sumo_rl_drive/LaneKeeping-v0", network=str(path))
    assert main(["networks", "render", str(path), "--output", str(tmp_path)]) == 2


def test_a_network_sumo_refuses_gives_sumos_reason(tmp_path: Path, grid: str) -> None:
    # sumolib reads a net with an edge twice; SUMO refuses it (formerly "Process Error")
    edge = _edge(grid)
    path = tmp_path / "twice.net.xml"
    path.write_text(grid.replace(edge.group(1), edge.group(1) + "\n" + edge.group(1), 1))
    reason = f"Another edge with the id '{edge.group(2)}' exists"
    with pytest.raises(SumoSessionError, match=f"could not load {re.escape(str(path))}: {reason}"):
        SumoSession(path).start()
    env = gym.make("sumo_rl_drive/LaneKeeping-v0", network=str(path)).unwrapped
    with pytest.raises(SumoSessionError, match=reason):
        env.reset(seed=0)
    env.close()


def test_any_valid_network_passes_the_header_check(tmp_path: Path, grid: str) -> None:
    # formerly refused as "not a SUMO network": the check read only the first 8 KB
    path = tmp_path / "commented.net.xml"
    path.write_text(grid.replace("<net ", "<!-- " + "a long comment " * 2000 + "-->\n<net ", 1))
    check_network_file(path)
    env = gym.make("sumo_rl_drive/LaneKeeping-v0", network=str(path))
    env.reset(seed=0)
    env.step(np.zeros(1, dtype=np.float32))
    env.close()
