"""The value rules (strokefmt/format/values.py, spec 1.3 and 1.7) by the exact message and stroke they name: a
reader that refused the right file with the wrong stroke number, or named a range it does not check, would
send a user to the wrong line.  Worked by hand, a rule at a time, in every colour space's bounds; and the values
the format derives from a stroke's (widths, symmetry, Kasao's part centroids following their stroke, sRGB's
curve, a header's copy), each against numbers worked out here."""

import numpy as np
import pytest

from strokefmt.format.colorspace import lab_to_linear, linear_to_lab, linear_to_srgb, srgb_to_linear
from strokefmt.format.errors import StrokeError
from strokefmt.format.parts import follow, has_parts, shift_parts
from strokefmt.format.schema import Brush, Header, default_columns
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


def test_kasaos_part_centroids_follow_their_stroke_as_it_turns_and_grows():
    header, s = records(2, extra=("xa", "ya", "xb", "yb", "xc", "yc"))
    s["x"], s["y"], s["direction"], s["size"] = [10, 50], [10, 50], [90, 30], [4, 5]
    s["xa"], s["ya"], s["xb"], s["yb"], s["xc"], s["yc"] = [11, 50], [10, 52], [10, 50], [12, 50], [9, 50], [10, 50]
    # stroke 0 turned from 0 to 90 degrees counter-clockwise as displayed (y down) and grown from 2 to 4: its
    # parts one unit right of and two below its centre go two up and four right; stroke 1 had no size before
    # (its scale stays 1) and has not turned
    follow(s, [0.0, 30.0], [2.0, 0.0])
    assert (s["xa"][0], s["ya"][0]) == pytest.approx((10, 8), abs=1e-5)
    assert (s["xb"][0], s["yb"][0]) == pytest.approx((14, 10), abs=1e-5)
    assert (s["xc"][0], s["yc"][0]) == pytest.approx((10, 12), abs=1e-5)
    assert (s["xa"][1], s["ya"][1], s["xb"][1], s["yb"][1]) == pytest.approx((50, 52, 50, 50))
    # half a turn, from a size under 1 to 1.5 (a scale of 3): a part one unit right goes three left
    header2, t = records(1, extra=("xa", "ya", "xb", "yb", "xc", "yc"))
    t["x"], t["y"], t["direction"], t["size"] = 20, 20, 180, 1.5
    t["xa"], t["ya"], t["xb"], t["yb"], t["xc"], t["yc"] = 21, 20, 20, 21, 20, 20
    follow(t, [0.0], [0.5])
    assert (t["xa"][0], t["ya"][0], t["xb"][0], t["yb"][0]) == pytest.approx((17, 20, 20, 17), abs=1e-5)
    shift_parts(s, 3.0, -1.0)
    assert (s["xa"][0], s["ya"][0], s["xc"][1], s["yc"][1]) == pytest.approx((13, 7, 53, 49), abs=1e-5)
    assert has_parts(s.dtype.names) and not has_parts(("x", "y", "xa", "ya", "xb", "yb", "xc"))


def test_without_part_columns_nothing_follows():
    header, s = records(2)
    before = s.copy()
    follow(s, [0.0, 0.0], [1.0, 1.0])
    shift_parts(s, 5.0, 5.0)
    assert s.tobytes() == before.tobytes()


@pytest.mark.parametrize("brush, period", [(Brush("circle"), 0), (Brush("cone"), 0), (Brush("rect"), 180),
                                           (Brush("legacy"), 180), (Brush("polygon"), 60),
                                           (Brush("polygon", {"sides": 5}), 72), (Brush("polygon", {"sides": 2}), 360),
                                           (Brush("points"), 360), (Brush("texture:mark"), 360)])
def test_a_brushs_rotational_period(brush, period):
    assert brush.symmetry() == period


def test_srgbs_curve_and_lab_by_hand():
    # the curve's two pieces: 12.92 v under 0.0031308, 1.055 v^(1/2.4) - 0.055 above; clipped to [0, 1]
    assert linear_to_srgb([-0.5, 0.001, 0.5, 1.0, 1.5], np.float64) == pytest.approx(
        [0.0, 0.01292, 1.055 * 0.5 ** (1 / 2.4) - 0.055, 1.0, 1.0], abs=1e-12)
    assert srgb_to_linear([0.04045 / 2, 0.5], np.float64) == pytest.approx([0.04045 / 2 / 12.92, 0.214041140], abs=1e-9)
    # white is L* 100 and black 0; linear 0.18 grey is L* 49.496 (116 0.18^(1/3) - 16), a* = b* = 0
    lab = linear_to_lab(np.array([[1.0, 1.0, 1.0], [0.0, 0.0, 0.0], [0.18, 0.18, 0.18]]))
    assert lab == pytest.approx(np.array([[100, 0, 0], [0, 0, 0], [116 * 0.18 ** (1 / 3) - 16, 0, 0]]), abs=1e-4)
    assert lab_to_linear(lab) == pytest.approx(np.array([[1, 1, 1], [0, 0, 0], [0.18, 0.18, 0.18]]), abs=1e-6)
    dark = np.array([[0.001, 0.001, 0.001]])  # under the cube root's knee (t < (6/29)^3): the linear piece
    assert linear_to_lab(dark)[0, 0] == pytest.approx(903.2963 * 0.001, rel=1e-4)
    assert lab_to_linear(linear_to_lab(dark)) == pytest.approx(dark, abs=1e-9)


def test_a_header_copy_is_whole_and_its_own():
    h = Header(columns=default_columns(("thinness",)), width=30, height=20, units="mm", colorspace="lab",
               background=(50, 0, 0, 1), meta={"medium": {"name": "ink"}}, history=["img2strokes"],
               extra={"x-ours": [1]})
    h.brushes[0] = Brush("polygon", {"sides": 5})
    h.minor = 1
    c = h.copy()
    assert (c.columns, c.width, c.height, c.units, c.colorspace, c.background, c.meta, c.history, c.extra,
            c.minor) == (h.columns, 30, 20, "mm", "lab", (50, 0, 0, 1), h.meta, ["img2strokes"], {"x-ours": [1]}, 1)
    assert [(b.name, b.params) for b in c.brushes] == [(b.name, b.params) for b in h.brushes]
    c.meta["medium"]["name"], c.extra["x-ours"][0], c.brushes[0].params["sides"] = "oil", 2, 7
    c.history.append("strokes-noise")
    assert (h.meta["medium"]["name"], h.extra["x-ours"][0], h.brushes[0].params["sides"], h.history) == (
        "ink", 1, 5, ["img2strokes"])


def test_an_empty_painting_is_opaque_zeros():
    from strokefmt.format.painting import Painting
    p = Painting.empty(40, 30, units="mm", extra_columns=("thinness",), n=3, colorspace="lab")
    assert (p.header.width, p.header.height, p.header.units, p.header.colorspace) == (40, 30, "mm", "lab")
    assert "thinness" in p.header.names and len(p.strokes) == 3
    assert p.strokes["a"].tolist() == [1, 1, 1] and p.strokes["x"].tolist() == [0, 0, 0]
    assert len(Painting.empty(10, 10).strokes) == 0


def test_no_input_from_a_terminal(monkeypatch):
    import sys

    from strokefmt.format.files import open_reader
    monkeypatch.setattr(sys.stdin, "isatty", lambda: True, raising=False)
    for path in (None, "-"):
        with pytest.raises(StrokeError) as caught:
            open_reader(path)
        assert (caught.value.code, caught.value.message) == ("usage", "no input: give a FILE or pipe a stroke stream in")
