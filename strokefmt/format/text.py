"""The text encoding (spec/FORMAT.md, "Text encoding").

A member looks like this::

    #strokes 1.0
    #canvas 1024 640 px
    #colorspace srgb
    #background 1 1 1 1
    #brush circle
    #types f32 f32 f32 f32 f32 f32 f32 f32 u16
    # x y r g b a size direction shape
    512 320 0.9 0.2 0.1 1 24 45 circle
    #end 1

Floats are written with the fewest significant digits that read back to the
same value (:func:`format_float32`), so binary -> text -> binary is
byte-identical.
"""

from __future__ import annotations

import re

import numpy as np

from strokefmt.format.binary import MemberWriter
from strokefmt.format.decimal import float32_precisions, format_float64
from strokefmt.format.errors import StrokeError
from strokefmt.format.schema import (
    FORMAT_MAJOR,
    STANDARD_BRUSHES,
    Brush,
    Header,
    check_version,
    default_type,
)
from strokefmt.format.text_data import _END_RE, MAX_LINE, iter_chunks  # noqa: F401 - iter_chunks: the reader's half, for stream.py
from strokefmt.format.values import MAX_JSON_DEPTH, canonical_json, read_json

MAGIC = b"#strokes"

_VERSION_RE = re.compile(rb"^#strokes (\d{1,3})\.(\d{1,3})\s*$")
_KEYWORD_RE = re.compile(r"^#([a-z][a-z0-9_-]*)(?:[ \t](.*))?$")
#: A line that begins with the word #end: an end line (_END_RE), or a malformed one wherever it stands.
_END_WORD_RE = re.compile(rb"#end(?:[ \t\r\n]|$)")


# -- numbers --------------------------------------------------------------------
#: How deep a header line's JSON may nest: the binary header's limit less the levels above the value there
#: (the header object; for meta also the meta object; for a brush also the brush list, the parameters being
#: members of the brush's object), so that every text header has a binary twin (spec 7).
DEPTH_OF = {"meta": MAX_JSON_DEPTH - 2, "brush": MAX_JSON_DEPTH - 2, "field": MAX_JSON_DEPTH - 1}


def parse_json(text: str, what: str, depth: int = MAX_JSON_DEPTH):
    """Parse a JSON value of a header line (numbers must be finite)."""
    try:
        return read_json(text, depth)
    except ValueError as exc:
        shown = text if len(text) <= 80 else text[:77] + "..."
        raise StrokeError("header", f"{what}: {shown!r} is not valid JSON ({exc})") from None


def _number(token: str, what: str):
    value = parse_json(token, what)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise StrokeError("header", f"{what}: {token!r} is not a number")
    return value


def _column_formats(header: Header):
    fmts = []
    for name, typ in header.columns:
        if name == "shape":
            fmts.append("%s")
        elif typ == "f32":
            fmts.append("%.*g")
        elif typ == "f64":
            fmts.append("%s64")
        else:
            fmts.append("%d")
    return fmts


def format_records(records: np.ndarray, header: Header) -> str:
    """The data lines of ``records`` in the text encoding."""
    n = len(records)
    if n == 0:
        return ""
    fmts = _column_formats(header)
    nargs = sum(2 if f == "%.*g" else 1 for f in fmts)
    args = np.empty((n, nargs), dtype=object)
    k = 0
    names = None
    for (name, typ), fmt in zip(header.columns, fmts):
        col = records[name]
        if name == "shape":
            if names is None:
                names = np.array(header.brush_names, dtype=object)
            args[:, k] = names[col]
            k += 1
        elif fmt == "%.*g":
            args[:, k] = float32_precisions(col)
            args[:, k + 1] = col.astype(np.float64)
            k += 2
        elif fmt == "%s64":
            args[:, k] = [format_float64(v) for v in col.tolist()]
            k += 1
        else:
            args[:, k] = col
            k += 1
    line = " ".join("%s" if f == "%s64" else f for f in fmts) + "\n"
    return (line * n) % tuple(args.ravel().tolist())


def format_header(header: Header) -> str:
    """The header lines of ``header`` in the text encoding."""
    lines = [f"#strokes {FORMAT_MAJOR}.{header.write_minor()}",
             f"#canvas {canonical_json(header.width)} {canonical_json(header.height)} {header.units}",
             f"#colorspace {header.colorspace}",
             "#background " + " ".join(canonical_json(v) for v in header.background)]
    for brush in header.brushes:
        lines.append(f"#brush {brush.name}" + (" " + canonical_json(brush.params) if brush.params else ""))
    for key, value in header.meta.items():
        lines.append(f"#meta {key} {canonical_json(value)}")
    for entry in header.history:
        lines.append(f"#history {entry}")
    for key, value in header.extra.items():
        lines.append(f"#{key} {canonical_json(value)}")
    lines.append("#types " + " ".join(t for _, t in header.columns))
    lines.append("# " + " ".join(header.names))
    return "\n".join(lines) + "\n"


class TextWriter(MemberWriter):
    """Write one text member: header, data lines, ``#end N``."""

    def __init__(self, out, header: Header):
        super().__init__(out, header)
        self.out.write(format_header(header).encode("utf-8"))

    def write(self, records: np.ndarray) -> None:
        self.check(records)
        for start in range(0, len(records), 65536):
            part = records[start:start + 65536]
            self.out.write(format_records(part, self.header).encode("ascii"))
            self.count += len(part)

    def close(self) -> None:
        self.out.write(f"#end {self.count}\n".encode("ascii"))


