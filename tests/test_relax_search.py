"""strokes-relax's compiled search (strokefmt/kernels/csrc/relax_*.c): the shapes as strokes-render draws
them, the closed-form scores against brute force, relaxation that keeps the image it claims, and results that
do not depend on the thread count."""

import numpy as np
import pytest

from strokefmt.format.values import stroke_width
from strokefmt.kernels import _native
from strokefmt.methods.haeberli.relax import RelaxOptions, Search, approximate
from strokefmt.methods.haeberli.relax_shapes import ROW, SHAPES, kinds, painting_of
from strokefmt.render.compose import render

H, W = 80, 120
#: One of each shape, partly outside the canvas where it can be (the Bezier's control point is above it).
EXAMPLES = {
    "triangle": [10, 10, 100, 30, 40, 70, 0, 0],
    "rectangle": [20.3, 15.2, 90.7, 50.1, 0, 0, 0, 0],
    "rotated-rectangle": [60, 40, 40, 12, 30, 0, 0, 0],
    "ellipse": [60, 40, 40, 15, 0, 0, 0, 0],
    "rotated-ellipse": [100, 40, 40, 15, 30, 0, 0, 0],
    "circle": [60, 40, 25, 0, 0, 0, 0, 0],
    "line": [10, 10, 130, 60, 6, 0, 0, 0],
    "bezier": [10, 70, 60, -20, 110, 70, 5, 0],
    "polygon": [10, 10, 110, 20, 30, 40, 90, 75],
}


def photo(h=48, w=64, seed=0):
    """A smooth image with a few edges: gradients, a disc and a bar."""
    yy, xx = np.mgrid[0:h, 0:w] / max(h, w)
    img = np.dstack([xx, 0.3 + 0.4 * yy, 0.5 + 0.5 * np.sin(6 * xx)])
    img[(xx - 0.5) ** 2 + (yy - 0.35) ** 2 < 0.03] = (0.9, 0.2, 0.1)
    img[:, int(0.8 * w):int(0.85 * w)] = (0.05, 0.05, 0.1)
    return np.clip(img + np.random.default_rng(seed).normal(0, 0.01, img.shape), 0, 1).astype(np.float32)


def hard(name, params):
    search = Search(np.zeros((H, W, 3)), np.zeros(3))
    search.paint(np.array([[SHAPES.index(name), *params, 1.0, 1, 1, 1]], float))
    return search.current[..., 0].copy()


@pytest.mark.parametrize("name", SHAPES)
def test_each_shape_is_drawn_by_strokes_render_as_it_was_searched(name):
    """The working raster (pixel centres in) and strokes-render's anti-aliased stroke of the same shape agree:
    the same area to 1 % and a mean difference under 0.012 (measured 0.004-0.011: the rim pixels)."""
    row = np.array([[SHAPES.index(name), *EXAMPLES[name], 1.0, 1, 1, 1]], float)
    working = hard(name, EXAMPLES[name])
    drawn = render(painting_of(row, W, H, 1.0, np.zeros(3)), W, H, blend="srgb")[..., 0]
    assert working.sum() > 300
    assert drawn.sum() == pytest.approx(working.sum(), rel=0.012)
    assert np.abs(drawn - working).mean() < 0.012


def test_the_spans_are_the_pixel_centres_inside():
    """An axis-aligned rectangle covers exactly the pixels whose centres it holds; an ellipse the pixels whose
    centres satisfy its equation."""
    rect = hard("rectangle", [20.3, 15.2, 90.7, 50.1, 0, 0, 0, 0])
    ys, xs = np.mgrid[0:H, 0:W] + 0.5
    assert (rect == ((xs >= 20.3) & (xs <= 90.7) & (ys >= 15.2) & (ys <= 50.1))).all()
    ellipse = hard("rotated-ellipse", [60, 40, 40, 15, 30, 0, 0, 0])
    t = np.radians(30)
    u = (xs - 60) * np.cos(t) - (ys - 40) * np.sin(t)
    v = (xs - 60) * np.sin(t) + (ys - 40) * np.cos(t)
    inside = (u / 40) ** 2 + (v / 15) ** 2 <= 1
    assert (ellipse != inside).sum() <= 2  # a centre on the rim, either way by rounding


def test_a_thin_shape_is_never_thinner_than_a_stroke_can_be():
    """The elongated brushes are at most 1 / stroke_width(1, 0.999) times as long as wide (spec 1.3); the
    search keeps every shape it grows drawable (before this, needles 4x wider when rendered)."""
    least = stroke_width(1.0, 1.0)
    o = RelaxOptions(count=40, shapes=("rotated-ellipse", "rotated-rectangle"), iterations=300, seed=5)
    search = Search(photo(), photo().reshape(-1, 3).mean(0))
    from strokefmt.methods.haeberli.relax import grow, relax
    rows = grow(search, o, None, lambda *a, **k: None)
    relax(search, rows, o, 300, None, lambda *a, **k: None)
    radii = rows[:, 3:5]
    assert (radii.min(axis=1) >= least * radii.max(axis=1) * (1 - 1e-9)).all()


