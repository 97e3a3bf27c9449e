"""A painting from no image: a rectangular array of strokes (Haeberli's
rotoscoping starts so: "we generate a rectangular array of brush
locations, then add noise to their positions")."""

from __future__ import annotations

import math

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.limits import MAX_GRID_STROKES
from strokefmt.format.schema import Header, default_columns
from strokefmt.format.values import tidy_number


def grid(width: float, height: float, spacing: float, *, jitter: float = 0.0, seed: int = 0,
         size: float | None = None, color=(0.5, 0.5, 0.5, 1.0), direction: float = 0.0,
         shape: str = "circle", units: str = "px", ids: bool = False):
    """Strokes at the centres of square cells of side ``spacing``.

    Parameters
    ----------
    width, height : float
        Canvas size.
    spacing : float
        Distance between neighbouring strokes, canvas units.
    jitter : float
        Each stroke moves by up to ``jitter * spacing / 2`` along x and y
        (uniform); 1 lets it reach its cell's border.
    seed : int
    size : float, optional
        Stroke size; default ``1.5 * spacing``, so circles cover the canvas.
    color : 4 floats
    direction : float
    shape : str
        A brush name of the standard table.
    units : str
    ids : bool
        Add an ``id`` column numbering the strokes (for animation).

    Returns
    -------
    Painting
        Row by row from the top-left.
    """
    from strokefmt.format.painting import Painting

    for name, value in (("width", width), ("height", height), ("spacing", spacing)):
        if not math.isfinite(value) or value <= 0:
            raise StrokeError("usage", f"{name} must be > 0, not {value}")
    if not 0 <= jitter <= 10 or not math.isfinite(jitter):
        raise StrokeError("usage", f"jitter must be between 0 and 10, not {jitter}")
    nx, ny = math.ceil(width / spacing - 1e-9), math.ceil(height / spacing - 1e-9)
    if nx * ny > MAX_GRID_STROKES:
        raise StrokeError("usage", f"{nx} x {ny} strokes is too many; use a larger spacing")
    header = Header(columns=default_columns(("id",) if ids else ()), width=tidy_number(float(width)),
                    height=tidy_number(float(height)), units=units)
    header.validate()
    shape_index = header.brush_index(shape)
    yy, xx = np.divmod(np.arange(nx * ny, dtype=np.int64), nx)
    strokes = np.zeros(nx * ny, header.dtype)
    x = (xx + 0.5) * spacing
    y = (yy + 0.5) * spacing
    if jitter:
        rng = np.random.default_rng(seed)
        offsets = rng.uniform(-0.5, 0.5, (2, nx * ny)) * jitter * spacing
        x = x + offsets[0]
        y = y + offsets[1]
    strokes["x"], strokes["y"] = x, y
    for key, value in zip("rgba", color):
        strokes[key] = value
    strokes["size"] = 1.5 * spacing if size is None else size
    strokes["direction"] = direction
    strokes["shape"] = shape_index
    if ids:
        strokes["id"] = np.arange(nx * ny)
    return Painting(header, strokes)
