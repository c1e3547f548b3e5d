"""fast_init: the per-step snapshots are built as their dataclass __init__ builds them."""

from __future__ import annotations

import dataclasses
import pickle
from typing import Any

import pytest

from sumo_rl_drive.common.frozen import fast_init
from sumo_rl_drive.envs.navigator import NavigationStatus
from sumo_rl_drive.envs.state import Controls, DrivingState, Scene
from sumo_rl_drive.road.base import LanePose
from sumo_rl_drive.sim.egos import EgoMove, EgoReport, EgoStep, StepReport
from sumo_rl_drive.sim.junctions import JunctionFoe, JunctionView
from sumo_rl_drive.sim.neighbours import Neighbours
from sumo_rl_drive.sim.routing import NavigationState
from sumo_rl_drive.vehicle.collision import Collision

SNAPSHOTS = [
    Controls, Scene, DrivingState, StepReport, EgoMove, EgoReport, EgoStep, LanePose, Collision,
    NavigationStatus, NavigationState, JunctionFoe, JunctionView, Neighbours,
]  # fmt: skip


def _both(cls: type, args: list[Any], kwargs: dict[str, Any]) -> tuple[Any, Any]:
    fast = cls(*args, **kwargs)
    slow = object.__new__(cls)
    cls.__init__.dataclass_init(slow, *args, **kwargs)  # type: ignore[misc]
    return fast, slow


@pytest.mark.parametrize("cls", SNAPSHOTS, ids=lambda c: c.__name__)
def test_the_same_instance_as_the_dataclass_init_and_still_frozen(cls: type) -> None:
    fields = dataclasses.fields(cls)
    required = [f for f in fields if f.default is dataclasses.MISSING]
    args: list[Any] = [f"value of {f.name}" for f in required]
    for kwargs in ({}, {f.name: ("other", f.name) for f in fields[len(required) :]}):
        fast, slow = _both(cls, args, kwargs)
        assert list(vars(fast).items()) == list(vars(slow).items())  # values, defaults, order
        assert fast == slow and repr(fast) == repr(slow)
        if cls is not Neighbours:  # (pickled as float columns: needs real arrays)
            # a NaN default (DrivingState.lane_s) comes back as another NaN object, which
            # == tells apart from the first: compare the reprs, which hold every field
            assert repr(pickle.loads(pickle.dumps(fast))) == repr(slow)
        with pytest.raises(dataclasses.FrozenInstanceError):
            fast.__setattr__(fields[0].name, 1)
    if required:
        with pytest.raises(TypeError):
            cls()  # the required arguments are still required


def test_keyword_arguments_and_replace() -> None:
    a = LanePose(
        lane="l", s=1.0, offset=0.5, heading_error=0.0, lane_yaw=0.1, width=3.2, distance=0.5
    )
    assert a == LanePose("l", 1.0, 0.5, 0.0, 0.1, 3.2, 0.5)
    assert dataclasses.replace(a, s=2.0).s == 2.0 and a.s == 1.0


def test_refuses_what_it_cannot_build() -> None:
    @dataclasses.dataclass
    class Plain:
        x: int

    @dataclasses.dataclass(frozen=True, slots=True)
    class Slots:
        x: int

    @dataclasses.dataclass(frozen=True)
    class Post:
        x: int

        def __post_init__(self) -> None:
            pass

    @dataclasses.dataclass(frozen=True)
    class Factory:
        x: list[int] = dataclasses.field(default_factory=list)

    @dataclasses.dataclass(frozen=True)
    class Var:
        x: int
        y: dataclasses.InitVar[int] = 0

    for cls in (Plain, Slots, Post, Factory, Var):
        with pytest.raises(TypeError, match="fast_init"):
            fast_init(cls)
