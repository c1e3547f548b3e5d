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


VehicleKind = Literal["car", "truck", "bus", "motorcycle"]
VEHICLE_KINDS: tuple[VehicleKind, ...] = ("car", "truck", "bus", "motorcycle")
"""Kinds of background vehicle: car is a copy of SUMO's default car with the traffic's
``length`` and ``width``; the others are SUMO's own vTypes of the classes truck, bus and
motorcycle (their class defaults: 7.1, 12 and 2.2 m long; ``sim/vtypes.add.xml``)."""


def _cars_only() -> dict[VehicleKind, float]:
    return {"car": 1.0}


class FlowConfig(_Frozen):
    """Vehicles entering the map at a rate, driven by SUMO along a route.

    ``edges``: one edge, where they enter, each then bound for a random reachable edge; two or
    more: they enter on the first and SUMO routes them through each listed edge in turn to the
    last, where they leave (adjacent edges: the route as given).
    """

    edges: tuple[str, ...] = Field(
        min_length=1, description="entry edge [, via ..., exit edge] (SUMO edge ids)"
    )
    rate: float = Field(gt=0.0, le=10000.0, description="mean vehicles per hour [veh/h]")
    kind: VehicleKind | None = Field(
        default=None, description="vehicle kind of all of them (None: drawn from the mix)"
    )
    begin: float = Field(default=0.0, ge=0.0, description="first entries from [s]")
    end: float | None = Field(default=None, gt=0.0, description="no entries after [s] (None)")

    @model_validator(mode="after")
    def _ok(self) -> FlowConfig:
        if self.end is not None and self.end <= self.begin:
            raise ValueError(f"end ({self.end}) must come after begin ({self.begin})")
        return self


class TrafficConfig(_Frozen):
    """Background traffic driven by SUMO's models: vehicles kept at a density on random routes
    over the whole map, flows entering at given rates, and SUMO route files as they are."""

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
    length: float = Field(default=4.6, gt=0.5, le=20.0, description="car length [m]")
    width: float = Field(default=1.8, gt=0.5, le=3.0, description="car width [m]")
    mix: dict[VehicleKind, float] = Field(
        default_factory=_cars_only,
        description="shares of the vehicle kinds (car, truck, bus, motorcycle) [-]",
    )
    flows: tuple[FlowConfig, ...] = Field(
        default=(), description="vehicles entering at rates, on top of the density"
    )
    route_files: tuple[str, ...] = Field(
        default=(),
        description=(
            "SUMO route files (.rou.xml) loaded as they are (their vehicles, flows and vTypes; "
            "a path relative to the scenario file's folder)"
        ),
    )

    @field_validator("mix")
    @classmethod
    def _shares(cls, value: dict[VehicleKind, float]) -> dict[VehicleKind, float]:
        if any(v < 0.0 for v in value.values()) or sum(value.values()) <= 0.0:
            raise ValueError(f"shares must be >= 0 with a positive sum, got {value}")
        return value

    @property
    def empty(self) -> bool:
        """Whether this configuration puts no vehicle on the road."""
        kept = self.count == 0 or (self.count is None and self.density == 0.0)
        return kept and not self.flows and not self.route_files

    def kinds(self) -> tuple[tuple[VehicleKind, ...], tuple[float, ...]]:
        """The kinds with a positive share and their shares, normalised (summing to 1)."""
        kinds = tuple(k for k in VEHICLE_KINDS if self.mix.get(k, 0.0) > 0.0)
        total = sum(self.mix[k] for k in kinds)
        return kinds, tuple(self.mix[k] / total for k in kinds)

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
