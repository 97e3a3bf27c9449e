"""Im2Oil's stroke search: from each anchor, straight along the edge tangent flow both ways while the colour
stays within the thresholds of the anchor's (hue and value in HSV), and across it the same way for the width;
then sizes clipped to what the anchor's sampling rate allows.

References
----------
Tong et al., "Im2Oil", ACM MM 2022, section 3.2 (stroke search); Im2Oil's FindPath_V7 and Search_Stroke.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Im2Oil's thresholds in OpenCV's HSV (hue 0..180, value 0..255): (30, None, 15), here in 0..1 units.
HUE_THRESHOLD = 30 / 180
VALUE_THRESHOLD = 15 / 255
#: max length over max width (Im2Oil's ratio).
RATIO = 3.0


@dataclass
class Limits:
    """The stroke sizes fineness P allows (pixels): Im2Oil's auto parameters.

    References
    ----------
    Tong et al., "Im2Oil: Stroke-Based Oil Painting Rendering with Linearly Controllable Fineness Via Adaptive
    Sampling", ACM MM 2022, section 3.2.
    """

    min_width: float
    max_width: float
    min_length: float
    max_length: int

    @classmethod
    def for_fineness(cls, fineness: float) -> "Limits":
        p_max = 1.0 / fineness
        p_min = p_max / 100.0
        max_width = np.sqrt(1 / p_min)
        min_width = max(np.sqrt(1 / p_max) - 1, 1.0)
        return cls(min_width, max_width, RATIO * min_width, int(RATIO * max_width))


def _matches(hsv0: np.ndarray, hsv: np.ndarray) -> np.ndarray:
    """Im2Oil's colour condition: hue within the threshold (circularly) and value within its threshold."""
    dh = np.abs(hsv[:, 0] - hsv0[:, 0])
    dh = np.minimum(dh, 1.0 - dh)
    return (dh <= HUE_THRESHOLD) & (np.abs(hsv[:, 2] - hsv0[:, 2]) <= VALUE_THRESHOLD)


def reach(hsv: np.ndarray, x: np.ndarray, y: np.ndarray, dx: np.ndarray, dy: np.ndarray, least: float,
          most: int) -> np.ndarray:
    """How many unit steps each anchor (x, y) can take along (dx, dy) (pixels): the first ``least`` always,
    then while the pixel stepped on matches the anchor's colour, at most ``most``; never off the image.

    References
    ----------
    Tong et al., "Im2Oil: Stroke-Based Oil Painting Rendering with Linearly Controllable Fineness Via Adaptive
    Sampling", ACM MM 2022, section 3.2.
    """
    h, w = hsv.shape[:2]
    ix, iy = np.clip(np.rint(x), 0, w - 1).astype(np.int64), np.clip(np.rint(y), 0, h - 1).astype(np.int64)
    hsv0 = hsv[iy, ix]
    steps = np.zeros(len(x), np.int64)
    alive = np.ones(len(x), bool)
    for k in range(1, most + 1):
        px, py = np.rint(x + k * dx), np.rint(y + k * dy)
        alive &= (px >= 0) & (px <= w - 1) & (py >= 0) & (py <= h - 1)
        if not alive.any():
            break
        idx = np.flatnonzero(alive)
        ok = k <= least
        if not ok:
            ok = _matches(hsv0[idx], hsv[py[idx].astype(np.int64), px[idx].astype(np.int64)])
            alive[idx[~ok]] = False
        steps[alive] = k
    return steps


def search(hsv: np.ndarray, density: np.ndarray, points: np.ndarray, theta: np.ndarray, limits: Limits,
           rng: np.random.Generator) -> dict:
    """Each anchor's stroke: its centre, length and width (pixels), direction (degrees counter-clockwise as
    displayed) and importance (area, the drawing order), Im2Oil's Search_Stroke.

    The length is searched along ``theta``, the width across it; each is then clipped to [min, what the
    anchor's sampling rate leaves it]: a width of at most 1 / sqrt(density), a length of RATIO times that.

    References
    ----------
    Tong et al., "Im2Oil: Stroke-Based Oil Painting Rendering with Linearly Controllable Fineness Via Adaptive
    Sampling", ACM MM 2022, section 3.2.
    """
    h, w = density.shape
    x = np.clip(np.rint(points[:, 0]), 0, w - 1)
    y = np.clip(np.rint(points[:, 1]), 0, h - 1)
    rad = np.radians(theta)
    tx, ty = np.cos(rad), -np.sin(rad)  # along, in pixels (y down)
    nx, ny = -ty, tx                     # across
    local = np.sqrt(1.0 / density[y.astype(np.int64), x.astype(np.int64)])
    lengths = [reach(hsv, x, y, sx * tx, sx * ty, limits.min_length, limits.max_length) for sx in (1, -1)]
    widths = [reach(hsv, x, y, sx * nx, sx * ny, limits.min_width, int(limits.max_width)) for sx in (1, -1)]
    l_pos, l_neg = (np.clip(v, limits.min_length, RATIO * local) for v in lengths)
    w_pos, w_neg = (np.clip(v, limits.min_width, local) for v in widths)
    cx = x + (l_pos - l_neg) / 2 * tx + (w_pos - w_neg) / 2 * nx
    cy = y + (l_pos - l_neg) / 2 * ty + (w_pos - w_neg) / 2 * ny
    length, width = l_pos + l_neg + 1, w_pos + w_neg + 1
    importance = width * length + rng.standard_normal(len(x)) / 100
    return {"x": cx, "y": cy, "length": length, "width": width, "direction": np.asarray(theta, np.float64),
            "anchor_x": x, "anchor_y": y, "importance": importance}
