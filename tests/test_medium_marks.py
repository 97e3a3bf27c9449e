"""The marks a medium's brush makes (strokefmt/render/bristles.py, kernels/csrc/medium.c): a lone stroke's ragged
outline, its bristles' texture at every print size, path strokes dragged as one mark, and the twins at the sizes
past the brush's tables."""

import numpy as np
import pytest
from conftest import make_painting
from scipy import ndimage
from skimage import measure, morphology

from strokefmt import Painting
from strokefmt.render import render
from strokefmt.render.bristles import ACROSS_MAX, ALONG_MAX, brush, paint
from strokefmt.render.medium import MEDIA, Medium

OIL = MEDIA["oil"]
LUMA = np.array([0.2126, 0.7152, 0.0722])


def lone(shape: str, direction: float, size: float = 60.0, side: int = 100) -> Painting:
    """One stroke of ``shape`` in the middle of a ``side`` px canvas, as issue 34 measures it."""
    p = make_painting(1, width=side, height=side)
    s = p.strokes
    s["x"], s["y"], s["size"], s["direction"] = side / 2, side / 2, size, direction
    s["r"], s["g"], s["b"], s["a"] = 0.6, 0.3, 0.15, 1.0
    s["shape"] = p.header.brush_names.index(shape)
    return p


def srgb(image: np.ndarray) -> np.ndarray:
    """A render (premultiplied, linear light) as the straight sRGB values its PNG holds."""
    from strokefmt.format.colorspace import linear_to_srgb
    return linear_to_srgb(np.clip(image[..., :3] / np.maximum(image[..., 3:], 1e-12), 0, 1))


def outline_and_texture(image: np.ndarray):
    """The mark's perimeter over its convex hull's, its solidity, and its texture inside: mean |L - its 5 x 5
    box mean| over the mark eroded by 6 px, over their mean L (issue 34's measures, on the sRGB values)."""
    image = srgb(image)
    ink = np.abs(image[..., :3] - 1.0).max(axis=-1)
    labels = measure.label(ink > 0.5 * ink.max())
    mark = labels == max(measure.regionprops(labels), key=lambda r: r.area).label
    hull = morphology.convex_hull_image(mark)
    lum = image[..., :3] @ LUMA
    core = ndimage.binary_erosion(mark, iterations=6)
    texture = np.abs(lum - ndimage.uniform_filter(lum, 5))[core].mean() / lum[core].mean()
    return measure.perimeter(mark) / measure.perimeter(hull), mark.sum() / hull.sum(), texture


@pytest.mark.parametrize("shape,direction", [("rect", 0.0), ("rect", 30.0), ("ellipse", 115.0)])
def test_a_lone_stroke_is_a_brush_mark_at_every_print_size(shape, direction):
    p = lone(shape, direction)
    measured = {scale: outline_and_texture(render(p, 100 * scale, 100 * scale, medium=OIL)) for scale in (4, 8, 16)}
    perimeter, solidity, texture = measured[8]
    assert perimeter >= 1.04  # ragged: splayed sides, bristle tracks that end apart (a rectangle: 1.00)
    assert solidity <= 0.97
    assert texture >= 0.004  # the bristles' streaks (the old medium: 0.0006)
    for scale in (4, 16):  # the same brushwork at half and twice the size (the old one: 0.0009 and 0.0003)
        assert abs(measured[scale][2] / texture - 1) <= 0.25, (scale, measured[scale][2], texture)


def test_flat_paint_has_none_of_it():
    perimeter, solidity, texture = outline_and_texture(render(lone("rect", 30.0), 800, 800))
    assert perimeter < 1.02 and solidity > 0.98 and texture < 1e-4


def lone_path(points: int = 9, gap: float = 8.75, size: float = 24.0) -> Painting:
    """A path stroke of ``points`` circle records ``gap`` px apart on a 100 px canvas (issue 34's)."""
    p = make_painting(points, width=100, height=100, extra=("vertex",))
    s = p.strokes
    s["x"], s["y"], s["size"], s["vertex"] = 15 + gap * np.arange(points), 50, size, np.arange(points)
    s["r"], s["g"], s["b"], s["a"] = 0.2, 0.35, 0.6, 1.0
    s["shape"] = p.header.brush_names.index("circle")
    return p


