"""Image Painter's JSON (github jameschengcs/ip) in and out: strokes-import, strokes-export --to image-painter, and
its strokes drawn with its brush images as its own repaint() draws them."""

import json

import numpy as np
import pytest
from click.testing import CliRunner

from strokefmt import decode
from strokefmt.imaging.imageio import load_image, write_image
from strokefmt_tools.exporter import main as export_main
from strokefmt_tools.importer import main as import_main
from strokefmt_tools.render import main as render_main

GREY = np.array([0.299, 0.587, 0.114])


def ip_repaint(doc, brush_rgb, masking=True):
    """painter.py's repaint() with its drawBrush (nearest sampling, brush_antialiasing False), in numpy: the brush
    image read grey as OpenCV reads it, stretched over 4 sx by 4 sy about (x, y) (from the image centre, y up),
    its local x axis turned by -theta."""
    h, w = doc["shape"][:2]
    brush = brush_rgb @ GREY if brush_rgb.ndim == 3 else brush_rgb
    bh, bw = brush.shape
    rows, cols = np.mgrid[0:h, 0:w]
    y, x = h // 2 - rows, cols - w // 2
    image = np.broadcast_to(np.array(doc["bg"], float), (h, w, 3)).copy()
    for ux, uy, sx, sy, theta, alpha, *beta in doc["Q"]:
        xu, yu = x - ux, y - uy
        zx = (xu * np.cos(theta) - yu * np.sin(theta)) / (2 * sx)
        zy = (xu * np.sin(theta) + yu * np.cos(theta)) / (2 * sy)
        inside = (np.abs(zx) <= 1) & (np.abs(zy) <= 1)
        xi = np.where(inside, ((zx + 1) * ((bw - 1) / 2)).astype(np.int64), 0)
        yi = np.where(inside, ((1 - zy) * ((bh - 1) / 2)).astype(np.int64), 0)
        g = np.where(inside, brush[yi, xi], 0.0)[..., None]
        keep = np.where(g > 0, 1 - alpha, 1.0) if masking else 1 - g * alpha
        image = g * alpha * np.array(beta) + keep * image
    return image


def ragged_brush(seed=5):
    """A brush image like Image Painter's: a wide mark of streaks with a ragged edge, white on black, RGBA."""
    rng = np.random.default_rng(seed)
    h, w = 60, 140
    yy, xx = np.mgrid[0:h, 0:w]
    edge = 0.8 + 0.15 * np.sin(xx / 7.0 + rng.random()) + 0.05 * rng.random((h, w))
    mark = (((xx - w / 2) / (w / 2)) ** 2 + ((yy - h / 2) / (h / 2 * edge)) ** 2) < 1
    streaks = 0.7 + 0.25 * np.sin(yy / 2.5 + rng.random()) * (0.6 + 0.4 * np.cos(xx / 23.0))
    grey = np.where(mark, streaks, 0.0)
    return np.dstack([grey, grey, grey, np.ones((h, w))]).astype(np.float32)


def random_doc(n=100, seed=2, h=256, w=256):
    rng = np.random.default_rng(seed)
    q = np.column_stack([rng.uniform(-w / 2, w / 2, n), rng.uniform(-h / 2, h / 2, n), rng.uniform(4, 24, n),
                         rng.uniform(4, 24, n), rng.uniform(-np.pi, np.pi, n), rng.uniform(0.3, 1, n),
                         rng.random((n, 3))])
    return {"shape": [h, w, 3], "bg": [0.85, 0.8, 0.7], "Q": q.tolist()}


def invoke(main, *args):
    return CliRunner().invoke(main, [str(a) for a in args])


@pytest.fixture
def brush_folder(tmp_path):
    folder = tmp_path / "brush"
    folder.mkdir()
    write_image(str(folder / "ragged.png"), ragged_brush(), depth="8")
    return folder


