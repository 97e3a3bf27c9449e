"""The paint medium (strokefmt/render/medium.py, impasto.py, kernels/csrc/medium.h) and Im2Oil's painter."""

import numpy as np
import pytest
from click.testing import CliRunner
from conftest import make_painting
from test_paths import path_painting

from strokefmt import Painting
from strokefmt.format.errors import StrokeError
from strokefmt.format.stream import encode
from strokefmt.imaging.imageio import read_image
from strokefmt.render import render
from strokefmt.render.compose import render_bands
from strokefmt.render.impasto import PaintLayer, finish
from strokefmt.render.medium import MEDIA, Medium, medium_from, parse_option
from strokefmt.render.options import RenderOptions
from strokefmt_tools.render import main as render_main

OIL = MEDIA["oil"]


def mixed(n=300, seed=3, width=160, height=120):
    """Rects, ellipses, circles and lines, big enough for the bristles to show at the sizes rendered."""
    p = make_painting(n, seed=seed, width=width, height=height)
    p.strokes["size"] = np.random.default_rng(seed).uniform(8, 40, n)
    return p


def with_paths():
    p = path_painting(n_paths=20, points=5, seed=4, width=160, height=120, plain=40)
    p.strokes["size"] = np.maximum(p.strokes["size"], 6)
    return p


@pytest.mark.parametrize("make", [mixed, with_paths], ids=["stamps", "paths"])
def test_the_compiled_medium_gives_the_numpy_pixels(make):
    p = make()
    fast = render(p, 480, 360, backend="compiled", medium=OIL)
    slow = render(p, 480, 360, backend="numpy", medium=OIL)
    flat = render(p, 480, 360, backend="compiled")
    assert np.abs(fast - slow).max() < 2e-4
    assert np.abs(fast - flat).mean() > 0.005  # the medium did change the picture


def test_bands_and_tiles_in_a_medium_give_the_pixels_of_one_pass():
    p = mixed()
    options = RenderOptions(medium=Medium(weave=0.6))
    whole = render(p, 640, 480, options)
    rows = np.empty_like(whole)
    render_bands(p, 640, 480, lambda y, band: rows.__setitem__(slice(y, y + len(band)), band), options, band_rows=7)
    assert np.array_equal(rows, whole)
    tile = []
    render_bands(p, 640, 480, lambda y, band: tile.append(band), options, band_rows=13, window=(300, 200, 90, 70))
    assert np.array_equal(np.concatenate(tile), whole[200:270, 300:390])
    # each band drawn in the memory of the one before (strokes-render's own way), though a band's margins make
    # the first and last a row shorter than the rest: the pixels of one pass still
    reused = np.empty_like(whole)
    render_bands(p, 640, 480, lambda y, band: reused.__setitem__(slice(y, y + len(band)), band), options, band_rows=7,
                 reuse=True)
    assert np.array_equal(reused, whole)


def test_a_twice_as_large_render_is_the_same_brushwork_finer():
    p = mixed(n=60, width=120, height=90)
    # the marks' shapes, tracks and dry tails: a render twice as large, averaged down, is the smaller one, far
    # closer than the medium is to flat paint
    small = render(p, 600, 450, medium=OIL)[..., :3]
    down = render(p, 1200, 900, medium=OIL)[..., :3].reshape(450, 2, 600, 2, 3).mean(axis=(1, 3))
    assert np.abs(down - small).mean() < 0.3 * np.abs(small - render(p, 600, 450)[..., :3]).mean()

    def high_pass(img):  # absolute high-pass of the luminance, as issue 23 measures paint texture
        from scipy import ndimage
        lum = img @ np.array([0.2126, 0.7152, 0.0722])
        return np.abs(lum - ndimage.uniform_filter(lum, 5))
    # the bristles are a number across each brush, not a width on the canvas, so the texture a pixel shows
    # stays at every print size (the old bristles of 1/2000 of the canvas faded out on small canvases); these
    # strokes are 40 to 350 px wide at 1600 px, where their single bristles start to be resolved, so the texture
    # falls from 800 to 1600 px (0.0076, 0.0050); from 1600 to 3200 the canvas's hairs (bristles.HAIR) are
    # resolved and bring it back (0.0078)
    sizes = ((800, 600), (1600, 1200), (3200, 2400))
    oil = {w: render(p, w, h, medium=OIL, max_pixels=10**8)[..., :3] for w, h in sizes}
    flat = {w: render(p, w, h, max_pixels=10**8)[..., :3] for w, h in sizes}
    textures = []
    for w, _ in sizes:
        inside = high_pass(flat[w]) < 1e-5  # inside flat strokes: no edge near
        assert inside.mean() > 0.3
        textures.append(high_pass(oil[w])[inside].mean())
    assert min(textures) > 0.002  # where flat paint has none
    assert max(textures) < 1.35 * np.mean(textures) and min(textures) > 0.65 * np.mean(textures)
    # the hairs are a high-passed noise: averaged down, the print at 3200 is the one at 1600
    down = oil[3200].reshape(1200, 2, 1600, 2, 3).mean(axis=(1, 3))
    assert np.abs(down - oil[1600]).mean() < 0.2 * np.abs(oil[1600] - flat[1600]).mean()  # measured 0.12


