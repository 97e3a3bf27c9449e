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


def night_sky(side: int = 200, seed: int = 4) -> np.ndarray:
    """A dark sky with a few bright, soft stars: one wide smooth area, the kind the holes' strokes must fill."""
    rng = np.random.default_rng(seed)
    y, x = np.mgrid[0:side, 0:side]
    sky = np.full((side, side, 3), 0.04) + rng.normal(0, 0.01, (side, side, 3))
    for cx, cy, r in zip(rng.uniform(0, side, 12), rng.uniform(0, side, 12), rng.uniform(2, 6, 12)):
        sky += np.exp(-((x - cx) ** 2 + (y - cy) ** 2) / (2 * r * r))[..., None] * rng.uniform(0.5, 1, 3)
    return np.clip(sky, 0, 1)


def test_a_dark_sky_is_painted_over_not_left_to_the_canvas():
    # the canvas is a light tone of the photo's mean; a wide bare area got one hole's stroke, so 50 % of this
    # sky showed the canvas (0 now; as most of skimage's hubble_deep_field did: PSNR 11.7 dB at 8x, 26.0 after)
    photo = night_sky()
    p = paint(photo, TongOptions(fineness=4, seed=1))
    background = np.array(p.header.background[:3])
    px = render(p, 200, 200, background=(1.0, 0.0, 1.0, 1.0))
    assert (np.abs(px[..., :3] - np.array([1.0, 0.0, 1.0])).max(axis=-1) < 0.05).mean() < 0.005
    rgb = linear_to_srgb(px[..., :3] / np.maximum(px[..., 3:], 1e-12))
    assert background.min() > 0.5 and np.median(rgb) < 0.15  # (the sky painted dark, not the light canvas)


def test_strokes_follow_fine_detail_beside_a_strong_edge():
    """Stripes 5 px apart (their tangent at 170 degrees as displayed) beside a hard edge: the strokes on the
    stripes run along them.  The luminance blurred by 2 px, as before, left the stripes a twentieth of the
    edge's strength, and their strokes fell back to the constant 45 degrees."""
    side = 160
    y, x = np.mgrid[0:side, 0:side].astype(np.float64)
    tangent = np.radians(170.0)
    normal = (np.cos(tangent + np.pi / 2), -np.sin(tangent + np.pi / 2))  # (x, y down) across the stripes
    stripes = 0.5 + 0.2 * np.sin(2 * np.pi * (x * normal[0] + y * normal[1]) / 5.0)
    grey = np.where(x < side / 2, stripes, np.where(y < side / 2, 0.05, 0.95))
    painting = paint(np.dstack([grey] * 3), TongOptions(fineness=4, seed=1))
    s = painting.strokes
    on_stripes = (s["x"] > 8) & (s["x"] < side / 2 - 8) & (s["y"] > 8) & (s["y"] < side - 8)
    off = np.mod(s["direction"][on_stripes] - 170.0, 90.0)  # (modulo a quarter: a wide stroke is turned one)
    off = np.minimum(off, 90.0 - off)
    assert on_stripes.sum() > 50
    aligned = np.mean(off < 15.0)
    assert aligned > 0.8, aligned
