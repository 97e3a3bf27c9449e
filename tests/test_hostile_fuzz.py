"""Property tests of hostile input in the suite (the atheris fuzzers in tests/fuzz/ run longer, `make fuzz`):
random brush tables and headers, random typed colours, expressions and JSON values raise only the library's
own errors, never a crash."""

import json

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from strokefmt.format.colour_names import parse_colour
from strokefmt.format.errors import StrokeError
from strokefmt.format.painting import Painting
from strokefmt.format.stream import decode, encode
from strokefmt.format.values import read_json
from strokefmt.ops.expr import Expression, parse_assignment
from strokefmt.ops.grid import grid

JSON = st.recursive(st.none() | st.booleans() | st.integers(-2**70, 2**70) | st.floats(allow_nan=False)
                    | st.text(max_size=12), lambda inner: st.lists(inner, max_size=4)
                    | st.dictionaries(st.text(max_size=6), inner, max_size=4), max_leaves=12)
BRUSH_NAMES = st.sampled_from(["polygon", "curve", "texture:a", "texture:../b", "circle", "cone", "points",
                               "texture:x/y", "nonsense"])
PARAMS = st.dictionaries(st.sampled_from(["sides", "path", "ink", "bend", "other"]), JSON, max_size=3)


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(BRUSH_NAMES, PARAMS), min_size=1, max_size=4, unique_by=lambda b: b[0]))
def test_random_brush_tables_give_library_errors_only(tmp_path_factory, table):
    from strokefmt.render.compose import render
    from strokefmt.render.svg import painting_to_svg

    p = grid(20, 10, 5)
    body = json.loads(p.header.to_json_bytes())
    body["brushes"] = [{"name": n, **{k: v for k, v in params.items() if k != "name"}} for n, params in table]
    data = encode(p.header, p.strokes)
    start = 14 + int.from_bytes(data[10:14], "little")
    new_body = json.dumps(body, separators=(",", ":"), allow_nan=True).encode()
    hostile = data[:10] + len(new_body).to_bytes(4, "little") + new_body + data[start:]
    folder = str(tmp_path_factory.mktemp("brushes"))
    try:
        header, strokes = decode(hostile)
        strokes["shape"] = np.arange(len(strokes)) % len(header.brushes)
        painting = Painting(header, strokes)
        render(painting, 20, 10, brush_folders=[folder])
        painting_to_svg(painting, 20, 10, brush_folders=[folder])
    except StrokeError:
        pass


def typed_text_errors_only(text: str) -> None:
    """Parse ``text`` as a colour, an expression, an assignment and a JSON value; each may fail only with its
    own error (also the body of the atheris fuzzer tests/fuzz/fuzz_options.py)."""
    try:
        parse_colour(text)
    except ValueError:
        pass
    for parse in (Expression, parse_assignment):
        try:
            parse(text)
        except StrokeError:
            pass
    try:
        read_json(text)
    except ValueError:
        pass


@settings(max_examples=400, deadline=None)
@given(st.text(max_size=60))
def test_typed_text_gives_its_own_errors_only(text):
    typed_text_errors_only(text)


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 100_000))
def test_deep_json_is_refused_without_recursion(depth):
    text = "[" * depth + "]" * depth
    try:
        value = read_json(text)
        assert depth <= 64 and isinstance(value, list)
    except ValueError as exc:
        assert depth > 64 and "nested" in str(exc)
