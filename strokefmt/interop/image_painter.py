"""Image Painter's JSON (Cheng, IEEE MultiMedia 2026; github jameschengcs/ip, ``painter.json`` and
``repaint``), in and out.

``{"shape": [h, w, c], "bg": [r, g, b], "Q": [[x, y, sx, sy, theta, alpha, r, g, b], ...]}``: x and y from the
image centre (pixel (row, col) is x = col - w // 2, y = h // 2 - row), y up; each stroke is its brush image
stretched over 4 sx by 4 sy pixels, its local x axis turned by -theta (radians), colours and the background in
0..1, blended on their values.  The brush is not in the file: ``ip.py --b NAME`` names it, and ``-o`` draws its
grey as the stroke's alpha where the default tints the stroke's colour by it wherever it is not black.

A stroke here is a ``texture:NAME`` stamp (``path`` NAME.png, found in a brush folder, Image Painter's ``brush/``
with ``--brushes``) whose length runs along the longer of the two axes; a stroke taller than wide lays the image
along its length turned a quarter turn (the ``turn`` parameter of a second brush entry), so the brush image lies
as Image Painter lays it, and is sampled at the texel Image Painter takes (``sample`` "nearest": its renderer's
default).  Without the brush images the strokes are ellipses over the same boxes: the marks of
Image Painter's own brushes fill 58 to 79 % of their box, an ellipse 79 %.
"""

from __future__ import annotations

import json
import math

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.interop.shapes import MAX_SHAPES

#: Values in a row of Q.
ROW = 9


def looks_like(data: bytes) -> bool:
    """Whether a JSON document is Image Painter's (an object with "shape" and "Q")."""
    head = data[:4096]
    return head.lstrip().startswith(b"{") and b'"shape"' in head and b'"Q"' in data


def read_image_painter_json(data: bytes, name: str, brush: str | None = "watercolor1", opacity: bool = False):
    """The painting of an Image Painter JSON document, its strokes drawn with the brush image ``brush`` (None:
    ellipses) read as ``ip.py`` reads it (``opacity``: its ``-o``)."""
    from strokefmt.format.values import read_json
    try:
        doc = read_json(data.decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as exc:
        raise StrokeError("syntax", f"not JSON: {exc}", name) from None
    if not isinstance(doc, dict) or "shape" not in doc or "Q" not in doc:
        raise StrokeError("syntax", "expected Image Painter's {\"shape\": [h, w, c], \"bg\": [...], \"Q\": [...]}",
                          name)
    h, w = _shape(doc["shape"], name)
    rows = _rows(doc["Q"], name)
    background = _colour(doc.get("bg"), "bg", name) if doc.get("bg") is not None else (0.0, 0.0, 0.0)
    return _painting(rows, w, h, background, brush, opacity)


def _shape(shape, name):
    if (not isinstance(shape, list) or len(shape) < 2 or
            not all(isinstance(v, int) and not isinstance(v, bool) and 0 < v <= 10**6 for v in shape[:2])):
        raise StrokeError("value", f"shape {shape!r} is not [height, width, channels] of whole numbers in "
                                   "1..1000000", name)
    return shape[0], shape[1]


def _rows(q, name) -> np.ndarray:
    if q is None:
        return np.zeros((0, ROW))
    if not isinstance(q, list):
        raise StrokeError("syntax", "Q is not a list of strokes", name)
    if len(q) > MAX_SHAPES:
        raise StrokeError("limit", f"{len(q)} strokes, more than {MAX_SHAPES}", name)
    for i, row in enumerate(q):
        if (not isinstance(row, list) or len(row) != ROW or
                not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in row)):
            raise StrokeError("value", f"stroke {i}: {row!r} is not {ROW} finite numbers "
                                       "[x, y, sx, sy, theta, alpha, r, g, b]", name)
    rows = np.array(q, np.float64).reshape(-1, ROW)
    bad = np.flatnonzero((rows[:, 2] <= 0) | (rows[:, 3] <= 0))
    if len(bad):
        raise StrokeError("value", f"stroke {bad[0]}: sx and sy must be above 0", name)
    return rows


def _colour(value, what, name):
    if (not isinstance(value, list) or len(value) != 3 or
            not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in value)):
        raise StrokeError("value", f"{what} {value!r} is not [r, g, b]", name)
    return tuple(min(max(float(v), 0.0), 1.0) for v in value)


