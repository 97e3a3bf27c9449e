"""The media beside oil (strokefmt/render/media.py): watercolour's darkened edges, grain fixed to the paper and
glazes that mix as pigment; pastel catching on the paper's tooth; ink that darkens where it overlaps; each at
4x, 8x and 16x, and their kernels beside their numpy twins (issue 35's measures)."""

import numpy as np
import pytest
from conftest import make_painting
from scipy import ndimage
from skimage import color

from strokefmt.format.colorspace import linear_to_srgb, srgb_to_linear
from strokefmt.render import render
from strokefmt.render.medium import MEDIA

WATERCOLOR, INK, PASTEL = MEDIA["watercolor"], MEDIA["ink"], MEDIA["pastel"]
LUMA = np.array([0.2126, 0.7152, 0.0722])
BLUE = dict(r=0.25, g=0.45, b=0.75)


def strokes(*specs, side: int = 100):
    """A painting of the strokes ``specs`` (dicts of column values; ``shape`` a brush name) on a ``side`` px
    canvas."""
    p = make_painting(len(specs), width=side, height=side)
    for i, spec in enumerate(specs):
        for key, value in {"a": 1.0, "direction": 0.0, "shape": "rect", **spec}.items():
            p.strokes[key][i] = p.header.brush_names.index(value) if key == "shape" else value
    return p


def straight(image: np.ndarray) -> np.ndarray:
    """A render's straight linear colours."""
    return np.clip(image[..., :3] / np.maximum(image[..., 3:], 1e-12), 0, 1)


def density(image: np.ndarray) -> np.ndarray:
    """Optical density: -log of the luminance over white paper's."""
    return -np.log(np.clip(straight(image) @ LUMA, 1e-6, 1))


def high_pass(image: np.ndarray) -> np.ndarray:
    lum = straight(image) @ LUMA
    return lum - ndimage.uniform_filter(lum, 5)


def edge_over_middle(image: np.ndarray) -> float:
    """A lone horizontal wash's density in the outer 8 % of its width (each column of its middle half along)
    over that of its inner half."""
    d = density(image)
    mark = d > 0.05 * d.max()
    columns = np.flatnonzero(mark.any(axis=0))
    quarter = (columns[-1] - columns[0]) // 4
    outer, inner = [], []
    for c in range(columns[0] + quarter, columns[-1] - quarter):
        rows = np.flatnonzero(mark[:, c])
        f = (np.arange(rows[0], rows[-1] + 1) - rows[0] + 0.5) / (rows[-1] - rows[0] + 1)
        profile = d[rows[0]:rows[-1] + 1, c]
        outer.extend(profile[(f < 0.08) | (f > 0.92)])
        inner.extend(profile[(f > 0.25) & (f < 0.75)])
    return float(np.mean(outer) / np.mean(inner))


