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
    """The ground (h, w, 4: premultiplied, in the blending space) that ``options.medium`` lays under
    ``painting``, or None when nothing covers the canvas twice."""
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
    soft = np.stack([ndimage.gaussian_filter(colour[..., k], sigma) for k in range(4)], axis=-1)
    straight = soft[..., :3] / np.maximum(soft[..., 3:], 1e-6)
    cover = (ndimage.binary_erosion(twice, iterations=1) & (colour[..., 3] > 0.5)) * options.medium.ground
    return np.dstack([np.clip(straight, 0, None) * cover[..., None], cover]).astype(np.float32)


def ground_sampler(ground: np.ndarray, width: int, height: int):
    """A function giving ``ground`` (premultiplied, in the blending space) stretched over a ``width`` x
    ``height`` output, for a window (row0, col0, rows, cols), as compose's ``--ground`` sampler does."""
    from strokefmt.imaging.sampling import sample_grid
    gh, gw = ground.shape[:2]

    def window(row0, col0, rows, cols):
        ys = (np.arange(row0, row0 + rows) + 0.5) * gh / height - 0.5
        xs = (np.arange(col0, col0 + cols) + 0.5) * gw / width - 0.5
        return sample_grid(ground, np.clip(ys, 0, gh - 1), np.clip(xs, 0, gw - 1)).astype(np.float32, copy=False)
    return window
