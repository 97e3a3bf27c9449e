"""The library's reading and writing: round trips, streaming, truncation, fuzzing."""

import io

import numpy as np
import pytest
from conftest import make_painting
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from strokefmt import Header, StrokeError, StrokeReader, StrokeWriter, decode, encode
from strokefmt.format.decimal import float32_precisions, parse_numbers
from strokefmt.format.schema import default_columns


def test_binary_text_binary_is_byte_identical(painting):
    b = encode(painting.header, painting.strokes)
    t = encode(painting.header, painting.strokes, text=True)
    assert encode(*decode(t)) == b
    assert encode(*decode(b), text=True) == t
    h, r = decode(b)
    assert r.tobytes() == painting.strokes.tobytes()


def test_text_is_shortest_and_readable():
    p = make_painting(3)
    p.strokes["x"] = [0.447, 512, 1e-7]
    t = encode(p.header, p.strokes, text=True).decode()
    data = [line.split() for line in t.splitlines() if not line.startswith("#")]
    assert [row[0] for row in data] == ["0.447", "512", "1e-07"]


def test_streaming_writer_needs_no_count_and_reader_reads_chunks():
    header = Header(columns=default_columns(), width=10, height=10)
    buf = io.BytesIO()
    writer = StrokeWriter(buf, header)
    parts = [np.zeros(k, header.dtype) for k in (3, 0, 5, 1)]
    for i, part in enumerate(parts):
        part["x"] = i
        writer.write(part)
    writer.close()
    reader = StrokeReader(io.BytesIO(buf.getvalue()), "s")
    chunks = list(reader)
    # chunks are cut by count, not where the writes ended (canonical chunking): one chunk of 9
    assert [len(c) for c in chunks] == [9]
    assert chunks[0]["x"].tolist() == [0, 0, 0, 2, 2, 2, 2, 2, 3]
    assert reader.count == 9


def test_large_stream_is_chunked():
    p = make_painting(300_000, seed=3)
    data = encode(p.header, p.strokes)
    reader = StrokeReader(io.BytesIO(data), "s")
    sizes = [len(c) for c in reader]
    assert sum(sizes) == 300_000 and len(sizes) > 5
    assert max(sizes) * p.strokes.dtype.itemsize <= 1 << 20


@pytest.mark.parametrize("text", [False, True])
def test_every_cut_is_detected(text):
    p = make_painting(4)
    data = encode(p.header, p.strokes, text=text)
    for cut in range(0, len(data)):
        with pytest.raises(StrokeError) as info:
            decode(data[:cut])
        assert info.value.code in ("truncated", "empty", "count"), (cut, str(info.value))


def test_concatenation_appends_members(painting):
    a = encode(painting.header, painting.strokes[:10])
    b = encode(painting.header, painting.strokes[10:], text=True)
    h, r = decode(a + b)
    assert r.tobytes() == painting.strokes.tobytes()


def test_concatenation_of_different_layouts_is_an_error(painting):
    other = make_painting(5, width=100)
    with pytest.raises(StrokeError) as info:
        decode(encode(painting.header, painting.strokes) + encode(other.header, other.strokes))
    assert info.value.code == "member"


def test_writer_refuses_wrong_dtype(painting):
    with pytest.raises(StrokeError) as info:
        encode(painting.header, painting.strokes[["x", "y"]])
    assert info.value.code == "usage"


def test_precision_search_is_exact_on_many_values():
    rng = np.random.default_rng(5)
    values = np.concatenate([
        rng.random(100_000).astype(np.float32),
        (rng.standard_normal(100_000) * 10.0 ** rng.integers(-20, 20, 100_000)).astype(np.float32),
        rng.integers(-10**6, 10**6, 10_000).astype(np.float32),
        np.array([0, -0.0, 1, 0.1, 0.447, 3.4028235e38, 1e-45, 1e-38, 123456789], np.float32),
    ])
    p = float32_precisions(values)
    text = [("%.*g" % (int(k), float(v))).encode() for k, v in zip(p, values)]
    back = parse_numbers(np.array(text, dtype="S"), np.float32)
    assert np.array_equal(back.view(np.uint32), values.view(np.uint32))
    # and none is longer than needed where a shorter form exists
    assert (p[np.isin(values, np.float32([0.1, 0.447]))] == [1, 3]).all()