# -- reading --------------------------------------------------------------------
def read_header(src) -> Header:
    """Parse the header lines of a text member from ``src``."""
    first = src.readline(MAX_LINE)
    if not first.endswith(b"\n"):
        raise StrokeError("truncated", "stream ends inside its first line", src.name)
    m = _VERSION_RE.match(first.rstrip(b"\n"))
    if not m:
        raise StrokeError("header", f"first line {first[:40]!r} is not '#strokes MAJOR.MINOR'", src.name)
    major, minor = int(m.group(1)), int(m.group(2))
    check_version(major, minor, src.name)
    lines = []
    lineno = 1
    total = len(first)
    while True:
        peek = src.peek(1)
        if not peek:
            raise StrokeError("truncated", f"line {lineno + 1}: stream ends inside the header (no '#end'): was "
                                           "it cut or its writer killed?", src.name)
        if peek != b"#":
            break
        line = src.readline(MAX_LINE)
        if _END_RE.match(line.rstrip(b"\n")):
            src.unread(line)
            break
        lineno += 1
        if len(line.rstrip(b"\n")) > MAX_LINE:
            raise StrokeError("limit", f"line {lineno} is longer than {MAX_LINE} bytes", src.name)
        if _END_WORD_RE.match(line):
            raise StrokeError("syntax", f"line {lineno}: {line[:40].decode(errors='replace').rstrip()!r}: the "
                                        "count of '#end' is decimal digits", src.name)
        total += len(line)
        if total > 16 * 1024 * 1024:
            raise StrokeError("limit", "text header exceeds 16 MiB", src.name)
        if not line.endswith(b"\n"):
            raise StrokeError("truncated", f"line {lineno}: stream ends inside the header", src.name)
        try:
            text = line.decode("utf-8").rstrip("\r\n")
        except UnicodeDecodeError:
            raise StrokeError("header", f"line {lineno}: not UTF-8", src.name) from None
        lines.append((lineno, text))
    try:
        header = _parse_header_lines(lines, minor)
        header.validate()
    except StrokeError as exc:
        raise exc.with_source(src.name)
    return header, lineno


def _parse_header_lines(lines, minor: int) -> Header:
    if not lines or not lines[-1][1].startswith("# "):
        where = f"line {lines[-1][0]}" if lines else "line 2"
        raise StrokeError("header", f"{where}: the last header line must name the columns ('# x y r g b a "
                                    "size direction shape ...')")
    names = lines[-1][1][2:].split()
    fields = dict(width=None, height=None, units="px", colorspace="srgb", background=(1, 1, 1, 1))
    brushes, meta, history, extra, types = [], {}, [], {}, None
    seen = set()
    for lineno, text in lines[:-1]:
        if text.startswith("# ") or text == "#":
            continue  # a comment
        m = _KEYWORD_RE.match(text)
        if not m or m.group(2) is None:  # (a keyword and no space or tab after it: '#history' alone)
            raise StrokeError("header", f"line {lineno}: {text[:60]!r} is not a header line")
        key, rest = m.group(1), m.group(2) or ""
        where = f"line {lineno}"
        single = key in ("canvas", "colorspace", "background", "types")
        if single and key in seen:
            raise StrokeError("header", f"{where}: #{key} appears twice")
        seen.add(key)
        types = _header_keyword(key, rest, text, where, fields, brushes, meta, history, extra) or types
    if fields["width"] is None:
        raise StrokeError("header", "no '#canvas WIDTH HEIGHT [UNITS]' line")
    if types is None:
        types = [default_type(n) for n in names]
    elif len(types) != len(names):
        raise StrokeError("header", f"#types lists {len(types)} types for {len(names)} columns")
    return Header(columns=list(zip(names, types)), brushes=brushes or [Brush(n) for n in STANDARD_BRUSHES],
                  meta=meta, history=history, extra=extra, minor=minor, **fields)


def _header_keyword(key, rest, text, where, fields, brushes, meta, history, extra):
    """Take one ``#KEY VALUE`` header line into the header's parts; returns the column types of ``#types``."""
    if key == "canvas":
        parts = rest.split()
        if len(parts) not in (2, 3):
            raise StrokeError("header", f"{where}: '#canvas WIDTH HEIGHT [UNITS]', not {text!r}")
        fields["width"] = _number(parts[0], where)
        fields["height"] = _number(parts[1], where)
        if len(parts) == 3:
            fields["units"] = parts[2]
    elif key == "colorspace":
        fields["colorspace"] = rest.strip()
    elif key == "background":
        parts = rest.split()
        if len(parts) != 4:
            raise StrokeError("header", f"{where}: '#background R G B A', not {text!r}")
        fields["background"] = tuple(_number(p, where) for p in parts)
    elif key == "brush":
        name, _, params = rest.strip().partition(" ")
        params = parse_json(params, where, DEPTH_OF["brush"]) if params.strip() else {}
        if not isinstance(params, dict):
            raise StrokeError("header", f"{where}: brush parameters must be a JSON object")
        if "name" in params:  # its binary twin would name the brush twice
            raise StrokeError("header", f"{where}: brush parameters cannot hold a 'name'")
        brushes.append(Brush(name, params))
    elif key == "meta":
        mkey, _, value = rest.partition(" ")
        if mkey in meta:
            raise StrokeError("header", f"{where}: meta key {mkey!r} appears twice")
        meta[mkey] = parse_json(value, where, DEPTH_OF["meta"])
    elif key == "history":
        history.append(rest)
    elif key == "types":
        return rest.split()
    elif key in ("strokes", "end"):
        raise StrokeError("header", f"{where}: #{key} inside a header")
    else:
        if key in extra:
            raise StrokeError("header", f"{where}: #{key} appears twice")
        extra[key] = parse_json(rest, where, DEPTH_OF["field"])
    return None


