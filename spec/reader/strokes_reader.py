"""A second reader of stroke streams, written from spec/FORMAT.md alone (Python's standard library and numpy;
nothing of strokefmt), to show the spec is enough: `make test` runs it over the whole conformance suite
(spec/reader/run_suite.py).  Section numbers below are the spec's.

    read(data) -> (header: dict, records: numpy structured array)    or raises FormatError(code, message)
"""

from __future__ import annotations

import json
import math
import re
import struct

import numpy as np

MAGIC = b"\x89STK\r\n\x1a\n"                                   # 2
TEXT_MAGIC = b"#strokes"                                        # 3
TYPES = {"f32": "<f4", "f64": "<f8", "i8": "i1", "i16": "<i2", "i32": "<i4", "i64": "<i8",   # 1.2
         "u8": "u1", "u16": "<u2", "u32": "<u4", "u64": "<u8"}
CORE = [("x", "f32"), ("y", "f32"), ("r", "f32"), ("g", "f32"), ("b", "f32"), ("a", "f32"), ("size", "f32"),
        ("direction", "f32"), ("shape", "u16")]                  # 1.3
STANDARD = {"thinness": ("f32", 0, 1), "lambda1": ("f32", 0, None), "lambda2": ("f32", 0, None),   # 1.3
            "xa": ("f32",), "ya": ("f32",), "xb": ("f32",), "yb": ("f32",), "xc": ("f32",), "yc": ("f32",),
            "na": ("u32",), "nb": ("u32",), "nc": ("u32",), "area": ("u32",), "class": ("u8", 0, 3),
            "level": ("u16",), "group": ("i32",), "pair": ("i32",), "layer": ("i32",), "id": ("i64",),
            "bend": ("f32", 0, None), "unit": ("u8", 0, 2), "vertex": ("u16", 0, 65535), "shade": ("u8", 0, 4)}
COLOUR = {"srgb": [(0, 1)] * 3, "linear-srgb": [(0, None)] * 3, "lab": [(0, 100), (None, None), (None, None)]}
UNITS = ("px", "mm", "cm", "in", "pt", "1")                     # 1.1
DEFAULT_BRUSHES = ["circle", "ellipse", "rect", "line", "points", "polygon", "curve", "cone", "legacy", "curved"]
COLUMN_NAME = re.compile(r"[a-z_][a-z0-9_]{0,31}")
BRUSH_NAME = re.compile(r"[a-z][a-z0-9_-]*(:[A-Za-z0-9_.+-][A-Za-z0-9_.+/-]*)?")  # 1.5
META_KEY = re.compile(r"[a-z][a-z0-9_-]{0,63}")                 # 1.6
CONTROL = re.compile(r"[\x00-\x1f\x7f]")
MIB = 1 << 20
MAX_HEADER, MAX_LINE, MAX_CHUNK, MAX_COLUMNS, MAX_BRUSHES, MAX_DEPTH = 16 * MIB, MIB, 16 * MIB, 1024, 65536, 64
FLOAT_TOKEN = re.compile(rb"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")   # 3, number syntax
NONFINITE_TOKEN = re.compile(rb"[+-]?(?:nan|inf|infinity)", re.IGNORECASE)
INT_TOKEN = re.compile(rb"[+-]?[0-9]+")
END_LINE = re.compile(rb"#end(?:[ \t]+([0-9]+))?[ \t\r]*")
WHITE = b" \t\r\n"


class FormatError(Exception):
    def __init__(self, code: str, message: str):
        super().__init__(f"{code}: {message}")
        self.code = code


def read(data: bytes):
    """The painting of a whole stream: every member's records after the first's (4)."""
    if not data:
        raise FormatError("empty", "the input is empty")
    pos, header, parts = 0, None, []
    while True:
        member, records, pos = _member(data, pos)
        if header is None:
            header = member
        elif _layout(member) != _layout(header):
            raise FormatError("member", "a later member differs in canvas, colour space, brushes or columns")
        parts.append(records)
        while pos < len(data) and data[pos] in WHITE:
            pos += 1
        if pos == len(data):
            return header, np.concatenate(parts) if len(parts) > 1 else parts[0]


