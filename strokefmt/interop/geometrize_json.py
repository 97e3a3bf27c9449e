"""Geometrize's JSON shape list (``geometrize/exporter/shapejsonexporter.cpp``) in and out.

The document is ``{"shapes": [{"type": T, "data": [...], "color": [r, g, b, a], "score": s}, ...]}`` with
colours in 0..255 and the types and data of the C++ library's ``ShapeTypes`` and ``getRawShapeData``:

| type | shape | data |
|---|---|---|
| 1 | rectangle | x1, y1, x2, y2 |
| 2 | rotated rectangle | x1, y1, x2, y2, angle (degrees, about the centre, clockwise as displayed) |
| 4 | triangle | x1, y1, x2, y2, x3, y3 |
| 8 | ellipse | x, y, rx, ry |
| 16 | rotated ellipse | x, y, rx, ry, angle |
| 32 | circle | x, y, r |
| 64 | line | x1, y1, x2, y2 |
| 128 | quadratic Bezier | x1, y1, cx, cy, x2, y2 |
| 256 | polyline | x1, y1, x2, y2, ... |

Geometrize's Haxe and JavaScript ports number the same shapes 0 to 8 in this order; a type of 0, 3, 5, 6 or 7,
or a 1, 2, 4 or 8 whose data has the other numbering's length, is read in theirs.  Lines, curves and polylines
are one pixel wide, as Geometrize draws them.
"""

from __future__ import annotations

import json
import math

from strokefmt.format.columns import FLOAT32_MAX
from strokefmt.format.errors import StrokeError
from strokefmt.interop import shapes
from strokefmt.interop.shapes import MAX_SHAPES

FLAGS = {1: "rectangle", 2: "rotated rectangle", 4: "triangle", 8: "ellipse", 16: "rotated ellipse", 32: "circle",
         64: "line", 128: "quadratic", 256: "polyline"}
ORDER = list(FLAGS.values())
LENGTHS = {"rectangle": 4, "rotated rectangle": 5, "triangle": 6, "ellipse": 4, "rotated ellipse": 5, "circle": 3,
           "line": 4, "quadratic": 6}


def kind_of(entry_type, data) -> str:
    """The shape a type number names, in the C++ library's flags or the ports' 0..8 (see the module's table)."""
    flag = FLAGS.get(entry_type)
    port = ORDER[entry_type] if isinstance(entry_type, int) and 0 <= entry_type < len(ORDER) else None
    if flag and (LENGTHS.get(flag) in (None, len(data)) or port is None or LENGTHS.get(port) != len(data)):
        return flag
    if port:
        return port
    raise StrokeError("value", f"shape type {entry_type!r} is not one of Geometrize's")


def _turn(angle: float, x: float, y: float):
    t = math.radians(angle)
    return (x * math.cos(t) - y * math.sin(t), x * math.sin(t) + y * math.cos(t))


def entry_records(kind: str, d: list, colour: dict) -> list:
    if kind in ("rectangle", "rotated rectangle"):
        x1, y1, x2, y2 = d[:4]
        angle = d[4] if kind == "rotated rectangle" else 0.0
        centre = ((x1 + x2) / 2, (y1 + y2) / 2)
        return shapes.oriented("rect", centre, _turn(angle, abs(x2 - x1) / 2, 0), _turn(angle, 0, abs(y2 - y1) / 2),
                               colour)
    if kind in ("ellipse", "rotated ellipse"):
        angle = d[4] if kind == "rotated ellipse" else 0.0
        return shapes.oriented("ellipse", (d[0], d[1]), _turn(angle, d[2], 0), _turn(angle, 0, d[3]), colour)
    if kind == "circle":
        return shapes.circle((d[0], d[1]), d[2], colour)
    if kind == "triangle":
        return shapes.polygon([(d[0], d[1]), (d[2], d[3]), (d[4], d[5])], colour)
    if kind == "line":
        return shapes.polyline([(d[0], d[1]), (d[2], d[3])], 1.0, colour)
    if kind == "quadratic":
        return shapes.quadratic((d[0], d[1]), (d[2], d[3]), (d[4], d[5]), 1.0, colour)
    if len(d) < 4 or len(d) % 2:
        raise StrokeError("value", "a polyline needs an even number of coordinates, two points at least")
    return shapes.polyline([(d[i], d[i + 1]) for i in range(0, len(d), 2)], 1.0, colour)


