"""The ego-centric, heading-up view: which patch of the world an image shows, and how.

Pixel conventions (OpenCV's): pixel ``(col, row)`` has its centre at integer coordinates, the
image spans ``[-0.5, width - 0.5] x [-0.5, height - 0.5]``. The view rectangle
(``ahead`` + ``behind`` tall, 2 * ``side`` wide, in metres) maps exactly onto that span, so with
the defaults (30 m ahead, 10 m behind, 20 m to each side, 84 x 84 px) one pixel is
40 m / 84 = 0.476 m and the ego centre sits at ``(41.5, 62.5)``: between the two middle columns,
three quarters of the way down. The ego faces up (row 0); its left is to the left (column 0).

World frame: x east, y north [m], yaw counter-clockwise from +x [rad]. A point ``forward`` metres
ahead of the ego centre and ``left`` metres to its left lands at
``col = cx - left * ppm``, ``row = cy - forward * ppm``.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict, Field, model_validator

__all__ = ["DEFAULT_VIEW", "NAVIGATION_VIEW", "ViewConfig", "world_to_pixel_matrix"]

SQUARE_PIXEL_TOLERANCE = 0.01  # relative mismatch of the two scales allowed [-]


class ViewConfig(BaseModel):
    """Geometry of an ego-centric, heading-up top-down image.

    The pixel scale follows from the extent and the output size; both axes must give the same
    scale (square pixels), so ``height / (ahead + behind) == width / (2 * side)``.
    """

    model_config = ConfigDict(frozen=True, extra="forbid")

    ahead: float = Field(
        default=30.0, gt=0.0, description="visible distance ahead of the ego centre [m]"
    )
    behind: float = Field(
        default=10.0, ge=0.0, description="visible distance behind the ego centre [m]"
    )
    side: float = Field(
        default=20.0, gt=0.0, description="visible distance to each side of the ego [m]"
    )
    width: int = Field(default=84, ge=8, le=4096, description="image width [px]")
    height: int = Field(default=84, ge=8, le=4096, description="image height [px]")
    oversample: int = Field(
        default=2,
        ge=1,
        le=8,
        description=(
            "resolution of the cached static map layer as a multiple of this view's pixels per "
            "metre [-]; the crop down-samples it by this factor"
        ),
    )

    @model_validator(mode="after")
    def _square_pixels(self) -> ViewConfig:
        along = self.height / (self.ahead + self.behind)
        across = self.width / (2.0 * self.side)
        if abs(along - across) > SQUARE_PIXEL_TOLERANCE * max(along, across):
            raise ValueError(
                f"non-square pixels: height/(ahead+behind) = {along:.4g} px/m but "
                f"width/(2*side) = {across:.4g} px/m; set width = "
                f"{round(along * 2 * self.side)} px or change the extent"
            )
        return self

    @property
    def pixels_per_metre(self) -> float:
        """Scale of the image [px/m]."""
        return self.height / (self.ahead + self.behind)

    @property
    def metres_per_pixel(self) -> float:
        """Ground distance one pixel spans [m/px]."""
        return 1.0 / self.pixels_per_metre

    @property
    def raster_pixels_per_metre(self) -> float:
        """Resolution of the static map layer this view is cropped from [px/m]."""
        return self.oversample * self.pixels_per_metre

    @property
    def ego_pixel(self) -> tuple[float, float]:
        """(col, row) of the ego centre [px] (sub-pixel: pixel centres are integers)."""
        ppm = self.pixels_per_metre
        return self.side * ppm - 0.5, self.ahead * ppm - 0.5

    def pixel_of(self, forward: float, left: float) -> tuple[float, float]:
        """(col, row) [px] of the point ``forward`` [m] ahead of and ``left`` [m] to the left of
        the ego centre."""
        cx, cy = self.ego_pixel
        ppm = self.pixels_per_metre
        return cx - left * ppm, cy - forward * ppm

    def fit(self, height: int, width: int) -> tuple[float, float, float]:
        """Scale and ego pixel for drawing this view into an image of another size.

        Returns ``(pixels_per_metre, col, row)``: the largest scale [px/m] at which the whole view
        rectangle fits into ``height`` x ``width`` px, centred; the ego centre at (col, row) [px].
        With the view's own size this is exactly :attr:`pixels_per_metre` and :attr:`ego_pixel`.
        """
        ppm = min(height / (self.ahead + self.behind), width / (2.0 * self.side))
        col = width / 2.0 - 0.5
        row = height / 2.0 - 0.5 + 0.5 * (self.ahead - self.behind) * ppm
        return ppm, col, row

    def radius(self, height: int | None = None, width: int | None = None) -> float:
        """Distance [m] from the ego centre to the farthest image corner (culling radius)."""
        h = self.height if height is None else height
        w = self.width if width is None else width
        ppm, col, row = self.fit(h, w)
        du = max(col + 0.5, w - 0.5 - col)
        dv = max(row + 0.5, h - 0.5 - row)
        return math.hypot(du, dv) / ppm


def world_to_pixel_matrix(
    x: float, y: float, yaw: float, pixels_per_metre: float, col: float, row: float
) -> NDArray[np.float64]:
    """The 2 x 3 affine matrix taking world points [m] to image pixels [px].

    The ego centre ``(x, y)`` [m] lands on ``(col, row)`` [px], its heading ``yaw`` [rad] points
    up. ``[col, row] = M[:, :2] @ [x, y] + M[:, 2]``.
    """
    c, s = math.cos(yaw), math.sin(yaw)
    p = pixels_per_metre
    a11, a12 = p * s, -p * c
    a21, a22 = -p * c, -p * s
    return np.array(
        [
            [a11, a12, col - a11 * x - a12 * y],
            [a21, a22, row - a21 * x - a22 * y],
        ],
        dtype=np.float64,
    )


DEFAULT_VIEW = ViewConfig()
"""The observation view of the driving tasks: 30 m ahead, 10 m behind, 20 m aside, 84 x 84 px
(0.476 m per pixel)."""

NAVIGATION_VIEW = ViewConfig(ahead=50.0, behind=10.0, side=30.0)
"""The navigation tasks' wider view (50 m ahead, 10 m behind, 30 m aside, 84 x 84 px,
0.714 m per pixel): a junction ahead comes into sight in time to follow an instruction."""
