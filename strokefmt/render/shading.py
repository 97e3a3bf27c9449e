"""Shading modes of a stroke (the ``shade`` column), after Kasao and Miyata 4.4.

=====  ===========  ==========================================================
value  name         what it does (u, v: the pixel's place along and across the
                    stroke, -1..1; h: its height above the stroke's centre as
                    displayed, -1..1)
=====  ===========  ==========================================================
0      flat         the stroke's colour
1      rim          "pixel brightness is raised gradually as we move toward the
                    boundary of the region" (Van Gogh, 4.4.1): towards white by
                    0.5 rho^2, rho = the normalized distance from the centre
2      relief       "the upper part of the region is highlighted and the lower
                    part is shaded" (4.4.1): towards white by 0.35 h above the
                    centre, towards black by 0.35 |h| below
3      fade         "a color is faded into white according to the length of the
                    stroke" (Renoir, 4.4.2): towards white by 0.6 t along the
                    stroke, t = (u + 1) / 2 from its start to its end
4      line         "the center lines of segments are drawn with deep colors,
                    and their neighbors are painted with light colors" (Dufy,
                    4.4.3): 0.6 x the colour on the axis, towards white by 0.3 at
                    the edges, blended by |v|
=====  ===========  ==========================================================

Shading works in the blending space (linear light by default), on the
stroke's straight colour; alpha is untouched.  A path stroke (spec 1.7) is
shaded by its first record's mode, u along the whole path, v across its width
and h the height above its centre line (render/path_strokes.py, kernels/csrc/paths.c).  Every move towards white is
scaled by the colour's largest channel over MID_GREY (capped at 1): from
mid-grey up a colour lightens as the table says, a darker one in proportion
to its own light, so a dark one barely (dark stays dark: unscaled, the
rims of a black uniform turned light grey, L* 40 where the photo had 7).
"""

from __future__ import annotations

import numpy as np

FLAT, RIM, RELIEF, FADE, LINE = range(5)
#: Mid-grey in linear light (L* 50): colours at least this light are shaded in full.
MID_GREY = 0.18
NAMES = ("flat", "rim", "relief", "fade", "line")


def shade(rgb: np.ndarray, mode: np.ndarray, u, v, h) -> np.ndarray:
    """Shaded colours (..., 3) of pixels with stroke colours ``rgb`` (..., 3)."""
    rgb = np.asarray(rgb, np.float32)
    mode = np.asarray(mode)
    out = rgb.copy()
    u, v, h = (np.clip(np.asarray(x, np.float32), -1, 1)[..., None] for x in (u, v, h))
    white = (1.0 - rgb) * np.clip(rgb.max(axis=-1, keepdims=True) / MID_GREY, 0.0, 1.0)
    m = mode[..., None] if mode.ndim else mode
    rho2 = np.minimum(u * u + v * v, 1.0)
    out = np.where(m == RIM, rgb + white * 0.5 * rho2, out)
    relief = np.where(h > 0, rgb + white * 0.35 * h, rgb * (1 + 0.35 * h))
    out = np.where(m == RELIEF, relief, out)
    out = np.where(m == FADE, rgb + white * 0.6 * (u + 1) / 2, out)
    s = np.abs(v)
    out = np.where(m == LINE, (rgb * 0.6) * (1 - s) + (rgb + white * 0.3) * s, out)
    return out.astype(np.float32)
