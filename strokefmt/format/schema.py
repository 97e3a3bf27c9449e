"""The data model of a painting: column types, standard columns, brushes, the header.

This module is the single source of truth for what ``spec/FORMAT.md`` calls
the data model; both encodings (:mod:`strokefmt.format.binary`, :mod:`strokefmt.format.text`)
serialise the :class:`Header` defined here.
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass, field

import numpy as np

from strokefmt.format.errors import StrokeError

#: Format version: the newest this library reads and writes.  Writers write
#: the oldest minor version that holds what they write (see Header.write_minor).
FORMAT_MAJOR = 1
FORMAT_MINOR = 1

#: Column type name -> little-endian numpy dtype string.
TYPES = {
    "f32": "<f4", "f64": "<f8",
    "i8": "i1", "i16": "<i2", "i32": "<i4", "i64": "<i8",
    "u8": "u1", "u16": "<u2", "u32": "<u4", "u64": "<u8",
}
FLOAT_TYPES = frozenset({"f32", "f64"})
UNSIGNED_TYPES = frozenset({"u8", "u16", "u32", "u64"})

#: The columns every stroke has, in their canonical order.
CORE_COLUMNS = ("x", "y", "r", "g", "b", "a", "size", "direction", "shape")


@dataclass(frozen=True)
class ColumnSpec:
    """Meaning of a standard column: its default type, unit and allowed range."""

    type: str
    unit: str
    meaning: str
    low: float | None = None
    high: float | None = None


#: Standard columns: meaning fixed by the spec (see spec/FORMAT.md, "Columns").
STANDARD_COLUMNS: dict[str, ColumnSpec] = {
    "x": ColumnSpec("f32", "canvas", "horizontal position of the stroke's centre, from the left edge"),
    "y": ColumnSpec("f32", "canvas", "vertical position of the stroke's centre, from the top edge"),
    "r": ColumnSpec("f32", "colour", "first colour component (red; L* in lab)"),
    "g": ColumnSpec("f32", "colour", "second colour component (green; a* in lab)"),
    "b": ColumnSpec("f32", "colour", "third colour component (blue; b* in lab)"),
    "a": ColumnSpec("f32", "1", "opacity, 0 transparent to 1 opaque", 0.0, 1.0),
    "size": ColumnSpec("f32", "canvas", "length of the stroke along its direction (a circle's diameter)", 0.0),
    "direction": ColumnSpec("f32", "degree", "angle of the stroke's long axis, counter-clockwise on the displayed image from +x"),
    "shape": ColumnSpec("u16", "index", "index into the header's brush table"),
    "thinness": ColumnSpec("f32", "1", "F_j = (l1 - l2) / (l1 + l2), Kasao Equation 1; 0 round, towards 1 thin", 0.0, 1.0),
    "lambda1": ColumnSpec("f32", "canvas^2", "variance of the segment's pixels along the primary axis", 0.0),
    "lambda2": ColumnSpec("f32", "canvas^2", "variance of the segment's pixels along the secondary axis", 0.0),
    "xa": ColumnSpec("f32", "canvas", "x of the centroid of curvature part A"),
    "ya": ColumnSpec("f32", "canvas", "y of the centroid of curvature part A"),
    "xb": ColumnSpec("f32", "canvas", "x of the centroid of curvature part B"),
    "yb": ColumnSpec("f32", "canvas", "y of the centroid of curvature part B"),
    "xc": ColumnSpec("f32", "canvas", "x of the centroid of curvature part C"),
    "yc": ColumnSpec("f32", "canvas", "y of the centroid of curvature part C"),
    "na": ColumnSpec("u32", "pixel", "number of pixels in part A"),
    "nb": ColumnSpec("u32", "pixel", "number of pixels in part B"),
    "nc": ColumnSpec("u32", "pixel", "number of pixels in part C"),
    "area": ColumnSpec("u32", "pixel", "N_j, number of pixels in the segment"),
    "class": ColumnSpec("u8", "enum", "0 none, 1 edge, 2 homogeneous, 3 high contrast", 0, 3),
    "level": ColumnSpec("u16", "count", "merging iteration n at which a type-2 area was fixed (0: not merged)"),
    "group": ColumnSpec("i32", "id", "merged area the stroke belongs to (-1: none)"),
    "pair": ColumnSpec("i32", "id", "connected pair the stroke belongs to (-1: none)"),
    "layer": ColumnSpec("i32", "index", "layer the stroke is painted in; lower layers first"),
    "id": ColumnSpec("i64", "id", "identity of the stroke across paintings (animation)"),
    "bend": ColumnSpec("f32", "1", "A_user, curvature control of curved strokes (Kasao Eq. 7-8); 1 follows the segment", 0.0),
    "shade": ColumnSpec("u8", "enum", "shading of the stroke: 0 flat, 1 rim, 2 relief, 3 fade, 4 centre line", 0, 4),
    "unit": ColumnSpec("u8", "enum", "Algorithmic Painter unit: 0 unconnected segment, 1 merged, 2 connected", 0, 2),
}

#: The minor version that defined each standard column (1.0 unless listed).
COLUMN_SINCE = {"shade": 1, "unit": 1}

#: Brush names this version defines (the renderer's brushes).  ``texture:NAME``
#: brushes are named in the brush table with a ``path``.
STANDARD_BRUSHES = (
    "circle", "ellipse", "rect", "line", "points", "polygon", "curve",
    "cone", "legacy", "curved",
)

#: Brushes no turn changes, and brushes a half turn leaves as they were (Brush.symmetry).
ROUND_BRUSHES = ("circle", "cone")
HALF_TURN_BRUSHES = ("ellipse", "rect", "line", "legacy")
DEFAULT_POLYGON_SIDES = 6

COLORSPACES = ("srgb", "linear-srgb", "lab")
#: Allowed ranges of the colour columns in each colour space (None: open).
COLOUR_BOUNDS = {
    "srgb": {"r": (0.0, 1.0), "g": (0.0, 1.0), "b": (0.0, 1.0)},
    "linear-srgb": {"r": (0.0, None), "g": (0.0, None), "b": (0.0, None)},
    "lab": {"r": (0.0, 100.0)},
}
UNITS = ("px", "mm", "cm", "in", "pt", "1")

NAME_RE = re.compile(r"^[a-z_][a-z0-9_]{0,31}$")
BRUSH_RE = re.compile(r"^[a-z][a-z0-9_-]*(:[A-Za-z0-9_.+-][A-Za-z0-9_.+/-]*)?$")
KEY_RE = re.compile(r"^[a-z][a-z0-9_-]{0,63}$")

#: Limits (spec/FORMAT.md, "Limits").
MAX_COLUMNS = 1024
MAX_BRUSHES = 65536
MAX_HEADER_BYTES = 16 * 1024 * 1024


def dtype_for(columns) -> np.dtype:
    """Return the packed little-endian structured dtype of a record.

    Parameters
    ----------
    columns : sequence of (str, str)
        Column names and type names, in record order.
    """
    return np.dtype([(name, TYPES[typ]) for name, typ in columns])


def default_type(name: str) -> str:
    """The type a writer uses for column ``name`` when none is given."""
    spec = STANDARD_COLUMNS.get(name)
    return spec.type if spec else "f32"


@dataclass
class Brush:
    """An entry of the brush table: a name and optional parameters."""

    name: str
    params: dict = field(default_factory=dict)

    def to_json(self) -> dict:
        return {"name": self.name, **self.params}

    def symmetry(self) -> float:
        """The brush's rotational period in degrees (spec 1.5, "Symmetry"): turning a stroke by it changes nothing.

        0 for round brushes, which no turn changes (circle, cone); 180 for
        ellipse, rect, line and legacy; 360 / sides for a polygon; 360 for
        the rest (points, curve, curved, textures, unknown names).
        """
        if self.name in ROUND_BRUSHES:
            return 0.0
        if self.name in HALF_TURN_BRUSHES:
            return 180.0
        if self.name == "polygon":
            sides = self.params.get("sides", DEFAULT_POLYGON_SIDES)
            if isinstance(sides, int) and not isinstance(sides, bool) and sides >= 3:
                return 360.0 / sides
        return 360.0


@dataclass
class Header:
    """Everything a stroke stream says before its strokes.

    Attributes
    ----------
    columns : list of (str, str)
        Column names and type names, in record order.
    width, height : float
        Canvas size in ``units``; positions and sizes are in the same units.
    units : str
        One of :data:`UNITS`.
    colorspace : str
        One of :data:`COLORSPACES`: how to read the ``r``, ``g``, ``b`` columns.
    background : tuple of 4 floats
        Background wash colour (r, g, b, a) in ``colorspace``.
    brushes : list of Brush
        The brush table; the ``shape`` column indexes it.
    meta : dict
        Free metadata, str -> any JSON value.
    history : list of str
        Command lines that made the stream, oldest first.
    extra : dict
        Header fields of a newer minor version, kept so editors pass them on.
    minor : int
        Minor version the stream was read with (0 for a new header); see
        :meth:`write_minor`.
    """

    columns: list
    width: float = 1.0
    height: float = 1.0
    units: str = "px"
    colorspace: str = "srgb"
    background: tuple = (1, 1, 1, 1)
    brushes: list = field(default_factory=lambda: [Brush(n) for n in STANDARD_BRUSHES])
    meta: dict = field(default_factory=dict)
    history: list = field(default_factory=list)
    extra: dict = field(default_factory=dict)
    minor: int = 0

    # -- derived -----------------------------------------------------------
    @property
    def names(self) -> list:
        return [c[0] for c in self.columns]

    @property
    def dtype(self) -> np.dtype:
        return dtype_for(self.columns)

    @property
    def brush_names(self) -> list:
        return [b.name for b in self.brushes]

    def column_type(self, name: str) -> str:
        for n, t in self.columns:
            if n == name:
                return t
        raise KeyError(name)

    def copy(self) -> "Header":
        return Header(
            columns=list(self.columns), width=self.width, height=self.height,
            units=self.units, colorspace=self.colorspace,
            background=tuple(self.background),
            brushes=[Brush(b.name, dict(b.params)) for b in self.brushes],
            meta=json.loads(json.dumps(self.meta)), history=list(self.history),
            extra=json.loads(json.dumps(self.extra)), minor=self.minor,
        )

    def write_minor(self) -> int:
        """The minor version to write: what was read, or more if a column needs it."""
        return max([self.minor] + [COLUMN_SINCE.get(name, 0) for name in self.names])

    def same_layout(self, other: "Header") -> bool:
        """True if strokes of ``other`` can follow this header's unchanged."""
        return (self.columns == other.columns and self.brush_names == other.brush_names
                and (self.width, self.height, self.units) == (other.width, other.height, other.units)
                and self.colorspace == other.colorspace)

    def add_history(self, line: str) -> None:
        """Append a command line, with control characters made spaces."""
        self.history.append(re.sub(r"[\x00-\x1f\x7f]", " ", line))

    def brush_index(self, name: str, *, add: bool = False) -> int:
        """Index of brush ``name`` in the table; append it if ``add``."""
        names = self.brush_names
        if name in names:
            return names.index(name)
        if not add:
            raise StrokeError("shape", f"brush {name!r} is not in the brush table ({', '.join(names)})")
        check_brush_name(name)
        if name.startswith("texture:"):
            raise StrokeError("shape", f"texture brush {name!r} needs a path: declare it in the brush table")
        self.brushes.append(Brush(name))
        return len(self.brushes) - 1

    # -- canonical JSON (the binary header) ---------------------------------
    def to_json_bytes(self) -> bytes:
        """The canonical JSON form of the header (spec: "Canonical header")."""
        obj = {
            "canvas": {"width": self.width, "height": self.height, "units": self.units},
            "colorspace": self.colorspace,
            "background": list(self.background),
            "brushes": [b.to_json() for b in self.brushes],
            "columns": [[n, t] for n, t in self.columns],
            "meta": self.meta,
            "history": self.history,
        }
        obj.update(self.extra)
        return canonical_json(obj).encode("utf-8")

    @classmethod
    def from_json_bytes(cls, data: bytes, minor: int) -> "Header":
        try:
            obj = json.loads(data.decode("utf-8"), parse_constant=_reject_constant)
        except (UnicodeDecodeError, ValueError) as exc:
            raise StrokeError("header", f"header is not valid UTF-8 JSON ({exc})") from None
        if not isinstance(obj, dict):
            raise StrokeError("header", "header JSON is not an object")
        known = ("canvas", "colorspace", "background", "brushes", "columns", "meta", "history")
        for key in ("canvas", "columns"):
            if key not in obj:
                raise StrokeError("header", f"header has no {key!r}")
        canvas = obj["canvas"]
        if not isinstance(canvas, dict) or set(canvas) - {"width", "height", "units"}:
            raise StrokeError("header", f"canvas must be an object with width, height, units, not {canvas!r}")
        columns = obj["columns"]
        if not isinstance(columns, list) or not all(
                isinstance(c, list) and len(c) == 2 and all(isinstance(s, str) for s in c) for c in columns):
            raise StrokeError("header", "columns must be a list of [name, type] pairs")
        brushes = obj.get("brushes", [b.to_json() for b in cls(columns=[]).brushes])
        if not isinstance(brushes, list) or not all(isinstance(b, dict) and isinstance(b.get("name"), str) for b in brushes):
            raise StrokeError("header", "brushes must be a list of objects with a name")
        header = cls(
            columns=[tuple(c) for c in columns],
            width=canvas.get("width", None), height=canvas.get("height", None),
            units=canvas.get("units", "px"),
            colorspace=obj.get("colorspace", "srgb"),
            background=tuple(obj.get("background", (1, 1, 1, 1))),
            brushes=[Brush(b["name"], {k: v for k, v in b.items() if k != "name"}) for b in brushes],
            meta=obj.get("meta", {}),
            history=obj.get("history", []),
            extra={k: v for k, v in obj.items() if k not in known},
            minor=minor,
        )
        header.validate()
        return header

    # -- validation ---------------------------------------------------------
    def validate(self) -> None:
        """Raise :class:`StrokeError` if the header breaks a MUST of the spec."""
        for name, value in (("width", self.width), ("height", self.height)):
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
                raise StrokeError("header", f"canvas {name} must be a positive number, not {value!r}")
        if self.units not in UNITS:
            raise StrokeError("header", f"canvas units {self.units!r} unknown; use one of {', '.join(UNITS)}")
        if self.colorspace not in COLORSPACES:
            raise StrokeError("header", f"colour space {self.colorspace!r} unknown; use one of {', '.join(COLORSPACES)}")
        bg = self.background
        if (len(bg) != 4 or not all(isinstance(v, (int, float)) and not isinstance(v, bool)
                                    and math.isfinite(v) for v in bg)):
            raise StrokeError("header", f"background must be 4 finite numbers (r g b a), not {list(bg)!r}")
        if not isinstance(self.meta, dict):
            raise StrokeError("header", "meta must be an object")
        for key in self.meta:
            if not KEY_RE.match(key):
                raise StrokeError("header", f"meta key {key!r} is not a valid key ([a-z][a-z0-9_-]*)")
        if not isinstance(self.history, list) or not all(isinstance(h, str) for h in self.history):
            raise StrokeError("header", "history must be a list of strings")
        for h in self.history:
            if re.search(r"[\x00-\x1f\x7f]", h):
                raise StrokeError("header", "a history line contains a control character")
        for key in self.extra:
            if not KEY_RE.match(key):
                raise StrokeError("header", f"header key {key!r} is not a valid key")
        if len(self.brushes) > MAX_BRUSHES:
            raise StrokeError("limit", f"{len(self.brushes)} brushes; at most {MAX_BRUSHES}")
        seen = set()
        for b in self.brushes:
            check_brush_name(b.name)
            if b.name in seen:
                raise StrokeError("header", f"brush {b.name!r} appears twice in the brush table")
            seen.add(b.name)
            if b.name.startswith("texture:") and not isinstance(b.params.get("path"), str):
                raise StrokeError("header", f"texture brush {b.name!r} has no path")
        validate_columns(self.columns)
        shape_type = self.column_type("shape")
        limit = np.iinfo(TYPES[shape_type]).max
        if len(self.brushes) - 1 > limit:
            raise StrokeError("column", f"{len(self.brushes)} brushes do not fit a {shape_type} shape column")


