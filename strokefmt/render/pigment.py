"""Transparent pigment as optical density: how watercolour and ink glazes combine (strokefmt/render/media.py).

Kubelka and Munk's layer of pigment reflects R and passes T of the light; as its scattering goes to zero (a
transparent glaze: watercolour, dye) it reflects nothing and passes T = exp(-K d), and a stack of glazes over
white paper reflects the product of their transmittances, twice over (down and back).  Curtis et al.,
"Computer-Generated Watercolor" (SIGGRAPH 1997, section 4.5), compose glazes by this rule, a channel at a time
(their pigments have an absorption and a scattering for each of red, green and blue).  So a transparent medium
paints in optical density D = -ln(reflectance), one value a channel of linear light, where a glaze *adds* its
density (its colour's density over white, times its coverage and alpha) to what lies under it; the window is
turned back into colour once, when it is finished.  Yellow over blue is green (each takes away what the other
passes), and two passes of one ink are twice as dense as one, where "over" would give the ink's own colour.

A glaze at full strength over white paper is its own colour, exactly: the density of a colour is that of its
linear channels, each at least FLOOR (a channel of 0 would be an infinite density).
"""

from __future__ import annotations

import numpy as np

from strokefmt.format.colorspace import linear_to_srgb, srgb_to_linear

#: The least reflectance a channel is given (a density of 6.9 at most, the blackest ink).
FLOOR = 1e-3


def to_density(rgb, blend: str) -> np.ndarray:
    """Straight colours (..., 3) in the blending space ('linear' or 'srgb') as optical densities."""
    linear = np.asarray(rgb, np.float64) if blend == "linear" else srgb_to_linear(np.clip(rgb, 0, 1), np.float64)
    return -np.log(np.clip(linear, FLOOR, 1.0))


def wash_density(colour: np.ndarray, blend: str) -> np.ndarray:
    """The background wash (premultiplied RGBA in the blending space) as the paper's density (RGBA: density and
    alpha 1): a wash that is not opaque lies over white paper."""
    colour = np.asarray(colour, np.float64)
    straight = colour[:3] + (1.0 - colour[3])  # white is 1 in either space
    return np.concatenate([to_density(straight, blend), [1.0]]).astype(np.float32)


def finish_density(canvas: np.ndarray, blend: str) -> None:
    """Turn a window painted in density (h, w, 4; the alpha lane the paper's, 1) back into premultiplied colour
    in the blending space, in place, a block of rows at a time."""
    for r0 in range(0, canvas.shape[0], 256):
        block = canvas[r0:r0 + 256, :, :3]
        linear = np.exp(-np.maximum(block, 0.0))
        block[...] = linear if blend == "linear" else linear_to_srgb(linear)
        canvas[r0:r0 + 256, :, 3] = 1.0
