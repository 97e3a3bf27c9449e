"""strokes-relax --brush: shapes become stamps of a brush image, relaxed as strokes-render draws them."""

import numpy as np
import pytest
from click.testing import CliRunner
from conftest import with_mark_brushes

from strokefmt import Header, Painting, decode
from strokefmt.format.schema import Brush, default_columns
from strokefmt.imaging.imageio import write_image
from strokefmt.methods.haeberli.relax_brush import brush_image, marks_of, painting_of_marks
from strokefmt.methods.haeberli.relax_textured import Canvas, relax_marks, texture_painting
from strokefmt.render import render
from strokefmt_tools.relax import main

W, H = 64, 48


def flat_rects(n, seed, brush="rect"):
    """``n`` random rects on a W x H canvas, some reaching past its edges (blend srgb, as strokes-relax's)."""
    header = Header(columns=default_columns(["thinness"]), width=W, height=H, brushes=[Brush(brush)])
    header.background = (0.2, 0.4, 0.6, 1.0)
    header.meta["blend"] = "srgb"
    rng = np.random.default_rng(seed)
    s = np.zeros(n, header.dtype)
    s["x"], s["y"] = rng.uniform(-5, W + 5, n), rng.uniform(-5, H + 5, n)
    s["size"] = rng.uniform(8, 30, n)
    s["thinness"] = rng.uniform(0.2, 0.8, n)
    s["direction"] = rng.uniform(0, 360, n)
    s["a"] = rng.uniform(0.3, 1, n)
    for c in "rgb":
        s[c] = rng.random(n)
    return Painting(header, s)


def photo_like(seed=0):
    """A smooth W x H target: gradients and a disc."""
    yy, xx = np.mgrid[0:H, 0:W] + 0.5
    img = np.dstack([xx / W, 0.3 + 0.4 * (yy / H), ((xx - 40) ** 2 + (yy - 20) ** 2 < 150) * 0.9])
    return np.clip(img + np.random.default_rng(seed).normal(0, 0.02, img.shape), 0, 1)


def drawn(painting, folders=()):
    """strokes-render's pixels of ``painting`` at the working size, blended as its meta says (opaque: premultiplied
    = straight)."""
    return render(painting, W, H, brush_folders=folders, blend="srgb")[..., :3].astype(np.float64)


def textured_canvas(entry, folders=(), n=40, seed=3, alpha_free=False):
    flat = flat_rects(n, seed)
    image = brush_image(entry, folders)
    marks = marks_of(flat, W, H, *image)
    return flat, Canvas(marks, photo_like(), np.asarray(flat.header.background[:3]), alpha_free)


@pytest.fixture
def mark_folder(tmp_path):
    with_mark_brushes(flat_rects(1, 0), tmp_path, np.random.default_rng(5))
    return tmp_path


@pytest.mark.parametrize("entry, tolerance", [
    (Brush("texture:bristle", {"path": "bristle.png"}), 1e-5),
    (Brush("texture:mark", {"path": "mark.png"}), 1e-5),
    (Brush("texture:mark", {"path": "mark.png", "ink": "grey-tint"}), 1e-5),
])
def test_the_model_draws_what_strokes_render_draws(entry, tolerance, mark_folder):
    """Before and after relaxation (strokes moved, turned, recoloured), the canvas the search scores is the
    image strokes-render draws of the painting written, edges of the canvas included."""
    folders = (str(mark_folder),)
    flat, canvas = textured_canvas(entry, folders, alpha_free=True)
    assert np.abs(canvas.image - drawn(painting_of_marks(flat, canvas.marks, entry, W, H), folders)).max() < tolerance
    kept = []
    relax_marks(canvas, rounds=300, deadline=None, rng=np.random.default_rng(1), history=kept)
    assert len(kept) > 40
    painting = painting_of_marks(flat, canvas.marks, entry, W, H)
    assert np.abs(canvas.image - drawn(painting, folders)).max() < tolerance
    assert np.abs(canvas.image - canvas.composite((0, 0, W, H))[0]).max() < 1e-5
    for i in (0, 7, 39):
        box = canvas.marks.box(i, H, W)
        region = (max(box[0] - 3, 0), max(box[1] - 2, 0), min(box[2] + 4, W), min(box[3] + 1, H))
        cover = canvas.marks.coverage(i, box)
        for a, b in zip(cover, canvas.marks.coverage_numpy(i, box)):
            assert (a is b is None) or a.tobytes() == b.tobytes()
        for a, b in zip(canvas.composite(region, i, box, cover), canvas.composite_numpy(region, i, box, cover)):
            assert a.dtype == b.dtype == np.float32 and a.tobytes() == b.tobytes()
    assert canvas.composite((0, 0, W, H))[0].tobytes() == canvas.composite_numpy((0, 0, W, H))[0].tobytes()


def test_a_stroke_takes_the_alpha_and_colour_that_made_its_pixels():
    """Three marks overlapping; the middle one's pixels are the target's: its colour is solved exactly under
    and over the others, for a given alpha and with its alpha free."""
    entry = Brush("texture:bristle", {"path": "bristle.png"})
    flat = flat_rects(3, 0)
    flat.strokes["x"], flat.strokes["y"], flat.strokes["size"] = (30, 32, 34), (24, 22, 26), (30, 34, 28)
    flat.strokes["thinness"], flat.strokes["a"] = 0.4, (0.8, 0.3, 0.6)
    marks = marks_of(flat, W, H, *brush_image(entry))
    truth = Canvas(marks, np.zeros((H, W, 3)), np.asarray(flat.header.background[:3]))
    alpha, colour = float(marks.alpha[1]), marks.colour[1].copy()
    for free in (False, True):
        marks.colour[1] = (0.5, 0.5, 0.5)
        if free:
            marks.alpha[1] = 0.9
        canvas = Canvas(marks, truth.image, np.asarray(flat.header.background[:3]), alpha_free=free)
        (a, c), _, (x0, y0, x1, y1), pixels, change = canvas.trial(1, canvas.boxes[1])
        assert np.abs(pixels - truth.image[y0:y1, x0:x1]).max() < 5e-5 and change < -1e-3  # float32 layers
        # alpha and colour trade against each other where what lies under is nearly one colour
        assert abs(a - alpha) < (1e-3 if free else 1e-9) and np.abs(c - colour).max() < (1e-3 if free else 1e-5)
        marks.alpha[1], marks.colour[1] = alpha, colour


