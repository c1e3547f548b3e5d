"""``sumo-rl-drive bench``'s subcommands, the old flags as their aliases, and the errors.

Parsing only (nothing measured), except where a test says otherwise; the runs of the
subcommands are in the benchmarks' own test modules (test_vec, test_soak, test_sim, ...).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import pytest

from sumo_rl_drive.cli import build_parser, main
from sumo_rl_drive.cli.bench import ALIASES, BENCHMARKS, DEFAULT, Call, dests, resolve
from sumo_rl_drive.envs import ENVS
from sumo_rl_drive.multiagent import MULTIAGENT_ENVS

NAMES = ["sim", "envs", "vec", "isolation", "soak", "multiagent", "render", "training", "profiles"]


def _call(argv: Sequence[str]) -> Call:
    return resolve(build_parser().parse_args(list(argv)))


def _run(argv: Sequence[str]) -> int:
    try:
        return main(list(argv))
    except SystemExit as exc:  # argparse's errors and --help end the process
        return int(exc.code or 0)


def test_help_lists_every_subcommand(capsys: pytest.CaptureFixture[str]) -> None:
    assert list(BENCHMARKS) == NAMES
    assert _run(["bench", "--help"]) == 0
    out = capsys.readouterr().out
    for name in NAMES:
        assert f"    {name} " in out, name
    for flag in ("--vec", "--soak", "--isolation", "--multiagent", "--no-peers", "--json"):
        assert flag in out
    assert _run(["bench", "soak", "--help"]) == 0
    assert "--isolation {auto,process,inprocess}" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("old", "new"),
    [
        (["--soak", "--soak-task", "CruiseControl-v0", "--soak-steps", "600",
          "--soak-isolation", "process"],
         ["soak", "--task", "CruiseControl-v0", "--steps", "600", "--isolation", "process"]),
        (["--soak"], ["soak"]),
        (["--vec", "--vec-tasks", "CruiseControl-v0", "--steps", "40", "--rounds", "1"],
         ["vec", "--tasks", "CruiseControl-v0", "--steps", "40", "--rounds", "1"]),
        (["--vec"], ["vec"]),
        (["--isolation", "--isolation-train-steps", "500", "--tasks", "LaneKeeping-v0"],
         ["isolation", "--train-steps", "500", "--tasks", "LaneKeeping-v0"]),
        (["--isolation"], ["isolation"]),
        (["--multiagent", "--multiagent-policy", "baseline", "--multiagent-tasks",
          "MultiAgentAdaptiveNavigation-v0", "--agents", "1", "2", "--rounds", "1"],
         ["multiagent", "--policy", "baseline", "--tasks", "MultiAgentAdaptiveNavigation-v0",
          "--agents", "1", "2", "--rounds", "1"]),
        (["--multiagent"], ["multiagent"]),
    ],
)  # fmt: skip
def test_an_old_flag_is_its_subcommand(old: list[str], new: list[str], tmp_path: Path) -> None:
    out = str(tmp_path / "x.json")
    alias, sub = _call(["bench", *old, "--json", out]), _call(["bench", *new, "--json", out])
    assert alias == sub
    assert sub.run is BENCHMARKS[sub.benchmark].run and sub.json == out


def test_the_aliases_cover_their_subcommands_options() -> None:
    for name, mapping in ALIASES.items():
        assert sorted(mapping.values()) == sorted(dests(BENCHMARKS[name].options)), name


def test_defaults() -> None:
    bare = _call(["bench"])
    assert bare.benchmark == "default" and bare.run is DEFAULT.run and bare.json is None
    assert bare.settings["tasks"] == list(ENVS) and bare.settings["rounds"] == 3
    assert bare.settings["render"] and bare.settings["peers"]
    assert not bare.settings["reset_options"]
    assert _call(["bench", "vec"]).settings["tasks"] == ["LaneKeeping-v0", "LaneKeepingPixels-v0"]
    assert _call(["bench", "multiagent"]).settings["tasks"] == list(MULTIAGENT_ENVS)
    assert _call(["bench", "soak"]).settings["steps"] == 1_000_000
    training = _call(["bench", "training", "--threads", "2"]).settings
    assert training["env"] == "CartPole-v1" and training["threads"] == 2
    assert "sac" in training["algos"] and "iqn" in training["algos"]
    assert _call(["bench", "render"]).settings == {"maps": ["highway_eight"], "vehicles": 10}
    # bench alone keeps every old option
    full = _call(["bench", "--maps", "rural_junctions", "--tasks", "LaneKeeping-v0",
                  "--resets", "2", "--steps", "50", "--rounds", "2", "--density", "1.5",
                  "--reset-options", "--no-render", "--no-peers"]).settings  # fmt: skip
    assert full == {"maps": ["rural_junctions"], "tasks": ["LaneKeeping-v0"], "resets": 2,
                    "steps": 50, "rounds": 2, "density": 1.5, "reset_options": True,
                    "peers": False, "render": False}  # fmt: skip


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["bench", "vek"], "invalid choice: 'vek' (choose from 'sim', 'envs'"),
        (["bench", "vec", "--steps", "x"], "bench vec: argument --steps: invalid int value"),
        (["bench", "vec", "--tasks", "Nope-v0"], "unknown task(s) Nope-v0; known tasks:"),
        (["bench", "--vec", "--vec-tasks", "Nope-v0"], "unknown task(s) Nope-v0; known tasks:"),
        (["bench", "soak", "--task", "Nope-v0"], "unknown task(s) Nope-v0; known tasks:"),
        (["bench", "isolation", "--tasks", "Nope-v0"], "unknown task(s) Nope-v0"),
        (["bench", "envs", "--tasks", "Nope-v0"], "unknown task(s) Nope-v0"),
        (["bench", "multiagent", "--tasks", "Nope-v0"], "unknown multi-agent task(s) Nope-v0"),
        (["bench", "multiagent", "--agents", "17"], "numbers of cars from 1 to 16"),
        (["bench", "vec", "--rounds", "0"], "rounds must be >= 1, got 0"),
        (["bench", "sim", "--density", "-1"], "bench sim --density: density: Input should be"),
        (["bench", "training", "--algos", "PPO"], "unknown algorithm(s) PPO; known: dqn"),
        (["bench", "training", "--env", "Nope-v9"], "bench training --env:"),
        (["bench", "--vec", "soak"], "bench soak: --vec names a benchmark too"),
        (["bench", "vec", "--json", "OUT/no/such/x.json"], "bench --json: no folder"),
    ],
)
def test_errors_are_one_line(
    argv: list[str], message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert _run([a.replace("OUT", str(tmp_path)) for a in argv]) == 2
    captured = capsys.readouterr()
    lines = captured.out.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and message in lines[0], lines
    assert captured.err == ""
