"""Write the conformance files of spec/conformance/valid and invalid, and expected.json.

Run ``make conformance`` (or ``python spec/conformance/make_suite.py``).  The
files of ``gold/`` are written once per format version with ``--gold`` and
never regenerated: the script refuses to overwrite them.

Invalid files are built byte by byte here, not with the library's writer
(which refuses to write them); each one's expected error code is declared
below, independently of what the reader does, and tests/test_conformance.py
checks the reader against it.
"""

from __future__ import annotations

import hashlib
import json
import shutil
import struct
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))

from strokefmt.format.binary import MAGIC  # noqa: E402
from strokefmt.format.schema import STANDARD_COLUMNS, Brush, Header, default_columns  # noqa: E402
from strokefmt.format.stream import encode  # noqa: E402


def strokes(header: Header, n: int, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    rec = np.zeros(n, header.dtype)
    for name, typ in header.columns:
        if name in ("x", "xa", "xb", "xc"):
            rec[name] = np.round(rng.uniform(0, header.width, n), 3)
        elif name in ("y", "ya", "yb", "yc"):
            rec[name] = np.round(rng.uniform(0, header.height, n), 3)
        elif name in ("r", "g", "b"):
            rec[name] = (rng.uniform(0, 100, n) if header.colorspace == "lab" and name == "r"
                         else rng.uniform(-80, 80, n) if header.colorspace == "lab" else rng.random(n))
        elif name == "a":
            rec[name] = np.round(rng.uniform(0.5, 1, n), 2)
        elif name in ("size", "lambda1", "lambda2", "bend"):
            rec[name] = rng.uniform(0.5, 40, n)
        elif name == "thinness":
            rec[name] = rng.random(n)
        elif name == "direction":
            rec[name] = rng.uniform(-180, 540, n)
        elif name == "shape":
            rec[name] = rng.integers(0, len(header.brushes), n)
        elif name == "class":
            rec[name] = rng.integers(0, 4, n)
        elif name == "shade":
            rec[name] = rng.integers(0, 5, n)
        elif name == "unit":
            rec[name] = rng.integers(0, 3, n)
        elif name == "vertex":
            rec[name] = np.arange(n) % 3  # paths of three points
        elif typ.startswith("f"):
            rec[name] = rng.normal(0, 1000, n)
        else:
            info = np.iinfo(rec.dtype[name])
            rec[name] = rng.integers(max(info.min, -(2 ** 40)), min(info.max, 2 ** 40), n, endpoint=True)
    return rec


def header(**kw) -> Header:
    h = Header(columns=kw.pop("columns", default_columns()), width=kw.pop("width", 640),
               height=kw.pop("height", 400), **kw)
    h.validate()
    return h


def binary_prefix(major: int, minor: int, body: bytes, hlen: int | None = None) -> bytes:
    return MAGIC + struct.pack("<BBI", major, minor, len(body) if hlen is None else hlen) + body


def chunk(records: np.ndarray, n: int | None = None) -> bytes:
    return b"DATA" + struct.pack("<I", len(records) if n is None else n) + records.tobytes()


def done(total: int) -> bytes:
    return b"DONE" + struct.pack("<Q", total)


def _core(rows):
    rec = np.zeros(len(rows), Header(columns=default_columns()).dtype)
    for i, row in enumerate(rows):
        rec[i] = row
    return rec


#: What the hand-written files must decode to (shape indices of the default table).
HANDWRITTEN = _core([(10, 10, 1, 0, 0, 1, 20, 0, 0), (50, 50, 0, 1, 0, 0.5, 30.5, 45, 2),
                     (90, 90, 0, 0, 1, 1, 10, -30, 7)])
CRLF = _core([(1, 2, 0.5, 0.5, 0.5, 1, 3, 4, 1)])


def valid_cases():
    """Yield (name, bytes, records the stream must decode to) of valid streams."""
    h = header()
    rec = strokes(h, 5)
    for enc, text in (("strokes", False), ("txt", True)):
        yield f"v-minimal.{enc}", encode(h, rec, text=text), rec
        yield f"v-empty.{enc}", encode(h, rec[:0], text=text), rec[:0]
    ha = header(columns=default_columns([c for c in STANDARD_COLUMNS if c not in default_columns()[0]
                                         and c not in dict(default_columns())]))
    ra = strokes(ha, 20, 1)
    yield "v-standard-columns.strokes", encode(ha, ra), ra
    yield "v-standard-columns.txt", encode(ha, ra, text=True), ra
    hc = header(columns=default_columns() + [("x_weight", "f64"), ("x_tag", "i8"), ("x_big", "u64"),
                                             ("x_count", "i64"), ("x_small", "u16")])
    rc = strokes(hc, 12, 2)
    yield "v-custom-columns.strokes", encode(hc, rc), rc
    yield "v-custom-columns.txt", encode(hc, rc, text=True), rc
    hb = header(brushes=[Brush("circle"), Brush("polygon", {"sides": 6}),
                         Brush("texture:bristle-3", {"path": "brushes/bristle-3.png"}), Brush("cone")])
    rb = strokes(hb, 8, 3)
    yield "v-brushes.strokes", encode(hb, rb), rb
    yield "v-brushes.txt", encode(hb, rb, text=True), rb
    hl = header(colorspace="lab", background=[50, 0, 0, 1])
    rl = strokes(hl, 6, 4)
    yield "v-lab.strokes", encode(hl, rl), rl
    yield "v-lab.txt", encode(hl, rl, text=True), rl
    hm = header(width=210, height=297, units="mm", background=[0.9, 0.85, 0.7, 1],
                meta={"title": "La nuit étoilée", "made-by": {"tool": "strokes-grid", "n": [1, 2.5, None, True]},
                      "note": "quotes \" and \\ backslashes"},
                history=["strokes-grid --canvas 210x297 --units mm --spacing 5", "strokes-noise --position 1"])
    rm = strokes(hm, 4, 5)
    yield "v-meta-history.strokes", encode(hm, rm), rm
    yield "v-meta-history.txt", encode(hm, rm, text=True), rm
    # several chunks of uneven sizes, as a streaming writer produces them
    rr = strokes(h, 10, 6)
    yield "v-multichunk.strokes", (binary_prefix(1, 0, h.to_json_bytes()) + chunk(rr[:1]) + chunk(rr[1:7])
                                   + chunk(rr[7:]) + done(10)), rr
    yield "v-concatenated.strokes", encode(h, rr[:4]) + encode(h, rr[4:]), rr
    yield "v-concatenated.txt", encode(h, rr[:4], text=True) + encode(h, rr[4:], text=True), rr
    yield "v-mixed-members.strokes", encode(h, rr[:4]) + encode(h, rr[4:], text=True) + b"\n", rr
    # a newer minor version with a field this reader does not know
    hf = header()
    hf.minor = 7
    hf.extra = {"future-field": {"anything": [1, 2, 3]}}
    yield "v-future-minor.strokes", encode(hf, rec), rec
    yield "v-future-minor.txt", encode(hf, rec, text=True), rec
    # canonical numbers: a canvas held as floats is written 640, an integral f64 as 12345678 (spec 2.1, 3)
    hn = header(width=640.0, height=400.0, background=[1.0, 1.0, 1.0, 1.0], meta={"fps": 25.0, "scale": 0.5},
                columns=default_columns() + [("x_total", "f64")])
    rn = strokes(hn, 4, 10)
    rn["x_total"] = [12345678.0, 100.0, -0.0, 0.1 + 0.2]
    yield "v-canonical-numbers.strokes", encode(hn, rn), rn
    yield "v-canonical-numbers.txt", encode(hn, rn, text=True), rn
    # extreme but valid numbers
    he = header()
    re_ = strokes(he, 6, 7)
    re_["x"] = [0.0, -0.0, np.finfo(np.float32).max, -np.finfo(np.float32).max, np.float32(1e-45), 1e-38]
    re_["direction"] = [0, 360, -720, 1e9, 45.5, -0.0]
    re_["size"] = [0, 1e-30, 3.4e38, 1, 2, 3]
    yield "v-extreme-values.strokes", encode(he, re_), re_
    yield "v-extreme-values.txt", encode(he, re_, text=True), re_
    # core columns in another order, and narrower/wider core types
    ho = header(columns=[("shape", "u8"), ("direction", "f32"), ("size", "f32"), ("a", "f32"), ("b", "f32"),
                         ("g", "f32"), ("r", "f32"), ("y", "f64"), ("x", "f64")])
    ro = strokes(ho, 5, 8)
    yield "v-column-order.strokes", encode(ho, ro), ro
    yield "v-column-order.txt", encode(ho, ro, text=True), ro
    # format 1.1: the shade column
    hs = header(columns=default_columns(["shade"]))
    rs = strokes(hs, 6, 9)
    rs["shade"] = [0, 1, 2, 3, 4, 0]
    yield "v-shade.strokes", encode(hs, rs), rs
    yield "v-shade.txt", encode(hs, rs, text=True), rs
    # format 1.2: path strokes, a record a control point
    hp = header(columns=default_columns(["vertex"]))
    rp = strokes(hp, 9, 11)
    rp["vertex"] = [0, 1, 2, 3, 0, 0, 1, 2, 0]
    yield "v-paths.strokes", encode(hp, rp), rp
    yield "v-paths.txt", encode(hp, rp, text=True), rp
    # hand-written text: no #types, no #brush, comments, blank lines, tabs, CRLF, bare #end
    yield "v-handwritten.txt", (b"#strokes 1.0\n# a painting written by hand\n#canvas 100 100\n#\n"
                                b"# x y r g b a size direction shape\n"
                                b"10 10 1 0 0 1 20 0 circle\n\n"
                                b"50\t50\t0 1 0 0.5 30.5 45 rect\n"
                                b"  90 90 0 0 1 1 10 -30 cone  \n"
                                b"#end\n"), HANDWRITTEN
    yield "v-crlf.txt", (b"#strokes 1.0\r\n#canvas 100 100 px\r\n# x y r g b a size direction shape\r\n"
                         b"1 2 0.5 0.5 0.5 1 3 4 ellipse\r\n#end 1\r\n"), CRLF
    yield from settled_valid_cases()


def settled_valid_cases():
    """Valid streams of what spec 1.2 left open and 1.3 settles (spec/CHANGES.md)."""
    hn = header(columns=default_columns(["class"]) + [("x_n", "i16")])
    rn = np.zeros(3, hn.dtype)
    rn[0] = (5, 0.5, 1, 0.1, 1, 0, 100, 0.001, 0, 2, 5)
    rn[1] = (5, 0.5, -0.0, -0.0, 0, 0.25, 1, 0, 1, 0, -7)
    rn[2] = (0, 0, 0, 0, 0, 1, 0, 0, 2, 3, 0)
    # every number form a reader must take: signs, bare points, exponents; tabs, trailing blanks, a bare '#'
    yield "v-number-forms.txt", (b"#strokes 1.0\n#canvas 640 400\n#\n#types f32 f32 f32 f32 f32 f32 f32 f32 u16 u8 i16\n"
                                 b"# x y r g b a size direction shape class x_n\n"
                                 b"+5 .5 1. 1e-1 1E+0 0e0 1e2 1e-3 circle +2 +5\n"
                                 b"5.0\t0.50 -0 -.0 0.0e5 2.5E-1 1. 0 ellipse 0 -7 \t\n"
                                 b"0 0 0 0 0 1 0 0 rect 3 -0\n#end  3\n"), rn
    # a binary canvas without units is in px, as a text one is
    body = json.dumps({"canvas": {"width": 640, "height": 400}, "columns": default_columns()},
                      separators=(",", ":")).encode()
    empty = np.zeros(0, header().dtype)
    yield "v-binary-default-units.strokes", binary_prefix(1, 0, body) + done(0), empty
    # members are "the same" by value: 640 and 640.0, brush parameters in any member order
    a = (b"#strokes 1.0\n#canvas 640 400 px\n#brush polygon {\"sides\":6,\"x_k\":1}\n"
         b"# x y r g b a size direction shape\n1 1 0 0 0 1 1 0 polygon\n#end 1\n")
    b = (b"#strokes 1.0\n#canvas 640.0 4e2\n#brush polygon {\"x_k\":1.0,\"sides\":6}\n"
         b"# x y r g b a size direction shape\n2 2 0 0 0 1 1 0 polygon\n#end 1\n")
    hm = header(brushes=[Brush("polygon", {"sides": 6, "x_k": 1})])
    rm = np.zeros(2, hm.dtype)
    rm[0] = (1, 1, 0, 0, 0, 1, 1, 0, 0)
    rm[1] = (2, 2, 0, 0, 0, 1, 1, 0, 0)
    yield "v-members-same-by-value.txt", a + b, rm
    # a standard column of another type keeps its rule (class 0..3 as f64), lambda2 above lambda1 is allowed
    hs = header(columns=default_columns() + [("class", "f64"), ("lambda1", "f32"), ("lambda2", "f32")])
    rs = strokes(hs, 3, 13)
    rs["class"], rs["lambda1"], rs["lambda2"] = [0, 1.5, 3], [1, 2, 3], [2, 1, 4]
    yield "v-standard-column-type.txt", encode(hs, rs, text=True), rs
    # JSON nested to the limit: 64 levels in the binary header, so a meta value of 62 in either encoding
    deep = json.loads("[" * 62 + "]" * 62)
    hd = header(meta={"deep": deep})
    yield "v-nesting-limit.strokes", encode(hd, empty), empty
    yield "v-nesting-limit.txt", encode(hd, empty, text=True), empty
    # a data line of exactly 1 MiB before its LF
    line = b"1 1 0 0 0 1 1 0 circle"
    yield "v-longest-line.txt", (b"#strokes 1.0\n#canvas 10 10\n# x y r g b a size direction shape\n" + line
                                 + b" " * ((1 << 20) - len(line)) + b"\n#end 1\n"), _core([(1, 1, 0, 0, 0, 1, 1, 0, 0)])


def invalid_cases():
    """Yield (name, bytes) of invalid streams; the code is in the name."""
    h = header()
    body = h.to_json_bytes()
    rec = strokes(h, 5)
    good = encode(h, rec)
    text = encode(h, rec, text=True)
    hdr_end = 14 + len(body)
    yield "x-empty-file.strokes", b""
    hp = header(columns=default_columns(["vertex"]))
    rp = strokes(hp, 4, 12)
    rp["vertex"] = [0, 1, 3, 0]  # point 3 after point 1
    yield "x-value-vertex-gap.strokes", binary_prefix(1, 2, hp.to_json_bytes()) + chunk(rp) + done(4)
    rp["vertex"] = [1, 2, 0, 1]  # the stream starts inside a path
    yield "x-value-vertex-first.txt", encode_unchecked_text(hp, rp)
    yield "x-bad-magic-binary.strokes", b"\x89STX\r\n\x1a\n" + good[8:]
    yield "x-bad-magic-png.strokes", b"\x89PNG\r\n\x1a\n" + b"\0" * 32
    yield "x-bad-magic-gzip.strokes", b"\x1f\x8b\x08\x00" + b"\0" * 20
    yield "x-bad-magic-text.txt", b"strokes 1.0\n#canvas 1 1\n# x y r g b a size direction shape\n#end\n"
    yield "x-bad-magic-trailing-garbage.strokes", good + b"garbage"
    yield "x-truncated-magic.strokes", good[:5]
    yield "x-truncated-header.strokes", good[:hdr_end - 10]
    yield "x-truncated-record.strokes", good[:hdr_end + 8 + 2 * h.dtype.itemsize + 7]
    yield "x-truncated-no-end.strokes", good[:-12]
    yield "x-truncated-end-marker.strokes", good[:-3]
    yield "x-truncated-header.txt", text[:text.index(b"#types")]
    yield "x-truncated-no-end.txt", text[:text.index(b"#end")]
    yield "x-truncated-line.txt", text[:text.index(b"#end") - 5]
    yield "x-version-newer-major.strokes", binary_prefix(2, 0, body) + chunk(rec) + done(5)
    yield "x-version-newer-major.txt", text.replace(b"#strokes 1.0", b"#strokes 2.0", 1)
    yield "x-version-zero-major.strokes", binary_prefix(0, 9, body) + chunk(rec) + done(5)
    yield "x-limit-absurd-header.strokes", binary_prefix(1, 0, body, hlen=0xFFFFFFF0)
    yield "x-truncated-lying-header-length.strokes", binary_prefix(1, 0, body, hlen=len(body) + 1000) + b"x" * 50
    yield "x-limit-absurd-chunk.strokes", binary_prefix(1, 0, body) + chunk(rec[:1], n=0xFFFFFFFF)
    # the records hold one more f32 column than the header declares; the (valid, zero) values are read,
    # then the next chunk tag is not where the header's record size puts it
    wider = np.zeros(5, header(columns=default_columns() + [("x_extra", "f32")]).dtype)
    yield "x-corrupt-record-size.strokes", (binary_prefix(1, 0, body) + chunk(wider[:2]) + chunk(wider[2:])
                                            + done(5))
    # the chunk tags are a closed set: a tag no version defines is corrupt, never skipped
    yield "x-corrupt-unknown-chunk-tag.strokes", (binary_prefix(1, 1, body) + chunk(rec[:2])
                                                  + b"XTRA" + struct.pack("<I", 4) + b"abcd" + chunk(rec[2:])
                                                  + done(5))
    yield "x-corrupt-empty-chunk.strokes", binary_prefix(1, 0, body) + chunk(rec[:0]) + done(0)
    yield "x-count-mismatch.strokes", binary_prefix(1, 0, body) + chunk(rec) + done(6)
    yield "x-count-mismatch.txt", text.replace(b"#end 5", b"#end 4")
    for code_case, col, value in (("nan", "x", np.nan), ("inf", "size", np.inf),
                                  ("negative-size", "size", -1.0), ("alpha", "a", 1.5),
                                  ("colour-range", "g", -0.25)):
        bad = rec.copy()
        bad[col][3] = value
        yield f"x-value-{code_case}.strokes", binary_prefix(1, 0, body) + chunk(bad) + done(5)
    yield "x-value-nan.txt", text.replace(b"\n" + text.split(b"\n")[-3].split(b" ")[0] + b" ",
                                          b"\nnan ", 1)
    yield "x-value-thinness.strokes", _with_column(rec, "thinness", 1.5)
    bad = rec.copy()
    bad["shape"][2] = len(h.brushes)
    yield "x-shape-index.strokes", binary_prefix(1, 0, body) + chunk(bad) + done(5)
    yield "x-shape-unknown-name.txt", text.replace(b" " + h.brush_names[int(rec["shape"][0])].encode() + b"\n",
                                                   b" watercolour\n", 1)
    dup = body.replace(b'["y","f32"]', b'["x","f32"]')
    yield "x-column-duplicate.strokes", binary_prefix(1, 0, dup) + chunk(rec) + done(5)
    yield "x-column-duplicate.txt", text.replace(b"# x y r", b"# x x r", 1)
    missing = body.replace(b',["direction","f32"]', b"")
    yield "x-column-missing-core.strokes", binary_prefix(1, 0, missing) + done(0)
    yield "x-column-missing-core.txt", (b"#strokes 1.0\n#canvas 10 10\n# x y r g b a size shape\n#end\n")
    yield "x-column-bad-type.strokes", binary_prefix(1, 0, body.replace(b'["a","f32"]', b'["a","f16"]')) + done(0)
    yield "x-column-signed-shape.strokes", binary_prefix(1, 0, body.replace(b'["shape","u16"]', b'["shape","i16"]')) + done(0)
    yield "x-column-bad-name.txt", b"#strokes 1.0\n#canvas 10 10\n# x y r g b a size direction shape Weight\n#end\n"
    yield "x-header-bad-json.strokes", binary_prefix(1, 0, body[:-1] + b",}") + done(0)
    yield "x-header-not-object.strokes", binary_prefix(1, 0, b"[1,2]") + done(0)
    yield "x-header-nan-canvas.strokes", binary_prefix(1, 0, body.replace(b'"width":640', b'"width":NaN')) + done(0)
    yield "x-header-negative-canvas.txt", text.replace(b"#canvas 640 400", b"#canvas -640 400", 1)
    yield "x-header-no-canvas.txt", b"#strokes 1.0\n# x y r g b a size direction shape\n#end\n"
    yield "x-header-no-column-line.txt", b"#strokes 1.0\n#canvas 10 10\n#end\n"
    yield "x-header-texture-without-path.strokes", binary_prefix(
        1, 0, body.replace(b'{"name":"cone"}', b'{"name":"texture:oil"}')) + done(0)
    yield "x-header-unknown-colorspace.txt", text.replace(b"#colorspace srgb", b"#colorspace cmyk", 1)
    yield "x-syntax-bad-number.txt", text.replace(b"\n" + text.split(b"\n")[-3].split(b" ")[0] + b" ",
                                                  b"\n1.2.3 ", 1)
    yield "x-syntax-field-count.txt", text.replace(b"#end 5", b"1 2 3\n#end 6")
    yield "x-syntax-header-in-data.txt", text.replace(b"#end 5", b"#meta late 1\n#end 5")
    other = header(width=320)
    yield "x-member-mismatch.strokes", good + encode(other, strokes(other, 2))
    yield from settled_invalid_cases()


TEXT_HEAD = b"#strokes 1.0\n#canvas 10 10\n"
COLUMN_LINE = b"# x y r g b a size direction shape"
ONE = b"1 1 0 0 0 1 1 0 circle"


def _text(extra_header: bytes = b"", columns: bytes = b"", line: bytes = ONE, types: bytes = b"",
          version: bytes = b"1.0") -> bytes:
    types_line = b"#types f32 f32 f32 f32 f32 f32 f32 f32 u16 " + types + b"\n" if types else b""
    count = b"1" if line else b""
    body = line + b"\n" if line else b""
    return (b"#strokes " + version + b"\n#canvas 10 10\n" + extra_header + types_line + COLUMN_LINE + columns
            + b"\n" + body + b"#end " + count + b"\n").replace(b"#end \n", b"#end\n")


def settled_invalid_cases():
    """An invalid file for every MUST of the spec that had none, and for what 1.3 settles (spec/CHANGES.md)."""
    # value ranges of the colour spaces and of the standard columns
    yield "x-value-linear-negative.txt", _text(b"#colorspace linear-srgb\n", line=b"1 1 -0.5 0 0 1 1 0 circle")
    yield "x-value-lab-lightness.txt", _text(b"#colorspace lab\n#background 50 0 0 1\n",
                                             line=b"1 1 100.5 0 0 1 1 0 circle")
    for name, typ, value, version in (("class", b"u8", b"4", b"1.0"), ("unit", b"u8", b"3", b"1.1"),
                                      ("shade", b"u8", b"5", b"1.1"), ("bend", b"f32", b"-1", b"1.0"),
                                      ("lambda1", b"f32", b"-0.5", b"1.0"), ("thinness", b"f32", b"-0.1", b"1.0")):
        yield f"x-value-{name}.txt", _text(columns=b" " + name.encode(), line=ONE + b" " + value, types=typ,
                                            version=version)
    yield "x-value-background.txt", _text(b"#background 1 1 1.5 1\n", line=b"")
    yield "x-value-background-alpha.txt", _text(b"#background 1 1 1 -1\n", line=b"")
    yield "x-value-integer-overflow.txt", _text(columns=b" x_n", line=ONE + b" 256", types=b"u8")
    yield "x-value-f32-overflow.txt", _text(line=b"1e39 1 0 0 0 1 1 0 circle")
    yield "x-value-member-inside-path.txt", (_text(columns=b" vertex", line=ONE + b" 0", types=b"u16", version=b"1.2")
                                             + _text(columns=b" vertex", line=ONE + b" 1", types=b"u16",
                                                     version=b"1.2"))
    hv = header(columns=default_columns(["vertex"]))
    rv = strokes(hv, 4, 14)
    rv["vertex"] = [0, 1, 5, 6]  # the break falls exactly between two chunks
    yield "x-value-vertex-chunk-boundary.strokes", (binary_prefix(1, 2, hv.to_json_bytes()) + chunk(rv[:2])
                                                    + chunk(rv[2:]) + done(4))
    # limits
    yield "x-limit-columns.txt", _text(columns=b"".join(b" c%d" % i for i in range(1016)), line=b"")
    yield "x-limit-line.txt", _text(line=ONE + b" " * ((1 << 20) - len(ONE) + 1))
    yield "x-limit-header-line.txt", _text(b"#meta note \"" + b"a" * (1 << 20) + b"\"\n", line=b"")
    yield "x-column-brushes-for-shape-type.txt", (TEXT_HEAD + b"".join(b"#brush b%d\n" % i for i in range(257))
                                                  + b"#types f32 f32 f32 f32 f32 f32 f32 f32 u8\n" + COLUMN_LINE
                                                  + b"\n#end\n")
    deep = b"[" * 63 + b"]" * 63
    yield "x-header-nesting.txt", _text(b"#meta deep " + deep + b"\n", line=b"")
    body = json.dumps({"canvas": {"width": 10, "height": 10}, "columns": default_columns()},
                      separators=(",", ":")).encode()[:-1] + b',"meta":{"deep":' + deep + b"}}"
    yield "x-header-nesting.strokes", binary_prefix(1, 0, body) + done(0)
    # the header's own rules
    yield "x-header-duplicate-brush.txt", _text(b"#brush circle\n#brush circle\n", line=b"")
    yield "x-header-meta-key.txt", _text(b"#meta Title 1\n", line=b"")
    yield "x-header-duplicate-meta-key.txt", _text(b"#meta k 1\n#meta k 2\n", line=b"")
    plain = json.dumps({"canvas": {"width": 10, "height": 10}, "columns": default_columns()},
                       separators=(",", ":")).encode()[:-1] + b',"meta":{"k":1}}'  # (shallow: one fault a file)
    yield "x-header-duplicate-member.strokes", binary_prefix(1, 0, plain.replace(b',"meta":', b',"meta":{},"meta":')) + done(0)
    yield "x-header-short.strokes", binary_prefix(1, 0, b"{") + done(0)
    yield "x-header-field-name.strokes", binary_prefix(1, 0, plain.replace(b',"meta":', b',"Later field":1,"meta":')) + done(0)
    yield "x-header-types-count.txt", _text(columns=b" x_n", line=b"", types=b"")[:0] + (
        TEXT_HEAD + b"#types f32 f32 f32 f32 f32 f32 f32 f32 u16\n" + COLUMN_LINE + b" x_n\n#end\n")
    yield "x-header-field-not-json.txt", _text(b"#x-later hello world\n", line=b"")
    yield "x-header-blank-line.txt", _text(b"\n", line=b"")
    yield "x-header-history-control.txt", _text(b"#history made\tby hand\n", line=b"")
    yield "x-header-brush-qualifier.txt", _text(b"#brush texture: {\"path\":\"a.png\"}\n", line=b"")
    # the number syntax
    yield "x-syntax-number-underscore.txt", _text(line=b"1_000 1 0 0 0 1 1 0 circle")
    yield "x-syntax-number-hex.txt", _text(line=b"0x10 1 0 0 0 1 1 0 circle")
    yield "x-syntax-integer-fraction.txt", _text(columns=b" x_n", line=ONE + b" 5.0", types=b"u8")
    yield "x-syntax-integer-exponent.txt", _text(columns=b" x_n", line=ONE + b" 1e2", types=b"u8")
    yield "x-syntax-end-count.txt", _text(line=b"").replace(b"#end\n", b"#end -1\n")
    yield "x-syntax-trailing-comment.txt", _text(line=ONE + b" # a comment")
    # where a stream starts and ends
    yield "x-truncated-partial-magic.txt", b"#stro"
    yield "x-truncated-partial-magic.strokes", MAGIC[:3]
    yield "x-truncated-end-without-lf.txt", _text()[:-1]
    yield "x-bad-magic-leading-space.txt", b" " + _text()
    yield "x-bad-magic-byte-order-mark.txt", b"\xef\xbb\xbf" + _text()
    yield from silences_invalid_cases()


def _binary_header(**members) -> bytes:
    """A binary stream of no strokes whose header is ``members`` (canvas 10 x 10 and the core columns unless
    given; a member given as None is left out)."""
    doc = {"canvas": {"width": 10, "height": 10}, "columns": default_columns()}
    doc.update(members)
    doc = {k: v for k, v in doc.items() if v is not None}
    return binary_prefix(1, 0, json.dumps(doc, separators=(",", ":")).encode()) + done(0)


def silences_invalid_cases():
    """Invalid files for what a second reader written from the spec alone had to guess (issue 37, spec 1.2)."""
    name33 = b"x" + b"a" * 32
    yield "x-column-name-too-long.txt", _text(columns=b" " + name33, line=ONE + b" 1", types=b"f32")
    yield "x-column-types-unknown.txt", _text(columns=b" x_n", line=ONE + b" 1", types=b"f16")
    yield "x-header-column-entry-not-pair.strokes", _binary_header(columns=default_columns() + [["x_n"]])
    for name, value in (("shade", b"5"), ("unit", b"3")):  # a 1.0 stream's too: the rule binds every version
        yield f"x-value-{name}-in-1-0.txt", _text(columns=b" " + name.encode(), line=ONE + b" " + value, types=b"u8")
    yield "x-value-lambda2.txt", _text(columns=b" lambda2", line=ONE + b" -0.5", types=b"f32")
    yield "x-value-class-fraction.txt", _text(columns=b" class", line=ONE + b" 3.5", types=b"f64")
    yield "x-value-background-lab.txt", _text(b"#colorspace lab\n#background 100.5 0 0 1\n", line=b"")
    yield "x-value-background-linear.txt", _text(b"#colorspace linear-srgb\n#background -0.1 0 0 1\n", line=b"")
    yield "x-syntax-nan-integer.txt", _text(columns=b" x_n", line=ONE + b" nan", types=b"u8")
    yield "x-shape-number.txt", _text(line=b"1 1 0 0 0 1 1 0 0")
    yield "x-header-brush-name-long.txt", _text(b"#brush texture:" + b"a" * 248 + b" {\"path\":\"a.png\"}\n", line=b"")
    yield "x-header-brush-second-colon.txt", _text(b"#brush texture:a:b {\"path\":\"a.png\"}\n", line=b"")
    yield "x-header-brush-params-not-object.txt", _text(b"#brush polygon [6]\n", line=b"")
    yield "x-header-brush-params-name.txt", _text(b"#brush polygon {\"name\":\"rect\"}\n", line=b"")
    yield "x-header-brush-texture-path-number.strokes", _binary_header(brushes=[{"name": "texture:a", "path": 5}])
    yield "x-header-binary-no-canvas.strokes", _binary_header(canvas=None)
    yield "x-header-binary-no-columns.strokes", _binary_header(columns=None)
    yield "x-header-canvas-unit.strokes", _binary_header(canvas={"width": 10, "height": 10, "units": "furlong"})
    yield "x-header-canvas-member.strokes", _binary_header(canvas={"width": 10, "height": 10, "depth": 3})
    yield "x-header-canvas-unit.txt", _text().replace(b"#canvas 10 10\n", b"#canvas 10 10 furlong\n")
    yield "x-header-history-control.strokes", _binary_header(history=["made\tby hand"])
    yield "x-header-history-no-separator.txt", _text(b"#history\n", line=b"")
    yield "x-header-meta-key.strokes", _binary_header(meta={"Title": 1})
    yield "x-header-number-range.strokes", binary_prefix(1, 0, b'{"canvas":{"width":1e400,"height":10},"columns":'
                                                         + json.dumps(default_columns(), separators=(",", ":")).encode()
                                                         + b"}") + done(0)
    yield "x-header-lone-surrogate.strokes", binary_prefix(1, 0, b'{"canvas":{"width":10,"height":10},"columns":'
                                                           + json.dumps(default_columns(), separators=(",", ":")).encode()
                                                           + b',"meta":{"k":"\\ud800"}}') + done(0)
    deep63 = b"[" * 62 + b"]" * 62
    yield "x-header-nesting-brush.txt", _text(b"#brush polygon {\"sides\":6,\"deep\":" + deep63 + b"}\n", line=b"")
    yield "x-header-nesting-key.txt", _text(b"#later " + b"[" * 64 + b"]" * 64 + b"\n", line=b"")
    yield "x-header-keyword-twice.txt", _text(b"#colorspace srgb\n#colorspace srgb\n", line=b"")
    yield "x-header-strokes-again.txt", _text(b"#strokes 1.0\n", line=b"")
    yield "x-header-canvas-one-field.txt", _text().replace(b"#canvas 10 10\n", b"#canvas 10\n")
    yield "x-header-canvas-four-fields.txt", _text().replace(b"#canvas 10 10\n", b"#canvas 10 10 px 1\n")
    yield "x-header-background-three.txt", _text(b"#background 1 1 1\n", line=b"")
    yield "x-header-line-tab.txt", _text(b"#\tx\n", line=b"")
    yield "x-header-first-line.txt", _text().replace(b"#strokes 1.0\n", b"#strokes 1.0.1\n")
    yield "x-version-zero-major.txt", _text(version=b"0.9")
    yield "x-limit-line-cr.txt", _text(line=b"").replace(b"#end\n", b"# " + b"c" * ((1 << 20) - 2) + b"\r\n#end\n")
    yield "x-member-colorspace.txt", _text() + _text(b"#colorspace lab\n")
    yield "x-member-brushes.txt", _text() + _text(b"#brush circle\n", line=b"1 1 0 0 0 1 1 0 circle")
    yield "x-member-columns.txt", _text() + _text(columns=b" x_n", line=ONE + b" 1", types=b"f32")
    good = encode(header(), strokes(header(), 2))
    yield "x-bad-magic-space-binary.strokes", b" " + good
    yield "x-truncated-partial-magic-after-end.strokes", good + MAGIC[:3]


def encode_unchecked_text(h: Header, rec: np.ndarray) -> bytes:
    """Text with the records' last column (``vertex`` here) as given, valid or not: written with zeros there,
    then each data line's last field replaced."""
    zero = rec.copy()
    zero[rec.dtype.names[-1]] = 0
    lines = encode(h, zero, text=True).split(b"\n")
    values = iter(rec[rec.dtype.names[-1]])
    out = [line.rsplit(b" ", 1)[0] + b" " + str(int(next(values))).encode() if line and not line.startswith(b"#")
           else line for line in lines]
    return b"\n".join(out)


def _with_column(rec, name, value):
    h = header(columns=default_columns([name]))
    r = np.zeros(len(rec), h.dtype)
    for n in rec.dtype.names:
        r[n] = rec[n]
    r[name] = 0.5
    r[name][1] = value
    return binary_prefix(1, 0, h.to_json_bytes()) + chunk(r) + done(len(r))


def describe(records: np.ndarray) -> dict:
    """Expected outcome of a valid file: its count, columns and the SHA-256 of its records."""
    return {"outcome": "ok", "count": int(len(records)),
            "columns": [[n, records.dtype[n].str] for n in records.dtype.names],
            "records_sha256": hashlib.sha256(records.tobytes()).hexdigest()}


def main(argv):
    write_gold = "--gold" in argv
    valid = {name: (data, rec) for name, data, rec in valid_cases()}
    invalid = dict(invalid_cases())
    expected = {}
    for folder, cases in (("valid", valid), ("invalid", invalid)):
        out = HERE / folder
        if out.exists():
            shutil.rmtree(out)
        out.mkdir()
        for name, data in sorted(cases.items()):
            if folder == "valid":
                data, rec = data
                expected[f"{folder}/{name}"] = describe(rec)
            (out / name).write_bytes(data)
            if folder == "invalid":
                code = name[2:].rsplit(".", 1)[0]
                code = next(c for c in ("bad-magic", "empty", "truncated", "version", "header", "column", "limit",
                                        "corrupt", "shape", "value", "syntax", "count", "member")
                            if code.startswith(c))
                expected[f"{folder}/{name}"] = {"outcome": "error", "code": code}
    gold = HERE / "gold"
    if write_gold:
        # the files of the newest minor version: those that need it (older ones have gold of their own)
        from strokefmt.format.schema import FORMAT_MINOR
        target = gold / f"v1.{FORMAT_MINOR}"
        if target.exists():
            sys.exit(f"{target} exists: gold files are never regenerated")
        target.mkdir(parents=True)
        gold_expected = {}
        for name, (data, rec) in sorted(valid.items()):
            minor = data[9] if data[:1] == b"\x89" else int(data.split(b"\n", 1)[0].split(b".")[1])
            if FORMAT_MINOR == 0 or minor == FORMAT_MINOR:
                (target / name).write_bytes(data)
                gold_expected[name] = describe(rec)
        (target / "expected.json").write_text(json.dumps(gold_expected, indent=1, sort_keys=True) + "\n")
    (HERE / "expected.json").write_text(json.dumps(expected, indent=1, sort_keys=True) + "\n")
    lines = ["# Expected outcomes of the conformance files", "",
             "Generated by `make_suite.py` with `expected.json`; `gold/` files have their own `expected.json`.",
             "",
             "A valid file's outcome is its count of records (a path stroke counts each of its points, spec 1.7),",
             "its columns, and in `expected.json` the SHA-256 of its records: those of every member in stream",
             "order, each the values of its columns in schema order, little-endian, packed with no padding (the",
             "binary record layout, whatever the file's encoding).  The `gold/` files are twins: `v-NAME.strokes`",
             "and `v-NAME.txt` hold the same painting in the two encodings, both canonical, so a conforming",
             "writer given either one's decoded painting writes the other byte for byte.",
             "", "| file | outcome |", "|---|---|"]
    for name, exp in sorted(expected.items()):
        outcome = f"ok, {exp['count']} records" if exp["outcome"] == "ok" else f"error `{exp['code']}`"
        lines.append(f"| `{name}` | {outcome} |")
    (HERE / "EXPECTED.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {len(valid)} valid and {len(invalid)} invalid files")


if __name__ == "__main__":
    main(sys.argv[1:])
