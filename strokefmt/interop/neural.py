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


def _npy_header(data: bytes):
    """(shape, dtype, where the data start) of a ``.npy`` file; None for other data."""
    if data[:6] != b"\x93NUMPY":
        return None
    f = io.BytesIO(data)
    major, _ = np.lib.format.read_magic(f)
    read_header = np.lib.format.read_array_header_1_0 if major == 1 else np.lib.format.read_array_header_2_0
    shape, _, dtype = read_header(f)
    return shape, dtype, f.tell()


def npy_columns(data: bytes) -> int | None:
    """The number of columns a ``.npy`` file's header declares (None for other data)."""
    try:
        header = _npy_header(data)
    except ValueError:
        return None
    return header[0][1] if header and len(header[0]) == 2 else None


def read_actions(data: bytes, name: str, columns: int = COLUMNS) -> np.ndarray:
    """The (n, ``columns``) rows of a ``.npy`` file or of text (a stroke a line), checked: finite, in 0..1 (a
    little beyond is clipped), the size the file pays for."""
    if data[:6] == b"\x93NUMPY":
        try:
            shape, dtype, start = _npy_header(data)
        except ValueError as exc:
            reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__  # numpy's run to three lines
            raise StrokeError("syntax", f"not a .npy array: {reason}", name) from None
        if len(shape) != 2 or shape[1] != columns or dtype.kind != "f" or shape[0] > MAX_STROKES:
            raise StrokeError("value", f"an array of shape (n, {columns}) floats is needed, not {shape} {dtype}",
                              name)
        if len(data) - start < shape[0] * columns * dtype.itemsize:
            raise StrokeError("corrupt", "the array is shorter than its header says", name)
        actions = np.load(io.BytesIO(data), allow_pickle=False)
    else:
        try:
            rows = [[float(v) for v in line.replace(",", " ").split()] for line in data.decode("utf-8").splitlines()
                    if line.strip() and not line.lstrip().startswith("#")]
        except (UnicodeDecodeError, ValueError) as exc:
            raise StrokeError("syntax", f"not a list of numbers: {exc}", name) from None
        bad = next((i for i, r in enumerate(rows) if len(r) != columns), None)
        if bad is not None:
            raise StrokeError("value", f"stroke {bad}: {len(rows[bad])} numbers, not {columns}", name)
        if len(rows) > MAX_STROKES:
            raise StrokeError("limit", f"more than {MAX_STROKES} strokes", name)
        actions = np.array(rows, np.float64).reshape(-1, columns)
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


# Stylized Neural Painting (Zou et al., CVPR 2021): painter.py _save_stroke_params writes <name>_strokes.npz with
# x_ctt (1, n, d_shape), x_color (1, n, d_color) and x_alpha (1, n, 1), normalized to the whole canvas; the
# renderer (renderer.py) is told by the sizes: oilpaintbrush (5, 6), markerpen (8, 3), rectangle (5, 3).
SNP_RENDERERS = {(5, 6): "oilpaintbrush", (8, 3): "markerpen", (5, 3): "rectangle"}
MAX_NPZ_BYTES = 256 << 20


def read_snp(data: bytes, name: str):
    """The (x_ctt, x_color, x_alpha, renderer) of a Stylized Neural Painting ``_strokes.npz``."""
    import zipfile
    try:
        members = zipfile.ZipFile(io.BytesIO(data)).infolist()
    except zipfile.BadZipFile as exc:
        raise StrokeError("syntax", f"not an .npz archive: {exc}", name) from None
    if sum(m.file_size for m in members) > MAX_NPZ_BYTES:
        raise StrokeError("limit", f"the archive unpacks to more than {MAX_NPZ_BYTES >> 20} MiB", name)
    try:
        with np.load(io.BytesIO(data), allow_pickle=False) as z:
            arrays = [np.asarray(z[k], np.float64).reshape(-1, np.asarray(z[k]).shape[-1])
                      for k in ("x_ctt", "x_color", "x_alpha")]
    except (KeyError, ValueError, OSError) as exc:
        raise StrokeError("value", f"expected x_ctt, x_color and x_alpha arrays: {exc}", name) from None
    ctt, colour, alpha = arrays
    renderer = SNP_RENDERERS.get((ctt.shape[1], colour.shape[1]))
    if renderer is None or not len(ctt) == len(colour) == len(alpha) or len(ctt) > MAX_STROKES:
        raise StrokeError("value", f"shapes {ctt.shape}, {colour.shape}, {alpha.shape} are none of the renderers "
                                   f"oilpaintbrush, markerpen, rectangle", name)
    if not all(np.isfinite(a).all() for a in arrays):
        raise StrokeError("value", "the strokes must be finite numbers", name)
    return ctt, colour, alpha, renderer