def test_parse_numbers_matches_python_float():
    tokens = [b"1", b"-0", b"0.5", b"12.250", b"-7.125", b"1e-07", b"2.5E+3", b"inf", b"123456789012345",
              b"0.000001", b"99999999999999999"]
    out = parse_numbers(np.array(tokens, dtype="S"), np.float64)
    assert out.tolist() == [float(t) for t in tokens]
    assert str(out[1]) == "-0.0"
    with pytest.raises(ValueError):
        parse_numbers(np.array([b"1.2.3"], dtype="S"), np.float64)
    with pytest.raises(ValueError):
        parse_numbers(np.array([b"1.5"], dtype="S"), np.int64)


# -- fuzzing ---------------------------------------------------------------------
finite32 = st.floats(width=32, allow_nan=False, allow_infinity=False)


@st.composite
def paintings(draw):
    n = draw(st.integers(0, 20))
    extra = draw(st.sampled_from([(), ("thinness",), ("class", "id"), ("x_w",)]))
    header = Header(columns=default_columns(extra) if extra != ("x_w",) else default_columns() + [("x_w", "f64")],
                    width=draw(st.integers(1, 5000)), height=draw(st.floats(0.5, 5000)),
                    meta={"k": draw(st.text(max_size=10))}, history=[draw(st.text(
                        alphabet=st.characters(min_codepoint=32, max_codepoint=0x2FFF, exclude_characters="\x7f"),
                        max_size=20))])
    s = np.zeros(n, header.dtype)
    for name in header.names:
        if name in ("x", "y", "direction"):
            s[name] = draw(st.lists(finite32, min_size=n, max_size=n))
        elif name in ("r", "g", "b", "a", "thinness"):
            s[name] = draw(st.lists(st.floats(0, 1, width=32), min_size=n, max_size=n))
        elif name == "size":
            s[name] = draw(st.lists(st.floats(0, 2.0 ** 100, width=32), min_size=n, max_size=n))
        elif name == "x_w":
            s[name] = draw(st.lists(st.floats(allow_nan=False, allow_infinity=False), min_size=n, max_size=n))
        elif name == "shape":
            s[name] = draw(st.lists(st.integers(0, 9), min_size=n, max_size=n))
        elif name == "class":
            s[name] = draw(st.lists(st.integers(0, 3), min_size=n, max_size=n))
        elif name == "id":
            s[name] = draw(st.lists(st.integers(-2**63, 2**63 - 1), min_size=n, max_size=n))
    return header, s


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(paintings())
def test_fuzz_round_trip(hp):
    header, s = hp
    b = encode(header, s)
    t = encode(header, s, text=True)
    h2, r2 = decode(t)
    assert r2.tobytes() == s.tobytes()
    assert encode(h2, r2) == b


@settings(max_examples=300, deadline=None)
@given(st.binary(max_size=400), st.sampled_from([False, True]), st.integers(0, 400))
def test_fuzz_corrupted_streams_raise_only_format_errors(junk, text, pos):
    p = make_painting(3)
    data = bytearray(encode(p.header, p.strokes, text=text))
    pos = min(pos, len(data))
    mutated = bytes(data[:pos]) + junk + bytes(data[pos + len(junk) // 2:])
    try:
        decode(mutated)
    except StrokeError as exc:
        assert exc.code and str(exc)


@settings(max_examples=300, deadline=None)
@given(st.binary(max_size=200))
def test_fuzz_arbitrary_bytes(data):
    for prefix in (b"", b"#strokes 1.0\n", b"\x89STK\r\n\x1a\n\x01\x00"):
        try:
            decode(prefix + data)
        except StrokeError:
            pass


def test_the_formats_lab_conversions_agree_with_scikit_image():
    """format/colorspace.py's CIE L*a*b* (D65, the sRGB primaries) and scikit-image's rgb2lab / lab2rgb, which the
    methods use on images, are the same conversion: to 0.01 in L*a*b* over the sRGB cube (measured 0.0048: the
    two round D65's white differently, scikit-image's white has a* = -0.0025), a hundredth of a just noticeable
    difference, and back to 1e-4 in sRGB."""
    from skimage.color import lab2rgb, rgb2lab

    from strokefmt.format.colorspace import lab_to_linear, linear_to_lab, linear_to_srgb, srgb_to_linear
    rng = np.random.default_rng(0)
    srgb = np.concatenate([rng.random((5000, 3)), np.eye(3), np.zeros((1, 3)), np.ones((1, 3))])
    ours = linear_to_lab(srgb_to_linear(srgb, np.float64))
    theirs = rgb2lab(srgb[None])[0]
    assert np.abs(ours - theirs).max() < 0.01 and np.abs(ours[:, 0] - theirs[:, 0]).max() < 0.002
    back = linear_to_srgb(np.clip(lab_to_linear(theirs), 0, 1), np.float64)
    assert np.abs(back - lab2rgb(theirs[None])[0]).max() < 1e-4