@pytest.mark.parametrize("backend", ["compiled", "numpy"])
@pytest.mark.parametrize("opacity", [False, True])
def test_its_strokes_are_drawn_as_its_repaint_draws_them(tmp_path, brush_folder, opacity, backend):
    """Its texels, as its renderer takes them (sample "nearest"), for strokes wider and taller than long (the
    image turned a quarter): its render to the 16-bit output's rounding."""
    doc = random_doc()
    src = tmp_path / "q.json"
    src.write_text(json.dumps(doc))
    flags = ["--ip-opacity"] if opacity else []
    result = invoke(import_main, src, "-o", tmp_path / "p.strokes", "--ip-brush", "ragged", *flags)
    assert result.exit_code == 0, result.stderr
    assert invoke(render_main, tmp_path / "p.strokes", "-o", tmp_path / "p.png", "--brushes", brush_folder,
                  "--depth", "16", "--backend", backend).exit_code == 0
    ours = load_image(str(tmp_path / "p.png"), 10**6)[..., :3]
    brush = load_image(str(brush_folder / "ragged.png"), 10**6)
    theirs = ip_repaint(doc, brush[..., :3], masking=not opacity)
    rmse = np.sqrt(((ours - theirs) ** 2).mean())
    # measured 4.4e-6 (the 16-bit rounding); sampled bilinearly, as before its texels were taken, 0.042 and 0.035
    assert rmse < 2e-5, rmse
    # and told apart from the strokes drawn without the brush's reading (ellipses over the same boxes)
    assert invoke(import_main, src, "-o", tmp_path / "e.strokes", "--ip-brush", "none").exit_code == 0
    assert invoke(render_main, tmp_path / "e.strokes", "-o", tmp_path / "e.png", "--depth", "16").exit_code == 0
    ellipses = load_image(str(tmp_path / "e.png"), 10**6)[..., :3]
    assert np.sqrt(((ellipses - theirs) ** 2).mean()) > 100 * rmse


def test_a_brush_sampled_at_its_nearest_texel_keeps_the_stored_images_texels_whatever_its_turn(tmp_path):
    """Image Painter's texel rule is the stored image's: a brush turned 90, 180 or 270 degrees on a stroke turned
    back as far takes the texels of the brush as it is, compiled and in numpy alike (the turned image's reversed
    axes count from their other end: floor on its own axes takes the next texel on them)."""
    from strokefmt.format.painting import Painting
    from strokefmt.format.schema import Brush, Header, default_columns
    from strokefmt.render import render

    rng = np.random.default_rng(4)
    grey = rng.random((23, 37, 1))
    write_image(str(tmp_path / "r.png"), np.dstack([grey, grey, grey, np.ones_like(grey)]).astype(np.float32),
                blend="srgb", depth="8")
    laid = {}
    for turn in (0, 90, 180, 270):
        brushes = [Brush("texture:r", {"path": "r.png", "ink": "grey-alpha", "sample": "nearest", "turn": turn})]
        header = Header(columns=default_columns(["thinness"]), width=64.0, height=64.0, brushes=brushes)
        s = np.zeros(1, header.dtype)
        s["x"], s["y"], s["size"], s["a"], s["r"], s["thinness"] = 31.3, 32.6, 50.0, 1.0, 1.0, 0.0  # a square box
        s["direction"] = 20.0 + turn  # (turns are clockwise as displayed, directions counter-clockwise)
        laid[turn] = [render(Painting(header, s), 64, 64, brush_folders=(str(tmp_path),), backend=b)[..., 0]
                      for b in ("compiled", "numpy")]
    for turn, (compiled, numpy_) in laid.items():
        assert np.array_equal(compiled, numpy_), turn
        # the same texels but where a rotated pixel centre falls on a texel's edge, to the last bit
        assert np.mean(np.abs(compiled - laid[0][0]) > 1e-6) < 0.01, turn


def test_a_round_trip_keeps_every_row(tmp_path):
    doc = random_doc(200, seed=9, h=97, w=131)  # odd sizes: the centre is w // 2, h // 2
    doc["Q"][0][2:4], doc["Q"][1][2:4] = [65.0, 1.0], [0.8, 60.0]  # thinner than strokes-render draws (1:44.7)
    src = tmp_path / "q.json"
    src.write_text(json.dumps(doc))
    assert invoke(import_main, src, "-o", tmp_path / "p.strokes", "--ip-brush", "oilbrush2").exit_code == 0
    result = invoke(export_main, tmp_path / "p.strokes", "--to", "image-painter", "-o", tmp_path / "back.json")
    assert result.exit_code == 0 and result.stderr == "", result.stderr
    back = json.loads((tmp_path / "back.json").read_text())
    assert back["shape"] == [97, 131, 3] and back["bg"] == pytest.approx(doc["bg"], abs=1e-6)
    got, want = np.array(back["Q"]), np.array(doc["Q"])
    assert got.shape == want.shape == (200, 9)
    assert np.abs(got - want).max() < 1e-4


