"""Path strokes (format 1.2, spec 1.7): the vertex rule, the tools keeping paths whole, and the renderer."""

import json

import numpy as np
import pytest
from click.testing import CliRunner
from conftest import make_painting

from strokefmt import Painting, decode, encode
from strokefmt.format.errors import StrokeError
from strokefmt.format.paths import WholeStrokes, runs, stroke_count
from strokefmt.ops.noise import NoiseAmounts, Noiser
from strokefmt.ops.order import sort_strokes
from strokefmt.ops.select import Selector
from strokefmt.render import render
from strokefmt.render.compose import render_bands
from strokefmt.render.svg import painting_to_svg
from strokefmt_tools.info import main as info_main


def path_painting(n_paths=40, points=6, seed=0, width=200, height=150, plain=3):
    """``n_paths`` wavy paths of ``points`` control points, then ``plain`` ordinary strokes."""
    rng = np.random.default_rng(seed)
    p = make_painting(n_paths * points + plain, seed=seed, width=width, height=height, extra=("vertex",))
    s = p.strokes
    s["vertex"][: n_paths * points] = np.tile(np.arange(points), n_paths)
    s["vertex"][n_paths * points:] = 0
    for k in range(n_paths):
        run = slice(k * points, (k + 1) * points)
        x0, y0 = rng.uniform(20, width - 20), rng.uniform(20, height - 20)
        t = np.arange(points)
        s["x"][run] = x0 + 6 * t
        s["y"][run] = y0 + 5 * np.sin(t)
        s["size"][run] = rng.uniform(2, 9, points)
        s["r"][run], s["g"][run], s["b"][run] = rng.random(3)
        s["shape"][run] = 0
    return p


def test_the_format_writes_1_2_and_reads_paths_back_byte_for_byte():
    p = path_painting()
    data = encode(p.header, p.strokes)
    assert data[9] == 2  # minor version 2
    h, s = decode(data)
    assert s.tobytes() == p.strokes.tobytes()
    text = encode(h, s, text=True)
    assert text.startswith(b"#strokes 1.2\n")
    assert encode(*decode(text)) == data
    assert stroke_count(s) == 43


@pytest.mark.parametrize("vertex, record", [([0, 1, 3], 2), ([1, 2, 0], 0), ([0, 0, 2], 2)])
def test_a_break_in_a_path_is_a_value_error_naming_the_record(vertex, record):
    p = make_painting(3, extra=("vertex",))
    p.strokes["vertex"] = vertex
    with pytest.raises(StrokeError, match=f"stroke {record}: vertex {vertex[record]} does not continue"):
        encode(p.header, p.strokes)


def test_a_path_may_span_chunks_and_tools_keep_it_whole_across_them():
    p = path_painting(n_paths=50, points=7)
    chunks = np.array_split(p.strokes, 11)  # cuts fall inside paths
    selector = Selector(p.header, "size > 5")
    kept = np.concatenate([selector(c) for c in chunks])
    starts, lengths = runs(p.strokes)
    heads_kept = p.strokes["size"][starts] > 5
    assert len(kept) == lengths[heads_kept].sum()  # whole paths, as their first records decide
    assert (runs(kept)[1] == lengths[heads_kept]).all()
    spread = WholeStrokes()
    first = np.concatenate([spread.spread(c, np.arange(len(c)) + 1000 * i) for i, c in enumerate(chunks)])
    owner_first = np.repeat(starts, lengths)
    chunk_of = np.concatenate([np.full(len(c), i) for i, c in enumerate(chunks)])
    offset = np.concatenate([[0], np.cumsum([len(c) for c in chunks])])[:-1]
    assert (first == owner_first - offset[chunk_of[owner_first]] + 1000 * chunk_of[owner_first]).all()


