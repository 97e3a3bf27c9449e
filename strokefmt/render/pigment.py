"""Pigment that mixes as paint does: the spaces a medium paints its canvas in (strokefmt/render/media.py).

Flat colour and oil paint composite "over" on colour; two kinds of pigment do otherwise, after Kubelka and Munk's
theory of a layer of pigment that absorbs (K) and scatters (S) light, a channel of linear light at a time, as
Curtis et al., "Computer-Generated Watercolor" (SIGGRAPH 1997, section 4.5) give their pigments:

- **'density'**, transparent glazes (watercolour, ink): as a layer's scattering goes to zero it passes
  T = exp(-K d) of the light and reflects none, and glazes over white paper reflect the product of their
  transmittances.  The canvas holds optical density D = -ln(reflectance); a glaze *adds* its density (its colour's
  over white, times its coverage and alpha), so yellow over blue is green (each takes away what the other
  passes), glazes commute, and two passes of one ink are twice as dense as one.
- **'ks'**, opaque paint mixed (oil's ``mix=pigment``): a mixture's K/S is the mixture of its pigments' K/S by
  their concentrations (Duncan's rule), and an opaque layer reflects R = 1 + K/S - sqrt((K/S)^2 + 2 K/S).  The
  canvas holds K/S, where "over" at alpha a is exactly the mixture of a parts of the stroke's paint, so blue and
  yellow paint mix to green where "over" gives grey-olive.

Each space turns a straight colour into its values (:func:`into`) and its values back into colour when a window
is finished (:func:`finish`); a colour at full strength over white is itself, exactly, for a channel of at
least FLOOR (a channel of 0 would be an infinite density).  The cost is the conversion of the strokes' colours
once and of each window's pixels once (an exponential or a square root a channel): the strokes are drawn as
before.  Three channels stand in for a spectrum; a spectral model (Sochorova and Jamriska's Mixbox keeps 7
values a pixel) would need a canvas of more channels than the kernels' four.
"""

from __future__ import annotations

import numpy as np

from strokefmt.format.colorspace import linear_to_srgb, srgb_to_linear

#: The least reflectance a channel is given (a density of 6.9 at most, the blackest ink).
FLOOR = 1e-3
#: The spaces beside colour.
SPACES = ("density", "ks")


def _linear(rgb, blend: str) -> np.ndarray:
    rgb = np.asarray(rgb, np.float64)
    linear = rgb if blend == "linear" else srgb_to_linear(np.clip(rgb, 0, 1), np.float64)
    return np.clip(linear, FLOOR, 1.0)


def into(space: str, rgb, blend: str) -> np.ndarray:
    """Straight colours (..., 3) in the blending space ('linear' or 'srgb') as the values of ``space``."""
    reflectance = _linear(rgb, blend)
    if space == "density":
        return -np.log(reflectance)
    return (1.0 - reflectance) ** 2 / (2.0 * reflectance)


def out_of(space: str, values, blend: str) -> np.ndarray:
    """The values of ``space`` (..., 3) as colours in the blending space (:func:`into` undone)."""
    values = np.maximum(values, 0.0)
    linear = np.exp(-values) if space == "density" else 1.0 + values - np.sqrt(values * values + 2.0 * values)
    return linear if blend == "linear" else linear_to_srgb(linear)


def paper_in(space: str, colour: np.ndarray, asked: bool, blend: str) -> np.ndarray:
    """What lies under the first stroke, in ``space`` (RGBA, opaque): for transparent glazes ('density') white
    paper, unless a background was ``asked`` for (--background: a toned paper); the painting's own background is
    the canvas a painter for opaque paint covered (Image Painter's is black), which would show through every
    wash.  Else the background wash (premultiplied RGBA in the blending space), over white where it is not
    opaque."""
    colour = np.asarray(colour, np.float64)
    if space == "density" and not asked:
        colour = np.ones(4)
    straight = colour[:3] + (1.0 - colour[3])  # white is 1 in either blending space
    return np.concatenate([into(space, straight, blend), [1.0]]).astype(np.float32)


def ground_in(space: str, ground, blend: str):
    """A ground sampler (render/compose.py) giving its window (premultiplied) in ``space``: laid "over" the wash by
    its alpha, as strokes of paint are."""
    def window(row0, col0, rows, cols):
        g = ground(row0, col0, rows, cols)
        alpha = g[..., 3:4]
        out = np.empty_like(g)
        out[..., :3] = into(space, g[..., :3] / np.maximum(alpha, 1e-12), blend) * alpha
        out[..., 3:] = alpha
        return out
    return window


def finish(canvas: np.ndarray, space: str, blend: str) -> None:
    """Turn a window painted in ``space`` (h, w, 4; the alpha lane the paper's) back into premultiplied colour in
    the blending space, in place, a block of rows at a time."""
    for r0 in range(0, canvas.shape[0], 256):
        block = canvas[r0:r0 + 256]
        block[..., :3] = out_of(space, block[..., :3], blend) * block[..., 3:4]