def test_a_path_stroke_is_one_mark_dragged_along_it_not_a_stack_of_dabs():
    p = lone_path()
    oil, flat = srgb(render(p, 800, 800, medium=OIL)), srgb(render(p, 800, 800))
    footprint = ndimage.binary_erosion(np.abs(flat[..., :3] - 1).max(axis=-1) > 0.5, iterations=4)
    wash = (np.abs(oil[..., :3] - 1).max(axis=-1) < 0.1) & footprint
    assert wash.sum() / footprint.sum() < 0.01  # each record a dab of its own: 25 % (crescents of the wash)
    lum = oil[..., :3] @ LUMA
    ys, xs = np.nonzero(footprint)
    line = lum[int(round(ys.mean())), xs.min() + 40:xs.max() - 40]
    assert np.abs(line - ndimage.uniform_filter1d(line, 9)).mean() / line.mean() < 0.03  # dabs: 11 %
    assert np.abs(line - ndimage.uniform_filter1d(line, 9)).max() / line.mean() < 0.05
    # and it is a brush's mark: streaked across, along the path
    across = lum[ys.min() + 8:ys.max() - 8, 400]
    assert np.abs(np.diff(across)).mean() > 10 * np.abs(np.diff(line)).mean()


def test_the_brush_tables_keep_their_bounds_and_the_twins_agree_past_them():
    params = OIL.kernel_params(3000.0)
    wide = brush(params, 7.0, 3000.0, 2500.0)  # wider than the table across, longer than the lattice along
    assert len(wide.across) == ACROSS_MAX
    long = brush(params, 9.0, 5.0e6, 2.0)
    assert len(long.along) <= ALONG_MAX
    u, v = np.meshgrid(np.linspace(0, 1, 300), np.linspace(-1, 1, 200))
    rgb, alpha = paint(params, 7.0, 3000.0, 2500.0, u, v, np.ones(u.shape + (3,)), np.ones(u.shape),
                       np.zeros(u.shape, np.float32))
    assert np.isfinite(rgb).all() and 0.3 < alpha.mean() < 1.0


def test_a_stroke_wider_than_the_table_renders_the_same_compiled_and_in_numpy():
    p = lone("rect", 20.0, size=90.0, side=40)  # 3000 px long, 1000 wide at 34x... kept small by a window
    fast = render(p, 1400, 1400, backend="compiled", medium=OIL)
    slow = render(p, 1400, 1400, backend="numpy", medium=OIL)
    assert np.abs(fast - slow).max() < 2e-4


def covered(n: int = 900, side: int = 60, seed: int = 5) -> Painting:
    """A painting whose strokes cover its canvas many times over."""
    p = make_painting(n, seed=seed, width=side, height=side)
    rng = np.random.default_rng(seed)
    p.strokes["x"], p.strokes["y"] = rng.uniform(0, side, n), rng.uniform(0, side, n)
    p.strokes["size"], p.strokes["a"] = rng.uniform(8, 16, n), 1.0
    p.strokes["shape"] = p.header.brush_names.index("rect")
    return p


def wash_share(image: np.ndarray) -> float:
    """The part of the pixels that show a magenta wash (linear light, premultiplied: magenta stays (1, 0, 1))."""
    return float((np.abs(image[..., :3] - np.array([1.0, 0.0, 1.0])).max(axis=-1) < 0.08).mean())


def test_where_strokes_cover_the_canvas_their_gaps_show_a_toned_ground_not_the_wash():
    p = covered(n=700)
    magenta = (1.0, 0.0, 1.0, 1.0)
    assert wash_share(render(p, 480, 480, background=magenta)) == 0.0  # flat paint covers it
    bare = wash_share(render(p, 480, 480, medium=Medium(ground=0.0), background=magenta))
    grounded = wash_share(render(p, 480, 480, medium=OIL, background=magenta))
    assert bare > 0.0004  # the ragged marks open specks to the wash (measured 0.061 %)
    assert grounded < 0.6 * bare and grounded < 0.0003  # measured 0.0004 % (0.026 % when only twice-covered
    # places had the ground, at the canvas's edges)
    # a lone stroke lies on the wash as it is: no ground under it
    one = lone("rect", 30.0)
    assert np.array_equal(render(one, 800, 800, medium=OIL), render(one, 800, 800, medium=Medium(ground=0.0)))


def side_by_side(side: int = 100, step: float = 10.0, size: float = 32.0, seed: int = 3) -> Painting:
    """Rects on a jittered lattice, side by side and overlapping little, as Haeberli's painter lays them: most
    of the canvas is covered by one stroke alone, and the flat paint leaves a few specks bare."""
    count = int(side / step)
    p = make_painting(count * count, seed=seed, width=side, height=side)
    rng = np.random.default_rng(seed)
    gy, gx = np.mgrid[0:count, 0:count]
    p.strokes["x"] = (gx.ravel() + 0.5) * step + rng.uniform(-1, 1, count * count)
    p.strokes["y"] = (gy.ravel() + 0.5) * step + rng.uniform(-1, 1, count * count)
    p.strokes["size"], p.strokes["a"] = size, 1.0
    p.strokes["direction"] = rng.uniform(-8, 8, count * count)
    p.strokes["shape"] = p.header.brush_names.index("rect")
    return p