def test_sort_moves_paths_whole_by_their_first_record():
    p = path_painting(n_paths=30, points=5)
    out = sort_strokes(p, ["size"])
    starts, lengths = runs(out.strokes)
    assert stroke_count(out.strokes) == stroke_count(p.strokes)
    assert (np.diff(out.strokes["size"][starts]) >= 0).all()
    # each run is a run of the input, unchanged
    originals = {p.strokes[a:a + n].tobytes() for a, n in zip(*runs(p.strokes))}
    assert all(out.strokes[a:a + n].tobytes() in originals for a, n in zip(starts, lengths))


def test_noise_moves_and_turns_a_path_as_a_whole():
    p = path_painting(n_paths=20, points=6)
    noisy = Noiser(p.header, NoiseAmounts(position=4, direction=30, size=0.2), seed=3)
    chunks = np.array_split(p.strokes, 7)
    out = np.concatenate([noisy(c) for c in chunks])
    for a, n in zip(*runs(p.strokes)):
        if n < 2:
            continue
        before = np.column_stack([p.strokes["x"][a:a + n], p.strokes["y"][a:a + n]]).astype(np.float64)
        after = np.column_stack([out["x"][a:a + n], out["y"][a:a + n]]).astype(np.float64)
        # a rigid motion: the distances between the points are kept
        d0 = np.linalg.norm(before[:, None] - before[None], axis=2)
        d1 = np.linalg.norm(after[:, None] - after[None], axis=2)
        assert np.abs(d0 - d1).max() < 1e-3
        turn = out["direction"][a:a + n] - p.strokes["direction"][a:a + n]
        assert np.ptp(turn) < 1e-3  # one turn for the whole path
        ratio = out["size"][a:a + n] / p.strokes["size"][a:a + n]
        assert np.ptp(ratio) < 1e-5


def test_info_counts_strokes_not_records(tmp_path):
    p = path_painting(n_paths=10, points=4, plain=2)
    path = tmp_path / "p.strokes"
    path.write_bytes(encode(p.header, p.strokes))
    result = CliRunner().invoke(info_main, ["--json", str(path)])
    info = json.loads(result.output)
    assert (info["count"], info["records"]) == (12, 42)
    assert info["brush_counts"]["circle"] + sum(v for k, v in info["brush_counts"].items() if k != "circle") == 12
    human = CliRunner().invoke(info_main, [str(path)]).output
    assert "12 strokes (42 records: path strokes)" in human


@pytest.mark.parametrize("backend", ["numpy", "skia"])
def test_the_compiled_path_kernel_gives_the_numpy_pixels(backend):
    # paths only: skia draws stamps its own way, and paths through numpy (the compiled kernel's twin)
    p = path_painting(n_paths=25, points=8, seed=4, plain=0)
    compiled = render(p, 300, 225, backend="compiled")
    other = render(p, 300, 225, backend=backend)
    assert np.abs(compiled - other).max() < 1e-4


def test_a_path_is_painted_once_along_its_curve_with_round_caps():
    h = Painting.empty(100, 60, n=3, extra_columns=("vertex",))
    s = h.strokes
    s["x"], s["y"], s["size"], s["vertex"] = [20, 50, 80], [30, 30, 30], [10, 10, 10], [0, 1, 2]
    s["r"], s["g"], s["b"], s["a"] = 0, 0, 0, 0.5
    img = render(h, 100, 60, blend="srgb", background=(1, 1, 1, 1))
    ink = 1 - img[..., 0]
    # half-transparent black, composited once: no darker overlaps where segments meet
    assert ink.max() == pytest.approx(0.5, abs=1e-4)
    # a band 10 wide from x = 20 to 80 with half-discs at both ends: area 60 x 10 + pi 5^2
    assert ink.sum() / 0.5 == pytest.approx(60 * 10 + np.pi * 25, rel=0.01)


