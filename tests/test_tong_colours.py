"""Tong's painter (Im2Oil, strokefmt/methods/tong) is true to the photo's colours, as the other painters are
(tests/test_painters.py), in the flat render and in its oil: a painter that wrote red and blue swapped passed
the whole suite before (issue 39)."""

import numpy as np
import pytest
from skimage import transform
from test_painters import PHOTOS, small

from strokefmt.format.colorspace import linear_to_srgb
from strokefmt.imaging.quality import dark_lightness, delta_e
from strokefmt.methods.tong.options import TongOptions
from strokefmt.methods.tong.painter import paint
from strokefmt.render import render
from strokefmt.render.medium import MEDIA


@pytest.fixture(scope="module")
def painted():
    out = {}
    for name, load in PHOTOS.items():
        photo = small(load, 256)
        h, w = photo.shape[:2]
        p = paint(photo, TongOptions(fineness=4, seed=1))
        views = {}
        for medium in (None, MEDIA["oil"]):
            px = render(p, 2 * w, 2 * h, medium=medium)
            rgb = linear_to_srgb(px[..., :3] / np.maximum(px[..., 3:], 1e-12))
            views["oil" if medium else "flat"] = transform.resize(rgb, (h, w), anti_aliasing=True)
        out[name] = (photo, views)
    return out


@pytest.mark.parametrize("photo_name", PHOTOS)
@pytest.mark.parametrize("view", ["flat", "oil"])
def test_tong_is_true_to_the_photo(painted, photo_name, view):
    """Mean ΔE (CIE76) at most 9 (measured 6.0-7.5 at 256 px), the dark areas within 10 of their L* (measured
    within 3.2-4.5); the same painting with red and blue swapped is far off (ΔE 36-77), so the bound tells them
    apart."""
    photo, views = painted[photo_name]
    assert delta_e(photo, views[view]) <= 9
    dark_photo, dark_painting, share = dark_lightness(photo, views[view])
    assert share > 0.02 and abs(dark_painting - dark_photo) <= 10
    assert delta_e(photo, views[view][..., ::-1]) > 20