def _member(data: bytes, pos: int):
    rest = data[pos:pos + 8]
    if rest == MAGIC:
        return _binary(data, pos + 8)
    if rest == TEXT_MAGIC:
        return _text(data, pos)
    if MAGIC.startswith(rest) or TEXT_MAGIC.startswith(rest):  # the input ends inside a magic
        raise FormatError("truncated", "the stream ends inside its magic")
    raise FormatError("bad-magic", "neither a binary nor a text stroke stream")


def _layout(h: dict):
    return (h["width"], h["height"], h["units"], h["colorspace"],
            [(b["name"], b["params"]) for b in h["brushes"]], h["columns"])


# -- the header's JSON and its rules (1.5, 1.6, 2.1, 7) --------------------------------------------------------
def parse_json(text: str, depth: int):
    def unique(pairs):
        if len({k for k, _ in pairs}) != len(pairs):
            raise FormatError("header", "a member name appears twice in an object")
        return dict(pairs)

    def number(text):
        value = float(text)
        if not math.isfinite(value):
            raise FormatError("header", f"{text} is not a finite binary64 number")
        return value

    def integer(text):
        value = int(text)
        return value if abs(value) < 2 ** 53 else number(text)

    level = deepest = 0
    for m in re.finditer(r'"(?:[^"\\]|\\.)*"|[\[{]|[\]}]', text):
        token = m.group()
        if token in "[{":
            level += 1
            deepest = max(deepest, level)
        elif token in "]}":
            level -= 1
    if deepest > depth:
        raise FormatError("header", f"JSON nested more than {depth} deep")

    def constant(name):
        raise FormatError("header", f"{name} is not a JSON number")
    try:
        value = json.loads(text, object_pairs_hook=unique, parse_float=number, parse_int=integer,
                           parse_constant=constant)
        json.dumps(value, ensure_ascii=False).encode("utf-8")  # a lone surrogate is no character
    except (ValueError, UnicodeEncodeError, RecursionError) as exc:
        raise FormatError("header", f"not JSON: {exc}") from None
    return value


def finite_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def check_header(h: dict) -> dict:
    """Every header rule of 1.3-1.6 and 7; returns ``h`` with its dtype."""
    if not (finite_number(h["width"]) and finite_number(h["height"]) and h["width"] > 0 and h["height"] > 0):
        raise FormatError("header", "the canvas needs a positive width and height")
    if h["units"] not in UNITS:
        raise FormatError("header", f"unknown units {h['units']!r}")
    if h["colorspace"] not in COLOUR:
        raise FormatError("header", f"unknown colour space {h['colorspace']!r}")
    bg = h["background"]
    if not isinstance(bg, list) or len(bg) != 4 or not all(finite_number(v) for v in bg):
        raise FormatError("header", "the background is four finite numbers")
    for v, (lo, hi) in zip(bg, COLOUR[h["colorspace"]] + [(0, 1)]):
        if (lo is not None and v < lo) or (hi is not None and v > hi):
            raise FormatError("value", f"background value {v} is out of range")
    names = [b["name"] for b in h["brushes"]]
    for b in h["brushes"]:
        if not isinstance(b["name"], str) or len(b["name"]) > 255 or not BRUSH_NAME.fullmatch(b["name"]):
            raise FormatError("header", f"bad brush name {b['name']!r}")
        if b["name"].startswith("texture:") and not isinstance(b["params"].get("path"), str):
            raise FormatError("header", "a texture brush needs a path")
    if len(set(names)) != len(names):
        raise FormatError("header", "a brush name appears twice")
    if not isinstance(h["meta"], dict) or not all(META_KEY.fullmatch(k) for k in h["meta"]):
        raise FormatError("header", "bad meta key")
    if not isinstance(h["history"], list) or not all(isinstance(x, str) and not CONTROL.search(x)
                                                     for x in h["history"]):
        raise FormatError("header", "history is strings without control characters")
    cols = h["columns"]
    if len(cols) > MAX_COLUMNS:
        raise FormatError("limit", "more than 1024 columns")
    seen = set()
    for name, typ in cols:
        if not isinstance(name, str) or not COLUMN_NAME.fullmatch(name) or name in seen:
            raise FormatError("column", f"bad or repeated column name {name!r}")
        if not isinstance(typ, str) or typ not in TYPES:
            raise FormatError("column", f"unknown type {typ!r}")
        seen.add(name)
    types = dict(cols)
    if any(name not in types for name, _ in CORE):
        raise FormatError("column", "a core column is missing")
    if not types["shape"].startswith("u"):
        raise FormatError("column", "shape must be unsigned")
    if len(names) > MAX_BRUSHES:
        raise FormatError("limit", "more than 65536 brushes")
    if len(names) - 1 > np.iinfo(TYPES[types["shape"]]).max:
        raise FormatError("column", "more brushes than the shape column can index")
    h["dtype"] = np.dtype([(n, TYPES[t]) for n, t in cols])
    return h