def test_bands_and_tiles_give_the_pixels_of_one_pass():
    p = path_painting(n_paths=30, points=9, seed=2)
    whole = render(p, 240, 180)
    out = np.zeros_like(whole)

    def write(y, rows):
        out[y:y + len(rows)] = rows
    render_bands(p, 240, 180, write, band_rows=7)
    assert out.tobytes() == whole.tobytes()
    tile = np.zeros((50, 60, 4), np.float32)

    def write_tile(y, rows):
        tile[y:y + len(rows)] = rows
    render_bands(p, 240, 180, write_tile, band_rows=13, window=(100, 70, 60, 50))
    assert tile.tobytes() == whole[70:120, 100:160].tobytes()


def test_svg_draws_a_path_as_one_outline():
    p = path_painting(n_paths=3, points=5, plain=1)
    svg = painting_to_svg(p, 200, 150).decode()
    assert svg.count("<path ") == 3
    assert svg.count(" A") >= 6  # two round caps a path


def test_strokes_lerp_matches_paths_and_resamples_them_to_one_count():
    from strokefmt.ops.lerp import Tween
    a = path_painting(n_paths=10, points=4, seed=1, plain=2)
    b = path_painting(n_paths=8, points=7, seed=2, plain=3)
    tween = Tween(a, b)
    assert tween.at(0).strokes.tobytes() == a.strokes.tobytes()
    assert tween.at(1).strokes.tobytes() == b.strokes.tobytes()
    mid = tween.at(0.5)
    encode(mid.header, mid.strokes)  # a valid painting: every path's vertices in order
    starts, lengths = runs(mid.strokes)
    assert stroke_count(mid.strokes) == len(tween.runs)
    # each pair has the larger of its two counts of points, and moves point by point
    m = tween.matching
    la, lb = runs(a.strokes)[1], runs(b.strokes)[1]
    assert list(tween.runs[:len(m.ia)]) == list(np.maximum(la[m.ia], lb[m.ib]))
    pa, pb = tween.start.strokes, tween.end.strokes
    halfway = (pa["x"].astype(np.float64) + pb["x"]) / 2
    assert np.allclose(np.sort(mid.strokes["x"]), np.sort(halfway.astype(np.float32)), atol=1e-3)


def test_lerp_interpolates_equal_paths_point_by_point_and_refuses_others():
    from strokefmt.ops.lerp import lerp
    a = path_painting(n_paths=5, points=4, seed=1)
    b = path_painting(n_paths=5, points=4, seed=2)
    mid = lerp(a, b, 0.5)
    assert np.allclose(mid.strokes["x"], (a.strokes["x"] + b.strokes["x"]) / 2, atol=1e-4)
    assert (mid.strokes["vertex"] == a.strokes["vertex"]).all()
    c = path_painting(n_paths=4, points=5, seed=2, plain=3)
    with pytest.raises(StrokeError, match="different numbers of points"):
        lerp(a, c, 0.5)


def test_a_texture_brush_is_laid_along_the_whole_path(tmp_path):
    from strokefmt.format.schema import Brush
    from strokefmt.imaging.imageio import write_image
    brush = np.zeros((8, 16, 4), np.float32)
    brush[..., :3] = 1
    brush[:, :8, 3] = 1  # the first half of the brush's length is paint, the second nothing
    write_image(str(tmp_path / "half.png"), brush, blend="srgb")
    p = Painting.empty(120, 40, n=4, extra_columns=("vertex",))
    s = p.strokes
    p.header.brushes.append(Brush("texture:half", {"path": "half.png"}))
    s["shape"] = len(p.header.brushes) - 1
    s["x"], s["y"], s["size"], s["vertex"] = [10, 40, 70, 100], 20, 16, [0, 1, 2, 3]
    s["r"], s["g"], s["b"], s["a"] = 0, 0, 0, 1
    compiled = render(p, 120, 40, blend="srgb", brush_folders=(str(tmp_path),))
    reference = render(p, 120, 40, blend="srgb", backend="numpy", brush_folders=(str(tmp_path),))
    assert np.abs(compiled - reference).max() < 1e-5
    ink = 1 - compiled[20, :, 0]
    # painted from the start of the path (x = 10, less the cap) to its middle (x = 55), not beyond
    assert ink[12:50].min() > 0.9 and ink[60:].max() < 0.05


