"""strokes-import: primitive's and Geometrize's files, written as those programs write them (the samples in
tests/data/interop follow primitive's SVG() format strings and Geometrize's svgexporter.cpp and
shapejsonexporter.cpp), as stroke files."""

import numpy as np
import pytest
from click.testing import CliRunner
from conftest import ROOT

from strokefmt import decode
from strokefmt.format.paths import runs
from strokefmt.render import render
from strokefmt_tools.importer import main

DATA = ROOT / "tests" / "data" / "interop"


def imported(tmp_path, name, *args):
    out = tmp_path / "out.strokes"
    result = CliRunner().invoke(main, [str(DATA / name), "-o", str(out), *args])
    assert result.exit_code == 0, result.stderr
    return decode(out.read_bytes())


def by_brush(h, s):
    starts, lengths = runs(s)
    names = [h.brush_names[int(s["shape"][i])] for i in starts]
    return starts, lengths, names


def test_primitive_svg_keeps_every_shape_its_size_angle_and_colour(tmp_path):
    h, s = imported(tmp_path, "primitive.svg")
    assert (h.width, h.height) == (256, 192)
    assert h.background[:3] == pytest.approx((0x7b / 255, 0x7c / 255, 0x6c / 255))  # the first rect
    starts, lengths, names = by_brush(h, s)
    assert names == ["rect", "rect", "ellipse", "circle", "ellipse", "fill", "circle", "fill"]
    rect = s[starts[0]]  # x=10 y=20 40 x 10, under scale(2) translate(0.5 0.5)
    assert (rect["x"], rect["y"], rect["size"], rect["direction"]) == pytest.approx((61, 51, 80, 0))
    width = rect["size"] * np.sqrt((1 - rect["thinness"]) / (1 + rect["thinness"]))
    assert width == pytest.approx(20, rel=1e-5)
    assert rect["a"] == pytest.approx(0.501961, abs=1e-6)
    turned = s[starts[1]]  # rotate(30) turns +x towards +y: -30 degrees counter-clockwise
    assert (turned["x"], turned["y"], turned["size"], turned["direction"]) == pytest.approx((129, 97, 60, -30))
    assert s["size"][starts[3]] == pytest.approx(24)  # rx = ry = 6, scaled twice
    assert lengths[5] == 3 and lengths[7] == 4  # a triangle and a four-cornered polygon
    curve = s[starts[6]:starts[6] + lengths[6]]
    assert (curve["x"][0], curve["y"][0], curve["x"][-1], curve["y"][-1]) == pytest.approx((21, 161, 141, 171))
    assert curve["size"] == pytest.approx(4)


def test_primitive_svg_renders_as_a_browser_draws_it(tmp_path):
    import skia
    h, s = imported(tmp_path, "primitive.svg")
    from strokefmt import Painting
    ours = render(Painting(h, s), 256, 192, blend="srgb")
    dom = skia.SVGDOM.MakeFromStream(skia.Stream.MakeFromFile(str(DATA / "primitive.svg")))
    surface = skia.Surface(256, 192)
    with surface as canvas:
        dom.render(canvas)
    theirs = surface.makeImageSnapshot().toarray()[..., [2, 1, 0]] / 255
    diff = np.abs(ours[..., :3] - theirs)
    # measured: mean 0.005; the differences are anti-aliased rims and the curve's round caps (SVG's are butt)
    assert diff.mean() < 0.01
    assert (diff.max(axis=2) > 0.1).mean() < 0.01


def test_geometrize_svg_and_json(tmp_path):
    h, s = imported(tmp_path, "geometrize.svg")
    assert (h.width, h.height) == (200, 100)
    assert h.background[:3] == pytest.approx((120 / 255, 130 / 255, 140 / 255))
    _, lengths, names = by_brush(h, s)
    assert names == ["fill", "ellipse", "circle", "circle", "circle", "circle"]
    assert list(lengths) == [4, 1, 1, 2, 5, 3]  # polygon, ellipse, circle, line, Bezier, polyline
    h, s = imported(tmp_path, "geometrize.json", "--canvas", "200x100")
    starts, lengths, names = by_brush(h, s)
    assert names == ["rect", "fill", "ellipse", "ellipse", "circle", "circle", "circle", "circle"]
    turned = s[starts[0]]  # 60 x 20 about (70, 30), 30 degrees clockwise as displayed
    assert (turned["x"], turned["y"], turned["size"], turned["direction"]) == pytest.approx((70, 30, 60, -30))
    assert turned["a"] == pytest.approx(128 / 255)