def test_the_grain_belongs_to_the_stroke_not_its_place_in_the_file():
    p = mixed(n=2)
    p.strokes["x"], p.strokes["y"], p.strokes["size"], p.strokes["shape"] = [40, 120], [60, 60], [30, 30], [2, 2]
    swapped = Painting(p.header, p.strokes[::-1].copy())
    assert np.array_equal(render(p, 320, 240, medium=OIL), render(swapped, 320, 240, medium=OIL))
    # a recoloured stroke keeps its grain: the seed is its x, y, size and direction, so its coverage is the same
    clear = (0, 0, 0, 0)  # over transparency, alpha is the marks' coverage
    oil = render(p, 320, 240, medium=OIL, background=clear)
    recoloured = Painting(p.header, p.strokes.copy())
    recoloured.strokes["r"][0] = 1 - recoloured.strokes["r"][0]
    again = render(recoloured, 320, 240, medium=OIL, background=clear)
    assert np.array_equal(oil[..., 3], again[..., 3]) and not np.array_equal(oil[..., 0], again[..., 0])
    # moved by 10 canvas pixels (20 at this size) it is another stroke, with a grain of its own; flat, the same
    # shape moved (so the difference is the grain, not the sampling)
    moved = Painting(p.header, p.strokes.copy())
    moved.strokes["x"][0] += 10
    window = np.s_[60:180, 20:140]
    shifted = np.s_[60:180, 40:160]
    flat_a, flat_b = render(p, 320, 240, background=clear)[..., 3], render(moved, 320, 240, background=clear)[..., 3]
    assert np.array_equal(flat_a[window], flat_b[shifted])
    oil_b = render(moved, 320, 240, medium=OIL, background=clear)
    mark = oil[window][..., 3].sum()  # 600 pixels of the rect's
    assert mark > 300 and (np.abs(oil[window] - oil_b[shifted]) > 1e-3).any(axis=-1).sum() > 0.5 * mark  # measured 1.5


def test_flat_paint_keeps_its_colour_under_the_light():
    canvas = np.random.default_rng(1).random((20, 30, 4)).astype(np.float32)
    layer = PaintLayer.over(OIL, 20, 30, (0, 0), 4.0, 100.0)
    layer.height[:] = 3.5  # a level surface: no slope, no weave
    lit = canvas.copy()
    finish(lit, layer)
    assert np.allclose(lit, canvas, atol=1e-6)
    layer.height[:, 15:] = 0.0  # a step down to the right, lit from the upper left: its face turned away, dark
    finish(lit2 := canvas.copy(), layer)
    step = np.s_[:, 14:16, :3]
    seen = canvas[step] > 0.05  # (the light scales the colour: a black pixel has nothing to lose)
    assert (lit2[step] / canvas[step] < 0.9)[seen].all()  # measured 0.20-0.25 darker on average
    assert np.array_equal(lit2[:, :13], canvas[:, :13]) and np.array_equal(lit2[:, 17:], canvas[:, 17:])
    layer.height[:] = 0.0
    layer.height[:, 15:] = 3.5  # the step up to the right faces the light: lighter
    finish(lit3 := canvas.copy(), layer)
    assert (lit3[step] / canvas[step] > 1.1)[seen].all()


def test_media_from_meta_and_options_and_their_errors():
    assert medium_from("oil") == OIL
    assert medium_from("none") is None
    assert medium_from({"name": "oil", "weave": 0.5}).weave == 0.5
    assert parse_option("oil,weave=0.25,light=90") == Medium(weave=0.25, light=90.0)
    assert medium_from(Medium(weave=0.3).as_meta()) == Medium(weave=0.3)
    with pytest.raises(StrokeError, match="unknown medium 'watercolour'"):
        medium_from("watercolour")
    with pytest.raises(StrokeError, match=r"weave 2 is not a number in \[0, 1\]"):
        medium_from({"name": "oil", "weave": 2})
    with pytest.raises(StrokeError, match="oil has no parameter 'sparkle'") as bad:
        parse_option("oil,sparkle=1")
    assert bad.value.code == "usage"  # an option, not data: exit 2
    with pytest.raises(StrokeError, match="'weave' is not KEY=NUMBER"):
        parse_option("oil,weave")


