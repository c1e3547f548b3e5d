"""Typed, validated parameters of the ego-vehicle dynamics model.

All quantities are SI; every field's description states its unit in square brackets.
The defaults describe a mid-size, dual-motor (all-wheel-drive) electric sedan of about 1.85 t:
0-100 km/h in about 5.5 s, full braking about 9 m/s², an electronic top-speed limit of 225 km/h.
"""

from __future__ import annotations

import math

from pydantic import BaseModel, ConfigDict, Field, model_validator

__all__ = ["VehicleParams"]


class VehicleParams(BaseModel):
    """Physical parameters of the dynamic single-track (bicycle) model.

    The model's reference point is the centre of gravity (CoG); ``cog_to_front_axle`` places it
    on the wheelbase, and ``front_overhang`` places the body (bounding box) around the axles.
    """

    model_config = ConfigDict(frozen=True, extra="forbid")

    # --- mass and geometry -------------------------------------------------------------------
    mass: float = Field(
        default=1850.0, gt=100.0, le=50_000.0, description="Vehicle mass incl. driver [kg]"
    )
    yaw_inertia: float = Field(
        default=3400.0,
        gt=10.0,
        le=500_000.0,
        description="Yaw moment of inertia about the CoG [kg·m²]",
    )
    wheelbase: float = Field(
        default=2.90, gt=0.5, le=10.0, description="Front-to-rear axle distance [m]"
    )
    cog_to_front_axle: float = Field(
        default=1.50,
        gt=0.0,
        description="Longitudinal distance CoG to front axle l_f (l_r = wheelbase − l_f) [m]",
    )
    cog_height: float = Field(
        default=0.50, ge=0.0, le=3.0, description="CoG height above ground, for load transfer [m]"
    )
    length: float = Field(
        default=4.72, gt=0.5, le=25.0, description="Body length, bumper to bumper [m]"
    )
    width: float = Field(default=1.85, gt=0.3, le=3.5, description="Body width without mirrors [m]")
    front_overhang: float = Field(
        default=0.87, ge=0.0, le=5.0, description="Front bumper to front axle distance [m]"
    )

    # --- powertrain and brakes -----------------------------------------------------------------
    max_power: float = Field(
        default=210_000.0,
        gt=0.0,
        le=2_000_000.0,
        description="Maximum drive power at the wheels [W]",
    )
    max_drive_force: float = Field(
        default=10_500.0,
        gt=0.0,
        le=200_000.0,
        description="Maximum drive force at the wheels at low speed (torque limit) [N]",
    )
    drive_split_front: float = Field(
        default=0.40, ge=0.0, le=1.0, description="Share of drive force on the front axle [-]"
    )
    max_speed: float = Field(
        default=62.5, gt=1.0, le=150.0, description="Electronic top-speed limit (225 km/h) [m/s]"
    )
    max_brake_deceleration: float = Field(
        default=9.0,
        gt=0.0,
        le=30.0,
        description="Deceleration at full brake input before the friction limit [m/s²]",
    )

    # --- resistances -------------------------------------------------------------------------
    drag_coefficient: float = Field(default=0.23, ge=0.0, le=2.0, description="Aerodynamic c_d [-]")
    frontal_area: float = Field(default=2.30, ge=0.0, le=20.0, description="Frontal area A [m²]")
    air_density: float = Field(default=1.225, ge=0.0, le=2.0, description="Air density ρ [kg/m³]")
    rolling_resistance: float = Field(
        default=0.011, ge=0.0, le=0.1, description="Rolling-resistance coefficient c_rr [-]"
    )
    gravity: float = Field(
        default=9.81, gt=0.0, le=30.0, description="Gravitational acceleration [m/s²]"
    )

    # --- tyres (simplified Pacejka magic formula, lateral) ------------------------------------
    friction_coefficient: float = Field(
        default=1.0, gt=0.0, le=2.0, description="Peak tyre-road friction μ (1.0 = dry asphalt) [-]"
    )
    tyre_b_front: float = Field(
        default=8.0,
        gt=0.0,
        le=50.0,
        description="Magic-formula stiffness factor B, front axle [1/rad]",
    )
    tyre_b_rear: float = Field(
        default=11.0,
        gt=0.0,
        le=50.0,
        description="Magic-formula stiffness factor B, rear axle [1/rad]",
    )
    tyre_c: float = Field(
        default=1.4, gt=1.0, lt=2.0, description="Magic-formula shape factor C (both axles) [-]"
    )
    tyre_e: float = Field(
        default=-0.5,
        ge=-5.0,
        le=1.0,
        description="Magic-formula curvature factor E (both axles) [-]",
    )

    # --- steering actuator -------------------------------------------------------------------
    max_steer_angle: float = Field(
        default=math.radians(35.0),
        gt=0.0,
        lt=math.radians(60.0),
        description=(
            "Single-track road-wheel angle at full steering input (35°: kerb-to-kerb turning "
            "circle ≈ 11.5 m with a 1.6 m track) [rad]"
        ),
    )
    max_steer_rate: float = Field(
        default=1.0, gt=0.0, le=20.0, description="Road-wheel steering rate limit [rad/s]"
    )

    # --- numerics ------------------------------------------------------------------------------
    kinematic_blend_low: float = Field(
        default=1.0,
        ge=0.0,
        le=20.0,
        description="Speed below which the model is purely kinematic [m/s]",
    )
    kinematic_blend_high: float = Field(
        default=3.0,
        gt=0.0,
        le=30.0,
        description="Speed above which the model is purely dynamic [m/s]",
    )
    substep: float = Field(
        default=0.01, gt=0.0, le=0.05, description="Integration sub-step inside each env step [s]"
    )

    @model_validator(mode="after")
    def _check_consistency(self) -> VehicleParams:
        if self.cog_to_front_axle >= self.wheelbase:
            raise ValueError(
                f"cog_to_front_axle ({self.cog_to_front_axle} m) must be < wheelbase "
                f"({self.wheelbase} m)"
            )
        if self.front_overhang + self.wheelbase >= self.length:
            raise ValueError(
                f"front_overhang + wheelbase ({self.front_overhang + self.wheelbase} m) must be "
                f"< length ({self.length} m)"
            )
        if self.kinematic_blend_high <= self.kinematic_blend_low:
            raise ValueError(
                f"kinematic_blend_high ({self.kinematic_blend_high} m/s) must be > "
                f"kinematic_blend_low ({self.kinematic_blend_low} m/s)"
            )
        return self

    # --- derived quantities ---------------------------------------------------------------------
    @property
    def cog_to_rear_axle(self) -> float:
        """Longitudinal distance CoG to rear axle, l_r [m]."""
        return self.wheelbase - self.cog_to_front_axle

    @property
    def rear_overhang(self) -> float:
        """Rear axle to rear bumper distance [m]."""
        return self.length - self.front_overhang - self.wheelbase

    @property
    def cog_to_body_centre(self) -> float:
        """Signed distance along the heading from the CoG to the body (box) centre [m].

        Positive when the body centre lies ahead of the CoG.
        """
        return (self.front_overhang + self.cog_to_front_axle) - 0.5 * self.length

    @property
    def cornering_stiffness_front(self) -> float:
        """Static front-axle cornering stiffness B·C·μ·F_z,f [N/rad]."""
        fz_f = self.mass * self.gravity * self.cog_to_rear_axle / self.wheelbase
        return self.tyre_b_front * self.tyre_c * self.friction_coefficient * fz_f

    @property
    def cornering_stiffness_rear(self) -> float:
        """Static rear-axle cornering stiffness B·C·μ·F_z,r [N/rad]."""
        fz_r = self.mass * self.gravity * self.cog_to_front_axle / self.wheelbase
        return self.tyre_b_rear * self.tyre_c * self.friction_coefficient * fz_r

    @property
    def understeer_gradient(self) -> float:
        """Linear understeer gradient K = m/L·(l_r/C_f − l_f/C_r) [rad/(m/s²)] (> 0: understeer)."""
        return (self.mass / self.wheelbase) * (
            self.cog_to_rear_axle / self.cornering_stiffness_front
            - self.cog_to_front_axle / self.cornering_stiffness_rear
        )
