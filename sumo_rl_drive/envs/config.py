"""Typed task configuration (what a scenario file holds), validated, units in every field."""

from __future__ import annotations

import difflib
import math
from collections.abc import Mapping
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from sumo_rl_drive.envs.observations import VECTORS
from sumo_rl_drive.envs.rewards import REWARDS
from sumo_rl_drive.render.view import DEFAULT_VIEW, ViewConfig
from sumo_rl_drive.sim.config import FrontVehicleConfig, ObstacleConfig, TrafficConfig
from sumo_rl_drive.sim.permissions import EGO_VCLASS, check_vclass


class _Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


# rewards that read the target velocity (a task with one needs target_speed or navigation)
TARGET_SPEED_REWARDS = frozenset(
    {"cruise_control", "adaptive_cruise_control", "combined_control", "adaptive_combined_control"}
)


def _known(kind: str, value: str, known: Mapping[str, object]) -> str:
    """``value`` if it is a key of ``known``; else an error naming the close matches."""
    if value not in known:
        close = difflib.get_close_matches(value, list(known), n=3)
        hint = f"; did you mean {', '.join(map(repr, close))}?" if close else ""
        raise ValueError(f"unknown {kind} {value!r}{hint} (known: {', '.join(known)})")
    return value


def _check_range(name: str, lo: float, hi: float) -> None:
    if not lo <= hi:
        raise ValueError(f"{name}: low ({lo}) must not exceed high ({hi})")


class SpawnConfig(_Frozen):
    """Where episodes start.

    ``mode``:
      * ``road`` — ``count`` points evenly spread along the lane-following road from ``lane``
        (over one lap where the road returns to it);
      * ``road_start`` — the start of ``lane`` (one end of a long road);
      * ``anywhere`` — the start of every normal lane at least ``min_length`` long, drawn
        uniformly (``lane`` and ``count`` unused).

    Without ``lane`` (or when it is not in the network, e.g. with ``network=``) a lane is
    derived from the network: the one with the longest lane-following road.
    """

    mode: Literal["road", "road_start", "anywhere"] = Field(default="road")
    lane: str | None = Field(default=None, description="lane id where the road starts")
    count: int = Field(default=6, ge=1, le=100, description="number of spawn points")
    offset: float = Field(default=5.0, ge=0.0, description="distance from the lane start [m]")
    min_length: float = Field(
        default=0.0, ge=0.0, description="the road from a spawn point must be this long [m]"
    )
    speed: float = Field(default=0.0, ge=0.0, le=200.0, description="initial speed [km/h]")
    lanes: Literal["one", "all"] = Field(
        default="one",
        description="road mode: every point on `lane` (one) or point i on lane i mod n of the "
        "n lanes of its road (all)",
    )


class ThrottleSchedule(_Frozen):
    """A throttle the agent does not control: a random value held for a random time.

    Above ``speed_limit`` the throttle is cut (0), so the car's speed stays in a range where
    the steering task stays meaningful.
    """

    range: tuple[float, float] = Field(default=(0.1, 0.5), description="throttle values [-]")
    interval: tuple[int, int] = Field(default=(30, 120), description="steps between changes")
    speed_limit: float = Field(default=90.0, gt=0.0, description="throttle cut above [km/h]")

    @model_validator(mode="after")
    def _ok(self) -> ThrottleSchedule:
        _check_range("range", *self.range)
        _check_range("interval", *self.interval)
        if not (self.range[0] >= -1.0 and self.range[1] <= 1.0):
            raise ValueError(f"range must lie in [-1, 1], got {self.range}")
        if self.interval[0] < 1:
            raise ValueError("interval must be at least 1 step")
        return self


class TargetSpeedSchedule(_Frozen):
    """A target velocity drawn anew at random intervals."""

    range: tuple[float, float] = Field(default=(30.0, 110.0), description="targets [km/h]")
    interval: tuple[int, int] = Field(default=(100, 300), description="steps between changes")
    stop_before_road_end: float | None = Field(
        default=None,
        gt=0.0,
        description="target 0 within this distance of the end of the spawn road [m] (None: never)",
    )

    @model_validator(mode="after")
    def _ok(self) -> TargetSpeedSchedule:
        _check_range("range", *self.range)
        _check_range("interval", *self.interval)
        if self.range[0] < 0.0 or self.range[1] > 130.0:
            raise ValueError(f"range must lie in [0, 130] km/h, got {self.range}")
        if self.interval[0] < 1:
            raise ValueError("interval must be at least 1 step")
        return self


