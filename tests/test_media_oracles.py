"""The media's numbers against values worked by hand, not against their compiled twins (a twin shares any error
of the parameters it reads): Kubelka-Munk's spaces (render/pigment.py), how far inside a mark a pixel lies and
the marks' size limit (render/media.py), the medium's options and ``meta medium`` refused by their exact code,
message and file (render/medium.py), and textured brushes in every medium beside their numpy twins (the one path
where a medium is told no distance inside the outline)."""

import math

import numpy as np
import pytest
from conftest import make_painting, with_mark_brushes

from strokefmt.format.colorspace import srgb_to_linear
from strokefmt.format.errors import StrokeError
from strokefmt.render import pigment, render
from strokefmt.render.media import MAX_ALONG, depth, size
from strokefmt.render.medium import MEDIA, medium_from, parse_option


def test_density_is_minus_the_log_of_reflectance_and_back():
    # a quarter of the light reflected: density ln 4; the floor keeps black finite (ln 1000)
    values = pigment.into("density", [0.25, 1.0, 0.0], "linear")
    assert values == pytest.approx([math.log(4), 0.0, math.log(1000)], abs=1e-12)
    assert pigment.out_of("density", values, "linear") == pytest.approx([0.25, 1.0, 1e-3], abs=1e-12)
    assert pigment.out_of("density", [-1.0, 0, 0], "linear") == pytest.approx([1.0, 1.0, 1.0])  # none negative


def test_k_over_s_is_kubelka_munks_and_back():
    # R = 0.25: K/S = (1 - R)^2 / 2R = 1.125, and R = 1 + K/S - sqrt((K/S)^2 + 2 K/S) = 2.125 - 1.875
    assert pigment.into("ks", [0.25, 0.5, 1.0], "linear") == pytest.approx([1.125, 0.25, 0.0], abs=1e-12)
    assert pigment.out_of("ks", [1.125, 0.25, 0.0], "linear") == pytest.approx([0.25, 0.5, 1.0], abs=1e-12)


def test_srgb_blending_converts_to_linear_light_first():
    srgb = np.array([0.5, 0.2, 1.2])  # a value past 1 is clipped
    linear = srgb_to_linear(np.clip(srgb, 0, 1), np.float64)
    assert pigment.into("density", srgb, "srgb") == pytest.approx(-np.log(linear), abs=1e-12)
    assert pigment.out_of("density", -np.log(linear), "srgb") == pytest.approx([0.5, 0.2, 1.0], abs=1e-6)


def test_glazes_lie_on_white_paper_unless_a_background_is_asked_for():
    black = np.array([0.0, 0.0, 0.0, 1.0])
    assert pigment.paper_in("density", black, False, "linear").tolist() == [0.0, 0.0, 0.0, 1.0]
    toned = pigment.paper_in("density", np.array([0.25, 0.5, 0.5, 0.5]), True, "linear")  # half over white
    assert toned == pytest.approx([math.log(1 / 0.75), 0.0, 0.0, 1.0], abs=1e-6)
    assert pigment.paper_in("ks", black, False, "linear") == pytest.approx([499.0005, 499.0005, 499.0005, 1], rel=1e-6)


def test_a_ground_and_a_finished_window_in_density():
    ground = pigment.ground_in("density", lambda r0, c0, rows, cols: np.full((rows, cols, 4), [0.125, 0.5, 0.5, 0.5]),
                               "linear")
    window = ground(0, 0, 2, 3)  # straight (0.25, 1, 1) at alpha 0.5
    assert window.shape == (2, 3, 4) and window[1, 2] == pytest.approx([0.5 * math.log(4), 0, 0, 0.5], abs=1e-12)
    canvas = np.zeros((300, 2, 4))  # past one block of 256 rows
    canvas[..., 0], canvas[..., 3] = math.log(4), 0.5
    pigment.finish(canvas, "density", "linear")
    assert canvas[:, :, 0] == pytest.approx(0.125) and canvas[:, :, 1] == pytest.approx(0.5)


def test_how_far_inside_a_mark_a_pixel_lies():
    mark = (7, 40.0, 10.0)  # a 40 x 10 px mark: its ends are 4 half widths long
    u, v = np.array([0.5, 0.05, 0.5, 0.9, 0.0]), np.array([0.0, 0.0, 0.6, -0.1, 0.2])
    # the nearer of the sides (1 - |v|) and the ends (u or 1 - u, times 40 / 5)
    assert depth(mark, u, v, None) == pytest.approx([1.0, 0.4, 0.4, 0.8, 0.0])
    assert depth(mark, u, v, np.array([2.5, 0, 5, 1, 10])) == pytest.approx([0.5, 0, 1, 0.2, 2])  # over 5 px


