"""The value rules (strokefmt/format/values.py, spec 1.3 and 1.7) by the exact message and stroke they name: a
reader that refused the right file with the wrong stroke number, or named a range it does not check, would
send a user to the wrong line.  Worked by hand, a rule at a time, in every colour space's bounds."""

import numpy as np
import pytest

from strokefmt.format.errors import StrokeError
from strokefmt.format.schema import Header, default_columns
from strokefmt.format.values import check_values, fill_value, stroke_width, thinness_for


def records(n=6, colorspace="srgb", extra=()):
    header = Header(columns=default_columns(extra), width=100, height=100, colorspace=colorspace)
    header.validate()
    s = np.zeros(n, header.dtype)
    s["size"], s["a"] = 4.0, 1.0
    return header, s


def refusal(header, s, **kwargs):
    with pytest.raises(StrokeError) as caught:
        check_values(s, header, **kwargs)
    return caught.value.code, caught.value.message, caught.value.stroke


def test_the_first_bad_stroke_is_named_as_the_user_counts_it():
    header, s = records()
    s["x"][[3, 5]] = np.nan
    assert refusal(header, s) == ("value", "stroke 3: x is nan; values must be finite", 3)
    assert refusal(header, s, offset=100) == ("value", "stroke 103: x is nan; values must be finite", 103)
    s["x"][3] = -np.inf
    assert refusal(header, s) == ("value", "stroke 3: x is -inf; values must be finite", 3)


@pytest.mark.parametrize("colorspace, name, value, rule", [
    ("srgb", "size", -0.5, ">= 0"),
    ("srgb", "a", 1.5, "[0, 1]"),
    ("srgb", "a", -0.25, "[0, 1]"),
    ("srgb", "g", 1.25, "[0, 1]"),
    ("linear-srgb", "b", -1.0, ">= 0"),
    ("lab", "r", 100.5, "[0, 100]"),
])
def test_a_value_out_of_its_range_names_the_range(colorspace, name, value, rule):
    header, s = records(colorspace=colorspace)
    s[name][4] = value
    assert refusal(header, s, offset=7) == ("value", f"stroke 11: {name} is {value!r}; it must be {rule}", 11)


@pytest.mark.parametrize("colorspace, name, value", [("linear-srgb", "r", 40.0), ("lab", "g", -80.0),
                                                      ("lab", "b", 120.0), ("srgb", "direction", -720.0)])
def test_open_ranges_take_any_finite_value(colorspace, name, value):
    header, s = records(colorspace=colorspace)
    s[name][:] = value
    check_values(s, header)


def test_the_ends_of_a_range_are_in_it():
    header, s = records(extra=("thinness", "class"))
    s["a"][:3], s["thinness"][:3], s["size"][:3], s["class"][:3] = 0.0, 1.0, 0.0, 3
    check_values(s, header)
    s["class"][5] = 4
    assert refusal(header, s) == ("value", "stroke 5: class is 4; it must be [0, 3]", 5)


def test_a_shape_outside_the_brush_table():
    header, s = records()
    brushes = len(header.brushes)
    s["shape"][2] = brushes - 1
    check_values(s, header)
    s["shape"][4] = brushes
    message = f"stroke 9: shape index {brushes} is outside the brush table ({brushes} brushes)"
    assert refusal(header, s, offset=5) == ("shape", message, 9)


def test_a_vertex_that_does_not_continue_its_path():
    header, s = records(extra=("vertex",))
    s["vertex"] = [0, 1, 2, 0, 1, 3]
    assert refusal(header, s) == ("value", "stroke 5: vertex 3 does not continue the path before it (vertex 1); "
                                           "0 starts a stroke", 5)
    s["vertex"] = [1, 2, 3, 0, 1, 2]
    assert refusal(header, s) == ("value", "stroke 0: vertex 1 does not continue the path before it (the start "
                                           "of the stream); 0 starts a stroke", 0)
    # a later chunk of a stream may begin inside a path: by default, any chunk but the first
    check_values(s, header, offset=10)
    assert refusal(header, s, offset=10, starts_stream=True) == (
        "value", "stroke 10: vertex 1 does not continue the path before it (the start of the stream); 0 starts a "
                 "stroke", 10)
    s["vertex"] = [0, 1, 2, 0, 1, 2]
    check_values(s, header, starts_stream=True)


def test_empty_records_break_no_rule():
    header, s = records(0)
    check_values(s, header, starts_stream=True)


def test_fill_values_and_widths_by_hand():
    assert [fill_value(n) for n in ("group", "pair", "bend", "a", "x", "layer")] == [-1, -1, 1, 1, 0, 0]
    # F = 0.8: sqrt(0.2 / 1.8) = 1/3 of the length; F = 0 is round; F is clipped below 1
    assert stroke_width([30.0, 30.0, 30.0], [0.8, 0.0, 1.0]) == pytest.approx([10.0, 30.0, 30 * np.sqrt(0.001 / 1.999)])
    assert stroke_width(12.0, -1.0) == pytest.approx(12.0)
    assert thinness_for([1 / 3, 1.0, 0.0, 2.0]) == pytest.approx([0.8, 0.0, 0.999, 0.0])