def test_the_closed_form_score_is_the_error_change():
    """relax_grow returns the change of squared error of the shape it draws, from prefix sums: it equals the
    change measured pixel by pixel (float32 images: to 1e-4 of the error)."""
    target = photo()
    search = Search(target, target.reshape(-1, 3).mean(0))
    for i in range(12):
        before = float(((search.current.astype(np.float64) - target) ** 2).sum())
        row = np.zeros(ROW)
        delta = _native.relax_grow(search.target, search.current, search.prefix, search.h, search.w, search.scale,
                                   kinds(["all"]), len(SHAPES), 0.5, 30, 2, 20, 7, i, 2, row)
        after = float(((search.current.astype(np.float64) - target) ** 2).sum())
        assert delta == pytest.approx(after - before, abs=1e-4 * before)
        assert delta < 0


def test_the_colour_is_the_best_one():
    """Any other colour for the shape found does worse than the closed-form one (it is the least-squares colour
    over the pixels it covers, clipped to [0, 1])."""
    target = photo()
    search = Search(target, target.reshape(-1, 3).mean(0))
    start = search.current.copy()
    row = search.grow(kinds(["ellipse"]), 0.5, 50, 2, 30, 3, 0)

    def error(colour):
        trial = row.copy()
        trial[10:13] = colour
        search.current[:] = start
        _native.relax_paint(search.target, search.current, search.prefix, search.h, search.w, search.scale,
                            search.background, trial[None], 1)
        return float(((search.current - target) ** 2).sum())
    best = error(row[10:13])
    rng = np.random.default_rng(1)
    for _ in range(20):
        assert error(np.clip(row[10:13] + rng.normal(0, 0.03, 3), 0, 1)) >= best - 1e-6


def test_relaxation_keeps_the_image_it_claims_and_never_raises_the_error():
    """After relaxation the current image is the rows painted anew over the background (to float32
    rounding), its error fell, and no chunk of rounds raised it."""
    target = photo(64, 96)
    history = []
    o = RelaxOptions(count=30, shapes=("all",), iterations=3000, candidates=40, climbs=2, age=30, seed=2)
    from strokefmt.methods.haeberli.relax import grow, relax
    search = Search(target, target.reshape(-1, 3).mean(0))
    rows = grow(search, o, None, lambda *a, **k: None)
    grown = search.rmse()
    relax(search, rows, o, 3000, None, lambda *a, **k: None, history)
    again = Search(target, search.background)
    again.paint(rows)
    assert np.abs(again.current - search.current).max() < 1e-5
    assert search.rmse() < 0.97 * grown
    assert all(b <= a + 1e-9 for a, b in zip([grown, *history], history))


def test_alpha_auto_searches_each_shapes_alpha():
    p = approximate(photo(), RelaxOptions(count=20, alpha=None, iterations=500, seed=1))
    a = p.strokes["a"]
    assert len(set(np.round(a, 4))) > 5 and a.min() >= 0.05 and a.max() <= 1


@pytest.mark.parametrize("threads", ["1", "2"])
def test_the_painting_does_not_depend_on_the_thread_count(threads, monkeypatch):
    """Each climb and each proposal has its own random stream, so one thread or two give the same bytes."""
    o = RelaxOptions(count=15, shapes=("triangle", "circle"), iterations=400, candidates=30, seed=9)
    monkeypatch.setenv("STROKEFMT_THREADS", "1")
    one = approximate(photo(), o)
    monkeypatch.setenv("STROKEFMT_THREADS", threads)
    other = approximate(photo(), o)
    assert one.strokes.tobytes() == other.strokes.tobytes()


def test_a_short_budget_still_gives_every_shape():
    """--seconds shapes the effort, never the count: 60 shapes in a twentieth of a second."""
    p = approximate(photo(), RelaxOptions(count=60, seconds=0.05, seed=0))
    assert len(p) == 60