def test_a_mark_is_at_most_a_million_widths_long_and_never_zero_wide():
    assert MAX_ALONG == 1e6
    assert size((0, 30.0, 3.0)) == (30.0, 3.0)
    assert size((0, 1.9e6, 2.0)) == (1.9e6, 2.0)  # 950,000 widths
    assert size((0, 3e6, 2.0)) == (2e6, 2.0)  # 1.5 million widths: cut to a million
    assert size((0, 4.0, 0.0)) == (pytest.approx(1e-3), 1e-9)  # no width: 1e-9, so at most 1e-3 long
    assert size((0, 0.0, 3.0)) == (1e-9, 3.0)


BAD_META = [
    (3, "meta medium: 3 is not a medium name nor an object with a name"),
    ({"grain": 0.5}, "meta medium: {'grain': 0.5} is not a medium name nor an object with a name"),
    ({"name": 4}, "meta medium: {'name': 4} is not a medium name nor an object with a name"),
    ("gouache", "meta medium: unknown medium 'gouache': use oil, watercolor, ink, pastel or none"),
    ({"name": "ink", "tooth": 1}, "meta medium: ink has no parameter 'tooth' (it has glaze, grain, hide, lines, pool, "
                                  "rim, wobble)"),
    ({"name": "pastel", "tooth": True}, "meta medium: tooth True is not a number in [0, 1]"),
    ({"name": "pastel", "tooth": "1"}, "meta medium: tooth '1' is not a number in [0, 1]"),
    ({"name": "pastel", "tooth": -0.01}, "meta medium: tooth -0.01 is not a number in [0, 1]"),
    ({"name": "oil", "mix": "paint"}, "meta medium: mix 'paint' is not one of over, pigment"),
]


@pytest.mark.parametrize("meta, message", BAD_META)
def test_a_bad_meta_medium_is_refused_naming_the_file(meta, message):
    with pytest.raises(StrokeError) as caught:
        medium_from(meta, name="p.strokes")
    assert (caught.value.code, caught.value.message, caught.value.source) == ("value", message, "p.strokes")


@pytest.mark.parametrize("option, message", [
    ("none,grain=1", "--medium none takes no parameters"),
    ("ink,pool=x", "--medium: 'pool=x' is not KEY=NUMBER"),
    ("ink,=0.5", "--medium: ink has no parameter '' (it has glaze, grain, hide, lines, pool, rim, wobble)"),
    ("chalk", "--medium: unknown medium 'chalk': use oil, watercolor, ink, pastel or none"),
])
def test_a_bad_medium_option_is_a_usage_error(option, message):
    with pytest.raises(StrokeError) as caught:
        parse_option(option)
    assert (caught.value.code, caught.value.message, caught.value.source) == ("usage", message, None)


def test_media_are_read_from_options_and_meta_and_give_their_meta_back():
    assert parse_option("none") is None and medium_from(None) is None and medium_from("none") is None
    ink = parse_option(" ink , pool = 0.5 ,lines=0")
    assert (ink.name, ink.pool, ink.lines, ink.rim) == ("ink", 0.5, 0.0, MEDIA["ink"].rim)
    assert ink.as_meta() == {"name": "ink", "pool": 0.5, "lines": 0.0}
    assert medium_from(ink.as_meta()) == ink and medium_from("watercolor") == MEDIA["watercolor"]
    assert MEDIA["pastel"].as_meta() == {"name": "pastel"}
    oil = parse_option("oil,light=-45,weave=1")
    assert oil.as_meta() == {"name": "oil", "light": -45.0, "weave": 1.0} and medium_from(oil.as_meta()) == oil
    assert medium_from({"name": "pastel", "tooth": 1, "soft": 0.01}).tooth == 1.0  # the ends of a range are in it


@pytest.mark.parametrize("name", ["watercolor", "ink", "pastel", "oil"])
def test_textured_brushes_in_a_medium_are_their_numpy_twins(tmp_path, name):
    rng = np.random.default_rng(1)
    p = make_painting(80, seed=4, width=160, height=120)
    p.strokes["shape"] = rng.choice(with_mark_brushes(p, tmp_path, rng), len(p.strokes))
    compiled, twin = (render(p, 320, 240, medium=MEDIA[name], backend=backend, brush_folders=(str(tmp_path),))
                      for backend in ("compiled", "numpy"))
    assert np.abs(compiled - twin).max() < 2e-4
    flat = render(p, 320, 240, backend="compiled", brush_folders=(str(tmp_path),))
    assert np.abs(compiled - flat).mean() > 0.005  # the medium changed it