def _tool(tmp_path, painting, *args, name="out.png"):
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(painting.header, painting.strokes))
    result = CliRunner().invoke(render_main, [str(src), "-o", str(tmp_path / name), *args])
    return result, tmp_path / name


def test_strokes_render_takes_the_medium_from_the_painting_unless_told(tmp_path):
    p = mixed()
    p.header.meta["medium"] = "oil"
    result, out = _tool(tmp_path, p, name="meta.png")
    assert result.exit_code == 0, result.stderr
    result, told = _tool(tmp_path, p, "--medium", "oil", name="told.png")
    assert np.array_equal(read_image(str(out)), read_image(str(told)))
    result, none = _tool(tmp_path, p, "--medium", "none", name="none.png")
    plain = Painting(p.header.copy() if hasattr(p.header, "copy") else p.header, p.strokes)
    plain.header.meta.pop("medium")
    _, flat = _tool(tmp_path, plain, name="flat.png")
    assert np.array_equal(read_image(str(none)), read_image(str(flat)))
    assert not np.array_equal(read_image(str(none)), read_image(str(out)))


def test_strokes_render_refuses_a_medium_it_cannot_draw(tmp_path):
    p = mixed(n=5)
    result, out = _tool(tmp_path, p, "--medium", "oil", "--backend", "skia")
    assert result.exit_code == 2 and "the skia backend draws no paint medium" in result.stderr
    assert not out.exists()
    p.header.meta["medium"] = {"name": "gouache"}
    result, out = _tool(tmp_path, p)
    assert result.exit_code == 1 and "p.strokes" in result.stderr and "unknown medium 'gouache'" in result.stderr
    assert "Traceback" not in result.stderr and not out.exists()


def test_im2oil_count_is_linear_in_one_over_fineness():
    from skimage import data, transform

    from strokefmt.methods.tong.painter import TongOptions, paint
    photo = transform.resize(data.coffee(), (200, 300), anti_aliasing=True)
    fineness = np.array([4.0, 9.0, 16.0, 25.0])
    counts = np.array([len(paint(photo, TongOptions(fineness=f)).strokes) for f in fineness])
    x = 1 / fineness
    slope, intercept = np.polyfit(x, counts, 1)
    r2 = 1 - ((counts - (slope * x + intercept)) ** 2).sum() / ((counts - counts.mean()) ** 2).sum()
    assert r2 >= 0.98 and slope > 0
    # the anchors alone are the density map's sum: at P = 4 about 1 / 4 of the pixels at the most
    assert counts[0] < 200 * 300 / 4


def test_im2oil_paints_in_oil_with_the_same_bytes_for_the_same_seed(tmp_path):
    from skimage import data, io, transform

    from strokefmt_tools.img2strokes import main as paint_main
    photo = tmp_path / "photo.png"
    io.imsave(photo, (transform.resize(data.astronaut(), (128, 128)) * 255).astype(np.uint8))
    outs = []
    for k in range(2):
        result = CliRunner().invoke(paint_main, [str(photo), "--method", "tong", "--fineness", "9", "--seed", "3"])
        assert result.exit_code == 0, result.stderr
        outs.append(result.stdout_bytes)
    assert outs[0] == outs[1] and len(outs[0]) > 1000
    from strokefmt.format.painting import read_painting
    (tmp_path / "p0.strokes").write_bytes(outs[0])
    painting = read_painting(str(tmp_path / "p0.strokes"))
    assert painting.header.meta["medium"] == "oil" and painting.header.meta["method"]["name"] == "tong"
    result = CliRunner().invoke(paint_main, [str(photo), "--method", "tong", "--fineness", "0.5"])
    assert result.exit_code == 2 and "fineness" in result.stderr


def test_the_compiled_light_gives_the_numpy_pixels():
    rng = np.random.default_rng(2)
    canvas = rng.random((300, 200, 4)).astype(np.float32)
    layer = PaintLayer.over(Medium(weave=0.7, relief=2.0, gloss=1.0), 300, 200, (5, 7), 40.0, 100.0)
    layer.height[:] = np.cumsum(rng.normal(0, 0.3, (300, 200)), axis=1).astype(np.float32)
    fast, slow = canvas.copy(), canvas.copy()
    finish(fast, layer)
    finish(slow, layer, compiled=False)
    assert np.abs(fast - slow).max() < 1e-5
    assert np.abs(fast - canvas).mean() > 0.05
