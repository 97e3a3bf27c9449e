"""strokes-flow: Van Gogh's flow (Kasao and Miyata 4.4.1), directions carried from the most conspicuous strokes."""

import pytest
from click.testing import CliRunner

from strokefmt import decode, encode
from strokefmt.format.painting import Painting
from strokefmt_tools.flow import main


def three_strokes():
    p = Painting.empty(100, 100, n=3, extra_columns=("thinness", "class"))
    s = p.strokes
    s["x"], s["y"] = [10, 20, 90], [10, 10, 90]
    s["direction"], s["thinness"], s["size"], s["class"] = [0, 60, 30], [0.2, 0.95, 0.1], 10, 2
    return p


def test_one_iteration_turns_towards_the_conspicuous_neighbour():
    p = three_strokes()
    result = CliRunner().invoke(main, ["--iterations", "1", "--neighbours", "1"], input=encode(p.header, p.strokes))
    assert result.exit_code == 0, result.stderr
    header, s = decode(result.stdout_bytes)
    # half way towards the thin stroke, times (1 - F) of its own shape: 0.5 * 0.8 * 60
    assert s["direction"][0] == pytest.approx(24) and s["direction"][1] == 60
    assert header.history[-1].startswith("strokes-flow")


def test_where_limits_the_strokes_and_missing_thinness_is_an_error():
    p = three_strokes()
    p.strokes["class"][0] = 1
    result = CliRunner().invoke(main, ["--neighbours", "1"], input=encode(p.header, p.strokes))
    assert decode(result.stdout_bytes)[1]["direction"][0] == 0  # class 1: not taking part
    plain = Painting.empty(10, 10, n=2, extra_columns=("class",))
    result = CliRunner().invoke(main, [], input=encode(plain.header, plain.strokes))
    assert result.exit_code == 2 and "thinness" in result.stderr
    no_class = Painting.empty(10, 10, n=2, extra_columns=("thinness",))
    result = CliRunner().invoke(main, [], input=encode(no_class.header, no_class.strokes))
    assert result.exit_code == 1 and "class" in result.stderr  # the default --where names a column it lacks


def curvature_lengths(painting):
    """|A x length| of each stroke drawn with the curved brush (Kasao Equations 7-8): above 5, a needle."""
    import numpy as np

    from strokefmt.render.colour import stroke_colours
    from strokefmt.render.geometry import brush_kinds, to_pixels
    from strokefmt.render.partition import curvature
    ps = to_pixels(painting.strokes, 1, 1, stroke_colours(painting.header, painting.strokes),
                   brush_kinds(painting.header, "curved"))
    return np.abs(ps.bend * curvature(ps) * ps.length)


def test_the_flow_turns_each_strokes_parts_with_it_so_no_needle_appears():
    # the styles issue: turning directions but not the part centroids folded the parabola into needles
    # (measured on the astronaut: 397 of 2268 strokes above 5 after the flow, 1 without it; now 1)
    import numpy as np
    from skimage import data, transform

    from strokefmt.methods.kasao.painter import AlgorithmicOptions, paint
    from strokefmt.methods.kasao.style_operators import flow
    photo = transform.resize(data.astronaut() / 255, (160, 160), anti_aliasing=True)
    p = paint(photo, AlgorithmicOptions(ta=150, units="all"))
    homogeneous = p.strokes["class"] == 2
    flowed = flow(p, homogeneous, iterations=100, neighbours=4)
    assert (flowed.strokes["direction"] != p.strokes["direction"]).mean() > 0.2  # the flow did turn strokes
    before, after = curvature_lengths(p), curvature_lengths(flowed)
    assert (after > 5).sum() <= (before > 5).sum()
    assert np.abs(after - before).max() < 1e-4  # the bend in each stroke's own frame is kept (float32 parts)
