"""Dufy's contour lines (strokefmt/methods/kasao/contour_lines.py): long, smooth lines of a varying width on the
photo's outlines, not dashes (issue 34: median 5 % of the diagonal and 31 degrees a segment before)."""

import numpy as np
import pytest
from scipy import ndimage
from skimage import data
from skimage.color import rgb2gray
from skimage.feature import canny
from test_painters import small

from strokefmt import Painting
from strokefmt.format.paths import runs
from strokefmt.methods.kasao.contour_lines import joined, outline_chains, smoothed
from strokefmt.methods.painters import paint_painter
from strokefmt.render import render

PHOTOS = {"portrait": data.astronaut, "still-life": data.coffee, "landscape": data.rocket}


def line_paths(p: Painting):
    """Dufy's lines (its last layer) as (m, 2) arrays of their records' points, and their sizes."""
    s = p.strokes[p.strokes["layer"] == p.strokes["layer"].max()]
    starts, lengths = runs(s)
    return [(np.column_stack([s["x"][a:a + n], s["y"][a:a + n]]).astype(float), s["size"][a:a + n])
            for a, n in zip(starts, lengths)], s


@pytest.fixture(scope="module", params=list(PHOTOS))
def dufy(request):
    photo = small(PHOTOS[request.param])
    return photo, paint_painter(photo, "dufy", seed=1)


def test_dufys_lines_are_long_and_smooth_and_on_the_outlines(dufy):
    photo, p = dufy
    h, w = photo.shape[:2]
    diagonal = np.hypot(w, h)
    paths, lines = line_paths(p)
    lengths = [np.hypot(*np.diff(points, axis=0).T).sum() for points, _ in paths]
    turns = []
    for points, _ in paths:
        heading = np.arctan2(*np.diff(points, axis=0).T[::-1])
        turns.extend(np.abs((np.diff(heading) + np.pi) % (2 * np.pi) - np.pi))
    assert len(paths) >= 3
    assert np.median(lengths) >= 0.12 * diagonal  # measured 0.13-0.32
    assert np.degrees(np.mean(turns)) <= 12  # measured 3-5 degrees
    painted = render(Painting(p.header, lines), w, h, background=(0, 0, 0, 0))[..., 3] > 0.5
    distance = ndimage.distance_transform_edt(~canny(rgb2gray(photo), sigma=3))
    assert (distance[painted] <= 4).mean() >= 0.85  # measured 0.91-0.99


def test_dufys_lines_vary_in_width_and_taper(dufy):
    _, p = dufy
    paths, _ = line_paths(p)
    for points, size in paths:
        assert size[0] < 0.7 * size.max() and size[-1] < 0.7 * size.max()  # tapered ends
    middles = np.concatenate([size[len(size) // 4: 3 * len(size) // 4] for _, size in paths])
    assert middles.max() > 1.3 * middles.min()  # wider where the photo changes more


def test_broken_edges_are_joined_where_they_go_on_and_not_across_a_corner():
    edges = np.zeros((60, 120), bool)
    edges[30, 5:50] = True  # a line with a gap of 6 pixels, then its continuation
    edges[30, 56:110] = True
    edges[5:25, 58] = True  # a stroke square to it, near its gap's end: a corner, not a continuation
    chains = outline_chains(edges)
    assert sorted(len(c) for c in chains) == [20, 45, 54]
    lines = joined(chains, reach=8.0)
    assert sorted(len(line) for line in lines) == [20, 99]
    straight = smoothed(max(lines, key=len), sigma=3.0, spacing=5.0)
    assert np.abs(straight[:, 1] - 30.5).max() < 1e-9  # a straight line stays straight, and on its pixels
    steps = np.diff(straight[:, 0])
    assert np.allclose(steps, steps[0]) and 4.5 < steps[0] < 5.5  # resampled evenly
    assert straight[0, 0] < 5.5 + 2 and straight[-1, 0] > 109.5 - 2  # its ends kept, within the smoothing
