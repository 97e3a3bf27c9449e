"""The plumbing's refusals (strokefmt/ops), each by its exact code and message, and the values its operations
give worked by hand where make mutate found them checked only by "it runs": frame times under each easing,
lerp's ends, a transform's limits."""

import math

import numpy as np
import pytest
from conftest import make_painting, refusal

from strokefmt.ops.grid import grid
from strokefmt.ops.lerp import frame_times, lerp
from strokefmt.ops.match import match
from strokefmt.ops.noise import NoiseAmounts, Noiser
from strokefmt.ops.order import sort_key
from strokefmt.ops.select import Mapper
from strokefmt.ops.xform import Transform


def refused(call, *args, **kwargs):
    return refusal(call, *args, **kwargs)[:2]


@pytest.mark.parametrize("fields, message", [
    (dict(rotate=math.inf), "transform values must be finite"),
    (dict(crop=(0, 0, math.nan, 4)), "transform values must be finite"),
    (dict(stroke_scale=-0.5), "stroke scale must be >= 0, not -0.5"),
    (dict(scale=(1.0, 0.0)), "scale factors must be > 0, not (1.0, 0.0)"),
    (dict(flip="x"), "flip 'x': use h, v or hv"),
    (dict(crop=(0, 0, 5, 0)), "crop width and height must be > 0, not (5, 0)"),
    (dict(resize=(-1, 5)), "resize width and height must be > 0, not (-1, 5)"),
])
def test_a_transform_out_of_its_limits(fields, message):
    assert refused(Transform(**fields).validate) == ("usage", message)


def test_a_transform_at_its_limits_is_valid():
    for fields in (dict(stroke_scale=0.0), dict(flip="vh"), dict(flip=""), dict(crop=(-5, -5, 1, 1)),
                   dict(scale=(1e-6, 1e-6))):
        Transform(**fields).validate()


@pytest.mark.parametrize("ease, middle", [("linear", 0.5), ("smooth", 0.5), ("in", 0.125), ("out", 0.875),
                                          ("in-out", 0.5)])
def test_frame_times_by_hand(ease, middle):
    times = frame_times(3, 2.0, 4.0, ease)
    assert times == pytest.approx([2.0, 2.0 + 2.0 * middle, 4.0])
    assert frame_times(5, 0.0, 1.0, "in")[1] == pytest.approx(0.25 ** 3)
    assert frame_times(1, 0.25, 4.0, ease).tolist() == [0.25]


def test_frame_times_refusals():
    assert refused(frame_times, 0) == ("usage", "the number of frames must be at least 1, not 0")
    assert refused(frame_times, 3, ease="bounce") == ("usage", "easing 'bounce': use one of linear, smooth, in, out, "
                                                               "in-out")


def test_lerp_refusals_and_its_ends():
    a, b = make_painting(5, seed=1), make_painting(5, seed=2)
    assert refused(lerp, a, b, math.nan) == ("usage", "t must be finite, not nan")
    assert refused(lerp, a, make_painting(4), 0.5) == (
        "mismatch", "the paintings have 5 and 4 strokes; interpolation needs the same number (matching of "
                    "different counts is not implemented yet)")
    assert refused(lerp, a, make_painting(5, width=100), 0.5) == (
        "mismatch", "canvases differ (640x400 px and 100x400 px); bring them together with strokes-xform")
    for t, ends in ((0, a), (1, b)):
        got = lerp(a, b, t)
        assert got.strokes.tobytes() == ends.strokes.tobytes() and got.header.names == a.header.names
    half = lerp(a, b, 0.5)
    assert half.strokes["x"] == pytest.approx((a.strokes["x"].astype(float) + b.strokes["x"]) / 2, rel=1e-6)