def test_the_painting_is_in_the_targets_pixels_past_the_working_size():
    """A 300 x 200 target searched at 64 px: the canvas is the target's, and the render at full size is as
    close to the target as the working image is to the working target (at alpha 0.5: opaque shapes' edges,
    placed at 64 px, miss the checkers' sharp edges at full size by more, 0.063 against 0.040)."""
    yy, xx = np.mgrid[0:200, 0:300]
    big = np.dstack([xx / 300, yy / 200, 0.5 + 0.5 * ((xx // 60 + yy // 50) % 2)]).astype(np.float32)
    p = approximate(big, RelaxOptions(count=40, alpha=0.5, iterations=1000, work_size=64, seed=4))
    assert (p.header.width, p.header.height) == (300, 200) and p.header.meta["blend"] == "srgb"
    drawn = render(p, 300, 200, blend="srgb")[..., :3]
    rmse = float(np.sqrt(((drawn - big) ** 2).mean()))
    assert rmse == pytest.approx(p.header.meta["rmse"], abs=0.02)
    assert rmse < 0.5 * float(np.sqrt(((big - big.reshape(-1, 3).mean(0)) ** 2).mean()))


def test_wrong_buffers_are_refused():
    search = Search(photo(), np.zeros(3))
    with pytest.raises(ValueError, match="rows"):
        _native.relax_rounds(search.target, search.current, search.prefix, search.h, search.w, search.scale,
                             search.background, np.zeros(ROW * 2), 3, 10, 4, 0.5, 0, 1, 0, 1)
    with pytest.raises(ValueError, match="unknown shape kind"):
        _native.relax_paint(search.target, search.current, search.prefix, search.h, search.w, search.scale,
                            search.background, np.full((1, ROW), 99.0), 1)
    with pytest.raises(ValueError, match="climbs must be 1 to 4096, not 0"):
        _native.relax_grow(search.target, search.current, search.prefix, search.h, search.w, search.scale,
                           kinds(["circle"]), 1, 0.5, 10, 0, 10, 0, 0, 1, np.zeros(ROW))
    with pytest.raises(ValueError, match="prefix"):
        _native.relax_grow(search.target, search.current, np.zeros(10), search.h, search.w, search.scale,
                           kinds(["circle"]), 1, 0.5, 10, 1, 10, 0, 0, 1, np.zeros(ROW))


def test_progress_reports_rise_to_the_end_with_the_current_rmse():
    """on_step (the tool's bar) gets fractions that never fall and end at 1, and the working RMSE, which ends as
    the painting's meta rmse."""
    seen = []
    p = approximate(photo(), RelaxOptions(count=10, iterations=600, candidates=20, seed=3,
                                          on_step=lambda fraction, rmse: seen.append((fraction, rmse))))
    fractions = [f for f, _ in seen]
    assert len(seen) == 10 + 3 + 1  # a shape each, a chunk of 256 rounds each (600 -> 3), the end
    assert fractions == sorted(fractions) and fractions[-1] == 1.0 and fractions[0] == pytest.approx(30 / 900)
    assert seen[-1][1] == pytest.approx(p.header.meta["rmse"], abs=1e-6) and seen[-1][1] < seen[0][1]


def test_a_painting_of_the_shapes_reads_back_as_the_same_shapes():
    """rows_of inverts painting_of: every shape's stroke read back paints the same working image (float32
    rounding of the stroke columns aside), at a canvas twice the working size."""
    from strokefmt.methods.haeberli.relax_shapes import rows_of
    target = photo()
    search = Search(target, target.reshape(-1, 3).mean(0))
    rows = np.array([search.grow(kinds(["all"]), None, 30, 2, 20, 11, i) for i in range(40)])
    assert len(set(rows[:, 0])) >= 6
    h, w = target.shape[:2]
    painting = painting_of(rows, 2 * w, 2 * h, 2.0, search.background)
    back = rows_of(painting, 2.0)
    assert back is not None and len(back) == 40
    a, b = Search(target, search.background), Search(target, search.background)
    a.paint(rows)
    b.paint(back)
    assert np.abs(a.current - b.current).mean() < 2e-3


def test_relaxing_a_painting_of_the_shapes_runs_compiled_and_keeps_them(tmp_path):
    """A strokes-relax painting given back is relaxed by the compiled relaxation: same count and brushes, its
    meta kept, the error lower; a painting with a column the shapes do not hold goes to the renderer's
    relaxation, which keeps the column."""
    target = photo()
    start = approximate(target, RelaxOptions(count=12, shapes=("triangle", "rotated-ellipse"), iterations=0,
                                             candidates=20, seed=1))
    start.header.meta["title"] = "kept"
    relaxed = approximate(target, RelaxOptions(iterations=2000, seed=2), start=start)
    names = lambda p: [p.header.brush_names[k] for k in p.strokes["shape"]]  # noqa: E731
    assert len(relaxed) == len(start) and names(relaxed) == names(start)
    assert relaxed.header.meta["title"] == "kept"
    assert relaxed.header.meta["rmse"] < start.header.meta["rmse"]
    from strokefmt.format.painting import Painting
    from strokefmt.format.schema import Header, default_columns
    header = Header(columns=default_columns(["thinness", "vertex", "id"]), width=start.header.width,
                    height=start.header.height, background=start.header.background)
    header.brushes = start.header.brushes
    strokes = np.zeros(len(start), header.dtype)
    for name in start.strokes.dtype.names:
        strokes[name] = start.strokes[name]
    strokes["id"] = np.arange(len(strokes)) + 100
    other = approximate(target, RelaxOptions(iterations=20, seed=2), start=Painting(header, strokes))
    assert (other.strokes["id"] == strokes["id"]).all()
