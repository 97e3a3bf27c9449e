"""strokes-render: brushes, backends, resolution independence, outputs, errors."""

import subprocess

import numpy as np
import pytest
from click.testing import CliRunner
from conftest import make_painting, tool_path

from strokefmt import Brush, Painting, encode
from strokefmt.imaging.imageio import read_image
from strokefmt.render import output_size, render
from strokefmt.render.colour import stroke_colours
from strokefmt.render.geometry import brush_kinds, to_pixels
from strokefmt.render.partition import partition
from strokefmt_tools.render import main

STAMPS = ["circle", "ellipse", "rect", "line", "points", "polygon", "curve"]


def one_stroke(brush, size=20.0, direction=0.0, w=64, h=64, colour=(0, 0, 0, 1), extra=()):
    p = Painting.empty(w, h, n=1, extra_columns=extra)
    s = p.strokes
    s["x"], s["y"], s["size"], s["direction"] = w / 2, h / 2, size, direction
    s["r"], s["g"], s["b"], s["a"] = colour
    s["shape"] = p.header.brush_index(brush, add=True) if not brush.startswith("texture:") else 0
    return p


def ink(image):
    """How much of the white background each pixel lost (1: fully black)."""
    return 1.0 - image[..., 0]


@pytest.mark.parametrize("backend", ["compiled", "skia", "numpy"])
def test_circle_area_is_exact(backend):
    img = render(one_stroke("circle", size=20), 64, 64, backend=backend, blend="srgb")
    # skia's anti-aliasing loses a little at the rim (measured 3.0 % of a 10 px circle)
    assert ink(img).sum() == pytest.approx(np.pi * 10 ** 2, rel=0.04 if backend == "skia" else 0.01)


@pytest.mark.parametrize("backend", ["compiled", "skia", "numpy"])
def test_rect_area_and_direction(backend):
    # default thinness: width is a third of the length
    img = render(one_stroke("rect", size=30, direction=90), 64, 64, backend=backend, blend="srgb")
    assert ink(img).sum() == pytest.approx(30 * 10, rel=0.05 if backend == "skia" else 0.02)
    cov = ink(img) > 0.5
    ys, xs = np.nonzero(cov)
    assert np.ptp(ys) > 2.5 * np.ptp(xs)  # 90 degrees points up: the stroke is vertical


def test_direction_turns_counter_clockwise():
    img = render(one_stroke("line", size=40, direction=45), 64, 64, backend="numpy", blend="srgb")
    ys, xs = np.nonzero(ink(img) > 0.5)
    # towards the upper right as displayed: x grows as y shrinks
    assert np.corrcoef(xs, ys)[0, 1] < -0.95


def test_backends_agree():
    p = make_painting(300, seed=4, width=200, height=150)
    p.strokes["shape"] = np.arange(300) % 7
    c = render(p, 200, 150, backend="compiled")
    b = render(p, 200, 150, backend="numpy")
    assert np.abs(c - b).max() < 1e-5  # the same signed distances, compiled
    a = render(p, 200, 150, backend="skia")
    diff = np.abs(a - b)
    # Measured here: mean 0.0054, 1.4 % of pixels off by more than 0.1 (skia's anti-aliasing
    # covers about 3 % less at shape rims; interiors agree to float precision).
    assert diff.mean() < 0.01
    assert (diff.max(axis=2) > 0.1).mean() < 0.03
    interior = (a[..., 3] == 1) & (np.abs(a - b).max(axis=2) < 0.1)
    assert interior.mean() > 0.95


def test_resolution_independence():
    from skimage.metrics import structural_similarity
    p = make_painting(400, seed=5, width=160, height=120)
    p.strokes["shape"] = np.arange(400) % 7
    small = render(p, 160, 120)
    big = render(p, 640, 480)
    down = big.reshape(120, 4, 160, 4, 4).mean(axis=(1, 3))
    score = structural_similarity(small, down, channel_axis=2, data_range=1)
    assert score > 0.97  # measured 0.985


@pytest.mark.parametrize("brush", ["cone", "legacy", "curved"])
@pytest.mark.parametrize("size", [(90, 70), (333, 251)])
def test_partition_brushes_cover_every_pixel(brush, size):
    p = make_painting(60, seed=6, width=90, height=70)
    p.strokes["a"] = 1
    p.strokes["size"] = 3  # far smaller than the gaps: coverage must still be total
    img = render(p, *size, brush=brush, background=(1, 0, 1, 1), blend="srgb")
    colours = {tuple(np.round(c, 4)) for c in np.stack([p.strokes["r"], p.strokes["g"], p.strokes["b"]], 1)}
    pixels = {tuple(np.round(c, 4)) for c in img[..., :3].reshape(-1, 3)}
    assert pixels <= colours
    assert (img[..., 3] == 1).all()