def test_lerp_takes_a_column_one_painting_lacks_from_the_other():
    a, b = make_painting(4, seed=1, extra=("thinness",)), make_painting(4, seed=2)
    halfway = lerp(a, b, 0.5)
    assert halfway.strokes["thinness"].tobytes() == a.strokes["thinness"].tobytes()
    assert lerp(b, a, 0.5).strokes["thinness"].tobytes() == a.strokes["thinness"].tobytes()


def test_matching_refusals():
    a, b = make_painting(5, seed=1), make_painting(5, seed=2)
    assert refused(match, a, b, "id") == ("usage", "matching by id needs an 'id' column in both paintings")
    assert refused(match, a, b, "nearest") == ("usage", "matching 'nearest': use auto, id, exact, bucket or order")
    ia, ib = make_painting(3, extra=("id",)), make_painting(3, seed=4, extra=("id",))
    ia.strokes["id"], ib.strokes["id"] = [1, 2, 2], [1, 2, 3]
    assert refused(match, ia, ib, "id") == ("value", "painting A repeats stroke ids: ids must be unique to match by id")


def test_noise_grid_and_sort_refusals():
    p = make_painting(3)
    assert refused(Noiser, p.header, NoiseAmounts(), distribution="cauchy") == (
        "usage", "distribution 'cauchy': use gaussian or uniform")
    assert refused(Noiser, p.header, NoiseAmounts(size=-0.1)) == (
        "usage", "--size amount must be a finite number >= 0, not -0.1")
    assert refused(Noiser, p.header, NoiseAmounts(position=math.inf)) == (
        "usage", "--position amount must be a finite number >= 0, not inf")
    assert refused(grid, 100, 100, 0) == ("usage", "spacing must be > 0, not 0")
    assert refused(grid, 100, 100, 10, jitter=11) == ("usage", "jitter must be between 0 and 10, not 11")
    assert refused(grid, 1e6, 1e6, 1) == ("usage", "1000000 x 1000000 strokes is too many; use a larger spacing")
    assert refused(sort_key, p, "chroma") == ("usage", "cannot sort by 'chroma': use a column (x, y, r, g, b, a, size, "
                                                       "direction, shape) or one of position, color, colour, luminance, hue")


def test_a_mapping_refusals():
    p = make_painting(3)
    assert refused(Mapper, p.header, []) == ("usage", "give at least one assignment, e.g. 'size = size * 2'")
    mapper = Mapper(p.header, ["shape = 70000"])
    assert refused(mapper, p.strokes.copy()) == ("value", "stroke 0: shape = 70000.0 does not fit the column's type u16")


def test_a_grid_by_hand():
    g = grid(30, 20, 10, size=4)
    assert (g.header.width, g.header.height, len(g.strokes)) == (30, 20, 6)
    assert g.strokes["x"].tolist() == [5, 15, 25, 5, 15, 25] and g.strokes["y"].tolist() == [5, 5, 5, 15, 15, 15]
    assert np.all(g.strokes["size"] == 4)


@pytest.mark.parametrize("text, message", [
    ("3 = size", "in '3 = size' at column 1: an assignment starts with a column name ('size = size * 2')"),
    ("size + 1", "in 'size + 1' at column 1: an assignment starts with a column name ('size = size * 2')"),
    ("size == 2", "in 'size == 2' at column 1: an assignment starts with a column name ('size = size * 2')"),
    ("x = y = 1", "in 'x = y = 1' at column 1: an assignment starts with a column name ('size = size * 2')"),
    ("", "in '' at column 1: an assignment starts with a column name ('size = size * 2')"),
    ("size = ", "in 'size = ' at column 8: expected a value, found 'the end'"),
    ("size = (1", "in 'size = (1' at column 10: expected ')', found 'the end'"),
])
def test_an_assignment_that_is_none(text, message):
    assert refused(Mapper, make_painting(3).header, [text]) == ("expression", message)