def check_brush_name(name: str) -> None:
    if not BRUSH_RE.match(name) or len(name) > 255:
        raise StrokeError("header", f"brush name {name!r} is not valid (letters, digits, '_-', optionally ':NAME')")


def validate_columns(columns) -> None:
    """Raise :class:`StrokeError` unless ``columns`` is a valid schema."""
    if len(columns) > MAX_COLUMNS:
        raise StrokeError("limit", f"{len(columns)} columns; at most {MAX_COLUMNS}")
    seen = set()
    for name, typ in columns:
        if not NAME_RE.match(name):
            raise StrokeError("column", f"column name {name!r} is not valid ([a-z_][a-z0-9_]*, at most 32)")
        if name in seen:
            raise StrokeError("column", f"column {name!r} appears twice")
        seen.add(name)
        if typ not in TYPES:
            raise StrokeError("column", f"column {name!r} has unknown type {typ!r}; use one of {', '.join(TYPES)}")
    missing = [c for c in CORE_COLUMNS if c not in seen]
    if missing:
        raise StrokeError("column", f"missing core column(s): {', '.join(missing)}")
    for name, typ in columns:
        if name == "shape" and typ not in UNSIGNED_TYPES:
            raise StrokeError("column", f"column 'shape' must have an unsigned type, not {typ}")


