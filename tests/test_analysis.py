"""Kasao and Miyata's segment vectorization (Table 1) on synthetic shapes."""

import numpy as np
import pytest

from strokefmt.imaging.moments import vectorize
from strokefmt.methods.kasao.segmentation import segment
from strokefmt.render.colour import stroke_colours
from strokefmt.render.geometry import brush_kinds, to_pixels
from strokefmt.render.partition import curvature


def labelled(mask):
    labels = np.where(mask, 1, 0)
    lab = np.zeros(mask.shape + (3,))
    lab[mask] = (60, 20, -10)
    lab[~mask] = (90, 0, 0)
    return labels, lab


@pytest.mark.parametrize("angle", [0, 30, 90, 135])
def test_ellipse_gives_its_axes(angle):
    yy, xx = np.mgrid[0:200, 0:200] + 0.5
    t = np.radians(angle)
    dx, dy = xx - 100, yy - 100
    along = dx * np.cos(t) - dy * np.sin(t)  # angle counter-clockwise as displayed
    across = dx * np.sin(t) + dy * np.cos(t)
    mask = (along / 60) ** 2 + (across / 15) ** 2 <= 1
    header, rec = vectorize(*labelled(mask))
    s = rec[1]
    assert s["area"] == mask.sum()
    assert (s["x"], s["y"]) == pytest.approx((100, 100), abs=0.05)
    # a uniform ellipse has variances a^2/4 and b^2/4 along its axes
    assert s["lambda1"] == pytest.approx(60 ** 2 / 4, rel=0.02)
    assert s["lambda2"] == pytest.approx(15 ** 2 / 4, rel=0.03)
    assert s["thinness"] == pytest.approx((16 - 1) / (16 + 1), abs=0.01)  # Equation 1
    assert (s["direction"] - angle + 90) % 180 - 90 == pytest.approx(0, abs=0.5)  # Equation 2
    assert s["size"] == pytest.approx(120, rel=0.02)
    assert (s["r"], s["g"], s["b"]) == pytest.approx((60, 20, -10))
    assert header.colorspace == "lab"
    # the parts: B in the middle, A and C at the ends, cut at 0.8 sqrt(l1) = 24 px from the centre
    assert s["na"] + s["nb"] + s["nc"] == s["area"]
    assert np.hypot(s["xb"] - 100, s["yb"] - 100) < 0.5
    ends = [np.hypot(s["xa"] - 100, s["ya"] - 100), np.hypot(s["xc"] - 100, s["yc"] - 100)]
    assert min(ends) > 24


def test_banana_parts_and_bend():
    # an arc of a ring, bulging upwards (towards -y) at its middle
    yy, xx = np.mgrid[0:240, 0:300] + 0.5
    r = np.hypot(xx - 150, yy - 260)
    ang = np.degrees(np.arctan2(-(yy - 260), xx - 150))
    mask = (r > 150) & (r < 175) & (ang > 55) & (ang < 125)
    header, rec = vectorize(*labelled(mask))
    s = rec[1]
    assert (s["direction"] + 90) % 180 - 90 == pytest.approx(0, abs=2)  # horizontal
    # the ends lie below the middle (the banana bulges up)
    assert s["ya"] > s["yb"] + 5 and s["yc"] > s["yb"] + 5
    assert s["xa"] < s["xb"] < s["xc"] or s["xc"] < s["xb"] < s["xa"]
    assert s["na"] >= 1 and s["nc"] >= 1
    # the curved brush bends the same way: its parabola through A and C opens downwards
    ps = to_pixels(rec[1:2], 1, 1, stroke_colours(header, rec[1:2]), brush_kinds(header, "curved"))
    k = curvature(ps)[0]
    along = -150.0  # one end, in the stroke's frame: is it below B (y larger)?
    across = k * along * along
    y_of_end = ps.parts[0, 3] - across * ps.ux[0]  # pixel y of the point `across` to the left of the axis
    assert y_of_end > ps.parts[0, 3]


def test_segmentation_and_faithful_rendering():
    from skimage import data
    from skimage.metrics import peak_signal_noise_ratio

    from strokefmt.format.painting import Painting
    from strokefmt.imaging.imageio import encode_pixels
    from strokefmt.render import render
    img = data.astronaut()[::2, ::2].astype(np.float32) / 255
    labels, lab = segment(img)
    assert labels.min() == 0 and len(np.unique(labels)) == labels.max() + 1
    header, rec = vectorize(labels, lab)
    assert len(rec) > 600
    from strokefmt.render.colour import lab_to_srgb
    ideal = lab_to_srgb(np.stack([rec["r"], rec["g"], rec["b"]], 1))[labels].astype(np.float32)
    for brush in ("legacy", "curved"):
        out = encode_pixels(render(Painting(header, rec), 256, 256, brush=brush), "linear", "uint8")[..., :3]
        # unconnected segments, A_user = 1: nearly as faithful as the segments' mean colours themselves
        # (measured here: 18.8 dB for legacy, 19.0 for curved, the segments' mean colours 20.0 dB)
        assert peak_signal_noise_ratio(img, out, data_range=1) > 18.0
        assert peak_signal_noise_ratio(img, out, data_range=1) > peak_signal_noise_ratio(img, ideal, data_range=1) - 1.5