def check_values(h: dict, rec: np.ndarray, previous_vertex):
    """The value rules of 1.2-1.4 and 1.7 on a run of records; returns the last vertex (or None)."""
    for name, typ in h["columns"]:
        col = rec[name]
        if typ in ("f32", "f64") and not np.isfinite(col).all():
            raise FormatError("value", f"{name} is not finite")
        lo = hi = None
        if name == "a":
            lo, hi = 0, 1
        elif name == "size":
            lo = 0
        elif name in ("r", "g", "b"):
            lo, hi = COLOUR[h["colorspace"]]["rgb".index(name)]
        elif name in STANDARD and len(STANDARD[name]) == 3:
            lo, hi = STANDARD[name][1:]
        if len(col) and ((lo is not None and col.min() < lo) or (hi is not None and col.max() > hi)):
            raise FormatError("value", f"{name} is out of range")
    if len(rec) and rec["shape"].max() >= len(h["brushes"]):
        raise FormatError("shape", "a shape index outside the brush table")
    if "vertex" not in rec.dtype.names or not len(rec):
        return previous_vertex
    v = rec["vertex"].astype(np.int64)
    before = np.concatenate([[-1 if previous_vertex is None else previous_vertex], v[:-1]])
    if ((v != 0) & (v != before + 1)).any():
        raise FormatError("value", "a vertex does not continue the path before it")
    return int(v[-1])


# -- binary (2) ---------------------------------------------------------------------------------------------
def _take(data: bytes, pos: int, n: int) -> bytes:
    if pos + n > len(data):
        raise FormatError("truncated", "the stream ends before its end marker")
    return data[pos:pos + n]