def tidy_number(value):
    """``value`` as an int if it is a whole number (so 640.0 is written 640)."""
    if isinstance(value, float) and value.is_integer() and abs(value) < 2 ** 53:
        return int(value)
    return value


def canonical_json(obj) -> str:
    """JSON as the spec's canonical form (2.1): no spaces, UTF-8, integral numbers below 2**53 as integers,
    other numbers in their shortest form."""
    return json.dumps(_integral_as_int(obj), separators=(",", ":"), ensure_ascii=False, allow_nan=False)


#: Integral floats below this magnitude are written as integers (spec 2.1): 640.0 is written 640.
INTEGRAL_LIMIT = 2 ** 53


def _integral_as_int(obj):
    if isinstance(obj, float) and obj.is_integer() and abs(obj) < INTEGRAL_LIMIT:
        return int(obj)
    if isinstance(obj, dict):
        return {k: _integral_as_int(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_integral_as_int(v) for v in obj]
    return obj


def _reject_constant(name):
    raise ValueError(f"{name} is not allowed")


def default_columns(extra=()) -> list:
    """The core columns (and ``extra`` standard or custom ones) with default types."""
    return [(n, default_type(n)) for n in (*CORE_COLUMNS, *extra)]


def check_values(records: np.ndarray, header: Header, offset: int = 0) -> None:
    """Raise ``StrokeError('value')`` if any stroke breaks a value rule.

    Values must be finite; ``size`` and the other columns with a lower bound
    must respect it; ``a`` and ``thinness`` must lie in [0, 1]; ``shape`` must
    index the brush table.  ``offset`` is the index of ``records[0]`` in the
    stream, so messages name the stroke as the user counts it.
    """
    if len(records) == 0:
        return
    colour_bounds = COLOUR_BOUNDS[header.colorspace]
    for name, typ in header.columns:
        col = records[name]
        if name == "shape":
            if int(col.max()) >= len(header.brushes):
                i = int(np.argmax(col >= len(header.brushes)))
                raise StrokeError("shape", f"stroke {offset + i}: shape index {int(col[i])} is outside the brush "
                                           f"table ({len(header.brushes)} brushes)", stroke=offset + i)
            continue
        spec = STANDARD_COLUMNS.get(name)
        low, high = (spec.low, spec.high) if spec is not None else (None, None)
        if name in colour_bounds:
            low, high = colour_bounds[name]
        is_float = typ in FLOAT_TYPES
        if not is_float and low is None and high is None:
            continue
        # min and max propagate NaN, so two reductions check finiteness and range at once
        lo, hi = col.min(), col.max()
        if is_float and not (np.isfinite(lo) and np.isfinite(hi)):
            i = int(np.argmin(np.isfinite(col)))
            raise StrokeError("value", f"stroke {offset + i}: {name} is {col[i].item()!r}; values must be finite",
                              stroke=offset + i)
        if (low is not None and lo < low) or (high is not None and hi > high):
            bad = np.zeros(len(col), bool)
            if low is not None:
                bad |= col < low
            if high is not None:
                bad |= col > high
            i = int(np.argmax(bad))
            rng = (f"[{low:g}, {high:g}]" if high is not None and low is not None
                   else f">= {low:g}" if low is not None else f"<= {high:g}")
            raise StrokeError("value", f"stroke {offset + i}: {name} is {col[i].item()!r}; it must be {rng}",
                              stroke=offset + i)