def test_cli_algorithmic_method():
    from click.testing import CliRunner

    from strokefmt import decode
    from strokefmt_tools.img2strokes import main
    result = CliRunner().invoke(main, ["--method", "algorithmic", "--segments", "300", "--units", "unconnected"])
    assert result.exit_code == 0, result.stderr
    h, r = decode(result.stdout_bytes)
    assert h.colorspace == "lab" and 100 < len(r) < 400
    assert {"thinness", "lambda1", "lambda2", "xa", "yc", "na", "area", "class", "level", "group"} <= set(h.names)
    assert set(np.unique(r["class"])) <= {0, 1, 2, 3} and (r["class"] == 2).sum() > 100
    assert {h.brush_names[s] for s in r["shape"]} == {"legacy"}
    assert r["area"].sum() == 512 * 512


def synthetic_scene():
    h, w = 160, 240
    img = np.zeros((h, w, 3), np.float32)
    xx = np.mgrid[0:h, 0:w][1]
    img[:80] = (0.45, 0.65, 0.95)  # a flat sky
    img[80:] = np.stack([0.2 + 0.5 * xx[80:] / w, 0.6 - 0.2 * xx[80:] / w, 0.2 + 0 * xx[80:]], -1)  # a gradient
    img[118:124, 118:124] = (1.0, 1.0, 0.0)  # a small high-contrast spot
    return img


def test_classification_by_merging():
    from strokefmt.methods.kasao.classify import CONTRAST, HOMOGENEOUS, ClassifyOptions, classify
    img = synthetic_scene()
    labels, lab = segment(img, n_segments=400)
    header, rec = vectorize(labels, lab)
    k, level, group = classify(labels, lab, rec)
    cls = k[labels]
    assert (cls[:70] == HOMOGENEOUS).all()  # the sky
    assert cls[121, 121] == CONTRAST  # the spot
    assert (level[k == HOMOGENEOUS] >= 1).all() and (group[k != 0] >= 0).all()
    assert len(np.unique(group[labels[5:35]])) == 1  # the flat sky above is one merged area
    # without the adaptive condition (c1) areas are fixed by size alone, at an earlier merging
    k_off, level_off, _ = classify(labels, lab, rec, ClassifyOptions(adaptive=False))
    assert level_off[k_off == HOMOGENEOUS].mean() <= level[k == HOMOGENEOUS].mean()


def test_thin_segments_are_edges():
    from strokefmt.methods.kasao.classify import EDGE, classify
    labels = np.zeros((60, 80), np.int64)
    labels[:, 40:] = 1
    labels[29:31, 5:75] = 2  # a thin segment: F > 0.95
    lab = np.zeros((60, 80, 3))
    lab[..., 0] = 50
    lab[labels == 2, 0] = 10
    header, rec = vectorize(labels, lab)
    assert rec["thinness"][2] > 0.95
    k, level, group = classify(labels, lab, rec)
    assert k[2] == EDGE and level[2] == 0 and group[2] == -1


def test_connection_conditions():
    from strokefmt.methods.kasao.classify import HOMOGENEOUS
    from strokefmt.methods.kasao.connect import connect
    # three horizontal bars side by side: 0 | 1 | 2, segment 1 turned a little counter-clockwise
    labels = np.zeros((20, 90), np.int64)
    labels[:, 30:60] = 1
    labels[:, 60:] = 2
    lab = np.zeros((20, 90, 3))
    header, rec = vectorize(labels, lab)
    klass = np.full(3, HOMOGENEOUS)
    rec["direction"] = [0.0, 10.0, 0.0]
    # from 0 (axis pointing right) segment 1 lies straight ahead (neither side: the right, strictly) with
    # phi = +10 > 0: condition (ii) needs phi < 0, (i) needs it on the left: not a candidate from 0;
    # from 1 (axis at 10 degrees) segment 0 lies behind it, to the left of its axis, with phi = -10 from 1:
    # not a candidate; segment 2 lies ahead and to the right with phi = -10: a candidate, (ii)
    pair = connect(labels, rec, klass)
    assert pair[1] == pair[2] >= 0 and pair[0] == -1


