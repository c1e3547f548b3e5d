"""Typed, validated configuration of the simulation layer (units in every field)."""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from sumo_rl_drive.sim.permissions import EGO_VCLASS, check_vclass


class _Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class SessionConfig(_Frozen):
    """How SUMO is started: network, extra input files and simulation options."""

    network: Path = Field(description="SUMO network file (.net.xml or .net.xml.gz)")
    route_files: tuple[Path, ...] = Field(default=(), description="SUMO route files (.rou.xml)")
    additional_files: tuple[Path, ...] = Field(default=(), description="SUMO additional files")
    step_length: float = Field(
        default=0.1, gt=0.0, le=1.0, description="simulated time per step [s]"
    )
    time_to_teleport: float = Field(
        default=300.0, description="SUMO teleports a vehicle stuck this long [s]; -1 disables"
    )
    lateral_resolution: float | None = Field(
        default=None,
        gt=0.0,
        description="sublane model resolution [m] (None: no sublane model; faster)",
    )
    collision_check_junctions: bool = Field(
        default=True, description="let SUMO check collisions on junctions too"
    )
    isolation: Literal["auto", "inprocess", "process"] = Field(
        default="auto",
        description=(
            "where libsumo runs: 'inprocess' (this process; fails if another session holds it), "
            "'process' (a worker process), 'auto' (in-process when free, else a worker)"
        ),
    )
    worker_timeout: float = Field(
        default=10.0,
        gt=0.0,
        description=(
            "a worker that does not answer a command within this is taken as hung, killed "
            "and replaced [s]; loading commands get at least 5 x the worker's start time"
        ),
    )
    worker_start_timeout: float = Field(
        default=120.0, gt=0.0, description="a new worker must have loaded the network by then [s]"
    )
    max_restarts: int = Field(
        default=3,
        ge=0,
        description="workers started in a row to recover one lost command (0: no recovery)",
    )
    extra_args: tuple[str, ...] = Field(default=(), description="further SUMO command-line options")
    vehicle_class: str = Field(
        default=EGO_VCLASS,
        description=(
            "SUMO vehicle class of every car of the session (egos' twins, traffic, front "
            "vehicles, obstacles): the lanes, routes and topology are those it may use"
        ),
    )

    @field_validator("vehicle_class")
    @classmethod
    def _known_class(cls, value: str) -> str:
        return check_vclass(value)


class TrafficConfig(_Frozen):
    """Background traffic on random routes over the whole map, driven by SUMO's models."""

    density: float = Field(
        default=2.0, ge=0.0, le=100.0, description="vehicles per km of lane [veh/km/lane]"
    )
    count: int | None = Field(
        default=None, ge=0, le=2000, description="exact number of vehicles (overrides density)"
    )
    min_spawn_distance: float = Field(
        default=60.0, ge=0.0, description="no vehicle spawns closer than this to an ego [m]"
    )
    max_spawns_per_step: int = Field(
        default=4, ge=1, description="replacements inserted per step at most"
    )
    sigma: float = Field(
        default=0.5, ge=0.0, le=1.0, description="driver imperfection of SUMO's Krauss model [-]"
    )
    speed_factor_std: float = Field(
        default=0.1, ge=0.0, le=0.5, description="spread of desired speed / speed limit [-]"
    )
    length: float = Field(default=4.6, gt=0.5, le=20.0, description="vehicle length [m]")
    width: float = Field(default=1.8, gt=0.5, le=3.0, description="vehicle width [m]")

    @property
    def empty(self) -> bool:
        """Whether this configuration puts no vehicle on the road."""
        return self.count == 0 or (self.count is None and self.density == 0.0)

    def target_count(self, total_lane_length: float) -> int:
        """Number of vehicles to keep on a network with ``total_lane_length`` [m]."""
        if self.count is not None:
            return self.count
        return round(self.density * total_lane_length / 1000.0)


class FrontVehicleConfig(_Frozen):
    """A vehicle that appears in the ego's lane ahead, changes speed at random times, leaves.

    At reset it is present with ``start_probability``. While absent it appears with
    ``appear_rate`` per second; while present it leaves after a lifetime drawn from
    ``lifetime_range``, or when it ends up farther than ``max_distance`` ahead or behind the ego.
    """

    start_probability: float = Field(
        default=0.0, ge=0.0, le=1.0, description="present at reset [-]"
    )
    appear_rate: float = Field(
        default=0.0, ge=0.0, description="appearances per second while absent [1/s]"
    )
    distance_range: tuple[float, float] = Field(
        default=(20.0, 80.0), description="distance ahead of the ego at appearance [m]"
    )
    speed_range: tuple[float, float] = Field(
        default=(0.0, 90.0), description="range of the front vehicle's target speeds [km/h]"
    )
    speed_change_interval: tuple[float, float] = Field(
        default=(3.0, 12.0), description="time between target-speed changes [s]"
    )
    lifetime_range: tuple[float, float] = Field(
        default=(1e9, 1e9), description="time present before it leaves [s]"
    )
    max_distance: float = Field(
        default=150.0, gt=0.0, description="leaves when farther than this from the ego [m]"
    )
    length: float = Field(default=4.6, gt=0.5, le=20.0, description="vehicle length [m]")
    width: float = Field(default=1.8, gt=0.5, le=3.0, description="vehicle width [m]")

    @property
    def active(self) -> bool:
        """Whether a front vehicle can ever appear."""
        return self.start_probability > 0.0 or self.appear_rate > 0.0

    @model_validator(mode="after")
    def _ranges(self) -> FrontVehicleConfig:
        for name in ("distance_range", "speed_range", "speed_change_interval", "lifetime_range"):
            lo, hi = getattr(self, name)
            if not 0.0 <= lo <= hi:
                raise ValueError(f"{name} must satisfy 0 <= low <= high, got ({lo}, {hi})")
        return self


class ObstacleConfig(_Frozen):
    """Static obstacles placed in the ego's lane ahead and removed once the ego has passed."""

    rate: float = Field(default=0.0, ge=0.0, description="new obstacles per second [1/s]")
    distance_range: tuple[float, float] = Field(
        default=(60.0, 120.0), description="distance ahead of the ego when placed [m]"
    )
    max_active: int = Field(default=2, ge=1, description="obstacles on the road at once at most")
    min_gap: float = Field(default=40.0, ge=0.0, description="distance between obstacles [m]")
    remove_behind: float = Field(
        default=10.0, ge=0.0, description="removed once this far behind the ego [m]"
    )
    length: float = Field(default=4.6, gt=0.1, le=20.0, description="obstacle length [m]")
    width: float = Field(default=1.8, gt=0.1, le=4.0, description="obstacle width [m]")

    @property
    def active(self) -> bool:
        """Whether obstacles are ever placed."""
        return self.rate > 0.0

    @model_validator(mode="after")
    def _ranges(self) -> ObstacleConfig:
        lo, hi = self.distance_range
        if not 0.0 <= lo <= hi:
            raise ValueError(f"distance_range must satisfy 0 <= low <= high, got ({lo}, {hi})")
        return self