@pytest.mark.parametrize("text, message", [
    (b"<svg width='10' height='10'><path d='M 0 0 L 5 5' stroke='#fff'/></svg>", "only 'M x y Q"),
    (b"<svg width='10' height='10'><rect width='5' height='x' fill='#fff'/></svg>", "height"),
    (b"<svg width='0' height='10'/>", "both sides must be positive"),
    (b"<svg width='10' height='10'><rect width='5' height='5' fill='hsl(0,0,0)'/></svg>", "expected #rrggbb"),
    (b"<html/>", "not <svg>"),
    (b"<svg", "not an SVG document"),
    (b'{"shapes": [{"type": 3, "data": [1, 2], "color": [0, 0, 0, 255]}]}', "shape 0"),
    (b'{"shapes": [{"type": 999, "data": [1, 2, 3], "color": [0, 0, 0, 255]}]}', "not one of Geometrize's"),
    (b'{"shapes": [{"type": 32, "data": [1, 2, NaN], "color": [0, 0, 0, 255]}]}', "not JSON"),
])
def test_bad_files_get_one_line_naming_the_file(tmp_path, text, message):
    path = tmp_path / ("bad.json" if text.startswith(b"{") else "bad.svg")
    path.write_bytes(text)
    result = CliRunner().invoke(main, [str(path), "-o", str(tmp_path / "o.strokes")])
    assert result.exit_code == 1
    assert str(path) in result.stderr and message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and "Traceback" not in result.stderr
    assert not (tmp_path / "o.strokes").exists()


