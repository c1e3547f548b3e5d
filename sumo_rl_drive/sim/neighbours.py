"""Vehicles around a vehicle, on the same level: a context subscription filtered by height.

libsumo's context subscriptions are 2-D: at an overpass they return the vehicles on the road
below too. Those are dropped by comparing heights: a vehicle counts as on the same level when
its height differs by less than ``LEVEL_TOLERANCE`` plus the rise a ramp of ``MAX_GRADE`` makes
over the horizontal distance between the two.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from sumo_rl_drive.common.frozen import fast_init

LEVEL_TOLERANCE = 3.0  # [m]
MAX_GRADE = 0.07  # steepest ramp expected [-]

_VARS: tuple[int, ...] = ()


def _vars(api: Any) -> tuple[int, ...]:
    global _VARS
    if not _VARS:
        tc = api.constants
        _VARS = (
            tc.VAR_POSITION3D,
            tc.VAR_ANGLE,
            tc.VAR_LENGTH,
            tc.VAR_WIDTH,
            tc.VAR_SPEED,
            tc.VAR_TYPE,
        )
    return _VARS


@fast_init
@dataclass(frozen=True)
class Neighbours:
    """Vehicles near an ego (the ego itself excluded), as arrays in one order.

    Positions are SUMO's reference point: the front-bumper centre [m]; angles in SUMO's
    convention [deg] (0 = north, clockwise).
    """

    ids: tuple[str, ...]
    x: NDArray[np.float64]
    y: NDArray[np.float64]
    z: NDArray[np.float64]
    angle: NDArray[np.float64]
    length: NDArray[np.float64]
    width: NDArray[np.float64]
    speed: NDArray[np.float64]
    types: tuple[str, ...]
    other_level: tuple[str, ...]  # vehicles in range but on another level (for diagnostics)

    def __len__(self) -> int:
        return len(self.ids)

    def __reduce__(self) -> tuple[Any, ...]:
        # the seven float64 columns as one block of bytes: a worker's answer pickles several
        # times faster than seven numpy arrays
        columns = np.concatenate(
            [self.x, self.y, self.z, self.angle, self.length, self.width, self.speed]
        )
        data = columns.astype(np.float64, copy=False).tobytes()
        return (_unpickle_neighbours, (self.ids, data, self.types, self.other_level))


def _unpickle_neighbours(
    ids: tuple[str, ...], data: bytes, types: tuple[str, ...], other_level: tuple[str, ...]
) -> Neighbours:
    columns = np.frombuffer(data, dtype=np.float64).reshape(7, len(ids)).copy()
    x, y, z, angle, length, width, speed = columns
    return Neighbours(ids, x, y, z, angle, length, width, speed, types, other_level)


def same_level(dz: NDArray[np.float64], horizontal: NDArray[np.float64]) -> NDArray[np.bool_]:
    """Whether height differences ``dz`` [m] at ``horizontal`` distances [m] are one level."""
    return np.abs(dz) < LEVEL_TOLERANCE + MAX_GRADE * horizontal


class NeighbourQuery:
    """Keeps one context subscription per queried vehicle (renewed after a reload)."""

    def __init__(self, api: Any) -> None:
        self.api = api
        self._radius: dict[str, float] = {}

    def forget(self, vid: str) -> None:
        """End ``vid``'s subscription (call before removing it: SUMO would otherwise look for
        the vehicle at the next step and fail)."""
        radius = self._radius.pop(vid, None)
        if radius is not None:
            tc = self.api.constants
            try:
                self.api.vehicle.unsubscribeContext(vid, tc.CMD_GET_VEHICLE_VARIABLE, radius)
            except self.api.TraCIException:
                pass  # the vehicle is gone already

    def query(self, vid: str, radius: float) -> Neighbours:
        api = self.api
        if self._radius.get(vid) != radius:
            tc = api.constants
            api.vehicle.subscribeContext(vid, tc.CMD_GET_VEHICLE_VARIABLE, radius, _vars(api))
            self._radius[vid] = radius
        results = api.vehicle.getContextSubscriptionResults(vid)
        if not results:
            # a subscription made this step is filled at the next step; read directly once
            results = {
                other: {v: _direct(api, other, v) for v in _vars(api)}
                for other in api.vehicle.getIDList()
                if _within(api, vid, other, radius)
            }
        return _assemble(api, vid, results)


def _within(api: Any, vid: str, other: str, radius: float) -> bool:
    ax, ay = api.vehicle.getPosition(vid)
    bx, by = api.vehicle.getPosition(other)
    return bool(np.hypot(ax - bx, ay - by) <= radius)


def _direct(api: Any, vid: str, var: int) -> Any:
    tc = api.constants
    getter = {
        tc.VAR_POSITION3D: api.vehicle.getPosition3D,
        tc.VAR_ANGLE: api.vehicle.getAngle,
        tc.VAR_LENGTH: api.vehicle.getLength,
        tc.VAR_WIDTH: api.vehicle.getWidth,
        tc.VAR_SPEED: api.vehicle.getSpeed,
        tc.VAR_TYPE: api.vehicle.getTypeID,
    }[var]
    return getter(vid)


_EMPTY = np.zeros(0, dtype=float)
NO_NEIGHBOURS = Neighbours((), _EMPTY, _EMPTY, _EMPTY, _EMPTY, _EMPTY, _EMPTY, _EMPTY, (), ())


def _assemble(api: Any, vid: str, results: dict[str, dict[int, Any]]) -> Neighbours:
    if len(results) <= 1 and (not results or vid in results):
        return NO_NEIGHBOURS
    p3, ang, ln, wd, sp, ty = _vars(api)
    ego = results.get(vid)
    ex, ey, ez = ego[p3] if ego else api.vehicle.getPosition3D(vid)
    others = sorted(results)
    if ego is not None:
        others.remove(vid)
    rows = [results[k] for k in others]
    # one (N, 7) array: x, y, z, angle, length, width, speed (from one flat list: numpy reads
    # that faster than a list of rows)
    flat: list[float] = []
    for r in rows:
        flat.extend(r[p3])
        flat += (r[ang], r[ln], r[wd], r[sp])
    data = np.array(flat, dtype=float).reshape(-1, 7)
    kept: tuple[str, ...] = tuple(others)
    dropped: tuple[str, ...] = ()
    if _surely_same_level(flat, ex, ey, ez):
        return _neighbours(kept, data, rows, ty, dropped)
    horizontal = np.hypot(data[:, 0] - ex, data[:, 1] - ey)
    keep = same_level(data[:, 2] - ez, horizontal)
    if False in keep.tolist():  # (ndarray.all costs more for a few entries)
        kept = tuple(k for k, m in zip(others, keep, strict=True) if m)
        dropped = tuple(k for k, m in zip(others, keep, strict=True) if not m)
        data = data[keep]
        rows = [r for r, m in zip(rows, keep, strict=True) if m]
    return _neighbours(kept, data, rows, ty, dropped)


def _surely_same_level(flat: list[float], ex: float, ey: float, ez: float) -> bool:
    """Whether every vehicle in ``flat`` (rows of 7: x, y, z, ...) passes :func:`same_level`
    whatever its distance: its height within LEVEL_TOLERANCE of the ego's ``ez`` and no NaN
    coordinate (the allowance LEVEL_TOLERANCE + MAX_GRADE * distance is then at least
    LEVEL_TOLERANCE), so the distances need not be computed."""
    if ex != ex or ey != ey:  # NaN
        return False
    for i in range(0, len(flat), 7):
        x, y, z = flat[i], flat[i + 1], flat[i + 2]
        if not abs(z - ez) < LEVEL_TOLERANCE or x != x or y != y:
            return False
    return True


def _neighbours(
    ids: tuple[str, ...],
    data: NDArray[np.float64],
    rows: list[dict[int, Any]],
    ty: int,
    other_level: tuple[str, ...],
) -> Neighbours:
    return Neighbours(
        ids=ids,
        x=data[:, 0],
        y=data[:, 1],
        z=data[:, 2],
        angle=data[:, 3],
        length=data[:, 4],
        width=data[:, 5],
        speed=data[:, 6],
        types=tuple([r[ty] for r in rows]),
        other_level=other_level,
    )
