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

import json
import math
import re

import numpy as np

from .binary import WriteAll
from .errors import StrokeError
from .schema import (FLOAT_TYPES, FORMAT_MAJOR, FORMAT_MINOR, STANDARD_BRUSHES, TYPES, Brush, Header,
                     canonical_json, check_values, default_type)

MAGIC = b"#strokes"
#: Longest header line a reader accepts.
MAX_LINE = 1 << 20
#: Bytes of data lines parsed at once.
BLOCK = 1 << 20

_VERSION_RE = re.compile(rb"^#strokes (\d{1,3})\.(\d{1,3})\s*$")
_KEYWORD_RE = re.compile(r"^#([a-z][a-z0-9_-]*)(?:[ \t](.*))?$")
_END_RE = re.compile(rb"^#end(?:[ \t]+(\d{1,20}))?[ \t\r]*$")


# -- numbers --------------------------------------------------------------------
def _finite_float(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise ValueError(f"{text} is not finite")
    return value


def _reject_constant(name):
    raise ValueError(f"{name} is not allowed")


def parse_json(text: str, what: str):
    """Parse a JSON value of a header line (numbers must be finite)."""
    try:
        return json.loads(text, parse_float=_finite_float, parse_constant=_reject_constant)
    except ValueError as exc:
        raise StrokeError("header", f"{what}: {text!r} is not valid JSON ({exc})") from None


def _number(token: str, what: str):
    value = parse_json(token, what)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise StrokeError("header", f"{what}: {token!r} is not a number")
    return value


def float32_precisions(values: np.ndarray) -> np.ndarray:
    """Fewest significant digits (1..9) that give each float32 back exactly.

    A candidate with ``p`` digits is the integer ``m = rint(x * 10**k)``,
    ``k = p - 1 - floor(log10|x|)``.  For ``0 <= k <= 12`` the product is
    exact in float64 (24 + 28 bits), so ``m`` is the correctly rounded
    decimal that ``'%.*g'`` prints, and ``m / 10**k`` is the float64 a reader
    gets from that decimal; the candidate is kept if that float64 rounds to
    ``x`` as float32.  Values outside that range get 9 digits, which always
    suffice for float32.
    """
    x32 = np.asarray(values, dtype=np.float32)
    x = x32.astype(np.float64)
    p = np.full(x.shape, 9, dtype=np.int64)
    ax = np.abs(x)
    nonzero = ax > 0
    p[~nonzero] = 1
    with np.errstate(divide="ignore"):
        e = np.where(nonzero, np.floor(np.log10(np.where(nonzero, ax, 1.0))), 0.0)
    # log10 may be off by one just below a power of ten; correct it exactly.
    e = np.where(nonzero & (ax < 10.0 ** e), e - 1, e)
    e = np.where(nonzero & (ax >= 10.0 ** (e + 1)), e + 1, e)
    searchable = nonzero & (e >= -12) & (e <= 8)
    idx = np.flatnonzero(searchable)
    if idx.size:
        xs, es, target = x[idx], e[idx], x32[idx]
        lo = np.maximum(1, es + 1).astype(np.int64)  # k = p - 1 - e must be >= 0
        hi = np.minimum(9, es + 13).astype(np.int64)  # and <= 12
        ok_hi = _roundtrips(xs, es, hi, target)
        best = np.where(ok_hi, hi, 9)
        lo_b, hi_b = lo.copy(), best.copy()
        # binary search for the smallest p in [lo, best] that round-trips
        for _ in range(4):
            active = lo_b < hi_b
            if not active.any():
                break
            mid = (lo_b + hi_b) // 2
            ok = _roundtrips(xs, es, mid, target) & active
            hi_b = np.where(ok, mid, hi_b)
            lo_b = np.where(active & ~ok, mid + 1, lo_b)
        p[idx] = hi_b
    return p


def _roundtrips(x, e, p, target):
    k = (p - 1 - e).astype(np.float64)
    scale = 10.0 ** k
    m = np.rint(x * scale)
    return (m / scale).astype(np.float32) == target


def parse_numbers(tokens: np.ndarray, dtype) -> np.ndarray:
    """Parse a column of byte-string tokens into ``dtype``, exactly.

    Plain decimals (``-?digits[.digits]``, at most 15 digits) are parsed
    vectorized: the digits make an exact integer ``m`` and the value is
    ``m / 10**f``, one correctly rounded division, which is the float64 a
    correctly rounding ``strtod`` gives; the cast to float32 then matches
    what the writer checked (:func:`float32_precisions`).  Anything else
    (exponents, ``inf``) goes to numpy's own parser.

    Raises
    ------
    ValueError
        If a token is not a number.
    """
    dtype = np.dtype(dtype)
    n = len(tokens)
    width = tokens.dtype.itemsize
    if n == 0 or width > 17:
        return tokens.astype(dtype)
    b = np.ascontiguousarray(tokens).view(np.uint8).reshape(n, width)
    digit = (b >= 48) & (b <= 57)
    dot = b == 46
    nul = b == 0
    minus = b[:, 0] == 45
    other = ~(digit | dot | nul)
    other[:, 0] &= ~minus
    after_dot = np.cumsum(dot, axis=1, dtype=np.int8)
    ndigits = digit.sum(axis=1)
    simple = (~other.any(axis=1) & (after_dot[:, -1] <= 1) & (ndigits >= 1) & (ndigits <= 15)
              & ~(dot[:, 0] | (minus & dot[:, min(1, width - 1)])))
    if dtype.kind in "iu":
        simple &= after_dot[:, -1] == 0
    m = np.zeros(n, np.int64)
    values = (b - 48).astype(np.int64)
    for j in range(width):
        d = digit[:, j]
        m = np.where(d, m * 10 + values[:, j], m)
    if dtype.kind in "iu":
        out = np.where(minus, -m, m)
    else:
        frac = (digit & (after_dot > 0)).sum(axis=1)
        out = m / 10.0 ** frac
        out = np.where(minus, -out, out)
    out = out.astype(dtype) if dtype.kind == "f" else out
    if not simple.all():
        rest = ~simple
        if dtype.kind in "iu":
            out = out.astype(np.int64) if dtype != np.uint64 else out.astype(np.uint64)
        out[rest] = tokens[rest].astype(out.dtype)
    return out


def _column_formats(header: Header):
    fmts = []
    for name, typ in header.columns:
        if name == "shape":
            fmts.append("%s")
        elif typ == "f32":
            fmts.append("%.*g")
        elif typ == "f64":
            fmts.append("%r")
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
        elif fmt == "%r":
            args[:, k] = col.astype(np.float64)
            k += 1
        else:
            args[:, k] = col
            k += 1
    line = " ".join(fmts) + "\n"
    return (line * n) % tuple(args.ravel().tolist())


def format_header(header: Header) -> str:
    """The header lines of ``header`` in the text encoding."""
    lines = [f"#strokes {FORMAT_MAJOR}.{header.minor}",
             f"#canvas {_num(header.width)} {_num(header.height)} {header.units}",
             f"#colorspace {header.colorspace}",
             "#background " + " ".join(_num(v) for v in header.background)]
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


def _num(value) -> str:
    return canonical_json(value)


class TextWriter:
    """Write one text member: header, data lines, ``#end N``."""

    def __init__(self, out, header: Header):
        header.validate()
        self.out = WriteAll(out)
        self.header = header
        self.dtype = header.dtype
        self.count = 0
        self.out.write(format_header(header).encode("utf-8"))

    def write(self, records: np.ndarray) -> None:
        if records.dtype != self.dtype:
            raise StrokeError("usage", f"records have dtype {records.dtype}, the header says {self.dtype}")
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
    if major != FORMAT_MAJOR:
        if major > FORMAT_MAJOR:
            raise StrokeError("version", f"stream is format version {major}.{minor}; this reader reads "
                                         f"{FORMAT_MAJOR}.x (up to {FORMAT_MAJOR}.{FORMAT_MINOR}): upgrade strokefmt",
                              src.name)
        raise StrokeError("version", f"stream is format version {major}.{minor}, which never existed", src.name)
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
        if not m:
            raise StrokeError("header", f"line {lineno}: {text[:60]!r} is not a header line")
        key, rest = m.group(1), m.group(2) or ""
        where = f"line {lineno}"
        single = key in ("canvas", "colorspace", "background", "types")
        if single and key in seen:
            raise StrokeError("header", f"{where}: #{key} appears twice")
        seen.add(key)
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
            params = parse_json(params, where) if params.strip() else {}
            if not isinstance(params, dict):
                raise StrokeError("header", f"{where}: brush parameters must be a JSON object")
            brushes.append(Brush(name, params))
        elif key == "meta":
            mkey, _, value = rest.partition(" ")
            meta[mkey] = parse_json(value, where)
        elif key == "history":
            history.append(rest)
        elif key == "types":
            types = rest.split()
        elif key in ("strokes", "end"):
            raise StrokeError("header", f"{where}: #{key} inside a header")
        else:
            if key in extra:
                raise StrokeError("header", f"{where}: #{key} appears twice")
            extra[key] = parse_json(rest, where)
    if fields["width"] is None:
        raise StrokeError("header", "no '#canvas WIDTH HEIGHT [UNITS]' line")
    if types is None:
        types = [default_type(n) for n in names]
    elif len(types) != len(names):
        raise StrokeError("header", f"#types lists {len(types)} types for {len(names)} columns")
    return Header(columns=list(zip(names, types)), brushes=brushes or [Brush(n) for n in STANDARD_BRUSHES],
                  meta=meta, history=history, extra=extra, minor=minor, **fields)


class _DataParser:
    """Turn blocks of complete data lines into record arrays."""

    def __init__(self, header: Header, name: str):
        self.header = header
        self.name = name
        self.dtype = header.dtype
        self.ncols = len(header.columns)
        names = np.array(header.brush_names, dtype="S")
        self.order = np.argsort(names, kind="stable")
        self.sorted_names = names[self.order]

    def parse(self, block: bytes, first_line: int) -> np.ndarray:
        tokens = block.split()
        nlines = block.count(b"\n")
        if len(tokens) != nlines * self.ncols:
            self._check_lines(block, first_line)
        n = len(tokens) // self.ncols
        table = np.array(tokens, dtype="S").reshape(n, self.ncols) if n else np.empty((0, self.ncols), "S1")
        records = np.empty(n, self.dtype)
        for j, (name, typ) in enumerate(self.header.columns):
            col = table[:, j]
            try:
                if name == "shape":
                    records[name] = self._shapes(col, block, first_line)
                elif typ in FLOAT_TYPES:
                    records[name] = parse_numbers(col, TYPES[typ])
                else:
                    wide = parse_numbers(col, np.int64 if typ != "u64" else np.uint64)
                    info = np.iinfo(TYPES[typ])
                    bad = (wide < info.min) | (wide > info.max)
                    if bad.any():
                        i = int(np.argmax(bad))
                        raise StrokeError("value", f"line {self._line_of(block, first_line, i)}: {name} = "
                                                   f"{col[i].decode()} does not fit {typ}", self.name)
                    records[name] = wide
            except ValueError:
                self._bad_token(table, j, typ, block, first_line)
        return records

    def _shapes(self, col, block, first_line):
        pos = np.searchsorted(self.sorted_names, col)
        pos = np.minimum(pos, len(self.sorted_names) - 1)
        bad = self.sorted_names[pos] != col
        if bad.any():
            i = int(np.argmax(bad))
            raise StrokeError("shape", f"line {self._line_of(block, first_line, i)}: brush "
                                       f"{col[i].decode(errors='replace')!r} is not in the brush table "
                                       f"({', '.join(self.header.brush_names)})", self.name)
        return self.order[pos]

    def _bad_token(self, table, j, typ, block, first_line):
        name = self.header.columns[j][0]
        conv = float if typ in FLOAT_TYPES else int
        for i, token in enumerate(table[:, j]):
            try:
                conv(token)
            except ValueError:
                raise StrokeError("syntax", f"line {self._line_of(block, first_line, i)}: {name} = "
                                            f"{token.decode(errors='replace')!r} is not a{'' if typ in FLOAT_TYPES else 'n integer'} "
                                            f"{'number' if typ in FLOAT_TYPES else ''}".rstrip(), self.name) from None
        raise StrokeError("syntax", f"column {name}: a value cannot be read as {typ}", self.name)

    def _line_of(self, block, first_line, i):
        """Line number of the i-th non-blank data line of ``block``."""
        k = -1
        for lineno, line in enumerate(block.split(b"\n"), first_line):
            if line.strip():
                k += 1
                if k == i:
                    return lineno
        return first_line

    def _check_lines(self, block, first_line):
        for lineno, line in enumerate(block.split(b"\n")[:-1], first_line):
            words = len(line.split())
            if words and words != self.ncols:
                raise StrokeError("syntax", f"line {lineno}: {words} values, the header names {self.ncols} "
                                            "columns", self.name)


def iter_chunks(src, header: Header, first_line: int, *, validate: bool = True):
    """Yield record arrays of one text member, then check its ``#end`` line."""
    parser = _DataParser(header, src.name)
    lineno = first_line + 1
    total = 0
    while True:
        block = src.read_block(BLOCK)
        if not block:
            raise StrokeError("truncated", f"line {lineno}: stream ends without '#end': was it cut or its "
                                           "writer killed?", src.name)
        end = None
        # a '#' line ends the data: find the first one
        if block.startswith(b"#"):
            end = 0
        else:
            k = block.find(b"\n#")
            if k >= 0:
                end = k + 1
        if end is not None:
            data, rest = block[:end], block[end:]
        else:
            cut = block.rfind(b"\n") + 1
            if cut == 0:
                more = src.read_block(BLOCK)
                if not more:
                    raise StrokeError("truncated", f"line {lineno}: stream ends inside a line (no '#end')",
                                      src.name)
                src.unread(block + more)
                continue
            data, rest = block[:cut], block[cut:]
        if data:
            records = parser.parse(data, lineno)
            if validate:
                try:
                    check_values(records, header, total)
                except StrokeError as exc:
                    line = parser._line_of(data, lineno, exc.stroke - total)
                    raise StrokeError(exc.code, f"line {line}: {exc.message.split(': ', 1)[1]}", src.name,
                                      stroke=exc.stroke) from None
            total += len(records)
            lineno += data.count(b"\n")
            if len(records):
                yield records
        src.unread(rest)
        if end is not None:
            line = src.readline(MAX_LINE)
            if not line.endswith(b"\n"):
                raise StrokeError("truncated", f"line {lineno}: stream ends inside the line after the data "
                                               "(no complete '#end')", src.name)
            m = _END_RE.match(line.rstrip(b"\n"))
            if not m:
                raise StrokeError("syntax", f"line {lineno}: {line[:40].decode(errors='replace').rstrip()!r}: "
                                            "only '#end' may follow the data", src.name)
            if m.group(1) is not None and int(m.group(1)) != total:
                raise StrokeError("count", f"line {lineno}: '#end {int(m.group(1))}' but the stream holds "
                                           f"{total} strokes (write a bare '#end' after filtering lines by hand)",
                                  src.name)
            return