def read_geometrize_json(data: bytes, name: str, width: float | None = None, height: float | None = None):
    """The painting of a Geometrize JSON document; the canvas is ``width`` x ``height``, or the shapes' extent."""
    from strokefmt.format.values import read_json
    try:
        doc = read_json(data.decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as exc:
        raise StrokeError("syntax", f"not JSON: {exc}", name) from None
    entries = doc.get("shapes") if isinstance(doc, dict) else doc
    if not isinstance(entries, list):
        raise StrokeError("syntax", "expected {\"shapes\": [...]} or a list of shapes", name)
    if len(entries) > MAX_SHAPES:
        raise StrokeError("limit", f"{len(entries)} shapes, more than {MAX_SHAPES}", name)
    records = []
    for i, entry in enumerate(entries):
        try:
            records.extend(_entry(entry))
        except StrokeError as exc:
            raise StrokeError(exc.code, f"shape {i}: {exc.message}", name) from None
    if width is None or height is None:
        width, height = canvas_of(entries) or (max([r["x"] + r["size"] / 2 for r in records] + [1.0]),
                                               max([r["y"] + r["size"] / 2 for r in records] + [1.0]))
    background, records = shapes.split_background(records, width, height)
    return shapes.to_painting(records, width, height, background)


def canvas_of(entries: list):
    """The canvas (w, h) Geometrize's background says, or None: every front end writes first an opaque
    rectangle of the image's average colour from (0, 0) over the whole image, its far corner (w, h) in the C++
    command line and (w - 1, h - 1) in the Haxe and JavaScript ones, whose shapes then reach that corner too
    (theirs stay within pixels 0..w - 1, as the C++ one's do): the ports' when the shapes' x (or y) coordinates
    are whole numbers within the corner's and reach it.  (strokes-export writes the C++ one's.)"""
    first = entries[0] if entries else None
    if not isinstance(first, dict) or not isinstance(first.get("data"), list) or len(first["data"]) < 4:
        return None
    kind = kind_of(first.get("type"), first["data"])
    d = first["data"]
    level = kind == "rectangle" or (kind == "rotated rectangle" and len(d) == 5 and d[4] % 180 == 0)
    color = first.get("color")
    if not level or d[0] != 0 or d[1] != 0 or not isinstance(color, list) or len(color) != 4 or color[3] < 255:
        return None
    x2, y2 = d[2], d[3]
    if not all(isinstance(v, (int, float)) and math.isfinite(v) and v >= 1 for v in (x2, y2)):
        return None
    xs, ys = _coordinates(entries[1:])
    haxe = xs and all(float(v).is_integer() and 0 <= v <= x2 for v in xs) and x2 in xs \
        or ys and all(float(v).is_integer() and 0 <= v <= y2 for v in ys) and y2 in ys
    return (x2 + 1, y2 + 1) if haxe and float(x2).is_integer() and float(y2).is_integer() else (x2, y2)


#: Which data values of each shape are x and which y coordinates (the rest are radii or an angle).
COORDINATES = {"rectangle": ((0, 2), (1, 3)), "rotated rectangle": ((0, 2), (1, 3)), "triangle": ((0, 2, 4), (1, 3, 5)),
               "ellipse": ((0,), (1,)), "rotated ellipse": ((0,), (1,)), "circle": ((0,), (1,)),
               "line": ((0, 2), (1, 3)), "quadratic": ((0, 2, 4), (1, 3, 5))}


def _coordinates(entries: list):
    """The x and the y coordinates of the shapes (each axis alone: issue 37, a shape at y = 256 on a 256 px wide
    image is not one that reaches its right edge); the entries that are not well-formed shapes are passed by."""
    xs, ys = [], []
    for e in entries:
        d = e.get("data") if isinstance(e, dict) else None
        if not isinstance(d, list) or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in d):
            continue
        try:
            kind = kind_of(e.get("type"), d)
        except StrokeError:
            continue
        x_at, y_at = COORDINATES.get(kind, (range(0, len(d), 2), range(1, len(d), 2)))
        xs.extend(d[i] for i in x_at if i < len(d))
        ys.extend(d[i] for i in y_at if i < len(d))
    return xs, ys


def _entry(entry) -> list:
    if not isinstance(entry, dict) or not isinstance(entry.get("data"), list) or not isinstance(entry.get("color"), list):
        raise StrokeError("syntax", "a shape is {\"type\": T, \"data\": [...], \"color\": [r, g, b, a]}")
    d, c = entry["data"], entry["color"]
    if not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in d + c):
        raise StrokeError("value", "data and color must be finite numbers")
    if len(c) != 4:
        raise StrokeError("value", f"color has {len(c)} values, not r, g, b, a")
    if not all(0 <= v <= 255 for v in c):
        raise StrokeError("value", f"color {c}: each value must be in 0..255")
    if not all(abs(v) <= FLOAT32_MAX for v in d):
        raise StrokeError("value", f"data {max(d, key=abs):g}: beyond a 32-bit float's range")
    kind = kind_of(entry.get("type"), d)
    if kind in LENGTHS and len(d) != LENGTHS[kind]:
        raise StrokeError("value", f"a {kind} has {LENGTHS[kind]} data values, not {len(d)}")
    colour = dict(r=min(max(c[0] / 255, 0), 1), g=min(max(c[1] / 255, 0), 1), b=min(max(c[2] / 255, 0), 1),
                  a=min(max(c[3] / 255, 0), 1))
    return entry_records(kind, d, colour)


