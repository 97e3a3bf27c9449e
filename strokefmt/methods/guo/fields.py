"""Direction fields applied to any painting's strokes (strokes-field): the tangents of key curves interpolated
by radial basis functions, or a field synthesized over the canvas from an example painting's brush directions.
"""

from __future__ import annotations

import numpy as np

from strokefmt.format.limits import MAX_IMAGE_PIXELS
from strokefmt.methods.guo import direction as fields


def directions_from_curves(painting, curves_path: str) -> None:
    """Set every stroke's direction from the key curves in ``curves_path`` (text polylines or SVG paths).

    References
    ----------
    Guo et al., "Example based painting generation", 2006, section 4.1 (key curves, RBF interpolation).
    """
    from strokefmt.methods.guo.curves import check_inside, read_curves, sample_curves

    s, h = painting.strokes, painting.header
    curves = read_curves(curves_path)
    check_inside(curves, h.width, h.height, curves_path)
    points, angles = sample_curves(curves, max(float(np.hypot(h.width, h.height)) / 200, 1e-6))
    s["direction"] = fields.rbf_field(points, angles, _positions(s))


def directions_from_example(painting, example_path: str, *, rect=None, cell: int = 16, seed: int = 0) -> None:
    """Set every stroke's direction from a field synthesized from the example painting's directions, measured
    by the compass operator on ``rect`` (x, y, w, h in its pixels; default a square in its middle).

    References
    ----------
    Guo et al., "Example based painting generation", 2006, section 4.2 (direction synthesis).
    """
    from strokefmt.imaging.imageio import load_image
    from strokefmt.imaging.lab import image_lab

    s, h = painting.strokes, painting.header
    img = load_image(example_path, MAX_IMAGE_PIXELS)[..., :3]
    eh, ew = img.shape[:2]
    if rect is None:
        side = min(10 * cell, eh, ew)
        rect = ((ew - side) // 2, (eh - side) // 2, side, side)
    angles, _ = fields.compass(image_lab(img), rect, cell)
    # the canvas in cells of the example's pixels, one canvas unit one pixel
    rows = max(1, int(np.ceil(h.height / cell)))
    cols = max(1, int(np.ceil(h.width / cell)))
    grid = fields.synthesize(angles, rows, cols, seed=seed)
    s["direction"] = fields.idw(grid, (0.0, 0.0), cell, _positions(s))


def _positions(strokes) -> np.ndarray:
    return np.column_stack([strokes["x"], strokes["y"]]).astype(np.float64)
