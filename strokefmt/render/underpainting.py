"""The ground a medium lays under a painting that covers its canvas: where the brush's ragged edges and dry tails
leave gaps between strokes, a painter's toned ground shows, not the bare wash.

Painters block a canvas in (an imprimatura, a toned ground) before the strokes that show: where the strokes'
ragged marks leave a gap, the colour under them is the painting's own, not the white of the canvas.  The ground
here is the painting itself rendered flat on a fixed grid of the canvas (GRID pixels on its longer side,
whatever the output's size, so every resolution lays the same ground), each pixel it leaves bare given the
colour of the nearest painted one, and blurred by BLUR of that side.  It is laid near where two strokes or more
cover the canvas (within NEAR_TWICE grid pixels), over the flat paint and over the gaps the flat paint leaves
that are narrower than about 2 CLOSE pixels (a closing of the painted region, the canvas's edges counting as
painted): so a stroke that covers alone among others, and a gap between strokes, show the ground, while a lone
stroke, or a stroke alone at the edge of a painting, keeps its ragged outline on the wash.  It is stretched over
the output as a ``--ground`` image is.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy import ndimage

#: The ground's grid (pixels on the canvas's longer side) and its blur, as a fraction of that side.
GRID, BLUR = 512, 0.004
#: Where the strokes cover twice or more: the coverage of all of them at alpha 1/2 is 3/4 or more.
TWICE = 0.74
#: How near (grid pixels) to a place covered twice the ground reaches, and the radius of the closing that lays
#: it over the flat paint's gaps (issue 34: on Haeberli's paintings, whose strokes overlap less than Tong's,
#: 0.8-0.9 % of an 8x render showed the wash where a stroke covered alone or the flat paint left a gap).
NEAR_TWICE, CLOSE = 4, 3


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
    painted = colour[..., 3] > 0.5
    sigma = BLUR * GRID
    filled = nearest_painted(colour, painted)
    soft = np.stack([ndimage.gaussian_filter(filled[..., k], sigma) for k in range(4)], axis=-1)
    straight = soft[..., :3] / np.maximum(soft[..., 3:], 1e-6)
    cover = ground_extent(painted, twice) * options.medium.ground
    return np.dstack([np.clip(straight, 0, None) * cover[..., None], cover]).astype(np.float32)


def nearest_painted(colour: np.ndarray, painted: np.ndarray) -> np.ndarray:
    """``colour`` (premultiplied) with each pixel outside ``painted`` given the colour of the nearest inside it."""
    if painted.all() or not painted.any():
        return colour
    _, (iy, ix) = ndimage.distance_transform_edt(~painted, return_indices=True)
    return colour[iy, ix]


def ground_extent(painted: np.ndarray, twice: np.ndarray) -> np.ndarray:
    """Where the ground lies (bool): within NEAR_TWICE of ``twice`` (less its slivers a pixel or two wide, where
    two lone strokes' edges only touch), over ``painted`` closed by a disc of radius CLOSE (the canvas's edges
    counting as painted)."""
    pad = CLOSE + 1  # (the closing's own edge effects stay in the padding)
    closed = ndimage.binary_closing(np.pad(painted, pad, constant_values=True), _disc(CLOSE))[pad:-pad, pad:-pad]
    near = ndimage.binary_dilation(ndimage.binary_erosion(twice, iterations=1), _disc(NEAR_TWICE))
    return closed & near


def _disc(radius: int) -> np.ndarray:
    y, x = np.mgrid[-radius:radius + 1, -radius:radius + 1]
    return x * x + y * y <= radius * radius + radius


def ground_sampler(ground: np.ndarray, width: int, height: int) -> "GroundSampler":
    """``ground`` (premultiplied, in the blending space) stretched over a ``width`` x ``height`` output, as
    compose's ``--ground`` sampler stretches its image."""
    return GroundSampler(np.ascontiguousarray(ground, np.float32), width, height)


class GroundSampler:
    """The ground of :func:`ground_sampler`: called with a window (row0, col0, rows, cols), its pixels; with
    :meth:`over`, laid over a canvas window in place, in one compiled pass (the same floats as laying the
    called pixels over it with numpy: ``canvas *= 1 - g[..., 3:]; canvas += g``)."""

    def __init__(self, ground: np.ndarray, width: int, height: int):
        self.ground, self.width, self.height = ground, width, height

    def _places(self, row0: int, col0: int, rows: int, cols: int):
        gh, gw = self.ground.shape[:2]
        ys = (np.arange(row0, row0 + rows) + 0.5) * gh / self.height - 0.5
        xs = (np.arange(col0, col0 + cols) + 0.5) * gw / self.width - 0.5
        return np.clip(ys, 0, gh - 1), np.clip(xs, 0, gw - 1)

    def __call__(self, row0: int, col0: int, rows: int, cols: int) -> np.ndarray:
        from strokefmt.imaging.sampling import sample_grid
        return sample_grid(self.ground, *self._places(row0, col0, rows, cols))

    def over(self, canvas: np.ndarray, row0: int, col0: int) -> None:
        """Lay the ground over ``canvas`` (a C-contiguous (rows, cols, 4) float32 window at row0, col0)."""
        from strokefmt.kernels import _native, threads
        rows, cols = canvas.shape[:2]
        ys, xs = self._places(row0, col0, rows, cols)
        gh, gw = self.ground.shape[:2]
        _native.ground_over(self.ground, gh, gw, np.ascontiguousarray(ys), np.ascontiguousarray(xs), canvas, rows,
                            cols, threads())
