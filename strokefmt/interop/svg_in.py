"""primitive's and Geometrize's SVG files as paintings.

Both write one element a shape, in painter's order, with its colour as ``fill`` (or ``stroke`` for lines and
curves) and an opacity attribute (primitive: ``main.go`` and ``primitive/*.go``, ``SVG()``; Geometrize:
``geometrize/exporter/svgexporter.cpp``): ``rect``, ``ellipse``, ``circle``, ``polygon``, ``line``,
``polyline`` and ``path`` (``M x y Q cx cy x y``), inside groups whose ``transform`` (``translate``,
``rotate``, ``scale``, ``matrix``) places them; primitive scales its working resolution up with
``scale(s) translate(0.5 0.5)`` and writes the background as a first ``rect`` over the whole canvas.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET

from strokefmt.format.errors import StrokeError
from strokefmt.interop import shapes
from strokefmt.interop.shapes import MAX_SHAPES

#: Deepest nesting of groups read (the writers nest one or two; the walk recurses once a level).
MAX_DEPTH = 256
_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
IDENTITY = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)  # a, b, c, d, e, f of SVG's matrix(a b c d e f)


def numbers(text: str, name: str, count: int | None = None) -> list:
    values = [float(v) for v in _NUMBER.findall(text or "")]
    if (count is not None and len(values) != count) or not all(math.isfinite(v) for v in values):
        wanted = "a list of" if count is None else ("a" if count == 1 else str(count))
        raise StrokeError("value", f"{name}: {text!r} is not {wanted} finite number{'' if count == 1 else 's'}")
    return values


def compose(m, n):
    """The affine map m after n (both as SVG's six numbers)."""
    a, b, c, d, e, f = m
    p, q, r, s, t, u = n
    return (a * p + c * q, b * p + d * q, a * r + c * s, b * r + d * s, a * t + c * u + e, b * t + d * u + f)


def parse_transform(text: str):
    """SVG's ``transform`` attribute as one affine map."""
    m = IDENTITY
    for name, args in re.findall(r"(matrix|translate|scale|rotate|skewX|skewY)\s*\(([^)]*)\)", text or ""):
        v = numbers(args, f"transform {name}")
        if name == "matrix" and len(v) == 6:
            n = tuple(v)
        elif name == "translate" and len(v) in (1, 2):
            n = (1, 0, 0, 1, v[0], v[1] if len(v) > 1 else 0)
        elif name == "scale" and len(v) in (1, 2):
            n = (v[0], 0, 0, v[1] if len(v) > 1 else v[0], 0, 0)
        elif name == "rotate" and len(v) in (1, 3):
            t = math.radians(v[0])
            n = (math.cos(t), math.sin(t), -math.sin(t), math.cos(t), 0, 0)
            if len(v) == 3:
                n = compose(compose((1, 0, 0, 1, v[1], v[2]), n), (1, 0, 0, 1, -v[1], -v[2]))
        elif name in ("skewX", "skewY") and len(v) == 1:
            k = math.tan(math.radians(v[0]))
            n = (1, 0, k, 1, 0, 0) if name == "skewX" else (1, k, 0, 1, 0, 0)
        else:
            raise StrokeError("value", f"transform {name}({args}): wrong number of values")
        m = compose(m, n)
    return m


def apply(m, x: float, y: float):
    a, b, c, d, e, f = m
    return (a * x + c * y + e, b * x + d * y + f)


def vector(m, x: float, y: float):
    a, b, c, d, _, _ = m
    return (a * x + c * y, b * x + d * y)


def colour_of(element, inherited: dict, key: str) -> dict | None:
    """The element's ``fill`` or ``stroke`` with its opacity, as r, g, b, a in 0..1; None for ``none``."""
    value = element.get(key, inherited.get(key))
    opacity = element.get(f"{key}-opacity", inherited.get(f"{key}-opacity", "1"))
    if value is None or value.strip() == "none":
        return None
    value = value.strip()
    if value.startswith("#") and len(value) in (4, 7):
        digits = value[1:] if len(value) == 7 else "".join(ch * 2 for ch in value[1:])
        rgb = [int(digits[i:i + 2], 16) / 255 for i in (0, 2, 4)]
    elif value.startswith("rgb("):
        rgb = [v / 255 for v in numbers(value[4:-1], key, 3)]
    else:
        from strokefmt.format.colour_names import parse_colour
        try:
            rgb = parse_colour(value)[:3]
        except ValueError:
            raise StrokeError("value", f"{key} {value!r}: expected #rrggbb, rgb(r,g,b) or a CSS name") from None
    alpha = numbers(opacity, f"{key}-opacity", 1)[0]
    return dict(r=min(max(rgb[0], 0), 1), g=min(max(rgb[1], 0), 1), b=min(max(rgb[2], 0), 1),
                a=min(max(alpha, 0.0), 1.0))


def _length(element, name: str, default: float | None = None) -> float:
    value = element.get(name)
    if value is None:
        if default is None:
            raise StrokeError("value", f"<{_tag(element)}> has no {name}")
        return default
    return numbers(value.replace("px", ""), f"<{_tag(element)}> {name}", 1)[0]


def _tag(element) -> str:
    return element.tag.rsplit("}", 1)[-1]


def _points(element, m) -> list:
    v = numbers(element.get("points", ""), f"<{_tag(element)}> points")
    if len(v) % 2 or len(v) < 4:
        raise StrokeError("value", f"<{_tag(element)}> points: an even number of coordinates, two points at least")
    return [apply(m, v[i], v[i + 1]) for i in range(0, len(v), 2)]


def _quadratic(element, m, width, colour) -> list:
    d = element.get("d", "")
    if not re.fullmatch(r"\s*M[\s\d.,eE+-]+Q[\s\d.,eE+-]+", d):
        raise StrokeError("value", f"<path d={d[:40]!r}>: only 'M x y Q cx cy x y' (a quadratic Bezier) is read")
    v = numbers(d, "<path> d", 6)
    return shapes.quadratic(apply(m, v[0], v[1]), apply(m, v[2], v[3]), apply(m, v[4], v[5]), width, colour)


def shape_records(element, m, inherited: dict) -> list:
    """The records of one shape element under the transform ``m``; [] for elements that draw nothing."""
    tag = _tag(element)
    fill, stroke = colour_of(element, inherited, "fill"), colour_of(element, inherited, "stroke")
    scale = math.sqrt(abs(m[0] * m[3] - m[1] * m[2]))
    width = float(element.get("stroke-width", inherited.get("stroke-width", "1")).replace("px", "")) * scale
    line_colour = stroke or fill
    if tag == "rect" and fill:
        x, y, w, h = (_length(element, k, 0.0) for k in ("x", "y", "width", "height"))
        return shapes.oriented("rect", apply(m, x + w / 2, y + h / 2), vector(m, w / 2, 0), vector(m, 0, h / 2), fill)
    if tag in ("ellipse", "circle") and fill:
        cx, cy = _length(element, "cx", 0.0), _length(element, "cy", 0.0)
        rx = _length(element, "r") if tag == "circle" else _length(element, "rx")
        ry = rx if tag == "circle" else _length(element, "ry")
        return shapes.oriented("ellipse", apply(m, cx, cy), vector(m, rx, 0), vector(m, 0, ry), fill)
    if tag == "polygon" and fill:
        return shapes.polygon(_points(element, m), fill)
    if tag == "polyline" and line_colour:
        return shapes.polyline(_points(element, m), width, line_colour)
    if tag == "line" and line_colour:
        ends = [apply(m, _length(element, f"x{k}", 0.0), _length(element, f"y{k}", 0.0)) for k in (1, 2)]
        return shapes.polyline(ends, width, line_colour)
    if tag == "path" and stroke:
        return _quadratic(element, m, width, stroke)
    return []


INHERITED = ("fill", "fill-opacity", "stroke", "stroke-opacity", "stroke-width")


def walk(element, m, inherited, out: list, depth: int = 0) -> None:
    """Every shape under ``element``, in document order, into ``out``."""
    if depth > MAX_DEPTH:
        raise StrokeError("limit", f"groups nested more than {MAX_DEPTH} deep")
    for child in element:
        tag = _tag(child)
        here = compose(m, parse_transform(child.get("transform", "")))
        attrs = {**inherited, **{k: child.get(k) for k in INHERITED if child.get(k) is not None}}
        if tag == "g":
            walk(child, here, attrs, out, depth + 1)
        else:
            out.extend(shape_records(child, here, inherited))
        if len(out) > MAX_SHAPES:
            raise StrokeError("limit", f"more than {MAX_SHAPES} shapes")


def read_svg(data: bytes, name: str):
    """The painting of a primitive or Geometrize SVG document (``name`` for messages)."""
    try:
        root = ET.fromstring(data)
    except ET.ParseError as exc:
        raise StrokeError("syntax", f"not an SVG document: {exc}", name) from None
    if _tag(root) != "svg":
        raise StrokeError("syntax", f"the root element is <{_tag(root)}>, not <svg>", name)
    try:
        return _painting(root)
    except StrokeError as exc:
        raise StrokeError(exc.code, exc.message, name) from None


def _painting(root):
    m = IDENTITY
    view = root.get("viewBox")
    if view:
        vx, vy, w, h = numbers(view, "viewBox", 4)
        m = (1, 0, 0, 1, -vx, -vy)
    else:
        w, h = _length(root, "width"), _length(root, "height")
    if not (w > 0 and h > 0):
        raise StrokeError("value", f"canvas {w} x {h}: both sides must be positive")
    records: list = []
    walk(root, m, {}, records)
    background, records = shapes.split_background(records, w, h)
    return shapes.to_painting(records, w, h, background)
