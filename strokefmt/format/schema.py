"""The data model of a painting: column types, standard columns, brushes, the header.

This module is the single source of truth for what ``spec/FORMAT.md`` calls
the data model; both encodings (:mod:`strokefmt.format.binary`, :mod:`strokefmt.format.text`)
serialise the :class:`Header` defined here.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field

import numpy as np

from strokefmt.format.columns import (  # noqa: F401 - the data model's names, importable from here
    COLUMN_SINCE,
    CORE_COLUMNS,
    FLOAT_TYPES,
    STANDARD_COLUMNS,
    TYPES,
    UNSIGNED_TYPES,
    ColumnSpec,
)
from strokefmt.format.errors import StrokeError
from strokefmt.format.jsontext import canonical_json, finite_number, read_json, shown

#: Format version: the newest this library reads and writes.  Writers write
#: the oldest minor version that holds what they write (see Header.write_minor).
FORMAT_MAJOR = 1
FORMAT_MINOR = 2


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
#: More sides than this draw a circle anyway; a limit keeps one header line from costing gigabytes.
MAX_POLYGON_SIDES = 256

COLORSPACES = ("srgb", "linear-srgb", "lab")
#: Allowed ranges of the colour columns in each colour space (None: open).
COLOUR_BOUNDS = {
    "srgb": {"r": (0.0, 1.0), "g": (0.0, 1.0), "b": (0.0, 1.0)},
    "linear-srgb": {"r": (0.0, None), "g": (0.0, None), "b": (0.0, None)},
    "lab": {"r": (0.0, 100.0)},
}


def colour_range(colorspace: str):
    """Valid ranges ``[(lo, hi)] * 3`` of the colour columns (None: open), from :data:`COLOUR_BOUNDS`."""
    bounds = COLOUR_BOUNDS[colorspace]
    return [bounds.get(c, (None, None)) for c in "rgb"]


UNITS = ("px", "mm", "cm", "in", "pt", "1")

NAME_RE = re.compile(r"^[a-z_][a-z0-9_]{0,31}$")
BRUSH_RE = re.compile(r"^[a-z][a-z0-9_-]*(:[A-Za-z0-9_.+-][A-Za-z0-9_.+/-]*)?$")
KEY_RE = re.compile(r"^[a-z][a-z0-9_-]{0,63}$")

#: Limits (spec/FORMAT.md, "Limits").
MAX_COLUMNS = 1024
MAX_BRUSHES = 65536
MAX_HEADER_BYTES = 16 * 1024 * 1024


def check_version(major: int, minor: int, name: str | None = None) -> None:
    """Refuse a stream of a major version this reader does not read (spec 6); any minor version is read.

    Raises
    ------
    StrokeError
        'version', naming the stream's version and the versions this reader reads.
    """
    if major > FORMAT_MAJOR:
        raise StrokeError("version", f"stream is format version {major}.{minor}; this reader reads "
                                     f"{FORMAT_MAJOR}.x (up to {FORMAT_MAJOR}.{FORMAT_MINOR}): upgrade strokefmt", name)
    if major != FORMAT_MAJOR:
        raise StrokeError("version", f"stream is format version {major}.{minor}, which never existed", name)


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
            try:
                return 360.0 / self.sides()
            except StrokeError:
                pass  # a renderer refuses it; as a direction it has no symmetry to honour
        return 360.0

    def sides(self) -> int:
        """The ``sides`` parameter (a polygon's), checked: an integer in 3 .. MAX_POLYGON_SIDES.

        Raises
        ------
        StrokeError
            'value', naming the brush.
        """
        sides = self.params.get("sides", DEFAULT_POLYGON_SIDES)
        if isinstance(sides, bool) or not isinstance(sides, int) or not 3 <= sides <= MAX_POLYGON_SIDES:
            raise StrokeError("value", f"brush {self.name!r}: sides {sides!r} is not an integer in "
                                       f"3..{MAX_POLYGON_SIDES}")
        return sides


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
        return (self.columns == other.columns
                and [b.to_json() for b in self.brushes] == [b.to_json() for b in other.brushes]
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
            obj = read_json(data.decode("utf-8"))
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
            if not finite_number(value) or value <= 0:
                raise StrokeError("header", f"canvas {name} must be a positive number, not {shown(value)}")
        if self.units not in UNITS:
            raise StrokeError("header", f"canvas units {self.units!r} unknown; use one of {', '.join(UNITS)}")
        if self.colorspace not in COLORSPACES:
            raise StrokeError("header", f"colour space {self.colorspace!r} unknown; use one of {', '.join(COLORSPACES)}")
        bg = self.background
        if len(bg) != 4 or not all(finite_number(v) for v in bg):
            raise StrokeError("header", f"background must be 4 finite numbers (r g b a), not "
                                        f"[{', '.join(shown(v) for v in bg)}]")
        bounds = [*colour_range(self.colorspace), (0.0, 1.0)]
        for channel, value, (lo, hi) in zip("rgba", bg, bounds):
            if (lo is not None and value < lo) or (hi is not None and value > hi):
                where = "" if channel == "a" else f"in {self.colorspace} "
                rule = f"in [{lo:g}, {hi:g}]" if hi is not None else f">= {lo:g}"
                raise StrokeError("value", f"background {channel} is {shown(value)}; {where}it must be {rule}")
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
                raise StrokeError("header", f"texture brush {b.name!r} has no path (a string naming its image)")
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


def default_columns(extra=()) -> list:
    """The core columns (and ``extra`` standard or custom ones) with default types."""
    return [(n, default_type(n)) for n in (*CORE_COLUMNS, *extra)]