def test_equal_cones_are_dirichlet_domains():
    p = make_painting(40, seed=7, width=50, height=40)
    p.strokes["size"] = 8
    header = p.header
    kinds = brush_kinds(header, "cone")
    ps = to_pixels(p.strokes, 1, 1, stroke_colours(header, p.strokes), kinds)
    owner = partition(ps, 40, 50)
    yy, xx = np.mgrid[0:40, 0:50] + 0.5
    d = np.hypot(xx[..., None] - p.strokes["x"], yy[..., None] - p.strokes["y"])
    nearest = d.argmin(axis=2)
    assert (owner == nearest).mean() > 0.999


def test_linear_and_srgb_blending():
    p = one_stroke("rect", size=64, w=16, h=16, colour=(0, 0, 0, 0.5))
    p.strokes["size"] = 100
    from strokefmt.imaging.imageio import encode_pixels
    lin = encode_pixels(render(p, 16, 16, blend="linear"), "linear", "uint8")
    srgb = encode_pixels(render(p, 16, 16, blend="srgb"), "srgb", "uint8")
    assert round(lin[8, 8, 0] * 255) == 188  # half the light of white, encoded as sRGB
    assert round(srgb[8, 8, 0] * 255) == 128


def test_texture_brush_builtin_and_missing(tmp_path):
    p = one_stroke("circle", size=40)
    p.header.brushes = [Brush("texture:bristle", {"path": "brushes/bristle.png"})]
    img = render(p, 64, 64, blend="srgb")
    covered = ink(img)
    assert 100 < covered.sum() < 40 * 14
    assert covered.max() > 0.5
    p.header.brushes = [Brush("texture:nothing", {"path": "brushes/nothing.png"})]
    from strokefmt import StrokeError
    with pytest.raises(StrokeError, match="texture brush 'nothing' not found"):
        render(p, 64, 64)


def test_output_size():
    p = make_painting(1, width=640, height=400)
    assert output_size(p.header) == (640, 400)
    assert output_size(p.header, width=1280) == (1280, 800)
    assert output_size(p.header, scale=0.5) == (320, 200)
    q = make_painting(1, width=210, height=297, units="mm")
    assert output_size(q.header, dpi=300) == (2480, 3508)


@pytest.mark.parametrize("ext, depth, kind", [(".png", None, np.uint8), (".png", "16", np.uint16),
                                              (".tif", "float", np.float32), (".exr", None, np.float16),
                                              (".jpg", None, np.uint8)])
def test_formats(tmp_path, ext, depth, kind):
    import OpenImageIO as oiio
    p = one_stroke("circle", size=30, colour=(1, 0, 0, 1))
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    out = tmp_path / f"out{ext}"
    args = [str(src), "-o", str(out)] + (["--depth", depth] if depth else [])
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 0, result.stderr
    spec = oiio.ImageInput.open(str(out)).spec()
    assert (spec.width, spec.height) == (64, 64)
    assert str(spec.format) == {np.uint8: "uint8", np.uint16: "uint16", np.float32: "float", np.float16: "half"}[kind]
    img = read_image(str(out))
    tol = 0.05 if ext == ".jpg" else 0.02  # JPEG is lossy: measured 0.965 for pure red at the centre
    assert img[32, 32, 0] == pytest.approx(1, abs=tol) and img[32, 32, 1] == pytest.approx(0, abs=tol)
    assert img[2, 2, :3] == pytest.approx([1, 1, 1], abs=0.02)


def test_png_to_stdout_and_same_bytes(env):
    p = make_painting(50)
    data = encode(p.header, p.strokes)
    a = subprocess.run([tool_path("strokes-render"), "-o", "-"], input=data, capture_output=True, env=env)
    b = subprocess.run([tool_path("strokes-render"), "-o", "-"], input=data, capture_output=True, env=env)
    assert a.returncode == 0, a.stderr
    assert a.stdout[:8] == b"\x89PNG\r\n\x1a\n" and a.stdout == b.stdout


