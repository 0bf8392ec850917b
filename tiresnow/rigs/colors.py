"""How a run's grains are coloured: one colour map, quantity, unit and fixed range per ``color_by``,
shared by the recording (:mod:`tiresnow.rigs.recording`) and the last-frame picture
(:mod:`tiresnow.rigs.snapshot`), so a colour means the same value in both.

``color_by="displacement_z"``: ``z - z_ref`` (m), map ``coolwarm`` (blue = down, red = up), default
range ``[-0.05, +0.05]`` m. ``color_by="speed"``: ``|v|`` (m/s), map ``viridis``, default range
``[0, 0.5]`` m/s. Values outside the range are clipped to the end colours.
"""

from __future__ import annotations

from typing import Literal

import numpy as np

__all__ = ["ColorBy", "DEFAULT_COLOR_RANGES", "COLORMAPS", "UNITS", "DESCRIPTIONS", "colormap_lut"]

ColorBy = Literal["displacement_z", "speed"]

DEFAULT_COLOR_RANGES: dict[str, tuple[float, float]] = {
    "displacement_z": (-0.05, 0.05),  # m
    "speed": (0.0, 0.5),  # m/s
}
"""Default colour-map range per ``color_by`` quantity (SI units)."""

COLORMAPS = {"displacement_z": "coolwarm", "speed": "viridis"}
UNITS = {"displacement_z": "m", "speed": "m/s"}
DESCRIPTIONS = {
    "displacement_z": "vertical displacement z - z_ref",
    "speed": "speed |v|",
}
LUT_SIZE = 256


def colormap_lut(name: str) -> np.ndarray:
    """``(256, 4)`` uint8 RGBA lookup table of a matplotlib colour map."""
    from matplotlib import colormaps

    return np.asarray(colormaps[name](np.linspace(0.0, 1.0, LUT_SIZE), bytes=True), dtype=np.uint8)
