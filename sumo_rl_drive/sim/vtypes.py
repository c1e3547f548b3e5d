"""SUMO vehicle types of our own road users (ego twins, background traffic, front vehicles,
obstacles), copied from SUMO's default car and set up in one place."""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Any

KIND_TYPES = {"truck": "srd_truck", "bus": "srd_bus", "motorcycle": "srd_motorcycle"}
"""vType id of each background kind but the car (defined in :func:`vtypes_file`)."""


SPEED_FACTOR_RANGE = (0.6, 1.4)  # a background vehicle's speed factor is clipped to [-]


def draw_speed_factor(rng: Any, std: float) -> float:
    """A background vehicle's speed factor (desired speed / speed limit): N(1, ``std``) from
    ``rng`` (a numpy Generator), clipped to :data:`SPEED_FACTOR_RANGE`."""
    lo, hi = SPEED_FACTOR_RANGE
    return float(min(max(rng.normal(1.0, std), lo), hi))


def vtypes_file() -> Path:
    """The additional file defining :data:`KIND_TYPES` (SUMO's class defaults)."""
    return Path(str(resources.files("sumo_rl_drive.sim") / "vtypes.add.xml"))


def ensure_vtype(
    api: Any,
    type_id: str,
    length: float,
    width: float,
    color: tuple[int, int, int, int],
    min_gap: float | None = None,
    imperfection: float | None = None,
    accel: float | None = None,
    decel: float | None = None,
) -> None:
    """Create ``type_id`` (a copy of ``DEFAULT_VEHTYPE``) if the simulation lacks it and set
    its length and width [m], colour (RGBA) and the given car-following settings: minimum gap
    [m], driver imperfection sigma [-], acceleration and deceleration [m/s²]."""
    vt = api.vehicletype
    if type_id not in vt.getIDList():
        vt.copy("DEFAULT_VEHTYPE", type_id)
    vt.setLength(type_id, length)
    vt.setWidth(type_id, width)
    vt.setColor(type_id, color)
    for setter, value in (
        (vt.setMinGap, min_gap),
        (vt.setImperfection, imperfection),
        (vt.setAccel, accel),
        (vt.setDecel, decel),
    ):
        if value is not None:
            setter(type_id, value)
