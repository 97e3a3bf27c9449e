"""Example-based painting (Guo et al. 2006): segmentation, fusion."""

import numpy as np
import pytest
from click.testing import CliRunner

from strokefmt.example import fusion
from strokefmt.example.segment import SegmentOptions, segment


def test_fusion_keeps_y_cb_cr_in_range_for_every_input():
    yp = np.linspace(0, 255, 511)
    ye = np.linspace(0, 255, 86)
    ybar_e = np.linspace(0, 255, 86)
    YP, YE, YBE = np.meshgrid(yp, ye, ybar_e, indexing="ij")
    painted = np.stack([YE, np.zeros_like(YE), np.full_like(YE, 255)], axis=-1)
    photo_mean = np.stack([YP, np.full_like(YP, 255), np.zeros_like(YP)], axis=-1)
    out = fusion.fuse_ycbcr(painted, photo_mean, YBE)
    assert out[..., 0].min() >= 0 and out[..., 0].max() <= 255
    assert out[..., 1].min() >= 0 and out[..., 1].max() <= 255 and out[..., 2].min() >= 0 and out[..., 2].max() <= 255
    # the paper's formula without the bound on the deviation does overflow: a white pixel in a cluster
    # painted black on average, where the photo is near white
    m_e = fusion.K * np.sin(np.pi / 2 * np.minimum(YP, 255 - YP) / 255)
    raw = m_e * (YE - YBE) + YP
    assert raw.max() > 255 and raw.min() < 0
    # and within the bound the clip changes nothing
    inside = np.abs(YE - YBE) <= fusion.deviation_bound()
    assert np.allclose(out[..., 0][inside], raw[inside])
    assert fusion.deviation_bound() == pytest.approx(231.91, abs=0.01)


def test_fusion_takes_the_photos_light_and_a_fifth_of_the_brush_hue():
    rng = np.random.default_rng(0)
    photo = rng.random((20, 30, 3))
    labels = (np.arange(30)[None, :] >= 15).astype(int).repeat(20, axis=0)
    flat = np.broadcast_to([0.9, 0.5, 0.2], (20, 30, 3))
    fused = fusion.fuse(flat, photo, labels)
    f, p, e = fusion.rgb_to_ycbcr(fused), fusion.rgb_to_ycbcr(photo), fusion.rgb_to_ycbcr(np.array(flat))
    for side in (0, 1):
        m = labels == side
        # a flat painting has no deviation: Y is the cluster's mean Y of the photo
        assert np.allclose(f[m][:, 0], p[m][:, 0].mean(), atol=0.6)  # (the clip to the RGB cube moves it a little)
        assert np.allclose(f[m][:, 1], 0.2 * e[m][:, 1] + 0.8 * p[m][:, 1].mean(), atol=0.6)


def blocks_image():
    rng = np.random.default_rng(1)
    img = np.zeros((90, 120, 3))
    truth = np.zeros((90, 120), int)
    img[:] = (0.3, 0.5, 0.9)  # sky
    img[50:] = (0.2, 0.6, 0.2)  # field
    truth[50:] = 1
    img[60:80, 20:50] = (0.8, 0.2, 0.1)  # a red house
    truth[60:80, 20:50] = 2
    return np.clip(img + rng.normal(0, 0.03, img.shape), 0, 1), truth


def test_mean_shift_then_merging_finds_the_regions():
    img, truth = blocks_image()
    regions, clusters, lab = segment(img)
    assert clusters.max() + 1 >= regions.max() + 1
    assert regions.max() + 1 == 3
    for t in range(3):
        values, counts = np.unique(regions[truth == t], return_counts=True)
        assert counts.max() > 0.97 * counts.sum()  # each true region is one region
    # a label image from the user replaces the merging
    user = (np.arange(120)[None, :] // 60).repeat(90, axis=0) * 7
    regions, _, _ = segment(img, user_labels=user)
    assert (regions == user // 7).all()
    with pytest.raises(Exception, match="the label image is 120 x 45, the photo 120 x 90"):
        segment(img, user_labels=user[:45])


def test_render_fuse_option(tmp_path):
    from strokefmt import encode
    from strokefmt.grid import grid
    from strokefmt.render.imageio import read_image, write_image
    from strokefmt_tools.render import main
    img, truth = blocks_image()
    photo, labels = tmp_path / "photo.png", tmp_path / "labels.png"
    write_image(str(photo), np.dstack([img, np.ones(img.shape[:2])]).astype(np.float32), blend="srgb")
    write_image(str(labels), np.dstack([np.repeat(truth[..., None] / 2.0, 3, 2), np.ones(truth.shape)]).astype(np.float32),
                blend="srgb")
    p = grid(120, 90, spacing=4)
    p.strokes["r"], p.strokes["g"], p.strokes["b"] = 0.9, 0.9, 0.9
    (tmp_path / "p.strokes").write_bytes(encode(p.header, p.strokes))
    out = tmp_path / "fused.png"
    result = CliRunner().invoke(main, [str(tmp_path / "p.strokes"), "-o", str(out), "--fuse", str(photo),
                                       "--fuse-labels", str(labels), "--width", 240])
    assert result.exit_code == 0, result.stderr
    got = fusion.rgb_to_ycbcr(read_image(str(out))[..., :3].astype(np.float64))
    want = fusion.rgb_to_ycbcr(img)
    big_truth = truth.repeat(2, axis=0).repeat(2, axis=1)
    for t in range(3):
        # measured here: within 1.5 levels of the photo's mean luminance of each region
        assert abs(got[big_truth == t][:, 0].mean() - want[truth == t][:, 0].mean()) < 2.5
    result = CliRunner().invoke(main, [str(tmp_path / "p.strokes"), "-o", str(out), "--fuse", str(photo),
                                       "--fuse-labels", str(tmp_path / "p.strokes")])
    assert result.exit_code == 1 and "p.strokes" in result.stderr