def test_errors_leave_no_file(tmp_path):
    p = make_painting(5)
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    out = tmp_path / "out.png"
    result = CliRunner().invoke(main, [str(src), "-o", str(out), "--brush", "watercolour"])
    assert result.exit_code == 1
    assert result.stderr == "strokes-render: error: unknown brush 'watercolour': strokes-render draws circle, " \
                            "ellipse, rect, line, points, polygon, curve, cone, legacy, curved, fill and texture:NAME\n"
    result = CliRunner().invoke(main, [str(src), "-o", str(out), "--width", "100000", "--max-pixels", "1000000"])
    assert result.exit_code == 2 and "more than the limit of 1000000" in result.stderr
    result = CliRunner().invoke(main, [str(src), "-o", str(tmp_path / "out.bmpx")])
    assert result.exit_code == 2 and "cannot tell the image format" in result.stderr
    result = CliRunner().invoke(main, [str(src), "-o", str(tmp_path / "no" / "such" / "dir.png")])
    assert result.exit_code == 1
    assert sorted(x.name for x in tmp_path.iterdir()) == ["p.strokes"]


def _render_file(tmp_path, painting, name, *args):
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(painting.header, painting.strokes))
    out = tmp_path / name
    result = CliRunner().invoke(main, [str(src), "-o", str(out), *args])
    assert result.exit_code == 0, result.stderr
    return read_image(str(out))


def mixed_painting():
    p = make_painting(400, seed=9, width=120, height=90, extra=("layer",))
    p.strokes["shape"] = np.arange(400) % 10  # every standard brush, partitions included
    p.strokes["layer"] = np.arange(400) % 2
    return p


def test_bands_give_the_same_pixels_as_one_pass(tmp_path):
    p = mixed_painting()
    for backend in ("compiled", "numpy"):
        whole = _render_file(tmp_path, p, "whole.png", "--width", "240", "--backend", backend)
        banded = _render_file(tmp_path, p, "banded.png", "--width", "240", "--band-rows", "7", "--backend", backend)
        assert np.array_equal(whole, banded)
    # skia rasterizes a shape a little differently where it sits in another surface: measured here,
    # 214 of 43200 pixels differ, by at most 9 levels of 255
    whole = _render_file(tmp_path, p, "whole.png", "--width", "240", "--backend", "skia")
    banded = _render_file(tmp_path, p, "banded.png", "--width", "240", "--band-rows", "7", "--backend", "skia")
    diff = np.abs(whole - banded).max(axis=2)
    assert (diff > 0).mean() < 0.01 and diff.max() <= 12 / 255
    whole = _render_file(tmp_path, p, "whole.exr", "--width", "240", "--depth", "float", "--backend", "numpy")
    banded = _render_file(tmp_path, p, "banded.exr", "--width", "240", "--depth", "float", "--band-rows", "16",
                          "--backend", "numpy")
    assert np.array_equal(whole, banded)


def test_region_is_a_tile_of_the_whole(tmp_path):
    p = mixed_painting()
    whole = _render_file(tmp_path, p, "whole.png", "--width", "240")
    tile = _render_file(tmp_path, p, "tile.png", "--width", "240", "--region", "30,20,40,30")
    assert tile.shape[:2] == (60, 80)
    assert np.array_equal(tile, whole[40:100, 60:140])


def _svg(tmp_path, p, *args):
    svg_path = tmp_path / "p.svg"
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    result = CliRunner().invoke(main, [str(src), "-o", str(svg_path), *args])
    assert result.exit_code == 0, result.stderr
    return svg_path


def test_svg_of_stamps_matches_the_png(tmp_path):
    import xml.etree.ElementTree as ET

    import skia
    p = make_painting(150, seed=12, width=120, height=90)
    p.strokes["shape"] = np.arange(150) % 7  # the stamp brushes
    svg_path = _svg(tmp_path, p, "--width", "240")
    root = ET.parse(svg_path).getroot()
    assert root.tag == "{http://www.w3.org/2000/svg}svg" and root.get("width") == "240"
    assert root.get("viewBox") == "0 0 120 90"
    tags = [el.tag.split("}")[1] for el in root.iter()]
    assert {"circle", "ellipse", "rect", "polygon", "path", "g"} <= set(tags)
    dom = skia.SVGDOM.MakeFromStream(skia.MemoryStream(svg_path.read_bytes()))
    surface = skia.Surface(240, 180)
    dom.setContainerSize(skia.Size(240, 180))
    dom.render(surface.getCanvas())
    svg_pixels = surface.makeImageSnapshot().toarray(colorType=skia.kRGBA_8888_ColorType)[..., :3] / 255
    # against skia's own rendering of the strokes: the SVG's geometry and colours, not two anti-aliasers
    png = _render_file(tmp_path, p, "p.png", "--width", "240", "--blend", "srgb", "--backend", "skia")[..., :3]
    diff = np.abs(svg_pixels - png)
    # measured here: mean 0.001, 99.6 % of pixels within 0.05 (8-bit colours in the SVG)
    assert diff.mean() < 0.005
    assert (diff.max(axis=2) < 0.05).mean() > 0.98


