"""The ground a medium lays under a painting that covers its canvas: where the brush's ragged edges and dry tails
leave gaps between strokes, a painter's toned ground shows, not the bare wash.

Painters block a canvas in (an imprimatura, a toned ground) before the strokes that show: where two strokes'
ragged marks both leave a gap, the colour under them is the painting's own, not the white of the canvas.  The
ground here is the painting itself rendered flat on a fixed grid of the canvas (GRID pixels on its longer side,
whatever the output's size, so every resolution lays the same ground), blurred by BLUR of that side, and laid
only where two strokes or more cover the canvas: a lone stroke, or a stroke alone at the edge of a painting, keeps
its ragged outline on the wash.  It is stretched over the output as a ``--ground`` image is.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy import ndimage

#: The ground's grid (pixels on the canvas's longer side) and its blur, as a fraction of that side.
GRID, BLUR = 512, 0.004
#: Where the strokes cover twice or more: the coverage of all of them at alpha 1/2 is 3/4 or more.
TWICE = 0.74


def underpainting(painting, options) -> np.ndarray | None:
    """The ground (h, w, 4: straight sRGB colour and alpha, 0..1) that ``options.medium`` lays under
    ``painting``, or None when nothing covers the canvas twice."""
    from strokefmt.format.colorspace import linear_to_srgb
    from strokefmt.render.compose import render

    header = painting.header
    scale = GRID / max(header.width, header.height)
    gw, gh = max(1, round(header.width * scale)), max(1, round(header.height * scale))
    flat = replace(options, medium=None, ground=None, background=(0.0, 0.0, 0.0, 0.0))
    colour = render(painting, gw, gh, flat)
    strokes = painting.strokes.copy()
    strokes["a"] = 0.5
    twice = render(type(painting)(header, strokes), gw, gh, flat)[..., 3] >= TWICE
    if not twice.any():
        return None
    sigma = BLUR * GRID
    alpha = colour[..., 3]
    soft = np.stack([ndimage.gaussian_filter(colour[..., k], sigma) for k in range(4)], axis=-1)
    straight = soft[..., :3] / np.maximum(soft[..., 3:], 1e-6)
    if options.blend == "linear":
        straight = linear_to_srgb(np.clip(straight, 0, 1))
    cover = ndimage.binary_erosion(twice, iterations=1) & (alpha > 0.5)
    return np.dstack([np.clip(straight, 0, 1), cover.astype(np.float32) * options.medium.ground]).astype(np.float32)

