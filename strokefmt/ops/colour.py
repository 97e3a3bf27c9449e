"""Colour measures of strokes, in the header's colour space."""

from __future__ import annotations

import numpy as np


def luminance(r, g, b, colorspace: str = "srgb") -> np.ndarray:
    """Haeberli's luminance ``0.3 r + 0.59 g + 0.11 b``; ``L*`` in lab."""
    if colorspace == "lab":
        return np.asarray(r, np.float64)
    return 0.3 * np.asarray(r, np.float64) + 0.59 * np.asarray(g, np.float64) + 0.11 * np.asarray(b, np.float64)


def hue(r, g, b, colorspace: str = "srgb") -> np.ndarray:
    """Hue angle in degrees, [0, 360): HSV hue for RGB, ``atan2(b*, a*)`` in lab.

    Grey (no chroma) has hue 0.
    """
    r, g, b = (np.asarray(c, np.float64) for c in (r, g, b))
    if colorspace == "lab":
        return np.degrees(np.arctan2(b, g)) % 360.0
    mx = np.maximum(np.maximum(r, g), b)
    mn = np.minimum(np.minimum(r, g), b)
    c = mx - mn
    safe = np.where(c > 0, c, 1.0)
    h = np.where(mx == r, ((g - b) / safe) % 6.0,
                 np.where(mx == g, (b - r) / safe + 2.0, (r - g) / safe + 4.0))
    return np.where(c > 0, h * 60.0, 0.0) % 360.0


def colour_range(colorspace: str):
    """Valid ranges ``[(lo, hi)] * 3`` of the colour columns, or ``None`` per unbounded one."""
    if colorspace == "lab":
        return [(0.0, 100.0), (None, None), (None, None)]
    return [(0.0, 1.0)] * 3