def test_svg_embeds_textures_and_partitions(tmp_path):
    import xml.etree.ElementTree as ET
    p = make_painting(60, seed=13, width=120, height=90, extra=("layer",))
    p.strokes["shape"] = np.arange(60) % 10
    p.strokes["layer"] = (np.arange(60) >= 40).astype(np.int32)
    p.header.brushes[9] = Brush("texture:bristle", {"path": "bristle.png"})
    root = ET.parse(_svg(tmp_path, p, "--width", "240")).getroot()
    ns = "{http://www.w3.org/2000/svg}"
    images = root.findall(f"{ns}image")
    assert len(images) == 2  # the partition strokes of each of the two layers
    masks = root.findall(f"{ns}defs/{ns}mask")
    assert [m.get("id") for m in masks] == ["brush9"]
    masked = [el for el in root.iter(f"{ns}rect") if el.get("mask") == "url(#brush9)"]
    assert len(masked) == (p.strokes["shape"] == 9).sum()
    import base64

    import OpenImageIO as oiio
    data = base64.b64decode(images[0].get("href").split(",", 1)[1])
    (tmp_path / "embedded.png").write_bytes(data)
    spec = oiio.ImageInput.open(str(tmp_path / "embedded.png")).spec()
    assert (spec.width, spec.height) == (240, 180)


@pytest.mark.parametrize("brush", ["rect", "cone"])
def test_shading_modes(brush):
    from strokefmt.render.shading import FADE, FLAT, LINE, RELIEF, RIM

    def shaded(mode, direction=0.0):
        p = one_stroke(brush, size=40, direction=direction, colour=(0.2, 0.4, 0.6, 1), extra=("shade", "thinness"))
        p.strokes["shade"] = mode
        p.strokes["thinness"] = 0.5  # width = length / sqrt(3)
        return render(p, 64, 64, blend="srgb")
    flat = shaded(FLAT)
    assert np.allclose(flat[32, 32, :3], [0.2, 0.4, 0.6], atol=1e-4)
    rim = shaded(RIM)
    assert rim[32, 32, 0] == pytest.approx(0.2, abs=0.01) and rim[32, 48, 0] > 0.4  # lighter towards the rim
    relief = shaded(RELIEF, direction=0)
    assert relief[26, 32, 0] > 0.2 > relief[38, 32, 0]  # lit above, shaded below
    fade = shaded(FADE, direction=0)
    assert fade[32, 16, 0] < fade[32, 32, 0] < fade[32, 48, 0]  # towards white along the stroke
    line = shaded(LINE, direction=0)
    assert line[32, 32, 0] == pytest.approx(0.12, abs=0.02) and line[24, 32, 0] > 0.2  # deep on the axis


@pytest.mark.parametrize("mode", [1, 2, 3, 4])
def test_shading_keeps_dark_colours_dark(mode):
    """A near-black stroke (sRGB 0.03) shaded by any mode stays below sRGB 0.12 everywhere (unscaled, its rim
    went to 0.7, and the Dufy style's black uniform turned light grey); a light one (0.7) still lightens."""
    p = one_stroke("rect", size=40, colour=(0.03, 0.03, 0.03, 1), extra=("shade", "thinness"))
    p.strokes["shade"], p.strokes["thinness"] = mode, 0.5
    from strokefmt.format.colorspace import linear_to_srgb
    p.header.background = (0.0, 0.0, 0.0, 0.0)  # nothing under the stroke: its pixels are where alpha is 1
    dark = render(p, 64, 64)
    inside = dark[..., 3] > 0.999
    assert inside.sum() > 300 and linear_to_srgb(dark[..., :3][inside]).max() < 0.12
    p.strokes["r"] = p.strokes["g"] = p.strokes["b"] = 0.7
    light = render(p, 64, 64)
    assert linear_to_srgb(light[..., :3][inside]).max() > 0.74  # lighter than its flat 0.7


def test_shade_column_writes_format_1_1():
    from strokefmt import decode
    p = one_stroke("rect", extra=("shade",))
    data = encode(p.header, p.strokes)
    assert data[8:10] == b"\x01\x01"
    q = one_stroke("rect")
    assert encode(q.header, q.strokes)[8:10] == b"\x01\x00"
    assert encode(p.header, p.strokes, text=True).startswith(b"#strokes 1.1\n")
    h, r = decode(data)
    assert h.minor == 1 and h.column_type("shade") == "u8"


