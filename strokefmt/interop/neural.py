"""Learning to Paint's strokes (Huang, Heng and Zhou, ICCV 2019) as path strokes.

Its actor paints with quadratic Bezier strokes of 13 numbers in 0..1 (``baseline/Renderer/stroke_gen.py``
``draw`` and ``baseline/test.py`` ``decode``): x0, y0, x1, y1, x2, y2, z0, z2, w0, w2, then the colour.  In its
renderer x is the row and y the column (``cv2.circle(canvas, (y, x), ...)``); the middle control point is
x0 + (x2 - x0) x1, y0 + (y2 - y0) y1, inside the box of the ends; the radius goes from z0 to z2 as
1 + z width / 2 pixels of a canvas twice the width, so z width / 4 (+ half a pixel) of the output's; the
stroke's opacity goes from w0 to w2; the colour is in the canvas's channel order, BGR as OpenCV reads the
target.  A file holds the actions of one canvas (``--divide 1``), a stroke a row, in the order painted: a
``.npy`` array of shape (n, 13), or text with 13 numbers a line.
"""

from __future__ import annotations

import io

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.interop import shapes

COLUMNS = 13
MAX_STROKES = 1_000_000
#: The width Learning to Paint's renderer draws at; its radius formula's half pixel is of this width.
RENDER_WIDTH = 128


def read_actions(data: bytes, name: str) -> np.ndarray:
    """The (n, 13) actions of a ``.npy`` file or of text, checked: finite, in 0..1 (a little beyond is
    clipped), the size the file pays for."""
    if data[:6] == b"\x93NUMPY":
        f = io.BytesIO(data)
        major, _ = np.lib.format.read_magic(f)
        read_header = np.lib.format.read_array_header_1_0 if major == 1 else np.lib.format.read_array_header_2_0
        try:
            shape, fortran, dtype = read_header(f)
        except ValueError as exc:
            raise StrokeError("syntax", f"not a .npy array: {exc}", name) from None
        if len(shape) != 2 or shape[1] != COLUMNS or dtype.kind != "f" or shape[0] > MAX_STROKES:
            raise StrokeError("value", f"an array of shape (n, {COLUMNS}) floats is needed, not {shape} {dtype}",
                              name)
        if len(data) - f.tell() < shape[0] * COLUMNS * dtype.itemsize:
            raise StrokeError("corrupt", "the array is shorter than its header says", name)
        actions = np.load(io.BytesIO(data), allow_pickle=False)
    else:
        try:
            rows = [[float(v) for v in line.replace(",", " ").split()] for line in data.decode("utf-8").splitlines()
                    if line.strip() and not line.lstrip().startswith("#")]
        except (UnicodeDecodeError, ValueError) as exc:
            raise StrokeError("syntax", f"not a list of numbers: {exc}", name) from None
        bad = next((i for i, r in enumerate(rows) if len(r) != COLUMNS), None)
        if bad is not None:
            raise StrokeError("value", f"stroke {bad}: {len(rows[bad])} numbers, not {COLUMNS}", name)
        if len(rows) > MAX_STROKES:
            raise StrokeError("limit", f"more than {MAX_STROKES} strokes", name)
        actions = np.array(rows, np.float64).reshape(-1, COLUMNS)
    if not np.isfinite(actions).all():
        raise StrokeError("value", "the actions must be finite numbers", name)
    return np.clip(actions.astype(np.float64), 0, 1)


def learning_to_paint(actions: np.ndarray, width: float, height: float, *, bgr: bool = True):
    """The painting of Learning to Paint's ``actions`` on a ``width`` x ``height`` canvas: each stroke a path
    stroke through five points of its Bezier, its width and opacity interpolated from end to end."""
    records = []
    for x0, y0, x1, y1, x2, y2, z0, z2, w0, w2, *colour in actions:
        mid_row, mid_col = x0 + (x2 - x0) * x1, y0 + (y2 - y0) * y1
        ends = [(y0 * width, x0 * height), (mid_col * width, mid_row * height), (y2 * width, x2 * height)]
        b, g, r = colour if bgr else colour[::-1]
        run = shapes.quadratic(*ends, 0.0, dict(r=r, g=g, b=b, a=1.0))
        for k, record in enumerate(run):
            t = k / (len(run) - 1)
            record["size"] = 2 * (width * ((1 - t) * z0 + t * z2) / 4 + width / (2 * RENDER_WIDTH))
            record["a"] = (1 - t) * w0 + t * w2
        records.extend(run)
    return shapes.to_painting(records, width, height, (0.0, 0.0, 0.0, 1.0))