@pytest.mark.parametrize("name", ["oil", "watercolor", "pastel"])
def test_thin_and_long_marks_are_their_numpy_twins(name):
    # a brush a few pixels wide has fewer bristles than its octaves (their fade), and a long one a longer dry
    # tail and more dashes: the twins must agree there too, where the tests above draw broad strokes
    rng = np.random.default_rng(6)
    p = make_painting(120, seed=6, width=160, height=120, extra=("thinness",))
    p.strokes["size"] = rng.uniform(0.5, 14, 120)
    p.strokes["thinness"] = rng.uniform(0, 0.97, 120)
    p.strokes["shape"] = rng.choice([p.header.brush_names.index(b) for b in ("rect", "ellipse", "line")], 120)
    compiled, twin = (render(p, 320, 240, medium=MEDIA[name], backend=backend) for backend in ("compiled", "numpy"))
    assert np.abs(compiled - twin).max() < 2e-4
    assert np.abs(compiled - render(p, 320, 240)).mean() > 0.003


def test_single_hairs_at_print_size_are_their_numpy_twins():
    # a hair is 1/2000 of the canvas's longer side: the hairs' streaks show only past 2,000 px, so a window of a
    # 6,000 px render is where their twin is tested
    from strokefmt.render.compose import render_bands
    from strokefmt.render.options import RenderOptions
    p = make_painting(60, seed=8, width=160, height=120)
    window = (2900, 2200, 160, 120)
    tiles = {}
    for backend in ("compiled", "numpy"):
        out = []
        render_bands(p, 6000, 4500, lambda y, band: out.append(band), RenderOptions(medium=MEDIA["oil"], backend=backend),
                     window=window)
        tiles[backend] = np.concatenate(out)
    assert tiles["compiled"].shape == (120, 160, 4)
    assert np.abs(tiles["compiled"] - tiles["numpy"]).max() < 2e-4


def test_a_window_of_rows_is_those_rows_of_the_layer_with_its_weave():
    from dataclasses import replace

    from strokefmt.render.impasto import PaintLayer, weave
    height = np.arange(40 * 30, dtype=np.float32).reshape(40, 30)
    layer = PaintLayer(replace(MEDIA["oil"], weave=0.8), height, (5, 7), 3.0, 600.0, blend="srgb")
    rows = layer.rows(10, 25)
    assert rows.height.base is not None and np.array_equal(rows.height, height[10:25])  # a view: paint reaches it
    assert (rows.origin, rows.scale, rows.canvas_side, rows.blend, rows.medium) == ((5, 17), 3.0, 600.0, "srgb",
                                                                                     layer.medium)
    assert np.abs(layer.threads()).max() > 0 and np.array_equal(rows.threads(), weave(rows))  # the window's own


@pytest.mark.parametrize("option", ["watercolor,edge=0.4,rim=0.3,grain=0.7,flow=0.6,wobble=0.2,glaze=0.5,hide=0.2",
                                    "ink,pool=0.6,rim=0.2,grain=0.4,lines=0.1,wobble=0.05,glaze=0.4,hide=0.6",
                                    "pastel,tooth=0.55,soft=0.6,smudge=0.7,opacity=0.7,catch=0.3",
                                    "oil,streak=0.6,dry=0.8,splay=0.7,bristles=300,cover=0.4,relief=2,weave=0.5,light=200",
                                    "oil,mix=pigment,streak=0.5"])
def test_the_twins_agree_away_from_the_defaults(option):
    # a parameter at 1 or 0 by default multiplies or adds nothing: only other values tell a twin that divides
    # by it, or forgets it, from one that does not
    p = make_painting(50, seed=9, width=160, height=120, extra=("thinness",))
    p.strokes["size"] = np.random.default_rng(9).uniform(6, 40, 50)
    medium = parse_option(option)
    compiled, twin = (render(p, 320, 240, medium=medium, backend=backend) for backend in ("compiled", "numpy"))
    assert np.abs(compiled - twin).max() < 2e-4
    assert np.abs(compiled - render(p, 320, 240, medium=MEDIA[medium.name])).mean() > 0.002  # the values told


def test_a_medium_without_a_recorded_footprint_is_measured():
    from strokefmt.render.medium import FOOTPRINT_SCALE, footprint_scale, measure_footprint
    assert "pastel" not in FOOTPRINT_SCALE
    assert footprint_scale("pastel") == measure_footprint("pastel") and 1.0 < footprint_scale("pastel") < 2.0
    assert footprint_scale() == FOOTPRINT_SCALE["oil"]


