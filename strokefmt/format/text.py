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

import collections
import json
import math
import os
import re
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from strokefmt.format.binary import MemberWriter
from strokefmt.format.errors import StrokeError
from strokefmt.format.schema import (FLOAT_TYPES, FORMAT_MAJOR, FORMAT_MINOR, STANDARD_BRUSHES, TYPES, Brush, Header,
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


def format_float64(value: float) -> str:
    """The shortest decimal that gives ``value`` back (Python's ``repr`` digits), laid out as C's ``%g`` lays
    out a number of that many digits: ``12345678``, ``0.30000000000000004``, ``1e+02``, ``-2.5e-300``.

    ``'%.*g'`` with repr's digit count is not enough: at a tie (2**-24 is
    ...0625 exactly) printf rounds to even, and the even neighbour need
    not give the value back.
    """
    text = repr(float(value))
    sign = "-" if text.startswith("-") else ""
    mantissa, _, exp = text.lstrip("-").partition("e")
    whole, _, frac = mantissa.partition(".")
    digits = (whole + frac).lstrip("0")
    exponent = (int(exp) if exp else 0) + len(whole) - 1 - (len(whole + frac) - len((whole + frac).lstrip("0")))
    digits = digits.rstrip("0")
    if not digits:
        return sign + "0"
    p = len(digits)
    if -4 <= exponent < max(p, 1):
        if exponent >= 0:
            body = digits.ljust(exponent + 1, "0")
            out = body[:exponent + 1] + ("." + body[exponent + 1:] if len(body) > exponent + 1 else "")
        else:
            out = "0." + "0" * (-exponent - 1) + digits
    else:
        out = digits[0] + ("." + digits[1:] if p > 1 else "") + f"e{'+' if exponent >= 0 else '-'}{abs(exponent):02d}"
    return sign + out


def _roundtrips(x, e, p, target):
    k = (p - 1 - e).astype(np.float64)
    scale = 10.0 ** k
    m = np.rint(x * scale)
    return (m / scale).astype(np.float32) == target


_SPACE = np.zeros(256, bool)
_SPACE[[9, 10, 13, 32]] = True
_POW10 = 10.0 ** np.arange(23)


def tokenize(buf: np.ndarray):
    """Start and end offsets of the white-space separated tokens of ``buf`` (uint8)."""
    space = _SPACE[buf]
    edge = np.diff(np.concatenate(([True], space, [True])).view(np.int8))
    return np.flatnonzero(edge == -1), np.flatnonzero(edge == 1)


def parse_decimals(buf: np.ndarray, starts: np.ndarray, ends: np.ndarray):
    """Values of plain decimal tokens, computed exactly without Python floats.

    A token ``-?digits[.digits]`` with at most 15 digits is the integer ``m``
    of its digits over ``10**f`` (``f`` digits after the point).  ``m`` is
    summed from exact terms ``d * 10**k`` in float64 (every partial sum is an
    integer below 2**53), and ``m / 10**f`` is one correctly rounded
    division: the float64 a correctly rounding ``strtod`` gives, which the
    writer's precision check (:func:`float32_precisions`) relies on.

    Returns
    -------
    values : float64 array, one per token
    plain : bool array, which tokens were of that form (the others need
        another parser: exponents, ``inf``, names, long integers)
    fraction : bool array, which plain tokens had a decimal point
    """
    n = len(starts)
    if n == 0:
        return np.zeros(0), np.zeros(0, bool), np.zeros(0, bool)
    # Work on the whole buffer: white space holds no digits, so sums from one token's start to the
    # next token's start are sums over the token.
    lo, hi = int(starts[0]), int(ends[-1])
    chars = buf[lo:hi]
    starts, ends = starts - lo, ends - lo
    d = chars - np.uint8(48)
    digit = d < 10
    digits_so_far = np.cumsum(digit, dtype=np.int32)
    total = digits_so_far[ends - 1]
    before = np.zeros(n, np.int32)
    before[1:] = total[:-1]
    first = starts > 0
    before[first] = digits_so_far[starts[first] - 1]
    ndigits = total - before
    # per char: digits of its token to its right (forward fill of the token's total)
    step = np.zeros(len(chars), np.int32)
    step[starts[1:]] = np.diff(total)
    step[0] = total[0]
    after = np.cumsum(step, dtype=np.int32)
    after -= digits_so_far
    np.minimum(after, 22, out=after)
    np.maximum(after, 0, out=after)
    terms = _POW10[after]
    terms *= d
    terms[~digit] = 0.0
    m = np.add.reduceat(terms, starts)
    # the points: few, so find their tokens by search rather than by a pass over every char
    dots = np.flatnonzero(chars == 46)
    token_of_dot = np.searchsorted(starts, dots, side="right") - 1
    ndots = np.bincount(token_of_dot, minlength=n)
    frac = np.zeros(n, np.int32)
    frac[token_of_dot] = after[dots]
    negative = chars[starts] == 45
    lengths = ends - starts
    plain = (ndigits + ndots + negative == lengths) & (ndots <= 1) & (ndigits >= 1) & (ndigits <= 15)
    values = m / _POW10[frac]
    np.negative(values, out=values, where=negative)
    return values, plain, ndots == 1


def parse_numbers(tokens: np.ndarray, dtype) -> np.ndarray:
    """Parse an array of byte-string tokens into ``dtype``, exactly.

    Raises
    ------
    ValueError
        If a token is not a number (or, for an integer dtype, not an integer).
    """
    dtype = np.dtype(dtype)
    items = [bytes(t) for t in tokens]
    buf = np.frombuffer(b" ".join(items) + b" ", np.uint8)
    starts, ends = tokenize(buf)
    if len(starts) != len(items):
        raise ValueError("empty or blank token")
    values, plain, fraction = parse_decimals(buf, starts, ends)
    return _finish(values, plain, fraction, items, dtype)


def _finish(values, plain, fraction, items, dtype: np.dtype) -> np.ndarray:
    """Cast parsed values to ``dtype``, parsing the tokens that were not plain.

    ``items`` gives the token bytes by index (a list, or a callable).
    """
    get = items if callable(items) else items.__getitem__
    if dtype.kind in "iu":
        bad = fraction & plain
        if bad.any():
            raise ValueError(f"{get(int(np.argmax(bad)))!r} is not an integer")
        safe = np.where(plain, values, 0.0)
        out = safe.astype(np.int64) if dtype != np.uint64 else safe.astype(np.uint64)
        for i in np.flatnonzero(~plain):
            out[i] = int(get(i))
        return out
    out = values.astype(dtype)
    rest = np.flatnonzero(~plain)
    if len(rest):
        out[rest] = np.array([float(get(i)) for i in rest], np.float64).astype(dtype)
    return out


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
        buf = np.frombuffer(block, np.uint8)
        starts, ends = tokenize(buf)
        newlines = np.flatnonzero(buf == 10)
        per_line = np.bincount(np.searchsorted(newlines, starts), minlength=len(newlines) + 1)
        if ((per_line != 0) & (per_line != self.ncols)).any():
            i = int(np.argmax((per_line != 0) & (per_line != self.ncols)))
            raise StrokeError("syntax", f"line {first_line + i}: {per_line[i]} values, the header names "
                                        f"{self.ncols} columns", self.name)
        n = len(starts) // self.ncols
        values, plain, fraction = parse_decimals(buf, starts, ends)
        records = np.empty(n, self.dtype)
        for j, (name, typ) in enumerate(self.header.columns):
            sl = slice(j, None, self.ncols)
            cs, ce = starts[sl], ends[sl]

            def token(i, cs=cs, ce=ce):
                return block[cs[i]:ce[i]]
            if name == "shape":
                col = np.array([block[a:b] for a, b in zip(cs.tolist(), ce.tolist())], dtype="S")
                records[name] = self._shapes(col, block, first_line)
                continue
            try:
                if typ in FLOAT_TYPES:
                    records[name] = _finish(values[sl], plain[sl], fraction[sl], token, np.dtype(TYPES[typ]))
                else:
                    wide = _finish(values[sl], plain[sl], fraction[sl], token,
                                   np.dtype(np.int64 if typ != "u64" else np.uint64))
                    info = np.iinfo(TYPES[typ])
                    bad = (wide < info.min) | (wide > info.max)
                    if bad.any():
                        i = int(np.argmax(bad))
                        raise StrokeError("value", f"line {self._line_of(block, first_line, i)}: {name} = "
                                                   f"{token(i).decode()} does not fit {typ}", self.name)
                    records[name] = wide
            except (ValueError, OverflowError):
                self._bad_token([token(i) for i in range(n)], j, typ, block, first_line)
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

    def _bad_token(self, tokens, j, typ, block, first_line):
        name = self.header.columns[j][0]
        conv = float if typ in FLOAT_TYPES else int
        for i, token in enumerate(tokens):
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


def _frames(src, first_line: int):
    """Yield ``(data, lineno)``: blocks of whole data lines and the number of
    their first line; return ``(declared count or None, lineno)`` at ``#end``."""
    lineno = first_line + 1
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
            yield data, lineno
            lineno += data.count(b"\n")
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
            return (None if m.group(1) is None else int(m.group(1))), lineno


#: Blocks parsed at once: numpy releases the GIL in its loops, so two threads
#: use both cores of a small machine.
PARSE_THREADS = max(1, min(2, os.cpu_count() or 1))


def _result(future, offset: int):
    try:
        return future.result()
    except StrokeError as exc:
        if exc.stroke is not None:
            exc.stroke += offset  # the worker counted from its block's first stroke
        raise


def iter_chunks(src, header: Header, first_line: int, *, validate: bool = True):
    """Yield record arrays of one text member, then check its ``#end`` line.

    Blocks are framed in order by this thread and parsed by a small pool;
    results and errors come back in stream order.
    """
    parser = _DataParser(header, src.name)

    def parse(data, lineno):
        records = parser.parse(data, lineno)
        if validate:
            try:
                check_values(records, header, 0)
            except StrokeError as exc:
                line = parser._line_of(data, lineno, exc.stroke)
                raise StrokeError(exc.code, f"line {line}: {exc.message.split(': ', 1)[1]}", src.name,
                                  stroke=exc.stroke) from None
        return records

    frames = _frames(src, first_line)
    total = 0
    pending = collections.deque()
    ending = framing_error = None
    with ThreadPoolExecutor(max_workers=PARSE_THREADS) as pool:
        while True:
            try:
                data, lineno = next(frames)
            except StopIteration as stop:
                ending = stop.value
                break
            except StrokeError as exc:
                framing_error = exc  # reported after the blocks before it, in stream order
                break
            pending.append(pool.submit(parse, data, lineno))
            while len(pending) > PARSE_THREADS:
                records = _result(pending.popleft(), total)
                total += len(records)
                if len(records):
                    yield records
        while pending:
            records = _result(pending.popleft(), total)
            total += len(records)
            if len(records):
                yield records
    if framing_error is not None:
        raise framing_error
    declared, lineno = ending
    if declared is not None and declared != total:
        raise StrokeError("count", f"line {lineno}: '#end {declared}' but the stream holds {total} strokes "
                                   "(write a bare '#end' after filtering lines by hand)", src.name)
