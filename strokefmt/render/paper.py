"""The paper's grain, fixed to the canvas (csrc/paper.c is its compiled twin): watercolour granulates in it and
pastel catches on it (strokefmt/render/media.py).

Equal-strength octaves of a value noise in the canvas's own coordinates (a fraction of its longer side), from
COARSE cells across that side (a cold-pressed sheet's tooth, 3 mm on 50 cm) to 2^(OCTAVES-1) times as many;
each octave fades out as its cells come under three pixels, so a print shows the same grain at every size
(the finest octaves that show are of one strength: a high-pass of a few pixels finds the same texture at 4x as
at 16x) and a small render does not alias: its grain is a large one's, averaged.  Each octave spreads by SPREAD
about 0.5, and the sum is clipped to [0, 1]: 1 a peak of the tooth, 0 a valley.
"""

from __future__ import annotations

import numpy as np

from strokefmt.render.media import SALT_PAPER, _step, noise2

#: Cells across the canvas's longer side in the coarsest octave, the octaves, each octave's spread about 0.5.
COARSE, OCTAVES, SPREAD = 64.0, 8, 0.25


def grain(rows: int, cols: int, origin, side: float, *, compiled: bool = True) -> np.ndarray:
    """The grain (rows, cols) float32 over a window whose first pixel is ``origin`` (column, row) of an image
    whose canvas's longer side is ``side`` pixels; by the kernel when it is built, else by :func:`grain_numpy`."""
    out = np.empty((rows, cols), np.float32)
    if compiled:
        try:
            from strokefmt.kernels import _native, threads
        except ImportError:
            compiled = False
    if compiled:
        _native.paper(out, rows, cols, float(origin[0]), float(origin[1]), float(side), threads())
        return out
    for r0 in range(0, rows, 64):  # a block of rows at a time: memory bounded by it
        out[r0:r0 + 64] = grain_numpy(min(64, rows - r0), cols, (origin[0], origin[1] + r0), side)
    return out


def grain_numpy(rows: int, cols: int, origin, side: float) -> np.ndarray:
    """csrc/paper.c, paper_at, over a window."""
    side = max(float(side), 1.0)
    columns = (origin[0] + np.arange(cols) + 0.5)[None, :]
    y = ((origin[1] + np.arange(rows) + 0.5) / side)[:, None]
    total, cells = np.zeros((rows, cols)), COARSE
    for k in range(OCTAVES):
        weight = float(_step(1.5, 3.0, side / cells))
        if weight <= 0.0:
            break
        total += weight * (2.0 * noise2(np.uint32(SALT_PAPER + k), columns * (cells / side), y * cells) - 1.0)
        cells *= 2.0
    return np.clip(0.5 + SPREAD * total, 0.0, 1.0).astype(np.float32)