def _simple(corners) -> bool:
    """Whether the quadrilateral through ``corners`` does not cross itself (its two pairs of opposite edges do
    not meet), so that it is the two triangles either side of its diagonal 0-2, and is convex at 0 and 2."""
    def side(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])

    def cross(a, b, c, d):
        return side(a, b, c) * side(a, b, d) < 0 and side(c, d, a) * side(c, d, b) < 0
    p0, p1, p2, p3 = corners
    # simple, and the diagonal 0-2 inside it: 1 and 3 on opposite sides of it
    return not cross(p0, p1, p2, p3) and not cross(p1, p2, p3, p0) and side(p0, p2, p1) * side(p0, p2, p3) < 0


def _number(value: float):
    """A whole number as an int (Geometrize writes its background's corner so), else rounded to 4 places."""
    return int(value) if float(value).is_integer() else round(float(value), 4)


def write_geometrize_json(painting) -> tuple:
    """Geometrize's JSON of ``painting`` (sRGB): its background first, as the opaque rectangle over the canvas
    Geometrize's own files begin with (so a round trip keeps every shape), then rects as rotated rectangles,
    ellipses as rotated ellipses, circles, three-cornered ``fill`` strokes as triangles, four-cornered ones as
    the two triangles either side of a diagonal (when the polygon does not cross itself), path strokes as
    polylines (Geometrize's are one pixel wide).  Returns the document's bytes and how many strokes it could
    not hold (other brushes, a crossed four-cornered polygon), left out."""
    from strokefmt.format.paths import runs
    from strokefmt.format.values import DEFAULT_THINNESS, stroke_width

    h, s = painting.header, painting.strokes
    if h.colorspace != "srgb":
        raise StrokeError("usage", f"Geometrize's colours are sRGB; convert the {h.colorspace} painting first "
                                   "(strokes-cat --colorspace srgb)")
    names = h.brush_names
    thin = s["thinness"] if "thinness" in s.dtype.names else None
    # first, as every Geometrize front end writes, the background: a rectangle over the canvas, in the C++
    # command line's layout (its far corner the canvas's (w, h)), opaque as theirs is
    wash = [int(round(float(v) * 255)) for v in h.background[:3]]
    out, skipped = [{"type": 1, "data": [0, 0, _number(h.width), _number(h.height)], "color": [*wash, 255],
                     "score": 0}], 0
    for start, n in zip(*runs(s)):
        rec = s[start]
        brush = names[int(rec["shape"])]
        colour = [int(round(float(rec[c]) * 255)) for c in "rgb"] + [int(round(float(rec["a"]) * 255))]
        x, y, size, angle = (float(rec[k]) for k in ("x", "y", "size", "direction"))
        width = float(stroke_width(size, float(thin[start]) if thin is not None else DEFAULT_THINNESS))
        if n > 1:
            pts = s[start:start + n]
            if brush == "fill" and n == 3:
                entry = (4, [float(v) for p in pts for v in (p["x"], p["y"])])
            elif brush == "fill" and n == 4 and _simple([(float(p["x"]), float(p["y"])) for p in pts]):
                corners = [float(v) for p in pts for v in (p["x"], p["y"])]  # two triangles, split at 0-2
                out.append({"type": 4, "data": [round(v, 4) for v in corners[:6]], "color": colour, "score": 0})
                entry = (4, corners[:2] + corners[4:])
            elif brush == "fill":
                skipped += 1
                continue
            else:
                entry = (256, [float(v) for p in pts for v in (p["x"], p["y"])])
        elif brush == "rect":
            entry = (2, [x - size / 2, y - width / 2, x + size / 2, y + width / 2, -angle])
        elif brush == "ellipse":
            entry = (16, [x, y, size / 2, width / 2, -angle])
        elif brush == "circle":
            entry = (32, [x, y, size / 2])
        else:
            skipped += 1
            continue
        out.append({"type": entry[0], "data": [round(v, 4) for v in entry[1]], "color": colour, "score": 0})
    body = ",\n".join(json.dumps(e, separators=(",", ":")) for e in out)
    return ("{\"shapes\":\n[" + body + "\n]}\n").encode("utf-8"), skipped