def _binary(data: bytes, pos: int):
    major, _minor, hlen = struct.unpack("<BBI", _take(data, pos, 6))
    if major != 1:
        raise FormatError("version", f"major version {major}; this reader reads 1")
    if hlen > MAX_HEADER:
        raise FormatError("limit", "a header over 16 MiB")
    if hlen < 2:
        raise FormatError("header", "a header of fewer than 2 bytes")
    try:
        obj = parse_json(_take(data, pos + 6, hlen).decode("utf-8"), MAX_DEPTH)
    except UnicodeDecodeError:
        raise FormatError("header", "the header is not UTF-8") from None
    pos += 6 + hlen
    if not isinstance(obj, dict) or not isinstance(obj.get("canvas"), dict) or "columns" not in obj:
        raise FormatError("header", "the header is an object with canvas and columns")
    for key in obj:  # members of a newer minor version are ignored, but named as a text #KEY line could be
        if not re.fullmatch(r"[a-z][a-z0-9_-]*", key):
            raise FormatError("header", f"header member name {key!r}")
    canvas, cols = obj["canvas"], obj["columns"]
    if not isinstance(cols, list) or not all(isinstance(c, list) and len(c) == 2 for c in cols):
        raise FormatError("header", "columns are [name, type] pairs")
    if set(canvas) - {"width", "height", "units"}:
        raise FormatError("header", "the canvas has width, height and units only")
    brushes = obj.get("brushes", [{"name": n} for n in DEFAULT_BRUSHES])
    if not isinstance(brushes, list) or not all(isinstance(b, dict) and "name" in b for b in brushes):
        raise FormatError("header", "brushes are objects with a name")
    h = check_header({"width": canvas.get("width"), "height": canvas.get("height"),
                      "units": canvas.get("units", "px"), "colorspace": obj.get("colorspace", "srgb"),
                      "background": obj.get("background", [1, 1, 1, 1]),
                      "brushes": [{"name": b["name"], "params": {k: v for k, v in b.items() if k != "name"}}
                                  for b in brushes],
                      "columns": [tuple(c) for c in cols], "meta": obj.get("meta", {}),
                      "history": obj.get("history", [])})
    size, parts, total, vertex = h["dtype"].itemsize, [], 0, None
    while True:
        tag = _take(data, pos, 4)
        if tag == b"DONE":
            (declared,) = struct.unpack("<Q", _take(data, pos + 4, 8))
            if declared != total:
                raise FormatError("count", f"DONE says {declared} strokes, the chunks hold {total}")
            records = np.concatenate(parts) if parts else np.zeros(0, h["dtype"])
            return h, records, pos + 12
        if tag != b"DATA":
            raise FormatError("corrupt", f"chunk tag {tag!r}")
        (n,) = struct.unpack("<I", _take(data, pos + 4, 4))
        if n == 0:
            raise FormatError("corrupt", "an empty chunk")
        if n * size > MAX_CHUNK:
            raise FormatError("limit", "a chunk over 16 MiB")
        rec = np.frombuffer(_take(data, pos + 8, n * size), h["dtype"])
        vertex = check_values(h, rec, vertex)
        parts.append(rec)
        total += n
        pos += 8 + n * size


# -- text (3) -----------------------------------------------------------------------------------------------
def _lines(data: bytes, pos: int):
    """(line without its LF and a CR before it, position after it); a last line without LF is truncated."""
    while True:
        end = data.find(b"\n", pos)
        if end < 0:
            raise FormatError("truncated", "the stream ends inside a line")
        if end - pos > MAX_LINE:
            raise FormatError("limit", "a line over 1 MiB")
        line = data[pos:end]
        yield (line[:-1] if line.endswith(b"\r") else line), end + 1
        pos = end + 1


def _text(data: bytes, pos: int):
    lines = _lines(data, pos)
    first, pos = next(lines)
    m = re.fullmatch(rb"#strokes ([0-9]+)\.([0-9]+)[ \t]*", first)
    if not m:
        raise FormatError("header", "the first line is '#strokes MAJOR.MINOR'")
    if int(m.group(1)) != 1:
        raise FormatError("version", f"major version {int(m.group(1))}; this reader reads 1")
    header_lines, size = [], len(first) + 1  # (the header's bytes, every LF counted, the first line's too)
    while True:
        if pos >= len(data):
            raise FormatError("truncated", "the stream ends inside the header")
        if data[pos:pos + 1] != b"#" or END_LINE.fullmatch(data[pos:data.find(b"\n", pos)].rstrip(b"\r")):
            break
        line, pos = next(lines)
        size += len(line) + 1
        if size > MAX_HEADER:
            raise FormatError("limit", "a text header over 16 MiB")
        if re.match(rb"#end(?:[ \t]|$)", line):
            raise FormatError("syntax", "a malformed #end line")
        try:
            header_lines.append(line.decode("utf-8"))
        except UnicodeDecodeError:
            raise FormatError("header", "a header line is not UTF-8") from None
    h = check_header(_text_header(header_lines))
    return _data(h, data, pos)


