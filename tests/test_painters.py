"""The painters' styles (Kasao and Miyata 4.4, strokefmt/methods/painters.py): true to the photo's colours,
dark kept dark, no needles and no more hairlines than the plain painting, each in its own manner."""

import numpy as np
import pytest
from skimage import data, transform

from strokefmt.format.paths import runs
from strokefmt.imaging.quality import dark_lightness, delta_e, hairline_fraction
from strokefmt.methods.haeberli.sample import SampleOptions
from strokefmt.methods.haeberli.sample import paint as sample
from strokefmt.methods.kasao.renoir import first_levels
from strokefmt.methods.painters import PAINTERS, paint_painter
from strokefmt.render import render

PHOTOS = {"portrait": data.astronaut, "still-life": data.coffee}


def path_runs(strokes):
    """(start, stop) of each stroke's run of records."""
    starts, lengths = runs(strokes)
    return list(zip(starts, starts + lengths))


def small(load, side=512):
    img = load()[..., :3] / 255.0
    h, w = img.shape[:2]
    s = side / max(h, w)
    return np.clip(transform.resize(img, (round(h * s), round(w * s)), anti_aliasing=True), 0, 1)


def srgb(painting, w, h):
    from strokefmt.format.colorspace import linear_to_srgb
    px = render(painting, w, h)
    return linear_to_srgb(px[..., :3] / np.maximum(px[..., 3:], 1e-12))


@pytest.fixture(scope="module")
def paintings():
    out = {}
    for name, load in PHOTOS.items():
        photo = small(load)
        h, w = photo.shape[:2]
        plain = srgb(sample(photo, SampleOptions()), w, h)
        out[name] = (photo, plain, {p: paint_painter(photo, p, seed=1) for p in PAINTERS})
    return out


@pytest.mark.parametrize("photo_name", PHOTOS)
@pytest.mark.parametrize("painter", PAINTERS)
def test_each_style_is_true_to_the_photo(paintings, photo_name, painter):
    """Mean ΔE (CIE76) at most 12, the photo's dark areas (L* < 25) within 10 of their L*, and no more hairline
    pixels than the plain img2strokes painting of the same photo has (plus 0.001: measured 0.0003-0.0024
    against 0.0020-0.0033 at 512 px)."""
    photo, plain, styles = paintings[photo_name]
    h, w = photo.shape[:2]
    painted = srgb(styles[painter], w, h)
    assert delta_e(photo, painted) <= 12
    dark_photo, dark_painting, share = dark_lightness(photo, painted)
    assert share > 0.05 and abs(dark_painting - dark_photo) <= 10
    assert hairline_fraction(painted) <= hairline_fraction(plain) + 0.001


@pytest.mark.parametrize("painter", PAINTERS)
def test_no_style_makes_a_needle(paintings, painter):
    """No style draws with the curved brush (whose parts can fold into needles, |A x length| > 5), and no path
    stroke folds back on itself (a turn of more than 135 degrees between two of its segments; Hertzmann's
    strokes turn at most 90 degrees a step, Dufy's contours may round a corner)."""
    p = paintings["portrait"][2][painter]
    names = p.header.brush_names
    assert "curved" not in {names[k] for k in np.unique(p.strokes["shape"])}
    if "vertex" in p.header.names:
        xy = np.column_stack([p.strokes["x"], p.strokes["y"]]).astype(np.float64)
        for start, stop in path_runs(p.strokes):
            d = np.diff(xy[start:stop], axis=0)
            d = d[np.hypot(d[:, 0], d[:, 1]) > 1e-6]
            if len(d) > 1:
                u = d / np.hypot(d[:, 0], d[:, 1])[:, None]
                assert ((u[1:] * u[:-1]).sum(axis=1) >= -0.7).all()


def test_van_gogh_paints_long_strokes_along_the_flow(paintings):
    """Van Gogh's strokes are paths, most of them long (at least 6 points), in three layers of brushes."""
    p = paintings["portrait"][2]["vangogh"]
    lengths = np.array([stop - start for start, stop in path_runs(p.strokes)])
    assert (lengths >= 7).mean() > 0.5 and set(np.unique(p.strokes["layer"])) == {0, 1, 2}


def test_renoirs_first_level_areas_select_something(paintings):
    """The round strokes of the first-level areas exist on an ordinary photo (the paper's level == 1 chose
    none), and the rough areas' duplicates are drawn as dabs over the partition."""
    p = paintings["portrait"][2]["renoir"]
    names = p.header.brush_names
    layer = p.strokes["layer"]
    assert (layer == 2).sum() > 20 and {names[k] for k in p.strokes["shape"][layer == 2]} == {"circle"}
    assert (layer == 1).sum() > 2 * (layer == 0).sum() / 3
    assert first_levels(np.zeros(0, p.header.dtype)) == 0


def test_dufys_contours_are_dark_lines_over_the_washes(paintings):
    """Dufy's last layer is path strokes of the round brush, darker than the washes under them; the washes are
    laid twice, the second print half transparent."""
    p = paintings["portrait"][2]["dufy"]
    layer, s = p.strokes["layer"], p.strokes
    lines = s[layer == layer.max()]
    assert (layer == 0).sum() == (layer == 1).sum() and (s["a"][layer == 1] == 0.5).all()
    assert len(path_runs(lines)) > 10 and (lines["vertex"] > 0).mean() > 0.5
    assert np.median(lines["r"]) < np.median(s["r"][layer == 0]) - 20  # L*: deep lines over light washes


@pytest.mark.parametrize("photo_name", PHOTOS)
def test_dufys_lines_lie_on_the_photos_outlines(paintings, photo_name):
    """At least 85 % of the pixels Dufy's lines paint lie within 4 px of the photo's outlines (Canny at sigma 3,
    issue 23's measure; before the lines were snapped to them 54 % on the portrait, 37 % on the still life), and
    there are lines enough to draw the objects (measured: 16441 and 9740 pixels at 512 px)."""
    from scipy import ndimage
    from skimage.color import rgb2gray
    from skimage.feature import canny

    from strokefmt import Painting
    photo, _, styles = paintings[photo_name]
    p = styles["dufy"]
    h, w = photo.shape[:2]
    lines = Painting(p.header, p.strokes[p.strokes["layer"] == p.strokes["layer"].max()])
    painted = render(lines, w, h, background=(0, 0, 0, 0))[..., 3] > 0.5
    distance = ndimage.distance_transform_edt(~canny(rgb2gray(photo), sigma=3))
    assert painted.sum() > 4000
    assert (distance[painted] <= 4).mean() >= 0.85

