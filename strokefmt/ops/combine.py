"""Combining paintings: merged headers, record conversion, concatenation.

Concatenation is Haeberli's overlay: the strokes of later paintings are
painted over those of earlier ones.  The rules for paintings that differ
(spec/FORMAT.md, "Combining paintings"):

* columns: the union, in order of first appearance; a column a painting
  lacks takes its fill value (strokefmt.format.values.fill_value); a column with different types
  takes the smallest type that holds both (float64 as the last resort);
* brushes: the union by name, shape indices remapped; one name with two
  different parameter sets is an error;
* canvas: the first painting's; later canvases are mapped onto it
  (``canvas='scale'``, the default), kept as they are (``'keep'``), or the
  canvas grows to the union of all (``'union'``);
* colour space: must agree, unless a target space is given
  (``colorspace=``), to which every painting's colours are converted
  (strokefmt.format.colorspace);
* history: every input's history, in order; meta: the union, first wins.
"""

from __future__ import annotations

import math

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.schema import TYPES, Header
from strokefmt.format.values import fill_value

_NUMPY_TO_TYPE = {np.dtype(v).str.lstrip("<|="): k for k, v in TYPES.items()}

#: Size of one unit in millimetres, for canvases in physical units.
MM_PER_UNIT = {"mm": 1.0, "cm": 10.0, "in": 25.4, "pt": 25.4 / 72}

CANVAS_MODES = ("scale", "keep", "union")


def common_type(a: str, b: str) -> str:
    """The smallest column type that holds values of both ``a`` and ``b``."""
    if a == b:
        return a
    promoted = np.promote_types(TYPES[a], TYPES[b])
    name = _NUMPY_TO_TYPE.get(promoted.str.lstrip("<|="))
    return name if name is not None else "f64"


def canvas_mapping(source: Header, target: Header, mode: str):
    """``(sx, sy, ssize)`` that map positions and sizes of ``source`` onto ``target``."""
    if mode == "scale":
        sx = target.width / source.width
        sy = target.height / source.height
    elif source.units != target.units and source.units in MM_PER_UNIT and target.units in MM_PER_UNIT:
        sx = sy = MM_PER_UNIT[source.units] / MM_PER_UNIT[target.units]
    else:
        sx = sy = 1.0
    return sx, sy, math.sqrt(sx * sy)


def merge_headers(headers, *, canvas: str = "scale", colorspace: str | None = None) -> Header:
    """The header of the concatenation of paintings with ``headers``.

    ``colorspace``, if given, is the colour space of the result: the
    paintings may then differ in theirs (Converter converts the colours).

    Raises
    ------
    StrokeError
        'mismatch' if colour spaces differ or a brush name has two meanings.
    """
    if canvas not in CANVAS_MODES:
        raise StrokeError("usage", f"canvas mode {canvas!r}: use one of {', '.join(CANVAS_MODES)}")
    first = headers[0]
    out = first.copy()
    types = dict(first.columns)
    order = list(first.names)
    brushes = {b.name: b for b in out.brushes}
    history = list(first.history)
    if colorspace is not None and colorspace != first.colorspace:
        from strokefmt.format.colorspace import convert_colours
        rgb = convert_colours(np.array(first.background[:3]), first.colorspace, colorspace)[0]
        out.background = tuple(float(v) for v in np.round(rgb, 6)) + (float(first.background[3]),)
        out.colorspace = colorspace
    for h in headers[1:]:
        if colorspace is None and h.colorspace != first.colorspace:
            raise StrokeError("mismatch", f"colour spaces differ ({first.colorspace} and {h.colorspace}); "
                                          "convert them to one with strokes-cat --colorspace SPACE")
        for name, typ in h.columns:
            if name in types:
                types[name] = common_type(types[name], typ)
            else:
                types[name] = typ
                order.append(name)
        for b in h.brushes:
            if b.name not in brushes:
                brushes[b.name] = b
                out.brushes.append(b)
            elif brushes[b.name].params != b.params:
                raise StrokeError("mismatch", f"brush {b.name!r} has different parameters in two paintings")
        for key, value in h.meta.items():
            out.meta.setdefault(key, value)
        for key, value in h.extra.items():
            out.extra.setdefault(key, value)
        history.extend(h.history)
        out.minor = max(out.minor, h.minor)
    out.columns = [(n, types[n]) for n in order]
    out.history = history
    if canvas == "union":
        for h in headers[1:]:
            sx, sy, _ = canvas_mapping(h, first, "keep")
            out.width = max(out.width, h.width * sx)
            out.height = max(out.height, h.height * sy)
    out.validate()
    return out


class Converter:
    """Convert records of one painting to the layout of a merged header.

    Parameters
    ----------
    source, target : Header
    canvas : str
        How positions map between canvases (see module docstring).
    """

    POSITION_X = ("x", "xa", "xb", "xc")
    POSITION_Y = ("y", "ya", "yb", "yc")

    def __init__(self, source: Header, target: Header, *, canvas: str = "scale"):
        self.source, self.target = source, target
        self.dtype = target.dtype
        self.identity = source.columns == target.columns and source.brush_names == target.brush_names
        self.sx, self.sy, self.ssize = canvas_mapping(source, target, canvas)
        if (self.sx, self.sy) != (1.0, 1.0):
            self.identity = False
        self.remap = np.array([target.brush_names.index(n) for n in source.brush_names], dtype=np.int64)
        self.names = set(source.names)
        self.convert_colour = source.colorspace != target.colorspace
        if self.convert_colour:
            self.identity = False

    def __call__(self, records: np.ndarray) -> np.ndarray:
        if self.identity:
            return records
        out = np.empty(len(records), self.dtype)
        for name, _ in self.target.columns:
            if name not in self.names:
                out[name] = fill_value(name)
                continue
            col = records[name]
            if name == "shape":
                col = self.remap[col]
            elif self.sx != 1.0 and name in self.POSITION_X:
                col = col * self.sx
            elif self.sy != 1.0 and name in self.POSITION_Y:
                col = col * self.sy
            elif self.ssize != 1.0 and name == "size":
                col = col * self.ssize
            elif self.ssize != 1.0 and name in ("lambda1", "lambda2"):
                col = col * self.ssize ** 2
            out[name] = col
        if self.convert_colour:
            from strokefmt.format.colorspace import convert_colours
            rgb = np.stack([records[c] for c in "rgb"], axis=1)
            out["r"], out["g"], out["b"] = convert_colours(rgb, self.source.colorspace, self.target.colorspace).T
        return out


def concatenate(paintings, *, canvas: str = "scale"):
    """Overlay paintings: one painting with the strokes of all, in order.

    Parameters
    ----------
    paintings : sequence of Painting
    canvas : {'scale', 'keep', 'union'}

    Returns
    -------
    Painting
    """
    from strokefmt.format.painting import Painting

    header = merge_headers([p.header for p in paintings], canvas=canvas)
    parts = [Converter(p.header, header, canvas=canvas)(p.strokes) for p in paintings]
    strokes = np.concatenate(parts) if parts else np.empty(0, header.dtype)
    return Painting(header, strokes)