def test_units_and_default_painting():
    from skimage import data

    from strokefmt.methods.kasao.painter import AlgorithmicOptions
    from strokefmt.methods.kasao.painter import paint as analyse
    from strokefmt.render import render
    img = data.astronaut()[::2, ::2].astype(np.float32) / 255
    p = analyse(img, AlgorithmicOptions(units="all"))
    s = p.strokes
    unit0, unit1, unit2 = (s[s["unit"] == k] for k in range(3))
    assert unit0["area"].sum() == 256 * 256
    homogeneous = unit0["class"] == 2
    # one merged stroke per type-2 area, or per piece of one that fills its ellipse poorly
    assert set(unit1["group"]) == set(unit0["group"][homogeneous])
    whole = analyse(img, AlgorithmicOptions(units="merged", min_fill=0))
    assert len(whole.strokes) == len(np.unique(unit0["group"][homogeneous])) < len(unit1)
    assert unit1["area"].sum() == unit0["area"][homogeneous].sum() == unit2["area"].sum()
    # connected strokes: pairs of two segments, each segment in at most one pair
    paired = unit0["pair"][unit0["pair"] >= 0]
    assert (np.bincount(paired) == 2).all()
    assert (unit2["pair"] >= 0).sum() == len(np.unique(paired))
    # the default painting (Figure 11's units) covers every pixel with the legacy brush
    q = analyse(img)
    assert set(np.unique(q.strokes["unit"])) == {0, 2}
    out = render(q, 256, 256, background=(1, 0, 1, 1), blend="srgb")
    assert not np.all(out[..., :3] == (1, 0, 1), axis=-1).any()


def test_flow_and_duplicate():
    from strokefmt.format.painting import Painting
    from strokefmt.methods.kasao.style_operators import duplicate, flow
    p = Painting.empty(100, 100, n=3, extra_columns=("thinness",))
    s = p.strokes
    s["x"], s["y"] = [10, 20, 90], [10, 10, 90]
    s["direction"] = [0, 60, 30]
    s["thinness"] = [0.2, 0.95, 0.1]  # stroke 1 is the conspicuous one
    s["size"] = 10
    q = flow(p, np.ones(3, bool), iterations=1, neighbours=1)
    # half way towards its conspicuous neighbour, times (1 - F) of its own shape: 0.5 * 0.8 * 60
    assert q.strokes["direction"][0] == pytest.approx(24)
    assert q.strokes["direction"][1] == 60  # thinner than 0.9: not processed
    q = flow(p, np.ones(3, bool), iterations=100, neighbours=1)
    # four steps of 0.4 of the remaining turn (24, 38.4, 47.04, 52.22) carry its thinness past 0.9
    # (0.575, 0.76, 0.86, 0.90): dropped
    assert q.strokes["direction"][0] == pytest.approx(60 * (1 - 0.6 ** 4), abs=1e-4)
    assert q.strokes["thinness"].tolist() == pytest.approx([0.2, 0.95, 0.1])
    d = duplicate(p, np.array([True, False, False]), copies=2, spacing=1.0)
    assert len(d) == 5 and d.strokes["x"][[0, 3, 4]].tolist() == [10, 20, 90]
    width = 10 * np.sqrt(0.8 / 1.2)
    # the copies sit one width above and below stroke 0 (direction 0: across is vertical)
    assert sorted(d.strokes["y"][1:3].tolist()) == pytest.approx([10 - width, 10 + width])
    assert d.strokes["x"][1:3].tolist() == pytest.approx([10, 10])


def test_debug_rendering_by_class(tmp_path):
    from click.testing import CliRunner

    from strokefmt import encode
    from strokefmt.imaging.imageio import read_image
    from strokefmt.methods.kasao.painter import AlgorithmicOptions
    from strokefmt.methods.kasao.painter import paint as analyse
    from strokefmt_tools.render import main as render_main
    img = synthetic_scene()
    p = analyse(img, AlgorithmicOptions(units="unconnected", segments=400))
    src = tmp_path / "p.strokes"
    src.write_bytes(encode(p.header, p.strokes))
    result = CliRunner().invoke(render_main, [str(src), "-o", str(tmp_path / "d.png"), "--debug", "class"])
    assert result.exit_code == 0, result.stderr
    out = read_image(str(tmp_path / "d.png"))
    assert np.allclose(out[121, 121, :3], 1, atol=0.01)  # the spot: high contrast, white
    sky = out[10:60, 10:230, :3].reshape(-1, 3)
    assert len(np.unique(np.round(sky, 2), axis=0)) <= 3  # the sky: one or two merging levels
    q = make_plain(tmp_path)
    result = CliRunner().invoke(render_main, [str(q), "-o", str(tmp_path / "f.png"), "--debug", "class"])
    assert result.exit_code == 2 and "no class column" in result.stderr


