"""Hertzmann's strokes as records: colour jitter, and one record a control point (format 1.2 paths).

References
----------
Hertzmann, "Painterly Rendering with Curved Brush Strokes of Multiple Sizes", SIGGRAPH 1998, section 3.3
(the jitter parameters) and 2.2 (a stroke's control points, drawn as a spline of the brush's radius).
"""

from __future__ import annotations

import numpy as np
from skimage.color import hsv2rgb, rgb2hsv

from strokefmt.methods.hertzmann.styles import Style


def jittered_colours(colour: np.ndarray, style: Style, rng) -> np.ndarray:
    """Stroke colours (n, 3, sRGB 0..1) with the style's random jitter: uniform within +-j/2 in hue (turns),
    saturation and value, then in red, green and blue; clipped to 0..1.

    References
    ----------
    Hertzmann, "Painterly Rendering with Curved Brush Strokes of Multiple Sizes", SIGGRAPH 1998, section 3.3 (jitter).
    """
    n = len(colour)
    out = np.clip(colour, 0, 1)
    hsv_jitter = np.array([style.jitter_hue, style.jitter_saturation, style.jitter_value])
    if n and hsv_jitter.any():
        hsv = rgb2hsv(out[None])[0] + (rng.random((n, 3)) - 0.5) * hsv_jitter
        hsv[:, 0] %= 1.0
        out = hsv2rgb(np.clip(hsv, 0, 1)[None])[0]
    rgb_jitter = np.array([style.jitter_red, style.jitter_green, style.jitter_blue])
    if n and rgb_jitter.any():
        out = out + (rng.random((n, 3)) - 0.5) * rgb_jitter
    return np.clip(out, 0, 1)


def layer_records(header, points, count, colour, radius: float, opacity: float, layer: int) -> np.ndarray:
    """The records of one layer's strokes: stroke k's control points ``points[k, :count[k]]``, each a record
    (vertex 0, 1, ...) of the stroke's colour, the brush's diameter, and the direction of the path there.

    References
    ----------
    Hertzmann, "Painterly Rendering with Curved Brush Strokes of Multiple Sizes", SIGGRAPH 1998,
    section 2.2: a stroke is a spline through its control points, of the brush's radius.
    """
    n = len(count)
    total = int(count.sum())
    rec = np.zeros(total, header.dtype)
    stroke = np.repeat(np.arange(n), count)
    vertex = np.arange(total) - np.repeat(np.cumsum(count) - count, count)
    xy = points[stroke, vertex]
    rec["x"], rec["y"] = xy[:, 0], xy[:, 1]
    rec["vertex"] = vertex
    rec["layer"] = layer
    rec["r"], rec["g"], rec["b"] = colour[stroke].T
    rec["a"] = opacity
    rec["size"] = 2 * radius
    rec["shape"] = header.brush_index("circle")
    # the direction at a point: towards the next point (the last point: from the one before)
    step = np.zeros((total, 2))
    has_next = vertex + 1 < count[stroke]
    step[has_next] = points[stroke[has_next], vertex[has_next] + 1] - xy[has_next]
    back = ~has_next & (vertex > 0)
    step[back] = xy[back] - points[stroke[back], vertex[back] - 1]
    rec["direction"] = np.degrees(np.arctan2(-step[:, 1], step[:, 0]))
    return rec
