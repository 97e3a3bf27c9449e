"""Partition brushes on coincident sites (issue 37): strokes that can never own a pixel are set aside before
any work, so 200,000 cones on one point cost what one does, and the partition is the one of all the strokes."""

import numpy as np
import pytest
from conftest import make_painting
from test_hostile import run

from strokefmt import encode
from strokefmt.imaging.imageio import load_image
from strokefmt.render.colour import stroke_colours
from strokefmt.render.geometry import brush_kinds, to_pixels
from strokefmt.render.partition import MAX_DISTANCE, contenders, partition


def _pixel_strokes(p, brush):
    return to_pixels(p.strokes, 1, 1, stroke_colours(p.header, p.strokes), brush_kinds(p.header, brush))


def _cones_on_few_centres():
    """60 cones on 5 centres (pixel centres, so r = 0 there), sizes 4 to 32: repeated, larger later and earlier."""
    p = make_painting(60, seed=3, width=48, height=40)
    rng = np.random.default_rng(4)
    centres = np.array([[10.5, 10.5], [30.5, 12.5], [20.5, 30.5], [40.5, 33.5], [5.5, 35.5]])
    pick = rng.integers(0, len(centres), 60)
    p.strokes["x"], p.strokes["y"] = centres[pick, 0], centres[pick, 1]
    p.strokes["size"] = rng.choice([4.0, 8.0, 16.0, 32.0], 60)
    p.strokes["size"][0], p.strokes["x"][0], p.strokes["y"][0] = 4.0, 10.5, 10.5  # the first, and small
    return p


def test_coincident_cones_partition_as_all_of_them():
    p = _cones_on_few_centres()
    ps = _pixel_strokes(p, "cone")
    owner = partition(ps, 40, 48)
    yy, xx = np.mgrid[0:40, 0:48] + 0.5
    a = np.maximum(ps.length / 2, 0.5)
    inv = 1.0 / a
    dist = ((xx[..., None] - ps.cx) ** 2 + (yy[..., None] - ps.cy) ** 2) * inv * inv  # the kernel's rounding
    brute = dist.argmin(axis=2)  # the first of the least: ties to the lower index
    reached = dist.min(axis=2) <= MAX_DISTANCE ** 2
    assert reached.mean() > 0.5
    np.testing.assert_array_equal(owner[reached], brute[reached])
    # r = 0 at the first cone's own pixel: every cone there ties, and the first (the smallest) takes it
    assert owner[10, 10] == 0
    assert len(contenders(ps.kind, ps.cx, ps.cy, ps.ux, ps.uy, a, a, np.zeros(60))) <= 10


def test_repeated_legacy_strokes_leave_the_first_the_pixels():
    p = make_painting(30, seed=5, width=48, height=40)
    p.strokes["size"] = 14
    p.strokes[10:20] = p.strokes[0:10]  # exact repeats, later in the file
    ps = _pixel_strokes(p, "legacy")
    owner = partition(ps, 40, 48)
    assert not np.isin(owner, np.arange(10, 20)).any()
    kept = np.r_[0:10, 20:30]
    alone = partition(_pixel_strokes(p, "legacy").select(np.isin(np.arange(30), kept)), 40, 48)
    np.testing.assert_array_equal(owner, kept[alone])
    keep = contenders(ps.kind, ps.cx, ps.cy, ps.ux, ps.uy, np.maximum(ps.length / 2, 0.5),
                      np.maximum(ps.width / 2, 0.5), np.zeros(30))
    np.testing.assert_array_equal(keep, np.r_[0:10, 20:30])


@pytest.mark.parametrize("brush", ["cone", "legacy"])
def test_two_hundred_thousand_strokes_on_one_point_end_quickly(tmp_path, brush):
    # before: 200,000 cones on one point, rendered 1000 px wide, took 7 min 33 s (every cone visited its
    # neighbourhood, and every far pixel weighed every cone of the one grid cell)
    p = make_painting(1, width=100, height=80)
    strokes = np.repeat(p.strokes, 200_000)
    strokes["x"], strokes["y"], strokes["size"], strokes["a"] = 50, 40, 15, 1
    strokes["g"] = np.linspace(0, 1, len(strokes))
    strokes["size"][::2] = 12  # (cones of two sizes; legacy strokes of two geometries)
    src = tmp_path / "one-point.strokes"
    src.write_bytes(encode(p.header, strokes))
    out = tmp_path / "o.png"
    code, err = run(["strokes-render", str(src), "-o", str(out), "--width", "1000", "--brush", brush], timeout=60)
    assert code == 0 and err == "", err
    image = load_image(str(out), 10**7)[..., :3]
    if brush == "cone":  # the first of the widest owns every pixel: its colour everywhere, to 8 bits
        np.testing.assert_allclose(image, np.broadcast_to(strokes[1][["r", "g", "b"]].tolist(), image.shape),
                                   atol=0.5 / 255)