def make_plain(tmp_path):
    from conftest import make_painting

    from strokefmt import encode
    p = make_painting(5)
    path = tmp_path / "plain.strokes"
    path.write_bytes(encode(p.header, p.strokes))
    return path


def test_adaptive_condition_merges_a_gradient_sky():
    # Figure 7: with condition c1 a gradational sky merges into one area; with c2 alone it is cut early
    from strokefmt.methods.kasao.classify import ClassifyOptions, classify
    h, w = 120, 240
    t = 0.3 * (np.mgrid[0:h, 0:w][1] / w) ** 2  # blue deepening slowly, then faster
    img = np.stack([0.75 - 0.6 * t, 0.85 - 0.5 * t, 1.0 - 0.2 * t], axis=-1).astype(np.float32)
    img[:, :12] = 0.1  # something dark, so that Tc (Equation 3) has a range
    labels, lab = segment(img, n_segments=300)
    header, rec = vectorize(labels, lab)
    areas = {}
    for adaptive in (True, False):
        k, level, group = classify(labels, lab, rec, ClassifyOptions(adaptive=adaptive))
        areas[adaptive] = np.unique(group[labels[:, 20:]], return_counts=True)[1]
    assert len(areas[True]) == 1  # the whole sky, one area
    # measured here: 9 areas with c2 alone, the largest holding 64 % of the sky
    assert len(areas[False]) >= 5 and areas[False].max() < 0.8 * areas[False].sum()


@pytest.mark.parametrize("kind", ["flat", "tiny", "noise", "grey", "alpha"])
def test_algorithmic_bad_input(kind, tmp_path):
    from click.testing import CliRunner

    from strokefmt import decode
    from strokefmt.imaging.imageio import write_image
    from strokefmt_tools.img2strokes import main
    rng = np.random.default_rng(0)
    img = {"flat": np.full((40, 60, 4), 0.5), "tiny": np.full((2, 3, 4), 0.4),
           "noise": np.dstack([rng.random((50, 50, 3)), np.ones((50, 50))]),
           "grey": np.dstack([np.repeat(rng.random((30, 40, 1)), 3, axis=2), np.ones((30, 40))]),
           "alpha": np.dstack([rng.random((30, 40, 3)), np.arange(40)[None, :].repeat(30, 0) > 20])}[kind]
    path = tmp_path / f"{kind}.png"
    write_image(str(path), img.astype(np.float32), blend="srgb")
    result = CliRunner().invoke(main, [str(path), "--method", "algorithmic"])
    assert result.exit_code == 0, result.stderr
    h, r = decode(result.stdout_bytes)
    assert len(r) >= 1 and (h.width, h.height) == img.shape[1::-1]
    write_image(str(tmp_path / "one.png"), np.ones((1, 1, 4), np.float32), blend="srgb")
    one_pixel = CliRunner().invoke(main, [str(tmp_path / "one.png"), "--method", "algorithmic"])
    assert one_pixel.exit_code == 2 and "too small to segment" in one_pixel.stderr


def ring_scene():
    h = w = 160
    yy, xx = np.mgrid[0:h, 0:w]
    r = np.hypot(yy - 80 + 0.5, xx - 80 + 0.5)
    img = np.empty((h, w, 3), np.float32)
    img[:] = (0.1, 0.1, 0.1)  # dark outside
    img[r < 70] = (0.85, 0.85, 0.8)  # a pale ring, the wall around a head
    img[r < 30] = (0.8, 0.3, 0.2)  # the head
    return img, r


@pytest.mark.parametrize("min_fill, head_kept", [(0.8, True), (0.0, False)])
def test_area_around_another_is_cut_so_it_does_not_swallow_it(min_fill, head_kept):
    from strokefmt.imaging.imageio import encode_pixels
    from strokefmt.methods.kasao.painter import AlgorithmicOptions, paint
    from strokefmt.render import render
    img, r = ring_scene()
    painting = paint(img, AlgorithmicOptions(segments=300, units="merged", min_fill=min_fill))
    out = encode_pixels(render(painting, 160, 160), "linear", "uint8")[..., :3]
    head = r < 25
    close = np.abs(out[head] - img[head]).max(axis=1) < 0.1
    if head_kept:
        assert close.mean() > 0.95
        pieces = painting.strokes[painting.strokes["group"] == painting.strokes["group"][np.argmax(painting.strokes["area"])]]
        assert len(pieces) >= 2
    else:
        assert close.mean() < 0.5  # the ring's one stroke, centred on the head, paints over it