def test_the_weave_and_where_it_shows_by_hand():
    from dataclasses import replace

    from strokefmt.render.impasto import PaintLayer, surface, weave
    # a 600-unit canvas at 3 px a unit: the weave's period is 600 x 3 / 360 = 5 px, its threads weave / 4 of
    # it high (1 px at weave 0.8); under 4 px a period it fades out, gone at 2, and only oil lies on canvas
    height = np.zeros((40, 50), np.float32)
    layer = PaintLayer(replace(MEDIA["oil"], weave=0.8), height, (0, 0), 3.0, 600.0)
    threads = weave(layer)
    assert threads.dtype == np.float32 and 0.9 < threads.max() <= 1.0 and threads.min() >= 0
    half = weave(PaintLayer(replace(MEDIA["oil"], weave=0.8), height, (0, 0), 1.8, 600.0))  # 3 px: half faded,
    assert half.max() == pytest.approx(0.8 * 3 * 0.25 * 0.5 * np.sin(np.pi / 3), rel=1e-5)  # pixels a third apart
    assert not weave(PaintLayer(replace(MEDIA["oil"], weave=0.8), height, (0, 0), 1.2, 600.0)).any()  # 2 px
    assert not weave(PaintLayer(MEDIA["watercolor"], height, (0, 0), 3.0, 600.0)).any()
    # the paint hides the weave as it thickens: gone under half a period (2.5 px) of paint
    for paint, showing in ((0.0, 1.0), (1.25, 0.5), (2.5, 0.0), (4.0, 0.0)):
        layer = PaintLayer(replace(MEDIA["oil"], weave=0.8), np.full((40, 50), paint, np.float32), (0, 0), 3.0, 600.0)
        assert surface(layer) == pytest.approx(paint + threads * showing, abs=1e-6)
    bare = PaintLayer(MEDIA["oil"], np.full((4, 4), 0.5, np.float32), (0, 0), 3.0, 600.0)
    assert surface(bare) is bare.height  # no weave: the paint alone


def test_the_paper_without_the_kernel_is_its_grain_block_by_block():
    from strokefmt.render.paper import grain
    # 150 rows: past two of the fallback's blocks of 64
    assert np.array_equal(grain(150, 40, (13, 2900), 3000.0, compiled=False), grain(150, 40, (13, 2900), 3000.0))


def test_a_media_kernel_row_by_hand():
    from dataclasses import fields

    from strokefmt.render.media import OWN, kernel_row
    ink = parse_option("ink,pool=0.4")
    row = ink.kernel_params(800.0)
    assert (row[6], row[7]) == (800.0, ink.kind) and row.dtype == np.float64
    own = [getattr(ink, f.name) for f in fields(ink) if f.name != "name"]
    assert row[OWN:OWN + len(own)].tolist() == own and not row[:6].any() and not row[OWN + len(own):].any()
    assert kernel_row(2, 10.0, [0.5]).tolist()[6:OWN + 1] == [10.0, 2.0] + [0.0] * (OWN - 8) + [0.5]


def test_pigment_laid_by_hand():
    from strokefmt.render.media import lay
    # density: what lies under is kept but hide x alpha of it (1 - 0.5 x 0.8 = 0.6); of the wash, glaze (a
    # quarter) is added, the rest only where what is left is less than its own density
    region = np.array([[[1.0, 0.0, 0.5, 0.7]]])
    lay(region, np.array([[[0.5, 0.5, 0.5]]]), np.array([[0.8]]), "density", glaze=0.25, hide=0.5)
    assert region[0, 0] == pytest.approx([0.7, 0.4, 0.52, 0.7])
    region = np.array([[[0.2, 0.4, 0.6, 0.5]]])
    lay(region, np.array([[[1.0, 0.0, 0.0]]]), np.array([[0.5]]), "colour")
    assert region[0, 0] == pytest.approx([0.6, 0.2, 0.3, 0.75])


def test_linear_light_past_white_is_white_and_a_key_takes_one_equals_sign():
    assert pigment.into("density", [1.5, 2.0, 0.5], "linear") == pytest.approx([0.0, 0.0, math.log(2)])
    with pytest.raises(StrokeError) as caught:
        parse_option("ink,pool=1=2")
    assert caught.value.message == "--medium: 'pool=1=2' is not KEY=NUMBER"


def test_a_pure_glaze_by_default_adds_its_density():
    from strokefmt.render.media import lay
    region = np.array([[[1.0, 0.0, 0.5, 0.7]]])
    lay(region, np.array([[[0.5, 0.5, 0.5]]]), np.array([[0.8]]), "density")  # glaze 1, hide 0
    assert region[0, 0] == pytest.approx([1.4, 0.4, 0.9, 0.7])


def test_without_the_compiled_kernels_the_paper_is_the_same(monkeypatch):
    import sys

    import strokefmt.kernels
    from strokefmt.render.paper import grain
    compiled = grain(70, 30, (5, 9), 2000.0)
    monkeypatch.delattr(strokefmt.kernels, "_native", raising=False)  # its import fails, as when it is not built
    monkeypatch.setitem(sys.modules, "strokefmt.kernels._native", None)
    assert np.array_equal(grain(70, 30, (5, 9), 2000.0), compiled)
