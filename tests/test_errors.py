"""One root for the project's exceptions; the CLI prints ours as one line, a bug as a traceback."""

from __future__ import annotations

import importlib
import inspect
import pickle
import pkgutil

import gymnasium as gym
import pytest

import sumo_rl_drive
from sumo_rl_drive import cli
from sumo_rl_drive.envs.errors import InvalidActionError, ResetNeededError
from sumo_rl_drive.errors import ConfigError, SumoRlDriveError, one_line
from sumo_rl_drive.sim.errors import SumoCommandError, UnknownIdError, WorkerError

# the builtin base each class had before the root existed (``except`` clauses rely on them)
BUILTIN_BASES = {
    "ScenarioError": ValueError,
    "SpawnError": ValueError,
    "InvalidActionError": ValueError,
    "NetworkFileError": ValueError,
    "SumoSessionError": RuntimeError,
    "UnknownIdError": KeyError,
    "RouteNotFoundError": ValueError,
    "WorkerError": RuntimeError,
    "SumoNotFoundError": RuntimeError,
    "HyperparameterError": ValueError,
    "HyperparameterFileNotFoundError": FileNotFoundError,
    "StudyError": ValueError,
    "StudyFileNotFoundError": FileNotFoundError,
    "ReportError": ValueError,
    "RunFolderError": ValueError,
    "RunError": RuntimeError,
    "PlotsExtraMissingError": RuntimeError,
    "MapBuildError": RuntimeError,
}


def _project_exceptions() -> dict[str, type[BaseException]]:
    found: dict[str, type[BaseException]] = {}
    for info in pkgutil.walk_packages(sumo_rl_drive.__path__, "sumo_rl_drive."):
        if info.name.endswith(("worker_main", "ray_runner")):
            continue  # a process entry point; needs ray
        module = importlib.import_module(info.name)
        for name, obj in vars(module).items():
            if (
                inspect.isclass(obj)
                and issubclass(obj, BaseException)
                and obj.__module__.startswith("sumo_rl_drive")
            ):
                found[name] = obj
    return found


def test_every_project_exception_derives_from_the_root() -> None:
    found = _project_exceptions()
    assert set(BUILTIN_BASES) <= set(found), set(BUILTIN_BASES) - set(found)
    for name, cls in found.items():
        assert issubclass(cls, SumoRlDriveError), name
    for name, base in BUILTIN_BASES.items():
        assert issubclass(found[name], base), name


def test_gymnasium_types() -> None:
    assert issubclass(InvalidActionError, gym.error.InvalidAction)
    assert issubclass(ResetNeededError, gym.error.ResetNeeded)
    # the worker's death and SUMO refusing a command are told apart
    assert not issubclass(SumoCommandError, WorkerError)
    assert not issubclass(WorkerError, SumoCommandError)


@pytest.mark.parametrize(
    "exc",
    [
        SumoCommandError("vehicle.moveToXY('ego')", "Vehicle 'ego' is not known"),
        UnknownIdError("lane", "bridge_l", ["bridge_1", "bridge_0"]),
        InvalidActionError("action 'x' is not numeric"),
        ConfigError("--workers must be at least 1"),
    ],
)
def test_errors_cross_a_process_boundary(exc: SumoRlDriveError) -> None:
    back = pickle.loads(pickle.dumps(exc))
    assert isinstance(back, type(exc))
    assert str(back) == str(exc)


def test_command_error_names_the_command_and_sumos_message() -> None:
    exc = SumoCommandError("vehicle.moveToXY('ego', ...)", "Vehicle 'ego' is not known")
    assert str(exc) == "SUMO refused vehicle.moveToXY('ego', ...): Vehicle 'ego' is not known"
    assert exc.command.startswith("vehicle.moveToXY") and "not known" in exc.sumo_message


def test_one_line() -> None:
    exc = ValueError("bad.yaml: invalid scenario:\n  a.b: too big\n  c: unknown key\n")
    assert one_line(exc) == "bad.yaml: invalid scenario: a.b: too big; c: unknown key"


def test_the_cli_prints_our_errors_as_one_line_and_bugs_as_tracebacks(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    def ours(args: object) -> int:
        raise ConfigError("first line:\n  second line")

    def bug(args: object) -> int:
        return [][1]  # type: ignore[no-any-return]

    parser = cli.build_parser()
    for func, expected in ((ours, 2), (bug, None)):
        monkeypatch.setattr(
            cli, "build_parser", lambda f=func: _with_func(parser, f)
        )  # the real parser, the command replaced
        if expected is None:
            with pytest.raises(IndexError):
                cli.main(["demo"])
        else:
            assert cli.main(["demo"]) == expected
            out = capsys.readouterr().out
            assert out.strip() == "error: first line: second line"


def _with_func(parser: object, func: object) -> object:
    class _Parser:
        def parse_args(self, argv: object) -> object:
            args = parser.parse_args(argv)  # type: ignore[attr-defined]
            args.func = func
            return args

    return _Parser()