def texture(image: np.ndarray, mark: np.ndarray) -> float:
    """Mean |L - its 5 x 5 box mean| over the mark eroded by a tenth of its size, over its mean L (docs/MEDIUM.md's
    texture, on sRGB values)."""
    lum = linear_to_srgb(straight(image)) @ LUMA
    core = ndimage.binary_erosion(mark, iterations=max(2, image.shape[0] // 40))
    return float(np.abs(lum - ndimage.uniform_filter(lum, 5))[core].mean() / lum[core].mean())


@pytest.mark.parametrize("scale", [4, 8, 16])
def test_a_lone_wash_is_darker_at_its_edge_and_granulates_alike_at_every_size(scale):
    wash = strokes(dict(x=50, y=50, size=60, **BLUE))
    image = render(wash, 100 * scale, 100 * scale, medium=WATERCOLOR)
    assert edge_over_middle(image) >= 1.25
    flat = edge_over_middle(render(wash, 100 * scale, 100 * scale))
    assert flat == pytest.approx(1.0, abs=0.02)  # the measure itself finds no rim on a flat stroke
    grain = texture(image, density(image) > 0.1)
    assert grain >= 0.01
    # resolution independence: within 25 % of the 8x figure (measured 0.0283, 0.0280, 0.0281)
    assert grain == pytest.approx(0.0280, rel=0.25)


def test_two_washes_over_one_place_show_one_paper():
    a = render(strokes(dict(x=50, y=50, size=60, **BLUE)), 800, 800, medium=WATERCOLOR)
    b = render(strokes(dict(x=51, y=49, size=64, direction=5, r=0.7, g=0.4, b=0.2, a=0.8)), 800, 800,
               medium=WATERCOLOR)
    core = ndimage.binary_erosion((density(a) > 0.05) & (density(b) > 0.05), iterations=24)
    assert np.corrcoef(high_pass(a)[core], high_pass(b)[core])[0, 1] >= 0.5
    # and the same wash laid 3 units along, moved back, lies on other paper: its grain does not follow it
    c = render(strokes(dict(x=53, y=50, size=60, **BLUE)), 800, 800, medium=WATERCOLOR)
    assert abs(np.corrcoef(high_pass(a)[core], np.roll(high_pass(c), -24, axis=1)[core])[0, 1]) < 0.2


def lab_at_centre(image: np.ndarray):
    """(L*, hue in degrees, chroma) of the middle pixel."""
    lab = color.rgb2lab(linear_to_srgb(straight(image)[image.shape[0] // 2, image.shape[1] // 2])[None, None])
    L, a, b = lab[0, 0]
    return L, np.degrees(np.arctan2(b, a)) % 360, np.hypot(a, b)


def test_yellow_glazed_over_blue_is_green():
    glazes = strokes(dict(x=50, y=50, size=80, r=0, g=0x44 / 255, b=0xCC / 255, a=0.6),
                     dict(x=50, y=50, size=80, direction=90, r=1, g=0xDD / 255, b=0, a=0.6))
    glazed = render(glazes, 200, 200, medium=WATERCOLOR)
    L, hue, chroma = lab_at_centre(glazed)
    assert 120 <= hue <= 200 and chroma >= 20 and L >= 30
    # pure glazes (glaze=1, hide=0) are layers of pigment: blue over yellow is yellow over blue (where "over" shows the top
    # one most)
    swapped = render(strokes(*reversed([dict(x=50, y=50, size=80, r=0, g=0x44 / 255, b=0xCC / 255, a=0.6),
                                        dict(x=50, y=50, size=80, direction=90, r=1, g=0xDD / 255, b=0, a=0.6)])),
                     200, 200, medium=WATERCOLOR.__class__(edge=0, flow=0, wobble=0, glaze=1, hide=0))
    unswapped = render(glazes, 200, 200, medium=WATERCOLOR.__class__(edge=0, flow=0, wobble=0, glaze=1, hide=0))
    assert np.abs(swapped[100, 100] - unswapped[100, 100]).max() < 1e-5
    L, hue, chroma = lab_at_centre(render(glazes, 200, 200))  # "over": yellow-olive
    assert hue < 100


def test_a_glaze_darkens_what_it_covers_and_never_lightens_it():
    dark, light = dict(x=50, y=50, size=80, r=0.1, g=0.15, b=0.4), dict(x=50, y=50, size=80, direction=90, r=0.95,
                                                                          g=0.9, b=0.6)
    glaze = WATERCOLOR.__class__(hide=0)
    under = straight(render(strokes(dark), 200, 200, medium=glaze))[100, 100]
    over = straight(render(strokes(dark, light), 200, 200, medium=glaze))[100, 100]
    assert (over <= under + 1e-6).all() and (over < under - 1e-3).any()
    flat = straight(render(strokes(dark, light), 200, 200))[100, 100]
    assert (flat > under).all()  # where opaque paint covers it
    # the default wash hides half of what it covers: lighter than the dark, darker than opaque paint
    half = straight(render(strokes(dark, light), 200, 200, medium=WATERCOLOR))[100, 100]
    assert (half > under).all() and (half < flat).all()


def test_a_full_wash_over_white_is_its_own_colour():
    from strokefmt.render.pigment import FLOOR
    colour = dict(r=0.8, g=0.35, b=0.1)
    image = render(strokes(dict(x=50, y=50, size=90, **colour)), 100, 100, medium=WATERCOLOR.__class__(
        edge=0, grain=0, flow=0, wobble=0))
    expected = np.maximum(srgb_to_linear(np.array([0.8, 0.35, 0.1]), np.float64), FLOOR)
    assert np.abs(straight(image)[50, 50] - expected).max() < 1e-5


def test_two_passes_of_one_ink_are_denser_than_one():
    ink = dict(x=50, y=50, size=60, r=0.3, g=0.3, b=0.55)
    once = density(render(strokes(ink), 400, 400, medium=INK))[200, 200]
    twice = density(render(strokes(ink, {**ink, "direction": 90}), 400, 400, medium=INK))[200, 200]
    assert twice / once >= 1.6
    flat_once = density(render(strokes(ink), 400, 400))[200, 200]
    assert density(render(strokes(ink, {**ink, "direction": 90}), 400, 400))[200, 200] == pytest.approx(flat_once)


def chalk_cover(alpha: float, scale: int = 8, x: float = 50.0):
    """A lone pastel stroke's coverage of each pixel (0 bare paper, 1 its colour) and the flat stroke's
    footprint."""
    stroke = dict(x=x, y=50, size=60, r=0.2, g=0.3, b=0.7)
    image = straight(render(strokes({**stroke, "a": alpha}), 100 * scale, 100 * scale, medium=PASTEL))
    footprint = np.abs(straight(render(strokes(stroke), 100 * scale, 100 * scale)) - 1).max(axis=-1) > 0.2
    white_to_colour = 1 - srgb_to_linear(np.array([0.2, 0.3, 0.7]), np.float64)
    return ((1 - image) @ white_to_colour) / (white_to_colour @ white_to_colour), footprint


@pytest.mark.parametrize("scale", [4, 8, 16])
def test_a_light_pastel_stroke_catches_on_the_tooth_and_a_heavy_one_fills_it(scale):
    light, footprint = chalk_cover(0.5, scale)
    bare = (light[footprint] < 0.5).mean()
    assert 0.15 <= bare <= 0.6
    heavy, _ = chalk_cover(1.0, scale)
    assert (heavy[footprint] < 0.5).mean() < 0.1
    # the same at every size: within 25 % of the 8x figure (measured 0.383 at 8x)
    assert bare == pytest.approx(0.383, rel=0.25)


def test_pastel_catches_on_one_paper_whatever_the_stroke():
    a, footprint = chalk_cover(0.5)
    b, _ = chalk_cover(0.5, x=50.01)  # another seed: other streaks, the same paper
    core = ndimage.binary_erosion(footprint, iterations=20)
    assert np.corrcoef(a[core], b[core])[0, 1] >= 0.5


@pytest.mark.parametrize("name", ["watercolor", "ink", "pastel"])
@pytest.mark.parametrize("extra", [(), ("vertex",)])
def test_the_kernels_and_their_numpy_twins_agree(name, extra):
    p = make_painting(40, seed=3, width=120, height=90, extra=extra)
    if extra:
        p.strokes["vertex"] = np.arange(40) % 8
    for shape in ("rect", "ellipse", "circle", "polygon"):
        if shape in p.header.brush_names:
            p.strokes["shape"][::4] = p.header.brush_names.index(shape)
    compiled = render(p, 480, 360, medium=MEDIA[name], backend="compiled")
    twin = render(p, 480, 360, medium=MEDIA[name], backend="numpy")
    assert np.abs(compiled - twin).max() < 2e-4
    assert np.abs(compiled - render(p, 480, 360)).mean() > 0.005  # the medium changed it


@pytest.mark.parametrize("name", ["watercolor", "ink", "pastel"])
def test_bands_and_tiles_give_one_pass(name):
    from strokefmt.render.compose import render_bands
    from strokefmt.render.options import RenderOptions
    p = make_painting(60, seed=5, width=200, height=150)
    options = RenderOptions(medium=MEDIA[name])
    whole = render(p, 400, 300, options)
    rows = np.empty_like(whole)
    render_bands(p, 400, 300, lambda y, band: rows.__setitem__(slice(y, y + len(band)), band), options,
                 band_rows=37)
    assert np.array_equal(rows, whole)
    tile = []
    render_bands(p, 400, 300, lambda y, band: tile.append(band), options, window=(130, 70, 150, 100))
    assert np.array_equal(np.concatenate(tile), whole[70:170, 130:280])


def test_the_paper_is_its_twin_and_the_same_grain_at_every_size():
    from strokefmt.render.paper import grain, grain_numpy
    for side in (400, 3000, 9000):
        assert np.array_equal(grain(70, 90, (13, 2900), side), grain_numpy(70, 90, (13, 2900), side))
    fine = [np.abs(g - ndimage.uniform_filter(g, 5)).mean() for g in
            (grain(300, 300, (0, 0), side) for side in (2048, 4096, 8192))]
    assert max(fine) / min(fine) < 1.15


def test_oil_mixed_as_pigment_makes_green_of_blue_and_yellow():
    from strokefmt.render.medium import parse_option
    mixed = strokes(dict(x=50, y=50, size=80, r=0, g=0x44 / 255, b=0xCC / 255),
                    dict(x=50, y=50, size=80, direction=90, r=1, g=0xDD / 255, b=0, a=0.5))
    plain = "oil,streak=0,relief=0,splay=0,dry=0"
    L, hue, chroma = lab_at_centre(render(mixed, 200, 200, medium=parse_option(plain + ",mix=pigment")))
    # half and half by Kubelka-Munk, a channel at a time (issue 35: hue 137, chroma 54, L* 33)
    assert (L, hue, chroma) == pytest.approx((32.9, 136.6, 54.0), abs=0.5)
    L, hue, chroma = lab_at_centre(render(mixed, 200, 200, medium=parse_option(plain)))
    assert hue < 80 and chroma < 15  # "over": grey-olive
    assert parse_option(plain + ",mix=pigment").as_meta()["mix"] == "pigment"


@pytest.mark.parametrize("option, message", [
    ("oil,mix=paint", "--medium: mix 'paint' is not one of over, pigment"),
    ("watercolor,mix=pigment", "--medium: watercolor has no parameter 'mix' (it has edge, flow, glaze, grain, "
                                "hide, rim, wobble)"),
    ("pastel,tooth=2", "--medium: tooth 2.0 is not a number in [0, 1]"),
    ("ink,pool", "--medium: 'pool' is not KEY=NUMBER"),
])
def test_a_bad_medium_option_says_what_is_wrong(option, message):
    from strokefmt.format.errors import StrokeError
    from strokefmt.render.medium import parse_option
    with pytest.raises(StrokeError) as caught:
        parse_option(option)
    assert caught.value.message == message and caught.value.code == "usage"


@pytest.mark.parametrize("meta, told", [({"name": "watercolor", "grain": 0.6, "glaze": 1}, "watercolor,grain=0.6,glaze=1"),
                                        ("pastel", "pastel"), ({"name": "oil", "mix": "pigment"}, "oil,mix=pigment")])
def test_a_painting_asks_for_its_medium_in_meta(tmp_path, meta, told):
    from click.testing import CliRunner

    from strokefmt.format.stream import encode
    from strokefmt.imaging.imageio import read_image
    from strokefmt_tools.render import main as render_main
    p = make_painting(30, seed=2, width=120, height=90)
    p.header.meta["medium"] = meta
    (tmp_path / "p.strokes").write_bytes(encode(p.header, p.strokes))
    runs = {name: CliRunner().invoke(render_main, [str(tmp_path / "p.strokes"), "-o", str(tmp_path / name), *args])
            for name, args in (("meta.png", []), ("told.png", ["--medium", told]), ("none.png", ["--medium", "none"]))}
    assert all(r.exit_code == 0 for r in runs.values()), [r.stderr for r in runs.values()]
    meta_png, told_png, none_png = (read_image(str(tmp_path / n)) for n in ("meta.png", "told.png", "none.png"))
    assert np.array_equal(meta_png, told_png) and not np.array_equal(meta_png, none_png)