def stylized_neural_painting(ctt, colour, alpha, renderer: str, width: float, height: float):
    """Stylized Neural Painting's strokes on a ``width`` x ``height`` canvas.

    oilpaintbrush: a brush image w x h (1 + w W pixels), turned by pi theta clockwise as displayed
    (``create_transformed_brush``), its colour going from (R0, G0, B0) to (R2, G2, B2) down its height, opaque:
    a path stroke along its long side, as wide as the short one (the colour's gradient kept when it runs along
    the stroke, its mean otherwise).  markerpen: a Bezier (x the column), radius 1 + r W / 4, colour and alpha.
    rectangle: half sides 1 + w W / 4 and 1 + h W / 4, turned by pi theta counter-clockwise (``rotate_pt``).
    """
    records = []
    for shape, rgb, (a,) in zip(ctt, np.clip(colour, 0, 1), np.clip(alpha, 0, 1)):
        if renderer == "oilpaintbrush":
            records.extend(_oil_stroke(shape, rgb, width, height))
        elif renderer == "markerpen":
            x0, y0, x1, y1, x2, y2, radius, _ = shape
            mid = (x0 + (x2 - x0) * x1, y0 + (y2 - y0) * y1)
            ends = [(x0 * width, y0 * height), (mid[0] * width, mid[1] * height), (x2 * width, y2 * height)]
            records.extend(shapes.quadratic(*ends, 2 * (1 + radius * width / 4),
                                            dict(r=rgb[0], g=rgb[1], b=rgb[2], a=a)))
        else:
            xc, yc, w, h, theta = shape
            t = np.pi * theta
            hw, hh = 1 + w * width / 4, 1 + h * width / 4
            records.extend(shapes.oriented("rect", (xc * width, yc * height), (hw * np.cos(t), -hw * np.sin(t)),
                                           (hh * np.sin(t), hh * np.cos(t)), dict(r=rgb[0], g=rgb[1], b=rgb[2], a=a)))
    return shapes.to_painting(records, width, height, (0.0, 0.0, 0.0, 1.0))


def _oil_stroke(shape, rgb, width: float, height: float) -> list:
    xc, yc, w, h, theta = shape
    t = np.pi * theta
    w_px, h_px = 1 + w * width, 1 + h * width
    along_h = np.array([-np.sin(t), np.cos(t)])  # the brush's height direction on the canvas, turned clockwise
    along_w = np.array([np.cos(t), np.sin(t)])
    centre = np.array([xc * width, yc * height])
    c0, c2 = rgb[:3], rgb[3:]
    if h_px >= w_px:  # the colour runs along the stroke, from its top to its bottom
        axis, length, breadth, colours = along_h, h_px, w_px, (c0, c2)
    else:
        axis, length, breadth, colours = along_w, w_px, h_px, ((c0 + c2) / 2, (c0 + c2) / 2)
    half = max(length - breadth, 0) / 2  # round caps make up the rest of the length
    ends = [tuple(centre - half * axis), tuple(centre + half * axis)]
    run = shapes.polyline(ends, breadth, dict(r=colours[0][0], g=colours[0][1], b=colours[0][2], a=1.0))
    run[1].update(r=colours[1][0], g=colours[1][1], b=colours[1][2])
    return run


def paint_transformer(params: np.ndarray, width: float, height: float):
    """Paint Transformer's strokes (Liu et al., ICCV 2021): ``inference.py`` ``param2stroke`` takes, a stroke a
    row, x_center, y_center, width, height, theta, R, G, B in 0..1 of the canvas; the brush is stretched to
    width W x height H pixels and turned by pi theta clockwise as displayed, opaque.  As with the oil brush,
    a path stroke along the long side, as wide as the short one, of the stroke's colour."""
    records = []
    for x0, y0, w, h, theta, r, g, b in np.clip(params, 0, 1):
        t = np.pi * theta
        w_px, h_px = w * width, h * height
        axis = np.array([-np.sin(t), np.cos(t)]) if h_px > w_px else np.array([np.cos(t), np.sin(t)])
        length, breadth = max(w_px, h_px), min(w_px, h_px)
        centre = np.array([x0 * width, y0 * height])
        half = max(length - breadth, 0) / 2
        records.extend(shapes.polyline([tuple(centre - half * axis), tuple(centre + half * axis)], breadth,
                                       dict(r=r, g=g, b=b, a=1.0)))
    return shapes.to_painting(records, width, height, (0.0, 0.0, 0.0, 1.0))