def test_a_stroke_moved_off_the_canvas_is_judged_as_one_that_paints_nothing():
    entry = Brush("texture:bristle", {"path": "bristle.png"})
    flat, canvas = textured_canvas(entry, alpha_free=True)
    m = canvas.marks
    for cx, cy in ((W + 500, -400), (-300, H / 2), (W / 2, H + 90)):
        m.cx[3], m.cy[3] = cx, cy
        box = m.box(3, H, W)
        assert box[0] == box[2] or box[1] == box[3]
        assert 0 <= box[0] <= box[2] <= W and 0 <= box[1] <= box[3] <= H
        paint, cover, region, pixels, change = canvas.trial(3, box)
        # the stroke's old pixels composited without it: what strokes-render draws of the painting without it
        x0, y0, x1, y1 = region
        without = flat.strokes[np.arange(len(flat.strokes)) != 3]
        kept = np.arange(len(m.cx)) != 3
        rest = painting_of_marks(flat, type(m)(*(getattr(m, f)[kept] if f not in ("brush", "tint") else getattr(m, f)
                                                for f in m.__dataclass_fields__)), entry, W, H)
        assert len(rest.strokes) == len(without)
        assert np.abs(pixels - drawn(rest)[y0:y1, x0:x1]).max() < 1e-5


def test_relaxation_only_lowers_the_error_and_gains_on_the_conversion():
    entry = Brush("texture:bristle", {"path": "bristle.png"})
    target = photo_like()
    flat = flat_rects(30, 8)
    image = brush_image(entry)
    start = texture_painting(target, flat, entry, image, alpha_free=True, rounds=0, deadline=None, seed=0)
    history = []
    relaxed = texture_painting(target, flat, entry, image, alpha_free=True, rounds=600, deadline=None, seed=0,
                               history=history)
    assert history == sorted(history, reverse=True) and len(history) > 60
    assert relaxed.header.meta["rmse"] < 0.6 * start.header.meta["rmse"]
    rmse = np.sqrt(((drawn(relaxed) - target) ** 2).mean())
    assert abs(rmse - relaxed.header.meta["rmse"]) < 1e-5
    assert relaxed.header.brush_names == ["texture:bristle"] and len(relaxed.strokes) == 30


@pytest.fixture
def photo(tmp_path):
    path = tmp_path / "t.png"
    write_image(str(path), np.dstack([photo_like(), np.ones((H, W, 1))]).astype(np.float32), blend="srgb")
    return str(path)


def run(*args):
    return CliRunner().invoke(main, [str(a) for a in args])


def test_the_tool_paints_with_a_brush_image_the_same_bytes_for_a_seed(photo, mark_folder):
    args = [photo, "--count", "8", "--iterations", "120", "--candidates", "10", "--climbs", "2",
            "--brush", "mark", "--brushes", mark_folder, "--ink", "grey-tint"]
    a, b, c = run(*args, "--seed", "1"), run(*args, "--seed", "1"), run(*args, "--seed", "2")
    assert a.exit_code == 0, a.stderr
    assert a.stdout_bytes == b.stdout_bytes != c.stdout_bytes
    h, r = decode(a.stdout_bytes)
    assert [b.to_json() for b in h.brushes] == [{"name": "texture:mark", "path": "mark.png", "ink": "grey-tint"}]
    assert len(r) == 8 and len(set(r["a"].tolist())) > 1 and h.meta["blend"] == "srgb"
    fixed = run(*args, "--alpha", "0.7")
    assert fixed.exit_code == 0, fixed.stderr
    assert (decode(fixed.stdout_bytes)[1]["a"] == np.float32(0.7)).all()


@pytest.mark.parametrize("args, code, words", [
    (["--brush", "bristle", "--shape", "rectangle,triangle"], 2, "a brush image is laid over a box: triangle has none"),
    (["--brush", "bristle", "--shape", "all"], 2, "all has none"),
    (["--ink", "grey-tint"], 2, "--ink reads the image of --brush: give --brush NAME too"),
    (["--brushes", "."], 2, "--brushes reads the image of --brush"),
    (["--brush", "bristle", "--ink", "pale"], 2, "'pale' is not one of auto, light, dark, grey-alpha, grey-tint"),
    (["--brush", "../up"], 2, "'../up' is not a brush name"),
    (["--brush", "nosuch"], 1, "texture brush 'nosuch' not found in the brush folders"),
])
def test_refusals_name_what_is_wrong(photo, args, code, words):
    result = run(photo, "--count", "2", "--iterations", "5", *args)
    assert result.exit_code == code and words in result.stderr, result.stderr
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr


def test_a_painting_to_relax_keeps_its_brushes(photo, tmp_path):
    start = tmp_path / "s.strokes"
    start.write_bytes(run(photo, "--count", "2", "--iterations", "5").stdout_bytes)
    result = run(photo, start, "--brush", "bristle")
    assert result.exit_code == 2 and "not an IN painting" in result.stderr