def _text_header(lines: list) -> dict:
    if not lines or not lines[-1].startswith("# "):
        raise FormatError("header", "the last header line names the columns")
    names = lines[-1][2:].split()
    h = {"units": "px", "colorspace": "srgb", "background": [1, 1, 1, 1], "meta": {}, "history": []}
    brushes, types, seen = [], None, set()
    for line in lines[:-1]:
        if line == "#" or line.startswith("# "):
            continue
        m = re.fullmatch(r"#([a-z][a-z0-9_-]*)(?:[ \t](.*))?", line)
        if not m or m.group(2) is None:
            raise FormatError("header", f"not a header line: {line[:40]!r}")
        key, value = m.group(1), m.group(2) or ""
        if key not in ("brush", "meta", "history") and key in seen:
            raise FormatError("header", f"#{key} appears twice")
        seen.add(key)
        if key == "canvas":
            parts = value.split()
            if len(parts) not in (2, 3):
                raise FormatError("header", "#canvas W H [UNITS]")
            h["width"], h["height"] = (parse_json(p, 0) for p in parts[:2])
            h["units"] = parts[2] if len(parts) == 3 else "px"
        elif key == "colorspace":
            h["colorspace"] = value.strip()
        elif key == "background":
            h["background"] = [parse_json(p, 0) for p in value.split()]
        elif key == "brush":
            name, _, params = value.strip().partition(" ")
            params = parse_json(params, MAX_DEPTH - 2) if params.strip() else {}
            if not isinstance(params, dict) or "name" in params:
                raise FormatError("header", "brush parameters are a JSON object without a name")
            brushes.append({"name": name, "params": params})
        elif key == "meta":
            mkey, _, mvalue = value.partition(" ")
            if mkey in h["meta"]:
                raise FormatError("header", f"meta key {mkey!r} appears twice")
            h["meta"][mkey] = parse_json(mvalue, MAX_DEPTH - 2)
        elif key == "history":
            h["history"].append(value)
        elif key == "types":
            types = value.split()
        elif key in ("strokes", "end"):
            raise FormatError("header", f"#{key} inside a header")
        else:
            parse_json(value, MAX_DEPTH - 1)  # a field of a newer minor version: ignored, but JSON
    if "width" not in h:
        raise FormatError("header", "no #canvas line")
    if types is not None and len(types) != len(names):
        raise FormatError("header", "#types and the column line differ in length")
    default = dict(CORE) | {n: s[0] for n, s in STANDARD.items()}
    h["columns"] = [(n, types[i] if types else default.get(n, "f32")) for i, n in enumerate(names)]
    h["brushes"] = brushes or [{"name": n, "params": {}} for n in DEFAULT_BRUSHES]
    return h


def _data(h: dict, data: bytes, pos: int):
    names = [b["name"] for b in h["brushes"]]
    rows = []
    for line, after in _lines(data, pos):
        if line.startswith(b"#"):
            m = END_LINE.fullmatch(line)
            if not m:
                raise FormatError("syntax", "only '#end' may follow the data")
            records = _records(h, rows, names)
            check_values(h, records, None)
            if m.group(1) is not None and int(m.group(1)) != len(records):
                raise FormatError("count", f"#end {int(m.group(1))}, the data hold {len(records)} strokes")
            return h, records, after
        fields = line.split()
        if fields:
            if len(fields) != len(h["columns"]):
                raise FormatError("syntax", f"{len(fields)} values for {len(h['columns'])} columns")
            rows.append(fields)
    raise FormatError("truncated", "no #end")


def _records(h: dict, rows: list, names: list) -> np.ndarray:
    rec = np.zeros(len(rows), h["dtype"])
    for k, (name, typ) in enumerate(h["columns"]):
        tokens = [row[k] for row in rows]
        if name == "shape":
            try:
                rec[name] = [names.index(t.decode("utf-8")) for t in tokens]
            except (ValueError, UnicodeDecodeError):
                raise FormatError("shape", "a brush name not in the table") from None
        elif typ in ("f32", "f64"):
            for t in tokens:
                if not (FLOAT_TOKEN.fullmatch(t) or NONFINITE_TOKEN.fullmatch(t)):
                    raise FormatError("syntax", f"{t!r} is not a number")
            with np.errstate(over="ignore"):
                rec[name] = np.array([float(t) for t in tokens], np.float64).astype(TYPES[typ])
        else:
            info = np.iinfo(TYPES[typ])
            for t in tokens:
                if not INT_TOKEN.fullmatch(t):
                    raise FormatError("syntax", f"{t!r} is not an integer")
                if not info.min <= int(t) <= info.max:
                    raise FormatError("value", f"{t!r} does not fit {typ}")
            rec[name] = [int(t) for t in tokens]
    return rec