class NavigationConfig(_Frozen):
    """Routes to random targets, with instructions near junctions."""

    min_route_length: float = Field(default=300.0, gt=0.0, description="shortest route [m]")
    max_route_length: float = Field(default=1500.0, gt=0.0, description="longest route [m]")
    approach_distance: float = Field(
        default=50.0, gt=0.0, description="instructions within this distance of a junction [m]"
    )
    cruise_speed: float = Field(default=50.0, gt=0.0, le=130.0, description="target [km/h]")
    stop_distance: float = Field(
        default=25.0, ge=0.0, description="target velocity 0 within this distance of the end [m]"
    )
    target_radius: float = Field(
        default=5.0, gt=0.0, description="success: stopped within this distance of the target [m]"
    )
    stopped_speed: float = Field(default=0.5, gt=0.0, description="'stopped' below [km/h]")

    @model_validator(mode="after")
    def _ok(self) -> NavigationConfig:
        _check_range("route length", self.min_route_length, self.max_route_length)
        return self


class AgentsConfig(_Frozen):
    """Several learning cars in one simulation (multi-agent tasks)."""

    max_agents: int = Field(default=16, ge=1, le=64, description="most cars the task takes")
    min_gap: float = Field(
        default=10.0, gt=0.0, description="least distance between two cars' centres at spawn [m]"
    )


class TaskConfig(_Frozen):
    """One task: map, episode setup, limits, what the agent controls and sees."""

    name: str = Field(description="task id, e.g. LaneKeeping-v0")
    network: str = Field(description="bundled map name or SUMO network path")
    vehicle_class: str = Field(
        default=EGO_VCLASS,
        description=(
            "SUMO vehicle class the ego (and every other car of ours) drives as: only lanes it "
            "may use are road (e.g. vip on a race track, bus, truck)"
        ),
    )
    controls: Literal["steer", "throttle", "throttle_steer"] = Field(
        description="channels the agent controls"
    )
    observation: str = Field(description="observation vector name (observations.VECTORS)")
    pixels: bool = Field(default=False, description="add the top-down image")
    reward: str = Field(description="reward name (envs.rewards.REWARDS)")
    spawn: SpawnConfig
    time_limit: int = Field(default=3000, ge=1, description="steps before truncation")
    max_offset: float = Field(
        default=1.62, gt=0.0, description="lane offset ending the episode, inf for none [m]"
    )
    terminate_on_red_light: bool = Field(
        default=True,
        description=(
            "entering a junction while the ego's traffic light shows red ends the episode as "
            "a failure (false: only info['red_light'] says so)"
        ),
    )
    throttle: ThrottleSchedule | None = Field(
        default=None, description="uncontrolled throttle (None: the agent's or fixed 0)"
    )
    target_speed: TargetSpeedSchedule | None = Field(
        default=None, description="random target velocity (cruise and combined tasks)"
    )
    navigation: NavigationConfig | None = Field(default=None, description="navigation tasks")
    frame_stack: int = Field(default=1, ge=1, le=16, description="observations stacked")
    traffic: TrafficConfig = Field(default_factory=lambda: TrafficConfig(density=0.0))
    front_vehicle: FrontVehicleConfig = Field(default_factory=FrontVehicleConfig)
    obstacles: ObstacleConfig = Field(default_factory=ObstacleConfig)
    neighbour_radius: float = Field(default=60.0, gt=0.0, description="neighbours within [m]")
    view: ViewConfig = Field(default=DEFAULT_VIEW, description="top-down observation view")
    agents: AgentsConfig | None = Field(
        default=None, description="multi-agent settings (None: a single-agent task)"
    )

    @property
    def solo(self) -> bool:
        """Whether the ego drives alone: no background traffic, front vehicle or obstacles.

        Then nothing in SUMO could see the ego, so it gets no SUMO twin (see
        :meth:`~sumo_rl_drive.sim.engine.SumoEngine.add_ego`, ``twin=False``).
        """
        return self.traffic.empty and not self.front_vehicle.active and not self.obstacles.active

    @field_validator("vehicle_class")
    @classmethod
    def _known_class(cls, value: str) -> str:
        return check_vclass(value)

    @field_validator("observation")
    @classmethod
    def _known_observation(cls, value: str) -> str:
        return _known("observation", value, VECTORS)

    @field_validator("reward")
    @classmethod
    def _known_reward(cls, value: str) -> str:
        return _known("reward", value, REWARDS)

    @model_validator(mode="after")
    def _ok(self) -> TaskConfig:
        features = VECTORS[self.observation]
        if self.target_speed is None and self.navigation is None:
            if self.reward in TARGET_SPEED_REWARDS:
                raise ValueError(
                    f"reward {self.reward!r} needs a target velocity: add target_speed "
                    "(or navigation)"
                )
            if "target_velocity" in features:
                raise ValueError(
                    f"observation {self.observation!r} holds the target velocity: add "
                    "target_speed (or navigation)"
                )
        if self.navigation is None and {"instruction", "distance_to_target"} & set(features):
            raise ValueError(
                f"observation {self.observation!r} holds navigation features: add navigation"
            )
        if self.throttle is not None and "throttle" in self.controls:
            raise ValueError("a throttle schedule only applies when the agent does not control it")
        if self.target_speed is not None and self.navigation is not None:
            raise ValueError("navigation sets its own target velocity; drop target_speed")
        if math.isnan(self.max_offset):
            raise ValueError("max_offset must be a number (inf for none)")
        return self