def test_tracks_by_id_by_place_and_by_matching():
    from strokefmt.ops.match import tracks
    a, b = make_painting(3, seed=1, extra=("id",)), make_painting(2, seed=2, extra=("id",))
    a.strokes["id"], b.strokes["id"] = [5, 7, 9], [9, 6]
    assert tracks([a, b]).tolist() == [[0, -1], [-1, 1], [1, -1], [2, 0]]  # ids 5, 6, 7, 9
    c, d = make_painting(3, seed=3), make_painting(3, seed=4)
    assert tracks([c, d]).tolist() == [[0, 0], [1, 1], [2, 2]]  # as many strokes: by place
    moved = make_painting(3, seed=3)
    moved.strokes = moved.strokes[[2, 0]]  # two of the three, reordered: matched by their values
    rows = tracks([c, moved])
    assert rows.tolist() == [[0, 1], [1, -1], [2, 0]]


@pytest.mark.parametrize("a, b, common", [("f32", "f32", "f32"), ("u8", "i8", "i16"), ("u16", "f32", "f32"),
                                          ("u8", "u32", "u32"), ("i32", "f32", "f64"), ("i64", "u64", "f64")])
def test_the_type_two_columns_share(a, b, common):
    from strokefmt.ops.combine import common_type
    assert common_type(a, b) == common == common_type(b, a)


def test_headers_merged_and_refused():
    from strokefmt.format.schema import Brush
    from strokefmt.ops.combine import merge_headers
    a, b = make_painting(2, extra=("thinness",)).header, make_painting(2, extra=("class",)).header
    a.history, b.history = ["img2strokes"], ["strokes-grid"]
    b.brushes.append(Brush("texture:mark", {"path": "mark.png"}))
    merged = merge_headers([a, b])
    assert [n for n, _ in merged.columns][-2:] == ["thinness", "class"] and merged.history == ["img2strokes",
                                                                                               "strokes-grid"]
    assert merged.brush_names[-1] == "texture:mark"
    assert refused(merge_headers, [a, b], canvas="stretch") == ("usage", "canvas mode 'stretch': use one of scale, "
                                                                         "keep, union")
    lab = make_painting(2, colorspace="lab").header
    assert refused(merge_headers, [a, lab]) == ("mismatch", "colour spaces differ (srgb and lab); convert them to one "
                                                            "with strokes-cat --colorspace SPACE")
    other = make_painting(2).header
    other.brushes.append(Brush("texture:mark", {"path": "other.png"}))
    assert refused(merge_headers, [b, other]) == ("mismatch", "brush 'texture:mark' has different parameters in two "
                                                              "paintings")
    converted = merge_headers([a, lab], colorspace="lab")
    assert converted.colorspace == "lab" and converted.background == pytest.approx((100.0, 0.0, 0.0, 1.0), abs=1e-4)


def test_a_path_resampled_along_its_length_by_hand():
    from strokefmt.ops.lerp_paths import resample
    p = make_painting(3, extra=("vertex", "layer"))
    run = p.strokes
    run["x"], run["y"], run["direction"], run["vertex"], run["layer"] = [0, 3, 3], [0, 0, 4], [350, 10, 30], [0, 1, 2], \
        [10, 20, 30]
    out = resample(run, 8)  # 3 + 4 units long: a point a unit apart
    assert out["x"].tolist() == [0, 1, 2, 3, 3, 3, 3, 3] and out["y"].tolist() == [0, 0, 0, 0, 1, 2, 3, 4]
    assert out["layer"].tolist() == [10, 20, 20, 20, 30, 30, 30, 30]  # not a float: the nearest point's
    assert out["direction"][[0, 3, 7]].tolist() == [350, 370, 390]  # turned the short way, unwrapped
    assert out["vertex"].tolist() == list(range(8))
    still = run.copy()
    still["x"], still["y"] = 5, 5
    assert resample(still, 4)["x"].tolist() == [5] * 4 and resample(still, 4)["layer"].tolist() == [10] * 4
    assert resample(run[:1], 3)["x"].tolist() == [0, 0, 0] and resample(run[:1], 3)["vertex"].tolist() == [0, 1, 2]