def test_ground_image_under_the_strokes(tmp_path):
    from strokefmt.imaging.imageio import write_image
    ground = np.zeros((10, 20, 4), np.float32)
    ground[:, :10] = (1, 0, 0, 1)  # left half red, right half transparent
    write_image(str(tmp_path / "ground.png"), ground, blend="srgb")
    p = one_stroke("circle", size=10, w=40, h=20, colour=(0, 0, 1, 1))
    p.strokes["x"] = 30
    img = _render_file(tmp_path, p, "g.png", "--ground", str(tmp_path / "ground.png"), "--band-rows", "7")
    assert np.allclose(img[10, 5, :3], [1, 0, 0], atol=0.01)   # the ground
    assert np.allclose(img[10, 22, :3], [1, 1, 1], atol=0.01)  # the wash where the ground is clear
    assert np.allclose(img[10, 30, :3], [0, 0, 1], atol=0.01)  # the stroke over both


# Covers: the table encoder (strokefmt/imaging/srgb8.py) against the formula at every bucket's both ends, where a
# wrong table entry would show, and on a whole render; and the PNG level changing size, never pixels.
def test_table_encoding_is_the_formula_exactly():
    from strokefmt.imaging.imageio import _quantize, encode_pixels
    from strokefmt.imaging.srgb8 import SHIFT, encode_srgb8, exact_levels, linear_to_srgb8
    idx = np.arange((np.float32(1.0).view(np.uint32) >> SHIFT) + 1, dtype=np.uint32)
    ends = np.concatenate([(idx << SHIFT), (idx << SHIFT) | np.uint32((1 << SHIFT) - 1)]).view(np.float32)
    ends = np.concatenate([ends[ends <= 1], np.float32([0.0, -0.5, 2.0, np.inf])])
    assert (linear_to_srgb8(ends) == exact_levels(ends)).all()
    rng = np.random.default_rng(5)
    img = rng.random((300, 500, 4), dtype=np.float32)
    img[..., :3] *= img[..., 3:]
    img[::3, ::7, 3] = 0
    alpha = img[..., 3:]
    straight = np.where(alpha > 0, img[..., :3] / np.maximum(alpha, np.float32(1e-12)), 0).astype(np.float32)
    formula = np.concatenate([exact_levels(straight), _quantize(np.clip(alpha, 0, 1), "uint8")], axis=-1)
    assert (encode_srgb8(img, 4) == formula).all()
    # encode_pixels (numpy's float32 power) is the same but where a value lies within an ulp of a half level
    assert (encode_srgb8(img, 4) == _quantize(encode_pixels(img, "linear", "uint8"), "uint8")).mean() > 0.99999


def test_png_level_changes_size_not_pixels(tmp_path):
    from strokefmt.imaging.imageio import ImageWriter, read_image
    rng = np.random.default_rng(0)
    img = np.kron(rng.random((40, 60, 4)), np.ones((8, 8, 1))).astype(np.float32)
    sizes = {}
    for level in (1, 9):
        path = tmp_path / f"l{level}.png"
        with ImageWriter(str(path), 480, 320, png_level=level) as w:
            w.write_rows(0, img)
        sizes[level] = path.stat().st_size
    assert sizes[9] < sizes[1]
    assert (read_image(str(tmp_path / "l1.png")) == read_image(str(tmp_path / "l9.png"))).all()


def test_the_paintings_meta_blend_is_the_default(tmp_path):
    """A painting that says meta blend srgb (strokes-relax, strokes-import) renders as --blend srgb renders it,
    unless --blend says otherwise; without the key, linear light (spec 1.6)."""
    p = one_stroke("circle", size=30, colour=(0.1, 0.6, 0.9, 0.5))
    plain = tmp_path / "plain.strokes"
    plain.write_bytes(encode(p.header, p.strokes))
    p.header.meta["blend"] = "srgb"
    marked = tmp_path / "marked.strokes"
    marked.write_bytes(encode(p.header, p.strokes))
    out = {}
    for name, path, extra in [("marked", marked, []), ("srgb", plain, ["--blend", "srgb"]),
                              ("linear", plain, []), ("forced", marked, ["--blend", "linear"])]:
        result = CliRunner().invoke(main, [str(path), "-o", str(tmp_path / f"{name}.png"), *extra])
        assert result.exit_code == 0, result.stderr
        out[name] = (tmp_path / f"{name}.png").read_bytes()
    assert out["marked"] == out["srgb"] != out["linear"] == out["forced"]