def brush_entries(brush: str | None, opacity: bool):
    """The brush table's entries for Image Painter's strokes: the brush image, and the same turned a quarter."""
    from strokefmt.format.schema import Brush
    if brush is None:
        return [Brush("ellipse")]  # (an ellipse turned a quarter over its swapped axes is itself)
    params = {"path": f"{brush}.png", "ink": "grey-alpha" if opacity else "grey-tint", "sample": "nearest"}
    return [Brush(f"texture:{brush}", params), Brush(f"texture:{brush}-turned", {**params, "turn": 90})]


def _painting(rows: np.ndarray, w: int, h: int, background, brush, opacity):
    from strokefmt.format.painting import Painting
    from strokefmt.format.schema import Header, default_columns

    header = Header(columns=default_columns(["thinness"]), width=float(w), height=float(h),
                    brushes=brush_entries(brush, opacity))
    header.background = (*background, 1.0)
    header.meta["blend"] = "srgb"  # Image Painter mixes colours on their values
    s = np.zeros(len(rows), header.dtype)
    x, y, sx, sy, theta = rows[:, :5].T
    turned = sy > sx
    s["x"] = x + w // 2 + 0.5  # (its pixels are sampled at whole coordinates, ours at their centres)
    s["y"] = h // 2 - y + 0.5
    s["size"] = 4 * np.maximum(sx, sy)
    ratio = np.minimum(sx, sy) / np.maximum(sx, sy)
    s["thinness"] = (1 - ratio ** 2) / (1 + ratio ** 2)
    s["direction"] = np.degrees(-theta) + np.where(turned, 90.0, 0.0)
    s["a"] = np.clip(rows[:, 5], 0, 1)
    for k, c in enumerate("rgb"):
        s[c] = np.clip(rows[:, 6 + k], 0, 1)
    s["shape"] = turned.astype(np.int64) if brush is not None else 0
    return Painting(header, s)


def write_image_painter_json(painting) -> tuple:
    """Image Painter's JSON of ``painting`` (sRGB, a px canvas): every stamp of a rect, ellipse, circle or texture
    brush as a row (a brush entry with ``turn`` 90 laid back), the others left out.  Returns the document's
    bytes and how many strokes were left out."""
    from strokefmt.format.paths import runs
    from strokefmt.format.values import DEFAULT_THINNESS, stroke_width

    h, s = painting.header, painting.strokes
    if h.colorspace != "srgb":
        raise StrokeError("usage", f"Image Painter's colours are sRGB; convert the {h.colorspace} painting first "
                                   "(strokes-cat --colorspace srgb)")
    w_px, h_px = max(1, round(h.width)), max(1, round(h.height))
    starts, counts = runs(s)
    single = starts[counts == 1]
    names = h.brush_names
    drawable = np.array([n in ("rect", "ellipse", "circle") or n.startswith("texture:") for n in names])
    turns = np.array([b.params.get("turn", 0) == 90 for b in h.brushes])
    keep = single[drawable[s["shape"][single]]]
    rec = s[keep]
    length = rec["size"].astype(np.float64)
    thin = rec["thinness"].astype(np.float64) if "thinness" in s.dtype.names else np.full(len(rec), DEFAULT_THINNESS)
    # the width the file says, even past what strokes-render draws (1:44.7): Image Painter draws any aspect
    width = np.where(np.array([names[i] == "circle" for i in rec["shape"]], bool), length,
                     stroke_width(length, thin, most=1.0))
    turned = turns[rec["shape"]]
    direction = rec["direction"].astype(np.float64) - np.where(turned, 90.0, 0.0)
    theta = np.remainder(-np.radians(direction) + np.pi, 2 * np.pi) - np.pi
    q = np.column_stack([rec["x"] - w_px // 2 - 0.5, h_px // 2 + 0.5 - rec["y"],
                         np.where(turned, width, length) / 4, np.where(turned, length, width) / 4, theta,
                         rec["a"], rec["r"], rec["g"], rec["b"]]).astype(np.float64)
    doc = {"shape": [h_px, w_px, 3], "bg": [float(v) for v in h.background[:3]],
           "Q": [[float(v) for v in row] for row in q]}
    return json.dumps(doc).encode("utf-8"), len(starts) - len(keep)
