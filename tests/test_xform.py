"""strokes-xform."""

import numpy as np
import pytest
from click.testing import CliRunner
from conftest import make_painting

from strokefmt import decode, encode
from strokefmt.ops.xform import Transform, transform
from strokefmt_tools.xform import main


def xf(painting, *args):
    result = CliRunner().invoke(main, list(args), input=encode(painting.header, painting.strokes))
    assert result.exit_code == 0, result.stderr
    return decode(result.stdout_bytes)


def test_stroke_scale_and_direction():
    p = make_painting(50)
    h, r = xf(p, "--stroke-scale", "0.5", "--direction", "30")
    assert np.allclose(r["size"], p.strokes["size"] * 0.5)
    assert np.allclose(r["direction"], p.strokes["direction"] + 30, atol=1e-4)
    assert r["x"].tobytes() == p.strokes["x"].tobytes()


def test_rotate_quarter_turn_counter_clockwise():
    p = make_painting(1, width=200, height=100)
    p.strokes["x"], p.strokes["y"], p.strokes["direction"] = 150, 50, 0  # right of centre, pointing right
    r = transform(p, Transform(rotate=90)).strokes
    # a quarter turn counter-clockwise as displayed moves it above the centre (smaller y), pointing up
    assert np.allclose([r["x"][0], r["y"][0], r["direction"][0]], [100, 0, 90], atol=1e-4)


def test_flip_mirrors_positions_and_directions():
    p = make_painting(20, width=200, height=100, extra=("xa", "ya"))
    r = transform(p, Transform(flip="h")).strokes
    assert np.allclose(r["x"], 200 - p.strokes["x"].astype(float), atol=1e-4)
    assert np.allclose(r["xa"], 200 - p.strokes["xa"].astype(float), atol=1e-4)
    assert np.allclose(r["direction"], 180 - p.strokes["direction"].astype(float), atol=1e-3)
    r = transform(p, Transform(flip="hv")).strokes
    twice = transform(transform(p, Transform(flip="hv")), Transform(flip="hv")).strokes
    assert np.allclose(twice["x"], p.strokes["x"], atol=1e-4)
    assert np.allclose(twice["direction"] % 360, p.strokes["direction"] % 360, atol=1e-3)


def test_scale_and_resize_change_the_canvas():
    p = make_painting(20, width=640, height=400)
    h, r = xf(p, "--scale", "2")
    assert (h.width, h.height) == (1280, 800)
    assert np.allclose(r["x"], p.strokes["x"] * 2) and np.allclose(r["size"], p.strokes["size"] * 2)
    h, r = xf(p, "--resize", "320x200")
    assert (h.width, h.height) == (320, 200)
    assert np.allclose(r["size"], p.strokes["size"] / 2)


def test_crop_keeps_strokes_that_touch_it():
    p = make_painting(2000, width=640, height=400)
    h, r = xf(p, "--crop", "100,50,200,100")
    assert (h.width, h.height) == (200, 100)
    half = r["size"] / 2
    assert ((r["x"] + half >= 0) & (r["x"] - half <= 200) & (r["y"] + half >= 0) & (r["y"] - half <= 100)).all()
    inside = ((p.strokes["x"] > 100) & (p.strokes["x"] < 300) & (p.strokes["y"] > 50) & (p.strokes["y"] < 150))
    assert len(r) >= inside.sum()


def test_translate():
    p = make_painting(5)
    h, r = xf(p, "--translate", "10,-5")
    assert np.allclose(r["x"], p.strokes["x"] + 10) and np.allclose(r["y"], p.strokes["y"] - 5)


@pytest.mark.parametrize("args, message", [
    (["--scale", "0"], "scale factors must be > 0"),
    (["--crop", "1,2,3"], "expected 4 numbers"),
    (["--resize", "10"], "expected 2 numbers"),
])
def test_bad_values(args, message):
    p = make_painting(3)
    result = CliRunner().invoke(main, args, input=encode(p.header, p.strokes))
    assert result.exit_code == 2
    assert message in result.stderr


def test_turning_or_scaling_strokes_turns_and_scales_their_curvature_parts():
    import numpy as np

    from strokefmt.format.painting import Painting
    from strokefmt.ops.noise import NoiseAmounts, Noiser
    from strokefmt.ops.xform import Transform, transform
    p = Painting.empty(100, 100, n=1, extra_columns=("xa", "ya", "xb", "yb", "xc", "yc"))
    s = p.strokes
    s["x"], s["y"], s["size"], s["direction"] = 50, 50, 20, 0
    s["xa"], s["ya"], s["xb"], s["yb"], s["xc"], s["yc"] = 42, 48, 50, 50, 58, 48  # bent upwards
    turned = transform(p, Transform(direction=90, stroke_scale=2)).strokes
    # a quarter turn counter-clockwise as displayed, twice the size: A goes below and C above the centre
    assert (turned["xa"][0], turned["ya"][0], turned["xc"][0], turned["yc"][0]) == pytest.approx((46, 66, 46, 34))
    moved = Noiser(p.header, NoiseAmounts(position=5), seed=1)(p.strokes)
    offset = moved["x"][0] - s["x"][0], moved["y"][0] - s["y"][0]
    assert offset != (0, 0)
    assert (moved["xb"][0] - s["xb"][0], moved["yb"][0] - s["yb"][0]) == pytest.approx(offset)
    assert np.isfinite(moved["xa"]).all()
