"""Colours of the top-down images: grayscale values for observations, RGB for frames.

The grayscale values are spread so that every class the agent must tell apart differs from its
neighbours by at least 50 levels: off-road 0 < obstacle 50 < road 100 < vehicle 150 < ego 210
< marking 255. A traffic light's stop line (drawn on the road, never under a vehicle class)
takes a level between them, at least 25 from every other: red 25, yellow 75, green 125.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["GRAY", "RGB", "GrayPalette", "RgbPalette"]

Rgb = tuple[int, int, int]


@dataclass(frozen=True)
class GrayPalette:
    """Grayscale values [0, 255] of the observation image."""

    off_road: int = 0
    road: int = 100
    marking: int = 255
    vehicle: int = 150
    obstacle: int = 50
    ego: int = 210
    signal_red: int = 25
    signal_yellow: int = 75
    signal_green: int = 125

    def signals(self) -> dict[str, int]:
        """Stop-line colour name -> grayscale value."""
        return {"red": self.signal_red, "yellow": self.signal_yellow, "green": self.signal_green}


@dataclass(frozen=True)
class RgbPalette:
    """RGB colours [0, 255] of the frames for people and videos."""

    off_road: Rgb = (92, 122, 76)
    road: Rgb = (74, 74, 78)
    raised_road: Rgb = (96, 96, 102)
    junction: Rgb = (82, 82, 86)
    marking: Rgb = (238, 238, 238)
    rail: Rgb = (24, 24, 24)
    vehicle: Rgb = (52, 112, 220)
    obstacle: Rgb = (242, 150, 24)
    ego: Rgb = (224, 36, 36)
    front: Rgb = (250, 250, 250)
    outline: Rgb = (16, 16, 16)
    route: Rgb = (64, 220, 255)
    target: Rgb = (255, 224, 0)
    signal_red: Rgb = (255, 40, 60)
    signal_yellow: Rgb = (255, 190, 0)
    signal_green: Rgb = (40, 210, 90)

    def signals(self) -> dict[str, Rgb]:
        """Stop-line colour name -> RGB."""
        return {"red": self.signal_red, "yellow": self.signal_yellow, "green": self.signal_green}


GRAY = GrayPalette()
RGB = RgbPalette()