def test_strokes_laid_side_by_side_show_the_ground_where_one_covers_alone_and_in_the_flat_gaps():
    p = side_by_side()
    magenta = (1.0, 0.0, 1.0, 1.0)
    flat = wash_share(render(p, 800, 800, background=magenta))
    bare = wash_share(render(p, 800, 800, medium=Medium(ground=0.0), background=magenta))
    grounded = wash_share(render(p, 800, 800, medium=OIL, background=magenta))
    assert 0.0 < flat < 0.0005 and bare > 0.01  # measured 0.015 % and 2.4 %
    # measured 0.017 %: the flat paint's specks are grounded too (0.66 % when the ground lay only where two
    # strokes covered and the flat paint did)
    assert grounded < 0.0005 and grounded < 0.05 * bare


def test_the_ground_is_the_same_at_every_size_and_in_bands():
    from strokefmt.render.compose import render_bands
    from strokefmt.render.options import RenderOptions
    p = covered(n=300)
    whole = render(p, 300, 300, medium=OIL)
    rows = np.empty_like(whole)
    render_bands(p, 300, 300, lambda y, band: rows.__setitem__(slice(y, y + len(band)), band),
                 RenderOptions(medium=OIL), band_rows=37)
    assert np.array_equal(rows, whole)
    small = render(p, 150, 150, medium=OIL)
    assert np.abs(whole.reshape(150, 2, 150, 2, 4).mean(axis=(1, 3)) - small).mean() < 0.02


def test_the_recorded_footprint_is_the_measured_one():
    # Tong's painter sizes its strokes by it; recorded so that no process pays its measurement (0.2-1.3 s)
    from strokefmt.render.medium import FOOTPRINT_SCALE, MEDIA, measure_footprint
    assert set(FOOTPRINT_SCALE) == {name for name, medium in MEDIA.items() if medium.kind == 0}  # the bristles'
    for name, recorded in FOOTPRINT_SCALE.items():
        assert measure_footprint(name) == pytest.approx(recorded, rel=1e-9)  # (a CPU whose numpy rounds otherwise)


def test_the_hairs_average_out_as_a_print_is_averaged_down():
    # each hair's value is the difference of two neighbouring ones of a value noise: over 8 hairs its mean
    # spreads 0.15 of its values' spread (a plain value noise's: 0.42), so a print averaged down to the
    # painting's size keeps little of them (PSNR and SSIM at 1x as before) while at 8x they are its texture
    from strokefmt.render.bristles import _hairs
    n = 4002
    tone, _ = _hairs(np.uint32(12345), 4000.0, 2.0, n, np.arange(n) / (n - 1))
    tone = np.asarray(tone)
    assert tone.std() > 0.4  # (at full strength: 2 px hairs)
    assert tone[:4000].reshape(-1, 16).mean(axis=1).std() < 0.2 * tone.std()


def _mark_tile(side: int, backend: str = "compiled") -> np.ndarray:
    """A 400 x 200 tile of the middle of a lone rect's mark, drawn ``side`` px square in oil."""
    from strokefmt.render.compose import render_bands
    from strokefmt.render.options import RenderOptions
    out, c = [], side // 2
    render_bands(lone("rect", 20.0), side, side, lambda y, rows: out.append(rows),
                 RenderOptions(medium=OIL, backend=backend), band_rows=200, window=(c - 200, c - 100, 400, 200))
    return np.concatenate(out)


def test_the_hairs_are_drawn_alike_compiled_and_in_numpy_where_a_print_resolves_them():
    fine = _mark_tile(4400)  # hairs of 2.2 px
    assert np.abs(fine - _mark_tile(4400, "numpy")).max() < 2e-4

    def variation(tile):  # from pixel to pixel, across and along
        g = tile[..., 1]
        return np.abs(np.diff(g, axis=0)).mean() + np.abs(np.diff(g, axis=1)).mean()
    assert variation(fine) > 1.4 * variation(_mark_tile(2200))  # hairs of 1.1 px, mostly faded: measured 1.8x


@pytest.mark.parametrize("rows, cols, row0, col0", [(37, 301, 0, 0), (200, 97, 150, 33)])
def test_the_ground_laid_in_one_compiled_pass_is_the_numpy_lay_to_the_bit(rows, cols, row0, col0):
    from strokefmt.render.underpainting import ground_sampler
    rng = np.random.default_rng(7)
    alpha = rng.random((23, 41, 1)).astype(np.float32)
    ground = np.dstack([rng.random((23, 41, 3)).astype(np.float32) * alpha, alpha])
    sampler = ground_sampler(ground, 500, 410)  # stretched unevenly over the output, windows of it
    canvas = rng.random((rows, cols, 4)).astype(np.float32)
    expected = canvas.copy()
    g = sampler(row0, col0, rows, cols)
    expected *= 1 - g[..., 3:4]
    expected += g
    sampler.over(canvas, row0, col0)  # past one chunk of rows (16), on the machine's threads
    assert np.array_equal(canvas, expected)