def test_xform_moves_every_point_and_crops_whole_paths():
    from strokefmt.ops.xform import Transform, transform
    p = path_painting(n_paths=20, points=6, seed=5)
    moved = transform(p, Transform(rotate=90, translate=(3.0, -2.0)))
    assert len(moved.strokes) == len(p.strokes) and (moved.strokes["vertex"] == p.strokes["vertex"]).all()
    # distances between a path's points are kept: each path moves rigidly
    for a, n in zip(*runs(p.strokes)):
        d0 = np.hypot(np.diff(p.strokes["x"][a:a + n]), np.diff(p.strokes["y"][a:a + n]))
        d1 = np.hypot(np.diff(moved.strokes["x"][a:a + n]), np.diff(moved.strokes["y"][a:a + n]))
        assert np.allclose(d0, d1, atol=1e-3)
    cropped = transform(p, Transform(crop=(0.0, 0.0, 100.0, 75.0)))
    encode(cropped.header, cropped.strokes)  # still valid: no path cut
    assert set(np.diff(np.append(runs(cropped.strokes)[0], len(cropped.strokes)))) <= {1, 6}


def _shaded_path(mode, colour=(0.3, 0.5, 0.8)):
    """A wavy horizontal path 16 px wide with shading ``mode`` (the shade column of its first record)."""
    from strokefmt.format.schema import Header, default_columns
    from strokefmt.interop import shapes
    plain = shapes.to_painting(shapes.polyline([(10, 40), (40, 36), (80, 44), (110, 40)], 16.0,
                                               dict(r=colour[0], g=colour[1], b=colour[2], a=1)), 128, 80)
    header = Header(columns=default_columns(["thinness", "vertex", "shade"]), width=128, height=80)
    header.brushes = plain.header.brushes
    strokes = np.zeros(len(plain.strokes), header.dtype)
    for name in plain.strokes.dtype.names:
        strokes[name] = plain.strokes[name]
    strokes["shade"] = mode
    return Painting(header, strokes)


@pytest.mark.parametrize("mode", [1, 2, 3, 4])
def test_a_path_is_shaded_along_and_across_it_as_the_stamps_are(mode):
    """The shade column shades a path stroke (u along the whole path, v across it, h above its centre line):
    the compiled kernel gives its numpy twin's pixels, and each mode does what it says where it should."""
    p = _shaded_path(mode)
    a = render(p, 128, 80, backend="compiled", blend="srgb")
    b = render(p, 128, 80, backend="numpy", blend="srgb")
    assert np.abs(a - b).max() < 1e-6
    flat = render(_shaded_path(0), 128, 80, blend="srgb")
    inside = flat[..., 0] < 0.35  # the stroke's own pixels (over the white ground)
    assert inside.sum() > 1000 and not np.allclose(a[inside], flat[inside], atol=1e-3)
    red = a[..., 0]
    centre, above, below = red[40, 60], red[33, 60], red[47, 60]
    if mode == 1:
        assert above > centre + 0.05 and below > centre + 0.05  # lighter towards the rim
    elif mode == 2:
        assert above > centre > below  # lit above, shaded below
    elif mode == 3:
        assert red[40, 100] > red[40, 20] + 0.1  # towards white along the path
    else:
        assert centre < 0.25 < above  # deep on the axis


def test_a_dark_path_stays_dark_when_shaded():
    for mode in (1, 2, 3, 4):
        p = _shaded_path(mode, colour=(0.03, 0.03, 0.03))
        img = render(p, 128, 80, blend="srgb")
        assert img[36:44, 30:90, :3].max() < 0.12  # sRGB 0.03, as the stamps (test_render)