def learning_to_paint_draw(f, width=128):
    """Learning to Paint's baseline/Renderer/stroke_gen.py draw(), with numpy discs for cv2.circle: the
    stroke's opacity map on a width x width canvas (1 - its return value)."""
    x0, y0, x1, y1, x2, y2, z0, z2, w0, w2 = f
    x1, y1 = x0 + (x2 - x0) * x1, y0 + (y2 - y0) * y1

    def normal(v, w):
        return int(v * (w - 1) + 0.5)
    x0, x1, x2, y0, y1, y2 = (normal(v, width * 2) for v in (x0, x1, x2, y0, y1, y2))
    z0, z2 = int(1 + z0 * width // 2), int(1 + z2 * width // 2)
    canvas = np.zeros((width * 2, width * 2))
    rows, cols = np.mgrid[0:width * 2, 0:width * 2]
    for i in range(100):
        t = i / 100
        x = int((1 - t) * (1 - t) * x0 + 2 * t * (1 - t) * x1 + t * t * x2)
        y = int((1 - t) * (1 - t) * y0 + 2 * t * (1 - t) * y1 + t * t * y2)
        z = int((1 - t) * z0 + t * z2)
        disc = (rows - x) ** 2 + (cols - y) ** 2 <= z * z  # cv2.circle(canvas, (y, x), ...): column y, row x
        canvas[disc] = (1 - t) * w0 + t * w2
    return canvas.reshape(width, 2, width, 2).mean(axis=(1, 3))


def test_learning_to_paint_strokes_land_where_its_renderer_puts_them(tmp_path):
    from strokefmt import Painting
    from strokefmt.interop.neural import learning_to_paint
    f = np.array([0.2, 0.1, 0.3, 0.8, 0.7, 0.9, 0.1, 0.25, 1.0, 1.0])
    p = learning_to_paint(np.concatenate([f, [0.0, 0.0, 0.0]])[None], 128, 128)
    ours = 1 - render(Painting(p.header, p.strokes), 128, 128, blend="srgb", background=(1, 1, 1, 1))[..., 0]
    theirs = learning_to_paint_draw(f)
    inked, inked_theirs = ours > 0.5, theirs > 0.5
    # measured: intersection over union 0.92 (their discs are whole pixels at double size, then averaged)
    assert (inked & inked_theirs).sum() / (inked | inked_theirs).sum() > 0.88
    path = tmp_path / "actions.txt"
    path.write_text(" ".join(map(str, [*f, 0.1, 0.2, 0.9])) + "\n")
    result = CliRunner().invoke(main, [str(path), "--from", "learning-to-paint", "--canvas", "128x128", "-o",
                                       str(tmp_path / "p.strokes")])
    assert result.exit_code == 0, result.stderr
    h, s = decode((tmp_path / "p.strokes").read_bytes())
    assert (s["r"][0], s["g"][0], s["b"][0]) == pytest.approx((0.9, 0.2, 0.1))  # the file's B, G, R
    h, s = imported(tmp_path, "learning-to-paint.npy", "--canvas", "256x256")
    assert len(runs(s)[0]) == 40


def test_a_npy_shorter_than_its_header_is_refused(tmp_path):
    data = (DATA / "learning-to-paint.npy").read_bytes()
    (tmp_path / "cut.npy").write_bytes(data[:-100])
    result = CliRunner().invoke(main, [str(tmp_path / "cut.npy"), "-o", str(tmp_path / "o.strokes")])
    assert result.exit_code == 1 and "shorter than its header says" in result.stderr


def test_stylized_neural_painting_oil_strokes_follow_its_brush_transform():
    from strokefmt.interop.neural import stylized_neural_painting
    # a brush 0.1 x 0.3 of a 200-pixel canvas at (0.5, 0.25), not turned: upright, red at the top, blue below
    ctt = np.array([[0.5, 0.25, 0.1, 0.3, 0.0], [0.5, 0.5, 0.1, 0.3, 0.5]])
    colour = np.array([[1, 0, 0, 0, 0, 1], [0, 1, 0, 0, 1, 0]], float)
    p = stylized_neural_painting(ctt, colour, np.ones((2, 1)), "oilpaintbrush", 200, 200)
    s = p.strokes
    w, h = 1 + 0.1 * 200, 1 + 0.3 * 200
    assert (s["x"][0], s["y"][0], s["x"][1], s["y"][1]) == pytest.approx((100, 50 - (h - w) / 2, 100, 50 + (h - w) / 2))
    assert s["size"][:2] == pytest.approx(w)
    assert (s["r"][0], s["b"][0], s["r"][1], s["b"][1]) == (1, 0, 0, 1)
    # theta 0.5 is a quarter turn clockwise as displayed: the brush's top (red) goes to the right
    assert (s["x"][2], s["y"][2], s["x"][3]) == pytest.approx((100 + (h - w) / 2, 100, 100 - (h - w) / 2))


def test_paint_transformer_and_snp_files_are_read(tmp_path):
    h, s = imported(tmp_path, "paint-transformer.npy", "--canvas", "256x256")
    assert len(runs(s)[0]) == 30 and (h.width, h.height) == (256, 256)
    from strokefmt.interop.neural import paint_transformer
    p = paint_transformer(np.array([[0.5, 0.5, 0.4, 0.1, 0.0, 1, 0.5, 0]]), 100, 100)
    assert (p.strokes["x"][0], p.strokes["x"][1], p.strokes["y"][0]) == pytest.approx((35, 65, 50))
    assert p.strokes["size"][0] == pytest.approx(10)
    for name, points in (("snp-oilpaintbrush_strokes.npz", 60), ("snp-markerpen_strokes.npz", 150)):
        h, s = imported(tmp_path, name, "--canvas", "256x256")
        assert len(runs(s)[0]) == 30 and len(s) == points


@pytest.mark.parametrize("corner, reached, canvas", [((256, 300), 255, (256, 300)),   # the C++ command line
                                                      ((255, 299), 255, (256, 300)),   # the Haxe and web ports
                                                      ((256, 300), 200, (256, 300))])
def test_geometrize_json_takes_its_canvas_from_the_background(tmp_path, corner, reached, canvas):
    """Every Geometrize front end writes first the opaque background rectangle over the image; the canvas is
    read from it (the shapes' extent gave 309 x 393 for a 256 x 300 image), and it becomes the background."""
    import json
    shapes = [{"type": 1, "data": [0, 0, *corner], "color": [10, 20, 30, 255], "score": 0},
              {"type": 4, "data": [0, 0, reached, 40, 100, 299], "color": [200, 10, 10, 128], "score": 0},
              {"type": 32, "data": [128, 150, 250], "color": [0, 0, 200, 128], "score": 0}]
    (tmp_path / "g.json").write_text(json.dumps({"shapes": shapes}))
    result = CliRunner().invoke(main, [str(tmp_path / "g.json"), "-o", str(tmp_path / "o.strokes")])
    assert result.exit_code == 0, result.stderr
    from strokefmt.format.painting import read_painting
    p = read_painting(str(tmp_path / "o.strokes"))
    assert (p.header.width, p.header.height) == canvas
    assert p.header.background[:3] == pytest.approx((10 / 255, 20 / 255, 30 / 255))
    # no background rectangle: the shapes' extent, as before
    (tmp_path / "n.json").write_text(json.dumps({"shapes": shapes[1:]}))
    result = CliRunner().invoke(main, [str(tmp_path / "n.json"), "-o", str(tmp_path / "n.strokes")])
    assert result.exit_code == 0 and read_painting(str(tmp_path / "n.strokes")).header.width > 256
