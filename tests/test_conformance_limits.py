"""Every limit of spec section 7, at the limit and one past it (issues 37 and 39): a stream exactly at a limit is
read, one a step past it is refused with the code the spec gives, by the reference reader and by the second
reader written from the spec alone.  The streams are made here, not stored in spec/conformance: some are 16 MiB.

(A reader that refused exactly 1024 columns, `>` made `>=`, passed the whole suite before: it held no valid file
at a limit.)
"""

import json
import struct
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "spec" / "reader"))

from strokes_reader import FormatError  # noqa: E402
from strokes_reader import read as second_read  # noqa: E402

from strokefmt.format.binary import MAGIC  # noqa: E402
from strokefmt.format.errors import StrokeError  # noqa: E402
from strokefmt.format.schema import default_columns  # noqa: E402
from strokefmt.format.stream import decode  # noqa: E402

HEAD = b"#strokes 1.0\n#canvas 10 10\n"
COLUMNS = b"# x y r g b a size direction shape"
ONE = b"1 1 0 0 0 1 1 0 circle"
CORE = b"f32 f32 f32 f32 f32 f32 f32 f32 u16"


def _text(extra=b"", names=b"", types=b"", line=ONE, version=b"1.0"):
    types_line = b"#types " + CORE + types + b"\n" if types else b""
    body = line + b"\n#end 1\n" if line else b"#end\n"
    return b"#strokes " + version + b"\n#canvas 10 10\n" + extra + types_line + COLUMNS + names + b"\n" + body


def _binary(doc: dict, records: bytes = b"", n: int = 0) -> bytes:
    body = json.dumps(doc, separators=(",", ":")).encode()
    out = MAGIC + struct.pack("<BBI", 1, 0, len(body)) + body
    if n:
        out += b"DATA" + struct.pack("<I", n) + records
    return out + b"DONE" + struct.pack("<Q", n)


def _outcomes(data: bytes):
    """(reference reader's code or 'ok', second reader's)."""
    try:
        decode(data)
        ours = "ok"
    except StrokeError as exc:
        ours = exc.code
    try:
        second_read(data)
        theirs = "ok"
    except FormatError as exc:
        theirs = exc.code
    return ours, theirs


def _columns(k):
    names = b"".join(b" c%d" % i for i in range(k))
    return _text(names=names, types=b" f32" * k, line=ONE + b" 0" * k)


def _named(length):
    name = b"x" + b"a" * (length - 1)
    return _text(names=b" " + name, types=b" f32", line=ONE + b" 0")


def _brush_name(length):
    return _text(b"#brush texture:" + b"a" * (length - 8) + b' {"path":"a.png"}\n', line=b"")


def _brushes(k):
    return HEAD + b"".join(b"#brush b%d\n" % i for i in range(k)) + COLUMNS + b"\n#end\n"


def _nested(depth, key):
    value = b"[" * depth + b"]" * depth
    if key == "meta":
        return _text(b"#meta deep " + value + b"\n", line=b"")
    if key == "brush":  # the parameter object is one level, the value inside it the rest
        inner = b"[" * (depth - 1) + b"]" * (depth - 1)
        return _text(b'#brush polygon {"deep":' + inner + b"}\n", line=b"")
    if key == "field":
        return _text(b"#later " + value + b"\n", line=b"")
    doc = {"canvas": {"width": 10, "height": 10}, "columns": default_columns()}
    body = json.dumps(doc, separators=(",", ":")).encode()[:-1] + b',"later":' + b"[" * (depth - 1) + b"]" * (depth - 1) + b"}"
    return MAGIC + struct.pack("<BBI", 1, 0, len(body)) + body + b"DONE" + struct.pack("<Q", 0)


def _text_line(length):
    """A data line of ``length`` bytes before its LF (padded with blanks, which a data line may end with)."""
    return _text(line=ONE + b" " * (length - len(ONE)))


def _header_bytes(total):
    """A text header of ``total`` bytes in all (the #strokes line to the column line's LF), filled with comments."""
    fixed = len(HEAD) + len(COLUMNS) + 1
    comments, left = [], total - fixed
    while left > 0:
        size = min(left, 1 << 20)  # each comment line at most 1 MiB with its LF
        comments.append(b"#" + b" " * (size - 2) + b"\n" if size >= 2 else b"\n")
        left -= size
    return HEAD + b"".join(comments) + COLUMNS + b"\n#end\n"


def _path(points):
    doc = {"canvas": {"width": 10, "height": 10}, "columns": default_columns() + [["vertex", "u32"]]}  # (u16 holds no more)
    dtype = np.dtype([(n, "<" + {"f32": "f4", "u16": "u2", "u32": "u4"}[t]) for n, t in doc["columns"]])
    rec = np.zeros(points, dtype)
    rec["a"], rec["size"] = 1, 1
    rec["vertex"] = np.arange(points)
    body = json.dumps(doc, separators=(",", ":")).encode()
    out = MAGIC + struct.pack("<BBI", 1, 2, len(body)) + body
    per_chunk = (1 << 20) // dtype.itemsize
    for start in range(0, points, per_chunk):
        part = rec[start:start + per_chunk]
        out += b"DATA" + struct.pack("<I", len(part)) + part.tobytes()
    return out + b"DONE" + struct.pack("<Q", points)


def _chunk(payload):
    """One chunk of ``payload`` bytes of records of the core columns and a u8 column (record size 35)."""
    doc = {"canvas": {"width": 10, "height": 10}, "columns": default_columns() + [["x_pad", "u8"]]}
    n = payload // 35
    rec = np.zeros(n, np.dtype([("v", "V35")]))
    raw = np.zeros((n, 35), np.uint8)
    raw[:, 20:24] = np.frombuffer(np.float32(1).tobytes(), np.uint8)  # a = 1
    rec = raw.tobytes()
    return _binary(doc, rec, n)


LIMITS = [  # (what, make, at the limit, one past it, the code past it)
    ("columns", _columns, 1024 - 9, 1025 - 9, "limit"),
    ("column name", _named, 32, 33, "column"),
    ("brush name", _brush_name, 255, 256, "header"),
    ("brushes", _brushes, 65536, 65537, "limit"),
    ("a #meta value's nesting", lambda d: _nested(d, "meta"), 62, 63, "header"),
    ("a #brush parameter object's nesting", lambda d: _nested(d, "brush"), 62, 63, "header"),
    ("a #KEY value's nesting", lambda d: _nested(d, "field"), 63, 64, "header"),
    ("the binary header's nesting", lambda d: _nested(d, "binary"), 64, 65, "header"),
    ("a data line", _text_line, 1 << 20, (1 << 20) + 1, "limit"),
    ("the text header", _header_bytes, 16 << 20, (16 << 20) + 1, "limit"),
    ("points of a path", _path, 65536, 65537, "value"),
    ("a chunk's payload", _chunk, (16 << 20) // 35 * 35, (16 << 20) // 35 * 35 + 35, "limit"),
]


@pytest.mark.parametrize("what, make, at, past, code", LIMITS, ids=[x[0] for x in LIMITS])
def test_at_the_limit_is_read_and_past_it_is_refused(what, make, at, past, code):
    assert _outcomes(make(at)) == ("ok", "ok"), what
    assert _outcomes(make(past)) == (code, code), what