def test_it_is_recognised_by_its_content_and_mapped_as_its_axes_say(tmp_path):
    doc = {"shape": [100, 200, 3], "bg": [0, 0, 0],
           "Q": [[10, 20, 8, 2, 0.5, 0.7, 1, 0, 0], [0, 0, 2, 8, 0.5, 1, 0, 1, 0]]}
    src = tmp_path / "painting.txt"  # no .json: the content tells
    src.write_text(json.dumps(doc))
    assert invoke(import_main, src, "-o", tmp_path / "p.strokes").exit_code == 0
    header, s = decode((tmp_path / "p.strokes").read_bytes())
    assert header.brush_names == ["texture:watercolor1", "texture:watercolor1-turned"]
    assert header.brushes[1].params == {"path": "watercolor1.png", "ink": "grey-tint", "sample": "nearest", "turn": 90}
    assert header.meta["blend"] == "srgb" and (header.width, header.height) == (200, 100)
    assert s["x"].tolist() == [110.5, 100.5] and s["y"].tolist() == [30.5, 50.5]
    assert s["size"].tolist() == [32, 32] and s["shape"].tolist() == [0, 1]
    assert s["direction"] == pytest.approx([-np.degrees(0.5), 90 - np.degrees(0.5)])
    assert s["thinness"] == pytest.approx([15 / 17, 15 / 17])  # axes 1:4


@pytest.mark.parametrize("doc, message", [
    ({"shape": [100, 0, 3], "Q": []}, "shape [100, 0, 3] is not [height, width, channels]"),
    ({"shape": [10, 10, 3], "Q": [[1, 2, 3]]}, "stroke 0: [1, 2, 3] is not 9 finite numbers"),
    ({"shape": [10, 10, 3], "Q": [[0, 0, 0, 1, 0, 1, 1, 1, 1]]}, "stroke 0: sx and sy must be above 0"),
    ({"shape": [10, 10, 3], "bg": [1, 2], "Q": []}, "bg [1, 2] is not [r, g, b]"),
])
def test_a_bad_file_is_named_in_one_line(tmp_path, doc, message):
    src = tmp_path / "bad.json"
    src.write_text(json.dumps(doc))
    result = invoke(import_main, src, "--from", "image-painter", "-o", tmp_path / "p.strokes")
    assert result.exit_code == 1
    assert result.stderr == f"strokes-import: error: {src}: {message}" + result.stderr.split(message)[1]
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr
    assert not (tmp_path / "p.strokes").exists()


def test_strokes_it_has_no_shape_for_are_counted(tmp_path):
    from test_paths import path_painting

    from strokefmt import encode
    p = path_painting(n_paths=3, plain=4)  # 3 paths and 4 stamps (shapes 0..3: circle, ellipse, rect, line)
    (tmp_path / "p.strokes").write_bytes(encode(p.header, p.strokes))
    result = invoke(export_main, tmp_path / "p.strokes", "--to", "image-painter", "-o", tmp_path / "q.json")
    lines = int((p.strokes["shape"][-4:] == 3).sum())
    assert result.exit_code == 0
    assert result.stderr == f"strokes-export: {3 + lines} strokes of brushes Image Painter has no shape for were " \
                            "left out\n"
    assert len(json.loads((tmp_path / "q.json").read_text())["Q"]) == 4 - lines


@pytest.mark.parametrize("params, words", [({"sample": "cubic"}, "sample 'cubic' is not one of bilinear, nearest"),
                                           ({"turn": 45}, "turn 45 is not one of 0, 90, 180, 270")])
def test_a_brush_asking_for_a_sampling_or_turn_it_has_not_is_refused_in_one_line(tmp_path, params, words):
    from strokefmt.format.painting import Painting, write_painting
    from strokefmt.format.schema import Brush, Header, default_columns
    header = Header(columns=default_columns([]), width=8.0, height=8.0,
                    brushes=[Brush("texture:bristle", {"path": "bristle.png", **params})])
    with open(tmp_path / "p.strokes", "wb") as fh:
        write_painting(Painting(header, np.zeros(1, header.dtype)), fh)
    result = invoke(render_main, tmp_path / "p.strokes", "-o", tmp_path / "p.png")
    assert result.exit_code != 0 and "Traceback" not in result.stderr
    line, = result.stderr.strip().splitlines()
    assert words in line and "texture:bristle" in line, line
